// The sun's true azimuth and altitude through ERFA, and compass error / deviation from the sun
// (docs/observations.md, "The sun").
//
// Chain: UTC --eraDtf2d--> two-part UTC JD --eraUtctai, eraTaitt--> TT; eraEpv00(TT) gives the Earth's
// heliocentric position, whose negative is the geocentric direction of the sun (BCRS axes = ICRS);
// eraAtco13 (ICRS astrometric -> observed: light deflection, annual aberration with the Earth's barycentric
// velocity, precession-nutation, Earth rotation with UT1 = UTC, polar motion 0, diurnal aberration) gives
// azimuth, zenith distance, hour angle and declination; pressure 0 -> no refraction. The sun's diurnal
// (horizontal) parallax, 8.794"/r, is applied to the altitude by hand (eraAtco13 treats the body as at
// infinity).
#include "binnacle/sea/sun.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>

#include <erfa.h>
#include <fmt/format.h>

#include "binnacle/core/angle.hpp"
#include "binnacle/core/calendar.hpp"
#include "binnacle/core/error.hpp"

namespace binnacle {

namespace {

[[noreturn]] void bad_time(const std::string& text, const std::string& why) {
    throw InputError(
        fmt::format("\"{}\" is not a UTC time ({}; expected e.g. 2026-06-21T10:00:00Z)", text, why));
}

// Reads exactly `n` digits at `p`.
bool digits(const std::string& s, std::size_t& p, std::size_t n, int& out) {
    if (p + n > s.size()) return false;
    int v = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const char c = s[p + i];
        if (!std::isdigit(static_cast<unsigned char>(c))) return false;
        v = v * 10 + (c - '0');
    }
    p += n;
    out = v;
    return true;
}

struct JulianUtc {
    double u1 = 0, u2 = 0;
};

JulianUtc to_jd(const UtcTime& t) {
    JulianUtc j;
    if (!std::isfinite(t.second)) throw InputError("the seconds of the time are not a finite number");
    if (t.year < 1900 || t.year > 2100)
        throw InputError(
            fmt::format("year {} is outside 1900–2100, the validity of ERFA's Earth ephemeris "
                        "(eraEpv00)",
                        t.year));
    const int s = eraDtf2d("UTC", t.year, t.month, t.day, t.hour, t.minute, t.second, &j.u1, &j.u2);
    if (s < 0) {
        const char* why = s == -1   ? "bad year"
                          : s == -2 ? "bad month"
                          : s == -3 ? "bad day"
                          : s == -4 ? "bad hour"
                          : s == -5 ? "bad minute"
                                    : "bad second";
        throw InputError(
            fmt::format("{:04d}-{:02d}-{:02d}T{:02d}:{:02d}:{:06.3f}Z is not a valid UTC time ({})", t.year,
                        t.month, t.day, t.hour, t.minute, t.second, why));
    }
    if (s >= 2)  // eraDtf2d: the time is after the end of the day (second 60 on a day without a leap second)
        throw InputError(
            fmt::format("{:04d}-{:02d}-{:02d}T{:02d}:{:02d}:{:06.3f}Z is after the end of that UTC day "
                        "(second 60 only in a leap second)",
                        t.year, t.month, t.day, t.hour, t.minute, t.second));
    return j;
}

void check_place(double lat_deg, double lon_deg, double height_m) {
    if (!std::isfinite(lat_deg) || std::abs(lat_deg) > 90)
        throw InputError(fmt::format("latitude {} is outside −90…90°", lat_deg));
    if (!std::isfinite(lon_deg) || std::abs(lon_deg) > 180)
        throw InputError(fmt::format("longitude {} is outside −180…180°", lon_deg));
    if (!std::isfinite(height_m) || height_m < -1000 || height_m > 100000)
        throw InputError(fmt::format("height {} m is outside −1000 m … 100 km", height_m));
}

struct Observed {
    double az = 0, alt = 0, ha = 0, dec = 0;  // radians
};

Observed observe(const JulianUtc& u, double lat_deg, double lon_deg, double height_m, bool refracted) {
    double tai1 = 0, tai2 = 0, tt1 = 0, tt2 = 0;
    if (eraUtctai(u.u1, u.u2, &tai1, &tai2) < 0) throw InputError("ERFA rejects the date (eraUtctai)");
    eraTaitt(tai1, tai2, &tt1, &tt2);
    double pvh[2][3], pvb[2][3];
    if (eraEpv00(tt1, tt2, pvh, pvb) != 0)
        throw InputError("the date is outside 1900–2100, the validity of ERFA's Earth ephemeris (eraEpv00)");
    // Geocentric sun = −(heliocentric Earth). Light time (499 s) changes the sun's barycentric position by
    // ~6 km (0.01"): negligible; the Earth's motion during it is the annual aberration, which eraAtco13
    // applies.
    double sun[3] = {-pvh[0][0], -pvh[0][1], -pvh[0][2]};
    const double r_au = eraPm(sun);
    double ra = 0, dec = 0;
    eraC2s(sun, &ra, &dec);
    Observed o;
    double zob = 0, rob = 0, eo = 0;
    const double phpa = refracted ? 1013.25 : 0.0;
    const int s = eraAtco13(eraAnp(ra), dec, 0, 0, 0, 0, u.u1, u.u2, /*dut1*/ 0.0, deg_to_rad(lon_deg),
                            deg_to_rad(lat_deg), height_m, 0, 0, phpa, 15.0, 0.0, 0.55, &o.az, &zob, &o.ha,
                            &o.dec, &rob, &eo);
    if (s < 0) throw InputError("ERFA rejects the date (eraAtco13)");
    o.alt = pi / 2 - zob;
    if (refracted) {
        // eraAtioq's refraction (A tan z + B tan³ z) is low near the horizon and stops growing below about
        // 3° of altitude; there use Sæmundsson's formula (Meeus 16.4) for the same conditions (1013.25 hPa,
        // 15 °C): R' = 1.02 / tan(h + 10.3/(h + 5.11)) × (P/1010)(283/(273+T)), h the true altitude.
        double zt = 0, ht = 0, dt = 0, rt = 0, et = 0, at = 0;
        (void)eraAtco13(eraAnp(ra), dec, 0, 0, 0, 0, u.u1, u.u2, 0.0, deg_to_rad(lon_deg),
                        deg_to_rad(lat_deg), height_m, 0, 0, 0.0, 15.0, 0.0, 0.55, &at, &zt, &ht, &dt, &rt,
                        &et);
        const double h_true = rad_to_deg(pi / 2 - zt);
        if (h_true < 15.0) {
            const double h = std::max(h_true, -1.0);
            const double r_sae = 1.02 / std::tan(deg_to_rad(h + 10.3 / (h + 5.11))) * (1013.25 / 1010.0) *
                                 (283.0 / (273.0 + 15.0)) / 60.0;
            const double r_erfa = rad_to_deg(o.alt) - h_true;
            // Sæmundsson below 5°, ERFA above 15°, a linear blend between (continuous).
            const double w = std::clamp((h_true - 5.0) / 10.0, 0.0, 1.0);
            o.alt = deg_to_rad(h_true + (1 - w) * r_sae + w * r_erfa);
        }
    }
    // Diurnal parallax in altitude: sin p = sin(π⊙) cos(alt), π⊙ = 8.794143" / r.
    const double hp = deg_to_rad(8.794143 / 3600.0) / r_au;
    o.alt -= std::asin(std::sin(hp) * std::cos(o.alt));
    return o;
}

JulianUtc shifted(JulianUtc u, double seconds) {
    u.u2 += seconds / 86400.0;
    return u;
}

}  // namespace

double unix_seconds(const UtcTime& t) noexcept {
    return calendar::unix_seconds(t.year, static_cast<unsigned>(t.month), t.day, t.hour, t.minute, t.second);
}

UtcTime parse_utc_time(const std::string& text) {
    std::string s = text;
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
    std::size_t b = 0;
    while (b < s.size() && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
    s = s.substr(b);
    UtcTime t;
    std::size_t p = 0;
    if (!digits(s, p, 4, t.year)) bad_time(text, "the year needs four digits");
    if (p >= s.size() || s[p] != '-' || !digits(s, ++p, 2, t.month))
        bad_time(text, "the month needs two digits");
    if (p >= s.size() || s[p] != '-' || !digits(s, ++p, 2, t.day)) bad_time(text, "the day needs two digits");
    if (p >= s.size() || (s[p] != 'T' && s[p] != 't' && s[p] != ' '))
        bad_time(text, "no time of day after the date");
    if (!digits(s, ++p, 2, t.hour)) bad_time(text, "the hour needs two digits");
    if (p >= s.size() || s[p] != ':' || !digits(s, ++p, 2, t.minute))
        bad_time(text, "the minute needs two digits");
    t.second = 0;
    if (p < s.size() && s[p] == ':') {
        int sec = 0;
        if (!digits(s, ++p, 2, sec)) bad_time(text, "the second needs two digits");
        t.second = sec;
        if (p < s.size() && s[p] == '.') {
            ++p;
            double scale = 0.1;
            const std::size_t start = p;
            while (p < s.size() && std::isdigit(static_cast<unsigned char>(s[p]))) {
                t.second += (s[p] - '0') * scale;
                scale /= 10;
                ++p;
            }
            if (p == start) bad_time(text, "no digits after the decimal point");
        }
    }
    const std::string zone = s.substr(p);
    if (zone.empty()) bad_time(text, "no time zone: write Z (UTC) at the end");
    if (zone != "Z" && zone != "z" && zone != "+00:00" && zone != "-00:00" && zone != "+0000")
        bad_time(text, fmt::format("the zone \"{}\" is not UTC (only Z or +00:00)", zone));
    try {
        (void)to_jd(t);
    } catch (const InputError& e) {
        bad_time(text, e.reason());
    }
    return t;
}

SunPosition sun_position(const UtcTime& t, double lat_deg, double lon_deg, double height_m) {
    check_place(lat_deg, lon_deg, height_m);
    const JulianUtc u = to_jd(t);
    const Observed o = observe(u, lat_deg, lon_deg, height_m, false);
    const Observed r = observe(u, lat_deg, lon_deg, height_m, true);
    SunPosition p;
    p.azimuth = wrap_360(rad_to_deg(o.az));
    p.altitude = rad_to_deg(o.alt);
    p.altitude_refracted = rad_to_deg(r.alt);
    p.declination = rad_to_deg(o.dec);
    p.hour_angle = wrap_180(rad_to_deg(o.ha));
    const Observed a = observe(shifted(u, -1.0), lat_deg, lon_deg, height_m, false);
    const Observed c = observe(shifted(u, +1.0), lat_deg, lon_deg, height_m, false);
    p.azimuth_rate = wrap_180(rad_to_deg(c.az - a.az)) / 2.0;
    return p;
}

SunBearingObservation observe_sun_bearing(const UtcTime& t, double lat_deg, double lon_deg,
                                          double compass_bearing_deg, double variation_deg) {
    if (!std::isfinite(compass_bearing_deg) || compass_bearing_deg < 0 || compass_bearing_deg > 360)
        throw InputError(fmt::format("compass bearing {} is outside 0…360°", compass_bearing_deg));
    if (!std::isfinite(variation_deg) || std::abs(variation_deg) > 180)
        throw InputError(fmt::format("variation {} is outside −180…180°", variation_deg));
    SunBearingObservation ob;
    ob.sun = sun_position(t, lat_deg, lon_deg);
    ob.compass_bearing = wrap_360(compass_bearing_deg);
    ob.compass_error = wrap_180(ob.sun.azimuth - ob.compass_bearing);
    ob.variation = variation_deg;
    ob.deviation = wrap_180(ob.compass_error - variation_deg);
    ob.timing_sensitivity = std::abs(ob.sun.azimuth_rate);
    return ob;
}

SunAmplitude sun_amplitude(double declination_deg, double lat_deg, bool rising) {
    if (!std::isfinite(lat_deg) || std::abs(lat_deg) > 90)
        throw InputError(fmt::format("latitude {} is outside −90…90°", lat_deg));
    if (!std::isfinite(declination_deg) || std::abs(declination_deg) > 90)
        throw InputError(fmt::format("declination {} is outside −90…90°", declination_deg));
    if (std::abs(declination_deg) >= 90 - std::abs(lat_deg))
        throw InputError(
            fmt::format("at latitude {:.2f}° a body of declination {:.2f}° does not rise or set "
                        "(|declination| ≥ 90° − |latitude|): no amplitude",
                        lat_deg, declination_deg));
    SunAmplitude a;
    a.rising = rising;
    a.amplitude =
        rad_to_deg(std::asin(std::sin(deg_to_rad(declination_deg)) / std::cos(deg_to_rad(lat_deg))));
    a.true_azimuth = wrap_360(rising ? 90.0 - a.amplitude : 270.0 + a.amplitude);
    return a;
}

}  // namespace binnacle
