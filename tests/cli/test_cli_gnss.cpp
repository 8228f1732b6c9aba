// binnacle swing gnss, simulate gnss and swing record --gnss (issue 16): the JSON contract, refereed by the
// simulated GNSS swing (a Poisson ship in a known current), the text report, hostile legs files, and the
// record keeping the swing.
#include <cmath>
#include <regex>
#include <string>
#include <vector>

#include "cli_harness.hpp"

namespace binnacle::clitest {
namespace {

using Gnss = CliTest;
using nlohmann::json;

// The simulated current: 0.8 kn towards 070° true, i.e. east 0.8·sin 70° and north 0.8·cos 70°.
constexpr double kEast = 0.75175, kNorth = 0.27362, kSpeed = 6.0;

const std::vector<std::string> kSim = {"simulate", "gnss", "--current", "70,0.8", "--speed", "6", "--variation", "4.5E",
                                       "--seed", "5"};

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

TEST_F(Gnss, JsonContractRecoversTheSimulatedCurrentSpeedAndCoefficients) {
    const RunResult sim = bn(with(kSim, {"-o", "legs.csv", "--truth", "truth.csv"}));
    ASSERT_EQ(sim.exit_code, 0) << sim.describe();
    EXPECT_EQ(count_lines(read_file("truth.csv")), 9u) << "header + 8 legs";
    const json j = bn_json({"swing", "gnss", "legs.csv", "--variation", "4.5E", "--reference", "045,1.19E,0.3",
                            "--monte-carlo", "40", "--json"});
    for (const char* k : {"coefficients", "std_errors", "exact_coefficients", "current", "speed_through_water_kn",
                          "speed_through_water_sd_kn", "variation", "scatter_ratio", "equations", "unknowns", "legs",
                          "reference", "monte_carlo", "table", "warnings", "software", "input", "method"})
        EXPECT_TRUE(j.contains(k)) << "missing key " << k;
    EXPECT_EQ(j.value("method", ""), "gnss-velocity-circle");
    EXPECT_EQ(j.value("input", ""), "legs.csv");
    EXPECT_EQ(j.value("equations", 0), 17) << "2 a leg + the reference";
    EXPECT_EQ(j.value("unknowns", 0), 8) << "east, north, V, A..E";
    EXPECT_NEAR(j.value("variation", 0.0), 4.5, 1e-12);
    const json& c = field(j, "current");
    for (const char* k : {"set", "drift_kn", "east_kn", "north_kn", "set_sd", "drift_sd_kn"})
        EXPECT_TRUE(c.contains(k) && c[k].is_number()) << "current." << k;
    EXPECT_NEAR(c.value("east_kn", 0.0), kEast, 3 * c.value("east_sd_kn", 0.0));
    EXPECT_NEAR(c.value("north_kn", 0.0), kNorth, 3 * c.value("north_sd_kn", 0.0));
    EXPECT_NEAR(c.value("set", 0.0), 70.0, 3 * c.value("set_sd", 0.0));
    EXPECT_NEAR(j.value("speed_through_water_kn", 0.0), kSpeed, 3 * j.value("speed_through_water_sd_kn", 0.0));
    // The ship's own coefficients, from the Poisson simulator (the referee), not from the swing.
    const json ship = bn_json({"simulate", "--ship", (examples_dir() / "ship.json").string(), "--json"});
    const auto truth = abcde(field(ship, "coefficients"), "ship");
    const auto got = abcde(field(j, "coefficients"), "coefficients");
    const auto se = abcde(field(j, "std_errors"), "std_errors");
    for (std::size_t i = 0; i < 5; ++i) EXPECT_NEAR(got[i], truth[i], 3 * se[i] + 0.1) << "ABCDE"[i];
    const json& ex = field(j, "exact_coefficients");
    EXPECT_NEAR(ex.value("B", 0.0) * 180.0 / 3.14159265358979323846, got[1], 1e-12);
    const json& legs = field(j, "legs");
    ASSERT_TRUE(legs.is_array());
    ASSERT_EQ(legs.size(), 8u);
    for (const json& l : legs)
        for (const char* k : {"line", "compass_course", "cog", "sog", "true_heading", "deviation", "m_deviation", "fitted",
                              "residual", "along_residual_kn", "across_residual_kn", "drift_angle", "flagged", "note"})
            EXPECT_TRUE(l.contains(k)) << "legs[]." << k;
    // The first leg: compass course 000, read from line 3 of the file (after the comment and the header).
    EXPECT_EQ(legs[0].value("line", 0), 3);
    EXPECT_NEAR(legs[0].value("compass_course", -1.0), 0.0, 1e-12);
    // The drift angle is COG − true heading (COG as the file has it).
    EXPECT_NEAR(legs[0].value("drift_angle", 0.0), legs[0].value("cog", 0.0) - legs[0].value("true_heading", 0.0), 1e-9);
    const json& ref = field(j, "reference");
    for (const char* k : {"compass_course", "deviation", "sd", "circle", "circle_sd", "difference", "z"})
        EXPECT_TRUE(ref.contains(k)) << "reference." << k;
    EXPECT_NEAR(ref.value("deviation", 0.0), 1.19, 1e-12);
    EXPECT_NEAR(ref.value("sd", 0.0), 0.3, 1e-12);
    const json& mc = field(j, "monte_carlo");
    EXPECT_EQ(mc.value("runs", 0), 40);
    for (const char* k : {"failed", "std_errors", "east_sd_kn", "north_sd_kn", "drift_sd_kn", "set_sd", "speed_sd_kn"})
        EXPECT_TRUE(mc.contains(k)) << "monte_carlo." << k;
    const json& table = field(j, "table");
    ASSERT_TRUE(table.is_array());
    EXPECT_EQ(table.size(), 24u) << "every 15°";
    EXPECT_TRUE(table[0].contains("compass_course") && table[0].contains("deviation") && table[0].contains("magnetic_course"));
    EXPECT_TRUE(field(j, "warnings").is_array());
}

TEST_F(Gnss, NoReferenceNoMonteCarloMeansNoSuchKeys) {
    const RunResult sim = bn(kSim);
    ASSERT_EQ(sim.exit_code, 0) << sim.describe();
    const json j = bn_json({"swing", "gnss", "-", "--variation", "4.5E", "--json"}, sim.out);
    EXPECT_FALSE(j.contains("reference"));
    EXPECT_FALSE(j.contains("monte_carlo"));
    EXPECT_EQ(j.value("equations", 0), 16);
    EXPECT_EQ(j.value("input", ""), "stdin");
}

TEST_F(Gnss, TextReportShowsCurrentSpeedCoefficientsLegsAndTable) {
    const RunResult sim = bn(kSim);
    ASSERT_EQ(sim.exit_code, 0) << sim.describe();
    const RunResult r = bn({"swing", "gnss", "-", "--variation", "4.5E", "--decimals", "3"}, sim.out);
    ASSERT_EQ(r.exit_code, 0) << r.describe();
    // --decimals 3: the speed printed to three decimals (the simulated 6 kn, within its error).
    const std::regex speed("Speed through the water (5\\.9[5-9][0-9]|6\\.0[0-4][0-9]) \u00b1 0\\.[0-9]{3} kn");
    EXPECT_TRUE(std::regex_search(r.out, speed)) << r.out;
    for (const char* s : {"Current: set ", "std. error", "Legs (", "drift",
                          "Deviation table (every 15", "Largest deviation"})
        EXPECT_NE(r.out.find(s), std::string::npos) << s << "\n" << r.out;
    EXPECT_NE(r.out.find("Variation 4.500°E (given)"), std::string::npos) << r.out;
}

TEST_F(Gnss, SimulateGnssDefaultShipIsTheExampleShip) {
    const RunResult a = bn(kSim);
    const RunResult b = bn(with(kSim, {"--ship", (examples_dir() / "ship.json").string()}));
    ASSERT_EQ(a.exit_code, 0) << a.describe();
    ASSERT_EQ(b.exit_code, 0) << b.describe();
    EXPECT_EQ(a.out, b.out);
    EXPECT_NE(a.out.find("compass_course,cog,sog,n,cog_sd,sog_sd\n0,"), std::string::npos) << a.out;
    EXPECT_EQ(count_lines(a.out), 10u) << "comment + header + 8 legs";
}

TEST_F(Gnss, HostileLegsFilesAreRefusedNamingFileLineAndColumn) {
    struct Case {
        const char* name;
        std::string content;
        std::vector<std::string> said;  // all in the message
    };
    const std::string head = "compass_course,cog,sog\n";
    const std::string eight = "0,10.5,6.36\n45,53,6.76\n90,92.2,6.74\n135,133.2,6.33\n180,179.3,5.68\n225,228.5,5.26\n"
                              "270,276.6,5.28\n";
    const std::vector<Case> cases = {
        {"binary.csv", std::string("\x7f" "ELF\x02\x01\x01\0\0\0", 10), {"binary.csv"}},
        {"missing.csv", "compass_course,cog\n0,10\n", {"missing.csv:1:", "sog"}},
        {"empty.csv", "", {"empty.csv", "empty"}},
        {"three.csv", head + "0,10.5,6.36\n90,92.2,6.74\n180,179.3,5.68\n", {"three.csv", "3 legs"}},
        {"nan.csv", head + eight + "315,nan,5.73\n", {"nan.csv:9:", "'cog'"}},
        {"huge.csv", head + eight + "315,324.3,1e400\n", {"huge.csv:9:", "'sog'"}},
        {"long.csv", head + eight + "315,324.3," + std::string(5000, '5') + "\n", {"long.csv:9:"}},
    };
    for (const Case& c : cases) {
        write_file(c.name, c.content);
        const RunResult r = bn({"swing", "gnss", c.name, "--variation", "4.5E"});
        EXPECT_EQ(r.exit_code, 2) << c.name << ": " << r.describe();
        EXPECT_TRUE(r.out.empty()) << c.name << ": " << r.out;
        for (const std::string& s : c.said) EXPECT_NE(r.err.find(s), std::string::npos) << c.name << ": " << r.err;
    }
}

TEST_F(Gnss, WmmVariationNeedsThePosition) {
    const RunResult sim = bn(with(kSim, {"-o", "legs.csv"}));
    ASSERT_EQ(sim.exit_code, 0) << sim.describe();
    const RunResult r = bn({"swing", "gnss", "legs.csv", "--variation", "WMM", "--date", "2026-05-01"});
    EXPECT_EQ(r.exit_code, 2) << r.describe();
    EXPECT_TRUE(r.out.empty());
    EXPECT_NE(r.err.find("--variation WMM needs the position"), std::string::npos) << r.err;
    // With it: the variation is WMM2025's at 54.5N 18.7E in May 2026 (about 6.9°E, as binnacle field gives).
    const json j = bn_json({"swing", "gnss", "legs.csv", "--variation", "WMM", "--lat", "54.5", "--lon", "18.7", "--date",
                            "2026-05-01", "--json"});
    EXPECT_NEAR(j.value("variation", 0.0), 6.9, 0.3);
    EXPECT_NE(j.value("variation_source", "").find("WMM2025"), std::string::npos);
}

TEST_F(Gnss, BadOptionsAreRefused) {
    const RunResult sim = bn(with(kSim, {"-o", "legs.csv"}));
    ASSERT_EQ(sim.exit_code, 0) << sim.describe();
    for (const std::vector<std::string>& extra : std::vector<std::vector<std::string>>{
             {"--reference", "045"}, {"--reference", "045,3E,0"}, {"--reference", "400,3E"}, {"--seed", "3"}}) {
        const RunResult r = bn(with({"swing", "gnss", "legs.csv", "--variation", "4.5E"}, extra));
        EXPECT_EQ(r.exit_code, 2) << extra[1] << ": " << r.describe();
        EXPECT_TRUE(r.out.empty());
        EXPECT_NE(r.err.find(extra[0]), std::string::npos) << r.err;
    }
    const RunResult r = bn({"simulate", "gnss", "--current", "70"});
    EXPECT_EQ(r.exit_code, 2) << r.describe();
    EXPECT_NE(r.err.find("--current"), std::string::npos) << r.err;
}

TEST_F(Gnss, SwingRecordKeepsTheGnssSwing) {
    const RunResult sim = bn(with(kSim, {"-o", "legs.csv"}));
    ASSERT_EQ(sim.exit_code, 0) << sim.describe();
    ASSERT_EQ(bn({"vessel", "add", "--name", "Tug", "--db", "r.db"}).exit_code, 0);
    ASSERT_EQ(bn({"compass", "add", "--vessel", "Tug", "--db", "r.db"}).exit_code, 0);
    const RunResult nogv = bn({"swing", "record", "legs.csv", "--gnss", "--vessel", "Tug", "--db", "r.db"});
    EXPECT_EQ(nogv.exit_code, 2) << nogv.describe();
    EXPECT_NE(nogv.err.find("--variation"), std::string::npos) << nogv.err;
    const json swing = bn_json({"swing", "gnss", "legs.csv", "--variation", "4.5E", "--json"});
    const json stored = bn_json({"swing", "record", "legs.csv", "--gnss", "--variation", "4.5E", "--vessel", "Tug",
                                 "--date", "2026-05-02", "--db", "r.db", "--json"});
    const auto a = abcde(field(stored, "coefficients"), "stored");
    const auto b = abcde(field(swing, "coefficients"), "swing gnss");
    for (std::size_t i = 0; i < 5; ++i) EXPECT_NEAR(a[i], b[i], 1e-12) << "ABCDE"[i];
    const json h = bn_json({"history", "--vessel", "Tug", "--db", "r.db", "--json"});
    const json& ev = h["compasses"][0]["history"][0];
    EXPECT_EQ(ev.value("type", ""), "adjustment");
    EXPECT_EQ(ev.value("observations", 0), 8);
    const RunResult text = bn({"history", "--vessel", "Tug", "--db", "r.db"});
    EXPECT_NE(text.out.find("2026-05-02  full adjustment #1"), std::string::npos) << text.out;
    const RunResult exported = bn({"export", "--db", "r.db"});
    EXPECT_NE(exported.out.find("GNSS velocity circle"), std::string::npos);
    EXPECT_NE(exported.out.find("GNSS swing (velocity circle, 8 legs of legs.csv): current set 0"), std::string::npos)
        << exported.out.substr(0, 3000);
    // The swing options are refused without --gnss.
    const RunResult plain = bn({"swing", "record", (examples_dir() / "swing.csv").string(), "--variation", "4.5E",
                                "--vessel", "Tug", "--db", "r.db"});
    EXPECT_EQ(plain.exit_code, 2) << plain.describe();
}

}  // namespace
}  // namespace binnacle::clitest
