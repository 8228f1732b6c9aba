// binnacle analyze --json: the contract, refereed by binnacle simulate (the Poisson ship); and the options
// --limit and --flag-sigma and the text report's residual table, on simulated swings with a blunder.
#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "cli_harness.hpp"

namespace binnacle::clitest {
namespace {

using Analyze = CliTest;
using nlohmann::json;

constexpr double kTight = 1e-9;  // noise-free swing: the exact model recovers the simulator's ship

const double kDegPerRad = 180.0 / 3.14159265358979323846;

/// The keys every analysis has, whatever the swing.
void expect_core_contract(const json& a) {
    ASSERT_TRUE(a.is_object()) << a.dump();
    abcde(field(a, "coefficients"), "coefficients");
    ASSERT_TRUE(a.contains("std_errors"));
    for (double se : abcde(field(a, "std_errors"), "std_errors")) EXPECT_GE(se, 0.0);
    ASSERT_TRUE(a.contains("residual_rms") && field(a, "residual_rms").is_number()) << a.dump();
    EXPECT_GE(field(a, "residual_rms").get<double>(), 0.0);
    for (const char* k : {"M", "N", "U", "V"}) ASSERT_TRUE(a.contains(k) && a[k].is_number()) << k;
    // M = A − E and U = A + E in degrees; N = 1 + D and V = 1 − D with D dimensionless (exact = deg·π/180).
    const auto c = abcde(field(a, "coefficients"), "coefficients");
    EXPECT_NEAR(field(a, "M").get<double>(), c[0] - c[4], 1e-12);
    EXPECT_NEAR(field(a, "U").get<double>(), c[0] + c[4], 1e-12);
    EXPECT_NEAR(field(a, "N").get<double>(), 1.0 + c[3] / kDegPerRad, 1e-12);
    EXPECT_NEAR(field(a, "V").get<double>(), 1.0 - c[3] / kDegPerRad, 1e-12);
}

void expect_coefficients(const json& a, const std::vector<double>& truth, double tol, const std::string& what) {
    const auto got = abcde(field(a, "coefficients"), what);
    const char* names = "ABCDE";
    for (std::size_t i = 0; i < 5; ++i) EXPECT_NEAR(got[i], truth[i], tol) << what << " coefficient " << names[i];
}

TEST_F(Analyze, RecoversSimulatedCoefficientsAndLambda) {
    const std::vector<std::string> sim = {"simulate", "--coefficients", "0.5,6,-4,2,0.3", "--lambda", "0.92",
                                          "--step", "15"};
    const RunResult to_stdout = bn(sim);
    ASSERT_EQ(to_stdout.exit_code, 0) << to_stdout.describe();
    std::vector<std::string> sim_o = sim;
    sim_o.insert(sim_o.end(), {"-o", "swing.csv"});
    const RunResult to_file = bn(sim_o);
    ASSERT_EQ(to_file.exit_code, 0) << to_file.describe();
    EXPECT_EQ(read_file("swing.csv"), to_stdout.out) << "-o and stdout should carry the same swing";
    EXPECT_EQ(count_lines(to_stdout.out), 25u) << "header + 24 headings";

    const json a = bn_json({"analyze", "swing.csv", "--json"});
    expect_core_contract(a);
    expect_coefficients(a, {0.5, 6, -4, 2, 0.3}, kTight, "analyze");
    EXPECT_LT(field(a, "residual_rms").get<double>(), kTight);
    ASSERT_TRUE(a.contains("lambda") && field(a, "lambda").is_number()) << a.dump();
    EXPECT_NEAR(field(a, "lambda").get<double>(), 0.92, kTight);
    ASSERT_TRUE(a.contains("lambda_mean") && field(a, "lambda_mean").is_number());
    // The plain mean of H_k/H is biased off the 8 courses but stays near λ.
    EXPECT_NEAR(field(a, "lambda_mean").get<double>(), 0.92, 0.05);
    ASSERT_TRUE(a.contains("classical")) << "step 15 includes the 8 cardinal and intercardinal courses";
    const auto cl = abcde(field(a, "classical"), "classical");
    // The classical (approximate) formulas are first order: close to the exact values, not equal.
    const std::vector<double> truth = {0.5, 6, -4, 2, 0.3};
    for (std::size_t i = 0; i < 5; ++i) EXPECT_NEAR(cl[i], truth[i], 0.5) << "classical " << "ABCDE"[i];
}

TEST_F(Analyze, SimulatorPipedIntoAnalyze) {
    const RunResult sim = bn({"simulate", "--coefficients", "0.5,6,-4,2,0.3", "--lambda", "0.92", "--step", "15"});
    ASSERT_EQ(sim.exit_code, 0) << sim.describe();
    const json a = bn_json({"analyze", "-", "--json"}, sim.out);
    expect_core_contract(a);
    expect_coefficients(a, {0.5, 6, -4, 2, 0.3}, kTight, "analyze -");
    EXPECT_NEAR(a.value("lambda", 0.0), 0.92, kTight);
}

TEST_F(Analyze, LambdaAbsentWithoutHkRatio) {
    const RunResult sim = bn({"simulate", "--coefficients", "0.5,6,-4,2,0.3", "--lambda", "0.92", "--step", "15",
                              "--no-hk", "-o", "swing.csv"});
    ASSERT_EQ(sim.exit_code, 0) << sim.describe();
    EXPECT_EQ(read_file("swing.csv").rfind("compass_course,deviation\n", 0), 0u);
    const json a = bn_json({"analyze", "swing.csv", "--json"});
    expect_core_contract(a);
    expect_coefficients(a, {0.5, 6, -4, 2, 0.3}, kTight, "analyze");
    EXPECT_FALSE(a.contains("lambda")) << a.dump();
    EXPECT_FALSE(a.contains("lambda_mean")) << a.dump();
    EXPECT_TRUE(a.contains("classical"));

    // An hk_ratio column with every value empty is no H_k/H either.
    std::string empty_hk = "compass_course,deviation,hk_ratio\n";
    for (int k = 0; k < 8; ++k) empty_hk += std::to_string(45 * k) + "," + std::to_string(0.1 * k - 0.3) + ",\n";
    const json b = bn_json({"analyze", "-", "--json"}, empty_hk);
    expect_core_contract(b);
    EXPECT_FALSE(b.contains("lambda")) << b.dump();
    EXPECT_FALSE(b.contains("lambda_mean")) << b.dump();
}

TEST_F(Analyze, ClassicalOnlyWithTheEightCourses) {
    struct Case {
        std::vector<std::string> courses;
        bool classical;
    };
    const std::vector<Case> cases = {
        {{"--step", "10"}, false},                                   // 10° steps miss 045, 135, ...
        {{"--courses", "0,45,90,135,180,225,270,300"}, false},       // 315 missing
        {{"--courses", "0,90,180,270,30,120,210,300"}, false},       // cardinal only
        {{"--step", "45"}, true},
        {{"--courses", "0,45,90,135,180,225,270,315,10,200"}, true},  // extra courses do no harm
    };
    for (const auto& c : cases) {
        SCOPED_TRACE(c.courses.back());
        std::vector<std::string> sim = {"simulate", "--coefficients", "-1.5,3,2.5,-1,0.7", "--lambda", "1.05"};
        sim.insert(sim.end(), c.courses.begin(), c.courses.end());
        const RunResult s = bn(sim);
        ASSERT_EQ(s.exit_code, 0) << s.describe();
        const json a = bn_json({"analyze", "-", "--json"}, s.out);
        expect_core_contract(a);
        expect_coefficients(a, {-1.5, 3, 2.5, -1, 0.7}, kTight, "analyze");
        EXPECT_NEAR(a.value("lambda", 0.0), 1.05, kTight);
        EXPECT_EQ(a.contains("classical"), c.classical) << a.dump();
        if (c.classical) abcde(field(a, "classical"), "classical");
    }
}

TEST_F(Analyze, ExampleShipTruthMatchesAnalysis) {
    const std::string ship = (examples_dir() / "ship.json").string();
    const json truth = bn_json({"simulate", "--ship", ship, "--json"});
    ASSERT_TRUE(truth.is_object() && truth.contains("coefficients") && truth.contains("lambda")) << truth.dump();
    const auto t = abcde(field(truth, "coefficients"), "simulate --json coefficients");
    const double lambda = field(truth, "lambda").get<double>();
    EXPECT_NEAR(lambda, 1.0 + 0.5 * (-0.055 - 0.095), 1e-15) << "λ = 1 + (a + e)/2 of examples/ship.json";

    for (const std::vector<std::string>& extra : std::vector<std::vector<std::string>>{
             {}, {"--step", "15"}, {"--step", "10", "--magnetic"}}) {
        std::vector<std::string> sim = {"simulate", "--ship", ship};
        sim.insert(sim.end(), extra.begin(), extra.end());
        const RunResult s = bn(sim);
        ASSERT_EQ(s.exit_code, 0) << s.describe();
        const json a = bn_json({"analyze", "-", "--json"}, s.out);
        expect_core_contract(a);
        expect_coefficients(a, t, kTight, "analyze of simulate --ship");
        EXPECT_NEAR(a.value("lambda", 0.0), lambda, kTight);
    }

    // The --json observations are the CSV's observations.
    const RunResult csv = bn({"simulate", "--ship", ship});
    ASSERT_TRUE(field(truth, "observations").is_array());
    EXPECT_EQ(field(truth, "observations").size() + 1, count_lines(csv.out));
}

TEST_F(Analyze, ShipOnStandardInputPureQuadrantal) {
    // Soft iron a = −e only: D = (a − e)/2λ = 0.1 rad = 5.7296°, nothing else (the README's example).
    const RunResult s = bn({"simulate", "--ship", "-", "--step", "15"}, R"({"H":18000,"Z":0,"a":0.1,"e":-0.1})");
    ASSERT_EQ(s.exit_code, 0) << s.describe();
    const json a = bn_json({"analyze", "-", "--json", "--no-table"}, s.out);
    expect_core_contract(a);
    expect_coefficients(a, {0, 0, 0, 0.1 * kDegPerRad, 0}, kTight, "pure quadrantal");
    EXPECT_NEAR(a.value("lambda", 0.0), 1.0, kTight);
}

TEST_F(Analyze, OtherShipsRecovered) {
    struct Ship {
        std::string coefficients;  // passed as --coefficients=…
        double lambda;
        std::vector<double> truth;
    };
    const std::vector<Ship> ships = {
        {"-2,-5,3,-1.5,0.8", 1.1, {-2, -5, 3, -1.5, 0.8}},
        {"0,0,0,0,0", 1.0, {0, 0, 0, 0, 0}},
        {"1.5W,10E,8W,3,-2", 0.8, {-1.5, 10, -8, 3, -2}},
        {"0.25,-0.5,0.75,-1,1.25", 0.97, {0.25, -0.5, 0.75, -1, 1.25}},
    };
    for (const auto& s : ships) {
        SCOPED_TRACE(s.coefficients);
        const RunResult sim = bn({"simulate", "--coefficients=" + s.coefficients, "--lambda", fixed(s.lambda),
                                  "--step", "15"});
        ASSERT_EQ(sim.exit_code, 0) << sim.describe();
        const json a = bn_json({"analyze", "-", "--json"}, sim.out);
        expect_core_contract(a);
        expect_coefficients(a, s.truth, kTight, "analyze");
        EXPECT_NEAR(a.value("lambda", 0.0), s.lambda, kTight);
    }
}

TEST_F(Analyze, ExampleSwingClassicalFormulasByHand) {
    const json a = bn_json({"analyze", (examples_dir() / "swing.csv").string(), "--json"});
    expect_core_contract(a);
    // examples/swing.csv, N NE E SE S SW W NW: 0.4W 1.5E 0.8E 0.7E 1.7E 1.6E 0.9W 2.7W.
    const double d[8] = {-0.4, 1.5, 0.8, 0.7, 1.7, 1.6, -0.9, -2.7};
    const double A = (d[0] + d[1] + d[2] + d[3] + d[4] + d[5] + d[6] + d[7]) / 8;
    const double B = (d[2] - d[6]) / 2, C = (d[0] - d[4]) / 2;
    const double D = (d[1] + d[5] - d[3] - d[7]) / 4, E = (d[0] + d[4] - d[2] - d[6]) / 4;
    ASSERT_TRUE(a.contains("classical"));
    const auto cl = abcde(field(a, "classical"), "classical");
    EXPECT_NEAR(cl[0], A, 1e-12);
    EXPECT_NEAR(cl[1], B, 1e-12);
    EXPECT_NEAR(cl[2], C, 1e-12);
    EXPECT_NEAR(cl[3], D, 1e-12);
    EXPECT_NEAR(cl[4], E, 1e-12);
    // The seed's λ: the plain mean of the 8 H_k/H.
    ASSERT_TRUE(a.contains("lambda_mean"));
    EXPECT_NEAR(field(a, "lambda_mean").get<double>(),
                (0.955 + 0.942 + 0.923 + 0.937 + 0.926 + 0.886 + 0.885 + 0.918) / 8, 1e-12);
    ASSERT_TRUE(a.contains("lambda"));
    EXPECT_NEAR(field(a, "lambda").get<double>(), field(a, "lambda_mean").get<double>(), 0.01);
    // residual_rms is the RMS of the residuals listed.
    ASSERT_TRUE(a.contains("residuals") && field(a, "residuals").is_array() && field(a, "residuals").size() == 8);
    double ss = 0;
    for (const auto& r : field(a, "residuals")) ss += field(r, "residual").get<double>() * field(r, "residual").get<double>();
    EXPECT_NEAR(field(a, "residual_rms").get<double>(), std::sqrt(ss / 8), 1e-12);
    // An observed swing has scatter: the exact fit is close to, but not on, the observations.
    EXPECT_GT(field(a, "residual_rms").get<double>(), 0.01);
    EXPECT_LT(field(a, "residual_rms").get<double>(), 0.5);
}

TEST_F(Analyze, NoisySwingWithinItsStandardErrors) {
    const std::vector<std::string> sim = {"simulate",          "--coefficients", "0.5,6,-4,2,0.3", "--lambda",
                                          "0.92",              "--step",         "10",             "--noise-deviation",
                                          "0.3",               "--noise-hk",     "0.005",          "--seed",
                                          "7"};
    const RunResult s1 = bn(sim), s2 = bn(sim);
    ASSERT_EQ(s1.exit_code, 0) << s1.describe();
    EXPECT_EQ(s1.out, s2.out) << "the same seed gives the same swing";
    const json a = bn_json({"analyze", "-", "--json"}, s1.out);
    expect_core_contract(a);
    const auto c = abcde(field(a, "coefficients"), "coefficients");
    const auto se = abcde(field(a, "std_errors"), "std_errors");
    const std::vector<double> truth = {0.5, 6, -4, 2, 0.3};
    for (std::size_t i = 0; i < 5; ++i) {
        EXPECT_GT(se[i], 0.01) << "ABCDE"[i];
        EXPECT_LT(se[i], 0.3) << "ABCDE"[i];
        EXPECT_LT(std::fabs(c[i] - truth[i]), 5 * se[i]) << "ABCDE"[i];
    }
    EXPECT_GT(field(a, "residual_rms").get<double>(), 0.15);
    EXPECT_LT(field(a, "residual_rms").get<double>(), 0.5);
    EXPECT_NEAR(a.value("lambda", 0.0), 0.92, 0.01);
}

// ---- the options and the text report ------------------------------------------------------------------

/// The CSV's rows (after the header) as course → the whole line split at commas.
std::map<double, std::vector<std::string>> csv_rows(const std::string& csv) {
    std::map<double, std::vector<std::string>> rows;
    std::istringstream in(csv);
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
        if (line.empty()) continue;
        std::vector<std::string> f;
        std::istringstream l(line);
        std::string x;
        while (std::getline(l, x, ',')) f.push_back(x);
        rows[std::stod(f.at(0))] = f;
    }
    return rows;
}

std::string csv_text(const std::string& header, const std::map<double, std::vector<std::string>>& rows) {
    std::string s = header + "\n";
    for (const auto& [k, f] : rows) {
        for (std::size_t i = 0; i < f.size(); ++i) s += (i ? "," : "") + f[i];
        s += "\n";
    }
    return s;
}

/// The simulator's swing with `blunder_deg` added to the deviation observed on compass course `course`.
std::string with_blunder(const std::string& csv, double course, double blunder_deg) {
    auto rows = csv_rows(csv);
    auto& f = rows.at(course);
    f.at(1) = fixed(std::stod(f.at(1)) + blunder_deg);
    return csv_text(csv.substr(0, csv.find('\n')), rows);
}

/// "1.48°E" → +1.48, "0.50°W" → −0.50, "0.00°" → 0 (the text report's corrections, east positive).
double signed_correction(const std::string& s) {
    std::size_t used = 0;
    const double v = std::stod(s, &used);
    const std::string rest = s.substr(used);
    EXPECT_EQ(rest.rfind("\u00b0", 0), 0u) << s;
    const std::string side = rest.substr(std::string("\u00b0").size());
    EXPECT_TRUE(side.empty() || side == "E" || side == "W") << s;
    return side == "W" ? -v : v;
}

struct TextRow {
    double course = 0, observed = 0, fitted = 0, residual = 0;
    bool flagged = false;
    std::string line;
};

/// The rows of "Observations against the fitted curve" in analyze's text report.
std::vector<TextRow> text_residual_rows(const std::string& report) {
    std::vector<TextRow> rows;
    const auto start = report.find("Observations against the fitted curve\n");
    EXPECT_NE(start, std::string::npos) << report;
    if (start == std::string::npos) return rows;
    std::istringstream in(report.substr(start));
    std::string line;
    std::getline(in, line);  // title
    std::getline(in, line);  // column heads
    std::istringstream heads(line);
    std::vector<std::string> h;
    for (std::string w; heads >> w;) h.push_back(w);
    EXPECT_EQ(h, (std::vector<std::string>{"course", "observed", "fitted", "residual", "t"})) << line;
    while (std::getline(in, line) && !line.empty()) {
        std::istringstream l(line);
        std::vector<std::string> w;
        for (std::string x; l >> x;) w.push_back(x);
        if (w.size() < 5) {
            ADD_FAILURE() << "short row: " << line;
            continue;
        }
        TextRow r;
        r.line = line;
        r.course = std::stod(w[0]);
        r.observed = signed_correction(w[1]);
        r.fitted = signed_correction(w[2]);
        r.residual = std::stod(w[3]);
        r.flagged = line.find("<-- beyond") != std::string::npos;
        rows.push_back(r);
    }
    return rows;
}

TEST_F(Analyze, LimitDecidesWithinOrBeyond) {
    // examples/ship.json, noise free: the simulator's own curve, sampled every 0.05° of compass course, has
    // its largest |deviation| 2.631° (near 310°). The fit of a 15° swing is that curve, so a limit of 2.7
    // holds it and one of 2.6 does not, whatever the default (3) says.
    const std::string ship = (examples_dir() / "ship.json").string();
    const RunResult fine = bn({"simulate", "--ship", ship, "--step", "0.05", "--no-hk"});
    ASSERT_EQ(fine.exit_code, 0) << fine.describe();
    double largest = 0;
    for (const auto& [k, f] : csv_rows(fine.out)) largest = std::max(largest, std::fabs(std::stod(f.at(1))));
    ASSERT_GT(largest, 2.62);
    ASSERT_LT(largest, 2.64);
    const RunResult swing = bn({"simulate", "--ship", ship, "--step", "15", "-o", "swing.csv"});
    ASSERT_EQ(swing.exit_code, 0) << swing.describe();

    struct Case {
        std::vector<std::string> option;
        double limit;
        bool within;
    };
    for (const Case& c : std::vector<Case>{{{}, 3.0, true},
                                           {{"--limit", "2.7"}, 2.7, true},
                                           {{"--limit", "2.6"}, 2.6, false},
                                           {{"--limit", "1"}, 1.0, false},
                                           {{"--limit", "0"}, 0.0, false},
                                           {{"--limit", "10.5"}, 10.5, true}}) {
        SCOPED_TRACE(c.option.empty() ? std::string("default") : c.option.back());
        std::vector<std::string> args = {"analyze", "swing.csv", "--no-table", "--json"};
        args.insert(args.end(), c.option.begin(), c.option.end());
        const json a = bn_json(args);
        const json& big = field(a, "largest_deviation");
        ASSERT_TRUE(big.is_object()) << a.dump();
        EXPECT_NEAR(std::fabs(field(big, "deviation").get<double>()), largest, 1e-3);
        EXPECT_EQ(field(big, "limit"), json(c.limit)) << big.dump();
        EXPECT_EQ(field(big, "within_limit"), json(c.within)) << big.dump();

        args.erase(std::find(args.begin(), args.end(), "--json"));
        const RunResult t = bn(args);
        ASSERT_EQ(t.exit_code, 0) << t.describe();
        const std::string want = std::string(c.within ? "within" : "BEYOND") + " the " + fixed(c.limit) + "\u00b0 limit.";
        EXPECT_NE(t.out.find("Largest deviation 2.63\u00b0W on compass course 310.0\u00b0: " + want), std::string::npos)
            << want << "\n" << t.out;
    }
}

TEST_F(Analyze, FlagSigmaSetsTheThreshold) {
    // A simulated swing (noise 0.2°, seed 7: every studentized residual within ±1.7) with a blunder of
    // +0.65° on 120°, 3.25 times the simulator's noise: with the heading's leverage (5/24) and the scatter
    // the blunder adds, a t between 2 and 3 (+2.5), flagged at --flag-sigma 2, not at the default 3.
    const std::string ship = (examples_dir() / "ship.json").string();
    const RunResult s = bn({"simulate", "--ship", ship, "--step", "15", "--noise-deviation", "0.2", "--seed", "7"});
    ASSERT_EQ(s.exit_code, 0) << s.describe();
    write_file("swing.csv", with_blunder(s.out, 120, 0.65));

    std::map<std::string, json> by_option;
    for (const std::string sigma : {"", "2", "2.2", "1.5", "2.8", "3", "6"}) {
        SCOPED_TRACE("--flag-sigma " + (sigma.empty() ? std::string("(default)") : sigma));
        std::vector<std::string> args = {"analyze", "swing.csv", "--no-table", "--json"};
        if (!sigma.empty()) args.insert(args.end(), {"--flag-sigma", sigma});
        const json a = bn_json(args);
        const double threshold = sigma.empty() ? 3.0 : std::stod(sigma);
        ASSERT_TRUE(field(a, "residuals").is_array() && field(a, "residuals").size() == 24) << a.dump();
        int flagged = 0;
        std::map<double, bool> json_flags;
        for (const json& r : field(a, "residuals")) {
            json_flags[field(r, "compass_course").get<double>()] = field(r, "flagged").get<bool>();
            const double t = field(r, "studentized").get<double>();
            if (field(r, "compass_course").get<double>() == 120.0) {
                EXPECT_GT(std::fabs(t), 2.0) << "the blunder's t";
                EXPECT_LT(std::fabs(t), 3.0) << "the blunder's t";
            } else {
                EXPECT_LT(std::fabs(t), 2.0) << "no other observation near the thresholds tried: " << r.dump();
            }
            EXPECT_EQ(field(r, "flagged").get<bool>(), std::fabs(t) > threshold) << r.dump();
            flagged += field(r, "flagged").get<bool>();
        }
        // The warning names the threshold and the count.
        bool warned = false;
        for (const json& w : field(a, "warnings"))
            warned = warned || w.get<std::string>().find("beyond " + fixed(threshold) + "\u03c3 of the fit") !=
                                   std::string::npos;
        EXPECT_EQ(warned, flagged > 0) << field(a, "warnings").dump();
        by_option[sigma] = a;

        // The text report marks the same rows, with the threshold.
        args.erase(std::find(args.begin(), args.end(), "--json"));
        const RunResult t = bn(args);
        ASSERT_EQ(t.exit_code, 0) << t.describe();
        const auto rows = text_residual_rows(t.out);
        ASSERT_EQ(rows.size(), 24u) << t.out;
        for (const auto& r : rows) {
            EXPECT_EQ(r.flagged, json_flags.at(r.course)) << r.line;
            if (r.flagged) {
                EXPECT_NE(r.line.find("<-- beyond " + fixed(threshold) + " sigma"), std::string::npos) << r.line;
            }
        }
    }
    // The threshold is the whole difference: 2 and 2.2 flag the blunder (its t is +2.5) and nothing else, 3 and
    // the default flag nothing.
    auto flagged_courses = [](const json& a) {
        std::vector<double> v;
        for (const json& r : field(a, "residuals"))
            if (field(r, "flagged").get<bool>()) v.push_back(field(r, "compass_course").get<double>());
        return v;
    };
    EXPECT_EQ(flagged_courses(by_option["2"]), std::vector<double>{120.0});
    EXPECT_EQ(flagged_courses(by_option["2.2"]), std::vector<double>{120.0});
    EXPECT_TRUE(flagged_courses(by_option[""]).empty());
    EXPECT_TRUE(flagged_courses(by_option["3"]).empty());
}

TEST_F(Analyze, TextReportColumnsAreObservedThenFitted) {
    // A noise-free simulated swing (the simulator's exact deviations) with a blunder of +2° on 120°: on
    // that row the observed column holds what the CSV says (truth + 2°) and the fitted column the curve,
    // near the simulator's truth (the blunder pulls the 36-observation fit by its leverage, about 0.3°).
    const std::string ship = (examples_dir() / "ship.json").string();
    const RunResult s = bn({"simulate", "--ship", ship, "--step", "10", "--no-hk"});
    ASSERT_EQ(s.exit_code, 0) << s.describe();
    const auto truth = csv_rows(s.out);
    ASSERT_EQ(truth.size(), 36u);
    const std::string csv = with_blunder(s.out, 120, 2.0);
    write_file("swing.csv", csv);
    const auto written = csv_rows(csv);

    const RunResult t = bn({"analyze", "swing.csv", "--no-table"});
    ASSERT_EQ(t.exit_code, 0) << t.describe();
    const auto rows = text_residual_rows(t.out);
    ASSERT_EQ(rows.size(), 36u) << t.out;
    bool saw_blunder = false;
    for (const auto& r : rows) {
        SCOPED_TRACE(r.line);
        ASSERT_TRUE(truth.count(r.course));
        const double observed = std::stod(written.at(r.course).at(1)), exact = std::stod(truth.at(r.course).at(1));
        EXPECT_NEAR(r.observed, observed, 0.005 + 1e-9) << "the observed column is the CSV's value, to 2 decimals";
        EXPECT_NEAR(r.fitted, exact, 0.4) << "the fitted column is the curve, near the simulator's deviation";
        EXPECT_NEAR(r.residual, r.observed - r.fitted, 0.0151) << "residual = observed - fitted";
        if (r.course == 120.0) {
            saw_blunder = true;
            EXPECT_NEAR(r.observed, exact + 2.0, 0.0051);
            EXPECT_GT(r.observed - r.fitted, 1.5) << "the blunder shows as a large positive residual";
            EXPECT_TRUE(r.flagged);
        }
    }
    EXPECT_TRUE(saw_blunder);
}

}  // namespace
}  // namespace binnacle::clitest
