// The seed's idea on the bridge: with a magnetometer at the compass (XDR MAGX/MAGY) the monitor has H_k/H
// as well as δ, and one course fixes both B and C (eqs. (3) and (6) with the table's λ); without it, one
// course fixes only the combination B sin KK + C cos KK. The voyage and its truth come from voyage.hpp
// (the Poisson ship in the WMM2025 field along the track), the referee.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "binnacle/core/angle.hpp"
#include "binnacle/core/coefficients.hpp"
#include "binnacle/core/error.hpp"
#include "binnacle/sea/geomagnetism.hpp"
#include "binnacle/monitor/monitor.hpp"
#include "binnacle/nmea/nmea.hpp"
#include "binnacle/nmea_io/nmea_source.hpp"
#include "binnacle/simulation/voyage.hpp"

namespace binnacle {
namespace {

struct OneCourse {
    MonitorReport report;
    CoefficientsDeg truth;
    double lambda = 1;
};

/// Two hours on one true course with a magnetometer; the monitor with the table = the ship's A, D, E and
/// λ and B, C stale by +1.5°/−1.5°.
OneCourse one_course(double course_deg, bool use_magnetometer, std::uint64_t seed) {
    voyage::Spec spec;
    PoissonShip& h = spec.ship.horizontal;  // examples/ship.json
    h.a = -0.055, h.b = 0.004, h.c = 0.010, h.d = 0.012, h.e = -0.095, h.f = -0.006, h.P = -200, h.Q = -100;
    spec.start = {54.6, 18.9};
    spec.start_unix_ms = 1780286400000;  // 2026-06-01T04:00:00Z
    spec.route.legs.push_back({course_deg, 12.0, 7200.0, voyage::TurnDirection::shortest});
    spec.motion.yaw_sd_deg = 0.5;
    spec.sensors.magnetometer.enabled = true;
    spec.sensors.magnetometer.noise_sd_nT = 30;
    spec.seed = seed;
    const GeomagneticModel wmm = GeomagneticModel::wmm2025();
    const voyage::Voyage v(spec, wmm);
    const voyage::Truth t0 = v.truth_at(3600);
    OneCourse run;
    run.truth = t0.coefficients;
    run.lambda = t0.lambda;
    CompassTable table{from_degrees({run.truth.A, run.truth.B + 1.5, run.truth.C - 1.5, run.truth.D, run.truth.E}),
                       t0.lambda};
    MonitorOptions o;
    o.model = wmm;
    o.use_magnetometer = use_magnetometer;
    o.hk_ratio_sd = 0.005;
    DeviationMonitor monitor(table, o);
    nmea::LogClock clock;
    v.run([&](std::string_view line) {
        std::string_view l = line;
        while (!l.empty() && (l.back() == '\n' || l.back() == '\r')) l.remove_suffix(1);
        const nmea::TimestampedLine tl = nmea::split_timestamp(l);
        const nmea::ParseResult r = nmea::parse_sentence(tl.sentence);
        ASSERT_TRUE(r.ok()) << l;
        if (const auto t = clock.time_of(tl, std::nullopt)) monitor.feed(*t, r.sentence());
    });
    monitor.flush();
    run.report = monitor.report();
    return run;
}

TEST(MonitorDirectiveForce, OneCourseFixesBothBAndCWithTheMagnetometer) {
    for (double course : {45.0, 160.0, 290.0}) {
        const OneCourse r = one_course(course, true, 3);
        const MonitorEstimate& e = r.report.single_course;
        EXPECT_GT(r.report.counts.hk_observations, 50u) << course;
        EXPECT_TRUE(e.determined) << course;
        // The truth moves a little along the track (H and Z change); 3 SE and the track's change.
        EXPECT_NEAR(e.coefficients.B, r.truth.B, 3 * e.std_errors.B + 0.1) << course;
        EXPECT_NEAR(e.coefficients.C, r.truth.C, 3 * e.std_errors.C + 0.1) << course;
        EXPECT_LT(e.std_errors.B, 0.3) << course;
        EXPECT_LT(e.std_errors.C, 0.3) << course;
        ASSERT_TRUE(r.report.last_observation && r.report.last_observation->hk_ratio) << course;
        EXPECT_NEAR(*r.report.last_observation->hk_ratio, r.lambda, 0.1) << "H_k/H is near λ on a small-coefficient ship";
    }
}

TEST(MonitorDirectiveForce, WithoutItOneCourseLeavesOneDirectionUndetermined) {
    const OneCourse r = one_course(45.0, false, 3);
    const MonitorEstimate& e = r.report.single_course;
    EXPECT_EQ(r.report.counts.hk_observations, 0u);
    EXPECT_FALSE(e.determined);
    // On the compass course KK steered the observed combination is B sin KK + C cos KK (eq. (3)): that is
    // found; the orthogonal one, B cos KK − C sin KK, stays near the table's (about 3° off on 045 true).
    ASSERT_TRUE(r.report.last_observation);
    const double kk = deg_to_rad(r.report.last_observation->compass_course_deg);
    EXPECT_NEAR(e.coefficients.B * std::sin(kk) + e.coefficients.C * std::cos(kk),
                r.truth.B * std::sin(kk) + r.truth.C * std::cos(kk), 0.15);
    auto orthogonal = [kk](double B, double C) { return B * std::cos(kk) - C * std::sin(kk); };
    EXPECT_GT(std::fabs(orthogonal(e.coefficients.B, e.coefficients.C) - orthogonal(r.truth.B, r.truth.C)), 1.5);
}

TEST(MonitorDirectiveForce, BadMagnetometerOptionsAreRefused) {
    const CompassTable table{from_degrees({0, 1, -1, 1, 0}), 0.9};
    MonitorOptions o;
    o.variation_source = VariationSource::fixed;
    o.hk_ratio_sd = 0;
    EXPECT_THROW(DeviationMonitor(table, o), InputError);
    o.hk_ratio_sd = 0.01;
    o.magnetometer_unit_nT = NAN;
    EXPECT_THROW(DeviationMonitor(table, o), InputError);
    o.magnetometer_unit_nT = 100;
    o.min_magnetometer_samples = 0;
    EXPECT_THROW(DeviationMonitor(table, o), InputError);
}

}  // namespace
}  // namespace binnacle
