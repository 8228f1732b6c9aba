// The sun through ERFA against checks that do not use ERFA: the declination at a solstice and an
// equinox, the altitude and azimuth at the meridian transit, the morning/afternoon symmetry, Meeus'
// worked example 25.a, and the Astronomical Almanac's low-precision formulas for the sun (good to
// 0.01° for 1950–2050) at ~50 instants across dates, both hemispheres, high and low altitudes and across
// midnight UTC.
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "binnacle/core/angle.hpp"
#include "binnacle/core/error.hpp"
#include "binnacle/sea/sun.hpp"

namespace {

using binnacle::InputError;
using binnacle::UtcTime;

constexpr double d2r = std::numbers::pi / 180.0;

double adiff(double a, double b) {
    return std::remainder(a - b, 360.0);
}

UtcTime utc(int y, int mo, int d, int h, int mi, double s = 0) {
    UtcTime t;
    t.year = y;
    t.month = mo;
    t.day = d;
    t.hour = h;
    t.minute = mi;
    t.second = s;
    return t;
}

// Julian day number of a Gregorian date at 0h (Fliegel & Van Flandern), plus the time of day.
double julian_date(const UtcTime& t) {
    const int a = (14 - t.month) / 12;
    const int y = t.year + 4800 - a;
    const int m = t.month + 12 * a - 3;
    const long jdn = t.day + (153 * m + 2) / 5 + 365L * y + y / 4 - y / 100 + y / 400 - 32045;
    return static_cast<double>(jdn) - 0.5 + (t.hour + (t.minute + t.second / 60.0) / 60.0) / 24.0;
}

// UtcTime plus whole seconds (through the JD, fine away from leap seconds).
UtcTime plus_seconds(const UtcTime& t, double s) {
    double jd = julian_date(t) + s / 86400.0 + 0.5;
    const long z = static_cast<long>(std::floor(jd));
    double f = jd - static_cast<double>(z);
    const long alpha = static_cast<long>(std::floor((static_cast<double>(z) - 1867216.25) / 36524.25));
    const long a = z + 1 + alpha - alpha / 4;
    const long b = a + 1524;
    const long c = static_cast<long>(std::floor((static_cast<double>(b) - 122.1) / 365.25));
    const long d = static_cast<long>(std::floor(365.25 * static_cast<double>(c)));
    const long e = static_cast<long>(std::floor(static_cast<double>(b - d) / 30.6001));
    UtcTime r;
    r.day = static_cast<int>(b - d - static_cast<long>(std::floor(30.6001 * static_cast<double>(e))));
    r.month = static_cast<int>(e < 14 ? e - 1 : e - 13);
    r.year = static_cast<int>(r.month > 2 ? c - 4716 : c - 4715);
    double secs = std::round(f * 86400.0 * 1000.0) / 1000.0;
    r.hour = static_cast<int>(secs / 3600);
    secs -= r.hour * 3600.0;
    r.minute = static_cast<int>(secs / 60);
    r.second = secs - r.minute * 60.0;
    return r;
}

// The Astronomical Almanac's "low precision formulas for the sun" (section C), with GMST and the sun's
// horizontal parallax; UT1 = UTC, ΔT ignored (the formulas' own error is larger).
struct LowPrecision {
    double az, alt, dec, ha;
};
LowPrecision low_precision(const UtcTime& t, double lat, double lon) {
    const double n = julian_date(t) - 2451545.0;
    const double L = 280.460 + 0.9856474 * n;
    const double g = (357.528 + 0.9856003 * n) * d2r;
    const double lambda = (L + 1.915 * std::sin(g) + 0.020 * std::sin(2 * g)) * d2r;
    const double eps = (23.439 - 0.0000004 * n) * d2r;
    const double ra = std::atan2(std::cos(eps) * std::sin(lambda), std::cos(lambda));
    const double dec = std::asin(std::sin(eps) * std::sin(lambda));
    const double r_au = 1.00014 - 0.01671 * std::cos(g) - 0.00014 * std::cos(2 * g);
    const double gmst = 280.46061837 + 360.98564736629 * n;
    const double ha = (gmst + lon) * d2r - ra;
    const double phi = lat * d2r;
    const double sin_alt = std::sin(phi) * std::sin(dec) + std::cos(phi) * std::cos(dec) * std::cos(ha);
    double alt = std::asin(sin_alt);
    const double az =
        std::atan2(-std::cos(dec) * std::sin(ha),
                   std::sin(dec) * std::cos(phi) - std::cos(dec) * std::sin(phi) * std::cos(ha));
    alt -= std::asin(std::sin(8.794 / 3600.0 * d2r / r_au) * std::cos(alt));
    return {binnacle::wrap_360(az / d2r), alt / d2r, dec / d2r, binnacle::wrap_180(ha / d2r)};
}

// The UTC of the upper transit (hour angle 0) nearest to `guess`, by the secant method on sun_position.
UtcTime transit(UtcTime guess, double lat, double lon) {
    for (int i = 0; i < 6; ++i) {
        const double h = binnacle::sun_position(guess, lat, lon).hour_angle;
        guess = plus_seconds(guess, -h / 360.0 * 86400.0 * (1.0 / 1.0027));
    }
    return guess;
}

TEST(SunPosition, DeclinationAtTheSolsticeAndTheEquinox) {
    // June solstice 2026: 21 June 08:24 UTC; March equinox 2026: 20 March 14:46 UTC; December solstice
    // 2026: 21 December 20:50 UTC (USNO's "Earth's seasons"). Obliquity 23.436°.
    EXPECT_NEAR(binnacle::sun_position(utc(2026, 6, 21, 8, 24), 0, 0).declination, 23.436, 0.01);
    EXPECT_NEAR(binnacle::sun_position(utc(2026, 3, 20, 14, 46), 0, 0).declination, 0.0, 0.01);
    EXPECT_NEAR(binnacle::sun_position(utc(2026, 12, 21, 20, 50), 0, 0).declination, -23.436, 0.01);
}

TEST(SunPosition, MeeusExample25a) {
    // Meeus, Astronomical Algorithms, ex. 25.a: 1992 Oct 13.0 TD, apparent δ = −7°47'06" (ΔT ≈ 59 s).
    const auto s = binnacle::sun_position(utc(1992, 10, 12, 23, 59, 1), 0, 0);
    EXPECT_NEAR(s.declination, -(7 + 47.0 / 60 + 6.0 / 3600), 0.003);
}

TEST(SunPosition, TransitAltitudeAndAzimuthBothHemispheres) {
    struct Case {
        UtcTime day;
        double lat, lon, az;
    };
    const std::vector<Case> cases = {
        {utc(2026, 6, 21, 12, 0), 54.5, 18.67, 180},  {utc(2026, 12, 21, 12, 0), 54.5, 18.67, 180},
        {utc(2026, 3, 20, 12, 0), -33.86, 151.21, 0}, {utc(2027, 1, 5, 12, 0), -45.0, -60.0, 0},
        {utc(2026, 6, 21, 12, 0), 5.0, -120.0, 0},  // dec > lat: the sun transits north
        {utc(2026, 9, 23, 12, 0), 70.0, 25.0, 180},
    };
    for (const auto& c : cases) {
        // The guess: local mean noon.
        const UtcTime t = transit(plus_seconds(c.day, -c.lon / 15.0 * 3600.0), c.lat, c.lon);
        const auto s = binnacle::sun_position(t, c.lat, c.lon);
        EXPECT_NEAR(s.hour_angle, 0.0, 1e-4) << c.lat;
        EXPECT_NEAR(s.altitude, 90.0 - std::abs(c.lat - s.declination), 0.005) << c.lat;
        EXPECT_NEAR(adiff(s.azimuth, c.az), 0.0, 0.01) << c.lat;
    }
}

TEST(SunPosition, MorningAndAfternoonAreSymmetricAboutTheMeridian) {
    // At the solstice the declination is stationary, so ±3 h from transit mirror each other.
    for (const double lat : {50.0, -35.0}) {
        const UtcTime t = transit(utc(2026, 6, 21, 12, 0), lat, 0.0);
        const auto am = binnacle::sun_position(plus_seconds(t, -3 * 3600.0), lat, 0.0);
        const auto pm = binnacle::sun_position(plus_seconds(t, 3 * 3600.0), lat, 0.0);
        EXPECT_NEAR(adiff(am.azimuth + pm.azimuth, 360.0), 0.0, 0.02) << lat;
        EXPECT_NEAR(am.altitude, pm.altitude, 0.01) << lat;
        EXPECT_NEAR(am.hour_angle, -pm.hour_angle, 0.02) << lat;
    }
}

TEST(SunPosition, AgreesWithTheAlmanacLowPrecisionFormulas) {
    // ~50 instants: dates 1995–2045, latitudes 65°S … 69°N, all longitudes, the sun high, low and below
    // the horizon, and instants either side of midnight UTC.
    std::vector<std::pair<UtcTime, std::pair<double, double>>> cases;
    const double lats[] = {-65, -45, -33.9, -12, 0, 8, 23.4, 36, 51.5, 60, 69};
    const double lons[] = {-170, -122.4, -70.5, -5, 0, 18.67, 72.8, 139.7, 151.2, 179.5};
    int k = 0;
    for (int y = 1995; y <= 2045; y += 5) {
        for (int m : {1, 4, 6, 9, 12}) {
            if (cases.size() >= 50) break;
            const int hour = (k % 3 == 0) ? 23 : (k % 3 == 1 ? 0 : (k * 7) % 24);
            const int minute = (k % 3 == 0) ? 59 : (k % 3 == 1 ? 0 : (k * 13) % 60);
            cases.push_back({utc(y, m, 1 + (k * 5) % 28, hour, minute, (k % 3 == 0) ? 45.5 : 10.0),
                             {lats[k % 11], lons[(k * 3) % 10]}});
            ++k;
        }
    }
    ASSERT_GE(cases.size(), 50u);
    int above = 0, high = 0;
    for (const auto& [t, place] : cases) {
        const auto [lat, lon] = place;
        const auto s = binnacle::sun_position(t, lat, lon);
        const auto ref = low_precision(t, lat, lon);
        EXPECT_NEAR(s.altitude, ref.alt, 0.02)
            << t.year << "-" << t.month << "-" << t.day << " " << lat << " " << lon;
        EXPECT_NEAR(s.declination, ref.dec, 0.02) << t.year;
        EXPECT_NEAR(adiff(s.hour_angle, ref.ha), 0.0, 0.02) << t.year;
        // The azimuth is as good as the hour angle and declination times 1/cos(altitude).
        if (ref.alt < 85) {
            EXPECT_NEAR(adiff(s.azimuth, ref.az), 0.0, 0.02 / std::max(0.1, std::cos(ref.alt * d2r)))
                << t.year << "-" << t.month << "-" << t.day << " " << lat << " " << lon;
        }
        above += ref.alt > 0;
        high += ref.alt > 45;
    }
    EXPECT_GE(above, 10);
    EXPECT_GE(high, 2);
}

TEST(SunPosition, AcrossMidnightUtcIsContinuous) {
    const auto a = binnacle::sun_position(utc(2026, 12, 31, 23, 59, 59), -33.86, 151.21);
    const auto b = binnacle::sun_position(utc(2027, 1, 1, 0, 0, 1), -33.86, 151.21);
    EXPECT_NEAR(adiff(b.azimuth, a.azimuth), 2 * a.azimuth_rate, 1e-4);
    EXPECT_NEAR(b.altitude, a.altitude, 0.02);
}

TEST(SunPosition, AzimuthRateIsTheDerivative) {
    const UtcTime t = utc(2026, 6, 21, 10, 0, 0);
    const auto s = binnacle::sun_position(t, 54.5, 18.67);
    const auto a = binnacle::sun_position(plus_seconds(t, -30), 54.5, 18.67);
    const auto b = binnacle::sun_position(plus_seconds(t, 30), 54.5, 18.67);
    EXPECT_NEAR(s.azimuth_rate, adiff(b.azimuth, a.azimuth) / 60.0, 1e-6);
    EXPECT_GT(s.azimuth_rate, 0.0);  // the sun moves clockwise in the northern hemisphere
    // In the southern hemisphere (sun north of the zenith) it moves anticlockwise.
    EXPECT_LT(binnacle::sun_position(utc(2026, 6, 21, 2, 0, 0), -33.86, 151.21).azimuth_rate, 0.0);
}

TEST(SunPosition, RefractionRaisesTheSunNearTheHorizon) {
    // Find a moment with the true altitude near 0 and look at the refraction (~0.5–0.6° at the horizon).
    UtcTime t = utc(2026, 3, 20, 6, 0);
    for (int i = 0; i < 200; ++i) {
        if (binnacle::sun_position(t, 50, 0).altitude > 0) break;
        t = plus_seconds(t, 60);
    }
    const auto s = binnacle::sun_position(t, 50, 0);
    EXPECT_NEAR(s.altitude, 0.0, 0.2);
    EXPECT_GT(s.altitude_refracted - s.altitude, 0.4);  // ~29' at the horizon (1013.25 hPa, 15 °C)
    EXPECT_LT(s.altitude_refracted - s.altitude, 0.6);
    // At ~10° against Bennett's formula, R' = 1/tan(h0 + 7.31/(h0 + 4.4)), h0 apparent, scaled to 15 °C.
    for (int i = 0; i < 200; ++i) {
        if (binnacle::sun_position(t, 50, 0).altitude > 10) break;
        t = plus_seconds(t, 60);
    }
    const auto ten = binnacle::sun_position(t, 50, 0);
    const double h0 = ten.altitude_refracted;
    const double bennett =
        1.0 / std::tan((h0 + 7.31 / (h0 + 4.4)) * d2r) / 60.0 * (1013.25 / 1010) * (283.0 / 288.0);
    EXPECT_NEAR(ten.altitude_refracted - ten.altitude, bennett, 0.005);
    const auto hi = binnacle::sun_position(utc(2026, 6, 21, 12, 0), 30, 0);
    EXPECT_NEAR(hi.altitude_refracted - hi.altitude, 0.0, 0.01);
}

TEST(SunPosition, RefusesBadInput) {
    const UtcTime t = utc(2026, 6, 21, 10, 0);
    EXPECT_THROW(binnacle::sun_position(t, 91, 0), InputError);
    EXPECT_THROW(binnacle::sun_position(t, 0, 181), InputError);
    EXPECT_THROW(binnacle::sun_position(t, std::nan(""), 0), InputError);
    EXPECT_THROW(binnacle::sun_position(t, 0, 0, std::nan("")), InputError);
    EXPECT_THROW(binnacle::sun_position(utc(2026, 2, 30, 10, 0), 0, 0), InputError);
    EXPECT_THROW(binnacle::sun_position(utc(1850, 1, 1, 0, 0), 0, 0), InputError);
}

TEST(SunAmplitude, Formula) {
    auto a = binnacle::sun_amplitude(0, 50, true);
    EXPECT_NEAR(a.true_azimuth, 90.0, 1e-12);
    EXPECT_NEAR(binnacle::sun_amplitude(0, 50, false).true_azimuth, 270.0, 1e-12);
    EXPECT_NEAR(binnacle::sun_amplitude(20, 0, true).amplitude, 20.0, 1e-12);
    a = binnacle::sun_amplitude(20, 60, true);
    EXPECT_NEAR(a.amplitude, std::asin(std::sin(20 * d2r) / 0.5) / d2r, 1e-12);
    EXPECT_NEAR(a.true_azimuth, 90.0 - a.amplitude, 1e-12);
    const auto s = binnacle::sun_amplitude(-23.44, -40, false);
    EXPECT_LT(s.amplitude, 0.0);
    EXPECT_NEAR(s.true_azimuth, 270.0 + s.amplitude, 1e-12);
    EXPECT_FALSE(s.rising);
    EXPECT_THROW(binnacle::sun_amplitude(23.44, 70, true), InputError);
    EXPECT_THROW(binnacle::sun_amplitude(-23.44, -67, true), InputError);
    EXPECT_THROW(binnacle::sun_amplitude(10, 95, true), InputError);
    EXPECT_THROW(binnacle::sun_amplitude(std::nan(""), 10, true), InputError);
}

TEST(SunAmplitude, MatchesErfaAtTheTheoreticalRising) {
    // Bisect for the instant the true altitude of the centre is 0; the azimuth there is the amplitude's.
    struct Case {
        UtcTime lo;
        double lat, lon;
        bool rising;
    };
    for (const Case& c :
         {Case{utc(2026, 6, 21, 2, 0), 50.0, 0.0, true}, Case{utc(2026, 12, 21, 18, 0), -35.0, -58.0, false},
          Case{utc(2026, 11, 1, 18, 0), 60.0, 25.0, true}}) {
        UtcTime lo = c.lo, hi = plus_seconds(c.lo, 0);
        // Step an hour at a time until the altitude changes sign.
        const double s0 = binnacle::sun_position(lo, c.lat, c.lon).altitude;
        for (int i = 0; i < 24; ++i) {
            hi = plus_seconds(lo, 3600);
            if ((binnacle::sun_position(hi, c.lat, c.lon).altitude > 0) != (s0 > 0)) break;
            lo = hi;
        }
        for (int i = 0; i < 20; ++i) {
            const double span = (julian_date(hi) - julian_date(lo)) * 86400.0;
            const UtcTime mid = plus_seconds(lo, std::round(span / 2));
            if ((binnacle::sun_position(mid, c.lat, c.lon).altitude > 0) == (s0 > 0))
                lo = mid;
            else
                hi = mid;
            if (span < 2) break;
        }
        const auto s = binnacle::sun_position(lo, c.lat, c.lon);
        ASSERT_NEAR(s.altitude, 0.0, 0.01);
        const bool rising = s0 < 0;
        EXPECT_EQ(rising, c.rising);
        const auto a = binnacle::sun_amplitude(s.declination, c.lat, rising);
        EXPECT_NEAR(adiff(a.true_azimuth, s.azimuth), 0.0, 0.02) << c.lat;
    }
}

TEST(SunBearing, TimeAzimuthMethod) {
    const UtcTime t = utc(2026, 3, 20, 9, 12, 30);
    const auto s = binnacle::sun_position(t, 50, -5);
    const auto o = binnacle::observe_sun_bearing(t, 50, -5, 121.0, -2.0);
    EXPECT_DOUBLE_EQ(o.sun.azimuth, s.azimuth);
    EXPECT_NEAR(o.compass_error, s.azimuth - 121.0, 1e-12);
    EXPECT_NEAR(o.deviation, s.azimuth - 121.0 + 2.0, 1e-12);
    EXPECT_DOUBLE_EQ(o.variation, -2.0);
    EXPECT_DOUBLE_EQ(o.timing_sensitivity, std::abs(s.azimuth_rate));
    // Wrapping through north: true 359.x against a compass 2.0 → an error of about −2.6°.
    const UtcTime n = transit(utc(2026, 6, 21, 12, 0), -40, 0);  // the sun due north
    const auto w = binnacle::observe_sun_bearing(plus_seconds(n, 60), -40, 0, 2.0, 0.0);
    EXPECT_GT(w.sun.azimuth, 359.0);
    EXPECT_NEAR(w.compass_error, w.sun.azimuth - 362.0, 1e-9);
    EXPECT_THROW(binnacle::observe_sun_bearing(t, 50, -5, 400, 0), InputError);
    EXPECT_THROW(binnacle::observe_sun_bearing(t, 50, -5, 100, std::nan("")), InputError);
}

TEST(ParseUtcTime, Accepts) {
    auto t = binnacle::parse_utc_time("2026-06-21T10:00:00Z");
    EXPECT_EQ(t.year, 2026);
    EXPECT_EQ(t.month, 6);
    EXPECT_EQ(t.day, 21);
    EXPECT_EQ(t.hour, 10);
    EXPECT_EQ(t.minute, 0);
    EXPECT_DOUBLE_EQ(t.second, 0.0);
    t = binnacle::parse_utc_time("2026-06-21T10:07Z");
    EXPECT_EQ(t.minute, 7);
    t = binnacle::parse_utc_time("2026-06-21T10:07:30.25Z");
    EXPECT_DOUBLE_EQ(t.second, 30.25);
    t = binnacle::parse_utc_time("2026-12-31 23:59:59+00:00");
    EXPECT_EQ(t.day, 31);
    EXPECT_DOUBLE_EQ(t.second, 59.0);
    t = binnacle::parse_utc_time("2016-12-31T23:59:60Z");  // a real leap second
    EXPECT_DOUBLE_EQ(t.second, 60.0);
    EXPECT_NO_THROW(binnacle::sun_position(t, 0, 0));
}

TEST(ParseUtcTime, Refuses) {
    for (const char* s :
         {"", "2026-06-21", "2026-06-21T10:00:00", "2026-06-21T10:00:00+02:00", "2026-6-21T10:00Z",
          "2026-13-01T10:00Z", "2026-02-30T10:00Z", "2026-06-21T24:00Z", "2026-06-21T10:60Z",
          "2026-06-21T10:00:61Z", "2026-06-21T23:59:60Z", "2026-06-21T10:00:00.Z", "1800-01-01T00:00Z",
          "2200-01-01T00:00Z", "noon", "2026-06-21T10:00:00Zjunk"}) {
        try {
            (void)binnacle::parse_utc_time(s);
            ADD_FAILURE() << "accepted \"" << s << "\"";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("is not a UTC time"), std::string::npos) << e.what();
        }
    }
}

}  // namespace
