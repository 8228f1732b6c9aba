// The compass record in SQLite: docs/record.md.
#include "binnacle/record/record.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <random>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>

#include "binnacle/core/calendar.hpp"
#include "binnacle/core/error.hpp"
#include "binnacle/core/text.hpp"
#include "binnacle/version.hpp"
#include "record_schema.hpp"
#include "sqlite.hpp"

namespace binnacle {

using detail::SqliteError;
using detail::Stmt;

// ---------------------------------------------------------------------------------------------------
// Small pure helpers.

std::string default_record_path() {
    if (const char* p = std::getenv("BINNACLE_DB"); p && *p) return p;
    if (const char* x = std::getenv("XDG_DATA_HOME"); x && *x) return (std::filesystem::path(x) / "binnacle" / "binnacle.db").string();
    const char* home = std::getenv("HOME");
    return (std::filesystem::path(home && *home ? home : ".") / ".local" / "share" / "binnacle" / "binnacle.db").string();
}

bool valid_imo(const std::string& text) {
    std::string s = text;
    if (s.size() >= 3 && (s.substr(0, 3) == "IMO" || s.substr(0, 3) == "imo")) s = s.substr(3);
    while (!s.empty() && s.front() == ' ') s.erase(s.begin());
    if (s.size() != 7 || !std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; })) return false;
    int sum = 0;
    for (int i = 0; i < 6; ++i) sum += (s[static_cast<std::size_t>(i)] - '0') * (7 - i);
    return sum % 10 == s[6] - '0';
}

std::string normalize_imo(const std::string& text) {
    if (!valid_imo(text))
        throw InputError(fmt::format("\"{}\" is not a valid IMO number (seven digits whose check digit, the last, is "
                                     "the last digit of 7·d1 + 6·d2 + 5·d3 + 4·d4 + 3·d5 + 2·d6)",
                                     text.substr(0, 40)),
                         {}, 0, "imo");
    return text.substr(text.size() - 7);
}

std::string to_string(CompassRole r) {
    switch (r) {
        case CompassRole::standard: return "standard";
        case CompassRole::steering: return "steering";
        case CompassRole::spare: return "spare";
    }
    return "standard";
}

CompassRole compass_role_from(const std::string& t) {
    if (t == "standard") return CompassRole::standard;
    if (t == "steering") return CompassRole::steering;
    if (t == "spare") return CompassRole::spare;
    throw InputError(fmt::format("\"{}\" is not a compass role (standard, steering or spare)", t.substr(0, 40)), {}, 0,
                     "role");
}

long days_from_iso_date(const std::string& text, const std::string& field) {
    int y = 0;
    unsigned m = 0, d = 0;
    char tail = 0;
    // The record's reading since its first version, kept as it is: sscanf's %2u also takes " 1" or "+1" for
    // a month or a day, which calendar::parse_iso_date (four and two digits only) would refuse.
    if (text.size() != 10 || text[4] != '-' || text[7] != '-' ||
        std::sscanf(text.c_str(), "%4d-%2u-%2u%c", &y, &m, &d, &tail) != 3)
        throw InputError(fmt::format("\"{}\" is not a date (expected YYYY-MM-DD)", text.substr(0, 40)), {}, 0, field);
    if (calendar::date_problem(y, m, d) != calendar::DateProblem::none || y < 1900 || y > 2200)
        throw InputError(fmt::format("\"{}\" is not a valid calendar date", text), {}, 0, field);
    return static_cast<long>(calendar::days_from_civil(y, m, d).time_since_epoch().count());
}

std::string iso_date_from_days(long days) { return calendar::format_iso_date(calendar::civil_from_days(days)); }

namespace {

std::string now_utc() {
    const auto now = std::chrono::floor<std::chrono::milliseconds>(std::chrono::system_clock::now());
    const calendar::UtcFields f = calendar::utc_fields(now.time_since_epoch().count());
    return fmt::format("{}T{:02d}:{:02d}:{:02d}Z", calendar::format_iso_date(f.date), f.hour, f.minute, f.second);
}

mode_t current_umask() {
    // umask(2) can only be read by setting it; /proc/self/status shows it without a race.
    std::FILE* f = std::fopen("/proc/self/status", "r");
    unsigned mask = 022;
    if (f) {
        char line[256];
        while (std::fgets(line, sizeof line, f))
            if (std::sscanf(line, "Umask: %o", &mask) == 1) break;
        std::fclose(f);
    }
    return static_cast<mode_t>(mask);
}

std::string new_uid() {
    std::random_device rd;
    std::uniform_int_distribution<std::uint64_t> u;
    return fmt::format("{:016x}{:016x}", u(rd), u(rd));
}

/// Text checks shared by every stored string: valid UTF-8, no NUL or other control character except tab
/// and newline (in notes), no bidirectional control (it would show the text in another order than the one
/// stored: a name that lies), at most `max` bytes. The message shows the character escaped.
void check_text(const std::string& s, const char* field, std::size_t max, bool multiline) {
    if (s.size() > max)
        throw InputError(fmt::format("{} bytes is too long (at most {})", s.size(), max), {}, 0, field);
    const auto bad = find_unsafe_character(s, multiline);
    if (!bad) return;
    std::string why = fmt::format("contains {} ({}) at byte {}", bad->kind, bad->escape, bad->offset + 1);
    if (bad->kind == "a bidirectional control") why += ": it would show the text in another order than the one stored";
    throw InputError(why, {}, 0, field);
}
constexpr std::size_t max_name = 200, max_text = 65536;

void check_finite(double v, const char* field) {
    if (!std::isfinite(v)) throw InputError("must be a finite number", {}, 0, field);
}
void check_finite(const std::optional<double>& v, const char* field) {
    if (v) check_finite(*v, field);
}
void check_date(const std::string& d, const char* field) { (void)days_from_iso_date(d, field); }

}  // namespace

/// A savepoint: the statements between construction and release() stand or fall together, inside an
/// enclosing transaction or on their own.
class Savepoint {
public:
    Savepoint(sqlite3* db, const char* name) : db_(db), name_(name) {
        detail::exec(db_, fmt::format("SAVEPOINT {}", name_).c_str());
    }
    ~Savepoint() {
        if (!done_) {
            sqlite3_exec(db_, fmt::format("ROLLBACK TO {}", name_).c_str(), nullptr, nullptr, nullptr);
            sqlite3_exec(db_, fmt::format("RELEASE {}", name_).c_str(), nullptr, nullptr, nullptr);
        }
    }
    void release() {
        detail::exec(db_, fmt::format("RELEASE {}", name_).c_str());
        done_ = true;
    }
    Savepoint(const Savepoint&) = delete;
    Savepoint& operator=(const Savepoint&) = delete;

private:
    sqlite3* db_;
    const char* name_;  // a constant of the program
    bool done_ = false;
};

// ---------------------------------------------------------------------------------------------------
// Opening, checking and migrating.

struct Record::Impl {
    sqlite3* db = nullptr;
    int version = 0;          ///< schema version of the open file
    std::string pending_temp; ///< a new record being built under this name until its first commit
    int dir_lock = -1;        ///< the directory, flock()ed while a new record is pending: one creator at a time
    void close() {
        if (db) sqlite3_close_v2(db);
        db = nullptr;
    }
    void unlock() {
        if (dir_lock >= 0) ::close(dir_lock);  // releases the flock
        dir_lock = -1;
    }
    ~Impl() {
        close();
        if (!pending_temp.empty()) {
            ::unlink(pending_temp.c_str());
            ::unlink((pending_temp + "-journal").c_str());
        }
        unlock();
    }
};

namespace {
constexpr std::int64_t application_id = 0x42494E4E;  // "BINN"

int user_version(sqlite3* db) {
    Stmt s(db, "PRAGMA user_version");
    s.step();
    return static_cast<int>(s.int64(0));
}

void migrate_to(sqlite3* db, int version) {
    const char* scripts[] = {detail::record_schema_v1, detail::record_schema_v2};
    static_assert(sizeof(scripts) / sizeof(scripts[0]) == record_schema_version);
    detail::exec(db, "BEGIN IMMEDIATE");
    try {
        const int from = user_version(db);
        for (int v = from + 1; v <= version; ++v) {
            detail::exec(db, scripts[v - 1]);
            // The version is a constant of this program, not user input.
            detail::exec(db, fmt::format("PRAGMA user_version = {}", v).c_str());
        }
        detail::exec(db, fmt::format("PRAGMA application_id = {}", application_id).c_str());
        detail::exec(db, "COMMIT");
    } catch (...) {
        sqlite3_exec(db, "ROLLBACK", nullptr, nullptr, nullptr);
        throw;
    }
}

/// Opens and checks a record. `fresh`: a new, empty file of our own (no size check). It is put in WAL
/// mode at once, so that publishing it needs no change of its header: closing the last connection
/// checkpoints the WAL into the file and removes it, and the file is linked into place complete.
sqlite3* open_checked(const std::string& path, bool write, int migrate_version, bool fresh = false) {
    if (!fresh) {
        std::error_code ec;
        const auto size = std::filesystem::file_size(path, ec);
        if (!ec && size < 512)
            throw InputError(fmt::format("{} bytes: not a Binnacle record (too short to be a database; a record is "
                                         "never empty)",
                                         size),
                             path);
    }
    sqlite3* db = nullptr;
    const int flags = (write ? SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE : SQLITE_OPEN_READONLY) |
                      SQLITE_OPEN_FULLMUTEX;
    int rc = sqlite3_open_v2(path.c_str(), &db, flags, nullptr);
    auto bad = [&](const std::string& why) {
        sqlite3_close_v2(db);
        return InputError(why, path);
    };
    if (rc != SQLITE_OK) throw bad(fmt::format("cannot open the record: {}", db ? sqlite3_errmsg(db) : sqlite3_errstr(rc)));
    sqlite3_extended_result_codes(db, 1);
    sqlite3_busy_timeout(db, 10000);
    try {
        detail::exec(db, "PRAGMA foreign_keys = ON");
        // quick_check reads every page: it also tells a file that is not a database at all. Each statement
        // lives in its own block so that no read transaction is open when the journal mode is set.
        {
            Stmt q(db, "PRAGMA quick_check");
            std::string first;
            if (q.step()) first = q.text(0);
            if (first != "ok") {
                for (char& ch : first)
                    if (ch == '\n' || ch == '\r') ch = ' ';
                throw InputError(fmt::format("the record is damaged (SQLite's check says: {}); restore it from a backup "
                                             "or an export",
                                             first.substr(0, 200)),
                                 path);
            }
        }
        std::int64_t app = 0, tables = 0;
        {
            Stmt a(db, "PRAGMA application_id");
            a.step();
            app = a.int64(0);
        }
        {
            Stmt t(db, "SELECT count(*) FROM sqlite_schema");
            t.step();
            tables = t.int64(0);
        }
        const int version = user_version(db);
        if (app != application_id && !(app == 0 && version == 0 && tables == 0))
            throw InputError("this SQLite file is not a Binnacle record", path);
        if (version > record_schema_version)
            throw InputError(fmt::format("the record has schema version {}, newer than this binnacle understands ({}): "
                                         "upgrade binnacle",
                                         version, record_schema_version),
                             path);
        if (write) {
            detail::exec(db, "PRAGMA journal_mode = WAL");
            detail::exec(db, "PRAGMA synchronous = FULL");
            if (version < migrate_version) migrate_to(db, migrate_version);
        } else if (version == 0) {
            sqlite3_close_v2(db);
            return nullptr;  // an empty file: an empty record
        }
    } catch (const SqliteError& e) {
        sqlite3_close_v2(db);
        if (e.code() == SQLITE_NOTADB || (e.code() & 0xFF) == SQLITE_CORRUPT)
            throw InputError(fmt::format("not a sound Binnacle record: {}", e.what()), path);
        throw InputError(fmt::format("cannot use the record: {}", e.what()), path);
    } catch (const InputError&) {
        sqlite3_close_v2(db);
        throw;
    }
    return db;
}
}  // namespace

void create_record_at_schema(const std::string& path, int version) {
    if (version < 1 || version > record_schema_version)
        throw InputError(fmt::format("no schema version {}", version), path);
    if (std::filesystem::exists(path)) throw InputError("exists already", path);
    sqlite3* db = open_checked(path, true, version);
    sqlite3_close_v2(db);
}

Record::Record(const std::string& path, Mode mode) : path_(path), impl_(std::make_unique<Impl>()) {
    if (path.empty()) throw InputError("no record file given", "--db");
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) throw InputError("is a directory, not a record file", path);
    if (mode == Mode::read_only) {
        if (!std::filesystem::exists(path, ec)) return;  // an empty record, nothing created
        impl_->db = open_checked(path, false, 0);
        impl_->version = impl_->db ? user_version(impl_->db) : 0;
        return;
    }
    if (std::filesystem::exists(path, ec)) {
        impl_->db = open_checked(path, true, record_schema_version);
        impl_->version = user_version(impl_->db);
        return;
    }
    // A new record is built under a temporary name beside the target and published (hard-linked into
    // place) only when its first transaction commits: a refused command, or a kill, never leaves a
    // record behind, let alone an empty one.
    const auto target = std::filesystem::path(path);
    const auto parent = target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
    std::filesystem::create_directories(parent, ec);
    if (ec) throw InputError(fmt::format("cannot create the directory {}: {}", parent.string(), ec.message()), path);
    // Creators of the same new record take turns: the loser of the race finds the record made and opens
    // it like any other.
    impl_->dir_lock = ::open(parent.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (impl_->dir_lock < 0 || ::flock(impl_->dir_lock, LOCK_EX) != 0)
        throw InputError(fmt::format("cannot lock the directory {}: {}", parent.string(), std::strerror(errno)), path);
    if (std::filesystem::exists(path, ec)) {
        impl_->unlock();
        impl_->db = open_checked(path, true, record_schema_version);
        impl_->version = user_version(impl_->db);
        return;
    }
    std::string tmpl = (parent / ("." + target.filename().string() + ".new-XXXXXX")).string();
    const int fd = ::mkstemp(tmpl.data());
    if (fd < 0) throw InputError(fmt::format("cannot create a file in {}: {}", parent.string(), std::strerror(errno)), path);
    ::fchmod(fd, 0666 & ~current_umask());  // mkstemp makes 0600; a record gets the user's usual mode
    ::close(fd);
    impl_->pending_temp = tmpl;
    impl_->db = open_checked(tmpl, true, record_schema_version, true);
    impl_->version = user_version(impl_->db);
}

void Record::publish_pending() {
    const std::string temp = impl_->pending_temp;
    impl_->close();
    const int rc = ::link(temp.c_str(), path_.c_str());
    const int err = errno;
    ::unlink(temp.c_str());
    impl_->pending_temp.clear();
    impl_->unlock();
    if (rc != 0)
        throw std::runtime_error(fmt::format("{}: cannot create the record: {}{}", path_, std::strerror(err),
                                             err == EEXIST ? " (another program created it meanwhile: run the command "
                                                             "again)"
                                                           : ""));
    impl_->db = open_checked(path_, true, record_schema_version);
    impl_->version = user_version(impl_->db);
}

Record::~Record() = default;

int Record::schema_version() const { return impl_->db ? user_version(impl_->db) : 0; }

Record::Transaction::Transaction(Record& r) : r_(&r) {
    if (!r.impl_->db) throw InputError("the record is open read-only", r.path());
    detail::exec(r.impl_->db, "BEGIN IMMEDIATE");
}
Record::Transaction::~Transaction() {
    if (!done_) sqlite3_exec(r_->impl_->db, "ROLLBACK", nullptr, nullptr, nullptr);
}
void Record::Transaction::commit() {
    detail::exec(r_->impl_->db, "COMMIT");
    done_ = true;
    if (!r_->impl_->pending_temp.empty()) r_->publish_pending();
}

Record::Snapshot::Snapshot(const Record& r) : db_(r.impl_->db) {
    // A deferred transaction: the first read fixes the snapshot; nothing is locked for writers (WAL).
    if (db_ && sqlite3_get_autocommit(db_)) {
        detail::exec(db_, "BEGIN");
        open_ = true;
    }
}
Record::Snapshot::~Snapshot() {
    if (open_) sqlite3_exec(db_, "COMMIT", nullptr, nullptr, nullptr);
}

// ---------------------------------------------------------------------------------------------------
// Vessels and compasses.

namespace {
sqlite3* need(const std::unique_ptr<Record::Impl>& impl, const std::string& path) {
    if (!impl->db) throw InputError("the record is open read-only and empty", path);
    return impl->db;
}
}  // namespace

std::int64_t Record::add_vessel(const Vessel& v0) {
    Vessel v = v0;
    check_text(v.name, "name", max_name, false);
    if (v.name.empty()) throw InputError("a vessel needs a name", {}, 0, "name");
    if (!v.imo.empty()) v.imo = normalize_imo(v.imo);
    check_text(v.call_sign, "call_sign", 20, false);
    check_text(v.note, "note", max_text, true);
    sqlite3* db = need(impl_, path_);
    if (!v.imo.empty()) {
        Stmt q(db, "SELECT name FROM vessel WHERE imo = ?");
        q.bind(1, v.imo);
        if (q.step()) throw InputError(fmt::format("IMO {} is already in the record, as \"{}\"", v.imo, q.text(0)), {}, 0, "imo");
    } else {
        Stmt q(db, "SELECT count(*) FROM vessel WHERE name = ? AND imo IS NULL");
        q.bind(1, v.name);
        q.step();
        if (q.int64(0) > 0)
            throw InputError(fmt::format("a vessel named \"{}\" without an IMO number is already in the record",
                                         v.name.substr(0, 60)),
                             {}, 0, "name");
    }
    Stmt s(db, "INSERT INTO vessel (name, imo, call_sign, note, software_version, recorded_utc) VALUES (?,?,?,?,?,?)");
    s.bind(1, v.name);
    if (v.imo.empty()) s.bind_null(2);
    else s.bind(2, v.imo);
    s.bind(3, v.call_sign).bind(4, v.note).bind(5, version_string).bind(6, now_utc());
    s.run();
    return sqlite3_last_insert_rowid(db);
}

std::vector<Vessel> Record::vessels() const {
    std::vector<Vessel> out;
    if (!impl_->db) return out;
    Stmt s(impl_->db, "SELECT id, name, coalesce(imo, ''), call_sign, note FROM vessel ORDER BY id");
    while (s.step()) out.push_back({s.int64(0), s.text(1), s.text(2), s.text(3), s.text(4)});
    return out;
}

Vessel Record::find_vessel(const std::string& key) const {
    const auto all = vessels();
    std::vector<Vessel> hits;
    std::string k = key;
    if (!k.empty() && k[0] == '#') k = k.substr(1);
    const bool numeric = !k.empty() && k.size() < 7 && std::all_of(k.begin(), k.end(), [](char c) { return c >= '0' && c <= '9'; });
    for (const auto& v : all) {
        if (numeric && std::to_string(v.id) == k) return v;
        if ((valid_imo(key) && v.imo == key.substr(key.size() - 7)) || v.name == key) hits.push_back(v);
    }
    if (hits.size() == 1) return hits[0];
    if (hits.empty())
        throw InputError(all.empty() ? fmt::format("no vessel \"{}\": the record {} has no vessels yet (binnacle vessel add)",
                                                   key.substr(0, 60), path_)
                                     : fmt::format("no vessel \"{}\" in the record (binnacle vessel list)", key.substr(0, 60)),
                         "--vessel");
    throw InputError(fmt::format("\"{}\" names {} vessels: use the IMO number or #id", key.substr(0, 60), hits.size()),
                     "--vessel");
}

std::int64_t Record::add_compass(const Compass& c) {
    check_text(c.name, "name", max_name, false);
    if (c.name.empty()) throw InputError("a compass needs a name (e.g. standard)", {}, 0, "name");
    check_text(c.make, "make", max_name, false);
    check_text(c.serial, "serial", max_name, false);
    check_text(c.position, "position", max_name, false);
    sqlite3* db = need(impl_, path_);
    Stmt q(db, "SELECT count(*) FROM compass WHERE vessel_id = ? AND name = ?");
    q.bind(1, c.vessel_id).bind(2, c.name);
    q.step();
    if (q.int64(0) > 0) throw InputError(fmt::format("this vessel already has a compass \"{}\"", c.name.substr(0, 60)), {}, 0, "name");
    Stmt s(db, "INSERT INTO compass (vessel_id, name, role, make, serial, position, software_version, recorded_utc) "
               "VALUES (?,?,?,?,?,?,?,?)");
    s.bind(1, c.vessel_id).bind(2, c.name).bind(3, to_string(c.role)).bind(4, c.make).bind(5, c.serial);
    s.bind(6, c.position).bind(7, version_string).bind(8, now_utc());
    s.run();
    return sqlite3_last_insert_rowid(db);
}

std::vector<Compass> Record::compasses(std::int64_t vessel_id) const {
    std::vector<Compass> out;
    if (!impl_->db) return out;
    Stmt s(impl_->db, "SELECT id, vessel_id, name, role, make, serial, position FROM compass WHERE vessel_id = ? ORDER BY id");
    s.bind(1, vessel_id);
    while (s.step()) {
        Compass c;
        c.id = s.int64(0);
        c.vessel_id = s.int64(1);
        c.name = s.text(2);
        c.role = compass_role_from(s.text(3));
        c.make = s.text(4);
        c.serial = s.text(5);
        c.position = s.text(6);
        out.push_back(c);
    }
    return out;
}

Compass Record::find_compass(std::int64_t vessel_id, const std::string& key) const {
    const auto all = compasses(vessel_id);
    if (all.empty()) throw InputError("the vessel has no compass yet (binnacle compass add)", "--compass");
    if (key.empty()) {
        if (all.size() == 1) return all[0];
        for (const auto& c : all)
            if (c.role == CompassRole::standard) return c;
        throw InputError("the vessel has several compasses: say which with --compass", "--compass");
    }
    std::string k = key;
    if (!k.empty() && k[0] == '#') k = k.substr(1);
    for (const auto& c : all)
        if (c.name == key || std::to_string(c.id) == k) return c;
    throw InputError(fmt::format("the vessel has no compass \"{}\" (binnacle compass list)", key.substr(0, 60)), "--compass");
}

// ---------------------------------------------------------------------------------------------------
// Adjustments and actualizations.

namespace {
/// "YYYY-MM-DDTHH:MM:SSZ", as now_utc() writes it (imports are checked against it).
void check_stamp(const std::string& software_version, const std::string& recorded_utc) {
    if (!software_version.empty()) check_text(software_version, "software_version", 40, false);
    if (recorded_utc.empty()) return;
    int h = 0, m = 0, sec = 0;
    char tail = 0;
    if (recorded_utc.size() != 20 || recorded_utc[10] != 'T' || recorded_utc[19] != 'Z' ||
        std::sscanf(recorded_utc.c_str() + 11, "%2d:%2d:%2d%c", &h, &m, &sec, &tail) != 4 || tail != 'Z' || h > 23 ||
        m > 59 || sec > 60)
        throw InputError("must be a UTC time YYYY-MM-DDTHH:MM:SSZ", {}, 0, "recorded_utc");
    check_date(recorded_utc.substr(0, 10), "recorded_utc");
}

void validate(const Adjustment& a) {
    check_stamp(a.software_version, a.recorded_utc);
    check_date(a.date, "date");
    check_text(a.place, "place", max_name, false);
    check_text(a.adjuster, "adjuster", max_name, false);
    check_text(a.correctors_text, "correctors", max_text, true);
    check_text(a.note, "note", max_text, true);
    check_text(a.source, "source", max_text, false);
    if (a.latitude && !(std::fabs(*a.latitude) <= 90.0)) throw InputError("must be within ±90°", {}, 0, "latitude");
    if (a.longitude && !(std::fabs(*a.longitude) <= 180.0)) throw InputError("must be within ±180°", {}, 0, "longitude");
    for (const auto& [v, f] : {std::pair{a.H_nT, "H_nT"}, std::pair{a.Z_nT, "Z_nT"}, std::pair{a.se_A, "se_A"},
                              std::pair{a.se_B, "se_B"}, std::pair{a.se_C, "se_C"}, std::pair{a.se_D, "se_D"},
                              std::pair{a.se_E, "se_E"}, std::pair{a.lambda, "lambda"},
                              std::pair{a.lambda_mean, "lambda_mean"}, std::pair{a.lambda_se, "lambda_se"},
                              std::pair{a.sigma, "sigma"}})
        check_finite(v, f);
    for (const auto& [v, f] : {std::pair{a.A, "A"}, std::pair{a.B, "B"}, std::pair{a.C, "C"}, std::pair{a.D, "D"},
                              std::pair{a.E, "E"}, std::pair{a.M, "M"}, std::pair{a.N, "N"}, std::pair{a.U, "U"},
                              std::pair{a.V, "V"}, std::pair{a.residual_rms, "residual_rms"}})
        check_finite(v, f);
    if (a.lambda && !(*a.lambda > 0.0)) throw InputError("must be positive", {}, 0, "lambda");
    if (a.observations.empty()) throw InputError("an adjustment needs its observations", {}, 0, "observations");
    if (a.observations.size() > 100000) throw InputError("too many observations", {}, 0, "observations");
    for (const auto& o : a.observations) {
        check_finite(o.compass_course, "compass_course");
        check_finite(o.deviation, "deviation");
        check_finite(o.hk_ratio, "hk_ratio");
        check_finite(o.fitted, "fitted");
        check_finite(o.residual, "residual");
        check_text(o.source, "source", max_name, false);
        check_text(o.note, "note", max_text, true);
    }
    for (const auto& c : a.correctors) {
        check_text(c.kind, "kind", max_name, false);
        if (c.kind.empty()) throw InputError("a corrector needs its kind", {}, 0, "kind");
        check_text(c.side, "side", max_name, false);
        check_text(c.position, "position", max_name, false);
        check_text(c.note, "note", max_text, true);
    }
}

void validate(const Actualization& a) {
    check_stamp(a.software_version, a.recorded_utc);
    check_date(a.date, "date");
    if (a.latitude && !(std::fabs(*a.latitude) <= 90.0)) throw InputError("must be within ±90°", {}, 0, "latitude");
    if (a.longitude && !(std::fabs(*a.longitude) <= 180.0)) throw InputError("must be within ±180°", {}, 0, "longitude");
    for (const auto& [v, f] :
         {std::pair{a.compass_course, "compass_course"}, std::pair{a.deviation, "deviation"},
          std::pair{a.hk_ratio, "hk_ratio"}, std::pair{a.m_hk, "m_hk"}, std::pair{a.m_h, "m_h"},
          std::pair{a.lambda, "lambda"}, std::pair{a.B, "B"}, std::pair{a.C, "C"}, std::pair{a.dB, "dB"},
          std::pair{a.dC, "dC"}, std::pair{a.B_simplified, "B_simplified"}, std::pair{a.C_simplified, "C_simplified"},
          std::pair{a.target_reading, "target_reading"}, std::pair{a.target_hk_ratio, "target_hk_ratio"}})
        check_finite(v, f);
    check_finite(a.m_dB, "m_dB");
    check_finite(a.m_dC, "m_dC");
    for (const auto& [t, f] : {std::pair{&a.deviation_source, "deviation_source"}, std::pair{&a.hk_method, "hk_method"},
                              std::pair{&a.observer, "observer"}})
        check_text(*t, f, max_name, false);
    check_text(a.hk_detail, "hk_detail", max_text, false);
    check_text(a.corrector_moves, "corrector_moves", max_text, true);
    check_text(a.note, "note", max_text, true);
}

constexpr const char* adjustment_columns =
    "id, uid, compass_id, date, place, latitude, longitude, adjuster, h_nt, z_nt, a, b, c, d, e, se_a, se_b, se_c, "
    "se_d, se_e, lambda, lambda_mean, lambda_se, m, n, u, v, residual_rms, sigma, correctors_text, note, source, "
    "software_version, recorded_utc";

Adjustment read_adjustment(const Stmt& s) {
    Adjustment a;
    int i = 0;
    a.id = s.int64(i++);
    a.uid = s.text(i++);
    a.compass_id = s.int64(i++);
    a.date = s.text(i++);
    a.place = s.text(i++);
    a.latitude = s.opt_real(i++);
    a.longitude = s.opt_real(i++);
    a.adjuster = s.text(i++);
    a.H_nT = s.opt_real(i++);
    a.Z_nT = s.opt_real(i++);
    a.A = s.real(i++), a.B = s.real(i++), a.C = s.real(i++), a.D = s.real(i++), a.E = s.real(i++);
    a.se_A = s.opt_real(i++), a.se_B = s.opt_real(i++), a.se_C = s.opt_real(i++), a.se_D = s.opt_real(i++),
    a.se_E = s.opt_real(i++);
    a.lambda = s.opt_real(i++), a.lambda_mean = s.opt_real(i++), a.lambda_se = s.opt_real(i++);
    a.M = s.real(i++), a.N = s.real(i++), a.U = s.real(i++), a.V = s.real(i++);
    a.residual_rms = s.real(i++);
    a.sigma = s.opt_real(i++);
    a.correctors_text = s.text(i++);
    a.note = s.text(i++);
    a.source = s.text(i++);
    a.software_version = s.text(i++);
    a.recorded_utc = s.text(i++);
    return a;
}

void load_details(sqlite3* db, int version, Adjustment& a) {
    Stmt o(db, "SELECT compass_course, deviation, hk_ratio, source, note, fitted, residual FROM observation "
               "WHERE adjustment_id = ? ORDER BY seq");
    o.bind(1, a.id);
    while (o.step()) a.observations.push_back({o.real(0), o.real(1), o.opt_real(2), o.text(3), o.text(4), o.real(5), o.real(6)});
    if (version < 2) return;  // version 1 kept the corrector state as free text only
    Stmt c(db, "SELECT kind, count, side, position, note FROM corrector WHERE adjustment_id = ? ORDER BY seq");
    c.bind(1, a.id);
    while (c.step()) a.correctors.push_back({c.text(0), c.opt_int(1), c.text(2), c.text(3), c.text(4)});
}

constexpr const char* actualization_columns =
    "id, uid, compass_id, adjustment_uid, date, latitude, longitude, compass_course, deviation, deviation_source, "
    "hk_method, hk_detail, hk_ratio, m_hk, m_h, lambda, b, c, db, dc, b_simplified, c_simplified, target_reading, "
    "target_hk_ratio, m_db, m_dc, observer, corrector_moves, note, software_version, recorded_utc";

Actualization read_actualization(const Stmt& s) {
    Actualization a;
    int i = 0;
    a.id = s.int64(i++);
    a.uid = s.text(i++);
    a.compass_id = s.int64(i++);
    a.adjustment_uid = s.text(i++);
    a.date = s.text(i++);
    a.latitude = s.opt_real(i++);
    a.longitude = s.opt_real(i++);
    a.compass_course = s.real(i++);
    a.deviation = s.real(i++);
    a.deviation_source = s.text(i++);
    a.hk_method = s.text(i++);
    a.hk_detail = s.text(i++);
    a.hk_ratio = s.real(i++);
    a.m_hk = s.real(i++);
    a.m_h = s.real(i++);
    a.lambda = s.real(i++);
    a.B = s.real(i++), a.C = s.real(i++), a.dB = s.real(i++), a.dC = s.real(i++);
    a.B_simplified = s.real(i++), a.C_simplified = s.real(i++);
    a.target_reading = s.real(i++);
    a.target_hk_ratio = s.real(i++);
    a.m_dB = s.opt_real(i++);
    a.m_dC = s.opt_real(i++);
    a.observer = s.text(i++);
    a.corrector_moves = s.text(i++);
    a.note = s.text(i++);
    a.software_version = s.text(i++);
    a.recorded_utc = s.text(i++);
    return a;
}
}  // namespace

std::int64_t Record::add_adjustment(Adjustment a) {
    validate(a);
    sqlite3* db = need(impl_, path_);
    if (a.uid.empty()) a.uid = new_uid();
    if (a.software_version.empty()) a.software_version = version_string;
    if (a.recorded_utc.empty()) a.recorded_utc = now_utc();
    Savepoint sp(db, "add_adjustment");
    Stmt s(db, fmt::format("INSERT INTO adjustment (uid, compass_id, date, place, latitude, longitude, adjuster, h_nt, "
                           "z_nt, a, b, c, d, e, se_a, se_b, se_c, se_d, se_e, lambda, lambda_mean, lambda_se, m, n, u, "
                           "v, residual_rms, sigma, correctors_text, note, source, observation_count, software_version, "
                           "recorded_utc) VALUES ({})",
                           "?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?"));
    s.add(a.uid).add(a.compass_id).add(a.date).add(a.place).add(a.latitude);
    s.add(a.longitude).add(a.adjuster).add(a.H_nT).add(a.Z_nT);
    s.add(a.A).add(a.B).add(a.C).add(a.D).add(a.E);
    s.add(a.se_A).add(a.se_B).add(a.se_C).add(a.se_D).add(a.se_E);
    s.add(a.lambda).add(a.lambda_mean).add(a.lambda_se);
    s.add(a.M).add(a.N).add(a.U).add(a.V).add(a.residual_rms).add(a.sigma);
    s.add(a.correctors_text).add(a.note).add(a.source);
    s.add(static_cast<std::int64_t>(a.observations.size())).add(a.software_version).add(a.recorded_utc);
    s.run();
    const std::int64_t id = sqlite3_last_insert_rowid(db);
    Stmt o(db, "INSERT INTO observation (adjustment_id, seq, compass_course, deviation, hk_ratio, source, note, fitted, "
               "residual) VALUES (?,?,?,?,?,?,?,?,?)");
    for (std::size_t k = 0; k < a.observations.size(); ++k) {
        const auto& ob = a.observations[k];
        o.reset();
        o.bind(1, id).bind(2, static_cast<std::int64_t>(k)).bind(3, ob.compass_course).bind(4, ob.deviation);
        o.bind(5, ob.hk_ratio).bind(6, ob.source).bind(7, ob.note).bind(8, ob.fitted).bind(9, ob.residual);
        o.run();
    }
    Stmt c(db, "INSERT INTO corrector (adjustment_id, seq, kind, count, side, position, note) VALUES (?,?,?,?,?,?,?)");
    for (std::size_t k = 0; k < a.correctors.size(); ++k) {
        const auto& cs = a.correctors[k];
        c.reset();
        c.bind(1, id).bind(2, static_cast<std::int64_t>(k)).bind(3, cs.kind).bind(4, cs.count).bind(5, cs.side);
        c.bind(6, cs.position).bind(7, cs.note);
        c.run();
    }
    sp.release();
    return id;
}

std::vector<Adjustment> Record::adjustments(std::int64_t compass_id) const {
    std::vector<Adjustment> out;
    if (!impl_->db) return out;
    Stmt s(impl_->db, fmt::format("SELECT {} FROM adjustment WHERE compass_id = ? ORDER BY date, id", adjustment_columns));
    s.bind(1, compass_id);
    while (s.step()) out.push_back(read_adjustment(s));
    for (auto& a : out) load_details(impl_->db, impl_->version, a);
    return out;
}

std::optional<Adjustment> Record::latest_adjustment(std::int64_t compass_id) const {
    if (!impl_->db) return std::nullopt;
    Stmt s(impl_->db,
           fmt::format("SELECT {} FROM adjustment WHERE compass_id = ? ORDER BY date DESC, id DESC LIMIT 1", adjustment_columns));
    s.bind(1, compass_id);
    if (!s.step()) return std::nullopt;
    Adjustment a = read_adjustment(s);
    load_details(impl_->db, impl_->version, a);
    return a;
}

std::int64_t Record::add_actualization(Actualization a) {
    validate(a);
    sqlite3* db = need(impl_, path_);
    if (a.uid.empty()) a.uid = new_uid();
    if (a.software_version.empty()) a.software_version = version_string;
    if (a.recorded_utc.empty()) a.recorded_utc = now_utc();
    Savepoint sp(db, "add_actualization");
    {
        Stmt q(db, "SELECT compass_id, date FROM adjustment WHERE uid = ?");
        q.bind(1, a.adjustment_uid);
        if (!q.step()) throw InputError("the actualization names a full adjustment that is not in the record", {}, 0, "adjustment_uid");
        if (q.int64(0) != a.compass_id)
            throw InputError("the actualization's full adjustment belongs to another compass", {}, 0, "adjustment_uid");
        if (a.date < q.text(1))
            throw InputError(fmt::format("the actualization ({}) is dated before its full adjustment ({})", a.date, q.text(1)),
                             {}, 0, "date");
    }
    Stmt s(db, fmt::format("INSERT INTO actualization (uid, compass_id, adjustment_uid, date, latitude, longitude, "
                           "compass_course, deviation, deviation_source, hk_method, hk_detail, hk_ratio, m_hk, m_h, "
                           "lambda, b, c, db, dc, b_simplified, c_simplified, target_reading, target_hk_ratio, m_db, "
                           "m_dc, observer, corrector_moves, note, software_version, recorded_utc) VALUES ({})",
                           "?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?"));
    s.add(a.uid).add(a.compass_id).add(a.adjustment_uid).add(a.date).add(a.latitude);
    s.add(a.longitude).add(a.compass_course).add(a.deviation).add(a.deviation_source);
    s.add(a.hk_method).add(a.hk_detail).add(a.hk_ratio).add(a.m_hk).add(a.m_h);
    s.add(a.lambda).add(a.B).add(a.C).add(a.dB).add(a.dC).add(a.B_simplified);
    s.add(a.C_simplified).add(a.target_reading).add(a.target_hk_ratio).add(a.m_dB);
    s.add(a.m_dC).add(a.observer).add(a.corrector_moves).add(a.note);
    s.add(a.software_version).add(a.recorded_utc);
    s.run();
    const std::int64_t id = sqlite3_last_insert_rowid(db);
    sp.release();
    return id;
}

std::vector<Actualization> Record::actualizations(std::int64_t compass_id) const {
    std::vector<Actualization> out;
    if (!impl_->db) return out;
    Stmt s(impl_->db, fmt::format("SELECT {} FROM actualization WHERE compass_id = ? ORDER BY date, id", actualization_columns));
    s.bind(1, compass_id);
    while (s.step()) out.push_back(read_actualization(s));
    return out;
}

// ---------------------------------------------------------------------------------------------------
// Validity.

std::vector<CompassStatus> record_status(const Record& r, std::int64_t vessel_id, const StatusOptions& o) {
    std::vector<CompassStatus> out;
    constexpr double year = calendar::mean_year_days;
    for (const Compass& c : r.compasses(vessel_id)) {
        CompassStatus st;
        st.compass = c;
        st.last_adjustment = r.latest_adjustment(c.id);
        if (!st.last_adjustment) {
            st.state = "no table";
            st.warnings.push_back("no full adjustment recorded: swing the ship and record it (binnacle swing record)");
            out.push_back(st);
            continue;
        }
        Adjustment& adj = *st.last_adjustment;
        adj.observations.clear();
        const long adj_day = days_from_iso_date(adj.date, "date");
        st.adjustment_age_years = static_cast<double>(o.today_days - adj_day) / year;
        for (const auto& a : r.actualizations(c.id))
            if (a.adjustment_uid == adj.uid) st.last_actualization = a;
        long check_day = adj_day;
        if (st.last_actualization) {
            const long act_day = days_from_iso_date(st.last_actualization->date, "date");
            st.actualization_age_years = static_cast<double>(o.today_days - act_day) / year;
            check_day = std::max(check_day, act_day);
        }
        const auto days = [&](double years) { return static_cast<long>(std::floor(years * year)); };
        const long full_due = adj_day + days(std::min(o.adjustment_period_years, o.max_prolongation_years));
        const long valid_until = std::min(check_day + days(o.actualization_period_years), full_due);
        st.valid_until = iso_date_from_days(valid_until);
        if (o.today_days > full_due) {
            st.state = "full adjustment due";
            st.warnings.push_back(fmt::format("the full adjustment of {} is {:.1f} years old: a full adjustment was due "
                                              "on {}",
                                              adj.date, *st.adjustment_age_years, iso_date_from_days(full_due)));
        } else if (o.today_days > valid_until) {
            st.state = "actualization due";
            st.warnings.push_back(fmt::format("the table ran out on {}: actualize it on one course (binnacle actualize) "
                                              "or swing the ship",
                                              st.valid_until));
        } else {
            st.state = st.last_actualization ? "prolonged" : "valid";
            if (valid_until - o.today_days <= 30)
                st.warnings.push_back(fmt::format("the table runs out in {} days ({})", valid_until - o.today_days,
                                                  st.valid_until));
        }
        if (!adj.lambda)
            st.warnings.push_back("no λ in the full adjustment (no H_k/H observed): the single-course method needs it");
        if (st.last_actualization) {
            const auto& a = *st.last_actualization;
            const double drift = std::max(std::fabs(a.dB), std::fabs(a.dC));
            if (drift > o.drift_limit_deg)
                st.warnings.push_back(fmt::format("B or C had drifted by {:.1f}° at the last actualization ({}), more than "
                                                  "the {:g}° limit: watch this compass; a full adjustment may be due",
                                                  drift, a.date, o.drift_limit_deg));
            const double acc = std::max(a.m_dB.value_or(0.0), a.m_dC.value_or(0.0));
            if (acc > o.accuracy_limit_deg)
                st.warnings.push_back(fmt::format("the last actualization ({}) was accurate to only {:.2f}°, worse than "
                                                  "the {:g}° limit",
                                                  a.date, acc, o.accuracy_limit_deg));
            if (!a.m_dB)
                st.warnings.push_back("the last actualization has no stated accuracy (no uncertainties were given)");
        }
        out.push_back(st);
    }
    return out;
}

}  // namespace binnacle
