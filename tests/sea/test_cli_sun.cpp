// binnacle sun, end to end: the real executable, its JSON contract and its refusals.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "cli_harness.hpp"

namespace {

using namespace binnacle::clitest;

class SunCli : public CliTest {};

TEST_F(SunCli, JsonKeysWithoutBearing) {
    const auto j =
        bn_json({"sun", "--lat", "54°30'N", "--lon", "18°40'E", "--time", "2026-06-21T10:00:00Z", "--json"});
    for (const char* k :
         {"azimuth", "altitude", "altitude_refracted", "declination", "hour_angle", "azimuth_rate"})
        EXPECT_TRUE(j.contains(k)) << k;
    for (const char* k : {"compass_bearing", "compass_error", "variation", "deviation", "timing_sensitivity"})
        EXPECT_FALSE(j.contains(k)) << k;
    EXPECT_GT(j["azimuth"].get<double>(), 150.0);
    EXPECT_LT(j["azimuth"].get<double>(), 170.0);
    EXPECT_NEAR(j["declination"].get<double>(), 23.44, 0.01);
    EXPECT_GT(j["altitude_refracted"].get<double>(), j["altitude"].get<double>());
    EXPECT_GT(j["azimuth_rate"].get<double>(), 0.0);
}

TEST_F(SunCli, JsonWithBearingIsTheTimeAzimuthMethod) {
    const auto j = bn_json({"sun", "--lat", "50N", "--lon", "5W", "--time", "2026-03-20T09:12:30Z",
                            "--compass-bearing", "121", "--variation", "2W", "--json"});
    for (const char* k : {"azimuth", "altitude", "compass_bearing", "compass_error", "variation", "deviation",
                          "timing_sensitivity"})
        EXPECT_TRUE(j.contains(k)) << k;
    const double az = j["azimuth"].get<double>();
    EXPECT_DOUBLE_EQ(j["compass_bearing"].get<double>(), 121.0);
    EXPECT_DOUBLE_EQ(j["variation"].get<double>(), -2.0);
    EXPECT_NEAR(j["compass_error"].get<double>(), angle_diff(az, 121.0), 1e-9);
    EXPECT_NEAR(j["deviation"].get<double>(), angle_diff(az, 121.0) + 2.0, 1e-9);
    EXPECT_NEAR(j["timing_sensitivity"].get<double>(), std::abs(j["azimuth_rate"].get<double>()), 1e-12);
}

TEST_F(SunCli, TextShowsTheTimingNote) {
    const auto r = bn({"sun", "--lat", "-33.86", "--lon", "151.21", "--time", "2026-12-21T23:30:00Z",
                       "--compass-bearing", "95", "--variation", "12.5E"});
    ASSERT_EQ(r.exit_code, 0) << r.describe();
    EXPECT_NE(r.out.find("true azimuth"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("a timing error of 10 s moves the azimuth by"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("deviation"), std::string::npos) << r.out;
    EXPECT_FALSE(contains_nan_or_inf(r.out)) << r.out;
}

TEST_F(SunCli, BadInputExitsTwoWithOneLine) {
    const std::vector<std::vector<std::string>> cases = {
        {"sun", "--lat", "91", "--lon", "0", "--time", "2026-06-21T10:00:00Z"},
        {"sun", "--lat", "10", "--lon", "181E", "--time", "2026-06-21T10:00:00Z"},
        {"sun", "--lat", "10", "--lon", "0", "--time", "2026-06-21T10:00:00"},
        {"sun", "--lat", "10", "--lon", "0", "--time", "2026-02-30T10:00:00Z"},
        {"sun", "--lat", "10", "--lon", "0", "--time", "2026-06-21T25:00:00Z"},
        {"sun", "--lat", "10", "--lon", "0", "--time", "2026-06-21T10:00:00+02:00"},
        {"sun", "--lat", "10", "--lon", "0", "--time", "1800-06-21T10:00:00Z"},
        {"sun", "--lat", "10", "--lon", "0", "--time", "yesterday"},
        {"sun", "--lat", "10", "--lon", "0", "--time", "2026-06-21T10:00:00Z", "--compass-bearing", "400"},
        {"sun", "--lat", "10", "--lon", "0", "--time", "2026-06-21T10:00:00Z", "--compass-bearing", "100",
         "--variation", "3X"},
        {"sun", "--lat", "10", "--lon", "0", "--time", "2026-06-21T10:00:00Z", "--variation", "3W"},
        {"sun", "--lat", "10", "--lon", "0", "--time", "2026-06-21T10:00:00Z", "--height-m", "nan"},
    };
    for (const auto& args : cases) {
        const auto r = bn(args);
        EXPECT_EQ(r.exit_code, 2) << r.describe();
        EXPECT_EQ(r.err.rfind("binnacle: ", 0), 0u) << r.describe();
        EXPECT_EQ(count_lines(r.err), 1u) << r.describe();
        EXPECT_TRUE(r.out.empty()) << r.describe();
    }
}

}  // namespace
