// The monitor's estimates against the Poisson ship: B and C with A, D, E from the table (single-course
// mode), all five with coverage, and a Monte Carlo of the stated standard errors.
#include <gtest/gtest.h>

#include <cmath>

#include "test_scale.hpp"
#include "binnacle/monitor/monitor.hpp"
#include "voyage.hpp"

namespace binnacle {
// This file's helpers in a namespace of its own: the unity build compiles it with the suite's others.
namespace estimation {

using testing::Voyage;
using testing::VoyageSetup;

const EarthField field{17500, 46000};
constexpr double lambda = 0.92;

struct VoyageRun {
    MonitorReport report;
    CoefficientsDeg truth;
};

/// The ship's true coefficients from the simulator's own definitions (PoissonShip::coefficients).
CoefficientsDeg simulator_truth(const VoyageSetup& s) { return to_degrees(s.ship.coefficients(s.field)); }

VoyageRun sail(const Coefficients& ship_coefficients, const CompassTable& table, const std::vector<double>& courses,
         double leg_s, std::uint64_t seed) {
    VoyageSetup s;
    s.ship = testing::ship_with(ship_coefficients, lambda, field);
    s.field = field;
    s.variation_deg = -3.5;
    s.seed = seed;
    Voyage v(s);
    MonitorOptions o;
    o.variation_source = VariationSource::fixed;
    o.fixed_variation_deg = -3.5;
    DeviationMonitor m(table, o);
    v.sail(testing::legs_on(courses, leg_s), [&](double t, const nmea::Sentence& x) { m.feed(t, x); });
    m.flush();
    return {m.report(), simulator_truth(s)};
}

TEST(MonitorEstimation, SingleCourseModeRecoversBAndCWithinItsStandardError) {
    // The ship's B and C drifted from the table's; A, D, E, λ are the table's (true).
    const Coefficients ship = from_degrees({0.3, 3.0, -2.0, 1.2, 0.4});
    CompassTable table{ship, lambda};
    table.coefficients.B = deg_to_rad(1.0);
    table.coefficients.C = deg_to_rad(-1.0);
    const VoyageRun r = sail(ship, table, {45, 160, 280}, 7200, 11);
    EXPECT_EQ(r.report.mode, EstimateMode::single_course);
    EXPECT_TRUE(r.report.single_course.determined);
    EXPECT_FALSE(r.report.full.determined);
    const auto& e = r.report.single_course;
    EXPECT_GT(e.std_errors.B, 0.0);
    EXPECT_LT(e.std_errors.B, 0.1);
    EXPECT_LT(e.std_errors.C, 0.1);
    EXPECT_NEAR(e.coefficients.B, r.truth.B, 3 * e.std_errors.B);
    EXPECT_NEAR(e.coefficients.C, r.truth.C, 3 * e.std_errors.C);
    // A, D, E stay the table's.
    EXPECT_DOUBLE_EQ(e.coefficients.A, rad_to_deg(table.coefficients.A));
    EXPECT_DOUBLE_EQ(e.coefficients.D, rad_to_deg(table.coefficients.D));
    // σ̂ is the window-to-window scatter of the simulated sensor (AR(1) 0.5°, τ 10 s → ≈ 0.5·√(2τ/60) ≈ 0.29°).
    EXPECT_GT(e.sigma_deg, 0.15);
    EXPECT_LT(e.sigma_deg, 0.45);
    // The drift shows: up to √(2² + 1²)° on the circle.
    EXPECT_GT(r.report.max_drift_deg, 1.9);
}

TEST(MonitorEstimation, OneCourseAloneLeavesBAndCInseparable) {
    const Coefficients ship = from_degrees({0.3, 3.0, -2.0, 1.2, 0.4});
    CompassTable table{ship, lambda};
    table.coefficients.B = deg_to_rad(1.0);
    const VoyageRun r = sail(ship, table, {90}, 7200, 12);
    EXPECT_FALSE(r.report.single_course.determined);
    // On 090° the deviation fixes B sin KK + C cos KK ≈ B: B is found, C stays near the table's with a large SE.
    EXPECT_NEAR(r.report.single_course.coefficients.B, r.truth.B, 0.15);
    EXPECT_GT(r.report.single_course.std_errors.C, 1.0);
}

TEST(MonitorEstimation, FullModeRecoversAllFiveWithCoverage) {
    const Coefficients ship = from_degrees({0.6, 2.5, -1.5, 2.0, -0.8});
    CompassTable table{from_degrees({0.3, 1.0, -1.0, 1.2, 0.4}), lambda};  // an old table
    const VoyageRun r = sail(ship, table, {0, 45, 90, 135, 180, 225, 270, 315}, 3600, 13);
    ASSERT_EQ(r.report.mode, EstimateMode::full);
    EXPECT_GE(r.report.occupied_bins, 8);
    EXPECT_LT(r.report.largest_gap_deg, 180.0);
    const auto est = as_array(r.report.full.coefficients), se = as_array(r.report.full.std_errors),
               tru = as_array(r.truth);
    for (std::size_t i = 0; i < 5; ++i) {
        EXPECT_GT(se[i], 0.0);
        EXPECT_LT(se[i], 0.1);
        EXPECT_NEAR(est[i], tru[i], 3 * se[i]) << "coefficient " << i;
    }
    // The per-bin curve from data sits on the simulator's curve within its SE.
    for (const auto& b : r.report.bins) {
        if (b.count < 30) continue;  // a bin holding a course's stragglers is biased by which noise put them there
        ASSERT_TRUE(b.std_error_deg);
        EXPECT_NEAR(b.deviation_deg, b.estimate_deg, 4 * *b.std_error_deg + 0.1);
    }
}

TEST(MonitorEstimation, FiveBinsInAHalfCircleAreNotCoverage) {
    const Coefficients ship = from_degrees({0.3, 2.0, -1.0, 1.2, 0.4});
    const VoyageRun r = sail(ship, {ship, lambda}, {10, 40, 70, 100, 130, 160}, 1800, 14);
    EXPECT_GE(r.report.occupied_bins, 5);
    EXPECT_GE(r.report.largest_gap_deg, 180.0);
    EXPECT_EQ(r.report.mode, EstimateMode::single_course);
}

TEST(MonitorEstimation, MonteCarloStandardErrorsCoverTheTruth) {
    // 100 voyages with independent noise: how often each estimate lies within 2 SE of the simulator's truth.
    const Coefficients ship = from_degrees({0.5, 2.5, -1.8, 1.5, 0.6});
    CompassTable table{ship, lambda};
    table.coefficients.B = deg_to_rad(1.0);
    table.coefficients.C = deg_to_rad(-0.5);
    int within = 0, total = 0, within_full = 0, total_full = 0, within1 = 0, within1_full = 0;
    for (std::uint64_t seed = 100; seed < 100 + static_cast<std::uint64_t>(testing_scale::trials(100, 25)); ++seed) {
        const VoyageRun r = sail(ship, table, {20, 80, 140, 200, 260, 320}, 1800, seed);
        const auto& bc = r.report.single_course;
        for (const auto& [est, se, tru] : {std::tuple{bc.coefficients.B, bc.std_errors.B, r.truth.B},
                                          std::tuple{bc.coefficients.C, bc.std_errors.C, r.truth.C}}) {
            within += std::abs(est - tru) <= 2 * se;
            within1 += std::abs(est - tru) <= se;
            ++total;
        }
        ASSERT_TRUE(r.report.full.determined);
        const auto est = as_array(r.report.full.coefficients), se = as_array(r.report.full.std_errors),
                   tru = as_array(r.truth);
        for (std::size_t i = 0; i < 5; ++i) {
            within_full += std::abs(est[i] - tru[i]) <= 2 * se[i];
            within1_full += std::abs(est[i] - tru[i]) <= se[i];
            ++total_full;
        }
    }
    const double rate = static_cast<double>(within) / total, rate_full = static_cast<double>(within_full) / total_full;
    const double rate1 = static_cast<double>(within1) / total, rate1_full = static_cast<double>(within1_full) / total_full;
    RecordProperty("single_course_within_2se", std::to_string(rate));
    RecordProperty("full_within_2se", std::to_string(rate_full));
    std::printf("within 2 SE: single-course B, C %.3f (%d), full A-E %.3f (%d); within 1 SE: %.3f, %.3f\n", rate, total,
                rate_full, total_full, rate1, rate1_full);
    // Too small standard errors: 95.4 % expected within 2 SE; binomial SD ≈ 1.5 % for 200, ≈ 0.9 % for 500
    // (correlated within a run). A sanitizer build's 25 voyages (50 and 125 samples) bound the rates more
    // loosely.
    EXPECT_GE(rate, testing_scale::reduced ? 0.84 : 0.90);
    EXPECT_GE(rate_full, testing_scale::reduced ? 0.86 : 0.91);
    // Too large standard errors. The 2-SE rate can be bounded above only with many samples: at 200 and 500,
    // 99 % (SEs 1.5 times too large give 99.5 %); at the sanitizer build's 50 and 125, 3 binomial SD above
    // 95.4 % is past 100 %, so there is no upper bound on it there.
    if (!testing_scale::reduced) {
        EXPECT_LE(rate, 0.99);
        EXPECT_LE(rate_full, 0.99);
    }
    // The 1-SE rate (68.3 % expected) bounds them at either count: 3 binomial SD above 68.3 % at the
    // sample's n. B, C: 0.782 for 200, 0.881 for 50; A-E: 0.745 for 500, 0.808 for 125; both together:
    // 0.736 for 700, 0.788 for 175. Measured with these seeds: B, C 0.645 (200) and 0.680 (50); A-E 0.612
    // (500) and 0.616 (125). SEs 1.3 times too large break the bounds of the full count (B, C 0.785, A-E
    // 0.760), 1.5 times too large those of the sanitizer build (together 0.834).
    const auto upper_1se = [](int n) { return 0.6827 + 3 * std::sqrt(0.6827 * 0.3173 / n); };
    EXPECT_LE(rate1, upper_1se(total)) << "single-course B, C within 1 SE: the standard errors are too large";
    EXPECT_LE(rate1_full, upper_1se(total_full)) << "full A-E within 1 SE: the standard errors are too large";
    EXPECT_LE(static_cast<double>(within1 + within1_full) / (total + total_full), upper_1se(total + total_full))
        << "all within 1 SE: the standard errors are too large";
}

TEST(MonitorEstimation, ExternalObservationsFeedTheSameEstimator) {
    // Observations made from the simulator's exact deviation (no noise) on 8 courses: full mode, exact.
    const Coefficients ship_c = from_degrees({0.3, 2.0, -1.0, 1.2, 0.4});
    const PoissonShip ship = testing::ship_with(ship_c, lambda, field);
    MonitorOptions o;
    o.variation_source = VariationSource::fixed;
    DeviationMonitor m({from_degrees({0, 0, 0, 0, 0}), lambda}, o);
    double t = 1.78e9;
    for (int rep = 0; rep < 3; ++rep)
        for (int k = 0; k < 8; ++k) {
            const SimulatedHeading h = on_compass_course(ship, field, deg_to_rad(45.0 * k + 5.0 * rep));
            MonitorObservation ob;
            ob.time_s = t += 60;
            ob.compass_course_deg = rad_to_deg(h.compass_course_rad);
            ob.deviation_deg = rad_to_deg(h.deviation_rad);
            m.add_observation(ob);
        }
    const MonitorReport r = m.report();
    ASSERT_EQ(r.mode, EstimateMode::full);
    const auto est = as_array(r.full.coefficients), tru = as_array(to_degrees(ship.coefficients(field)));
    // Exact data: only the weak prior toward the (zero) table pulls, by about 0.01/24 of the difference.
    for (std::size_t i = 0; i < 5; ++i) EXPECT_NEAR(est[i], tru[i], 5e-3) << i;
}

}  // namespace estimation
}  // namespace binnacle
