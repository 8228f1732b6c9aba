// analysis.hpp: swing analysis refereed by the simulator (exact recovery from noise-free swings), by
// hand-built trig polynomials (the classical formulas), and by constructed degenerate and outlying sets.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "random_ship.hpp"

#include "binnacle/core/analysis.hpp"
#include "binnacle/core/angle.hpp"
#include "binnacle/core/coefficients.hpp"
#include "binnacle/core/error.hpp"
#include "binnacle/ship/simulator.hpp"
#include "reference_formulas.hpp"

namespace {

using binnacle::testing::every;

using binnacle::analyze_swing;
using binnacle::Coefficients;
using binnacle::CoefficientsDeg;
using binnacle::deg_to_rad;
using binnacle::EarthField;
using binnacle::InputError;
using binnacle::Observation;
using binnacle::PoissonShip;
using binnacle::rad_to_deg;

using binnacle::testing::random_scenario;
using binnacle::testing::Scenario;


const std::vector<double> eight = every(45);
const std::vector<double> irregular7{10, 55, 133, 170, 222, 281, 333};

double max_abs_diff(const Coefficients& a, const Coefficients& b) {
    const auto x = binnacle::as_array(a), y = binnacle::as_array(b);
    double m = 0;
    for (std::size_t i = 0; i < 5; ++i) m = std::max(m, std::fabs(x[i] - y[i]));
    return m;
}

Observation obs(double kk, double dev) {
    Observation o;
    o.compass_course_deg = kk;
    o.deviation_deg = dev;
    return o;
}

/// The approximate model typed out (independent of the library): A + B sin KK + C cos KK + D sin 2KK + E cos 2KK.
double trig_polynomial(const CoefficientsDeg& c, double kk_deg) {
    const double k = kk_deg * std::acos(-1.0) / 180.0;
    return c.A + c.B * std::sin(k) + c.C * std::cos(k) + c.D * std::sin(2 * k) + c.E * std::cos(2 * k);
}

bool any_warning_contains(const binnacle::SwingAnalysis& an, const std::string& text) {
    return std::any_of(an.warnings.begin(), an.warnings.end(),
                       [&](const std::string& w) { return w.find(text) != std::string::npos; });
}

// ---------------------------------------------------------------------------------------------------------
// Exact recovery from noise-free simulated swings
// ---------------------------------------------------------------------------------------------------------

TEST(Analysis, NoiseFreeSwingsRecoverTheShipExactly) {
    std::mt19937_64 rng(0x5eed0401);
    const std::vector<std::vector<double>> sets{eight, every(30), every(15), irregular7};
    double worst_coeff = 0, worst_lambda = 0, worst_rms = 0;
    for (int i = 0; i < 200; ++i) {
        const Scenario s = random_scenario(rng);
        const Coefficients truth = s.ship.coefficients(s.field);
        for (const auto& courses : sets) {
            const auto swing = binnacle::simulate_swing(s.ship, s.field, courses, {});
            const auto an = analyze_swing(swing);
            EXPECT_EQ(an.observations, static_cast<int>(courses.size()));
            EXPECT_EQ(an.distinct_headings, static_cast<int>(courses.size()));
            worst_coeff = std::max(worst_coeff, max_abs_diff(an.coefficients, truth));
            ASSERT_TRUE(an.lambda.has_value());
            worst_lambda = std::max(worst_lambda, std::fabs(an.lambda->lambda - s.ship.lambda()));
            EXPECT_EQ(an.lambda->count, static_cast<int>(courses.size()));
            EXPECT_LT(an.lambda->hk_rms, 1e-12);
            worst_rms = std::max(worst_rms, an.residual_rms_deg);
            ASSERT_TRUE(an.std_errors.has_value());  // n > 5
            EXPECT_LT(max_abs_diff(*an.std_errors, {}), 1e-9);
            for (const auto& r : an.residuals) EXPECT_FALSE(r.flagged);
            // The seed's constants from the recovered coefficients.
            EXPECT_NEAR(an.seed.M, truth.A - truth.E, 1e-9);
            EXPECT_NEAR(an.seed.N, 1 + truth.D, 1e-9);
            EXPECT_NEAR(an.seed.U, truth.A + truth.E, 1e-9);
            EXPECT_NEAR(an.seed.V, 1 - truth.D, 1e-9);
        }
    }
    EXPECT_LE(worst_coeff, 1e-9);
    EXPECT_LE(worst_lambda, 1e-9);
    EXPECT_LE(worst_rms, 1e-9);
}

TEST(Analysis, NoiseFreeSwingOnMagneticCoursesAlsoRecoversTheShip) {
    // Steadied on magnetic courses, the compass courses are irregular: the fit does not care.
    std::mt19937_64 rng(0x5eed0402);
    for (int i = 0; i < 50; ++i) {
        const Scenario s = random_scenario(rng);
        const auto an = analyze_swing(
            binnacle::simulate_swing(s.ship, s.field, every(30), {}, binnacle::SwingCourses::magnetic));
        EXPECT_LE(max_abs_diff(an.coefficients, s.ship.coefficients(s.field)), 1e-9);
        EXPECT_NEAR(an.lambda->lambda, s.ship.lambda(), 1e-9);
    }
}

TEST(Analysis, ResidualsAndLeverages) {
    const PoissonShip ship{0.04, -0.01, 0.02, 0.02, -0.03, 0.01, 1500, -900};
    const EarthField field;
    auto swing = binnacle::simulate_swing(ship, field, every(30), {0.25, 0.0, 17});
    for (std::size_t i = 0; i < swing.size(); ++i) swing[i].line = static_cast<long>(i) + 2;
    const auto an = analyze_swing(swing);
    ASSERT_EQ(an.residuals.size(), swing.size());
    double ss = 0, leverage = 0;
    for (std::size_t i = 0; i < swing.size(); ++i) {
        const auto& r = an.residuals[i];
        EXPECT_EQ(r.line, swing[i].line);
        EXPECT_EQ(r.compass_course_deg, swing[i].compass_course_deg);
        EXPECT_EQ(r.observed_deg, swing[i].deviation_deg);
        EXPECT_NEAR(r.residual_deg, r.observed_deg - r.fitted_deg, 1e-12);
        EXPECT_GE(r.leverage, 0.0);
        EXPECT_LE(r.leverage, 1.0);
        EXPECT_NEAR(r.leverage, 5.0 / 12.0, 0.06);  // 12 equally spaced courses, nearly a Fourier design
        ASSERT_TRUE(r.studentized.has_value());
        ss += r.residual_deg * r.residual_deg;
        leverage += r.leverage;
    }
    EXPECT_NEAR(leverage, 5.0, 1e-9);  // the trace of the hat matrix is the number of parameters
    EXPECT_NEAR(an.residual_rms_deg, std::sqrt(ss / 12.0), 1e-12);
    ASSERT_TRUE(an.sigma_deg.has_value());
    EXPECT_NEAR(*an.sigma_deg, std::sqrt(ss / 7.0), 1e-12);
    EXPECT_GT(*an.sigma_deg, 0.05);
    EXPECT_LT(*an.sigma_deg, 0.6);
    // The fitted curve is the model curve of the fitted coefficients on each compass course... and the fit
    // is close to the truth: every fitted δ within 0.5° of the noise-free one.
    const auto exact = binnacle::simulate_swing(ship, field, every(30), {});
    for (std::size_t i = 0; i < swing.size(); ++i)
        EXPECT_NEAR(an.residuals[i].fitted_deg, exact[i].deviation_deg, 0.5);
}

// ---------------------------------------------------------------------------------------------------------
// λ
// ---------------------------------------------------------------------------------------------------------

TEST(AnalysisLambda, SeedMeanIsThePlainMeanOfTheRatios) {
    const PoissonShip ship{0.06, 0.01, 0.02, 0.03, -0.02, -0.01, 2000, 1000};
    const EarthField field;
    const auto swing = binnacle::simulate_swing(ship, field, eight, {0.1, 0.005, 3});
    const auto an = analyze_swing(swing);
    ASSERT_TRUE(an.lambda.has_value());
    double sum = 0;
    for (const auto& o : swing) sum += o.hk_ratio;
    EXPECT_NEAR(an.lambda->lambda_mean, sum / 8.0, 1e-15);
    EXPECT_TRUE(an.lambda->mean_is_eight_course);
    EXPECT_EQ(an.lambda->count, 8);
    ASSERT_TRUE(an.lambda->std_error.has_value());
    // 0.5 % noise on 8 ratios: λ within 4 of its standard errors, and that standard error near 0.005/√8.
    EXPECT_NEAR(an.lambda->lambda, ship.lambda(), 4 * *an.lambda->std_error);
    EXPECT_GT(*an.lambda->std_error, 0.0005);
    EXPECT_LT(*an.lambda->std_error, 0.005);
    EXPECT_FALSE(any_warning_contains(an, "course bias"));
}

TEST(AnalysisLambda, SeedMeanCarriesASecondOrderMethodicalError) {
    // On the 8 compass courses the mean of eq. (4) is λ[1 + A²/2 − (B² + C²)/4 − 3(D² + E²)/4 + O(c³)]
    // (expand cos δ, A sin δ, D cos(2KK+δ), E sin(2KK+δ) with δ ≈ A + B sin KK + …, average over 8 courses).
    // The exact least-squares λ has no such error.
    std::mt19937_64 rng(0x5eed0403);
    std::uniform_real_distribution<double> u(-1.0, 1.0), ul(0.9, 1.1);
    const EarthField field;
    const double three = deg_to_rad(3.0);
    double worst_rel = 0;
    for (int i = 0; i < 100; ++i) {
        const Coefficients c{three * u(rng), three * u(rng), three * u(rng), three * u(rng), three * u(rng)};
        const double lambda = ul(rng);
        const auto an = analyze_swing(
            binnacle::simulate_swing(PoissonShip::from_coefficients(c, lambda, field), field, eight, {}));
        const double got = an.lambda->lambda_mean / lambda - 1.0;
        const double predicted = c.A * c.A / 2 - (c.B * c.B + c.C * c.C) / 4 - 0.75 * (c.D * c.D + c.E * c.E);
        const double S = std::fabs(c.A) + std::fabs(c.B) + std::fabs(c.C) + std::fabs(c.D) + std::fabs(c.E);
        EXPECT_NEAR(got, predicted, 0.2 * S * S * S + 1e-15) << i;
        EXPECT_NEAR(an.lambda->lambda, lambda, 1e-12);
        worst_rel = std::max(worst_rel, std::fabs(got));
    }
    // With every coefficient up to 3° the bound is 2·(3°)² ≈ 5.5e-3 (all of B..E at 3° give −4.0e-3): the
    // seed's "not worse than 0.12 %" for residual deviation ≤ 3° is only an order of magnitude.
    EXPECT_LT(worst_rel, 2 * three * three + 1e-4);
    const auto all3 = analyze_swing(binnacle::simulate_swing(
        PoissonShip::from_coefficients({three, three, three, three, three}, 1.0, field), field, eight, {}));
    EXPECT_NEAR(all3.lambda->lambda_mean - 1.0, three * three * (0.5 - 0.5 - 1.5), 2e-4);  // −4.1e-3
}

TEST(AnalysisLambda, SeedMeanWithinATenthOfAPercentForATypicalAdjustedShip) {
    // The seed's §2: A and E 0.2–0.6°, D ≤ 0.25° after adjustment; residual B and C ≤ 2°.
    // Then |λ_mean/λ − 1| ≤ ½(0.6°)² + ½(2°)² + ¾((0.25°)² + (0.6°)²) = 7.6e-4 to second order.
    std::mt19937_64 rng(0x5eed0404);
    std::uniform_real_distribution<double> u(-1.0, 1.0), ul(0.85, 1.15);
    const EarthField field;
    for (int i = 0; i < 100; ++i) {
        const Coefficients c{deg_to_rad(0.6 * u(rng)), deg_to_rad(2 * u(rng)), deg_to_rad(2 * u(rng)),
                             deg_to_rad(0.25 * u(rng)), deg_to_rad(0.6 * u(rng))};
        const double lambda = ul(rng);
        const auto an = analyze_swing(
            binnacle::simulate_swing(PoissonShip::from_coefficients(c, lambda, field), field, eight, {}));
        EXPECT_LE(std::fabs(an.lambda->lambda_mean - lambda), 1e-3 * lambda) << i;
    }
}

TEST(AnalysisLambda, SeedMeanIsNotTheExactLambdaInGeneral) {
    const EarthField field;
    const Coefficients c{0.0, deg_to_rad(10), deg_to_rad(-4), deg_to_rad(1), 0.0};
    const double lambda = 0.93;
    const auto ship = PoissonShip::from_coefficients(c, lambda, field);
    const auto an8 = analyze_swing(binnacle::simulate_swing(ship, field, eight, {}));
    EXPECT_NEAR(an8.lambda->lambda, lambda, 1e-12);
    EXPECT_GT(std::fabs(an8.lambda->lambda_mean - lambda), 1e-3 * lambda);
    // On courses other than the 8, the plain mean is biased at first order, and the analysis says so.
    const auto an = analyze_swing(binnacle::simulate_swing(ship, field, {0, 20, 40, 60, 80, 100, 180, 270}, {}));
    EXPECT_FALSE(an.lambda->mean_is_eight_course);
    EXPECT_TRUE(any_warning_contains(an, "course bias"));
    EXPECT_NEAR(an.lambda->lambda, lambda, 1e-12);
    EXPECT_GT(std::fabs(an.lambda->lambda_mean - lambda), 0.02);  // B = 10° on mostly northerly courses
}

TEST(AnalysisLambda, OnlyTheObservedRatiosCount) {
    const PoissonShip ship{0.06, 0.01, 0.02, 0.03, -0.02, -0.01, 2000, 1000};
    const EarthField field;
    auto swing = binnacle::simulate_swing(ship, field, every(30), {});
    for (std::size_t i = 0; i < swing.size(); i += 3) swing[i].has_hk_ratio = false;
    const auto an = analyze_swing(swing);
    ASSERT_TRUE(an.lambda.has_value());
    EXPECT_EQ(an.lambda->count, 8);
    EXPECT_NEAR(an.lambda->lambda, ship.lambda(), 1e-12);
    const auto none = analyze_swing(binnacle::simulate_swing(ship, field, every(30), {}, binnacle::SwingCourses::compass, false));
    EXPECT_FALSE(none.lambda.has_value());
}

// ---------------------------------------------------------------------------------------------------------
// The classical formulas, on swings of the approximate model (an independent trig polynomial)
// ---------------------------------------------------------------------------------------------------------

TEST(AnalysisClassical, EightCourseFormulasRecoverTheTrigPolynomial) {
    const std::vector<CoefficientsDeg> cases{{0.5, 3.0, -2.0, 1.2, -0.4}, {-1.0, 0.0, 4.5, -0.8, 0.9}, {0, 0, 0, 0, 0}};
    for (const auto& c : cases) {
        std::vector<Observation> swing;
        for (double k : eight) swing.push_back(obs(k, trig_polynomial(c, k)));
        const auto an = analyze_swing(swing);
        ASSERT_TRUE(an.classical.has_value());
        EXPECT_TRUE(an.classical->eight_course);
        EXPECT_NEAR(an.classical->coefficients.A, c.A, 1e-12);
        EXPECT_NEAR(an.classical->coefficients.B, c.B, 1e-12);
        EXPECT_NEAR(an.classical->coefficients.C, c.C, 1e-12);
        EXPECT_NEAR(an.classical->coefficients.D, c.D, 1e-12);
        EXPECT_NEAR(an.classical->coefficients.E, c.E, 1e-12);
        // The four cardinal courses are present too: A, B, C, E again, D undetermined (0).
        ASSERT_TRUE(an.classical_four.has_value());
        EXPECT_FALSE(an.classical_four->eight_course);
        EXPECT_NEAR(an.classical_four->coefficients.A, c.A, 1e-12);
        EXPECT_NEAR(an.classical_four->coefficients.B, c.B, 1e-12);
        EXPECT_NEAR(an.classical_four->coefficients.C, c.C, 1e-12);
        EXPECT_EQ(an.classical_four->coefficients.D, 0.0);
        EXPECT_NEAR(an.classical_four->coefficients.E, c.E, 1e-12);
    }
}

TEST(AnalysisClassical, RepeatedCoursesAreAveraged) {
    const CoefficientsDeg c{0.5, 3.0, -2.0, 1.2, -0.4};
    std::vector<Observation> swing;
    for (double k : eight) {
        swing.push_back(obs(k, trig_polynomial(c, k) + 0.3));
        swing.push_back(obs(k, trig_polynomial(c, k) - 0.3));
    }
    swing.push_back(obs(100, trig_polynomial(c, 100)));  // off the 8 courses: ignored by the formulas
    const auto an = analyze_swing(swing);
    ASSERT_TRUE(an.classical.has_value());
    EXPECT_NEAR(an.classical->coefficients.A, c.A, 1e-12);
    EXPECT_NEAR(an.classical->coefficients.B, c.B, 1e-12);
    EXPECT_NEAR(an.classical->coefficients.C, c.C, 1e-12);
    EXPECT_NEAR(an.classical->coefficients.D, c.D, 1e-12);
    EXPECT_NEAR(an.classical->coefficients.E, c.E, 1e-12);
}

TEST(AnalysisClassical, FourCourseVariant) {
    // Cardinal courses plus two others off the intercardinals (5 headings are needed for the exact fit).
    const CoefficientsDeg c{-0.7, 2.5, 1.5, 1.0, 0.6};
    std::vector<Observation> swing;
    for (double k : {0.0, 30.0, 90.0, 180.0, 200.0, 270.0}) swing.push_back(obs(k, trig_polynomial(c, k)));
    const auto an = analyze_swing(swing);
    EXPECT_FALSE(an.classical.has_value());
    ASSERT_TRUE(an.classical_four.has_value());
    EXPECT_FALSE(an.classical_four->eight_course);
    EXPECT_NEAR(an.classical_four->coefficients.A, c.A, 1e-12);
    EXPECT_NEAR(an.classical_four->coefficients.B, c.B, 1e-12);
    EXPECT_NEAR(an.classical_four->coefficients.C, c.C, 1e-12);
    EXPECT_EQ(an.classical_four->coefficients.D, 0.0);
    EXPECT_NEAR(an.classical_four->coefficients.E, c.E, 1e-12);
    // Without the west course there are no classical coefficients at all.
    swing.pop_back();
    swing.push_back(obs(300, trig_polynomial(c, 300)));
    const auto an2 = analyze_swing(swing);
    EXPECT_FALSE(an2.classical.has_value());
    EXPECT_FALSE(an2.classical_four.has_value());
}

TEST(AnalysisClassical, CoursesWithinTheToleranceCountAsCardinal) {
    const CoefficientsDeg c{0.5, 3.0, -2.0, 1.2, -0.4};
    std::vector<Observation> swing;
    for (double k : eight) swing.push_back(obs(k == 0 ? 359.8 : k + 0.2, trig_polynomial(c, k)));
    const auto an = analyze_swing(swing);
    ASSERT_TRUE(an.classical.has_value());
    EXPECT_NEAR(an.classical->coefficients.C, c.C, 1e-12);  // 359.8° is north
    binnacle::AnalysisOptions strict;
    strict.classical_tolerance_deg = 0.1;
    EXPECT_FALSE(analyze_swing(swing, strict).classical.has_value());
}

// ---------------------------------------------------------------------------------------------------------
// Degenerate sets and bad observations
// ---------------------------------------------------------------------------------------------------------

std::vector<Observation> simulated(const std::vector<double>& courses) {
    const PoissonShip ship{0.04, -0.01, 0.02, 0.02, -0.03, 0.01, 1500, -900};
    return binnacle::simulate_swing(ship, EarthField{}, courses, {});
}

TEST(AnalysisDegenerate, RefusesSetsThatCannotDetermineFiveCoefficients) {
    EXPECT_THROW((void)analyze_swing(simulated({0, 90, 180, 270})), InputError);
    EXPECT_THROW((void)analyze_swing(simulated({0, 90, 180, 270, 0, 90, 180, 270, 0, 90})), InputError);
    EXPECT_THROW((void)analyze_swing(simulated({0, 20, 40, 60, 80, 100, 120, 140, 160, 170})), InputError);
    EXPECT_THROW((void)analyze_swing(simulated({0, 45, 90, 135, 180})), InputError);  // a closed half circle
    EXPECT_THROW((void)analyze_swing(simulated({123})), InputError);
    EXPECT_THROW((void)analyze_swing(std::span<const Observation>{}), InputError);
    // Headings closer than 0.5° count as one: 0, 0.3, 90, 180, 270 are four.
    EXPECT_THROW((void)analyze_swing(simulated({0, 0.3, 90, 180, 270})), InputError);
    EXPECT_THROW((void)analyze_swing(simulated({359.8, 0.1, 90, 180, 270})), InputError);
    try {
        (void)analyze_swing(simulated({0, 90, 180, 270}));
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("4 distinct"), std::string::npos) << e.what();
    }
    try {
        (void)analyze_swing(simulated({0, 20, 40, 60, 80, 100, 120, 140, 160, 170}));
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("half circle"), std::string::npos) << e.what();
    }
}

TEST(AnalysisDegenerate, ExactlyFiveHeadingsInterpolate) {
    const PoissonShip ship{0.04, -0.01, 0.02, 0.02, -0.03, 0.01, 1500, -900};
    const auto an = analyze_swing(simulated({0, 72, 144, 216, 288}));
    EXPECT_LE(max_abs_diff(an.coefficients, ship.coefficients(EarthField{})), 1e-9);
    EXPECT_FALSE(an.std_errors.has_value());
    EXPECT_FALSE(an.sigma_deg.has_value());
    EXPECT_TRUE(any_warning_contains(an, "exactly 5"));
    EXPECT_TRUE(any_warning_contains(an, "only 5 distinct"));
    for (const auto& r : an.residuals) {
        EXPECT_FALSE(r.studentized.has_value());
        EXPECT_FALSE(r.flagged);
    }
}

TEST(AnalysisDegenerate, SixObservationsHaveStandardErrorsButNoStudentizedResiduals) {
    const auto an = analyze_swing(simulated({0, 60, 120, 180, 240, 300}));
    EXPECT_TRUE(an.std_errors.has_value());
    for (const auto& r : an.residuals) EXPECT_FALSE(r.studentized.has_value());
    EXPECT_TRUE(any_warning_contains(an, "only 6 distinct"));
    EXPECT_FALSE(any_warning_contains(an, "exactly 5"));
}

TEST(AnalysisDegenerate, RefusesBadObservations) {
    auto good = simulated(every(45));
    auto with = [&](auto change) {
        auto s = good;
        change(s[3]);
        return s;
    };
    EXPECT_NO_THROW((void)analyze_swing(good));
    EXPECT_THROW((void)analyze_swing(with([](Observation& o) { o.compass_course_deg = 360; })), InputError);
    EXPECT_THROW((void)analyze_swing(with([](Observation& o) { o.compass_course_deg = -1; })), InputError);
    EXPECT_THROW((void)analyze_swing(with([](Observation& o) { o.compass_course_deg = std::nan(""); })), InputError);
    EXPECT_THROW((void)analyze_swing(with([](Observation& o) { o.deviation_deg = 200; })), InputError);
    EXPECT_THROW((void)analyze_swing(with([](Observation& o) { o.deviation_deg = HUGE_VAL; })), InputError);
    EXPECT_THROW((void)analyze_swing(with([](Observation& o) { o.hk_ratio = 0; })), InputError);
    EXPECT_THROW((void)analyze_swing(with([](Observation& o) { o.hk_ratio = -1; })), InputError);
    EXPECT_NO_THROW((void)analyze_swing(with([](Observation& o) {
        o.hk_ratio = 0;
        o.has_hk_ratio = false;  // an absent ratio is not judged
    })));
    try {
        (void)analyze_swing(with([](Observation& o) {
            o.deviation_deg = 200;
            o.line = 9;
        }));
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(e.line(), 9);
        EXPECT_EQ(e.field(), "deviation");
    }
}

// ---------------------------------------------------------------------------------------------------------
// Outliers
// ---------------------------------------------------------------------------------------------------------

TEST(AnalysisOutliers, AThreeDegreeBlunderIsFlaggedAndNothingElse) {
    const PoissonShip ship{0.04, -0.01, 0.02, 0.02, -0.03, 0.01, 1500, -900};
    const EarthField field;
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
        SCOPED_TRACE(seed);
        auto swing = binnacle::simulate_swing(ship, field, every(30), {0.2, 0.0, seed});
        const std::size_t bad = static_cast<std::size_t>(seed) % 12;
        swing[bad].deviation_deg += 3.0;
        const auto an = analyze_swing(swing);
        for (std::size_t i = 0; i < swing.size(); ++i) {
            ASSERT_TRUE(an.residuals[i].studentized.has_value());
            EXPECT_EQ(an.residuals[i].flagged, i == bad) << i << " t=" << *an.residuals[i].studentized;
        }
        EXPECT_GT(*an.residuals[bad].studentized, 3.0);
        EXPECT_TRUE(any_warning_contains(an, "1 observation beyond"));
    }
}

/// P(|T| > t) for Student's t with 6 degrees of freedom, in closed form (even ν):
/// 1 − sin θ (1 + cos²θ/2 + 3cos⁴θ/8), θ = atan(t/√6).
double student6_tail(double t) {
    const double th = std::atan(t / std::sqrt(6.0)), c2 = std::cos(th) * std::cos(th);
    return 1.0 - std::sin(th) * (1.0 + c2 / 2.0 + 3.0 * c2 * c2 / 8.0);
}

TEST(AnalysisOutliers, CleanSwingsAreFlaggedAtTheStudentRate) {
    // With Gaussian noise the externally studentized residual of 12 observations and 5 coefficients follows
    // Student's t with 12 − 5 − 1 = 6 degrees of freedom: |t| > 3 on 2.40 % of clean observations (so a
    // clean 12-course swing shows a false flag about one time in four: flags are advice, not verdicts).
    EXPECT_NEAR(student6_tail(3.143), 0.02, 1e-4);  // table value: two-sided 0.02 at 3.143
    const PoissonShip ship{0.04, -0.01, 0.02, 0.02, -0.03, 0.01, 1500, -900};
    const EarthField field;
    std::vector<double> magnetic;  // the magnetic courses that show the 12 compass courses 000°, 030°, …
    for (const auto& o : binnacle::simulate_swing(ship, field, every(30), {}))
        magnetic.push_back(o.compass_course_deg + o.deviation_deg);
    constexpr int swings = 400;
    int flagged = 0, total = 0;
    for (int t = 0; t < swings; ++t) {
        const binnacle::SimulationNoise noise{0.2, 0.0, 5000u + static_cast<std::uint64_t>(t)};
        const auto an = analyze_swing(
            binnacle::simulate_swing(ship, field, magnetic, noise, binnacle::SwingCourses::magnetic, false));
        for (const auto& r : an.residuals) {
            ASSERT_TRUE(r.studentized.has_value());
            EXPECT_EQ(r.flagged, std::fabs(*r.studentized) > 3.0);
            flagged += r.flagged;
            ++total;
        }
    }
    // 4800 observations: expect 115 ± 11 flags.
    EXPECT_NEAR(static_cast<double>(flagged) / total, student6_tail(3.0), 0.008) << flagged << " of " << total;
}

TEST(AnalysisOutliers, FlagThresholdIsSettable) {
    const PoissonShip ship{0.04, -0.01, 0.02, 0.02, -0.03, 0.01, 1500, -900};
    auto swing = binnacle::simulate_swing(ship, EarthField{}, every(30), {0.2, 0.0, 8});
    swing[5].deviation_deg += 3.0;
    binnacle::AnalysisOptions lax;
    lax.flag_sigma = 1e6;
    const auto an = analyze_swing(swing, lax);
    for (const auto& r : an.residuals) EXPECT_FALSE(r.flagged);
}

TEST(AnalysisOutliers, NoiseFreeSwingFlagsNothing) {
    const auto an = analyze_swing(simulated(every(15)));
    for (const auto& r : an.residuals) EXPECT_FALSE(r.flagged);
    EXPECT_FALSE(any_warning_contains(an, "beyond"));
}

}  // namespace

// --- weighting by the stated standard errors (the m_deviation column) ------------------------------------

namespace {
std::vector<Observation> with_m(std::vector<Observation> obs, const std::vector<double>& m) {
    for (std::size_t i = 0; i < obs.size(); ++i) {
        obs[i].m_deviation_deg = m[i % m.size()];
        obs[i].has_m_deviation = true;
    }
    return obs;
}
}  // namespace

TEST(AnalysisWeighted, EqualStandardErrorsChangeNothing) {
    const PoissonShip ship{0.02, -0.01, 0.03, 0.015, -0.04, 0.01, 400, -300};
    const EarthField field{18000, 45000};
    const auto swing = binnacle::simulate_swing(ship, field, every(15), {0.4, 0.0, 5});
    const auto plain = analyze_swing(swing);
    const auto weighted = analyze_swing(with_m(swing, {0.7}));
    EXPECT_FALSE(plain.weighted_by_m_deviation);
    EXPECT_TRUE(weighted.weighted_by_m_deviation);
    EXPECT_NEAR(weighted.m_deviation_mean_deg, 0.7, 1e-12);
    for (int k = 0; k < 5; ++k) {
        EXPECT_NEAR(binnacle::as_array(weighted.coefficients)[k], binnacle::as_array(plain.coefficients)[k], 1e-12);
        EXPECT_NEAR(binnacle::as_array(*weighted.std_errors)[k], binnacle::as_array(*plain.std_errors)[k], 1e-12);
    }
    EXPECT_NEAR(*weighted.sigma_deg, *plain.sigma_deg, 1e-9);
}

TEST(AnalysisWeighted, NoiseFreeSwingIsRecoveredWhateverTheWeights) {
    std::mt19937_64 rng(77);
    for (int trial = 0; trial < 50; ++trial) {
        const Scenario s = random_scenario(rng);
        const auto swing = binnacle::simulate_swing(s.ship, s.field, every(20), {});
        const auto a = analyze_swing(with_m(swing, {0.2, 1.5, 0.6, 3.0}));
        const Coefficients truth = s.ship.coefficients(s.field);
        for (int k = 0; k < 5; ++k)
            EXPECT_NEAR(binnacle::as_array(a.coefficients)[k], binnacle::as_array(truth)[k], 1e-9) << trial;
    }
}

// Observations of very different quality: the weighted fit is better than the unweighted one, and its
// stated standard errors describe its actual scatter (Monte Carlo, 1500 swings).
TEST(AnalysisWeighted, WeightingHelpsAndItsStandardErrorsHold) {
    const PoissonShip ship{0.02, -0.01, 0.03, 0.015, -0.04, 0.01, 400, -300};
    const EarthField field{18000, 45000};
    const Coefficients truth = ship.coefficients(field);
    const auto clean = binnacle::simulate_swing(ship, field, every(15), {});
    const std::vector<double> m{0.15, 1.5};  // alternate: a good leading line, a poor COG
    std::mt19937_64 rng(2026);
    const int trials = 1500;
    double ss_w = 0, ss_u = 0, se_w2 = 0;
    int inside = 0;
    for (int t = 0; t < trials; ++t) {
        auto obs = with_m(clean, m);
        for (std::size_t i = 0; i < obs.size(); ++i)
            obs[i].deviation_deg += std::normal_distribution<double>(0.0, obs[i].m_deviation_deg)(rng);
        const auto w = analyze_swing(obs);
        auto plain_obs = obs;
        for (auto& o : plain_obs) o.has_m_deviation = false;
        const auto u = analyze_swing(plain_obs);
        const double ew = w.coefficients.B - truth.B, eu = u.coefficients.B - truth.B;
        ss_w += ew * ew;
        ss_u += eu * eu;
        se_w2 += w.std_errors->B * w.std_errors->B;
        inside += std::fabs(ew) < w.std_errors->B;
    }
    const double rms_w = std::sqrt(ss_w / trials), rms_u = std::sqrt(ss_u / trials);
    EXPECT_LT(rms_w, 0.5 * rms_u) << "weighted " << rad_to_deg(rms_w) << "°, unweighted " << rad_to_deg(rms_u) << "°";
    EXPECT_NEAR(std::sqrt(se_w2 / trials) / rms_w, 1.0, 0.08);
    // |error| < SE: Student t with 24 − 5 = 19 dof, P = 67 %; ±3 binomial σ over 1500 trials.
    EXPECT_NEAR(static_cast<double>(inside) / trials, 0.670, 0.037);
}

TEST(AnalysisWeighted, PartialStandardErrorsAreNotUsed) {
    const PoissonShip ship{0.02, -0.01, 0.03, 0.015, -0.04, 0.01, 400, -300};
    const EarthField field{18000, 45000};
    auto swing = binnacle::simulate_swing(ship, field, every(30), {0.3, 0.0, 9});
    swing[3].m_deviation_deg = 0.1;
    swing[3].has_m_deviation = true;
    const auto a = analyze_swing(swing);
    EXPECT_FALSE(a.weighted_by_m_deviation);
    EXPECT_TRUE(std::any_of(a.warnings.begin(), a.warnings.end(),
                            [](const std::string& w) { return w.find("only 1 of the 12") != std::string::npos; }));
}

TEST(AnalysisWeighted, TooOptimisticStandardErrorsAreReported) {
    const PoissonShip ship{0.02, -0.01, 0.03, 0.015, -0.04, 0.01, 400, -300};
    const EarthField field{18000, 45000};
    const auto swing = binnacle::simulate_swing(ship, field, every(15), {1.0, 0.0, 4});
    auto has_warning = [](const binnacle::SwingAnalysis& a) {
        return std::any_of(a.warnings.begin(), a.warnings.end(),
                           [](const std::string& w) { return w.find("too optimistic") != std::string::npos; });
    };
    EXPECT_TRUE(has_warning(analyze_swing(with_m(swing, {0.2}))));   // stated 0.2°, actual 1°
    EXPECT_FALSE(has_warning(analyze_swing(with_m(swing, {1.0}))));  // stated as it is
}

TEST(AnalysisWeighted, RefusesBadStandardErrors) {
    auto swing = binnacle::simulate_swing(PoissonShip{}, EarthField{}, every(45), {});
    for (double bad : {0.0, -1.0, std::nan(""), 31.0}) {
        auto obs = with_m(swing, {0.5});
        obs[2].m_deviation_deg = bad;
        EXPECT_THROW((void)analyze_swing(obs), InputError) << bad;
    }
}
