// WMM2025 through GeographicLib against NOAA's published test values, and the input checks.
//
// Source of the values: NOAA NCEI / BGS, "WMM2025 test values" (WMM2025_TEST_VALUES.txt and the
// WMM2025testvalues.pdf of the technical report: dates 2025.0 and 2027.5, heights 0 and 100 km,
// 80°N 0°E, 0°N 120°E, 80°S 240°E; printed to 0.1 nT and 0.01°), and rows of the longer
// WMM2025_TestValues.txt of the WMM2025COF.zip (printed to 0.000001 nT and 0.01°). See
// docs/observations.md for how they were obtained.
#include <cmath>
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "binnacle/core/error.hpp"
#include "binnacle/sea/geomagnetism.hpp"

namespace {

using binnacle::FieldElements;
using binnacle::GeomagneticModel;

const GeomagneticModel& wmm() {
    static const GeomagneticModel m("wmm2025", BINNACLE_WMM_DATA_DIR);
    return m;
}

double angle_diff(double a, double b) { return std::remainder(a - b, 360.0); }

struct Row {
    double year, height_km, lat, lon;
    double X, Y, Z, H, F, I, D;
};

// The report's table: 0.1 nT and 0.01°.
constexpr Row report_rows[] = {
    {2025.0, 0, 80, 0, 6521.6, 145.9, 54791.5, 6523.2, 55178.5, 83.21, 1.28},
    {2025.0, 0, 0, 120, 39677.8, -109.6, -10580.2, 39677.9, 41064.3, -14.93, -0.16},
    {2025.0, 0, -80, 240, 6117.5, 15751.9, -52022.5, 16898.1, 54698.2, -72.00, 68.78},
    {2025.0, 100, 80, 0, 6216.0, 92.4, 52598.8, 6216.7, 52964.9, 83.26, 0.85},
    {2025.0, 100, 0, 120, 37688.6, -96.2, -10152.1, 37688.7, 39032.1, -15.08, -0.15},
    {2025.0, 100, -80, 240, 5907.6, 14780.3, -49540.7, 15917.1, 52035.0, -72.19, 68.21},
    {2027.5, 0, 80, 0, 6500.8, 294.5, 54869.4, 6507.5, 55253.9, 83.24, 2.59},
    {2027.5, 0, 0, 120, 39701.6, -167.4, -10381.8, 39702.0, 41036.9, -14.65, -0.24},
    {2027.5, 0, -80, 240, 6200.7, 15730.3, -51783.7, 16908.3, 54474.2, -71.92, 68.49},
    {2027.5, 100, 80, 0, 6196.7, 233.8, 52670.5, 6201.1, 53034.3, 83.29, 2.16},
    {2027.5, 100, 0, 120, 37711.5, -148.7, -9969.8, 37711.8, 39007.4, -14.81, -0.23},
    {2027.5, 100, -80, 240, 5984.0, 14760.1, -49317.7, 15927.0, 51825.7, -72.10, 67.93},
};

// Rows of the 100-row file: intensities to 0.000001 nT, angles to 0.01°.
constexpr Row file_rows[] = {
    {2025.0, 28, 89, -121, -255.388723, -1482.460628, 56194.288771, 1504.298146, 56214.419888, 88.47, -99.77},
    {2025.0, 65, 43, 93, 24299.852822, 210.517066, 50037.923998, 24300.764692, 55626.621348, 64.10, 0.50},
    {2025.0, 51, -33, 109, 21737.778822, -2090.274098, -52710.00392, 21838.046477, 57054.752538, -67.50, -5.49},
    {2025.5, 6, -36, -137, 23781.930678, 8786.698927, -32577.518648, 25353.230658, 41280.516301, -52.11, 20.28},
    {2025.5, 8, -66, 17, 15201.438652, -9925.501123, -30881.123197, 18154.870136, 35822.382382, -59.55, -33.14},
    {2026.0, 74, -57, 3, 13268.119649, -5498.179626, -23576.062921, 14362.206593, 27606.226129, -58.65, -22.51},
    {2026.0, 62, -14, 99, 33437.82863, -835.919473, -33100.922253, 33448.275663, 47058.03012, -44.70, -1.43},
    {2026.5, 14, 0, 80, 39431.415992, -2133.456168, -12188.838466, 39489.089663, 41327.424134, -17.15, -3.10},
    {2027.0, 37, -66, -5, 16390.771268, -5079.626554, -28608.243575, 17159.8365, 33360.029814, -59.04, -17.22},
    {2027.5, 73, -72, 95, -2912.418045, -12984.118939, -55399.217725, 13306.747292, 56974.931751, -76.49, -102.64},
};

void expect_row(const Row& r, double nt_tol, double deg_tol) {
    SCOPED_TRACE(testing::Message() << r.year << " " << r.height_km << " km " << r.lat << "," << r.lon);
    const FieldElements f = wmm().field(r.lat, r.lon, r.height_km * 1000.0, r.year);
    EXPECT_NEAR(f.X, r.X, nt_tol);
    EXPECT_NEAR(f.Y, r.Y, nt_tol);
    EXPECT_NEAR(f.Z, r.Z, nt_tol);
    EXPECT_NEAR(f.H, r.H, nt_tol);
    EXPECT_NEAR(f.F, r.F, nt_tol);
    EXPECT_NEAR(f.inclination, r.I, deg_tol);
    EXPECT_NEAR(angle_diff(f.declination, r.D), 0.0, deg_tol);
}

// Half a unit of the last printed digit, plus a hair for the rounding of the reference itself.
constexpr double nt_01 = 0.05 + 1e-6, deg_001 = 0.005 + 1e-6;

TEST(Wmm2025NoaaTestValues, ReportTableToPrintedPrecision) {
    for (const Row& r : report_rows) expect_row(r, nt_01, deg_001);
}

TEST(Wmm2025NoaaTestValues, TestValuesFileRows) {
    for (const Row& r : file_rows) expect_row(r, 1e-3, deg_001);
}

TEST(Wmm2025, InternalConsistency) {
    for (const Row& r : report_rows) {
        const FieldElements f = wmm().field(r.lat, r.lon, r.height_km * 1000.0, r.year);
        EXPECT_NEAR(f.H, std::hypot(f.X, f.Y), 1e-9 * f.F);
        EXPECT_NEAR(f.F, std::hypot(f.H, f.Z), 1e-9 * f.F);
        EXPECT_NEAR(f.declination, std::atan2(f.Y, f.X) * 180 / M_PI, 1e-9);
        EXPECT_NEAR(f.inclination, std::atan2(f.Z, f.H) * 180 / M_PI, 1e-9);
    }
}

// The secular variation is linear in time, so the annual changes equal a central difference exactly
// for X, Y, Z and very nearly for the derived elements.
TEST(Wmm2025, AnnualChangesMatchTheDifferenceOverAYear) {
    for (const Row& r : report_rows) {
        SCOPED_TRACE(testing::Message() << r.year << " " << r.lat << "," << r.lon);
        const double t = 2027.0, h = r.height_km * 1000.0;
        const FieldElements f = wmm().field(r.lat, r.lon, h, t);
        const FieldElements a = wmm().field(r.lat, r.lon, h, t - 0.5);
        const FieldElements b = wmm().field(r.lat, r.lon, h, t + 0.5);
        EXPECT_NEAR(f.X_per_year, b.X - a.X, 1e-6);
        EXPECT_NEAR(f.Y_per_year, b.Y - a.Y, 1e-6);
        EXPECT_NEAR(f.Z_per_year, b.Z - a.Z, 1e-6);
        EXPECT_NEAR(f.H_per_year, b.H - a.H, 0.05);
        EXPECT_NEAR(f.F_per_year, b.F - a.F, 0.05);
        EXPECT_NEAR(f.declination_per_year, angle_diff(b.declination, a.declination), 1e-3);
        EXPECT_NEAR(f.inclination_per_year, b.inclination - a.inclination, 1e-3);
    }
}

// NOAA's report rows give the annual change of D at 80°N 0°E, 2025.0, as about +0.52°/year (the
// declination goes from 1.28° to 2.59° in 2.5 years): check the sign and size.
// NOAA's secular-variation columns of the same report table (nT/yr, 0.1; °/yr, 0.01), as transcribed from
// WMM2025testvalues.pdf in GeoMagSharp's tests/GeoMagSharp.Tests/WMM2025ValidationTest.cs (its main-field
// rows there agree with report_rows above digit for digit). Checked to half the printed precision (plus
// 1e-9 for the decimal rounding of the printed value itself).
struct SvRow {
    double year, height_km, lat, lon;
    double Xdot, Ydot, Zdot, Hdot, Fdot, Idot, Ddot;
};
constexpr SvRow sv_rows[] = {
    {2025.0, 0, 80, 0, -8.3, 59.5, 31.1, -7.0, 30.1, 0.01, 0.52},
    {2025.0, 0, 0, 120, 9.5, -23.1, 79.4, 9.6, -11.2, 0.11, -0.03},
    {2025.0, 0, -80, 240, 33.3, -8.6, 95.5, 4.0, -89.6, 0.03, -0.12},
    {2025.0, 100, 80, 0, -7.7, 56.5, 28.7, -6.9, 27.6, 0.01, 0.52},
    {2025.0, 100, 0, 120, 9.2, -21.0, 72.9, 9.2, -10.0, 0.11, -0.03},
    {2025.0, 100, -80, 240, 30.6, -8.0, 89.2, 3.9, -83.8, 0.03, -0.11},
    {2027.5, 0, 80, 0, -8.3, 59.5, 31.1, -5.6, 30.3, 0.01, 0.53},
    {2027.5, 0, 0, 120, 9.5, -23.1, 79.4, 9.6, -10.7, 0.11, -0.03},
    {2027.5, 0, -80, 240, 33.3, -8.6, 95.5, 4.2, -89.5, 0.04, -0.12},
    {2027.5, 100, 80, 0, -7.7, 56.5, 28.7, -5.6, 27.8, 0.01, 0.52},
    {2027.5, 100, 0, 120, 9.2, -21.0, 72.9, 9.3, -9.7, 0.11, -0.03},
    {2027.5, 100, -80, 240, 30.6, -8.0, 89.2, 4.0, -83.7, 0.03, -0.11},
};

TEST(Wmm2025NoaaTestValues, SecularVariationToPrintedPrecision) {
    for (const SvRow& r : sv_rows) {
        const FieldElements f = wmm().field(r.lat, r.lon, 1000.0 * r.height_km, r.year);
        const std::string where = testing::PrintToString(r.year) + " " + testing::PrintToString(r.height_km) +
                                  " km " + testing::PrintToString(r.lat) + " " + testing::PrintToString(r.lon);
        constexpr double nT = 0.05 + 1e-9, deg = 0.005 + 1e-9;
        EXPECT_NEAR(f.X_per_year, r.Xdot, nT) << where;
        EXPECT_NEAR(f.Y_per_year, r.Ydot, nT) << where;
        EXPECT_NEAR(f.Z_per_year, r.Zdot, nT) << where;
        EXPECT_NEAR(f.H_per_year, r.Hdot, nT) << where;
        EXPECT_NEAR(f.F_per_year, r.Fdot, nT) << where;
        EXPECT_NEAR(f.inclination_per_year, r.Idot, deg) << where;
        EXPECT_NEAR(f.declination_per_year, r.Ddot, deg) << where;
    }
}

TEST(Wmm2025, DeclinationChangeAgreesWithTheTable) {
    const FieldElements f = wmm().field(80, 0, 0, 2025.0);
    EXPECT_NEAR(f.declination_per_year, (2.59 - 1.28) / 2.5, 0.01);
}

TEST(Wmm2025Validity, RefusesOutside2025To2030) {
    EXPECT_THROW(wmm().field(0, 120, 0, 2024.99), binnacle::InputError);
    EXPECT_THROW(wmm().field(0, 120, 0, 2030.01), binnacle::InputError);
    EXPECT_NO_THROW(wmm().field(0, 120, 0, 2025.0));
    EXPECT_NO_THROW(wmm().field(0, 120, 0, 2030.0));
    EXPECT_TRUE(wmm().valid_at(2027.5));
    EXPECT_FALSE(wmm().valid_at(2030.01));
    EXPECT_DOUBLE_EQ(wmm().min_time(), 2025.0);
    EXPECT_DOUBLE_EQ(wmm().max_time(), 2030.0);
    try {
        wmm().field(0, 120, 0, 2024.99);
        FAIL();
    } catch (const binnacle::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("2024.99"), std::string::npos) << e.what();
        EXPECT_EQ(e.field(), "date");
    }
}

TEST(Wmm2025Validity, AllowOutsideExtrapolates) {
    const FieldElements f = wmm().field(0, 120, 0, 2030.5, true);
    EXPECT_TRUE(std::isfinite(f.declination));
}

TEST(Wmm2025Inputs, BadLatLonHeight) {
    using binnacle::InputError;
    EXPECT_THROW(wmm().field(90.01, 0, 0, 2026), InputError);
    EXPECT_THROW(wmm().field(-91, 0, 0, 2026), InputError);
    EXPECT_THROW(wmm().field(NAN, 0, 0, 2026), InputError);
    EXPECT_THROW(wmm().field(0, INFINITY, 0, 2026), InputError);
    EXPECT_THROW(wmm().field(0, 0, NAN, 2026), InputError);
    EXPECT_THROW(wmm().field(0, 0, 0, NAN), InputError);
    EXPECT_THROW(wmm().field(0, 0, -1000.5, 2026), InputError);
    EXPECT_THROW(wmm().field(0, 0, 850000.5, 2026), InputError);
    EXPECT_NO_THROW(wmm().field(0, 0, -1000, 2026));
    EXPECT_NO_THROW(wmm().field(0, 0, 850000, 2026));
    EXPECT_NO_THROW(wmm().field(90, 0, 0, 2026));
    EXPECT_NO_THROW(wmm().field(0, 540, 0, 2026));  // longitudes wrap
}

TEST(Wmm2025Inputs, MissingModelIsAnInputError) {
    EXPECT_THROW(GeomagneticModel("wmm2025", "/nonexistent/dir"), binnacle::InputError);
    EXPECT_THROW(GeomagneticModel("nosuchmodel", BINNACLE_WMM_DATA_DIR), binnacle::InputError);
}

TEST(Wmm2025Inputs, DefaultDataDirHonoursBinnacleData) {
    const char* old = std::getenv("BINNACLE_DATA");
    const std::string saved = old ? old : "";
    ::setenv("BINNACLE_DATA", "/some/where", 1);
    EXPECT_EQ(GeomagneticModel::default_data_dir(), "/some/where");
    ::unsetenv("BINNACLE_DATA");
    EXPECT_NO_THROW(GeomagneticModel::wmm2025());  // the build tree's data/wmm
    if (old) ::setenv("BINNACLE_DATA", saved.c_str(), 1);
}

TEST(Wmm2025, ModelNameAndDescription) {
    EXPECT_EQ(wmm().name(), "wmm2025");
    EXPECT_EQ(wmm().description(), "World Magnetic Model 2025");
    EXPECT_DOUBLE_EQ(wmm().min_height(), -1000.0);
    EXPECT_DOUBLE_EQ(wmm().max_height(), 850000.0);
}

TEST(DecimalYear, FromDate) {
    using binnacle::decimal_year_from_date;
    EXPECT_DOUBLE_EQ(decimal_year_from_date("2025-01-01"), 2025.0);
    EXPECT_DOUBLE_EQ(decimal_year_from_date("2025-12-31"), 2025.0 + 364.0 / 365.0);
    EXPECT_DOUBLE_EQ(decimal_year_from_date("2024-07-02"), 2024.5);  // leap year: day 184 of 366
    EXPECT_DOUBLE_EQ(decimal_year_from_date("2028-02-29"), 2028.0 + 59.0 / 366.0);
    EXPECT_DOUBLE_EQ(decimal_year_from_date("2027-07-02"), 2027.0 + 182.0 / 365.0);
    for (const char* bad : {"2025-02-29", "2025-13-01", "2025-00-10", "2025-04-31", "2025-1-1", "25-01-01", "",
                            "2025/01/01", "2025-01-0x"})
        EXPECT_THROW(decimal_year_from_date(bad), binnacle::InputError) << bad;
}

TEST(DecimalYear, ParseDateOrDecimalYear) {
    using binnacle::parse_decimal_year;
    EXPECT_DOUBLE_EQ(parse_decimal_year("2027.5"), 2027.5);
    EXPECT_DOUBLE_EQ(parse_decimal_year("2026"), 2026.0);
    EXPECT_DOUBLE_EQ(parse_decimal_year("2026-01-01"), 2026.0);
    for (const char* bad : {"", "abc", "2027.5x", "nan", "inf", "1e3", "27.5", "-2027"})
        EXPECT_THROW(parse_decimal_year(bad), binnacle::InputError) << bad;
}

TEST(Coordinates, NavigatorsNotation) {
    using binnacle::parse_latitude;
    using binnacle::parse_longitude;
    EXPECT_DOUBLE_EQ(parse_latitude("54.5"), 54.5);
    EXPECT_DOUBLE_EQ(parse_latitude("-33.9"), -33.9);
    EXPECT_DOUBLE_EQ(parse_latitude("54°30'N"), 54.5);
    EXPECT_DOUBLE_EQ(parse_latitude("54°30′S"), -54.5);
    EXPECT_DOUBLE_EQ(parse_latitude("54 30 s"), -54.5);
    EXPECT_DOUBLE_EQ(parse_latitude("N54 30"), 54.5);
    EXPECT_DOUBLE_EQ(parse_latitude("33°52.5'S"), -(33 + 52.5 / 60));
    EXPECT_DOUBLE_EQ(parse_latitude("10°30'36\"N"), 10.51);
    EXPECT_DOUBLE_EQ(parse_longitude("18°40'E"), 18 + 40.0 / 60);
    EXPECT_DOUBLE_EQ(parse_longitude("70 30 W"), -70.5);
    EXPECT_DOUBLE_EQ(parse_longitude("5W"), -5);
    EXPECT_DOUBLE_EQ(parse_longitude("-180"), -180);
    EXPECT_DOUBLE_EQ(parse_latitude("-0 30"), -0.5);
    for (const char* bad : {"", "N", "91", "90.5N", "54°60'N", "54.5 30 N", "-54N", "54E", "abc", "54 30 20 10",
                            "nan", "inf", "54,5"})
        EXPECT_THROW(parse_latitude(bad), binnacle::InputError) << bad;
    EXPECT_DOUBLE_EQ(parse_longitude("240"), 240);
    for (const char* bad : {"361", "-181", "18N", "+18E", "200W", "240E"}) EXPECT_THROW(parse_longitude(bad), binnacle::InputError) << bad;
}

}  // namespace
