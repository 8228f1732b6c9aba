// The voyage simulator (binnacle/simulation/voyage.hpp) against independent referees: the project's NMEA parser for
// every line; the Poisson simulator (heel.hpp on_magnetic_course) and WMM2025 (geomagnetism.hpp), both
// evaluated here from the truth's position and time, for the compass, the gyro and the variation;
// GeographicLib's geodesics (bearing.hpp) for the track; finite differences for the rate of turn.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "binnacle/core/angle.hpp"
#include "binnacle/sea/bearing.hpp"
#include "binnacle/core/error.hpp"
#include "binnacle/sea/geomagnetism.hpp"
#include "binnacle/ship/heel.hpp"
#include "binnacle/nmea/nmea.hpp"
#include "binnacle/simulation/voyage.hpp"

namespace {

using namespace binnacle;
using namespace binnacle::voyage;

const GeomagneticModel& wmm() {
    static const GeomagneticModel m("wmm2025", BINNACLE_WMM_DATA_DIR);
    return m;
}

/// examples/ship_unadjusted.json: large B and C, a heeling error of about 1° per degree.
PoissonShip3D unadjusted_ship() {
    PoissonShip3D s;
    s.horizontal = {-0.0213, -0.0079, 0.012, 0.0016, -0.1787, -0.009, 3454, -2790};
    s.g = 0.006;
    s.h = -0.004;
    s.k = -0.16;
    s.R = -16160;
    return s;
}

constexpr std::int64_t start_of_day_ms = 4 * 3600 * 1000;  // the voyages start at 04:00 UTC

Spec legs_spec() {
    Spec s;
    s.ship = unadjusted_ship();
    s.start = {54.5, 18.9};
    s.start_unix_ms = unix_ms_from_utc(2026, 6, 1, 4, 0, 0);
    s.route.legs = {{45, 12, 600, TurnDirection::shortest},
                    {135, 12, 600, TurnDirection::shortest},
                    {260, 14, 900, TurnDirection::shortest},
                    {10, 10, 700, TurnDirection::port}};
    s.motion.rate_of_turn_deg_per_s = 0.5;
    s.motion.turn_ramp_s = 10;
    s.sensors.compass.noise_sd_deg = 0.1;
    s.sensors.gyro.error_deg = 0.5;
    s.sensors.gyro.ths = true;
    s.sensors.magnetometer.enabled = true;
    s.sensors.magnetometer.noise_sd_nT = 5;
    s.seed = 7;
    return s;
}

Spec waypoint_spec(Track track) {
    Spec s = legs_spec();
    s.route.legs.clear();
    s.start = {54.4, 18.7};
    s.route.waypoints = {{{54.6, 18.95}, 12}, {{54.78, 18.67}, 14}, {{54.85, 18.9}, 14}, {{54.75, 19.1}, 10}};
    s.route.track = track;
    return s;
}

struct Log {
    std::vector<std::string> lines;
    std::vector<Truth> truth;
    RunStats stats;
};

Log run(const Voyage& v) {
    Log log;
    log.stats = v.run([&](std::string_view line) { log.lines.emplace_back(line); },
                      [&](const Truth& t) { log.truth.push_back(t); });
    return log;
}

/// The line's time from its ISO prefix "2026-06-01THH:MM:SS.mmmZ ", ms since the start; −1 if none.
std::int64_t line_ms(const std::string& line) {
    if (line.size() < 25 || line[10] != 'T' || line[23] != 'Z' || line[24] != ' ') return -1;
    auto num = [&](std::size_t pos, std::size_t n) { return std::stoll(line.substr(pos, n)); };
    return ((num(11, 2) * 60 + num(14, 2)) * 60 + num(17, 2)) * 1000 + num(20, 3) - start_of_day_ms;
}

std::string sentence_of(const std::string& line) {
    return line.substr(25);
}

/// The decimal year of a time on 2026-06-01 (not a leap year), computed here from NOAA's convention.
double year_at(double t_s) {
    return decimal_year_from_date("2026-06-01") + (4 * 3600.0 + t_s) / (365.0 * 86400.0);
}

struct Referee {
    double variation_deg, deviation_deg;
};

/// The variation and the exact deviation of `ship` at the truth's place, time, heading and heel.
Referee referee(const PoissonShip3D& ship, const GeoPosition& p, double t_s, double true_heading_deg,
                double heel_deg, double trim_deg) {
    const FieldElements f = wmm().field(p.lat_deg, p.lon_deg, 0.0, year_at(t_s));
    const double theta = wrap_360(true_heading_deg - f.declination);
    const HeeledHeading h =
        on_magnetic_course(ship, EarthField{f.H, f.Z}, deg_to_rad(theta), ShipAttitude{heel_deg, trim_deg});
    return {f.declination, rad_to_deg(h.deviation_rad)};
}

const Voyage& legs_voyage() {
    static const Voyage v(legs_spec(), wmm());
    return v;
}
const Log& legs_log() {
    static const Log log = run(legs_voyage());
    return log;
}

// ---------------------------------------------------------------------------------------------------

TEST(VoyageLog, EveryLineParsesWithAValidChecksumAndCrLf) {
    const Log& log = legs_log();
    ASSERT_EQ(log.stats.lines, log.lines.size());
    EXPECT_EQ(log.lines.size(), legs_voyage().expected_lines());
    std::map<std::string, int> count;
    std::int64_t last_ms = -1;
    for (const std::string& line : log.lines) {
        ASSERT_GE(line.size(), 2u);
        ASSERT_EQ(line.substr(line.size() - 2), "\r\n") << line;
        const std::int64_t ms = line_ms(line);
        ASSERT_GE(ms, last_ms) << line;  // time order
        last_ms = ms;
        const std::string s = sentence_of(line);
        ASSERT_LE(s.size(), 82u) << s;
        // The checksum, recomputed here.
        const auto star = s.find('*');
        ASSERT_NE(star, std::string::npos) << s;
        unsigned sum = 0;
        for (std::size_t i = 1; i < star; ++i) sum ^= static_cast<unsigned char>(s[i]);
        EXPECT_EQ(std::stoul(s.substr(star + 1, 2), nullptr, 16), sum) << s;
        const nmea::ParseResult r = nmea::parse_sentence(s);
        ASSERT_TRUE(r.ok()) << s << " refused: " << nmea::name(r.reason());
        count[std::string(nmea::name(r.type()))]++;
    }
    for (const char* t : {"HDG", "HDT", "THS", "ROT", "RMC", "GGA", "VTG", "ZDA", "XDR"})
        EXPECT_GT(count[t], 0) << t;
    const double seconds = std::floor(legs_voyage().duration_s());
    EXPECT_EQ(count["HDG"], static_cast<int>(seconds * 10) + 1);
    EXPECT_EQ(count["RMC"], static_cast<int>(seconds) + 1);
    EXPECT_EQ(log.truth.size(), static_cast<std::size_t>(seconds) + 1);
    EXPECT_DOUBLE_EQ(legs_voyage().duration_s(), 600 + 600 + 900 + 700);
}

TEST(VoyageLog, TalkersAsConfigured) {
    for (const std::string& line : legs_log().lines) {
        const nmea::ParseResult r = nmea::parse_sentence(sentence_of(line));
        ASSERT_TRUE(r.ok());
        std::visit(
            [&](const auto& s) {
                const std::string_view t = s.talker.view();
                switch (r.type()) {
                    case nmea::SentenceType::hdg:
                    case nmea::SentenceType::xdr:
                        EXPECT_EQ(t, "HC");
                        break;
                    case nmea::SentenceType::hdt:
                    case nmea::SentenceType::ths:
                        EXPECT_EQ(t, "HE");
                        break;
                    case nmea::SentenceType::rot:
                        EXPECT_EQ(t, "TI");
                        break;
                    default:
                        EXPECT_EQ(t, "GP");
                }
            },
            r.sentence());
    }
}

TEST(VoyageLog, CompassPlusDeviationPlusVariationIsTheTrueHeading) {
    const Log& log = legs_log();
    const Spec& spec = legs_voyage().spec();
    double sum = 0, sum2 = 0;
    int n = 0, half_seconds = 0;
    for (const std::string& line : log.lines) {
        const nmea::ParseResult r = nmea::parse_sentence(sentence_of(line));
        const auto* hdg = r.get_if<nmea::Hdg>();
        if (!hdg) continue;
        const std::int64_t ms = line_ms(line);
        ASSERT_TRUE(hdg->heading_deg.has_value());
        EXPECT_FALSE(hdg->deviation_deg.has_value());  // the monitor finds the deviation itself
        double true_heading = 0;
        Referee ref{};
        if (ms % 1000 == 0) {
            const Truth& t = log.truth[static_cast<std::size_t>(ms / 1000)];
            const Kinematics& k = t.kinematics;
            ref = referee(spec.ship, k.position, k.t_s, k.true_heading_deg, k.heel_deg, k.trim_deg);
            true_heading = k.true_heading_deg;
            EXPECT_NEAR(t.deviation_deg, ref.deviation_deg, 1e-9);
            EXPECT_NEAR(t.variation_deg, ref.variation_deg, 1e-9);
            EXPECT_NEAR(
                wrap_180(t.compass_heading_deg + t.deviation_deg + t.variation_deg - k.true_heading_deg), 0.0,
                1e-9);
        } else if (ms % 1000 == 500) {
            // Between whole seconds the simulator interpolates the field: the referee evaluates it here.
            const Kinematics k = legs_voyage().kinematics_at(static_cast<double>(ms) / 1000.0);
            ref = referee(spec.ship, k.position, k.t_s, k.true_heading_deg, k.heel_deg, k.trim_deg);
            true_heading = k.true_heading_deg;
            ++half_seconds;
        } else {
            continue;
        }
        const double residual =
            wrap_180(*hdg->heading_deg + ref.deviation_deg + ref.variation_deg - true_heading);
        // 5 sd of the noise (0.1°) plus half the resolution (0.05°).
        ASSERT_LE(std::fabs(residual), 0.55) << line;
        sum += residual;
        sum2 += residual * residual;
        ++n;
    }
    ASSERT_GT(n, 5000);
    EXPECT_GT(half_seconds, 2500);
    const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
    EXPECT_NEAR(mean, 0.0, 0.01);
    // White noise 0.1° and rounding to 0.1° (uniform, sd 0.1/√12): √(0.01 + 0.01/12) = 0.104°.
    EXPECT_NEAR(sd, std::sqrt(0.01 + 0.01 / 12), 0.01);
}

TEST(VoyageLog, TheDeviationIsLargeAndChangesWithHeadingAndField) {
    // The unadjusted ship: several degrees of deviation, and the coefficients follow H and Z.
    const Log& log = legs_log();
    double lo = 1e9, hi = -1e9, Bmin = 1e9, Bmax = -1e9;
    for (const Truth& t : log.truth) {
        lo = std::min(lo, t.deviation_deg);
        hi = std::max(hi, t.deviation_deg);
        Bmin = std::min(Bmin, t.coefficients.B);
        Bmax = std::max(Bmax, t.coefficients.B);
        const Coefficients c = legs_voyage().spec().ship.horizontal.coefficients(EarthField{t.H_nT, t.Z_nT});
        EXPECT_NEAR(t.coefficients.B, rad_to_deg(c.B), 1e-12);
        EXPECT_NEAR(t.coefficients.C, rad_to_deg(c.C), 1e-12);
    }
    EXPECT_GT(hi - lo, 10.0);
    EXPECT_GT(Bmax - Bmin, 1e-3);  // H changes along the track, and with it B = (P + cZ)/λH
}

TEST(VoyageLog, GyroReadsTrueHeadingPlusItsError) {
    const Log& log = legs_log();
    int n = 0;
    double sum = 0;
    for (const std::string& line : log.lines) {
        const nmea::ParseResult r = nmea::parse_sentence(sentence_of(line));
        std::optional<double> h;
        if (const auto* hdt = r.get_if<nmea::Hdt>()) h = hdt->heading_deg;
        if (const auto* ths = r.get_if<nmea::Ths>()) {
            h = ths->heading_deg;
            EXPECT_EQ(ths->mode, nmea::Mode::autonomous);
        }
        if (!h) continue;
        const Truth& t = log.truth[static_cast<std::size_t>(line_ms(line) / 1000)];
        const double e = wrap_180(*h - t.kinematics.true_heading_deg);
        ASSERT_NEAR(e, 0.5, 5 * 0.05 + 0.05) << line;
        sum += e;
        ++n;
    }
    ASSERT_GT(n, 1000);
    EXPECT_NEAR(sum / n, 0.5, 0.01);
}

TEST(VoyageLog, VariationInTheSentencesIsWmmAtThePosition) {
    const Log& log = legs_log();
    int rmc = 0, hdg = 0, vtg = 0;
    for (const std::string& line : log.lines) {
        const std::int64_t ms = line_ms(line);
        if (ms % 1000 != 0) continue;
        const Truth& t = log.truth[static_cast<std::size_t>(ms / 1000)];
        const double d = wmm()
                             .field(t.kinematics.position.lat_deg, t.kinematics.position.lon_deg, 0,
                                    year_at(t.kinematics.t_s))
                             .declination;
        const nmea::ParseResult r = nmea::parse_sentence(sentence_of(line));
        if (const auto* s = r.get_if<nmea::Rmc>()) {
            ASSERT_TRUE(s->variation_deg.has_value());
            EXPECT_NEAR(*s->variation_deg, d, 0.05 + 1e-9);
            ++rmc;
        } else if (const auto* h = r.get_if<nmea::Hdg>()) {
            ASSERT_TRUE(h->variation_deg.has_value());
            EXPECT_NEAR(*h->variation_deg, d, 0.05 + 1e-9);
            ++hdg;
        } else if (const auto* v = r.get_if<nmea::Vtg>()) {
            ASSERT_TRUE(v->course_true_deg && v->course_magnetic_deg);
            EXPECT_NEAR(wrap_180(*v->course_true_deg - *v->course_magnetic_deg), d, 0.1 + 1e-9);
            ++vtg;
        }
    }
    EXPECT_GT(rmc, 2000);
    EXPECT_GT(hdg, 2000);
    EXPECT_GT(vtg, 2000);
}

TEST(VoyageLog, GnssFollowsTheTruthWithinItsNoise) {
    const Log& log = legs_log();
    double max_err = 0;
    int n = 0;
    for (const std::string& line : log.lines) {
        const nmea::ParseResult r = nmea::parse_sentence(sentence_of(line));
        const auto* s = r.get_if<nmea::Rmc>();
        if (!s) continue;
        const Truth& t = log.truth[static_cast<std::size_t>(line_ms(line) / 1000)];
        ASSERT_TRUE(s->latitude_deg && s->longitude_deg && s->speed_knots && s->course_true_deg && s->date &&
                    s->time);
        EXPECT_EQ(s->date->year, 2026);
        EXPECT_EQ(s->date->month, 6);
        EXPECT_EQ(s->date->day, 1);
        EXPECT_NEAR(s->time->seconds_of_day(), 4 * 3600.0 + t.kinematics.t_s, 1e-6);
        const Geodesic g = geodesic_inverse(t.kinematics.position, {*s->latitude_deg, *s->longitude_deg});
        max_err = std::max(max_err, g.distance_m);
        EXPECT_NEAR(*s->speed_knots, t.kinematics.speed_kn, 0.5);
        ++n;
    }
    ASSERT_GT(n, 2000);
    EXPECT_LT(max_err, 6 * 2.5 * std::sqrt(2.0));
    EXPECT_GT(max_err, 1.0);  // there is noise
}

TEST(VoyageLog, MagnetometerShowsTheCompassField) {
    const Log& log = legs_log();
    int n = 0;
    for (const std::string& line : log.lines) {
        const nmea::ParseResult r = nmea::parse_sentence(sentence_of(line));
        const auto* x = r.get_if<nmea::Xdr>();
        if (!x) continue;
        const nmea::XdrMagnetometer m = nmea::magnetometer(*x);
        ASSERT_TRUE(m.x && m.y && m.z) << line;
        const Truth& t = log.truth[static_cast<std::size_t>(line_ms(line) / 1000)];
        // The card points along the horizontal field: KK = −atan2(Y', X'); |H'| = H_k.
        EXPECT_NEAR(wrap_180(rad_to_deg(-std::atan2(*m.y, *m.x)) - t.compass_heading_deg), 0.0, 0.15) << line;
        EXPECT_NEAR(std::hypot(*m.x, *m.y), t.hk_ratio * t.H_nT, 30.0);
        ++n;
    }
    EXPECT_GT(n, 2000);
}

TEST(VoyageTrack, TurnRateNeverExceedsTheSetRate) {
    Spec s = legs_spec();
    s.sensors.rot.noise_sd_deg_per_min = 0;
    const Voyage v(s, wmm());
    const Log log = run(v);
    double max_rot = 0;
    for (std::size_t i = 0; i + 1 < log.truth.size(); ++i) {
        const double r = std::fabs(log.truth[i].kinematics.rate_of_turn_deg_per_min);
        EXPECT_LE(r, 30.0 + 1e-9);
        max_rot = std::max(max_rot, r);
        const double dh =
            wrap_180(log.truth[i + 1].kinematics.true_heading_deg - log.truth[i].kinematics.true_heading_deg);
        EXPECT_LE(std::fabs(dh), 0.5 + 1e-9) << "t = " << i;
    }
    EXPECT_GT(max_rot, 29.99);  // the turns reach the set rate
    // Finer: finite differences over 0.1 s everywhere.
    double prev = v.kinematics_at(0).true_heading_deg, max_step = 0;
    for (double t = 0.1; t <= v.duration_s(); t += 0.1) {
        const double h = v.kinematics_at(t).true_heading_deg;
        max_step = std::max(max_step, std::fabs(wrap_180(h - prev)));
        prev = h;
    }
    EXPECT_LE(max_step, 0.05 + 1e-9);
    // The ROT sentences (no noise) say the same.
    for (const std::string& line : log.lines) {
        const nmea::ParseResult r = nmea::parse_sentence(sentence_of(line));
        if (const auto* rot = r.get_if<nmea::Rot>()) {
            ASSERT_TRUE(rot->rate_deg_per_min.has_value());
            EXPECT_LE(std::fabs(*rot->rate_deg_per_min), 30.05);
            const Truth& t = log.truth[static_cast<std::size_t>(line_ms(line) / 1000)];
            EXPECT_NEAR(*rot->rate_deg_per_min, t.kinematics.rate_of_turn_deg_per_min, 0.05 + 1e-9);
        }
    }
}

TEST(VoyageTrack, LegsAreSteadyCoursesJoinedByTurnsTheRightWay) {
    const Log& log = legs_log();
    const Spec& s = legs_voyage().spec();
    // At the end of each leg the ship is steady on its course.
    double t_end = 0;
    for (const Leg& leg : s.route.legs) {
        t_end += leg.duration_s;
        const Kinematics k = legs_voyage().kinematics_at(t_end - 1.0);
        EXPECT_FALSE(k.turning);
        EXPECT_NEAR(wrap_180(k.course_over_ground_deg - leg.course_deg), 0.0, 1e-9);
        EXPECT_NEAR(k.speed_kn, leg.speed_kn, 1e-12);
    }
    // The last turn (260° → 010°, forced to port) turns to port all the way: 250°.
    double turned = 0;
    for (std::size_t i = 2100; i + 1 < log.truth.size(); ++i) {
        const double dh = wrap_180(log.truth[i + 1].kinematics.course_over_ground_deg -
                                   log.truth[i].kinematics.course_over_ground_deg);
        EXPECT_LE(dh, 1e-9);
        turned += dh;
    }
    EXPECT_NEAR(turned, -250.0, 1e-6);
}

TEST(VoyageTrack, SteadyLegsStepAlongTheGeodesicAtTheirSpeed) {
    const Log& log = legs_log();
    int n = 0;
    for (std::size_t i = 0; i + 1 < log.truth.size(); ++i) {
        const Kinematics& a = log.truth[i].kinematics;
        const Kinematics& b = log.truth[i + 1].kinematics;
        if (a.turning || b.turning || a.leg != b.leg) continue;
        // One second on a steady course: the geodesic leaving at the course, v·1 s long (a rhumb line's step
        // differs from the geodesic's by far less than a millimetre over 6 m).
        const GeodesicPoint p =
            geodesic_direct(a.position, a.course_over_ground_deg, a.speed_kn * 1852.0 / 3600.0);
        EXPECT_LT(geodesic_inverse(p.position, b.position).distance_m, 1e-3) << "t = " << i;
        ++n;
    }
    EXPECT_GT(n, 1500);
}

TEST(VoyageTrack, WaypointLegsLieOnTheGeodesicBetweenTheWaypoints) {
    const Spec s = waypoint_spec(Track::geodesic);
    const Voyage v(s, wmm());
    std::vector<GeoPosition> pts{s.start};
    for (const Waypoint& w : s.route.waypoints) pts.push_back(w.position);
    int n = 0;
    double max_xtd = 0;
    for (double t = 0; t <= v.duration_s(); t += 5.0) {
        const Kinematics k = v.kinematics_at(t);
        if (k.turning) continue;
        const auto i = static_cast<std::size_t>(k.leg);
        const Geodesic leg = geodesic_inverse(pts[i], pts[i + 1]);
        const double along_from = geodesic_inverse(pts[i], k.position).distance_m;
        if (along_from < 1.0) continue;
        const Geodesic to = geodesic_inverse(pts[i], k.position);
        const double xtd = to.distance_m * std::sin(deg_to_rad(wrap_180(to.azimuth_deg - leg.azimuth_deg)));
        max_xtd = std::max(max_xtd, std::fabs(xtd));
        // Heading along the geodesic towards the next waypoint.
        if (geodesic_inverse(k.position, pts[i + 1]).distance_m > 2000.0) {
            EXPECT_NEAR(
                wrap_180(k.course_over_ground_deg - geodesic_inverse(k.position, pts[i + 1]).azimuth_deg),
                0.0, 0.02);
        }
        ++n;
    }
    EXPECT_GT(n, 500);
    EXPECT_LT(max_xtd, 1.0);
    // The voyage ends at the last waypoint, and the turns cut the corners by the turning circle only.
    EXPECT_LT(geodesic_inverse(v.kinematics_at(v.duration_s()).position, pts.back()).distance_m, 0.01);
    // The speed along the track is the waypoint's.
    const Kinematics k = v.kinematics_at(100);
    const Kinematics k1 = v.kinematics_at(101);
    EXPECT_NEAR(geodesic_inverse(k.position, k1.position).distance_m, 12 * 1852.0 / 3600.0, 1e-6);
}

TEST(VoyageTrack, RhumbTrackHoldsAConstantCourse) {
    const Spec s = waypoint_spec(Track::rhumb);
    const Voyage v(s, wmm());
    int n = 0;
    for (double t = 0; t + 10 <= v.duration_s(); t += 10.0) {
        const Kinematics a = v.kinematics_at(t), b = v.kinematics_at(t + 10);
        if (a.turning || b.turning || a.leg != b.leg) continue;
        EXPECT_NEAR(wrap_180(a.course_over_ground_deg - b.course_over_ground_deg), 0.0, 1e-9);
        EXPECT_DOUBLE_EQ(a.rate_of_turn_deg_per_min, 0.0);
        ++n;
    }
    EXPECT_GT(n, 100);
}

TEST(VoyageDrift, TheDeviationChangesAfterTheDriftByWhatTheSimulatorSays) {
    Spec s = legs_spec();
    s.drifts = {{900, 300, -200, 0}};
    const Voyage v(s, wmm());
    const Log log = run(v);
    PoissonShip3D drifted = s.ship;
    drifted.horizontal.P += 300;
    drifted.horizontal.Q -= 200;
    double max_change = 0;
    for (const Truth& t : log.truth) {
        const Kinematics& k = t.kinematics;
        const bool after = k.t_s >= 900;
        const Referee before_ref =
            referee(s.ship, k.position, k.t_s, k.true_heading_deg, k.heel_deg, k.trim_deg);
        const Referee after_ref =
            referee(drifted, k.position, k.t_s, k.true_heading_deg, k.heel_deg, k.trim_deg);
        EXPECT_NEAR(t.deviation_deg, after ? after_ref.deviation_deg : before_ref.deviation_deg, 1e-9)
            << k.t_s;
        EXPECT_DOUBLE_EQ(t.P_nT, after ? 3454 + 300 : 3454);
        EXPECT_DOUBLE_EQ(t.Q_nT, after ? -2790 - 200 : -2790);
        if (after)
            max_change =
                std::max(max_change, std::fabs(wrap_180(after_ref.deviation_deg - before_ref.deviation_deg)));
    }
    EXPECT_GT(max_change, 0.5);
    // The compass sentences follow the drifted ship.
    int n = 0;
    for (const std::string& line : log.lines) {
        const std::int64_t ms = line_ms(line);
        if (ms % 1000 != 0 || ms < 900000) continue;
        const nmea::ParseResult parsed = nmea::parse_sentence(sentence_of(line));
        const auto* hdg = parsed.get_if<nmea::Hdg>();
        if (!hdg) continue;
        const Kinematics& k = log.truth[static_cast<std::size_t>(ms / 1000)].kinematics;
        const Referee ref = referee(drifted, k.position, k.t_s, k.true_heading_deg, k.heel_deg, k.trim_deg);
        EXPECT_LE(std::fabs(wrap_180(*hdg->heading_deg + ref.deviation_deg + ref.variation_deg -
                                     k.true_heading_deg)),
                  0.55);
        ++n;
    }
    EXPECT_GT(n, 1000);
}

TEST(VoyageRun, DeterministicBySeed) {
    Spec s = legs_spec();
    s.motion.yaw_sd_deg = 0.5;
    s.motion.roll_amplitude_deg = 3;
    auto text = [](const Voyage& v) {
        std::string all;
        v.run([&](std::string_view l) { all.append(l); });
        return all;
    };
    const Voyage a(s, wmm());
    const Voyage copy = a;
    const std::string first = text(a);
    EXPECT_EQ(first, text(a));                 // the same voyage run again
    EXPECT_EQ(first, text(copy));              // a copy
    EXPECT_EQ(first, text(Voyage(s, wmm())));  // built again from the same spec
    s.seed = 8;
    EXPECT_NE(first, text(Voyage(s, wmm())));
}

TEST(VoyageRun, YawAndRollHaveTheirStatedSize) {
    Spec s = legs_spec();
    s.motion.yaw_sd_deg = 1.0;
    s.motion.roll_amplitude_deg = 4.0;
    const Voyage v(s, wmm());
    double yaw2 = 0, roll2 = 0;
    int n = 0;
    for (double t = 0; t < 600; t += 0.5) {  // the first leg, steady on 045°
        const Kinematics k = v.kinematics_at(t);
        const double yaw = wrap_180(k.true_heading_deg - k.course_over_ground_deg);
        yaw2 += yaw * yaw;
        roll2 += k.heel_deg * k.heel_deg;
        ++n;
    }
    // Random phases over 10 minutes: the rms within 40 % of its expectation.
    EXPECT_NEAR(std::sqrt(yaw2 / n), 1.0, 0.4);
    EXPECT_NEAR(std::sqrt(roll2 / n), 4.0 / std::sqrt(2.0), 0.4 * 4.0 / std::sqrt(2.0));
}

TEST(VoyageRun, TimestampFormats) {
    const std::int64_t ms = unix_ms_from_utc(2026, 6, 1, 12, 0, 0.1);
    EXPECT_EQ(ms, 1780315200100);
    EXPECT_EQ(format_timestamp(ms, Timestamps::iso), "2026-06-01T12:00:00.100Z");
    EXPECT_EQ(format_timestamp(ms, Timestamps::unix_seconds), "1780315200.100");
    EXPECT_EQ(format_timestamp(ms, Timestamps::none), "");
    EXPECT_DOUBLE_EQ(decimal_year(unix_ms_from_utc(2026, 1, 1, 0, 0, 0)), 2026.0);
    EXPECT_NEAR(decimal_year(unix_ms_from_utc(2028, 7, 2, 0, 0, 0)), decimal_year_from_date("2028-07-02"),
                1e-12);
    const unsigned sum = nmea::checksum("HEHDT,123.4,T");
    std::string expected = "$HEHDT,123.4,T*";
    expected.push_back("0123456789ABCDEF"[sum >> 4]);
    expected.push_back("0123456789ABCDEF"[sum & 15]);
    expected.append("\r\n");
    EXPECT_EQ(nmea_sentence("HEHDT,123.4,T"), expected);
    Spec s = legs_spec();
    s.route.legs = {{90, 12, 20, TurnDirection::shortest}};
    s.timestamps = Timestamps::unix_seconds;
    std::vector<std::string> lines;
    Voyage(s, wmm()).run([&](std::string_view l) { lines.emplace_back(l); });
    ASSERT_FALSE(lines.empty());
    EXPECT_EQ(lines.front().substr(0, 15), "1780286400.000 ");  // 2026-06-01T04:00:00Z
    s.timestamps = Timestamps::none;
    lines.clear();
    Voyage(s, wmm()).run([&](std::string_view l) { lines.emplace_back(l); });
    for (const std::string& l : lines) {
        ASSERT_EQ(l.front(), '$');
        EXPECT_TRUE(nmea::parse_sentence(l).ok()) << l;
    }
}

TEST(VoyageRun, ADayAtTenHertzIsMillionsOfLines) {
    // Not a timing test (docs/voyage.md measures the speed): the line count of a day, without storing them.
    Spec s = legs_spec();
    s.route.legs = {{0, 12, 21600}, {90, 12, 21600}, {180, 12, 21600}, {270, 12, 21600}};
    s.sensors.magnetometer.enabled = false;
    s.sensors.gyro.ths = false;
    const Voyage v(s, wmm());
    std::uint64_t lines = 0, bytes = 0;
    const RunStats st = v.run([&](std::string_view l) {
        ++lines;
        bytes += l.size();
    });
    EXPECT_EQ(st.lines, lines);
    EXPECT_EQ(st.bytes, bytes);
    EXPECT_EQ(lines, v.expected_lines());
    EXPECT_EQ(lines, 864001u + 6u * 86401u);  // HDG at 10 Hz; HDT, ROT, RMC, GGA, VTG, ZDA at 1 Hz
}

// ---------------------------------------------------------------------------------------------------

/// The InputError's field when building the voyage, or "(none)".
std::string refused_field(const Spec& s) {
    try {
        const Voyage v(s, wmm());
    } catch (const InputError& e) {
        return e.field();
    }
    return "(none)";
}

TEST(VoyageValidation, RefusesWhatCannotBeSailedNamingTheField) {
    auto with = [](auto change) {
        Spec s = legs_spec();
        change(s);
        return refused_field(s);
    };
    EXPECT_EQ(with([](Spec&) {}), "(none)");
    EXPECT_EQ(with([](Spec& s) { s.route.legs[1].speed_kn = -3; }), "legs[1].speed_kn");
    EXPECT_EQ(with([](Spec& s) { s.route.legs[1].speed_kn = std::nan(""); }), "legs[1].speed_kn");
    EXPECT_EQ(with([](Spec& s) { s.route.legs[2].duration_s = 1e12; }), "legs[2].duration_s");
    EXPECT_EQ(with([](Spec& s) { s.route.legs[2].course_deg = 400; }), "legs[2].course_deg");
    EXPECT_EQ(with([](Spec& s) { s.route.legs[1].duration_s = 60; }),
              "legs[1].duration_s");  // the 90° turn takes 190 s
    EXPECT_EQ(with([](Spec& s) { s.route.legs.clear(); }), "legs");
    EXPECT_EQ(with([](Spec& s) { s.route.waypoints = {{{54.6, 18.9}, 12}}; }), "legs");  // both
    EXPECT_EQ(with([](Spec& s) { s.start.lat_deg = 95; }), "start.lat");
    EXPECT_EQ(with([](Spec& s) { s.start.lon_deg = std::numeric_limits<double>::infinity(); }), "start.lon");
    EXPECT_EQ(with([](Spec& s) { s.start_unix_ms = unix_ms_from_utc(2031, 1, 1, 0, 0, 0); }), "start.time");
    EXPECT_EQ(with([](Spec& s) { s.sensors.compass.rate_hz = 3; }), "sensors.compass.rate_hz");
    EXPECT_EQ(with([](Spec& s) { s.sensors.compass.rate_hz = 0; }), "sensors.compass.rate_hz");
    EXPECT_EQ(with([](Spec& s) { s.sensors.compass.resolution_deg = 2.0; }),
              "sensors.compass.resolution_deg");
    EXPECT_EQ(with([](Spec& s) { s.sensors.compass.talker = "hc"; }), "sensors.compass.talker");
    EXPECT_EQ(with([](Spec& s) { s.sensors.gyro.noise_sd_deg = -1; }), "sensors.gyro.noise_sd_deg");
    EXPECT_EQ(with([](Spec& s) { s.sensors.gnss.satellites = 120; }), "sensors.gnss.satellites");
    EXPECT_EQ(with([](Spec& s) { s.motion.rate_of_turn_deg_per_s = 0; }), "motion.rate_of_turn_deg_per_s");
    EXPECT_EQ(with([](Spec& s) { s.motion.roll_amplitude_deg = 45; }), "motion.roll_amplitude_deg");
    EXPECT_EQ(with([](Spec& s) { s.drifts = {{1e9, 300, 0, 0}}; }), "drift[0].after_s");
    EXPECT_EQ(with([](Spec& s) { s.drifts = {{100, 300, 0, 0}, {4000, 1, 0, 0}}; }), "drift[1].after_s");
    EXPECT_EQ(with([](Spec& s) { s.drifts = {{100, std::nan(""), 0, 0}}; }), "drift[0].dP_nT");
    EXPECT_EQ(with([](Spec& s) { s.ship.horizontal.P = std::nan(""); }), "ship");
    EXPECT_EQ(with([](Spec& s) {
                  s.sensors.compass.enabled = s.sensors.gyro.enabled = s.sensors.rot.enabled =
                      s.sensors.gnss.enabled = s.sensors.magnetometer.enabled = false;
              }),
              "sensors");
    // Sailing north for days runs into the Arctic.
    EXPECT_EQ(with([](Spec& s) { s.route.legs = {{0, 30, 6 * 86400.0}}; }), "legs[0]");
    // More than 8 days.
    EXPECT_EQ(with([](Spec& s) { s.route.legs = {{90, 5, 5 * 86400.0}, {270, 5, 5 * 86400.0}}; }), "legs");
}

TEST(VoyageValidation, WaypointRoutesThatCannotBeSailed) {
    auto with = [](auto change) {
        Spec s = waypoint_spec(Track::geodesic);
        change(s);
        return refused_field(s);
    };
    EXPECT_EQ(with([](Spec&) {}), "(none)");
    // A U-turn at a waypoint.
    EXPECT_EQ(with([](Spec& s) {
                  s.route.waypoints = {{{54.6, 18.7}, 12}, {{54.4, 18.7001}, 12}};
              }),
              "waypoints[0]");
    // A leg too short for the turns at its ends.
    EXPECT_EQ(with([](Spec& s) {
                  s.route.waypoints = {{{54.5, 18.7}, 12}, {{54.502, 18.704}, 12}, {{54.5, 18.8}, 12}};
              }),
              "waypoints[1]");
    // The same point twice.
    EXPECT_EQ(with([](Spec& s) { s.route.waypoints = {{{54.4, 18.7}, 12}}; }), "waypoints[0]");
    EXPECT_EQ(with([](Spec& s) { s.route.waypoints[2].speed_kn = 0; }), "waypoints[2].speed_kn");
    EXPECT_EQ(with([](Spec& s) { s.route.waypoints[1].position.lat_deg = 85; }), "waypoints[1].lat");
}

}  // namespace
