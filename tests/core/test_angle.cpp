// angle.hpp: parsing of the navigator's notation, the wrapping functions, the value types' arithmetic and
// the formatting rules of docs/conventions.md. Every expectation here is a hand-computed literal.
#include <charconv>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "binnacle/core/angle.hpp"
#include "binnacle/core/error.hpp"

namespace {

using binnacle::Correction;
using binnacle::Course;
using binnacle::InputError;
using binnacle::pi;

struct Parsed {
    const char* text;
    double degrees;
};

// ---------------------------------------------------------------------------------------------------------
// Parsing: accepted notation
// ---------------------------------------------------------------------------------------------------------

TEST(AngleParse, CorrectionAcceptsNavigatorNotation) {
    const std::vector<Parsed> cases = {
        {"3.5", 3.5},
        {"-2", -2.0},
        {"+1.25", 1.25},
        {"3.5E", 3.5},
        {"2W", -2.0},
        {"3\xC2\xB0" "30'E", 3.5},          // 3°30'E, UTF-8 degree sign
        {"3\xC2\xB0" "30\xE2\x80\xB2W", -3.5},  // 3°30′W, prime
        {"3 30 W", -3.5},
        {"3 30 E", 3.5},
        {"3d30'E", 3.5},
        {"0.5e", 0.5},
        {"0.5 e", 0.5},
        {"2 w", -2.0},
        {"2\xC2\xB0W", -2.0},
        {"\xE2\x88\x92" "2", -2.0},  // U+2212 minus sign
        {" 3.5 ", 3.5},
        {".5", 0.5},
        {"0", 0.0},
        {"180", 180.0},
        {"180W", 180.0},  // 180° west is the same correction as 180° east: (-180, 180] keeps +180
    };
    for (const auto& c : cases) {
        SCOPED_TRACE(c.text);
        EXPECT_EQ(Correction::parse(c.text).degrees(), c.degrees);
    }
    // 3°30'15"E = 3 + 30/60 + 15/3600 = 3.5041666…
    EXPECT_NEAR(Correction::parse("3\xC2\xB0" "30'15\"E").degrees(), 3.0 + 30.0 / 60.0 + 15.0 / 3600.0, 1e-13);
}

TEST(AngleParse, CourseAcceptsNavigatorNotation) {
    const std::vector<Parsed> cases = {
        {"045", 45.0},   {"45.5", 45.5},  {"45\xC2\xB0" "30'", 45.5}, {"45 30", 45.5}, {"NE", 45.0},
        {"ne", 45.0},    {"SSW", 202.5},  {"N", 0.0},                {"NNE", 22.5},   {"E", 90.0},
        {"S", 180.0},    {"W", 270.0},    {"NNW", 337.5},            {"WSW", 247.5},  {"360", 0.0},
        {"360.0", 0.0},  {"0", 0.0},      {" 045 ", 45.0},           {"-0", 0.0},     {"359.5", 359.5},
    };
    for (const auto& c : cases) {
        SCOPED_TRACE(c.text);
        const double got = Course::parse(c.text).degrees();
        EXPECT_EQ(got, c.degrees);
        EXPECT_FALSE(std::signbit(got));
    }
    EXPECT_NEAR(Course::parse("359\xC2\xB0" "59'59\"").degrees(), 359.0 + 59.0 / 60.0 + 59.0 / 3600.0, 1e-12);
}

// ---------------------------------------------------------------------------------------------------------
// Parsing: refusals
// ---------------------------------------------------------------------------------------------------------

void expect_correction_refused(const std::string& text) {
    SCOPED_TRACE("correction \"" + text + "\"");
    try {
        (void)Correction::parse(text);
        ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
        // The message names the text (docs: "Throws InputError naming the text and the reason").
        if (!text.empty()) {
            EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
        }
    }
}

void expect_course_refused(const std::string& text) {
    SCOPED_TRACE("course \"" + text + "\"");
    try {
        (void)Course::parse(text);
        ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
        if (!text.empty()) {
            EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
        }
    }
}

TEST(AngleParse, CorrectionRefusals) {
    for (const char* t : {"", " ", "abc", "3.5X", "-2W", "+3E", "-2 w", "3\xC2\xB0" "75'", "3 60 E", "3\xC2\xB0" "30'60\"",
                          "3.5\xC2\xB0" "30'", "nan", "NaN", "inf", "-inf", "1e5", "1.5e-3", "181", "-181", "180.5", "E",
                          "3.5EE", "3,5", "0x10", "--2"})
        expect_correction_refused(t);
}

TEST(AngleParse, CourseRefusals) {
    for (const char* t : {"", " ", "abc", "3.5X", "3.5E", "2W", "-2W", "3\xC2\xB0" "75'", "nan", "inf", "1e5", "-10", "-0.5",
                          "361", "360.5", "400", "NEE", "NXE", "45,5"})
        expect_course_refused(t);
}

TEST(AngleParse, RefusalMessageGivesTheReason) {
    try {
        (void)Correction::parse("-2W");
        FAIL() << "accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("ambiguous"), std::string::npos) << e.what();
    }
    try {
        (void)Correction::parse("3\xC2\xB0" "75'");
        FAIL() << "accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("60"), std::string::npos) << e.what();
    }
}

// ---------------------------------------------------------------------------------------------------------
// Wrapping
// ---------------------------------------------------------------------------------------------------------

TEST(AngleWrap, Wrap360AtTheEdges) {
    struct Case {
        double in, out;
    };
    for (const Case c : {Case{0, 0}, Case{360, 0}, Case{-0.0, 0}, Case{720, 0}, Case{-180, 180}, Case{180, 180},
                         Case{540, 180}, Case{-360, 0}, Case{-10, 350}, Case{370, 10}, Case{359.5, 359.5},
                         Case{-720, 0}, Case{3600, 0}, Case{-1e-20, 0}}) {
        SCOPED_TRACE(c.in);
        const double w = binnacle::wrap_360(c.in);
        EXPECT_EQ(w, c.out);
        EXPECT_FALSE(std::signbit(w));  // never -0
    }
}

TEST(AngleWrap, Wrap180AtTheEdges) {
    struct Case {
        double in, out;
    };
    for (const Case c : {Case{0, 0}, Case{360, 0}, Case{-0.0, 0}, Case{720, 0}, Case{-180, 180}, Case{180, 180},
                         Case{540, 180}, Case{-540, 180}, Case{190, -170}, Case{-190, 170}, Case{179.5, 179.5},
                         Case{-179.5, -179.5}, Case{-360, 0}}) {
        SCOPED_TRACE(c.in);
        const double w = binnacle::wrap_180(c.in);
        EXPECT_EQ(w, c.out);
        if (c.out == 0.0) {
            EXPECT_FALSE(std::signbit(w));  // never -0
        }
    }
}

TEST(AngleWrap, WrapPiAtTheEdges) {
    // 2π and 4π are pi·2^k exactly in binary, so these reductions are exact.
    EXPECT_EQ(binnacle::wrap_pi(0.0), 0.0);
    EXPECT_EQ(binnacle::wrap_pi(-0.0), 0.0);  // ±0 both compare equal to 0: either is in (-π, π]
    EXPECT_EQ(binnacle::wrap_pi(2.0 * pi), 0.0);
    EXPECT_EQ(binnacle::wrap_pi(4.0 * pi), 0.0);
    EXPECT_EQ(binnacle::wrap_pi(pi), pi);
    EXPECT_EQ(binnacle::wrap_pi(-pi), pi);    // -180° ↦ +180°
    const double w = binnacle::wrap_pi(3.0 * pi);  // 540°: 3π is not exact in binary, ±π within rounding
    EXPECT_GT(w, -pi);
    EXPECT_LE(w, pi);
    EXPECT_NEAR(std::fabs(w), pi, 1e-15);
    EXPECT_NEAR(binnacle::wrap_pi(pi / 2 + 2 * pi), pi / 2, 1e-15);
    EXPECT_NEAR(binnacle::wrap_pi(-pi / 2 - 2 * pi), -pi / 2, 1e-15);
}

TEST(AngleWrap, RandomValuesLandInRangeAndDifferByWholeTurns) {
    std::mt19937_64 rng(0x5eed0001);
    std::uniform_real_distribution<double> u(-1e5, 1e5);
    for (int i = 0; i < 20000; ++i) {
        const double x = u(rng);
        const double w360 = binnacle::wrap_360(x), w180 = binnacle::wrap_180(x);
        ASSERT_GE(w360, 0.0);
        ASSERT_LT(w360, 360.0);
        ASSERT_GT(w180, -180.0);
        ASSERT_LE(w180, 180.0);
        const double turns360 = (x - w360) / 360.0, turns180 = (x - w180) / 360.0;
        ASSERT_NEAR(turns360, std::round(turns360), 1e-9) << x;
        ASSERT_NEAR(turns180, std::round(turns180), 1e-9) << x;
        const double r = binnacle::deg_to_rad(x), wpi = binnacle::wrap_pi(r);
        ASSERT_GT(wpi, -pi);
        ASSERT_LE(wpi, pi);
        const double turnspi = (r - wpi) / (2 * pi);
        ASSERT_NEAR(turnspi, std::round(turnspi), 1e-9) << x;
    }
}

TEST(AngleUnits, DegreesAndRadians) {
    EXPECT_DOUBLE_EQ(binnacle::deg_to_rad(180.0), pi);
    EXPECT_DOUBLE_EQ(binnacle::rad_to_deg(pi), 180.0);
    EXPECT_NEAR(binnacle::deg_to_rad(1.0), 0.017453292519943295, 1e-18);
    EXPECT_NEAR(binnacle::rad_to_deg(1.0), 57.29577951308232, 1e-13);
}

// ---------------------------------------------------------------------------------------------------------
// The value types
// ---------------------------------------------------------------------------------------------------------

TEST(AngleTypes, CourseFromDegreesWrapsAndRefusesNonFinite) {
    EXPECT_EQ(Course::from_degrees(-10).degrees(), 350.0);
    EXPECT_EQ(Course::from_degrees(360).degrees(), 0.0);
    EXPECT_EQ(Course::from_degrees(725).degrees(), 5.0);
    EXPECT_NEAR(Course::from_radians(pi / 2).degrees(), 90.0, 1e-13);
    EXPECT_NEAR(Course::from_degrees(90).radians(), pi / 2, 1e-15);
    EXPECT_THROW((void)Course::from_degrees(std::numeric_limits<double>::quiet_NaN()), InputError);
    EXPECT_THROW((void)Course::from_degrees(std::numeric_limits<double>::infinity()), InputError);
    EXPECT_THROW((void)Correction::from_degrees(-std::numeric_limits<double>::infinity()), InputError);
    EXPECT_THROW((void)Correction::from_degrees(std::numeric_limits<double>::quiet_NaN()), InputError);
}

TEST(AngleTypes, CorrectionRangeAndSign) {
    EXPECT_EQ(Correction::from_degrees(190).degrees(), -170.0);
    EXPECT_EQ(Correction::from_degrees(-180).degrees(), 180.0);
    EXPECT_EQ(Correction::from_degrees(180).degrees(), 180.0);
    EXPECT_TRUE(Correction::from_degrees(0.1).easterly());
    EXPECT_FALSE(Correction::from_degrees(-0.1).easterly());
    EXPECT_FALSE(Correction::from_degrees(0).easterly());
    EXPECT_EQ((-Correction::from_degrees(3.5)).degrees(), -3.5);
    EXPECT_EQ((-Correction::from_degrees(180)).degrees(), 180.0);
    EXPECT_EQ((Correction::from_degrees(170) + Correction::from_degrees(20)).degrees(), -170.0);
    EXPECT_EQ((Correction::from_degrees(3.5) + Correction::from_degrees(-3.0)).degrees(), 0.5);
}

TEST(AngleTypes, CourseArithmeticFollowsTheConventions) {
    // magnetic = compass + deviation; the difference of two courses is a correction in (-180, 180].
    EXPECT_EQ((Course::from_degrees(350) + Correction::from_degrees(20)).degrees(), 10.0);
    EXPECT_EQ((Course::from_degrees(10) - Correction::from_degrees(20)).degrees(), 350.0);
    EXPECT_EQ((Course::from_degrees(10) - Course::from_degrees(350)).degrees(), 20.0);
    EXPECT_EQ((Course::from_degrees(350) - Course::from_degrees(10)).degrees(), -20.0);
    EXPECT_EQ((Course::from_degrees(0) - Course::from_degrees(180)).degrees(), 180.0);
    EXPECT_EQ((Course::from_degrees(180) - Course::from_degrees(0)).degrees(), 180.0);
    EXPECT_EQ(Course::from_degrees(45), Course::parse("NE"));
}

// ---------------------------------------------------------------------------------------------------------
// Formatting
// ---------------------------------------------------------------------------------------------------------

// Found by the fuzzers (swing_csv, adjust_session): a writer printed 1.5e-30 as "0" or "1.5e-30", and its
// reader (which takes "3.5E" for 3.5° east, so no exponents) refused the file or read another number.
TEST(AngleFormat, ExactDecimalReadsBackToTheSameDoubleWithoutAnExponent) {
    EXPECT_EQ(binnacle::exact_decimal(0.0), "0");
    EXPECT_EQ(binnacle::exact_decimal(-0.0), "0");
    EXPECT_EQ(binnacle::exact_decimal(1.25), "1.25");
    EXPECT_EQ(binnacle::exact_decimal(-3.5), "-3.5");
    EXPECT_EQ(binnacle::exact_decimal(1.5e-7), "0.00000015");
    EXPECT_EQ(binnacle::exact_decimal(-2e-5), "-0.00002");
    EXPECT_EQ(binnacle::exact_decimal(1e21), "1000000000000000000000");
    EXPECT_EQ(binnacle::exact_decimal(1.25e17), "125000000000000000");
    EXPECT_THROW((void)binnacle::exact_decimal(std::nan("")), binnacle::DomainError);
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> mantissa(-10.0, 10.0);
    std::uniform_int_distribution<int> exponent(-1075, 1019);  // subnormals to near the largest double
    for (int i = 0; i < 20000; ++i) {
        const double v = std::ldexp(mantissa(rng), exponent(rng));
        const std::string s = binnacle::exact_decimal(v);
        ASSERT_EQ(s.find_first_of("eE"), std::string::npos) << s;
        double back = 0;
        const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), back, std::chars_format::fixed);
        ASSERT_TRUE(ec == std::errc() && p == s.data() + s.size()) << s;
        ASSERT_EQ(back, v) << s;
    }
}

TEST(AngleFormat, FormatNumberNeverPrintsNegativeZero) {
    EXPECT_EQ(binnacle::format_number(1.25, 2), "1.25");
    EXPECT_EQ(binnacle::format_number(1.25, 2, true), "+1.25");
    EXPECT_EQ(binnacle::format_number(-1.25, 2), "-1.25");
    EXPECT_EQ(binnacle::format_number(-1.25, 2, true), "-1.25");
    EXPECT_EQ(binnacle::format_number(-0.0, 1), "0.0");
    EXPECT_EQ(binnacle::format_number(-0.04, 1), "0.0");
    EXPECT_EQ(binnacle::format_number(-0.4, 0), "0");
    EXPECT_EQ(binnacle::format_number(-1e-12, 3), "0.000");
    EXPECT_EQ(binnacle::format_number(-0.06, 1), "-0.1");
    EXPECT_EQ(binnacle::format_number(12.0, 0), "12");
    EXPECT_EQ(binnacle::format_number(3.14159, 4), "3.1416");
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> tiny(-0.049, 0.0);
    for (int i = 0; i < 1000; ++i) {
        const std::string s = binnacle::format_number(tiny(rng), 1);
        ASSERT_EQ(s, "0.0");
    }
}

TEST(AngleFormat, FormatCorrectionNavigatorNotation) {
    using binnacle::format_correction;
    using binnacle::format_correction_ascii;
    EXPECT_EQ(format_correction(Correction::from_degrees(3.5)), "3.5\xC2\xB0" "E");
    EXPECT_EQ(format_correction(Correction::from_degrees(-2)), "2.0\xC2\xB0" "W");
    EXPECT_EQ(format_correction(Correction::from_degrees(0)), "0.0\xC2\xB0");
    EXPECT_EQ(format_correction(Correction::from_degrees(1e-9)), "0.0\xC2\xB0");
    EXPECT_EQ(format_correction(Correction::from_degrees(-1e-9)), "0.0\xC2\xB0");
    EXPECT_EQ(format_correction(Correction::from_degrees(-0.04)), "0.0\xC2\xB0");
    EXPECT_EQ(format_correction(Correction::from_degrees(-0.0)), "0.0\xC2\xB0");
    EXPECT_EQ(format_correction(Correction::from_degrees(10.25), 2), "10.25\xC2\xB0" "E");
    EXPECT_EQ(format_correction(Correction::from_degrees(-0.004), 2), "0.00\xC2\xB0");
    EXPECT_EQ(format_correction(Correction::from_degrees(-0.006), 2), "0.01\xC2\xB0" "W");
    EXPECT_EQ(format_correction(Correction::from_degrees(180)), "180.0\xC2\xB0" "E");
    EXPECT_EQ(format_correction(Correction::from_degrees(12.0), 0), "12\xC2\xB0" "E");
    EXPECT_EQ(format_correction_ascii(Correction::from_degrees(3.5)), "3.5E");
    EXPECT_EQ(format_correction_ascii(Correction::from_degrees(-2)), "2.0W");
    EXPECT_EQ(format_correction_ascii(Correction::from_degrees(1e-9)), "0.0");
    for (const char* t : {"3.5E", "2.0W", "0.0", "12.25E"}) {
        // What the ASCII form prints, the parser reads back.
        const Correction c = Correction::parse(t);
        EXPECT_EQ(Correction::parse(format_correction_ascii(c, 2)).degrees(), c.degrees()) << t;
    }
}

TEST(AngleFormat, FormatCourseThreeDigitsAndNoThreeSixty) {
    using binnacle::format_course;
    EXPECT_EQ(format_course(Course::from_degrees(45)), "045.0\xC2\xB0");
    EXPECT_EQ(format_course(Course::from_degrees(0)), "000.0\xC2\xB0");
    EXPECT_EQ(format_course(Course::from_degrees(7.5)), "007.5\xC2\xB0");
    EXPECT_EQ(format_course(Course::from_degrees(123.456), 2), "123.46\xC2\xB0");
    EXPECT_EQ(format_course(Course::from_degrees(5), 0), "005\xC2\xB0");
    EXPECT_EQ(format_course(Course::from_degrees(359.94)), "359.9\xC2\xB0");
    // 359.96 rounds to 360.0 at one decimal: that is north, printed 000.0°.
    EXPECT_EQ(format_course(Course::from_degrees(359.96)), "000.0\xC2\xB0");
    EXPECT_EQ(format_course(Course::from_degrees(359.7), 0), "000\xC2\xB0");
    EXPECT_EQ(format_course(Course::from_degrees(359.9999999), 6), "000.000000\xC2\xB0");
    EXPECT_EQ(format_course(Course::from_degrees(359.9999994), 6), "359.999999\xC2\xB0");
    // Whatever the value, a formatted course never starts with 360.
    for (int i = 0; i < 1000; ++i) {
        const double v = 359.0 + i * 0.001;
        for (int d = 0; d <= 3; ++d) ASSERT_NE(format_course(Course::from_degrees(v), d).rfind("360", 0), 0u) << v;
    }
}

}  // namespace
