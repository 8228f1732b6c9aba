// binnacle latitude, end to end: the real executable, its JSON contract, its text and its refusals.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "binnacle/core/angle.hpp"
#include "cli_harness.hpp"
#include "latitude_fixture.hpp"

namespace {

using namespace binnacle;
using namespace binnacle::clitest;
using namespace binnacle::lattest;

class LatitudeCli : public CliTest {
  protected:
    PoissonShip ship = typical_ship();
    EarthField g = field_at(gdansk), c = field_at(cape_town);

    std::string coefficients_at(const EarthField& f) const {
        const CoefficientsDeg k = to_degrees(ship.coefficients(f));
        return fixed(k.A) + "," + fixed(k.B) + "," + fixed(k.C) + "," + fixed(k.D) + "," + fixed(k.E);
    }
    std::string place_at(const std::string& pos, const EarthField& f, const std::string& extra = "") const {
        const CoefficientsDeg k = to_degrees(ship.coefficients(f));
        return pos + "," + fixed(k.B) + "," + fixed(k.C) + extra;
    }
    std::vector<std::string> base() const {
        return {"latitude", "--coefficients", coefficients_at(g), "--lambda", fixed(ship.lambda()),
                "--at",     "54.35,18.65",    "--date",           "2026.5"};
    }
    std::vector<std::string> with(std::vector<std::string> extra) const {
        auto a = base();
        a.insert(a.end(), extra.begin(), extra.end());
        return a;
    }
};

TEST_F(LatitudeCli, JsonSplitRecoversTheShipAndPredictsTheTable) {
    // 2026-07-02 is 2026.5 (day 183 of 365): the fields of the fixture.
    const auto j =
        bn_json(with({"--place", place_at("33°55.2'S,18°25.2'E", c), "--to", "1.29,103.85", "--json"}));
    for (const char* k : {"model", "date", "mode", "lambda", "limit", "change_limit", "step_nm", "table_step",
                          "present", "places", "destination", "scenarios", "notes", "warnings"})
        EXPECT_TRUE(j.contains(k)) << k;
    EXPECT_EQ(j["mode"], "split");
    EXPECT_DOUBLE_EQ(j["date"].get<double>(), 2026.5);
    ASSERT_EQ(j["places"].size(), 2u);
    EXPECT_EQ(j["places"][0]["source"], "table");
    EXPECT_NEAR(j["places"][1]["Z"].get<double>(), c.Z, 1e-6);
    ASSERT_EQ(j["scenarios"].size(), 1u);
    const auto& s = j["scenarios"][0];
    EXPECT_EQ(s["name"], "split");
    for (const char* k :
         {"method", "places", "P", "Q", "c", "f", "error_source", "P_se", "Q_se", "c_se", "f_se", "cov_Pc",
          "cov_Qf", "z_separation", "residual_B", "residual_C", "chi_square_B", "chi_square_C"})
        EXPECT_TRUE(s["split"].contains(k)) << k;
    EXPECT_NEAR(s["split"]["P"].get<double>(), ship.P, 1e-6);
    EXPECT_NEAR(s["split"]["Q"].get<double>(), ship.Q, 1e-6);
    EXPECT_NEAR(s["split"]["c"].get<double>(), ship.c, 1e-10);
    EXPECT_NEAR(s["split"]["f"].get<double>(), ship.f, 1e-10);
    EXPECT_TRUE(s["split"]["c_se"].is_null());
    EXPECT_EQ(s["split"]["error_source"], "none");
    for (const char* k : {"c", "c_se", "c_change", "side", "significant", "B_change_here",
                          "B_change_destination", "induced_C_here", "advice"})
        EXPECT_TRUE(s["flinders_bar"].contains(k)) << k;
    EXPECT_EQ(s["flinders_bar"]["side"], "forward");  // c < 0
    // The destination's table is the simulator's.
    const EarthField sg = field_at(singapore);
    const auto truth = to_degrees(ship.coefficients(sg));
    const auto k = abcde(s["destination"]["coefficients"], "destination");
    EXPECT_NEAR(k[1], truth.B, 1e-9);
    EXPECT_NEAR(k[2], truth.C, 1e-9);
    EXPECT_NEAR(k[3], truth.D, 1e-12);
    const auto& rows = s["destination"]["table"];
    ASSERT_EQ(rows.size(), 24u);
    for (const auto& r : rows) {
        const auto h = on_compass_course(ship, sg, deg_to_rad(r["compass_course"].get<double>()));
        EXPECT_NEAR(r["deviation"].get<double>(), rad_to_deg(h.deviation_rad), 1e-8);
    }
    for (const char* k2 : {"total_nm", "max_abs_deviation", "max_abs_change", "first_over_limit",
                           "first_over_change", "points"})
        EXPECT_TRUE(s["voyage"].contains(k2)) << k2;
    const auto& p0 = s["voyage"]["points"][0];
    for (const char* k2 :
         {"leg", "distance_nm", "lat", "lon", "waypoint", "H", "Z", "B", "C", "usable", "largest_deviation",
          "largest_deviation_course", "table_change", "table_change_course", "over_limit", "over_change"})
        EXPECT_TRUE(p0.contains(k2)) << k2;
}

TEST_F(LatitudeCli, StandardErrorsArePropagated) {
    const auto j = bn_json(
        with({"--se", "0.25,0.25", "--place", place_at("33°55.2'S,18°25.2'E", c, ",0.25,0.25"), "--json"}));
    const auto& sp = j["scenarios"][0]["split"];
    EXPECT_EQ(sp["error_source"], "a_priori");
    EXPECT_GT(sp["c_se"].get<double>(), 0.0);
    EXPECT_LT(sp["c_se"].get<double>(), 0.01);
    EXPECT_EQ(j["scenarios"][0]["flinders_bar"]["significant"], true);
    EXPECT_TRUE(j["destination"].is_null());
    EXPECT_TRUE(j["scenarios"][0]["voyage"].is_null());
}

TEST_F(LatitudeCli, RecordGivesTheTableAndItsStandardErrors) {
    const auto a = bn({"analyze", (examples_dir() / "swing.csv").string(), "--json", "-o", "a.json"});
    ASSERT_EQ(a.exit_code, 0) << a.describe();
    const auto rec = parse_json(read_file("a.json"), "a.json");
    const auto j = bn_json({"latitude", "--record", "a.json", "--at", "54.35,18.65", "--date", "2026.5",
                            "--place", "33°55'S,18°25'E,-3.1,-0.4,0.3,0.3", "--json"});
    EXPECT_NEAR(j["present"]["coefficients"]["B"].get<double>(), rec["coefficients"]["B"].get<double>(),
                1e-12);
    EXPECT_EQ(j["scenarios"][0]["split"]["error_source"], "a_priori");
    EXPECT_NEAR(j["places"][0]["B_se"].get<double>(), rec["std_errors"]["B"].get<double>(), 1e-12);
    // Without errors at the other place the record's are not used: the split interpolates.
    const auto k = bn_json({"latitude", "--record", "a.json", "--at", "54.35,18.65", "--date", "2026.5",
                            "--place", "33°55'S,18°25'E,-3.1,-0.4", "--json"});
    EXPECT_EQ(k["scenarios"][0]["split"]["error_source"], "none");
}

TEST_F(LatitudeCli, TextForTheNavigator) {
    const auto r = bn(with({"--place", place_at("33°55.2'S,18°25.2'E", c), "--to", "36N,6W", "--to", "0,5W",
                            "--step-nm", "300"}));
    ASSERT_EQ(r.exit_code, 0) << r.describe();
    EXPECT_TRUE(r.err.empty()) << r.err;
    for (const char* s : {"present table at 54°21.0'N 018°39.0'E", "permanent  P =", "induced    c =",
                          "Flinders bar:", "forward of the compass", "destination 00°00.0'N 005°00.0'W",
                          "deviation table (every 15° of compass course)", "voyage: 2 leg(s)", "WARNING:"})
        EXPECT_NE(r.out.find(s), std::string::npos) << s << "\n" << r.out;
}

TEST_F(LatitudeCli, OnePlaceBracketAndInducedFraction) {
    const auto j = bn_json(with({"--to", "33°55.2'S,18°25.2'E", "--json"}));
    EXPECT_EQ(j["mode"], "bracket");
    ASSERT_EQ(j["scenarios"].size(), 2u);
    EXPECT_EQ(j["scenarios"][0]["name"], "all_permanent");
    EXPECT_EQ(j["scenarios"][1]["name"], "all_induced");
    EXPECT_TRUE(j["scenarios"][0]["flinders_bar"].is_null());
    const double lo = j["scenarios"][0]["destination"]["coefficients"]["B"].get<double>();
    const double hi = j["scenarios"][1]["destination"]["coefficients"]["B"].get<double>();
    const double b_here = rad_to_deg(ship.coefficients(g).B);
    EXPECT_NEAR(lo, b_here * g.H / c.H, 1e-9);
    EXPECT_NEAR(hi, b_here * (c.Z / c.H) / (g.Z / g.H), 1e-9);
    const auto t = bn(with({"--to", "33°55.2'S,18°25.2'E"}));
    EXPECT_NE(t.out.find("all-perm."), std::string::npos) << t.out;
    EXPECT_NE(t.out.find("all-induced (B, C ∝ Z/H)"), std::string::npos) << t.out;
    const auto f = bn_json(with({"--to", "33°55.2'S,18°25.2'E", "--induced-fraction", "0.5", "--json"}));
    EXPECT_EQ(f["mode"], "induced_fraction");
    EXPECT_NEAR(f["scenarios"][0]["destination"]["coefficients"]["B"].get<double>(), 0.5 * (lo + hi), 1e-9);
}

TEST_F(LatitudeCli, OutputFileAndHelp) {
    const auto r = bn(with({"--place", place_at("33°55.2'S,18°25.2'E", c), "--json", "-o", "lat.json"}));
    ASSERT_EQ(r.exit_code, 0) << r.describe();
    EXPECT_TRUE(r.out.empty());
    const auto j = parse_json(read_file("lat.json"), "lat.json");
    EXPECT_EQ(j["mode"], "split");
    // A negative decimal position needs no '=' (CLI11 reads it as a value).
    const auto n = bn_json(with({"--to", "-33.92,18.42", "--json"}));
    EXPECT_DOUBLE_EQ(n["destination"]["lat"].get<double>(), -33.92);
    const auto h = bn({"latitude", "--help"});
    EXPECT_EQ(h.exit_code, 0);
    EXPECT_NE(h.out.find("Examples:"), std::string::npos);
    EXPECT_NE(h.out.find("--place"), std::string::npos);
}

TEST_F(LatitudeCli, BadInputExitTwoWithOneLineAndNothingWritten) {
    const std::string cape = place_at("33°55.2'S,18°25.2'E", c);
    const std::vector<std::vector<std::string>> cases = {
        {"latitude", "--coefficients", coefficients_at(g), "--lambda", "0.93", "--date",
         "2026.5"},                                                                   // no --at
        {"latitude", "--lambda", "0.93", "--at", "54.35,18.65", "--date", "2026.5"},  // no table
        {"latitude", "--coefficients", "1,2,3", "--lambda", "0.93", "--at", "54.35,18.65"},
        with({"--lambda=0"}),
        with({"--lambda=-1"}),
        {"latitude", "--coefficients", coefficients_at(g), "--lambda", "0.93", "--at", "91,0", "--date",
         "2026.5"},
        {"latitude", "--coefficients", coefficients_at(g), "--lambda", "0.93", "--at", "54N", "--date",
         "2026.5"},
        {"latitude", "--coefficients", coefficients_at(g), "--lambda", "0.93", "--at", "54N,18N", "--date",
         "2026.5"},
        {"latitude", "--coefficients", coefficients_at(g), "--lambda", "0.93", "--at", "nan,0", "--date",
         "2026.5"},
        with({"--place", "33S,18E,-3.4"}),
        with({"--place", "33S,18E,abc,0"}),
        with({"--place", "33S,18E,1e5,0"}),
        with({"--place", "54.35,18.65,1,1"}),  // the same place: the same Z
        with({"--place", "54.5,18.0,1,1"}),    // Z too alike
        with({"--place", cape + ",0,0.3", "--se", "0.2,0.2"}),
        with({"--place", cape + ",-0.3,0.3", "--se", "0.2,0.2"}),
        with({"--place", cape + ",0.3,0.3"}),        // errors there, none for the table
        with({"--place", cape, "--se", "0.2,0.2"}),  // errors for the table, none there
        with({"--place", cape, "--se", "0.2"}),
        with({"--place", cape + ",2031-01-01"}),
        with({"--place", cape + ",2026-13-01"}),
        with({"--date", "2031.0"}),
        with({"--date", "2024-12-31"}),
        with({"--date", "tomorrow"}),
        with({"--induced-fraction", "1.5"}),
        with({"--induced-fraction", "abc"}),
        with({"--induced-fraction", "0.5", "--place", cape}),
        with({"--step", "7"}),
        with({"--step-nm", "0.5"}),
        with({"--limit", "0"}),
        with({"--to", "95,0"}),
        with({"--to", "0,5W", "--step-nm", "1", "--to", "33S,18E", "--to", "60N,170W"}),  // too many points
        with({"--data-dir", "/nonexistent"}),
        with({"--record", "missing.json"}),
        with({"--to", "0,5W", "33S,18E"}),  // one value per --to
        with({"--to", "0,5W,7"}),
    };
    for (auto args : cases) {
        args.push_back("-o");
        args.push_back("out.txt");
        const auto r = bn(args);
        EXPECT_TRUE(r.exited && r.exit_code == 2) << r.describe();
        EXPECT_TRUE(r.out.empty()) << r.describe();
        EXPECT_EQ(count_lines(r.err), 1u) << r.describe();
        EXPECT_EQ(r.err.rfind("binnacle: ", 0), 0u) << r.describe();
        EXPECT_TRUE(listing().empty()) << r.describe();
    }
}

TEST_F(LatitudeCli, ErrorsNameTheInput) {
    const auto r = bn(with({"--place", "33S,18E,abc,0"}));
    EXPECT_NE(r.err.find("--place 1"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("'B'"), std::string::npos) << r.err;
    const auto z = bn(with({"--place", "54.5,18.0,1,1"}));
    EXPECT_NE(z.err.find("cannot be told apart"), std::string::npos) << z.err;
    const auto t = bn(with({"--to", "0,5W", "--to", "95,0"}));
    EXPECT_NE(t.err.find("--to 2"), std::string::npos) << t.err;
}

}  // namespace
