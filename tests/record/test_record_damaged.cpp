// Damaged and foreign files where a record should be: truncated, random bytes, a text file, another
// program's SQLite database, a newer schema. Each is refused with an InputError naming the file (CLI:
// exit 2, one stderr line naming it), never a crash, and the file is left exactly as it was.
#include <random>
#include <string>
#include <vector>

#include "binnacle/core/error.hpp"
#include "record_test_util.hpp"

namespace binnacle::rectest {
namespace {

class Damaged : public RecordTest {
protected:
    /// A sound record of some size (several pages of observations), closed.
    void make_good(const fs::path& p) {
        Record r(p.string(), Record::Mode::read_write);
        Record::Transaction tx(r);
        Vessel v;
        v.name = "Damaged Ship";
        v.imo = "9074729";
        const auto vid = r.add_vessel(v);
        Compass c;
        c.vessel_id = vid;
        c.name = "standard";
        const auto cid = r.add_compass(c);
        for (int k = 0; k < 6; ++k) r.add_adjustment(sample_adjustment(cid, "2026-0" + std::to_string(k + 1) + "-01", 120, true));
        r.add_actualization(sample_actualization(cid, r.latest_adjustment(cid)->uid, "2026-12-01", true));
        tx.commit();
    }

    struct Case {
        std::string name;
        std::string bytes;
        std::string must_say;  ///< a part of the message, or empty
        /// False where the message is known to take two lines (see CorruptPageReportedOnOneLine).
        bool one_line = true;
    };

    std::vector<Case> cases() {
        const fs::path good = file("good.db");
        make_good(good);
        const std::string g = slurp(good);
        EXPECT_GT(g.size(), 16u * 4096u);
        EXPECT_EQ(g.size() % 4096, 0u);
        std::vector<Case> out;
        for (const std::size_t cut : {std::size_t{2}, std::size_t{16}, std::size_t{100}, std::size_t{4095},
                                      std::size_t{4096}, std::size_t{8192}, g.size() / 2, g.size() - 4096})
            out.push_back({"truncated to " + std::to_string(cut) + " of " + std::to_string(g.size()) + " bytes",
                           g.substr(0, cut), ""});
        std::mt19937 rng(4711);
        std::string noise(65536, '\0');
        for (auto& ch : noise) ch = static_cast<char>(rng() & 0xFF);
        out.push_back({"64 KiB of random bytes", noise, ""});
        out.push_back({"SQLite magic then random bytes", std::string("SQLite format 3\0", 16) + noise.substr(16), ""});
        std::string page3 = g;
        for (std::size_t i = 2 * 4096; i < 3 * 4096; ++i) page3[i] = static_cast<char>(rng() & 0xFF);
        out.push_back({"page 3 overwritten with random bytes", page3, "", false});
        std::string header = g;
        for (std::size_t i = 16; i < 100; ++i) header[i] = static_cast<char>(0xFF);
        out.push_back({"database header overwritten", header, ""});
        out.push_back({"a text file (the swing CSV)", slurp(examples_dir() / "swing.csv"), ""});
        out.push_back({"a JSON file", "{\"format\": \"binnacle-record\", \"format_version\": 1, \"vessels\": []}\n", ""});
        {
            const fs::path other = file("other.db");
            RawDb raw(other, true);
            raw.exec("CREATE TABLE vessel (id INTEGER PRIMARY KEY, name TEXT); INSERT INTO vessel VALUES (1, 'x');");
        }
        out.push_back({"another program's SQLite database", slurp(file("other.db")), "not a Binnacle record"});
        {
            const fs::path other = file("other_app.db");
            fs::copy_file(good, other);
            RawDb raw(other, true);
            raw.exec("PRAGMA application_id = 1234");
        }
        out.push_back({"a record with another application_id", slurp(file("other_app.db")), "not a Binnacle record"});
        {
            const fs::path newer = file("newer.db");
            fs::copy_file(good, newer);
            RawDb raw(newer, true);
            raw.exec("PRAGMA user_version = " + std::to_string(record_schema_version + 1));
        }
        out.push_back({"a record with a newer schema", slurp(file("newer.db")),
                       "schema version " + std::to_string(record_schema_version + 1)});
        for (const char* f : {"good.db", "other.db", "other_app.db", "newer.db"}) fs::remove(file(f));
        return out;
    }
};

TEST_F(Damaged, RefusedByTheLibraryWithTheFileNamed) {
    for (const Case& c : cases()) {
        SCOPED_TRACE(c.name);
        const fs::path p = file("bad.db");
        spit(p, c.bytes);
        for (const auto mode : {Record::Mode::read_only, Record::Mode::read_write}) {
            try {
                Record r(p.string(), mode);
                ADD_FAILURE() << "opened (" << (mode == Record::Mode::read_only ? "read-only" : "read-write") << ")";
            } catch (const InputError& e) {
                const std::string what = e.what();
                EXPECT_NE(what.find(p.string()), std::string::npos) << what;
                EXPECT_EQ(e.source(), p.string()) << what;
                if (!c.must_say.empty()) {
                    EXPECT_NE(what.find(c.must_say), std::string::npos) << what;
                }
                if (c.one_line) {
                    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
                }
            } catch (const std::exception& e) {
                ADD_FAILURE() << "not an InputError: " << e.what();
            }
            EXPECT_TRUE(file_holds(p, c.bytes)) << "the file was changed";
        }
        EXPECT_EQ(listing(), std::vector<std::string>{"bad.db"}) << "files left beside the record";
        fs::remove(p);
    }
}

TEST_F(Damaged, RefusedByEveryCommandWithExit2AndTheFileNamed) {
    // An export to import and a swing to record: valid inputs, so that only the record is at fault.
    const fs::path ok = file("ok.db");
    {
        Record r(ok.string(), Record::Mode::read_write);
        Vessel v;
        v.name = "Import Me";
        r.add_vessel(v);
    }
    spit(file("import.json"), api_export(ok));
    for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(ok.string() + suffix);
    fs::copy_file(examples_dir() / "swing.csv", file("swing.csv"));
    const std::vector<Case> all = cases();
    const std::string p = file("bad.db").string();
    const std::vector<std::vector<std::string>> commands = {
        {"vessel", "list"},
        {"vessel", "show", "9074729"},
        {"compass", "list", "--vessel", "9074729"},
        {"history", "--vessel", "9074729"},
        {"export"},
        {"export", "--vessel", "9074729"},
        {"status", "--vessel", "9074729", "--date", "2026-12-01"},
        {"vessel", "add", "--name", "New Ship"},
        {"compass", "add", "--vessel", "9074729", "--name", "spare"},
        {"swing", "record", "swing.csv", "--vessel", "9074729", "--date", "2026-12-01"},
        {"actualize", "--vessel", "9074729", "--course", "045", "--deviation", "2.9E", "--hk-ratio", "0.951"},
        {"actualize", "--vessel", "9074729", "--course", "045", "--deviation", "2.9E", "--hk-ratio", "0.951", "--dry-run"},
        {"import", "import.json"},
    };
    for (std::size_t i = 0; i < all.size(); ++i) {
        const Case& c = all[i];
        SCOPED_TRACE(c.name);
        spit(p, c.bytes);
        // Every command on a mid-file truncation and on the newer schema; on the other cases an export, a
        // vessel add and one more command, taken in turn.
        const bool full = i == 6 || i + 1 == all.size();
        const std::size_t extra = i % commands.size();
        for (std::size_t k = 0; k < commands.size(); ++k) {
            if (!full && k != 4 && k != 7 && k != extra) continue;
            std::vector<std::string> args = commands[k];
            args.insert(args.end(), {"--db", p});
            const ProcResult r = c.one_line ? bn_bad(args) : bn(args);
            EXPECT_EQ(r.exit_code, 2) << r.describe();
            EXPECT_NE(r.err.find(p), std::string::npos) << "the file is not named: " << r.describe();
            if (!c.must_say.empty()) {
                EXPECT_NE(r.err.find(c.must_say), std::string::npos) << r.describe();
            }
            EXPECT_EQ(r.out, "") << r.describe();
            ASSERT_TRUE(file_holds(p, c.bytes)) << "the file was changed by: " << r.describe();
        }
        EXPECT_EQ(listing(), (std::vector<std::string>{"bad.db", "import.json", "swing.csv"}));
    }
}

TEST_F(Damaged, CorruptPageReportedOnOneLine) {
    const fs::path good = file("good.db");
    make_good(good);
    std::string bytes = slurp(good);
    for (std::size_t i = 2 * 4096; i < 3 * 4096; ++i) bytes[i] = static_cast<char>(0xA5 ^ (i * 7));
    spit(good, bytes);
    try {
        Record r(good.string(), Record::Mode::read_only);
        ADD_FAILURE() << "opened";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    }
    bn_bad({"export", "--db", good.string()});
    EXPECT_TRUE(file_holds(good, bytes));
}

TEST_F(Damaged, BinnacleDbNamingADamagedFile) {
    const fs::path p = file("env.db");
    spit(p, "not a database at all, just text\n");
    const ProcResult r = bn_bad({"vessel", "list"}, {{"BINNACLE_DB", p.string()}});
    EXPECT_NE(r.err.find(p.string()), std::string::npos) << r.describe();
    EXPECT_TRUE(file_holds(p, "not a database at all, just text\n"));
}

TEST_F(Damaged, ADirectoryIsNotARecord) {
    fs::create_directory(file("dir.db"));
    EXPECT_THROW(Record(file("dir.db").string(), Record::Mode::read_write), InputError);
    EXPECT_THROW(Record(file("dir.db").string(), Record::Mode::read_only), InputError);
    const ProcResult r = bn_bad({"vessel", "add", "--name", "X", "--db", file("dir.db").string()});
    EXPECT_NE(r.err.find("dir.db"), std::string::npos) << r.describe();
    EXPECT_TRUE(fs::is_empty(file("dir.db")));
    EXPECT_THROW(Record("", Record::Mode::read_write), InputError);
}

TEST_F(Damaged, MissingFileReadOnlyIsEmptyAndCreatesNothing) {
    const fs::path p = file("sub") / "missing.db";
    {
        const Record r(p.string(), Record::Mode::read_only);
        EXPECT_TRUE(r.vessels().empty());
        EXPECT_EQ(r.schema_version(), 0);
    }
    const ProcResult l = bn_ok({"vessel", "list", "--db", p.string()});
    const ProcResult e = bn_ok({"export", "--db", p.string()});
    EXPECT_EQ(parse_json(e.out, e.describe())["vessels"].size(), 0u);
    bn_bad({"history", "--vessel", "x", "--db", p.string()});
    EXPECT_FALSE(fs::exists(file("sub"))) << "a read-only command created the record or its directory";
    // A write creates the directory and the record.
    bn_ok({"vessel", "add", "--name", "First", "--db", p.string()});
    EXPECT_TRUE(fs::exists(p));
}

TEST_F(Damaged, ZeroLengthAndOneByteFilesAreRefused) {
    for (const std::string& bytes : {std::string(), std::string("S")}) {
        SCOPED_TRACE("size " + std::to_string(bytes.size()));
        const fs::path p = file("cut.db");
        spit(p, bytes);
        EXPECT_THROW(Record(p.string(), Record::Mode::read_only), InputError);
        EXPECT_THROW(Record(p.string(), Record::Mode::read_write), InputError);
        EXPECT_TRUE(file_holds(p, bytes));
        const ProcResult r = bn_bad({"export", "--db", p.string()});
        EXPECT_NE(r.err.find(p.string()), std::string::npos) << r.describe();
        const ProcResult w = bn_bad({"vessel", "add", "--name", "X", "--db", p.string()});
        EXPECT_NE(w.err.find(p.string()), std::string::npos) << w.describe();
        EXPECT_TRUE(file_holds(p, bytes)) << "the file was changed";
        fs::remove(p);
    }
}

}  // namespace
}  // namespace binnacle::rectest
