// A simulated voyage as an NMEA 0183 log: voyage.hpp, docs/voyage.md.
//
// Sources of the formulas:
//   - the compass: Poisson's equations with heel and trim, heel.hpp / docs/model.md §1, docs/heel.md;
//   - the exact coefficients at each place: docs/model.md §2 (PoissonShip::coefficients);
//   - the Earth's field: WMM2025 (NOAA/BGS) through GeographicLib's MagneticModel (geomagnetism.hpp);
//   - the track: geodesics and rhumb lines on WGS84, GeographicLib (Karney 2013, "Algorithms for
//     geodesics"; Karney 2024, "The area of rhumb polygons"); the azimuth rate along a geodesic is
//     Clairaut's relation differentiated, dα/ds = sin α tan φ / N (N the prime-vertical radius);
//   - the position noise: the meridian and prime-vertical radii M = a(1 − e²)/W³, N = a/W,
//     W = √(1 − e² sin² φ) turn metres north and east into degrees;
//   - the Gauss–Markov noise x' = φx + σ√(1 − φ²)w, φ = exp(−Δt/τ) (first-order, stationary σ);
//   - the normal deviates: Marsaglia's polar method on 53-bit uniforms from std::mt19937_64;
//   - the calendar: core/calendar.hpp (std::chrono's proleptic Gregorian calendar);
//   - NMEA 0183 sentence layouts: NMEA 0183 v4.11 / IEC 61162-1 (see the doc comments in src/nmea/nmea.cpp);
//     the framing and checksum: nmea/sentence_writer.hpp.
#include "binnacle/simulation/voyage.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <optional>

#include <fmt/format.h>
#include <GeographicLib/Geodesic.hpp>
#include <GeographicLib/GeodesicLine.hpp>
#include <GeographicLib/Rhumb.hpp>

#include "binnacle/core/angle.hpp"
#include "binnacle/core/calendar.hpp"
#include "binnacle/core/error.hpp"
#include "binnacle/nmea/sentence_writer.hpp"
#include "voyage_rng.hpp"
#include "voyage_sentences.hpp"
#include "voyage_track.hpp"

namespace binnacle::voyage {

// The voyage's pieces (src/simulation/): the RNG (voyage_rng.hpp), the track (voyage_track.hpp), the NMEA
// log writer (voyage_sentences.hpp); the truth CSV is in voyage_truth.cpp.
using namespace detail;

namespace {

constexpr double knot_mps = 1852.0 / 3600.0;  // 1 kn = 1852 m/h exactly
constexpr double max_duration_s = 8.0 * 86400.0;
constexpr std::uint64_t max_lines = 200'000'000;
constexpr double max_latitude_deg = 80.0;
constexpr double min_H_nT = 2000.0;  // NOAA's blackout zone
constexpr double max_waypoint_turn_deg = 150.0;

using calendar::floor_div;

// ---------------------------------------------------------------------------------------------------
// Validation

[[noreturn]] void bad(const std::string& field, const std::string& why) {
    throw InputError(why, {}, 0, field);
}

void check_range(double v, double lo, double hi, const std::string& field, const char* unit) {
    if (!std::isfinite(v)) bad(field, fmt::format("must be a finite number ({})", unit));
    if (v < lo || v > hi)
        bad(field, fmt::format("{:g} is out of range: expected {:g} to {:g} ({})", v, lo, hi, unit));
}

void check_position(const GeoPosition& p, const std::string& field) {
    if (!std::isfinite(p.lat_deg)) bad(field + ".lat", "must be a finite latitude (degrees)");
    if (!std::isfinite(p.lon_deg)) bad(field + ".lon", "must be a finite longitude (degrees)");
    if (std::fabs(p.lat_deg) > max_latitude_deg)
        bad(field + ".lat",
            fmt::format("{:g}° is beyond {:g}° of latitude, where the magnetic compass is of no use "
                        "and the simulation stops",
                        p.lat_deg, max_latitude_deg));
    if (std::fabs(p.lon_deg) > 360.0)
        bad(field + ".lon", fmt::format("{:g} is not a longitude (−360 to 360)", p.lon_deg));
}

void check_talker(const std::string& t, const std::string& field) {
    bool ok = t.size() == 2;
    for (char c : t) ok = ok && ((c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9'));
    if (!ok)
        bad(field,
            fmt::format(
                "\"{}\" is not a talker ID (two upper-case letters or digits, e.g. HC, HE, GP, GN, TI)", t));
}

/// The sentence period in whole milliseconds.
std::int64_t period_ms(double rate_hz, const std::string& field) {
    check_range(rate_hz, 0.01, 50.0, field, "sentences per second");
    const double p = 1000.0 / rate_hz;
    const double r = std::round(p);
    if (std::fabs(p - r) > 1e-6 * p)
        bad(field, fmt::format(
                       "{:g} Hz does not give a whole number of milliseconds between sentences (1000/rate_hz "
                       "= {:g}); use e.g. 1, 2, 4, 5, 10, 20, 25, 50, 0.5 or 0.2",
                       rate_hz, p));
    return static_cast<std::int64_t>(r);
}

int decimals_of(double resolution, const std::string& field) {
    check_range(resolution, 0.001, 1.0, field, "degrees");
    for (int d = 0; d <= 3; ++d) {
        const double scaled = resolution * std::pow(10.0, d);
        if (std::fabs(scaled - std::round(scaled)) < 1e-9) return d;
    }
    bad(field, fmt::format("{:g} needs more than 3 decimals", resolution));
}

}  // namespace

// ---------------------------------------------------------------------------------------------------

struct Voyage::Impl {
    Spec spec;
    GeomagneticModel model;
    std::vector<Segment> segments;
    double duration = 0;
    std::vector<Wave> yaw, roll;
    std::vector<Drift> drifts;         // sorted by time
    std::vector<PoissonShip3D> ships;  // ships[j]: the ship after the first j drifts
    std::vector<double> drift_times;
    std::int64_t compass_period = 0, gyro_period = 0, rot_period = 0, gnss_period = 0, mag_period = 0;
    int compass_decimals = 1, gyro_decimals = 1;
    std::uint64_t lines = 0;

    Impl(Spec s, GeomagneticModel m) : spec(std::move(s)), model(std::move(m)) {}

    void validate();
    void build_legs();
    void build_waypoints();
    void check_track();
    void draw_motion();

    const Segment& segment_at(double t) const {
        auto it = std::upper_bound(segments.begin(), segments.end(), t,
                                   [](double x, const Segment& sg) { return x < sg.t0_s; });
        if (it != segments.begin()) --it;
        return *it;
    }
    /// The motion at t; without `with_position` a rhumb leg's position is left at the leg's start (the
    /// compass needs only the heading).
    Kinematics kinematics(double t, bool with_position = true) const;
    const PoissonShip3D& ship_at(double t) const {
        const auto n = std::upper_bound(drift_times.begin(), drift_times.end(), t) - drift_times.begin();
        return ships[static_cast<std::size_t>(n)];
    }
    struct Field {
        double declination = 0, H = 0, Z = 0;
    };
    Field field_at(const GeoPosition& p, std::int64_t unix_ms) const {
        const FieldElements f =
            model.field(p.lat_deg, p.lon_deg, 0.0, decimal_year(unix_ms), spec.allow_outside_model);
        return {f.declination, f.H, f.Z};
    }
    std::int64_t unix_ms_at(double t) const {
        return spec.start_unix_ms + static_cast<std::int64_t>(std::llround(t * 1000.0));
    }
    /// The exact compass: Poisson's equations with the heel and trim (heel.hpp), degrees and nT.
    struct Compass {
        double magnetic_deg = 0, deviation_deg = 0, compass_deg = 0, hk_ratio = 1, vertical_nT = 0;
    };
    Compass compass(const Kinematics& k, const Field& f) const {
        Compass c;
        c.magnetic_deg = wrap_360(k.true_heading_deg - f.declination);
        const HeeledHeading h =
            on_magnetic_course(ship_at(k.t_s), EarthField{f.H, f.Z}, deg_to_rad(c.magnetic_deg),
                               ShipAttitude{k.heel_deg, k.trim_deg});
        c.deviation_deg = rad_to_deg(h.deviation_rad);
        c.compass_deg = wrap_360(rad_to_deg(h.compass_course_rad));
        c.hk_ratio = h.hk_ratio;
        c.vertical_nT = h.vertical_force;
        return c;
    }
    Truth truth(const Kinematics& k, const Field& f) const;
};

void Voyage::Impl::validate() {
    // The ship (heel.cpp refuses non-finite parameters; here the physically impossible ones).
    const PoissonShip3D& sh = spec.ship;
    for (double v : {sh.horizontal.a, sh.horizontal.b, sh.horizontal.c, sh.horizontal.d, sh.horizontal.e,
                     sh.horizontal.f, sh.horizontal.P, sh.horizontal.Q, sh.g, sh.h, sh.k, sh.R})
        if (!std::isfinite(v)) bad("ship", "the ship's Poisson parameters must be finite numbers");
    if (!(sh.horizontal.lambda() > 0)) bad("ship", "a and e give a shielding factor λ = 1 + (a+e)/2 ≤ 0");
    check_position(spec.start, "start");
    if (spec.start_unix_ms < 0) bad("start.time", "before 1970-01-01T00:00:00Z");
    const Route& r = spec.route;
    if (r.legs.empty() == r.waypoints.empty())
        bad("legs",
            "give either \"legs\" (course, speed, duration) or \"waypoints\" (positions and speeds), one of "
            "them");
    if (r.legs.size() > 10000) bad("legs", "more than 10000 legs");
    if (r.waypoints.size() > 10000) bad("waypoints", "more than 10000 waypoints");
    double total = 0;
    for (std::size_t i = 0; i < r.legs.size(); ++i) {
        const std::string f = fmt::format("legs[{}]", i);
        check_range(r.legs[i].course_deg, 0.0, 360.0, f + ".course_deg", "degrees true");
        check_range(r.legs[i].speed_kn, 0.1, 60.0, f + ".speed_kn", "knots");
        check_range(r.legs[i].duration_s, 1.0, max_duration_s, f + ".duration_s", "seconds, at most 8 days");
        total += r.legs[i].duration_s;
    }
    if (total > max_duration_s)
        bad("legs", fmt::format("the legs take {:.1f} h: more than 8 days", total / 3600.0));
    for (std::size_t i = 0; i < r.waypoints.size(); ++i) {
        const std::string f = fmt::format("waypoints[{}]", i);
        check_position(r.waypoints[i].position, f);
        check_range(r.waypoints[i].speed_kn, 0.1, 60.0, f + ".speed_kn", "knots");
    }
    const Motion& m = spec.motion;
    check_range(m.rate_of_turn_deg_per_s, 0.05, 5.0, "motion.rate_of_turn_deg_per_s", "degrees per second");
    check_range(m.turn_ramp_s, 0.0, 120.0, "motion.turn_ramp_s", "seconds");
    check_range(m.yaw_sd_deg, 0.0, 10.0, "motion.yaw_sd_deg", "degrees");
    check_range(m.yaw_period_s, 2.0, 600.0, "motion.yaw_period_s", "seconds");
    check_range(m.roll_amplitude_deg, 0.0, 20.0, "motion.roll_amplitude_deg", "degrees");
    check_range(m.roll_period_s, 2.0, 60.0, "motion.roll_period_s", "seconds");
    check_range(m.trim_deg, -5.0, 5.0, "motion.trim_deg", "degrees, bow down positive");

    const Sensors& s = spec.sensors;
    if (!s.compass.enabled && !s.gyro.enabled && !s.rot.enabled && !s.gnss.enabled && !s.magnetometer.enabled)
        bad("sensors", "no sensor: give at least one of compass, gyro, rot, gnss, magnetometer");
    if (s.compass.enabled) {
        check_talker(s.compass.talker, "sensors.compass.talker");
        compass_period = period_ms(s.compass.rate_hz, "sensors.compass.rate_hz");
        check_range(s.compass.noise_sd_deg, 0.0, 10.0, "sensors.compass.noise_sd_deg", "degrees");
        compass_decimals = decimals_of(s.compass.resolution_deg, "sensors.compass.resolution_deg");
    }
    if (s.gyro.enabled) {
        check_talker(s.gyro.talker, "sensors.gyro.talker");
        gyro_period = period_ms(s.gyro.rate_hz, "sensors.gyro.rate_hz");
        check_range(s.gyro.error_deg, -10.0, 10.0, "sensors.gyro.error_deg", "degrees, reading − true");
        check_range(s.gyro.noise_sd_deg, 0.0, 5.0, "sensors.gyro.noise_sd_deg", "degrees");
        gyro_decimals = decimals_of(s.gyro.resolution_deg, "sensors.gyro.resolution_deg");
        if (!s.gyro.hdt && !s.gyro.ths) bad("sensors.gyro.sentences", "the gyro sends neither HDT nor THS");
    }
    if (s.rot.enabled) {
        check_talker(s.rot.talker, "sensors.rot.talker");
        rot_period = period_ms(s.rot.rate_hz, "sensors.rot.rate_hz");
        check_range(s.rot.noise_sd_deg_per_min, 0.0, 60.0, "sensors.rot.noise_sd_deg_per_min",
                    "degrees per minute");
    }
    if (s.gnss.enabled) {
        check_talker(s.gnss.talker, "sensors.gnss.talker");
        gnss_period = period_ms(s.gnss.rate_hz, "sensors.gnss.rate_hz");
        check_range(s.gnss.position_sd_m, 0.0, 100.0, "sensors.gnss.position_sd_m", "metres");
        check_range(s.gnss.position_correlation_s, 0.0, 3600.0, "sensors.gnss.position_correlation_s",
                    "seconds");
        check_range(s.gnss.velocity_sd_mps, 0.0, 5.0, "sensors.gnss.velocity_sd_mps", "metres per second");
        check_range(s.gnss.antenna_height_m, -100.0, 1000.0, "sensors.gnss.antenna_height_m", "metres");
        check_range(s.gnss.hdop, 0.1, 99.0, "sensors.gnss.hdop", "dimensionless");
        if (s.gnss.satellites < 0 || s.gnss.satellites > 99)
            bad("sensors.gnss.satellites",
                fmt::format("{} is out of range: expected 0 to 99", s.gnss.satellites));
        if (!s.gnss.rmc && !s.gnss.gga && !s.gnss.vtg && !s.gnss.zda)
            bad("sensors.gnss.sentences", "the receiver sends none of RMC, GGA, VTG, ZDA");
    }
    if (s.magnetometer.enabled) {
        check_talker(s.magnetometer.talker, "sensors.magnetometer.talker");
        mag_period = period_ms(s.magnetometer.rate_hz, "sensors.magnetometer.rate_hz");
        check_range(s.magnetometer.noise_sd_nT, 0.0, 5000.0, "sensors.magnetometer.noise_sd_nT", "nT");
    }
    check_range(spec.current.set_deg, 0.0, 360.0, "current.set_deg", "degrees true, where the current flows to");
    check_range(spec.current.drift_kn, 0.0, 10.0, "current.drift_kn", "knots");
    if (spec.current.drift_kn > 0 && !r.waypoints.empty())
        bad("current", "a current needs course legs (sailed through the water), not waypoints");
    for (std::size_t i = 0; i < spec.drifts.size(); ++i) {
        const Drift& d = spec.drifts[i];
        const std::string f = fmt::format("drift[{}]", i);
        check_range(d.after_s, 0.0, max_duration_s, f + ".after_s", "seconds after the start");
        check_range(d.dP_nT, -50000.0, 50000.0, f + ".dP_nT", "nT");
        check_range(d.dQ_nT, -50000.0, 50000.0, f + ".dQ_nT", "nT");
        check_range(d.dR_nT, -50000.0, 50000.0, f + ".dR_nT", "nT");
    }
}

void Voyage::Impl::build_legs() {
    const Motion& m = spec.motion;
    const auto& rh = GeographicLib::Rhumb::WGS84();
    GeoPosition pos = spec.start;
    double t = 0;
    for (std::size_t i = 0; i < spec.route.legs.size(); ++i) {
        const Leg& leg = spec.route.legs[i];
        const double course = wrap_360(leg.course_deg);
        const double v = leg.speed_kn * knot_mps;
        double straight_s = leg.duration_s;
        if (i > 0) {
            const double from = segments.back().kind == SegmentKind::turn
                                    ? wrap_360(segments.back().azimuth_deg +
                                               segments.back().sign * segments.back().profile.total_deg)
                                    : segments.back().azimuth_deg;
            double delta = wrap_180(course - from);  // (−180, 180]
            if (leg.turn == TurnDirection::port && delta > 0) delta -= 360.0;
            if (leg.turn == TurnDirection::starboard && delta < 0) delta += 360.0;
            if (std::fabs(delta) > 1e-9) {
                Segment s;
                s.kind = SegmentKind::turn;
                s.start = pos;
                s.azimuth_deg = from;
                s.sign = delta < 0 ? -1.0 : 1.0;
                s.profile = TurnProfile::make(std::fabs(delta), m.rate_of_turn_deg_per_s, m.turn_ramp_s);
                s.speed_mps = v;
                s.leg = static_cast<int>(i);
                if (s.profile.duration_s > leg.duration_s)
                    bad(fmt::format("legs[{}].duration_s", i),
                        fmt::format("the turn of {:.1f}° onto this leg takes {:.0f} s at {:g}°/s: longer "
                                    "than the leg's "
                                    "{:g} s",
                                    std::fabs(delta), s.profile.duration_s, m.rate_of_turn_deg_per_s,
                                    leg.duration_s));
                s.t0_s = t;
                s.t1_s = t + s.profile.duration_s;
                integrate_turn(s);
                pos = s.nodes.back();
                t = s.t1_s;
                straight_s -= s.profile.duration_s;
                segments.push_back(std::move(s));
            }
        }
        Segment s;
        s.kind = SegmentKind::rhumb;
        s.start = pos;
        s.azimuth_deg = course;
        s.speed_mps = v;
        s.leg = static_cast<int>(i);
        s.t0_s = t;
        s.t1_s = t + straight_s;
        s.rhumb = std::make_shared<const GeographicLib::RhumbLine>(rh.Line(pos.lat_deg, pos.lon_deg, course));
        double lat2 = 0, lon2 = 0;
        s.rhumb->Position(v * straight_s, lat2, lon2);
        if (!std::isfinite(lat2) || std::fabs(lat2) > max_latitude_deg)
            bad(fmt::format("legs[{}]", i),
                fmt::format("this leg takes the ship beyond {:g}° of latitude", max_latitude_deg));
        pos = {lat2, wrap_lon(lon2)};
        t = s.t1_s;
        segments.push_back(std::move(s));
    }
    duration = t;
}

void Voyage::Impl::build_waypoints() {
    const Motion& m = spec.motion;
    const bool geodesic = spec.route.track == Track::geodesic;
    const auto& g = GeographicLib::Geodesic::WGS84();
    const auto& rh = GeographicLib::Rhumb::WGS84();
    const auto& wps = spec.route.waypoints;
    std::vector<GeoPosition> p{spec.start};
    for (const Waypoint& w : wps) p.push_back(w.position);
    const std::size_t n = p.size() - 1;  // legs

    struct Line {
        double az_start = 0, az_end = 0, length = 0;
    };
    // The direction and length from a to b on this route's kind of track.
    auto inverse = [&](const GeoPosition& a, const GeoPosition& b) {
        Line l;
        if (geodesic) {
            g.Inverse(a.lat_deg, a.lon_deg, b.lat_deg, b.lon_deg, l.length, l.az_start, l.az_end);
        } else {
            rh.Inverse(a.lat_deg, a.lon_deg, b.lat_deg, b.lon_deg, l.length, l.az_start);
            l.az_end = l.az_start;
        }
        l.az_start = wrap_360(l.az_start);
        l.az_end = wrap_360(l.az_end);
        return l;
    };
    // The point `s` metres from a towards b.
    auto along = [&](const GeoPosition& a, const Line& l, double s) {
        double lat2 = 0, lon2 = 0;
        if (geodesic) {
            double azi2 = 0;
            g.Direct(a.lat_deg, a.lon_deg, l.az_start, s, lat2, lon2, azi2);
        } else {
            rh.Direct(a.lat_deg, a.lon_deg, l.az_start, s, lat2, lon2);
        }
        return GeoPosition{lat2, wrap_lon(lon2)};
    };

    std::vector<Line> legs(n);
    for (std::size_t i = 0; i < n; ++i) {
        legs[i] = inverse(p[i], p[i + 1]);
        if (!(legs[i].length >= 10.0))
            bad(fmt::format("waypoints[{}]", i),
                fmt::format("{:.1f} m from the previous point: a leg needs at least 10 m", legs[i].length));
    }
    // The wheel-over distance d[j] at point j (1 … n−1), from the nominal course change there.
    std::vector<double> d(n + 1, 0.0);
    for (std::size_t j = 1; j < n; ++j) {
        const double delta = wrap_180(legs[j].az_start - legs[j - 1].az_end);
        if (std::fabs(delta) > max_waypoint_turn_deg)
            bad(fmt::format("waypoints[{}]", j - 1),
                fmt::format(
                    "a course change of {:.1f}° here: more than {:g}° (add a waypoint to turn in two steps)",
                    std::fabs(delta), max_waypoint_turn_deg));
        if (std::fabs(delta) < 1e-3) continue;
        const TurnProfile pr = TurnProfile::make(std::fabs(delta), m.rate_of_turn_deg_per_s, m.turn_ramp_s);
        d[j] = wheel_over_m(pr, wps[j].speed_kn * knot_mps);
    }
    for (std::size_t i = 0; i < n; ++i)
        if (d[i] + d[i + 1] > legs[i].length)
            bad(fmt::format("waypoints[{}]", i),
                fmt::format("the leg to this waypoint is {:.0f} m, but the turns at its ends need {:.0f} m "
                            "at {:g}°/s "
                            "(raise the rate of turn, lower the speed or move the waypoint)",
                            legs[i].length, d[i] + d[i + 1], m.rate_of_turn_deg_per_s));

    // The wheel-over point before point j+1 on leg j (the end point itself for the last leg).
    auto target = [&](std::size_t i) {
        return i + 1 == n ? p[n] : along(p[i], legs[i], legs[i].length - d[i + 1]);
    };

    GeoPosition S = p[0];
    double t = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const double v = wps[i].speed_kn * knot_mps;
        const GeoPosition W = target(i);
        const Line l = inverse(S, W);
        double course_end = l.az_end;
        if (l.length > 0.01) {
            Segment s;
            s.kind = geodesic ? SegmentKind::geodesic : SegmentKind::rhumb;
            s.start = S;
            s.azimuth_deg = l.az_start;
            s.speed_mps = v;
            s.leg = static_cast<int>(i);
            s.t0_s = t;
            s.t1_s = t + l.length / v;
            if (geodesic)
                s.geodesic = g.InverseLine(S.lat_deg, S.lon_deg, W.lat_deg, W.lon_deg);
            else
                s.rhumb = std::make_shared<const GeographicLib::RhumbLine>(
                    rh.Line(S.lat_deg, S.lon_deg, l.az_start));
            t = s.t1_s;
            segments.push_back(std::move(s));
        } else {
            course_end = legs[i].az_end;
        }
        S = W;
        if (i + 1 == n) break;
        // The turn at point i+1 onto leg i+1, at that leg's speed. Its course change is iterated so that
        // the turn ends heading along the track from its end to the next wheel-over point.
        const double v_next = wps[i + 1].speed_kn * knot_mps;
        const GeoPosition W_next = target(i + 1);
        double delta = wrap_180(legs[i + 1].az_start - course_end);
        if (std::fabs(delta) < 1e-3) continue;
        Segment s;
        s.kind = SegmentKind::turn;
        s.start = S;
        s.azimuth_deg = course_end;
        s.speed_mps = v_next;
        s.leg = static_cast<int>(i + 1);
        for (int iteration = 0; iteration < 3; ++iteration) {
            s.sign = delta < 0 ? -1.0 : 1.0;
            s.profile = TurnProfile::make(std::fabs(delta), m.rate_of_turn_deg_per_s, m.turn_ramp_s);
            integrate_turn(s);
            const Line out = inverse(s.nodes.back(), W_next);
            delta = wrap_180(out.az_start - course_end);
        }
        s.t0_s = t;
        s.t1_s = t + s.profile.duration_s;
        t = s.t1_s;
        S = s.nodes.back();
        segments.push_back(std::move(s));
    }
    duration = t;
    if (duration > max_duration_s)
        bad("waypoints",
            fmt::format("the route takes {:.1f} h at these speeds: more than 8 days", duration / 3600.0));
}

Kinematics Voyage::Impl::kinematics(double t, bool with_position) const {
    t = std::clamp(t, 0.0, duration);
    const Segment& sg = segment_at(t);
    const double tau = std::clamp(t - sg.t0_s, 0.0, sg.t1_s - sg.t0_s);
    Kinematics k;
    k.t_s = t;
    k.speed_kn = sg.speed_mps / knot_mps;
    k.leg = sg.leg;
    double chi = 0, chi_rate = 0;  // degrees, degrees per second
    switch (sg.kind) {
        case SegmentKind::rhumb: {
            if (with_position) {
                double lat = 0, lon = 0;
                sg.rhumb->Position(sg.speed_mps * tau, lat, lon);
                k.position = {lat, wrap_lon(lon)};
            } else {
                k.position = sg.start;
            }
            chi = sg.azimuth_deg;
            break;
        }
        case SegmentKind::geodesic: {
            double lat = 0, lon = 0, azi = 0;
            sg.geodesic.Position(sg.speed_mps * tau, lat, lon, azi);
            k.position = {lat, wrap_lon(lon)};
            chi = azi;
            // Clairaut: dα/ds = sin α tan φ / N.
            const double a = GeographicLib::Constants::WGS84_a(), f = GeographicLib::Constants::WGS84_f();
            const double e2 = f * (2 - f), sphi = std::sin(deg_to_rad(lat));
            const double N = a / std::sqrt(1 - e2 * sphi * sphi);
            chi_rate = rad_to_deg(std::sin(deg_to_rad(azi)) * std::tan(deg_to_rad(lat)) / N * sg.speed_mps);
            break;
        }
        case SegmentKind::turn: {
            k.position = with_position ? turn_position(sg, tau) : sg.start;
            chi = sg.azimuth_deg + sg.sign * sg.profile.angle(tau);
            chi_rate = sg.sign * sg.profile.rate(tau);
            k.turning = true;
            break;
        }
    }
    k.course_over_ground_deg = wrap_360(chi);
    const auto [yaw_deg, yaw_rate] = waves(yaw, t);
    k.true_heading_deg = wrap_360(chi + yaw_deg);
    if (spec.current.drift_kn > 0) {
        // Through the water along χ; the current added over the ground (its drift since the start moves the
        // ship along its set on the rhumb line from where the water track alone would have her).
        const double set = deg_to_rad(spec.current.set_deg), x = deg_to_rad(chi);
        const double ve = k.speed_kn * std::sin(x) + spec.current.drift_kn * std::sin(set);
        const double vn = k.speed_kn * std::cos(x) + spec.current.drift_kn * std::cos(set);
        k.speed_kn = std::hypot(ve, vn);
        k.course_over_ground_deg = wrap_360(rad_to_deg(std::atan2(ve, vn)));
        if (with_position) {
            double lat = 0, lon = 0;
            GeographicLib::Rhumb::WGS84().Direct(k.position.lat_deg, k.position.lon_deg, spec.current.set_deg,
                                                 spec.current.drift_kn * knot_mps * t, lat, lon);
            k.position = {lat, wrap_lon(lon)};
        }
    }
    k.rate_of_turn_deg_per_min = 60.0 * (chi_rate + yaw_rate);
    k.heel_deg = waves(roll, t).first;
    k.trim_deg = spec.motion.trim_deg;
    return k;
}

Truth Voyage::Impl::truth(const Kinematics& k, const Field& f) const {
    Truth out;
    out.kinematics = k;
    out.unix_ms = unix_ms_at(k.t_s);
    out.variation_deg = f.declination;
    out.H_nT = f.H;
    out.Z_nT = f.Z;
    const Compass c = compass(k, f);
    out.magnetic_heading_deg = c.magnetic_deg;
    out.deviation_deg = c.deviation_deg;
    out.compass_heading_deg = c.compass_deg;
    out.hk_ratio = c.hk_ratio;
    const PoissonShip3D& ship = ship_at(k.t_s);
    const EarthField field{f.H, f.Z};
    out.coefficients = to_degrees(ship.horizontal.coefficients(field));
    out.lambda = ship.horizontal.lambda();
    out.P_nT = ship.horizontal.P;
    out.Q_nT = ship.horizontal.Q;
    out.R_nT = ship.R;
    return out;
}

void Voyage::Impl::check_track() {
    // Sample the track every minute (and at the end): latitude, the model's validity and the compass's field.
    const int samples = static_cast<int>(std::ceil(duration / 60.0));
    for (int i = 0; i <= samples; ++i) {
        const double t = std::min(duration, 60.0 * i);
        const Kinematics k = kinematics(t);
        // The leg (legs[i]) or the leg towards the waypoint (waypoints[i]).
        const std::string where =
            fmt::format("{}[{}]", spec.route.legs.empty() ? "waypoints" : "legs", k.leg);
        if (!std::isfinite(k.position.lat_deg) || std::fabs(k.position.lat_deg) > max_latitude_deg)
            bad(where, fmt::format("the track reaches beyond {:g}° of latitude {:.1f} h after the start",
                                   max_latitude_deg, t / 3600.0));
        const std::int64_t ms = unix_ms_at(t);
        const double year = decimal_year(ms);
        if (!spec.allow_outside_model && !model.valid_at(year))
            bad("start.time",
                fmt::format(
                    "the voyage runs to {} ({:.3f}), outside {}'s validity {:g}–{:g} (allow_outside_model "
                    "to extrapolate)",
                    format_timestamp(ms, Timestamps::iso), year, model.name(), model.min_time(),
                    model.max_time()));
        const Field f = field_at(k.position, ms);
        if (f.H < min_H_nT)
            bad(where,
                fmt::format(
                    "the track reaches {} where H = {:.0f} nT: below {:g} nT no magnetic compass works",
                    format_position(k.position), f.H, min_H_nT));
        if (i == samples) break;
    }
    // The number of lines.
    const auto end_ms = static_cast<std::int64_t>(std::floor(duration * 1000.0));
    auto count = [&](std::int64_t period, int per_instant) -> std::uint64_t {
        return period > 0
                   ? static_cast<std::uint64_t>(end_ms / period + 1) * static_cast<std::uint64_t>(per_instant)
                   : 0;
    };
    const Sensors& s = spec.sensors;
    lines = count(compass_period, 1) + count(gyro_period, (s.gyro.hdt ? 1 : 0) + (s.gyro.ths ? 1 : 0)) +
            count(rot_period, 1) +
            count(gnss_period,
                  (s.gnss.rmc ? 1 : 0) + (s.gnss.gga ? 1 : 0) + (s.gnss.vtg ? 1 : 0) + (s.gnss.zda ? 1 : 0)) +
            count(mag_period, 1);
    if (lines > max_lines)
        bad("sensors",
            fmt::format("the voyage would write {} lines: more than {} (lower the rates or shorten it)",
                        lines, max_lines));
}

void Voyage::Impl::draw_motion() {
    Rng rng(spec.seed, stream_motion);
    const Motion& m = spec.motion;
    constexpr int yaw_waves = 4, roll_waves = 3;
    for (int i = 0; i < yaw_waves; ++i) {
        const double period = m.yaw_period_s * (0.7 + 0.7 * rng.uniform());
        const double phase = 2.0 * pi * rng.uniform();
        if (m.yaw_sd_deg > 0)
            yaw.push_back({m.yaw_sd_deg * std::sqrt(2.0 / yaw_waves), 2.0 * pi / period, phase});
    }
    static constexpr std::array<double, roll_waves> roll_factors{0.93, 1.0, 1.07};
    for (double factor : roll_factors) {
        const double phase = 2.0 * pi * rng.uniform();
        if (m.roll_amplitude_deg > 0)
            roll.push_back({m.roll_amplitude_deg / std::sqrt(static_cast<double>(roll_waves)),
                            2.0 * pi / (m.roll_period_s * factor), phase});
    }
}

Voyage::Voyage(Spec spec, GeomagneticModel model) {
    auto impl = std::make_shared<Impl>(std::move(spec), std::move(model));
    impl->validate();
    impl->draw_motion();
    if (!impl->spec.route.legs.empty())
        impl->build_legs();
    else
        impl->build_waypoints();
    // Drifts, in time order.
    std::vector<Drift> drifts = impl->spec.drifts;
    for (std::size_t i = 0; i < drifts.size(); ++i)
        if (drifts[i].after_s > impl->duration)
            bad(fmt::format("drift[{}].after_s", i),
                fmt::format("{:g} s is after the end of the voyage ({:.0f} s)", drifts[i].after_s,
                            impl->duration));
    std::stable_sort(drifts.begin(), drifts.end(),
                     [](const Drift& a, const Drift& b) { return a.after_s < b.after_s; });
    impl->ships.push_back(impl->spec.ship);
    for (const Drift& d : drifts) {
        PoissonShip3D next = impl->ships.back();
        next.horizontal.P += d.dP_nT;
        next.horizontal.Q += d.dQ_nT;
        next.R += d.dR_nT;
        impl->ships.push_back(next);
        impl->drift_times.push_back(d.after_s);
    }
    impl->drifts = std::move(drifts);
    impl->check_track();
    impl_ = std::move(impl);
}

const Spec& Voyage::spec() const noexcept {
    return impl_->spec;
}
double Voyage::duration_s() const noexcept {
    return impl_->duration;
}
std::uint64_t Voyage::expected_lines() const noexcept {
    return impl_->lines;
}
Kinematics Voyage::kinematics_at(double t_s) const {
    return impl_->kinematics(t_s);
}

Truth Voyage::truth_at(double t_s) const {
    const Kinematics k = impl_->kinematics(t_s);
    return impl_->truth(k, impl_->field_at(k.position, impl_->unix_ms_at(k.t_s)));
}

RunStats Voyage::run(const LineSink& sink, const TruthSink& truth_sink) const {
    const Impl& im = *impl_;
    const Spec& sp = im.spec;
    const Sensors& se = sp.sensors;
    RunStats stats;

    std::int64_t tick = 1000;
    for (std::int64_t p : {im.compass_period, im.gyro_period, im.rot_period, im.gnss_period, im.mag_period})
        if (p > 0) tick = std::gcd(tick, p);
    const auto end_ms = static_cast<std::int64_t>(std::floor(im.duration * 1000.0));

    Rng rng_compass(sp.seed, stream_compass), rng_gyro(sp.seed, stream_gyro), rng_rot(sp.seed, stream_rot),
        rng_gnss(sp.seed, stream_gnss), rng_mag(sp.seed, stream_magnetometer);

    // GNSS position error (north, east), metres: a stationary first-order Gauss–Markov process.
    const GnssSensor& gn = se.gnss;
    const double gnss_dt = static_cast<double>(im.gnss_period) / 1000.0;
    const double phi = gn.position_correlation_s > 0 ? std::exp(-gnss_dt / gn.position_correlation_s) : 0.0;
    const double innovation = gn.position_sd_m * std::sqrt(1.0 - phi * phi);
    double err_n = gn.position_sd_m * rng_gnss.normal(), err_e = gn.position_sd_m * rng_gnss.normal();
    bool first_fix = true;

    // The field at whole seconds sa and sa + 1, linearly interpolated in between.
    auto field_at_second = [&](std::int64_t second) {
        const double t = std::min(static_cast<double>(second), im.duration);
        return im.field_at(im.kinematics(t).position, im.unix_ms_at(t));
    };
    std::int64_t sa = 0;
    Impl::Field fa = field_at_second(0), fb = field_at_second(1);

    LineWriter w;
    auto emit = [&]() {
        const std::string_view line = w.finish();
        ++stats.lines;
        stats.bytes += line.size();
        sink(line);
    };
    const double a = GeographicLib::Constants::WGS84_a(), f = GeographicLib::Constants::WGS84_f(),
                 e2 = f * (2 - f);

    for (std::int64_t t_ms = 0; t_ms <= end_ms; t_ms += tick) {
        const std::int64_t second = t_ms / 1000;
        if (second != sa) {
            sa = second;
            fa = fb;
            fb = field_at_second(second + 1);
        }
        const bool whole = t_ms % 1000 == 0;
        auto due = [&](std::int64_t period) { return period > 0 && t_ms % period == 0; };
        const bool gnss_due = due(im.gnss_period);
        const bool any = whole || gnss_due || due(im.compass_period) || due(im.gyro_period) ||
                         due(im.rot_period) || due(im.mag_period);
        if (!any) continue;
        const double t = static_cast<double>(t_ms) / 1000.0;
        // The position is needed only for the GNSS and the truth (the field is interpolated).
        const Kinematics k = im.kinematics(t, whole || gnss_due);
        const double frac = t - static_cast<double>(second);
        const Impl::Field fld{fa.declination + frac * (fb.declination - fa.declination),
                              fa.H + frac * (fb.H - fa.H), fa.Z + frac * (fb.Z - fa.Z)};
        const std::int64_t unix_ms = sp.start_unix_ms + t_ms;
        const Stamp st = calendar::utc_fields(unix_ms);
        w.set_prefix(unix_ms, st, sp.timestamps);

        // The exact compass at this instant (shared by HDG and XDR).
        std::optional<Impl::Compass> exact;
        auto compass = [&]() -> const Impl::Compass& {
            if (!exact) exact = im.compass(k, fld);
            return *exact;
        };

        if (gnss_due) {
            if (!first_fix) {
                err_n = phi * err_n + innovation * rng_gnss.normal();
                err_e = phi * err_e + innovation * rng_gnss.normal();
            }
            first_fix = false;
            const double sphi = std::sin(deg_to_rad(k.position.lat_deg));
            const double W = std::sqrt(1 - e2 * sphi * sphi);
            const double M = a * (1 - e2) / (W * W * W), N = a / W;
            const double lat = k.position.lat_deg + rad_to_deg(err_n / M);
            const double lon = wrap_lon(k.position.lon_deg +
                                        rad_to_deg(err_e / (N * std::cos(deg_to_rad(k.position.lat_deg)))));
            const double v = k.speed_kn * knot_mps, cog = deg_to_rad(k.course_over_ground_deg);
            const double vn = v * std::cos(cog) + gn.velocity_sd_mps * rng_gnss.normal();
            const double ve = v * std::sin(cog) + gn.velocity_sd_mps * rng_gnss.normal();
            const double sog_kn = std::hypot(vn, ve) / knot_mps;
            const double cog_out = quantise_heading(rad_to_deg(std::atan2(ve, vn)), 0.1);
            if (gn.rmc) {
                write_rmc(w, gn.talker, st, lat, lon, sog_kn, cog_out, gn.variation_field, fld.declination);
                emit();
            }
            if (gn.gga) {
                write_gga(w, gn.talker, st, lat, lon, gn.satellites, gn.hdop, gn.antenna_height_m);
                emit();
            }
            if (gn.vtg) {
                write_vtg(w, gn.talker, cog_out, quantise_heading(cog_out - fld.declination, 0.1), sog_kn);
                emit();
            }
            if (gn.zda) {
                write_zda(w, gn.talker, st);
                emit();
            }
        }
        if (due(im.gyro_period)) {
            const GyroSensor& g = se.gyro;
            const double reading = quantise_heading(
                k.true_heading_deg + g.error_deg + g.noise_sd_deg * rng_gyro.normal(), g.resolution_deg);
            if (g.hdt) {
                write_hdt(w, g.talker, reading, im.gyro_decimals);
                emit();
            }
            if (g.ths) {
                write_ths(w, g.talker, reading, im.gyro_decimals);
                emit();
            }
        }
        if (due(im.rot_period)) {
            const double rot = k.rate_of_turn_deg_per_min + se.rot.noise_sd_deg_per_min * rng_rot.normal();
            write_rot(w, se.rot.talker, rot);
            emit();
        }
        if (due(im.compass_period)) {
            const CompassSensor& c = se.compass;
            const double reading = quantise_heading(
                compass().compass_deg + c.noise_sd_deg * rng_compass.normal(), c.resolution_deg);
            write_hdg(w, c.talker, reading, im.compass_decimals, c.variation_field, fld.declination);
            emit();
        }
        if (due(im.mag_period)) {
            const MagnetometerSensor& mg = se.magnetometer;
            const Impl::Compass& x = compass();
            // The field at the compass in the level frame: along the keel's horizontal projection, level
            // starboard, down. The card points along it, KK = −atan2(Y', X').
            const double hk = x.hk_ratio * fld.H, kk = deg_to_rad(x.compass_deg);
            const double mx = std::round(hk * std::cos(kk) + mg.noise_sd_nT * rng_mag.normal());
            const double my = std::round(-hk * std::sin(kk) + mg.noise_sd_nT * rng_mag.normal());
            const double mz = std::round(x.vertical_nT + mg.noise_sd_nT * rng_mag.normal());
            write_xdr(w, mg.talker, k.heel_deg, mx, my, mz);
            emit();
        }
        if (whole && truth_sink) {
            truth_sink(im.truth(k, fld));
            ++stats.truth_rows;
        }
    }
    return stats;
}

// ---------------------------------------------------------------------------------------------------

std::int64_t unix_ms_from_utc(int year, int month, int day, int hour, int minute, double second) {
    if (month < 1 || month > 12) throw InputError(fmt::format("month {} does not exist", month));
    if (day < 1 || calendar::date_problem(year, static_cast<unsigned>(month), static_cast<unsigned>(day)) !=
                       calendar::DateProblem::none)
        throw InputError(fmt::format("{:04d}-{:02d} has no day {}", year, month, day));
    if (hour < 0 || hour > 23 || minute < 0 || minute > 59)
        throw InputError("the time of day is out of range");
    if (!std::isfinite(second) || second < 0 || second >= 60.0)
        throw InputError("the seconds must be in [0, 60) (the simulator's clock has no leap seconds)");
    return calendar::unix_ms(calendar::days_from_civil(year, static_cast<unsigned>(month), day), hour, minute,
                             static_cast<std::int64_t>(std::llround(second * 1000.0)));
}

std::string format_timestamp(std::int64_t unix_ms, Timestamps format) {
    switch (format) {
        case Timestamps::none:
            return {};
        case Timestamps::iso:
            return calendar::format_iso_timestamp_ms(unix_ms);
        case Timestamps::unix_seconds: {
            const std::int64_t sec = floor_div(unix_ms, 1000);
            return fmt::format("{}.{:03d}", sec, unix_ms - sec * 1000);
        }
    }
    return {};
}

double decimal_year(std::int64_t unix_ms) { return calendar::decimal_year(unix_ms); }

std::string nmea_sentence(std::string_view body) { return nmea::with_checksum(body); }

}  // namespace binnacle::voyage
