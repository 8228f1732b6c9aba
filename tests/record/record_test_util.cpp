#include "record_test_util.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <random>
#include <stdexcept>
#include <system_error>
#include <thread>

#ifndef BINNACLE_EXE
#error "BINNACLE_EXE (the path of the binnacle executable) must be defined by the build"
#endif
#ifndef BINNACLE_RECORD_WRITER
#error "BINNACLE_RECORD_WRITER (the path of the test writer) must be defined by the build"
#endif
#ifndef BINNACLE_EXAMPLES_DIR
#error "BINNACLE_EXAMPLES_DIR must be defined by the build"
#endif

extern char** environ;

namespace binnacle::rectest {

const std::string& exe_path() {
    static const std::string p = BINNACLE_EXE;
    return p;
}
const std::string& writer_path() {
    static const std::string p = BINNACLE_RECORD_WRITER;
    return p;
}
fs::path examples_dir() { return fs::path(BINNACLE_EXAMPLES_DIR); }

bool sanitized_build() {
#if defined(__SANITIZE_ADDRESS__)
    return true;
#else
    return false;
#endif
}

// ---- processes --------------------------------------------------------------------------------

Child::Child(const std::vector<std::string>& argv, const fs::path& cwd, const fs::path& home, const EnvChanges& env)
    : argv_(argv) {
    std::map<std::string, std::string> vars;
    for (char** e = environ; e && *e; ++e) {
        const std::string kv = *e;
        const auto eq = kv.find('=');
        if (eq != std::string::npos) vars[kv.substr(0, eq)] = kv.substr(eq + 1);
    }
    vars.erase("BINNACLE_DB");
    vars.erase("XDG_DATA_HOME");
    vars["HOME"] = home.string();
    for (const auto& [k, v] : env) {
        if (v) vars[k] = *v;
        else vars.erase(k);
    }
    system::ProcessOptions o;
    o.cwd = cwd.string();
    o.environment.emplace();
    for (const auto& [k, v] : vars) o.environment->push_back(k + "=" + v);
    child_ = std::make_unique<system::ChildProcess>(argv, o);
}

Child::~Child() = default;

pid_t Child::pid() const { return child_->pid(); }

const std::string& Child::out_so_far() const { return child_->out(); }

void Child::pump(int ms) {
    if (!child_->pump(std::chrono::milliseconds(ms)) && ms > 0) std::this_thread::sleep_for(std::chrono::milliseconds(ms));
}

void Child::run_for(double ms) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::microseconds(static_cast<long>(ms * 1000.0));
    for (;;) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - std::chrono::steady_clock::now());
        if (left.count() <= 0) break;
        pump(static_cast<int>(left.count()));
    }
    // The last fraction of a millisecond.
    const auto rest = until - std::chrono::steady_clock::now();
    if (rest.count() > 0) std::this_thread::sleep_for(rest);
}

void Child::signal(int sig) { child_->signal(sig); }

ProcResult Child::wait(int timeout_s) {
    return ProcResult(argv_, child_->wait(std::chrono::seconds(timeout_s)));
}

ProcResult run_process(const std::vector<std::string>& argv, const fs::path& cwd, const fs::path& home,
                       const EnvChanges& env, int timeout_s) {
    Child c(argv, cwd, home, env);
    return c.wait(timeout_s);
}

std::string slurp(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

::testing::AssertionResult file_holds(const fs::path& p, const std::string& bytes) {
    const std::string now = slurp(p);
    if (now == bytes) return ::testing::AssertionSuccess();
    std::size_t i = 0;
    while (i < now.size() && i < bytes.size() && now[i] == bytes[i]) ++i;
    return ::testing::AssertionFailure() << p.string() << " changed: " << bytes.size() << " bytes before, "
                                         << now.size() << " now, first difference at byte " << i;
}

void spit(const fs::path& p, const std::string& bytes) {
    std::ofstream f(p, std::ios::binary | std::ios::trunc);
    f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!f) throw std::runtime_error("cannot write " + p.string());
}

std::size_t count_lines(const std::string& s) { return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n')); }

// ---- raw SQLite ---------------------------------------------------------------------------------

RawDb::RawDb(const fs::path& p, bool write) {
    const int flags = write ? SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE : SQLITE_OPEN_READONLY;
    if (sqlite3_open_v2(p.string().c_str(), &db_, flags, nullptr) != SQLITE_OK) {
        const std::string msg = db_ ? sqlite3_errmsg(db_) : "out of memory";
        sqlite3_close_v2(db_);
        db_ = nullptr;
        throw std::runtime_error("raw open of " + p.string() + ": " + msg);
    }
    sqlite3_busy_timeout(db_, 10000);
}

RawDb::~RawDb() {
    if (db_) sqlite3_close_v2(db_);
}

void RawDb::exec(const std::string& sql) {
    char* err = nullptr;
    if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
        const std::string msg = err ? err : sqlite3_errmsg(db_);
        sqlite3_free(err);
        throw std::runtime_error("raw exec: " + msg + " in: " + sql.substr(0, 200));
    }
}

std::vector<std::vector<std::string>> RawDb::rows(const std::string& sql) {
    sqlite3_stmt* st = nullptr;
    if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &st, nullptr) != SQLITE_OK)
        throw std::runtime_error(std::string("raw prepare: ") + sqlite3_errmsg(db_) + " in: " + sql.substr(0, 200));
    std::vector<std::vector<std::string>> out;
    int rc = 0;
    while ((rc = sqlite3_step(st)) == SQLITE_ROW) {
        std::vector<std::string> row;
        for (int i = 0; i < sqlite3_column_count(st); ++i) {
            const auto* t = reinterpret_cast<const char*>(sqlite3_column_text(st, i));
            row.push_back(sqlite3_column_type(st, i) == SQLITE_NULL
                              ? std::string("NULL")
                              : std::string(t, static_cast<std::size_t>(sqlite3_column_bytes(st, i))));
        }
        out.push_back(std::move(row));
    }
    const std::string msg = sqlite3_errmsg(db_);
    sqlite3_finalize(st);
    if (rc != SQLITE_DONE) throw std::runtime_error("raw step: " + msg + " in: " + sql.substr(0, 200));
    return out;
}

std::int64_t RawDb::scalar(const std::string& sql) {
    const auto r = rows(sql);
    if (r.empty() || r[0].empty() || r[0][0] == "NULL") throw std::runtime_error("raw scalar: no value from " + sql);
    return std::stoll(r[0][0]);
}

std::string RawDb::text(const std::string& sql) {
    const auto r = rows(sql);
    if (r.empty() || r[0].empty()) throw std::runtime_error("raw text: no value from " + sql);
    return r[0][0];
}

bool RawDb::has_table(const std::string& name) {
    sqlite3_stmt* st = nullptr;
    sqlite3_prepare_v2(db_, "SELECT count(*) FROM sqlite_schema WHERE type = 'table' AND name = ?", -1, &st, nullptr);
    sqlite3_bind_text(st, 1, name.c_str(), -1, SQLITE_TRANSIENT);
    bool found = false;
    if (sqlite3_step(st) == SQLITE_ROW) found = sqlite3_column_int64(st, 0) > 0;
    sqlite3_finalize(st);
    return found;
}

// ---- sample data --------------------------------------------------------------------------------

Adjustment sample_adjustment(std::int64_t compass_id, const std::string& date, int n, bool with_lambda, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> noise(-0.2, 0.2);
    Adjustment a;
    a.compass_id = compass_id;
    a.date = date;
    a.place = "Szczecin swinging ground";
    a.latitude = 53.43, a.longitude = 14.55;
    a.adjuster = "J. Kowalski";
    a.H_nT = 17500, a.Z_nT = 46000;
    a.A = 0.29, a.B = 1.02, a.C = -1.13, a.D = 1.28, a.E = 0.35;
    if (n > 5) a.se_A = 0.07, a.se_B = 0.1, a.se_C = 0.1, a.se_D = 0.1, a.se_E = 0.1, a.sigma = 0.2;
    if (with_lambda) a.lambda = 0.922, a.lambda_mean = 0.9215, a.lambda_se = 0.004;
    a.M = 0.5, a.N = 0.98, a.U = -0.3, a.V = 0.97;
    a.residual_rms = 0.13;
    a.source = "swing.csv";
    for (int i = 0; i < n; ++i) {
        RecordedObservation o;
        o.compass_course = std::fmod(360.0 * i / n, 360.0);
        o.deviation = 1.0 + noise(rng);
        if (with_lambda) o.hk_ratio = 0.92 + noise(rng) / 10;
        o.source = "leading line";
        o.fitted = o.deviation - 0.01;
        o.residual = 0.01;
        a.observations.push_back(o);
    }
    return a;
}

Actualization sample_actualization(std::int64_t compass_id, const std::string& adjustment_uid, const std::string& date,
                                   bool with_accuracy, double dB, double dC, double m) {
    Actualization t;
    t.compass_id = compass_id;
    t.adjustment_uid = adjustment_uid;
    t.date = date;
    t.compass_course = 45, t.deviation = 2.9;
    t.deviation_source = "leading line";
    t.hk_method = "ratio";
    t.hk_detail = "H_k/H 0.951 given";
    t.hk_ratio = 0.951;
    t.m_hk = 0.01, t.m_h = 0.01;
    t.lambda = 0.922;
    t.B = 1.02 + dB, t.C = -1.13 + dC, t.dB = dB, t.dC = dC;
    t.B_simplified = t.B + 0.01, t.C_simplified = t.C - 0.01;
    t.target_reading = 46.4, t.target_hk_ratio = 0.95;
    if (with_accuracy) t.m_dB = m, t.m_dC = m * 0.98;
    t.observer = "2/O";
    return t;
}

std::string api_export(const fs::path& db) {
    const Record r(db.string(), Record::Mode::read_only);
    return r.export_json();
}

json parse_json(const std::string& text, const std::string& what) {
    try {
        return json::parse(text);
    } catch (const json::exception& e) {
        ADD_FAILURE() << "not one JSON value (" << e.what() << "): " << what << "\n" << text.substr(0, 500);
        return nullptr;
    }
}

// ---- fixture --------------------------------------------------------------------------------------

void RecordTest::SetUp() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string tag = std::string(info->test_suite_name()) + "_" + info->name();
    for (char& c : tag)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    if (tag.size() > 60) tag.resize(60);
    std::string tmpl = "/tmp/binnacle_rec_" + tag + "_XXXXXX";
    ASSERT_NE(::mkdtemp(tmpl.data()), nullptr) << "mkdtemp: " << std::strerror(errno);
    dir_ = tmpl;
}

void RecordTest::TearDown() {
    std::error_code ec;
    if (!dir_.empty()) fs::remove_all(dir_, ec);
}

ProcResult RecordTest::bn(const std::vector<std::string>& args, const EnvChanges& env) const {
    std::vector<std::string> argv{exe_path()};
    argv.insert(argv.end(), args.begin(), args.end());
    ProcResult r = run_process(argv, dir_, dir_, env);
    EXPECT_FALSE(r.timed_out) << r.describe();
    EXPECT_TRUE(r.exited) << "crashed: " << r.describe();
    EXPECT_LT(r.exit_code, 128) << r.describe();
    EXPECT_EQ(r.err.find("Sanitizer"), std::string::npos) << r.describe();
    EXPECT_EQ(r.err.find("runtime error:"), std::string::npos) << r.describe();
    return r;
}

ProcResult RecordTest::bn_ok(const std::vector<std::string>& args, const EnvChanges& env) const {
    ProcResult r = bn(args, env);
    EXPECT_EQ(r.exit_code, 0) << r.describe();
    EXPECT_EQ(r.err, "") << r.describe();
    return r;
}

ProcResult RecordTest::bn_bad(const std::vector<std::string>& args, const EnvChanges& env) const {
    ProcResult r = bn(args, env);
    EXPECT_EQ(r.exit_code, 2) << r.describe();
    EXPECT_EQ(count_lines(r.err), 1u) << "expected one line on stderr: " << r.describe();
    EXPECT_EQ(r.err.rfind("binnacle: ", 0), 0u) << r.describe();
    EXPECT_TRUE(r.err.empty() || r.err.back() == '\n') << r.describe();
    return r;
}

std::string RecordTest::cli_export(const std::string& db_path) const {
    const ProcResult r = bn({"export", "--db", db_path});
    EXPECT_EQ(r.exit_code, 0) << r.describe();
    return r.out;
}

std::vector<std::string> RecordTest::listing() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

}  // namespace binnacle::rectest
