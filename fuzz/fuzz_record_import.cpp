// Fuzz target: `binnacle import`'s record JSON (binnacle/record/record.hpp Record::import_json), into a
// new SQLite record in a scratch directory (tmpfs /dev/shm when there is one) (docs/fuzzing.md).
//
// The input is an export file. import_json imports it or throws InputError; refused, the record holds no
// vessel (all or nothing). Imported, the record holds as many vessels as import_json says, and its export
// imports into another new record that exports the same text (export and import are each other's inverse).
#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>

#include "binnacle/record/record.hpp"
#include "fuzz_target.hpp"

namespace binnacle::fuzz {

namespace record_import_target {

namespace fs = std::filesystem;

/// A directory of this process's own, removed at exit.
class Scratch {
  public:
    Scratch() {
        std::error_code ec;
        const fs::path base =
            fs::is_directory("/dev/shm", ec) ? fs::path("/dev/shm") : fs::temp_directory_path();
        std::string tmpl = (base / "binnacle-fuzz-record-XXXXXX").string();
        if (::mkdtemp(tmpl.data()) == nullptr)
            throw std::runtime_error("cannot create a scratch directory in " + base.string());
        dir_ = tmpl;
    }
    ~Scratch() {
        std::error_code ec;
        fs::remove_all(dir_, ec);
    }
    Scratch(const Scratch&) = delete;
    Scratch& operator=(const Scratch&) = delete;
    /// The path of a record that does not exist yet (what SQLite left of the last one removed).
    std::string fresh_record() const {
        const fs::path db = dir_ / "record.db";
        std::error_code ec;
        for (const char* suffix : {"", "-wal", "-shm", "-journal"}) fs::remove(db.string() + suffix, ec);
        return db.string();
    }

  private:
    fs::path dir_;
};

const Scratch& scratch() {
    static const Scratch s;
    return s;
}

}  // namespace record_import_target

void fuzz_record_import(std::string_view input) {
    using namespace record_import_target;
    const std::string text(input);
    int imported = 0;
    std::string exported;
    {
        Record r(scratch().fresh_record(), Record::Mode::read_write);
        if (!accepted([&] { imported = r.import_json(text, "import.json"); })) {
            BINNACLE_FUZZ_REQUIRE(r.vessels().empty());
            return;
        }
        BINNACLE_FUZZ_REQUIRE(imported >= 0 && r.vessels().size() == static_cast<std::size_t>(imported));
        exported = r.export_json();
    }
    Record again(scratch().fresh_record(), Record::Mode::read_write);
    int reimported = -1;
    BINNACLE_FUZZ_REQUIRE(accepted([&] { reimported = again.import_json(exported, "export.json"); }));
    BINNACLE_FUZZ_REQUIRE(reimported == imported);
    BINNACLE_FUZZ_REQUIRE(again.export_json() == exported);
}

}  // namespace binnacle::fuzz
