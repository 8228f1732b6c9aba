// Monte Carlo check of the analysis' standard errors: 2000 noisy swings of one simulated ship.
//
// With σ estimated from n − 5 = 7 degrees of freedom, (Â − A)/se(A) follows Student's t with 7 degrees of
// freedom, not the normal law: |t₇| ≤ 1 has probability 0.6494 and |t₇| ≤ 2 only 0.9144 (the normal 68.3 %
// and 95.4 % hold when the true σ is used). Both are checked: the covariance (WᵀW)⁻¹ through the known-σ
// coverage, and the analysis' own standard errors through the t₇ coverage.
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "binnacle/core/analysis.hpp"
#include "binnacle/core/angle.hpp"
#include "binnacle/ship/simulator.hpp"

namespace {

using binnacle::rad_to_deg;

/// P(|T| ≤ t) for Student's t with 7 degrees of freedom, in closed form (odd ν):
/// (2/π)[θ + sin θ (cos θ + (2/3)cos³θ + (8/15)cos⁵θ)], θ = atan(t/√7).
double student7_central(double t) {
    const double th = std::atan(t / std::sqrt(7.0)), c = std::cos(th);
    return 2.0 / std::acos(-1.0) *
           (th + std::sin(th) * (c + 2.0 / 3.0 * c * c * c + 8.0 / 15.0 * c * c * c * c * c));
}

TEST(AnalysisMonteCarlo, StudentSevenReference) {
    // Table values of Student's t, ν = 7: two-sided 0.10 at 1.895, 0.05 at 2.365, 0.01 at 3.499.
    EXPECT_NEAR(student7_central(1.894579), 0.90, 1e-6);
    EXPECT_NEAR(student7_central(2.364624), 0.95, 1e-6);
    EXPECT_NEAR(student7_central(3.499483), 0.99, 1e-6);
}

TEST(AnalysisMonteCarlo, StandardErrorsCoverTheTruthAtTheStatedRate) {
    const binnacle::PoissonShip ship{0.05, -0.01, 0.02, 0.03, -0.04, 0.01, 1500, -900};
    const binnacle::EarthField field;
    const auto truth = binnacle::as_array(ship.coefficients(field));
    const double sigma = 0.3;  // degrees
    constexpr int trials = 2000;

    // Steady the ship once on the 12 compass courses; each trial then re-swings it on the magnetic courses
    // found (the same compass courses to rounding) with fresh noise: cheap enough for the sanitizer build.
    std::vector<double> compass;
    for (int k = 0; k < 360; k += 30) compass.push_back(k);
    const auto exact = binnacle::simulate_swing(ship, field, compass, {});
    std::vector<double> magnetic;
    for (const auto& o : exact) magnetic.push_back(o.compass_course_deg + o.deviation_deg);

    std::array<int, 5> cover1{}, cover2{}, known1{}, known2{};
    std::array<double, 5> sum{}, sum2{};
    double sum_s2 = 0;
    for (int t = 0; t < trials; ++t) {
        const binnacle::SimulationNoise noise{sigma, 0.0, 1000u + static_cast<std::uint64_t>(t)};
        const auto swing =
            binnacle::simulate_swing(ship, field, magnetic, noise, binnacle::SwingCourses::magnetic, false);
        ASSERT_EQ(swing.size(), 12u);
        if (t == 0) {
            for (std::size_t i = 0; i < 12; ++i)
                ASSERT_NEAR(binnacle::wrap_180(swing[i].compass_course_deg - compass[i]), 0.0, 1e-9);
        }
        const auto an = binnacle::analyze_swing(swing);
        ASSERT_TRUE(an.std_errors.has_value());
        ASSERT_TRUE(an.sigma_deg.has_value());
        const auto est = binnacle::as_array(an.coefficients), se = binnacle::as_array(*an.std_errors);
        const double s = *an.sigma_deg;
        sum_s2 += s * s;
        for (std::size_t k = 0; k < 5; ++k) {
            const double err = std::fabs(est[k] - truth[k]);
            const double se_known = se[k] * sigma / s;  // the same covariance with the true σ
            cover1[k] += err <= se[k];
            cover2[k] += err <= 2 * se[k];
            known1[k] += err <= se_known;
            known2[k] += err <= 2 * se_known;
            sum[k] += est[k];
            sum2[k] += est[k] * est[k];
        }
    }
    const double n = trials;
    const double p1 = student7_central(1.0), p2 = student7_central(2.0);
    EXPECT_NEAR(p1, 0.6494, 1e-4);
    EXPECT_NEAR(p2, 0.9144, 1e-4);
    const char* names = "ABCDE";
    for (std::size_t k = 0; k < 5; ++k) {
        SCOPED_TRACE(std::string("coefficient ") + names[k]);
        // Binomial SD of a fraction over 2000 trials: ≈ 1.1 % at 65 %, 0.6 % at 91 %, 0.5 % at 95 %.
        EXPECT_NEAR(known1[k] / n, 0.6827, 0.04);  // 64–72 %
        EXPECT_NEAR(known2[k] / n, 0.9545, 0.02);  // 93–97 %
        EXPECT_NEAR(cover1[k] / n, p1, 0.04);
        EXPECT_NEAR(cover2[k] / n, p2, 0.025);
        // Unbiased: the mean estimate within 3 standard errors of the mean.
        const double mean = sum[k] / n, sd = std::sqrt(sum2[k] / n - mean * mean);
        EXPECT_NEAR(mean, truth[k], 3 * sd / std::sqrt(n)) << "sd " << rad_to_deg(sd) << "°";
        // The scatter is what 0.3° on 12 courses should give: of order σ/√6 for B..E.
        EXPECT_GT(rad_to_deg(sd), 0.05);
        EXPECT_LT(rad_to_deg(sd), 0.2);
    }
    // σ² = Σr²/(n − 5) is unbiased: its mean within 5 % (its relative SD over 2000 trials is 1.2 %).
    EXPECT_NEAR(sum_s2 / n, sigma * sigma, 0.05 * sigma * sigma);
}

}  // namespace
