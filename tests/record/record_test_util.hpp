// Test helpers for the compass record: a fresh temporary directory per test, the real binnacle CLI
// run by the library's process runner (binnacle/system/process.hpp, no shell) with a clean environment, raw SQLite access for checks the API does not
// offer, and builders of plausible adjustments and actualizations.
#pragma once

#include <sqlite3.h>
#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "binnacle/record/record.hpp"
#include "binnacle/system/process.hpp"
#include "cli_harness.hpp"

namespace binnacle::rectest {

namespace fs = std::filesystem;
using json = nlohmann::json;

/// The CLI under test, the library-based writer used by the kill tests, and the examples directory.
const std::string& exe_path();
const std::string& writer_path();
fs::path examples_dir();

/// True in an AddressSanitizer build (slower: longer runs where a test needs enough work done).
bool sanitized_build();

// ---- processes --------------------------------------------------------------------------------

/// The CLI harness's result (tests/support/cli_harness.hpp): one result type for every spawner.
using ProcResult = clitest::RunResult;

/// Environment changes for a child: a value sets the variable, nullopt removes it. Every child gets
/// HOME set to `home` and BINNACLE_DB / XDG_DATA_HOME removed before these changes apply, so nothing
/// can reach the user's own record.
using EnvChanges = std::map<std::string, std::optional<std::string>>;

/// A started child process with its stdout and stderr captured through pipes; stdin is /dev/null.
class Child {
public:
    Child(const std::vector<std::string>& argv, const fs::path& cwd, const fs::path& home, const EnvChanges& env = {});
    ~Child();
    Child(const Child&) = delete;
    Child& operator=(const Child&) = delete;

    pid_t pid() const;
    /// Reads whatever output is available, waiting at most `ms` milliseconds.
    void pump(int ms);
    /// Sleeps `ms` milliseconds while keeping the pipes drained.
    void run_for(double ms);
    void signal(int sig);
    /// Drains the pipes to EOF (killing the child after `timeout_s`) and reaps it.
    ProcResult wait(int timeout_s = 120);
    const std::string& out_so_far() const;

private:
    std::vector<std::string> argv_;
    std::unique_ptr<system::ChildProcess> child_;
};

ProcResult run_process(const std::vector<std::string>& argv, const fs::path& cwd, const fs::path& home,
                       const EnvChanges& env = {}, int timeout_s = 120);

std::string slurp(const fs::path& p);
/// Success when the file holds exactly `bytes` (the message gives sizes and the first difference, not the bytes).
::testing::AssertionResult file_holds(const fs::path& p, const std::string& bytes);
void spit(const fs::path& p, const std::string& bytes);
std::size_t count_lines(const std::string& s);

// ---- raw SQLite ---------------------------------------------------------------------------------

/// A raw connection for checks beneath the API (quick_check, row counts, user_version).
class RawDb {
public:
    /// Read-only, or read-write (creating the file).
    explicit RawDb(const fs::path& p, bool write = false);
    ~RawDb();
    RawDb(const RawDb&) = delete;
    RawDb& operator=(const RawDb&) = delete;
    sqlite3* get() const { return db_; }
    void exec(const std::string& sql);
    std::int64_t scalar(const std::string& sql);
    std::string text(const std::string& sql);
    /// All rows of a query, each column as text ("NULL" for null).
    std::vector<std::vector<std::string>> rows(const std::string& sql);
    bool has_table(const std::string& name);

private:
    sqlite3* db_ = nullptr;
};

// ---- sample data --------------------------------------------------------------------------------

/// A full adjustment of `n` observations with plausible values (deterministic in `seed`).
Adjustment sample_adjustment(std::int64_t compass_id, const std::string& date, int n, bool with_lambda,
                             unsigned seed = 1);
/// An actualization of the adjustment `adjustment_uid` of the compass.
Actualization sample_actualization(std::int64_t compass_id, const std::string& adjustment_uid, const std::string& date,
                                   bool with_accuracy, double dB = 0.4, double dC = -0.3, double m = 0.6);

/// The record's export through the library (read-only open).
std::string api_export(const fs::path& db);

/// Parses one JSON value; ADD_FAILURE and null on failure.
json parse_json(const std::string& text, const std::string& what);

// ---- fixture --------------------------------------------------------------------------------------

class RecordTest : public ::testing::Test {
protected:
    void SetUp() override;
    void TearDown() override;

    const fs::path& dir() const { return dir_; }
    fs::path file(const std::string& name) const { return dir_ / name; }
    std::string db() const { return (dir_ / "record.db").string(); }

    /// Runs binnacle in dir() and checks it did not crash (signal, status ≥ 128, sanitizer report).
    ProcResult bn(const std::vector<std::string>& args, const EnvChanges& env = {}) const;
    /// bn() expecting exit 0 and an empty stderr.
    ProcResult bn_ok(const std::vector<std::string>& args, const EnvChanges& env = {}) const;
    /// bn() expecting exit 2 and one line on stderr starting "binnacle: ".
    ProcResult bn_bad(const std::vector<std::string>& args, const EnvChanges& env = {}) const;
    /// `binnacle export --db DB`, expecting success.
    std::string cli_export(const std::string& db_path) const;

    /// The entries of dir(), sorted.
    std::vector<std::string> listing() const;

private:
    fs::path dir_;
};

}  // namespace binnacle::rectest
