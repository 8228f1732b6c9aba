// `binnacle actualize`, `binnacle accuracy`, `binnacle study single-course` end to end: the real executable
// run as a process (tests/support's runner, no shell) in a temporary directory; stdout, stderr and the exit status
// checked, JSON parsed. The numbers are refereed by the Poisson simulator (the ship's exact coefficients)
// and by hand values, not by re-computing them with the library.
#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "binnacle/core/angle.hpp"
#include "binnacle/ship/simulator.hpp"
#include "cli_harness.hpp"
#include "example_ship.hpp"

#ifndef BINNACLE_EXE
#error "BINNACLE_EXE must be defined by the build"
#endif
#ifndef BINNACLE_EXAMPLES_DIR
#error "BINNACLE_EXAMPLES_DIR must be defined by the build"
#endif

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using binnacle::deg_to_rad;
using binnacle::rad_to_deg;

std::string slurp(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

void spit(const fs::path& p, const std::string& s) {
    std::ofstream f(p, std::ios::binary | std::ios::trunc);
    f << s;
}

/// The shortest fixed-notation text that reads back to the same double (the course and deviation parsers
/// take no exponent).
std::string fixed(double v) {
    char buf[512];
    const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed);
    return std::string(buf, r.ptr);
}

struct CliRun {
    std::string command;
    int status = -1;  ///< exit status, or −signal
    std::string out, err;
    std::string describe() const {
        return command + "  -> " + std::to_string(status) + "\n--- stdout:\n" + out.substr(0, 1500) +
               "\n--- stderr:\n" + err.substr(0, 1500);
    }
};

class SingleCourseCli : public ::testing::Test {
protected:
    void SetUp() override {
        std::string tmpl = (fs::temp_directory_path() / "binnacle_sc_cli_XXXXXX").string();
        ASSERT_NE(::mkdtemp(tmpl.data()), nullptr) << std::strerror(errno);
        dir_ = tmpl;
    }
    void TearDown() override {
        std::error_code ec;
        fs::remove_all(dir_, ec);
    }

    /// Runs binnacle with `args` in the temporary directory; stdin is /dev/null.
    CliRun bn(const std::vector<std::string>& args) const {
        CliRun r;
        r.command = "binnacle";
        for (const auto& a : args) r.command += " " + a;
        std::vector<std::string> argv{BINNACLE_EXE};
        argv.insert(argv.end(), args.begin(), args.end());
        const binnacle::clitest::RunResult p = binnacle::clitest::run_process(argv, dir_, std::nullopt);
        r.status = p.exited ? p.exit_code : -p.term_signal;
        r.out = p.out;
        r.err = p.err;
        EXPECT_GE(r.status, 0) << "killed by a signal: " << r.describe();
        EXPECT_EQ(r.err.find("Sanitizer"), std::string::npos) << r.describe();
        EXPECT_EQ(r.err.find("runtime error:"), std::string::npos) << r.describe();
        return r;
    }

    /// bn(), expecting exit 0, an empty stderr and one JSON value on stdout.
    json bn_json(const std::vector<std::string>& args) const {
        const CliRun r = bn(args);
        EXPECT_EQ(r.status, 0) << r.describe();
        EXPECT_EQ(r.err, "") << r.describe();
        if (r.status != 0) return nullptr;
        try {
            return json::parse(r.out);
        } catch (const json::exception& e) {
            ADD_FAILURE() << "not JSON: " << e.what() << "\n" << r.describe();
            return nullptr;
        }
    }

    /// Exit 2, nothing on stdout, exactly one line on stderr starting "binnacle: ".
    void expect_bad_input(const std::vector<std::string>& args) const {
        const CliRun r = bn(args);
        EXPECT_EQ(r.status, 2) << r.describe();
        EXPECT_EQ(r.out, "") << r.describe();
        EXPECT_EQ(r.err.rfind("binnacle: ", 0), 0u) << r.describe();
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.describe();
        EXPECT_EQ(r.err.back(), '\n') << r.describe();
    }

    fs::path dir_;
};

double num(const json& j, const std::string& key) {
    if (!j.is_object() || !j.contains(key) || !j[key].is_number()) {
        ADD_FAILURE() << "no number '" << key << "' in " << j.dump().substr(0, 400);
        return std::nan("");
    }
    return j[key].get<double>();
}

// The example ship (examples/ship.json), its table, and a drift of its permanent magnetism.
using binnacle::testing::kField;
using binnacle::testing::kShip;

std::string coefficients_arg(const binnacle::Coefficients& c) {
    const auto d = binnacle::to_degrees(c);
    return fixed(d.A) + "," + fixed(d.B) + "," + fixed(d.C) + "," + fixed(d.D) + "," + fixed(d.E);
}

const std::vector<std::string> kSeedExample = {"actualize",      "--course",       "045",
                                               "--deviation",    "2.9E",           "--hk-ratio",
                                               "0.951",          "--lambda",       "0.922",
                                               "--coefficients", "0.29,1.02,-1.13,1.28,0.35"};

std::vector<std::string> with(std::vector<std::string> base, const std::vector<std::string>& more) {
    base.insert(base.end(), more.begin(), more.end());
    return base;
}

TEST_F(SingleCourseCli, ActualizeJsonKeys) {
    const json j = bn_json(with(kSeedExample, {"--json"}));
    ASSERT_TRUE(j.is_object());
    for (const char* k : {"B", "C", "dB", "dC", "B_simplified", "C_simplified", "target_reading"})
        EXPECT_TRUE(j.contains(k) && j[k].is_number()) << k;
    EXPECT_FALSE(j.contains("m_dB")) << "no uncertainties given, so no accuracy";
    EXPECT_FALSE(j.contains("m_dC"));
    // Degrees, consistent with eq. (9): dB = B_T − B with B_T = 1.02°, dC = C_T − C with C_T = −1.13°.
    EXPECT_NEAR(num(j, "dB"), 1.02 - num(j, "B"), 1e-12);
    EXPECT_NEAR(num(j, "dC"), -1.13 - num(j, "C"), 1e-12);
    // Degrees, not radians: B is a couple of degrees for this observation.
    EXPECT_GT(std::fabs(num(j, "B")), 0.5);
    EXPECT_LT(std::fabs(num(j, "B")), 10);
    EXPECT_GE(num(j, "target_reading"), 0);
    EXPECT_LT(num(j, "target_reading"), 360);
    EXPECT_NEAR(num(j, "magnetic_course"), 47.9, 1e-12);  // KK + δ
    ASSERT_TRUE(j.contains("correctors") && j["correctors"].is_array());
    EXPECT_EQ(j["correctors"].size(), 2u);
}

TEST_F(SingleCourseCli, ActualizeAccuracyOnlyWithUncertainties) {
    // The ideal compass on 090° with δ = 0 and H_k/H = 1 and the seed's errors: m_ΔB = 0.5°,
    // m_ΔC = √3·0.01 rad = 0.9923920117592°, by hand.
    const json j = bn_json({"actualize", "--course", "090", "--deviation", "0", "--hk-ratio", "1", "--lambda", "1",
                            "--coefficients", "0,0,0,0,0", "--m-delta", "0.5", "--m-hk", "0.01", "--m-h", "0.01",
                            "--m-lambda", "0.01", "--json"});
    EXPECT_NEAR(num(j, "m_dB"), 0.5, 1e-12);
    EXPECT_NEAR(num(j, "m_dC"), 0.9923920117592256, 1e-12);
    EXPECT_NEAR(num(j, "B"), 0, 1e-12);
    EXPECT_NEAR(num(j, "C"), 0, 1e-12);
    // Only m_delta: still an accuracy.
    const json k = bn_json(with(kSeedExample, {"--m-delta", "0.5", "--json"}));
    EXPECT_TRUE(k.contains("m_dB") && k.contains("m_dC"));
}

TEST_F(SingleCourseCli, ActualizeRestoresTheSimulatedShip) {
    // Table: the example ship's exact coefficients and λ. The ship drifts (B +4°, C −3°); the simulator
    // gives δ and H_k/H on 045°; the CLI must find the drifted ship's exact B and C (degrees), and the target
    // reading must be what the simulator shows once P and Q are put back.
    const auto table = kShip.coefficients(kField);
    binnacle::PoissonShip drifted = kShip;
    drifted.P += 1130, drifted.Q -= 848;
    for (double kk : {45.0, 200.0}) {
        const auto h = binnacle::on_compass_course(drifted, kField, deg_to_rad(kk));
        const json j = bn_json({"actualize", "--course", fixed(kk), "--deviation", fixed(rad_to_deg(h.deviation_rad)),
                                "--hk-ratio", fixed(h.hk_ratio), "--lambda", fixed(kShip.lambda()), "--coefficients",
                                coefficients_arg(table), "--earth-h", "17500", "--json"});
        const auto now = drifted.coefficients(kField);
        EXPECT_NEAR(num(j, "B"), rad_to_deg(now.B), 1e-9) << kk;
        EXPECT_NEAR(num(j, "C"), rad_to_deg(now.C), 1e-9) << kk;
        EXPECT_NEAR(num(j, "dB"), rad_to_deg(table.B - now.B), 1e-9) << kk;
        EXPECT_NEAR(num(j, "dC"), rad_to_deg(table.C - now.C), 1e-9) << kk;
        const auto back = binnacle::on_magnetic_course(kShip, kField, h.magnetic_course_rad);
        EXPECT_NEAR(binnacle::wrap_180(num(j, "target_reading") - rad_to_deg(back.compass_course_rad)), 0, 1e-9) << kk;
        // The corrector fields, nT: minus the drift (ΔP = λH·ΔB with --earth-h).
        ASSERT_TRUE(j.contains("correctors") && j["correctors"].size() == 2u);
        EXPECT_NEAR(num(j["correctors"][0], "change_nT"), -1130, 1e-6);
        EXPECT_NEAR(num(j["correctors"][1], "change_nT"), 848, 1e-6);
        EXPECT_EQ(j["correctors"][0]["red_ends"], "forward");  // B too large: red ends forward
        EXPECT_EQ(j["correctors"][1]["red_ends"], "port");     // C too small: red ends port
    }
}

TEST_F(SingleCourseCli, ActualizeWithRecordEqualsCoefficientsAndLambda) {
    const CliRun a = bn({"analyze", (fs::path(BINNACLE_EXAMPLES_DIR) / "swing.csv").string(), "--json"});
    ASSERT_EQ(a.status, 0) << a.describe();
    spit(dir_ / "table.json", a.out);
    const json rec = json::parse(a.out);
    const json& c = rec["coefficients"];
    const std::string coefs = fixed(num(c, "A")) + "," + fixed(num(c, "B")) + "," + fixed(num(c, "C")) + "," +
                              fixed(num(c, "D")) + "," + fixed(num(c, "E"));
    const std::vector<std::string> obs = {"--course", "045", "--deviation", "2.9E", "--hk-ratio", "0.951", "--json"};
    const json r = bn_json(with(with({"actualize", "--record", "table.json"}, obs), {}));
    const json k = bn_json(with({"actualize", "--coefficients", coefs, "--lambda", fixed(num(rec, "lambda"))}, obs));
    for (const char* key : {"B", "C", "dB", "dC", "B_simplified", "C_simplified", "target_reading", "lambda"})
        EXPECT_NEAR(num(r, key), num(k, key), 1e-12) << key;
    EXPECT_NEAR(num(r, "lambda"), 0.922021997359667, 1e-9);  // the record's least-squares λ
    // --record with --lambda: the given λ wins.
    const json l = bn_json(with({"actualize", "--record", "table.json", "--lambda", "0.9"}, obs));
    EXPECT_EQ(num(l, "lambda"), 0.9);
    // --record with --table-errors and uncertainties: the swing's errors of A, D, E make m_ΔB larger.
    const json e0 = bn_json(with({"actualize", "--record", "table.json", "--m-delta", "0.5"}, obs));
    const json e1 = bn_json(with({"actualize", "--record", "table.json", "--m-delta", "0.5", "--table-errors"}, obs));
    EXPECT_GT(num(e1, "m_dB"), num(e0, "m_dB"));
    EXPECT_GT(num(e1, "m_dC"), num(e0, "m_dC"));
}

TEST_F(SingleCourseCli, ActualizeDirectiveForceForms) {
    const std::vector<std::string> base = {"actualize", "--course", "045", "--deviation", "2.9E", "--lambda", "0.922",
                                           "--coefficients", "0.29,1.02,-1.13,1.28,0.35", "--json"};
    auto same_as_ratio = [&](const json& j, double ratio, const char* method) {
        SCOPED_TRACE(method);
        const json k = bn_json(with(base, {"--hk-ratio", fixed(ratio)}));
        ASSERT_TRUE(j.contains("hk_ratio") && j["hk_ratio"].is_object());
        EXPECT_NEAR(num(j["hk_ratio"], "value"), ratio, 1e-14);
        EXPECT_EQ(j["hk_ratio"]["method"], method);
        for (const char* key : {"B", "C", "dB", "dC", "target_reading"}) EXPECT_NEAR(num(j, key), num(k, key), 1e-11) << key;
    };
    // Deflector: 91.4/96.1 = 0.95109261186264; one reading ±0.2 → an accuracy is reported.
    const json d = bn_json(with(base, {"--deflector-ashore", "96.0,96.2", "--deflector-aboard", "91.3,91.5",
                                       "--m-deflector", "0.2"}));
    same_as_ratio(d, 0.9510926118626432, "deflector");
    EXPECT_TRUE(d.contains("m_dB"));
    EXPECT_NEAR(num(d["hk_ratio"], "m_h"), 0.0014716062043424506, 1e-12);
    // Periods: (12.12/12.58)² = 0.92822....
    const json p = bn_json(with(base, {"--period-ashore", "12.10,12.14", "--period-aboard", "12.61,12.55"}));
    same_as_ratio(p, (12.12 / 12.58) * (12.12 / 12.58), "periods");
    // Magnetometer: 16150/17500; H from --h-nt gives the corrector fields in nT.
    const json m = bn_json(with(base, {"--hk-nt", "16150", "--h-nt", "17500", "--m-hk-nt", "50", "--m-h-nt", "100"}));
    same_as_ratio(m, 16150.0 / 17500.0, "magnetometer");
    EXPECT_NEAR(num(m["hk_ratio"], "m_hk"), 50.0 / 16150.0, 1e-15);
    EXPECT_NEAR(num(m["hk_ratio"], "m_h"), 100.0 / 17500.0, 1e-15);
    ASSERT_TRUE(m.contains("correctors") && m["correctors"].size() == 2u);
    EXPECT_NEAR(num(m["correctors"][0], "change_nT"), deg_to_rad(num(m, "dB")) * 0.922 * 17500, 1e-6);
}

TEST_F(SingleCourseCli, ActualizeTextReport) {
    const CliRun r = bn(kSeedExample);
    EXPECT_EQ(r.status, 0) << r.describe();
    EXPECT_EQ(r.err, "") << r.describe();
    for (const char* s : {"Target reading", "fore-and-aft (B) magnets", "athwartship (C) magnets", "warning:"})
        EXPECT_NE(r.out.find(s), std::string::npos) << s << "\n" << r.describe();
}

TEST_F(SingleCourseCli, ActualizeWarningsInJson) {
    const json j = bn_json(with(kSeedExample, {"--alongside", "--ade-changed", "--adjustment-date", "2015-01-01",
                                               "--date", "2026-01-01", "--json"}));
    ASSERT_TRUE(j.contains("warnings") && j["warnings"].is_array());
    const std::string all = j["warnings"].dump();
    EXPECT_NE(all.find("alongside"), std::string::npos) << all;
    EXPECT_NE(all.find("11.0 years"), std::string::npos) << all;
    EXPECT_NE(all.find("full adjustment"), std::string::npos) << all;
    // An adjustment after the observation is refused.
    expect_bad_input(with(kSeedExample, {"--adjustment-date", "2027-01-01", "--date", "2026-01-01"}));
}

TEST_F(SingleCourseCli, ActualizeBadInput) {
    const std::string c = "0.29,1.02,-1.13,1.28,0.35";
    const std::vector<std::vector<std::string>> cases = {
        {"actualize", "--course", "045", "--deviation", "2.9E", "--hk-ratio", "0.951", "--lambda", "0", "--coefficients", c},
        {"actualize", "--course", "045", "--deviation", "2.9E", "--hk-ratio", "0.951", "--lambda", "-1", "--coefficients", c},
        {"actualize", "--course", "045", "--deviation", "2.9E", "--hk-ratio", "0.951", "--lambda", "nan", "--coefficients", c},
        {"actualize", "--course", "045", "--deviation", "2.9E", "--hk-ratio", "0", "--lambda", "0.922", "--coefficients", c},
        {"actualize", "--course", "045", "--deviation", "2.9E", "--hk-ratio", "nan", "--lambda", "0.922", "--coefficients", c},
        {"actualize", "--course", "045", "--deviation", "2.9E", "--hk-ratio", "-0.9", "--lambda", "0.922", "--coefficients", c},
        {"actualize", "--course", "400", "--deviation", "2.9E", "--hk-ratio", "0.951", "--lambda", "0.922", "--coefficients", c},
        {"actualize", "--course", "045", "--deviation", "3Q", "--hk-ratio", "0.951", "--lambda", "0.922", "--coefficients", c},
        {"actualize", "--course", "045", "--deviation", "2.9E", "--hk-ratio", "0.951", "--coefficients", c},
        {"actualize", "--course", "045", "--deviation", "2.9E", "--hk-ratio", "0.951", "--lambda", "0.922"},
        {"actualize", "--course", "045", "--deviation", "2.9E", "--lambda", "0.922", "--coefficients", c},
        {"actualize", "--course", "045", "--deviation", "2.9E", "--hk-ratio", "0.951", "--lambda", "0.922",
         "--coefficients", "1,2,3"},
        {"actualize", "--course", "045", "--deviation", "2.9E", "--lambda", "0.922", "--coefficients", c,
         "--deflector-ashore", "96,0", "--deflector-aboard", "91"},
        {"actualize", "--course", "045", "--deviation", "2.9E", "--lambda", "0.922", "--coefficients", c,
         "--period-ashore", "12.1,-3", "--period-aboard", "12.5"},
        {"actualize", "--course", "045", "--deviation", "2.9E", "--lambda", "0.922", "--coefficients", c,
         "--hk-nt", "-16150", "--h-nt", "17500"},
        {"actualize", "--record", "no-such-file.json", "--course", "045", "--deviation", "2.9E", "--hk-ratio", "0.951"},
        with(kSeedExample, {"--m-delta", "-1"}),
        with(kSeedExample, {"--m-hk", "0.9"}),
        with(kSeedExample, {"--no-such-option"}),
    };
    for (const auto& args : cases) {
        SCOPED_TRACE(::testing::PrintToString(args));
        expect_bad_input(args);
    }
}

TEST_F(SingleCourseCli, ActualizeErrorNamesTheOptionAsTyped) {
    // Regression: the message named a non-existent "--hk_ratio" (the InputError's snake_case field).
    for (const auto& [option, args] : std::vector<std::pair<std::string, std::vector<std::string>>>{
             {"--hk-ratio", {"--hk-ratio", "0"}},
             {"--deflector-ashore", {"--deflector-ashore", "0", "--deflector-aboard", "91"}},
             {"--period-aboard", {"--period-ashore", "12", "--period-aboard", "-1"}},
             {"--hk-nt", {"--hk-nt", "-5", "--h-nt", "17500"}}}) {
        const CliRun r = bn(with({"actualize", "--course", "045", "--deviation", "2.9E", "--lambda", "0.922",
                               "--coefficients", "0,0,0,0,0"},
                              args));
        EXPECT_EQ(r.status, 2) << r.describe();
        EXPECT_EQ(r.err.rfind("binnacle: " + option + ":", 0), 0u) << r.describe();
    }
}

TEST_F(SingleCourseCli, AccuracyOneCourse) {
    // The ideal compass (no table given) and the seed's errors (the defaults): on 045°, by hand,
    // m_ΔB = m_ΔC = √((0.5² + 3·0.5729578²)/2) = 0.7857613839°.
    const json j = bn_json({"accuracy", "--course", "045", "--json"});
    EXPECT_NEAR(num(j, "m_dB"), 0.7857613839466543, 1e-12);
    EXPECT_NEAR(num(j, "m_dC"), 0.7857613839466543, 1e-12);
    const json k = bn_json({"accuracy", "--course", "000", "--json"});
    EXPECT_NEAR(num(k, "m_dB"), 0.9923920117592256, 1e-12);
    EXPECT_NEAR(num(k, "m_dC"), 0.5, 1e-12);
    // With --monte-carlo: agreement within a few percent; a bias; the λ needed for a target.
    const json m = bn_json({"accuracy", "--course", "045", "--monte-carlo", "100000", "--threads", "2",
                            "--bias-lambda", "0.02", "--target", "0.5", "--m-delta", "0", "--m-hk", "0", "--m-h", "0",
                            "--json"});
    ASSERT_TRUE(m.contains("monte_carlo"));
    EXPECT_NEAR(num(m["monte_carlo"], "sd_B") / num(m, "m_dB"), 1.0, 0.03);
    ASSERT_TRUE(m.contains("systematic"));
    EXPECT_NEAR(num(m["systematic"], "dB"), -0.02 * std::cos(deg_to_rad(45)) * rad_to_deg(1), 1e-9);
    EXPECT_NEAR(num(m, "lambda_error_for_target"), 0.008726646259971648, 1e-9);
}

TEST_F(SingleCourseCli, AccuracyCurve) {
    const CliRun r = bn({"accuracy", "--json"});
    ASSERT_EQ(r.status, 0) << r.describe();
    const json a = json::parse(r.out);
    ASSERT_TRUE(a.is_array());
    ASSERT_EQ(a.size(), 72u);
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_NEAR(num(a[i], "compass_course"), 5.0 * static_cast<double>(i), 1e-12);
        EXPECT_TRUE(a[i].contains("m_dB") && a[i].contains("m_dC"));
    }
    EXPECT_NEAR(num(a[18], "m_dB"), 0.5, 1e-12);  // 090°
    EXPECT_EQ(bn_json({"accuracy", "--step", "10", "--json"}).size(), 36u);
    // Text: a table and the best courses.
    const CliRun t = bn({"accuracy"});
    EXPECT_EQ(t.status, 0) << t.describe();
    EXPECT_NE(t.out.find("Best courses"), std::string::npos) << t.describe();
}

TEST_F(SingleCourseCli, AccuracyPlot) {
    const CliRun r = bn({"accuracy", "--plot", "f.svg"});
    ASSERT_EQ(r.status, 0) << r.describe();
    const std::string svg = slurp(dir_ / "f.svg");
    ASSERT_FALSE(svg.empty());
    EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
    EXPECT_NE(svg.find("<svg"), std::string::npos);
    EXPECT_NE(svg.find("</svg>"), std::string::npos);
    // Axis label and legend as real <text> elements.
    auto text_with = [&](const std::string& needle) {
        for (std::size_t p = svg.find("<text"); p != std::string::npos; p = svg.find("<text", p + 1)) {
            const std::size_t end = svg.find("</text>", p);
            if (end == std::string::npos) return false;
            if (svg.substr(p, end - p).find(needle) != std::string::npos) return true;
        }
        return false;
    };
    EXPECT_TRUE(text_with("compass course"));
    EXPECT_TRUE(text_with("m\u0394B"));  // legend entries
    EXPECT_TRUE(text_with("m\u0394C"));
    EXPECT_EQ(svg.find("nan"), std::string::npos);
    // With --json and --plot together: both.
    const json j = bn_json({"accuracy", "--course", "090", "--plot", "g.svg", "--json"});
    EXPECT_NEAR(num(j, "m_dB"), 0.5, 1e-12);
    EXPECT_TRUE(fs::exists(dir_ / "g.svg"));
}

TEST_F(SingleCourseCli, AccuracyBadInput) {
    expect_bad_input({"accuracy", "--course", "400"});
    expect_bad_input({"accuracy", "--course", "abc"});
    expect_bad_input({"accuracy", "--lambda", "0"});
    expect_bad_input({"accuracy", "--coefficients", "0,1,x,0,0", "--lambda", "1"});
    // Refused by the option's range check: exit 2 and nothing on stdout (the one-line form: see below).
    for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
             {"accuracy", "--m-delta", "-1"}, {"accuracy", "--step", "0"}, {"accuracy", "--m-hk", "0.9"}}) {
        const CliRun r = bn(args);
        EXPECT_EQ(r.status, 2) << r.describe();
        EXPECT_EQ(r.out, "") << r.describe();
        EXPECT_NE(r.err, "") << r.describe();
    }
}

TEST_F(SingleCourseCli, RangeCheckedOptionsGiveOneBinnacleLine) {
    // Regression: CLI11's own two-line message without the "binnacle: " prefix.
    expect_bad_input({"accuracy", "--m-delta", "-1"});
    expect_bad_input({"accuracy", "--step", "0"});
    expect_bad_input({"accuracy", "--m-hk", "0.9"});
    expect_bad_input(with(kSeedExample, {"--m-delta", "-1"}));
    expect_bad_input({"study", "single-course", "--trials", "5"});
}

TEST_F(SingleCourseCli, StudyPrintsMarkdown) {
    const CliRun r = bn({"study", "single-course", "--trials", "20", "--step", "30"});
    EXPECT_EQ(r.status, 0) << r.describe();
    EXPECT_EQ(r.err, "") << r.describe();
    EXPECT_NE(r.out.find("| KK |"), std::string::npos) << r.describe();
    EXPECT_NE(r.out.find("### Summary"), std::string::npos) << r.describe();
    // 12 courses every 30°: rows 000 … 330.
    EXPECT_NE(r.out.find("| 330 |"), std::string::npos) << r.describe();
    EXPECT_EQ(r.out.find("nan"), std::string::npos) << r.describe();
}

TEST_F(SingleCourseCli, StudyUpdate) {
    // Without the markers: exit 2, the file untouched.
    const std::string plain = "# A page\n\nno markers here\n";
    spit(dir_ / "plain.md", plain);
    expect_bad_input({"study", "single-course", "--trials", "10", "--step", "90", "--update", "plain.md"});
    EXPECT_EQ(slurp(dir_ / "plain.md"), plain);
    // With them: only the part between is replaced.
    const std::string doc = "before\n<!-- study:begin -->\nOLD CONTENT\n<!-- study:end -->\nafter\n";
    spit(dir_ / "doc.md", doc);
    const CliRun r = bn({"study", "single-course", "--trials", "10", "--step", "90", "--update", "doc.md"});
    ASSERT_EQ(r.status, 0) << r.describe();
    const std::string now = slurp(dir_ / "doc.md");
    EXPECT_EQ(now.rfind("before\n<!-- study:begin -->\n", 0), 0u) << now.substr(0, 200);
    EXPECT_EQ(now.find("OLD CONTENT"), std::string::npos);
    EXPECT_NE(now.find("| KK |"), std::string::npos);
    const std::string tail = "\n<!-- study:end -->\nafter\n";
    ASSERT_GE(now.size(), tail.size());
    EXPECT_EQ(now.substr(now.size() - tail.size()), tail);
}

}  // namespace
