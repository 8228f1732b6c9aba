// equation3_delta1 and equation6_delta2 (single_course.hpp): Δ₁ and Δ₂ of the seed's eqs. (3), (6), which
// restore_b_c and the monitor's running B and C use. Refereed by the Poisson simulator: with the ship's
// exact A…E and λ, and δ and H_k/H as the physics shows them on a compass course, Δ₁ must be
// B sin KK + C cos KK (eq. (2)) and Δ₂ must be B cos KK − C sin KK (eq. (5)). Nothing here re-types (3), (6).
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "random_ship.hpp"

#include "binnacle/core/angle.hpp"
#include "binnacle/core/error.hpp"
#include "binnacle/ship/simulator.hpp"
#include "binnacle/single_course/single_course.hpp"

namespace {

using binnacle::deg_to_rad;
using binnacle::equation3_delta1;
using binnacle::equation6_delta2;

TEST(SingleCourseDeltas, HandValues) {
    // No A, D, E: Δ₁ = sin δ and Δ₂ = H_k/(λH) − cos δ.
    const binnacle::Coefficients none{0, 0.1, -0.2, 0, 0};
    EXPECT_NEAR(equation3_delta1(none, deg_to_rad(40.0), deg_to_rad(30.0)), 0.5, 1e-15);
    EXPECT_NEAR(equation6_delta2(none, 0.9, deg_to_rad(40.0), 0.0, 1.08), 1.08 / 0.9 - 1.0, 1e-15);
    // A alone, δ = 0: Δ₁ = −A. D alone, KK = 45°, δ = 0: 2KK = 90°, so Δ₁ = −D and Δ₂ = H_k/(λH) − 1.
    EXPECT_NEAR(equation3_delta1({0.02, 0, 0, 0, 0}, deg_to_rad(123.0), 0.0), -0.02, 1e-15);
    EXPECT_NEAR(equation3_delta1({0, 0, 0, 0.03, 0}, deg_to_rad(45.0), 0.0), -0.03, 1e-15);
    EXPECT_NEAR(equation6_delta2({0, 0, 0, 0.03, 0}, 1.0, deg_to_rad(45.0), 0.0, 1.0), 0.0, 1e-15);
    // E alone, KK = 45°: Δ₂ = H_k/(λH) − 1 + E sin 90°.
    EXPECT_NEAR(equation6_delta2({0, 0, 0, 0, 0.04}, 1.0, deg_to_rad(45.0), 0.0, 1.0), 0.04, 1e-15);
    // KK = 0, δ = 0 (2KK + δ = 0): Δ₁ = −A − E, Δ₂ = H_k/(λH) − 1 − D.
    EXPECT_NEAR(equation3_delta1({0.01, 0, 0, 0.03, 0.04}, 0.0, 0.0), -0.05, 1e-15);
    EXPECT_NEAR(equation6_delta2({0.01, 0, 0, 0.03, 0.04}, 0.95, 0.0, 0.0, 0.95), -0.03, 1e-15);
}

TEST(SingleCourseDeltas, EquationsTwoAndFiveOnThePoissonShip) {
    std::mt19937_64 rng(14);
    std::uniform_real_distribution<double> course(0.0, 360.0);
    int checked = 0;
    for (int n = 0; n < 200; ++n) {
        const auto s = binnacle::testing::random_scenario(rng);
        const binnacle::Coefficients c = s.ship.coefficients(s.field);
        const double lambda = s.ship.lambda();
        const double kk = deg_to_rad(course(rng));
        binnacle::SimulatedHeading h;
        try {
            h = binnacle::on_compass_course(s.ship, s.field, kk);
        } catch (const binnacle::DomainError&) {
            continue;
        }
        const double d1 = equation3_delta1(c, kk, h.deviation_rad);
        const double d2 = equation6_delta2(c, lambda, kk, h.deviation_rad, h.hk_ratio);
        EXPECT_NEAR(d1, c.B * std::sin(kk) + c.C * std::cos(kk), 1e-12) << "case " << n;
        EXPECT_NEAR(d2, c.B * std::cos(kk) - c.C * std::sin(kk), 1e-12) << "case " << n;
        // restore_b_c takes the same Δ₁, Δ₂, to the last bit.
        const binnacle::RestoredBC r = binnacle::restore_b_c(c, lambda, kk, h.deviation_rad, h.hk_ratio);
        EXPECT_EQ(r.delta1, d1);
        EXPECT_EQ(r.delta2, d2);
        ++checked;
    }
    EXPECT_GT(checked, 150);
}

}  // namespace
