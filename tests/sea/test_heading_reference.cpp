// Heading references (binnacle/sea/heading_reference.hpp): gyro with its known error, the gyro-error
// notation, GNSS heading and the course over ground, on hand-computed cases.
//
//   true heading = gyro + gyro error ("low"/E positive, "high"/W negative)
//   deviation    = true heading − variation − compass heading, wrapped to (−180, 180]
#include <gtest/gtest.h>

#include "expect_input_error.hpp"

#include <cmath>
#include <functional>
#include <numbers>
#include <optional>
#include <string>

#include "binnacle/core/error.hpp"
#include "binnacle/sea/heading_reference.hpp"
#include "reference_formulas.hpp"

namespace {

using binnacle::testing::kDeg;

using binnacle::CogConditions;
using binnacle::HeadingErrors;
using binnacle::InputError;


using binnacle::testing::expect_field;
using binnacle::testing::input_error;

}  // namespace

// ---------------------------------------------------------------------------------------------------
// Gyro

TEST(Gyro, ErrorSignConvention) {
    // A gyro reading 1° high: true = gyro − 1. Gyro 091, error −1 → true 090. The compass reads 093 and
    // the variation is 2°W (−2): deviation = 090 − (−2) − 093 = −1 (1°W). Check: 093 − 1 − 2 = 090.
    const auto ob = binnacle::observe_gyro(91.0, binnacle::parse_gyro_error("1 high"), 93.0, -2.0);
    EXPECT_DOUBLE_EQ(ob.true_heading_deg, 90.0);
    EXPECT_DOUBLE_EQ(ob.compass_heading_deg, 93.0);
    EXPECT_DOUBLE_EQ(ob.variation_deg, -2.0);
    EXPECT_DOUBLE_EQ(ob.deviation_deg, -1.0);
    // A gyro reading 0.5° low: true = gyro + 0.5. Gyro 179.5 → 180; compass 178, variation 0 → +2 (E).
    const auto low = binnacle::observe_gyro(179.5, binnacle::parse_gyro_error("0.5 low"), 178.0, 0.0);
    EXPECT_DOUBLE_EQ(low.true_heading_deg, 180.0);
    EXPECT_DOUBLE_EQ(low.deviation_deg, 2.0);
    EXPECT_TRUE(low.warnings.empty());
}

TEST(Gyro, WrapsThroughNorth) {
    // Gyro 359.8 reading 0.5 low → true 000.3 (not 360.3); compass 001.3, variation 0 → deviation −1.
    const auto ob = binnacle::observe_gyro(359.8, 0.5, 1.3, 0.0);
    EXPECT_NEAR(ob.true_heading_deg, 0.3, 1e-12);
    EXPECT_NEAR(ob.deviation_deg, -1.0, 1e-12);
    // Gyro 000.2 reading 0.5 high → true 359.7; compass 358.7 → +1.
    const auto ob2 = binnacle::observe_gyro(0.2, -0.5, 358.7, 0.0);
    EXPECT_NEAR(ob2.true_heading_deg, 359.7, 1e-12);
    EXPECT_NEAR(ob2.deviation_deg, 1.0, 1e-12);
    // 360 is north.
    const auto ob3 = binnacle::observe_gyro(360.0, 0.0, 360.0, 0.0);
    EXPECT_EQ(ob3.true_heading_deg, 0.0);
    EXPECT_EQ(ob3.compass_heading_deg, 0.0);
    EXPECT_EQ(ob3.deviation_deg, 0.0);
    // A deviation through ±180: true 010, variation 175 E, compass 010 → −175 → stays −175; variation
    // −175 (W) → +175.
    EXPECT_NEAR(binnacle::observe_gyro(10.0, 0.0, 10.0, 175.0).deviation_deg, -175.0, 1e-12);
    EXPECT_NEAR(binnacle::observe_gyro(10.0, 0.0, 350.0, -175.0).deviation_deg, -165.0, 1e-12);
    // 10 − 3 − 190 = −183 → +177.
    EXPECT_NEAR(binnacle::observe_gyro(10.0, 0.0, 190.0, 3.0).deviation_deg, 177.0, 1e-12);
}

TEST(Gyro, UncertaintyByHand) {
    // √(0.5² + 0.2² + 0²) = √0.29 = 0.5385165 (defaults); √(0.4² + 0.3² + 1.2²) = √1.69 = 1.3.
    EXPECT_NEAR(binnacle::observe_gyro(45, 0, 45, 0).m_deviation_deg, 0.5385164807134504, 1e-12);
    HeadingErrors e;
    e.compass_heading_deg = 0.4;
    e.reference_deg = 0.3;
    e.variation_deg = 1.2;
    EXPECT_NEAR(binnacle::observe_gyro(45, 0, 45, 0, e).m_deviation_deg, 1.3, 1e-12);
}

TEST(Gyro, RefusesBadInput) {
    const double nan = std::nan("");
    expect_field([] { (void)binnacle::observe_gyro(45, 10.5, 45, 0); }, "gyro error", "10");
    expect_field([] { (void)binnacle::observe_gyro(45, -11, 45, 0); }, "gyro error");
    EXPECT_NO_THROW((void)binnacle::observe_gyro(45, -10, 45, 0));
    expect_field([&] { (void)binnacle::observe_gyro(45, nan, 45, 0); }, "gyro error");
    expect_field([&] { (void)binnacle::observe_gyro(nan, 0, 45, 0); }, "gyro heading");
    expect_field([] { (void)binnacle::observe_gyro(361, 0, 45, 0); }, "gyro heading", "361");
    expect_field([] { (void)binnacle::observe_gyro(45, 0, -1, 0); }, "compass heading");
    expect_field([] { (void)binnacle::observe_gyro(45, 0, 45, HUGE_VAL); }, "variation");
    HeadingErrors e;
    e.reference_deg = -0.1;
    expect_field([&] { (void)binnacle::observe_gyro(45, 0, 45, 0, e); }, "reference");
}

// ---------------------------------------------------------------------------------------------------
// parse_gyro_error

TEST(GyroErrorNotation, AcceptsTheNavigatorsForms) {
    struct Case {
        const char* text;
        double value;
    };
    const Case cases[] = {
        {"0.5 high", -0.5}, {"1H", -1.0},     {"0.5L", 0.5},     {"low 1", 1.0},     {"1.5E", 1.5},
        {"0.5W", -0.5},     {"-0.5", -0.5},   {"+1", 1.0},       {"1", 1.0},         {"0.5 HIGH", -0.5},
        {"1h", -1.0},       {"0.5l", 0.5},    {"LOW 1", 1.0},    {"High 2", -2.0},   {"1.5e", 1.5},
        {"0.5 w", -0.5},    {"0.5°W", -0.5},  {"1° high", -1.0}, {"1°H", -1.0},      {" 0.25 low ", 0.25},
        {"low 0.75°", 0.75}, {"10", 10.0},    {"10 high", -10.0}, {".5L", 0.5},      {"2 east", 2.0},
        {"2 West", -2.0},   {"0", 0.0},       {"0 high", 0.0},
    };
    for (const auto& c : cases) {
        SCOPED_TRACE(c.text);
        double v = 99;
        ASSERT_NO_THROW(v = binnacle::parse_gyro_error(c.text));
        EXPECT_EQ(v, c.value);
        EXPECT_FALSE(std::signbit(v) && v == 0.0) << "negative zero";
    }
}

TEST(GyroErrorNotation, RefusesEverythingElse) {
    const char* bad[] = {
        "",       "   ",      "high",    "H",       "1X",      "1 highish", "1 hh",   "-1H",     "+0.5 low",
        "low -1", "high 1 L", "low 1 E", "1e1",     "1e-1",    "nan",       "NaN",    "inf",     "-inf",
        "0x1",    "1.2.3",    "1,5",     "1 5",     "10.5",    "11 low",    "12W",    "low",     "1..",
        "°",      "1°°",      "E1",      "h 1",     "--1",     "1 low low", "1.5EW",  "1 2 high",
    };
    for (const char* text : bad) {
        SCOPED_TRACE(std::string("\"") + text + "\"");
        const auto e = input_error([&] { (void)binnacle::parse_gyro_error(text); });
        ASSERT_TRUE(e.has_value());
        EXPECT_EQ(e->field(), "gyro error");
    }
    // The message quotes the text and says what is expected; > 10° says why.
    const auto e = input_error([] { (void)binnacle::parse_gyro_error("1X"); });
    ASSERT_TRUE(e.has_value());
    EXPECT_NE(std::string(e->what()).find("\"1X\""), std::string::npos) << e->what();
    EXPECT_NE(std::string(e->what()).find("0.5 high"), std::string::npos) << e->what();
    const auto big = input_error([] { (void)binnacle::parse_gyro_error("12W"); });
    ASSERT_TRUE(big.has_value());
    EXPECT_NE(std::string(big->what()).find("10°"), std::string::npos) << big->what();
    EXPECT_NE(std::string(big->what()).find("working gyro"), std::string::npos) << big->what();
}

// ---------------------------------------------------------------------------------------------------
// GNSS heading

TEST(GnssHeading, DeviationAndUncertainty) {
    // GNSS 270.4, variation 4°E, compass 265.0: deviation = 270.4 − 4 − 265 = +1.4 (E).
    HeadingErrors e;
    e.reference_deg = 0.1;  // a longer baseline
    e.compass_heading_deg = 0.5;
    e.variation_deg = 0.4;
    const auto ob = binnacle::observe_gnss_heading(270.4, 265.0, 4.0, e);
    EXPECT_NEAR(ob.true_heading_deg, 270.4, 1e-12);
    EXPECT_NEAR(ob.deviation_deg, 1.4, 1e-12);
    // √(0.25 + 0.01 + 0.16) = √0.42 = 0.6480741.
    EXPECT_NEAR(ob.m_deviation_deg, 0.6480740698407860, 1e-12);
    EXPECT_TRUE(ob.warnings.empty());
    // Wrap: GNSS 000.5, compass 359.0, variation 0 → +1.5.
    EXPECT_NEAR(binnacle::observe_gnss_heading(0.5, 359.0, 0.0).deviation_deg, 1.5, 1e-12);
    expect_field([] { (void)binnacle::observe_gnss_heading(-5, 10, 0); }, "GNSS heading");
    expect_field([] { (void)binnacle::observe_gnss_heading(5, std::nan(""), 0); }, "compass heading");
}

// ---------------------------------------------------------------------------------------------------
// Course over ground

TEST(CourseOverGround, RefusedBelowTheMinimumSpeed) {
    CogConditions c;
    c.speed_over_ground_kn = 3.9;
    expect_field([&] { (void)binnacle::observe_course_over_ground(100, 100, 0, c); }, "speed", "3.9 kn");
    c.speed_over_ground_kn = 0.0;
    expect_field([&] { (void)binnacle::observe_course_over_ground(100, 100, 0, c); }, "speed");
    c.speed_over_ground_kn = 4.0;  // exactly the minimum: accepted
    EXPECT_NO_THROW((void)binnacle::observe_course_over_ground(100, 100, 0, c));
    c.min_speed_kn = 6.0;
    expect_field([&] { (void)binnacle::observe_course_over_ground(100, 100, 0, c); }, "speed", "6.0 kn");
    c = {};
    c.speed_over_ground_kn = std::nan("");
    expect_field([&] { (void)binnacle::observe_course_over_ground(100, 100, 0, c); }, "speed");
    c.speed_over_ground_kn = -5;
    expect_field([&] { (void)binnacle::observe_course_over_ground(100, 100, 0, c); }, "speed");
    // A minimum of 0 still refuses a ship that does not move (no course over ground at all).
    c.min_speed_kn = 0;
    c.speed_over_ground_kn = 0;
    expect_field([&] { (void)binnacle::observe_course_over_ground(100, 100, 0, c); }, "speed");
}

TEST(CourseOverGround, UncertaintyByHandAndGrowingAsSpeedFalls) {
    // At 4 kn with 0.1 kn noise: atan(0.1/4) = 1.4320962°; with drift 1° and m_compass 0.5°:
    // m = √(0.25 + 1 + 1.4320962²) = 1.8168378°. The reference error 0.2° is not part of the COG formula.
    CogConditions c;
    c.speed_over_ground_kn = 4.0;
    const auto ob = binnacle::observe_course_over_ground(100.0, 97.0, 2.0, c);
    EXPECT_NEAR(ob.true_heading_deg, 100.0, 1e-12);
    EXPECT_NEAR(ob.deviation_deg, 1.0, 1e-12);  // 100 − 2 − 97
    EXPECT_NEAR(ob.m_deviation_deg, 1.816837769504735, 1e-12);
    // At 10 kn: atan(0.01) = 0.5729387°; m = √(0.25 + 1 + 0.5729387²) = 1.2562877°.
    c.speed_over_ground_kn = 10.0;
    const double at10 = binnacle::observe_course_over_ground(100.0, 97.0, 2.0, c).m_deviation_deg;
    const double n10 = std::atan(0.01) / kDeg;
    EXPECT_NEAR(at10, std::sqrt(0.25 + 1 + n10 * n10), 1e-12);
    EXPECT_NEAR(at10, 1.2562877, 1e-7);
    // Monotone: the slower, the less certain; never below √(m_compass² + drift²).
    double previous = 0;
    for (double sog : {30.0, 20.0, 12.0, 8.0, 6.0, 5.0, 4.5, 4.0}) {
        c.speed_over_ground_kn = sog;
        const double m = binnacle::observe_course_over_ground(100.0, 97.0, 2.0, c).m_deviation_deg;
        EXPECT_GT(m, previous) << sog << " kn";
        EXPECT_GT(m, std::sqrt(1.25));
        previous = m;
    }
    // Variation error and a larger drift allowance add in quadrature: √(0.25 + 4 + 0.09 + 0.5729387²).
    HeadingErrors e;
    e.variation_deg = 0.3;
    c.speed_over_ground_kn = 10.0;
    c.drift_deg = 2.0;
    EXPECT_NEAR(binnacle::observe_course_over_ground(100.0, 97.0, 2.0, c, e).m_deviation_deg,
                std::sqrt(0.25 + 4 + 0.09 + n10 * n10), 1e-12);
}

TEST(CourseOverGround, AlwaysWarnsAboutCurrentAndLeeway) {
    CogConditions c;
    c.speed_over_ground_kn = 12.0;
    const auto ob = binnacle::observe_course_over_ground(0.5, 359.0, -1.0, c);
    EXPECT_NEAR(ob.deviation_deg, 2.5, 1e-12);  // 0.5 − (−1) − 359 = −357.5 → +2.5
    ASSERT_EQ(ob.warnings.size(), 1u);
    EXPECT_NE(ob.warnings[0].find("current"), std::string::npos) << ob.warnings[0];
    EXPECT_NE(ob.warnings[0].find("leeway"), std::string::npos) << ob.warnings[0];
    EXPECT_NE(ob.warnings[0].find("±1.0°"), std::string::npos) << ob.warnings[0];
}

TEST(CourseOverGround, RefusesBadInput) {
    CogConditions c;
    c.speed_over_ground_kn = 8;
    expect_field([&] { (void)binnacle::observe_course_over_ground(400, 100, 0, c); }, "course over ground");
    expect_field([&] { (void)binnacle::observe_course_over_ground(100, 100, -181, c); }, "variation");
    c.drift_deg = -1;
    expect_field([&] { (void)binnacle::observe_course_over_ground(100, 100, 0, c); }, "drift");
    c.drift_deg = 1;
    c.sog_noise_kn = std::nan("");
    expect_field([&] { (void)binnacle::observe_course_over_ground(100, 100, 0, c); }, "speed noise");
}
