// equation1_row (model.hpp): the row of eq. (1) linear in A…E, the one the swing's least squares and the
// monitor's estimate are built of. Hand values on the cardinal and 30° courses, and the Poisson simulator:
// on any ship, the row times the ship's exact coefficients is sin δ of the deviation the physics shows.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "random_ship.hpp"

#include "binnacle/core/angle.hpp"
#include "binnacle/core/error.hpp"
#include "binnacle/core/model.hpp"
#include "binnacle/ship/simulator.hpp"

namespace {

using binnacle::deg_to_rad;
using binnacle::equation1_row;
using binnacle::Equation1Row;

void expect_row(const Equation1Row& r, const std::array<double, 5>& a, double rhs) {
    for (std::size_t j = 0; j < 5; ++j) EXPECT_NEAR(r.a[j], a[j], 1e-15) << "coefficient " << "ABCDE"[j];
    EXPECT_NEAR(r.rhs, rhs, 1e-15);
}

TEST(Equation1Row, HandValues) {
    const double h = std::sqrt(3.0) / 2.0;
    // KK = 0, δ = 0: cos 0, sin 0, cos 0, sin 0, cos 0; sin δ = 0.
    expect_row(equation1_row(0.0, 0.0), {1, 0, 1, 0, 1}, 0.0);
    // KK = 90°: 2KK = 180°.
    expect_row(equation1_row(deg_to_rad(90.0), 0.0), {1, 1, 0, 0, -1}, 0.0);
    // KK = 30°, δ = 0: 2KK + δ = 60°.
    expect_row(equation1_row(deg_to_rad(30.0), 0.0), {1, 0.5, h, h, 0.5}, 0.0);
    // KK = 0, δ = 30°: cos δ = √3/2, 2KK + δ = 30°, sin δ = 1/2.
    expect_row(equation1_row(0.0, deg_to_rad(30.0)), {h, 0, 1, 0.5, h}, 0.5);
    // KK = 270°, δ = −30°: 2KK + δ = 510° ≡ 150°.
    expect_row(equation1_row(deg_to_rad(270.0), deg_to_rad(-30.0)), {h, -1, 0, 0.5, -h}, -0.5);
}

TEST(Equation1Row, HoldsOnThePoissonShip) {
    std::mt19937_64 rng(20261222);
    std::uniform_real_distribution<double> course(0.0, 360.0);
    int checked = 0;
    for (int n = 0; n < 200; ++n) {
        const auto s = binnacle::testing::random_scenario(rng);
        const binnacle::Coefficients c = s.ship.coefficients(s.field);
        const double kk = deg_to_rad(course(rng));
        binnacle::SimulatedHeading h;
        try {
            h = binnacle::on_compass_course(s.ship, s.field, kk);
        } catch (const binnacle::DomainError&) {
            continue;
        }
        const Equation1Row r = equation1_row(kk, h.deviation_rad);
        const double lhs = r.a[0] * c.A + r.a[1] * c.B + r.a[2] * c.C + r.a[3] * c.D + r.a[4] * c.E;
        EXPECT_NEAR(lhs, r.rhs, 1e-12) << "case " << n;
        EXPECT_NEAR(r.rhs, std::sin(h.deviation_rad), 0.0);
        ++checked;
    }
    EXPECT_GT(checked, 150);
}

}  // namespace
