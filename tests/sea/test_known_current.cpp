// A current known from elsewhere taken out of the course over ground (sea/known_current.hpp, and
// observe_course_over_ground with CogConditions::current): docs/gnss-swing.md §12.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "binnacle/core/error.hpp"
#include "binnacle/sea/heading_reference.hpp"
#include "binnacle/sea/known_current.hpp"
#include "binnacle/sea/observation.hpp"
#include "binnacle/sea/sun.hpp"

namespace known_current_test {

using namespace binnacle;

std::string error_of(auto&& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "accepted";
}

TEST(KnownCurrent, ParsesSetDriftAndItsStandardError) {
    const KnownCurrent c = parse_current("090,1.0,0.1");
    EXPECT_NEAR(c.east_kn, 1.0, 1e-12);
    EXPECT_NEAR(c.north_kn, 0.0, 1e-12);
    EXPECT_DOUBLE_EQ(c.east_sd_kn, 0.1);
    EXPECT_DOUBLE_EQ(c.north_sd_kn, 0.1);
    const KnownCurrent d = parse_current("S,0.5");  // setting south, the default 0.2 kn
    EXPECT_NEAR(d.north_kn, -0.5, 1e-12);
    EXPECT_DOUBLE_EQ(d.east_sd_kn, 0.2);
    EXPECT_NE(error_of([] { (void)parse_current("070"); }).find("SET,DRIFT"), std::string::npos);
    EXPECT_NE(error_of([] { (void)parse_current("070,fast"); }).find("not a number"), std::string::npos);
    EXPECT_NE(error_of([] { (void)parse_current("070,12"); }).find("0 to 10 kn"), std::string::npos);
    EXPECT_NE(error_of([] { (void)parse_current("070,1,0"); }).find("more than 0"), std::string::npos);
    EXPECT_NE(error_of([] { (void)parse_current("070,1,0.1,2"); }).find("more than three"), std::string::npos);
    EXPECT_NE(error_of([] { (void)parse_current("400,1"); }), "accepted");
}

TEST(KnownCurrent, TakenOutOfTheCourseOverGroundLeavesTheHeading) {
    // Heading 000° true at 5 kn through the water in a 1 kn current setting 090°: over the ground (1, 5) kn,
    // COG = atan(1/5) = 11.3099325°, SOG = √26 = 5.0990195 kn. The current taken out gives 000° back.
    CogConditions cond;
    cond.speed_over_ground_kn = std::sqrt(26.0);
    cond.current = parse_current("090,1.0,0.1");
    const HeadingObservation h = observe_course_over_ground(11.309932474020215, 2.0, -1.5, cond);
    EXPECT_NEAR(h.true_heading_deg < 180 ? h.true_heading_deg : h.true_heading_deg - 360, 0.0, 1e-9);
    EXPECT_NEAR(h.deviation_deg, 0.0 - (-1.5) - 2.0, 1e-9);
    // Its error: compass 0.5°, leeway 0.5°, and (0.1 kn noise, the current's 0.1 kn across) over 5 kn.
    const double velocity = std::sqrt(0.1 * 0.1 + 0.1 * 0.1) / 5.0 * 180.0 / std::acos(-1.0);  // radians → °
    EXPECT_NEAR(h.m_deviation_deg, std::sqrt(0.25 + 0.25 + velocity * velocity), 1e-9);
    ASSERT_FALSE(h.warnings.empty());
    EXPECT_NE(h.warnings.back().find("taken out of the course over ground"), std::string::npos);
    // Without the current the same COG is 11.3° off.
    cond.current.reset();
    EXPECT_NEAR(observe_course_over_ground(11.309932474020215, 2.0, -1.5, cond).deviation_deg, 11.309932 + 1.5 - 2.0, 1e-5);
}

TEST(KnownCurrent, TooSlowThroughTheWaterIsRefused) {
    CogConditions cond;
    cond.speed_over_ground_kn = 4.5;
    cond.current = parse_current("000,1.0");  // 4.5 kn north over the ground less 1 kn north: 3.5 kn < 4
    EXPECT_NE(error_of([&] { (void)observe_course_over_ground(0.0, 0.0, 0.0, cond); }).find("through the water"),
              std::string::npos);
}

const char* fit =
    R"({"method":"gnss-velocity-circle","current":{"set":70,"drift_kn":0.8,"east_kn":0.75,"north_kn":0.27,)"
    R"("east_sd_kn":0.02,"north_sd_kn":0.03},"time":"2026-12-22T09:30:00Z","position":{"lat":54.5,"lon":18.7}})";

TEST(KnownCurrent, ReadsTheFitOfSwingGnss) {
    const KnownCurrent c = read_current_fit_json(fit, "circle.json");
    EXPECT_DOUBLE_EQ(c.east_kn, 0.75);
    EXPECT_DOUBLE_EQ(c.north_sd_kn, 0.03);
    ASSERT_TRUE(c.unix_time_s.has_value());
    EXPECT_DOUBLE_EQ(*c.unix_time_s, 1797931800.0);  // 2026-12-22T09:30:00Z (date -u -d ... +%s)
    ASSERT_TRUE(c.position.has_value());
    EXPECT_DOUBLE_EQ(c.position->lat_deg, 54.5);
    EXPECT_NE(c.source.find("circle.json"), std::string::npos);
}

TEST(KnownCurrent, RefusesWhatIsNotAFitNamingTheKey) {
    auto err = [](const std::string& text) { return error_of([&] { (void)read_current_fit_json(text, "c.json"); }); };
    EXPECT_NE(err("").find("not valid JSON"), std::string::npos);
    EXPECT_NE(err("[1]").find("not a JSON object"), std::string::npos);
    EXPECT_NE(err(R"({"method":"analyze"})").find("method"), std::string::npos);
    EXPECT_NE(err(R"({"method":"gnss-velocity-circle"})").find("current"), std::string::npos);
    EXPECT_NE(err(R"({"method":"gnss-velocity-circle","current":{"east_kn":1,"north_kn":0,"east_sd_kn":null,"north_sd_kn":0.1}})")
                  .find("states no error"),
              std::string::npos);
    EXPECT_NE(err(R"({"method":"gnss-velocity-circle","current":{"east_kn":99,"north_kn":0,"east_sd_kn":0.1,"north_sd_kn":0.1}})")
                  .find("not a current"),
              std::string::npos);
    EXPECT_NE(err(R"({"method":"gnss-velocity-circle","current":{"east_kn":1,"north_kn":0,"east_sd_kn":0.1,"north_sd_kn":0.1},"time":"yesterday"})")
                  .find("time"),
              std::string::npos);
    EXPECT_NE(err(R"({"method":"gnss-velocity-circle","current":{"east_kn":1,"north_kn":0,"east_sd_kn":0.1,"north_sd_kn":0.1},"position":{"lat":95,"lon":0}})")
                  .find("out of range"),
              std::string::npos);
    EXPECT_NE(err(R"({"method":"gnss-velocity-circle","method":"gnss-velocity-circle"})").find("twice"), std::string::npos);
}

TEST(KnownCurrent, AFitTooOldTooFarOrWithoutATimeIsRefused) {
    const KnownCurrent c = read_current_fit_json(fit, "circle.json");
    const double t0 = 1797931800.0;
    // 3.0 and 30.1 nautical miles north (WGS84: 0.05° and 0.5° of latitude at 54.5°N are 5.57 and 55.67 km)
    const GeoPosition near{54.55, 18.7}, far{55.0, 18.7};
    const std::string ok = require_recent_current(c, t0 + 45 * 60, near, {});
    EXPECT_NE(ok.find("0.8 h before"), std::string::npos) << ok;
    EXPECT_NE(ok.find("3.0 nm"), std::string::npos) << ok;
    EXPECT_NE(error_of([&] { (void)require_recent_current(c, t0 + 4 * 3600, near, {}); }).find("4.0 hours older"),
              std::string::npos);
    EXPECT_NE(error_of([&] { (void)require_recent_current(c, t0 - 4 * 3600, near, {}); }).find("later than"),
              std::string::npos);
    EXPECT_NE(error_of([&] { (void)require_recent_current(c, t0, far, {}); }).find("30.1 nautical miles"),
              std::string::npos);
    EXPECT_NE(require_recent_current(c, t0, std::nullopt, {}).find("not checked"), std::string::npos);
    KnownCurrent untimed = c;
    untimed.unix_time_s.reset();
    EXPECT_NE(error_of([&] { (void)require_recent_current(untimed, t0, near, {}); }).find("has no time"),
              std::string::npos);
}

TEST(KnownCurrent, ObserveHeadingChecksTheFitBeforeUsingIt) {
    HeadingObservationRequest q;
    q.kind = HeadingReferenceKind::cog;
    q.reference_deg = 11.309932474020215;
    q.compass_heading_deg = 2.0;
    q.cog.speed_over_ground_kn = std::sqrt(26.0);
    q.cog.current = read_current_fit_json(fit, "circle.json");
    q.current_is_fit = true;
    q.at_unix_s = 1797931800.0 + 7 * 3600;
    EXPECT_NE(error_of([&] { (void)observe_heading(q); }).find("older than"), std::string::npos);
    q.at_unix_s = 1797931800.0 + 600;
    const HeadingObservationResult r = observe_heading(q);
    bool noted = false;
    for (const auto& w : r.result.warnings) noted |= w.find("the current: the velocity circle of circle.json") == 0;
    EXPECT_TRUE(noted);
}

}  // namespace known_current_test
