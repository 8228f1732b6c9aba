// model.hpp against the Poisson simulator: the closed forms of eq. (1) on a compass course and of the
// complex field on a magnetic course must reproduce what the physics gives, on any ship.
// The simulator never uses A..E; the model only sees ship.coefficients(field).
#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "random_ship.hpp"

#include "binnacle/core/angle.hpp"
#include "binnacle/core/coefficients.hpp"
#include "binnacle/core/error.hpp"
#include "binnacle/core/model.hpp"
#include "binnacle/ship/simulator.hpp"
#include "reference_formulas.hpp"

namespace {

using binnacle::testing::seed_eq1;

using binnacle::Coefficients;
using binnacle::deg_to_rad;
using binnacle::EarthField;
using binnacle::pi;
using binnacle::PoissonShip;
using binnacle::rad_to_deg;

using binnacle::testing::random_scenario;
using binnacle::testing::Scenario;

std::string describe(const Scenario& s) {
    std::ostringstream o;
    o.precision(17);
    o << "ship a=" << s.ship.a << " b=" << s.ship.b << " c=" << s.ship.c << " d=" << s.ship.d << " e=" << s.ship.e
      << " f=" << s.ship.f << " P=" << s.ship.P << " Q=" << s.ship.Q << " H=" << s.field.H << " Z=" << s.field.Z;
    return o.str();
}

/// Worst absolute error seen, with the case that produced it.
struct Worst {
    double value = 0;
    std::string where;
    void see(double err, const std::string& w) {
        if (!(err <= value)) {  // NaN counts as worst
            value = err;
            where = w;
        }
    }
};

double rel(double got, double want) { return std::fabs(got / want - 1.0); }

TEST(ModelVsSimulator, RandomShipsOnRandomMagneticCourses) {
    std::mt19937_64 rng(0x5eed0201);
    std::uniform_real_distribution<double> uth(0.0, 2.0 * pi);
    Worst on_compass, on_magnetic, hk_eq4, hk_compass, hk_magnetic, eq1;
    double largest_dev = 0;
    for (int i = 0; i < 2000; ++i) {
        const Scenario s = random_scenario(rng);
        const Coefficients c = s.ship.coefficients(s.field);
        const double lambda = s.ship.lambda();
        for (int j = 0; j < 5; ++j) {
            const double theta = uth(rng);
            const auto sim = binnacle::on_magnetic_course(s.ship, s.field, theta);
            const std::string where = describe(s) + " theta=" + std::to_string(theta);
            largest_dev = std::max(largest_dev, std::fabs(sim.deviation_rad));
            // (a) eq. (1) in closed form on the simulated compass course gives the simulated deviation.
            const auto sol = binnacle::solve_on_compass_course(c, sim.compass_course_rad);
            on_compass.see(std::fabs(binnacle::wrap_pi(sol.deviation_rad - sim.deviation_rad)), where);
            EXPECT_EQ(binnacle::deviation_on_compass_course(c, sim.compass_course_rad), sol.deviation_rad);
            hk_compass.see(rel(sol.hk_ratio * lambda, sim.hk_ratio), where);
            // (b) the complex form on the magnetic course.
            const auto mag = binnacle::solve_on_magnetic_course(c, theta);
            on_magnetic.see(std::fabs(binnacle::wrap_pi(mag.deviation_rad - sim.deviation_rad)), where);
            EXPECT_EQ(binnacle::deviation_on_magnetic_course(c, theta), mag.deviation_rad);
            hk_magnetic.see(rel(mag.hk_ratio * lambda, sim.hk_ratio), where);
            // (c) eq. (4): λ·(4) is the simulated H_k/H.
            hk_eq4.see(rel(binnacle::directive_force_ratio(c, sim.compass_course_rad, sim.deviation_rad) * lambda,
                           sim.hk_ratio),
                       where);
            // (d) eq. (1) holds on the simulated (KK, δ).
            eq1.see(std::fabs(binnacle::equation1_residual(c, sim.compass_course_rad, sim.deviation_rad)), where);
        }
    }
    EXPECT_LE(on_compass.value, 1e-12) << on_compass.where;
    EXPECT_LE(on_magnetic.value, 1e-12) << on_magnetic.where;
    EXPECT_LE(hk_eq4.value, 1e-12) << hk_eq4.where;
    EXPECT_LE(hk_compass.value, 1e-12) << hk_compass.where;
    EXPECT_LE(hk_magnetic.value, 1e-12) << hk_magnetic.where;
    EXPECT_LE(eq1.value, 1e-12) << eq1.where;
    // The population really has large deviations (B, C up to 20°, soft iron up to 0.15).
    EXPECT_GT(rad_to_deg(largest_dev), 25.0);
}

TEST(ModelVsSimulator, CompassCourseExactlyNorthAndJustBelowTwoPi) {
    std::mt19937_64 rng(0x5eed0202);
    const double two_pi = 2.0 * pi;
    for (int i = 0; i < 40; ++i) {
        const Scenario s = random_scenario(rng);
        const Coefficients c = s.ship.coefficients(s.field);
        const double north = binnacle::deviation_on_compass_course(c, 0.0);
        for (double kk : {0.0, std::nextafter(two_pi, 0.0), two_pi - 1e-12, two_pi - 1e-9, 1e-12, two_pi}) {
            const auto sim = binnacle::on_compass_course(s.ship, s.field, kk);
            const double model = binnacle::deviation_on_compass_course(c, kk);
            EXPECT_NEAR(binnacle::wrap_pi(model - sim.deviation_rad), 0.0, 1e-12) << describe(s) << " kk=" << kk;
            EXPECT_NEAR(model, north, 1e-8) << kk;  // continuous through north
        }
        EXPECT_NEAR(binnacle::deviation_on_compass_course(c, two_pi), north, 1e-14);
    }
}

TEST(ModelVsSimulator, LargeDeviationsFromStrongSemicircularFields) {
    // B ≈ 0.6 (a permanent field of 0.6 λH): deviations beyond 30°, asin 0.6 = 36.87° for B alone.
    std::mt19937_64 rng(0x5eed0203);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    double largest = 0;
    for (int i = 0; i < 6; ++i) {
        Scenario s = random_scenario(rng, 0.03, 1.0);
        s.ship.P += (0.6 + 0.02 * u(rng)) * s.ship.lambda() * s.field.H;
        const Coefficients c = s.ship.coefficients(s.field);
        for (int k = 0; k < 360; k += 15) {
            const double kk = deg_to_rad(k);
            const auto sim = binnacle::on_compass_course(s.ship, s.field, kk);
            largest = std::max(largest, std::fabs(rad_to_deg(sim.deviation_rad)));
            EXPECT_NEAR(binnacle::wrap_pi(binnacle::deviation_on_compass_course(c, kk) - sim.deviation_rad), 0.0,
                        1e-12)
                << describe(s) << " KK=" << k;
            const double theta = sim.magnetic_course_rad;
            EXPECT_NEAR(binnacle::wrap_pi(binnacle::deviation_on_magnetic_course(c, theta) - sim.deviation_rad), 0.0,
                        1e-12);
            EXPECT_NEAR(binnacle::directive_force_ratio(c, kk, sim.deviation_rad) * s.ship.lambda() / sim.hk_ratio,
                        1.0, 1e-12);
        }
    }
    EXPECT_GT(largest, 30.0);
}

TEST(ModelVsSimulator, QuadrantalCoefficientsOnly) {
    // D and E only (A = B = C = 0: b = d, c = f = P = Q = 0). Hand closed forms of eq. (1):
    //   D only: tan δ = D sin 2KK / (1 − D cos 2KK);   E only: tan δ = E cos 2KK / (1 + E sin 2KK).
    const EarthField field{20000, 40000};
    PoissonShip d_only;
    d_only.a = 0.12;
    d_only.e = -0.08;  // λ = 1.02, D = 0.2/2.04
    PoissonShip e_only;
    e_only.b = 0.06;
    e_only.d = 0.06;  // λ = 1, E = 0.06
    PoissonShip both{0.1, -0.03, 0.0, -0.03, -0.05, 0.0, 0, 0};
    const double D = 0.2 / 2.04, E = 0.06;
    for (int k = 0; k < 360; k += 10) {
        const double kk = deg_to_rad(k);
        for (const PoissonShip* s : {&d_only, &e_only, &both}) {
            const auto sim = binnacle::on_compass_course(*s, field, kk);
            const Coefficients c = s->coefficients(field);
            EXPECT_NEAR(c.A, 0.0, 1e-17);
            EXPECT_EQ(c.B, 0.0);
            EXPECT_EQ(c.C, 0.0);
            EXPECT_NEAR(binnacle::deviation_on_compass_course(c, kk), sim.deviation_rad, 1e-12) << k;
        }
        EXPECT_NEAR(binnacle::deviation_on_compass_course({0, 0, 0, D, 0}, kk),
                    std::atan2(D * std::sin(2 * kk), 1 - D * std::cos(2 * kk)), 1e-14)
            << k;
        EXPECT_NEAR(binnacle::deviation_on_compass_course({0, 0, 0, 0, E}, kk),
                    std::atan2(E * std::cos(2 * kk), 1 + E * std::sin(2 * kk)), 1e-14)
            << k;
        EXPECT_NEAR(binnacle::on_compass_course(d_only, field, kk).deviation_rad,
                    std::atan2(D * std::sin(2 * kk), 1 - D * std::cos(2 * kk)), 1e-13)
            << k;
    }
}

TEST(Model, ConstantDeviationOnly) {
    // A only: h e^{iδ} = 1 + iA, so δ = atan A on every heading and H_k/λH = √(1 + A²).
    for (double A : {0.01, -0.05, 0.2}) {
        const Coefficients c{A, 0, 0, 0, 0};
        for (int k = 0; k < 360; k += 30) {
            const double kk = deg_to_rad(k);
            EXPECT_NEAR(binnacle::deviation_on_compass_course(c, kk), std::atan(A), 1e-15) << A << " " << k;
            EXPECT_NEAR(binnacle::deviation_on_magnetic_course(c, kk), std::atan(A), 1e-15) << A << " " << k;
            EXPECT_NEAR(binnacle::solve_on_compass_course(c, kk).hk_ratio, std::sqrt(1 + A * A), 1e-15);
            EXPECT_NEAR(binnacle::directive_force_ratio(c, kk, std::atan(A)), std::sqrt(1 + A * A), 1e-15);
        }
    }
    // And the same from the physics: a rotation d = −b.
    PoissonShip s;
    s.d = 0.1;
    s.b = -0.1;
    const EarthField field;
    const Coefficients c = s.coefficients(field);
    EXPECT_DOUBLE_EQ(c.A, 0.1);
    for (int k = 0; k < 360; k += 45)
        EXPECT_NEAR(binnacle::on_compass_course(s, field, deg_to_rad(k)).deviation_rad,
                    binnacle::deviation_on_compass_course(c, deg_to_rad(k)), 1e-13);
}

TEST(Model, SemicircularOnlyClosedForm) {
    // B only: eq. (1) is sin δ = B sin KK; C only: sin δ = C cos KK.
    for (double B : {0.05, 0.3, 0.9}) {
        for (int k = 0; k < 360; k += 15) {
            const double kk = deg_to_rad(k);
            EXPECT_NEAR(binnacle::deviation_on_compass_course({0, B, 0, 0, 0}, kk), std::asin(B * std::sin(kk)), 1e-14);
            EXPECT_NEAR(binnacle::deviation_on_compass_course({0, 0, B, 0, 0}, kk), std::asin(B * std::cos(kk)), 1e-14);
        }
    }
    // Hand value: B = 0.2 on compass course 090°: asin 0.2 = 11.536959032815489°.
    EXPECT_NEAR(rad_to_deg(binnacle::deviation_on_compass_course({0, 0.2, 0, 0, 0}, pi / 2)), 11.536959032815489,
                1e-12);
}

TEST(Model, UnattainableCompassCourseThrowsDomainError) {
    // B = 1.5 exactly (P = 1.5 λH): the ship's field beats the Earth's; compass course 090° would need
    // sin δ = 1.5.
    const EarthField field{18000, 45000};
    PoissonShip s;
    s.P = 1.5 * field.H;
    const Coefficients c = s.coefficients(field);
    EXPECT_EQ(c.B, 1.5);
    EXPECT_THROW((void)binnacle::deviation_on_compass_course(c, pi / 2), binnacle::DomainError);
    EXPECT_THROW((void)binnacle::solve_on_compass_course(c, 3 * pi / 2), binnacle::DomainError);
    EXPECT_THROW((void)binnacle::on_compass_course(s, field, pi / 2), binnacle::DomainError);  // the referee agrees
    // Just attainable courses (|1.5 sin KK| ≤ 1) still solve.
    EXPECT_NO_THROW((void)binnacle::deviation_on_compass_course(c, deg_to_rad(30)));
}


TEST(Model, Equation1ResidualAndSlopeMatchThePaper) {
    std::mt19937_64 rng(0x5eed0204);
    std::uniform_real_distribution<double> u(-0.3, 0.3), uk(0, 2 * pi), ud(-0.5, 0.5);
    for (int i = 0; i < 500; ++i) {
        const Coefficients c{u(rng), u(rng), u(rng), u(rng), u(rng)};
        const double kk = uk(rng), dev = ud(rng);
        EXPECT_NEAR(binnacle::equation1_residual(c, kk, dev), seed_eq1(c, kk, dev), 1e-15);
        const double h = 1e-6;
        const double numeric = (seed_eq1(c, kk, dev + h) - seed_eq1(c, kk, dev - h)) / (2 * h);
        EXPECT_NEAR(binnacle::equation1_slope(c, kk, dev), numeric, 1e-9);
    }
}

TEST(Model, ApproximateDeviationIsTheTrigPolynomial) {
    const binnacle::CoefficientsDeg c{0.5, 3.0, -2.0, 1.25, -0.75};
    EXPECT_NEAR(binnacle::approximate_deviation_deg(c, 0), 0.5 - 2.0 - 0.75, 1e-14);
    EXPECT_NEAR(binnacle::approximate_deviation_deg(c, 90), 0.5 + 3.0 + 0.75, 1e-14);
    EXPECT_NEAR(binnacle::approximate_deviation_deg(c, 45), 0.5 + (3.0 - 2.0) * std::sqrt(0.5) + 1.25, 1e-14);
    EXPECT_NEAR(binnacle::approximate_deviation_deg(c, 180), 0.5 + 2.0 - 0.75, 1e-14);
    EXPECT_NEAR(binnacle::approximate_deviation_deg(c, 315), 0.5 + (-3.0 - 2.0) * std::sqrt(0.5) - 1.25, 1e-14);
}

}  // namespace
