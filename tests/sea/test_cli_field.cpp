// binnacle field, end to end: the real executable, its JSON contract and its refusals.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "cli_harness.hpp"

namespace {

using namespace binnacle::clitest;

class FieldCli : public CliTest {};

TEST_F(FieldCli, JsonKeysAndNoaaRow) {
    const auto j = bn_json({"field", "--lat", "80", "--lon", "0", "--date", "2025.0", "--json"});
    for (const char* k : {"declination", "inclination", "H", "X", "Y", "Z", "F", "declination_per_year",
                          "inclination_per_year", "H_per_year", "X_per_year", "Y_per_year", "Z_per_year", "F_per_year",
                          "model", "date", "lat", "lon", "height_m"})
        EXPECT_TRUE(j.contains(k)) << k;
    EXPECT_EQ(j["model"], "wmm2025");
    EXPECT_NEAR(j["X"].get<double>(), 6521.6, 0.05);
    EXPECT_NEAR(j["Y"].get<double>(), 145.9, 0.05);
    EXPECT_NEAR(j["Z"].get<double>(), 54791.5, 0.05);
    EXPECT_NEAR(j["H"].get<double>(), 6523.2, 0.05);
    EXPECT_NEAR(j["F"].get<double>(), 55178.5, 0.05);
    EXPECT_NEAR(j["inclination"].get<double>(), 83.21, 0.005);
    EXPECT_NEAR(j["declination"].get<double>(), 1.28, 0.005);
    EXPECT_DOUBLE_EQ(j["date"].get<double>(), 2025.0);
}

TEST_F(FieldCli, NavigatorsNotationAndHeight) {
    const auto j = bn_json({"field", "--lat", "80°S", "--lon", "120°W", "--height-m", "100000", "--date", "2027.5",
                            "--json"});
    EXPECT_DOUBLE_EQ(j["lat"].get<double>(), -80.0);
    EXPECT_DOUBLE_EQ(j["lon"].get<double>(), -120.0);
    EXPECT_NEAR(j["X"].get<double>(), 5984.0, 0.05);
    EXPECT_NEAR(j["Y"].get<double>(), 14760.1, 0.05);
    EXPECT_NEAR(j["Z"].get<double>(), -49317.7, 0.05);
    EXPECT_NEAR(j["declination"].get<double>(), 67.93, 0.005);
}

TEST_F(FieldCli, TextShowsVariationInNavigatorsNotation) {
    const auto r = bn({"field", "--lat", "-80", "--lon", "240", "--date", "2025-01-01"});
    ASSERT_EQ(r.exit_code, 0) << r.describe();
    EXPECT_NE(r.out.find("68.78°E"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("wmm2025"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("2025.0–2030.0"), std::string::npos) << r.out;
    const auto w = bn({"field", "--lat", "0", "--lon", "120", "--date", "2025.0"});
    EXPECT_NE(w.out.find("0.16°W"), std::string::npos) << w.out;
}

TEST_F(FieldCli, DefaultDateIsToday) {
    const auto r = bn({"field", "--lat", "54.5", "--lon", "18.67", "--json", "--allow-outside"});
    ASSERT_EQ(r.exit_code, 0) << r.describe();
    const auto j = parse_json(r.out, "field");
    EXPECT_GT(j["date"].get<double>(), 2025.9);
}

TEST_F(FieldCli, AllowOutsideWarnsLoudly) {
    const auto r = bn({"field", "--lat", "0", "--lon", "120", "--date", "2031.0", "--allow-outside", "--json"});
    ASSERT_EQ(r.exit_code, 0) << r.describe();
    EXPECT_NE(r.err.find("WARNING"), std::string::npos) << r.err;
    const auto j = parse_json(r.out, "field");
    EXPECT_EQ(j["within_validity"], false);
}

TEST_F(FieldCli, BadInputExitTwoWithOneLine) {
    const std::vector<std::vector<std::string>> cases = {
        {"field", "--lat", "0", "--lon", "120", "--date", "2024.99"},
        {"field", "--lat", "0", "--lon", "120", "--date", "2030.01"},
        {"field", "--lat", "0", "--lon", "120", "--date", "2029-13-01"},
        {"field", "--lat", "0", "--lon", "120", "--date", "yesterday"},
        {"field", "--lat", "91", "--lon", "0", "--date", "2026"},
        {"field", "--lat", "54N", "--lon", "18N", "--date", "2026"},
        {"field", "--lat", "abc", "--lon", "0", "--date", "2026"},
        {"field", "--lat", "0", "--lon", "0", "--height-m", "900000", "--date", "2026"},
        {"field", "--lat", "0", "--lon", "0", "--height-m", "-2000", "--date", "2026"},
        {"field", "--lat", "0", "--lon", "0", "--date", "2026", "--data-dir", "/nonexistent"},
        {"field", "--lon", "0", "--date", "2026"},
    };
    for (const auto& args : cases) {
        const auto r = bn(args);
        EXPECT_TRUE(r.exited && r.exit_code == 2) << r.describe();
        EXPECT_TRUE(r.out.empty()) << r.describe();
        EXPECT_EQ(count_lines(r.err), 1u) << r.describe();
        EXPECT_EQ(r.err.rfind("binnacle: ", 0), 0u) << r.describe();
    }
}

TEST_F(FieldCli, DataDirAndEnvironment) {
    const auto j = bn_json({"field", "--lat", "0", "--lon", "120", "--date", "2025", "--json", "--data-dir",
                            BINNACLE_WMM_DATA_DIR});
    EXPECT_NEAR(j["declination"].get<double>(), -0.16, 0.005);
}

}  // namespace
