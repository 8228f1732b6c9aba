#include "cli_harness.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <system_error>

#include <unistd.h>

#include "binnacle/system/process.hpp"

#ifndef BINNACLE_EXE
#error "BINNACLE_EXE (the path of the binnacle executable) must be defined by the build"
#endif
#ifndef BINNACLE_EXAMPLES_DIR
#error "BINNACLE_EXAMPLES_DIR must be defined by the build"
#endif

namespace binnacle::clitest {

const std::string& exe_path() {
    static const std::string path = BINNACLE_EXE;
    return path;
}

fs::path examples_dir() { return fs::path(BINNACLE_EXAMPLES_DIR); }

namespace {

std::string shorten(const std::string& s, std::size_t n = 600) {
    if (s.size() <= n) return s;
    return s.substr(0, n) + "... (" + std::to_string(s.size()) + " bytes)";
}

}  // namespace

RunResult::RunResult(const std::vector<std::string>& argv, system::ProcessResult p)
    : system::ProcessResult(std::move(p)), args(argv.empty() ? argv.begin() : argv.begin() + 1, argv.end()) {}

std::string RunResult::describe() const {
    std::string s = "binnacle";
    for (const auto& a : args) s += " " + (a.size() > 80 ? a.substr(0, 80) + "..." : a);
    if (timed_out) s += "  -> TIMED OUT";
    else if (exited) s += "  -> exit " + std::to_string(exit_code);
    else s += "  -> killed by signal " + std::to_string(term_signal);
    s += "\n--- stdout:\n" + shorten(out) + "\n--- stderr:\n" + shorten(err) + "\n";
    return s;
}

RunResult run_process(const std::vector<std::string>& argv, const fs::path& cwd,
                      const std::optional<std::string>& input, int timeout_seconds) {
    system::ProcessOptions o;
    o.input = input;
    o.cwd = cwd.string();
    o.timeout = std::chrono::seconds(timeout_seconds);
    return RunResult(argv, system::run_process(argv, o));
}

bool contains_nan_or_inf(const std::string& text) {
    std::string low(text);
    std::transform(low.begin(), low.end(), low.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    auto letter = [&](std::size_t i) { return std::isalpha(static_cast<unsigned char>(low[i])) != 0; };
    for (const char* tok : {"nan", "inf"}) {
        for (std::size_t p = low.find(tok); p != std::string::npos; p = low.find(tok, p + 1)) {
            const bool before_ok = p == 0 || !letter(p - 1);
            std::size_t end = p + 3;
            if (std::string_view(tok) == "inf" && low.compare(p, 8, "infinity") == 0) end = p + 8;
            const bool after_ok = end >= low.size() || !letter(end);
            if (before_ok && after_ok) return true;
        }
    }
    return false;
}

std::string fixed(double v) {
    char buf[512];
    const auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed);
    if (res.ec != std::errc()) return "?";
    return std::string(buf, res.ptr);
}

double angle_diff(double a, double b) {
    double d = std::remainder(a - b, 360.0);
    if (d <= -180.0) d += 360.0;
    return d;
}

std::string slurp(const fs::path& path) {
    std::ifstream f(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

std::size_t count_lines(const std::string& text) {
    return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

void CliTest::SetUp() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string tag = std::string(info->test_suite_name()) + "." + info->name();
    for (char& c : tag)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    if (tag.size() > 60) tag.resize(60);
    std::string tmpl = (fs::temp_directory_path() / ("binnacle_cli_" + tag + "_XXXXXX")).string();
    ASSERT_NE(::mkdtemp(tmpl.data()), nullptr) << "mkdtemp: " << std::strerror(errno);
    dir_ = tmpl;
}

void CliTest::TearDown() {
    std::error_code ec;
    if (!dir_.empty()) fs::remove_all(dir_, ec);
}

fs::path CliTest::write_file(const std::string& name, const std::string& content) const {
    const fs::path p = dir_ / name;
    std::ofstream f(p, std::ios::binary | std::ios::trunc);
    f.write(content.data(), static_cast<std::streamsize>(content.size()));
    EXPECT_TRUE(f.good()) << "cannot write " << p;
    return p;
}

std::string CliTest::read_file(const std::string& name) const { return slurp(dir_ / name); }

std::vector<std::string> CliTest::listing() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

RunResult CliTest::bn(const std::vector<std::string>& args, const std::optional<std::string>& input) const {
    std::vector<std::string> argv{exe_path()};
    argv.insert(argv.end(), args.begin(), args.end());
    RunResult r = run_process(argv, dir_, input);
    EXPECT_FALSE(r.timed_out) << r.describe();
    EXPECT_TRUE(r.exited) << "crashed: " << r.describe();
    EXPECT_LT(r.exit_code, 128) << r.describe();
    EXPECT_EQ(r.err.find("Sanitizer"), std::string::npos) << r.describe();
    EXPECT_EQ(r.err.find("runtime error:"), std::string::npos) << r.describe();
    if (r.exited && r.exit_code == 0) {
        EXPECT_FALSE(contains_nan_or_inf(r.out)) << "nan/inf in output: " << r.describe();
    }
    return r;
}

nlohmann::json CliTest::bn_json(const std::vector<std::string>& args, const std::optional<std::string>& input) const {
    const RunResult r = bn(args, input);
    EXPECT_EQ(r.exit_code, 0) << r.describe();
    EXPECT_EQ(r.err, "") << r.describe();
    if (r.exit_code != 0) return nullptr;
    return parse_json(r.out, r.describe());
}

nlohmann::json parse_json(const std::string& text, const std::string& what) {
    try {
        return nlohmann::json::parse(text);  // the whole text: one value, trailing garbage refused
    } catch (const nlohmann::json::exception& e) {
        ADD_FAILURE() << "not one JSON value (" << e.what() << "):\n" << what;
        return nullptr;
    }
}

const nlohmann::json& field(const nlohmann::json& j, const std::string& key) {
    static const nlohmann::json null_value;
    if (!j.is_object()) return null_value;
    const auto it = j.find(key);
    return it == j.end() ? null_value : *it;
}

std::vector<double> abcde(const nlohmann::json& obj, const std::string& what) {
    std::vector<double> v;
    if (!obj.is_object()) {
        ADD_FAILURE() << what << " is not an object: " << obj.dump();
        return {0, 0, 0, 0, 0};
    }
    for (const char* k : {"A", "B", "C", "D", "E"}) {
        if (!obj.contains(k) || !obj[k].is_number()) {
            ADD_FAILURE() << what << "." << k << " missing or not a number: " << obj.dump();
            v.push_back(0);
        } else {
            v.push_back(obj[k].get<double>());
        }
    }
    return v;
}

}  // namespace binnacle::clitest
