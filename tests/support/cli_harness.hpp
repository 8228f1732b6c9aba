// End-to-end test harness for the binnacle CLI: runs the real executable (binnacle/system/process.hpp, no
// shell) in a per-test temporary directory, feeds standard input, and captures stdout, stderr and the exit status.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "binnacle/system/process.hpp"

namespace binnacle::clitest {

namespace fs = std::filesystem;

/// The executable under test and the repository's examples directory (compile definitions).
const std::string& exe_path();
fs::path examples_dir();

/// A finished run of the program: the library runner's result (exit status, signal, both streams, wall
/// time) and the arguments it was given, for messages. Every suite's spawner returns this.
struct RunResult : system::ProcessResult {
    std::vector<std::string> args;  ///< without the executable, for messages

    RunResult() = default;
    /// `argv` with the executable first, as it was run.
    RunResult(const std::vector<std::string>& argv, system::ProcessResult p);

    /// "binnacle table --step 7 → exit 2" and both streams (truncated), for assertion messages.
    std::string describe() const;
};

/// Runs `argv` (argv[0] the program path) in `cwd`, with `input` on standard input (or /dev/null), through
/// the library's runner (binnacle::system::run_process).
RunResult run_process(const std::vector<std::string>& argv, const fs::path& cwd,
                      const std::optional<std::string>& input, int timeout_seconds = 60);

/// True when the text contains "nan" or "inf" (any case) as a token, i.e. not inside a word such as
/// "information": the neighbours are not letters. Also catches "-nan", "infinity", "NaN".
bool contains_nan_or_inf(const std::string& text);

/// The shortest fixed-notation text that reads back to the same double (the CLI's parsers take no
/// exponent): 0.5000000000000077, -4, 1e-20 → 0.00000000000000000001.
std::string fixed(double v);

/// a − b reduced to (−180, 180], degrees.
double angle_diff(double a, double b);

/// The whole file (binary), or "" when it cannot be read.
std::string slurp(const fs::path& path);

/// Number of '\n' in the text.
std::size_t count_lines(const std::string& text);

/// Fixture: a fresh temporary directory per test, removed afterwards.
class CliTest : public ::testing::Test {
protected:
    void SetUp() override;
    void TearDown() override;

    const fs::path& dir() const { return dir_; }
    /// Writes `content` to dir()/name (binary, exact bytes) and returns the path.
    fs::path write_file(const std::string& name, const std::string& content) const;
    std::string read_file(const std::string& name) const;
    /// The names of the entries in dir(), sorted (to see that nothing stray was written).
    std::vector<std::string> listing() const;

    /// Runs binnacle with `args` in dir(). Every successful run (exit 0) has its stdout checked for
    /// "nan"/"inf"; every run is checked for a crash (signal, status ≥ 128) and for sanitizer reports.
    RunResult bn(const std::vector<std::string>& args, const std::optional<std::string>& input = std::nullopt) const;

    /// bn(), expecting exit 0 and an empty stderr; parses stdout as exactly one JSON value.
    nlohmann::json bn_json(const std::vector<std::string>& args,
                           const std::optional<std::string>& input = std::nullopt) const;

private:
    fs::path dir_;
};

/// Parses the whole text as one JSON value (trailing text is an error); ADD_FAILURE and null on failure.
nlohmann::json parse_json(const std::string& text, const std::string& what);

/// j[key] when j is an object with that key, else a null (never inserts, never asserts).
const nlohmann::json& field(const nlohmann::json& j, const std::string& key);

/// The five keys A..E as numbers, in order; ADD_FAILURE for a missing or non-numeric key.
std::vector<double> abcde(const nlohmann::json& obj, const std::string& what);

}  // namespace binnacle::clitest
