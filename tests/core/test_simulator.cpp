// simulator.hpp: the referee itself, checked against hand-computed physics. A referee that is wrong would
// make every other test meaningless, so the closed forms of the simplest ships are checked here:
//   * no iron: δ = 0, H_k = H;
//   * a pure rotation of the field (d = −b): δ = atan(A) on every heading, H_k/H = √(1 + A²)·…;
//   * permanent magnetism P only (B only): sin δ = B sin KK exactly, tan δ = B sin θ / (1 + B cos θ);
//   * a − e only (D only): tan δ = D sin 2θ / (1 + D cos 2θ).
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "binnacle/core/angle.hpp"
#include "binnacle/core/error.hpp"
#include "binnacle/ship/simulator.hpp"

namespace {

using binnacle::deg_to_rad;
using binnacle::EarthField;
using binnacle::pi;
using binnacle::PoissonShip;
using binnacle::rad_to_deg;

double angle_diff(double a, double b) { return binnacle::wrap_pi(a - b); }

TEST(Simulator, ShipWithoutIronHasNoDeviation) {
    const PoissonShip ship;  // everything zero
    const EarthField field{20000, 40000};
    for (int k = 0; k < 360; k += 5) {
        const double theta = deg_to_rad(k);
        const auto h = binnacle::on_magnetic_course(ship, field, theta);
        EXPECT_NEAR(h.deviation_rad, 0.0, 1e-15) << k;
        EXPECT_NEAR(h.hk_ratio, 1.0, 1e-15) << k;
        EXPECT_NEAR(angle_diff(h.compass_course_rad, theta), 0.0, 1e-15) << k;
        // Steadied on every whole-degree compass course (roots exactly on the search grid).
        const auto c = binnacle::on_compass_course(ship, field, theta);
        EXPECT_NEAR(angle_diff(c.magnetic_course_rad, theta), 0.0, 1e-14) << k;
        EXPECT_NEAR(c.deviation_rad, 0.0, 1e-14) << k;
    }
}

TEST(Simulator, HandComputedHeading) {
    // a = 0.1, b = 0.02, c = 0.03, d = 0.04, e = −0.05, f = 0.06, P = 100, Q = −200 nT; H = 20000, Z = 40000.
    // On magnetic course 30°: X = H cos 30°, Y = −H sin 30°, X' = (1+a)X + bY + cZ + P, Y' = dX + (1+e)Y + fZ + Q
    // (computed by hand in double precision): KK = 18.152149641704447°, δ = 11.84785035829555°,
    // H_k/H = 1.060401401388838.
    const PoissonShip ship{0.1, 0.02, 0.03, 0.04, -0.05, 0.06, 100, -200};
    const EarthField field{20000, 40000};
    const auto h = binnacle::on_magnetic_course(ship, field, deg_to_rad(30));
    EXPECT_NEAR(rad_to_deg(h.compass_course_rad), 18.152149641704447, 1e-12);
    EXPECT_NEAR(rad_to_deg(h.deviation_rad), 11.84785035829555, 1e-12);
    EXPECT_NEAR(h.hk_ratio, 1.060401401388838, 1e-14);
    EXPECT_NEAR(rad_to_deg(h.magnetic_course_rad), 30.0, 1e-12);
}

TEST(Simulator, CoefficientsFollowTheDefinitions) {
    // Hand values of docs/model.md §2 for the ship above: λ = 1 + (a+e)/2 = 1.025,
    // A = (d−b)/2λ, B = (P+cZ)/λH, C = (Q+fZ)/λH, D = (a−e)/2λ, E = (d+b)/2λ.
    const PoissonShip ship{0.1, 0.02, 0.03, 0.04, -0.05, 0.06, 100, -200};
    const EarthField field{20000, 40000};
    EXPECT_DOUBLE_EQ(ship.lambda(), 1.025);
    const auto c = ship.coefficients(field);
    EXPECT_NEAR(c.A, 0.009756097560975611, 1e-16);
    EXPECT_NEAR(c.B, 0.06341463414634146, 1e-16);
    EXPECT_NEAR(c.C, 0.1073170731707317, 1e-16);
    EXPECT_NEAR(c.D, 0.0731707317073171, 1e-16);
    EXPECT_NEAR(c.E, 0.02926829268292683, 1e-16);
}

TEST(Simulator, CoefficientsRefuseAnUnphysicalShipOrField) {
    PoissonShip ship;
    ship.a = -1.5;
    ship.e = -0.5;  // λ = 0
    EXPECT_THROW((void)ship.coefficients(EarthField{}), binnacle::DomainError);
    EXPECT_THROW((void)PoissonShip{}.coefficients(EarthField{0.0, 1000}), binnacle::InputError);
    EXPECT_THROW((void)PoissonShip::from_coefficients({}, 0.0, EarthField{}), binnacle::InputError);
    EXPECT_THROW((void)PoissonShip::from_coefficients({}, 1.0, EarthField{-5, 0}), binnacle::InputError);
}

TEST(Simulator, FromCoefficientsInvertsTheDefinitions) {
    std::mt19937_64 rng(0x5eed0101);
    std::uniform_real_distribution<double> u(-0.3, 0.3), ul(0.8, 1.2), uh(10000, 35000), uz(-60000, 60000);
    for (int i = 0; i < 200; ++i) {
        const binnacle::Coefficients k{u(rng), u(rng), u(rng), u(rng), u(rng)};
        const double lambda = ul(rng);
        const EarthField field{uh(rng), uz(rng)};
        const PoissonShip s = PoissonShip::from_coefficients(k, lambda, field);
        EXPECT_EQ(s.c, 0.0);
        EXPECT_EQ(s.f, 0.0);
        // Check the documented Poisson parameters directly (not through coefficients()).
        EXPECT_NEAR(s.a + s.e, 2 * (lambda - 1), 1e-15);
        EXPECT_NEAR(s.a - s.e, 2 * lambda * k.D, 1e-15);
        EXPECT_NEAR(s.d - s.b, 2 * lambda * k.A, 1e-15);
        EXPECT_NEAR(s.d + s.b, 2 * lambda * k.E, 1e-15);
        EXPECT_NEAR(s.P, lambda * field.H * k.B, 1e-9);
        EXPECT_NEAR(s.Q, lambda * field.H * k.C, 1e-9);
        EXPECT_NEAR(s.lambda(), lambda, 1e-15);
        const auto back = s.coefficients(field);
        EXPECT_NEAR(back.A, k.A, 1e-15);
        EXPECT_NEAR(back.B, k.B, 1e-15);
        EXPECT_NEAR(back.C, k.C, 1e-15);
        EXPECT_NEAR(back.D, k.D, 1e-15);
        EXPECT_NEAR(back.E, k.E, 1e-15);
    }
}

TEST(Simulator, PureRotationGivesConstantDeviation) {
    // d = −b = 0.05 (λ = 1): X' + iY' = (1 + 0.05i)(X + iY), a rotation of the field by atan 0.05 and a
    // stretch by √(1 + 0.05²): δ = atan(0.05) = 2.862405226111748° on every heading.
    PoissonShip ship;
    ship.d = 0.05;
    ship.b = -0.05;
    const EarthField field{15000, -30000};
    for (int k = 0; k < 360; k += 15) {
        const auto h = binnacle::on_magnetic_course(ship, field, deg_to_rad(k));
        EXPECT_NEAR(rad_to_deg(h.deviation_rad), 2.862405226111748, 1e-12) << k;
        EXPECT_NEAR(h.hk_ratio, std::sqrt(1.0 + 0.05 * 0.05), 1e-15) << k;
        const auto c = binnacle::on_compass_course(ship, field, deg_to_rad(k));
        EXPECT_NEAR(rad_to_deg(c.deviation_rad), 2.862405226111748, 1e-12) << k;
    }
}

TEST(Simulator, PermanentMagnetismAloneGivesTheClassicalSemicircularCurve) {
    // P = B·H only (λ = 1): on a compass course sin δ = B sin KK exactly; on a magnetic course
    // tan δ = B sin θ / (1 + B cos θ) and H_k/H = √(1 + 2B cos θ + B²).
    const double B = 0.2;
    const EarthField field{18000, 45000};
    PoissonShip ship;
    ship.P = B * field.H;
    EXPECT_NEAR(rad_to_deg(binnacle::on_compass_course(ship, field, deg_to_rad(90)).deviation_rad),
                11.536959032815489, 1e-11);  // asin 0.2, by hand
    for (int k = 0; k < 360; k += 10) {
        const double kk = deg_to_rad(k);
        const auto c = binnacle::on_compass_course(ship, field, kk);
        EXPECT_NEAR(c.deviation_rad, std::asin(B * std::sin(kk)), 1e-13) << k;
        EXPECT_NEAR(angle_diff(c.compass_course_rad, kk), 0.0, 1e-15) << k;
        EXPECT_NEAR(angle_diff(c.magnetic_course_rad, kk + c.deviation_rad), 0.0, 1e-13) << k;
        const double theta = kk;
        const auto m = binnacle::on_magnetic_course(ship, field, theta);
        EXPECT_NEAR(m.deviation_rad, std::atan2(B * std::sin(theta), 1 + B * std::cos(theta)), 1e-14) << k;
        EXPECT_NEAR(m.hk_ratio, std::sqrt(1 + 2 * B * std::cos(theta) + B * B), 1e-14) << k;
    }
}

TEST(Simulator, SymmetricalSoftIronAloneGivesTheQuadrantalCurve) {
    // a = 0.1, e = −0.1: λ = 1, D = 0.1; tan δ = D sin 2θ / (1 + D cos 2θ). δ = 0 on the four cardinal
    // compass courses, whose roots lie exactly on the simulator's 1° search grid.
    PoissonShip ship;
    ship.a = 0.1;
    ship.e = -0.1;
    const EarthField field{18000, 0};
    for (int k = 0; k < 360; k += 5) {
        const double theta = deg_to_rad(k);
        const auto m = binnacle::on_magnetic_course(ship, field, theta);
        EXPECT_NEAR(m.deviation_rad, std::atan2(0.1 * std::sin(2 * theta), 1 + 0.1 * std::cos(2 * theta)), 1e-14) << k;
    }
    for (int k : {0, 90, 180, 270}) {
        const auto c = binnacle::on_compass_course(ship, field, deg_to_rad(k));
        EXPECT_NEAR(c.deviation_rad, 0.0, 1e-14) << k;
        EXPECT_NEAR(angle_diff(c.magnetic_course_rad, deg_to_rad(k)), 0.0, 1e-14) << k;
    }
}

TEST(Simulator, CompassCourseSearchInvertsTheForwardPhysics) {
    std::mt19937_64 rng(0x5eed0102);
    std::uniform_real_distribution<double> u(-0.15, 0.15), uang(0, 2 * pi), ub(-0.3, 0.3);
    const EarthField field{16000, 50000};
    for (int i = 0; i < 60; ++i) {
        PoissonShip s{u(rng), u(rng), u(rng), u(rng), u(rng), u(rng), 0, 0};
        s.P = ub(rng) * field.H;
        s.Q = ub(rng) * field.H;
        const double theta = uang(rng);
        const auto m = binnacle::on_magnetic_course(s, field, theta);
        // KK + δ = θ: the simulator's own bookkeeping.
        EXPECT_NEAR(angle_diff(m.compass_course_rad + m.deviation_rad, theta), 0.0, 1e-14);
        const auto c = binnacle::on_compass_course(s, field, m.compass_course_rad);
        EXPECT_NEAR(angle_diff(c.magnetic_course_rad, theta), 0.0, 1e-13) << i;
        EXPECT_NEAR(c.deviation_rad, m.deviation_rad, 1e-13) << i;
        EXPECT_NEAR(c.hk_ratio, m.hk_ratio, 1e-13) << i;
        EXPECT_EQ(c.compass_course_rad, m.compass_course_rad);
    }
}

TEST(Simulator, RefusesACompassThatIsNotOneToOne) {
    // B = 1.5: the ship's own field beats the Earth's; the card stays within ±asin(1/1.5) = ±41.8° of the
    // ship's head. Compass course 090° is shown on no heading, 010° on two.
    const EarthField field{18000, 45000};
    PoissonShip ship;
    ship.P = 1.5 * field.H;
    EXPECT_THROW((void)binnacle::on_compass_course(ship, field, deg_to_rad(90)), binnacle::DomainError);
    EXPECT_THROW((void)binnacle::on_compass_course(ship, field, deg_to_rad(10)), binnacle::DomainError);
    // The forward physics still works on every magnetic course.
    for (int k = 0; k < 360; k += 30) {
        const auto h = binnacle::on_magnetic_course(ship, field, deg_to_rad(k));
        const double kk = rad_to_deg(binnacle::wrap_pi(h.compass_course_rad));
        EXPECT_LE(std::fabs(kk), rad_to_deg(std::asin(1.0 / 1.5)) + 1e-9) << k;
    }
}

TEST(Simulator, SwingIsReproducibleAndExactWithoutNoise) {
    const PoissonShip ship{0.05, -0.02, 0.01, 0.03, -0.04, 0.02, 1200, -800};
    const EarthField field;
    const std::vector<double> courses{0, 30, 60, 90, 120, 150, 180, 210, 240, 270, 300, 330, 360, -30};
    const auto exact = binnacle::simulate_swing(ship, field, courses, {});
    ASSERT_EQ(exact.size(), courses.size());
    for (std::size_t i = 0; i < courses.size(); ++i) {
        const auto h = binnacle::on_compass_course(ship, field, deg_to_rad(courses[i]));
        EXPECT_EQ(exact[i].compass_course_deg, binnacle::wrap_360(courses[i]));
        EXPECT_NEAR(exact[i].deviation_deg, rad_to_deg(h.deviation_rad), 1e-12);
        EXPECT_TRUE(exact[i].has_hk_ratio);
        EXPECT_NEAR(exact[i].hk_ratio, h.hk_ratio, 1e-14);
        EXPECT_EQ(exact[i].line, 0);
    }
    const binnacle::SimulationNoise noise{0.3, 0.01, 99};
    const auto a = binnacle::simulate_swing(ship, field, courses, noise);
    const auto b = binnacle::simulate_swing(ship, field, courses, noise);
    const auto c = binnacle::simulate_swing(ship, field, courses, {0.3, 0.01, 100});
    int differ = 0;
    for (std::size_t i = 0; i < courses.size(); ++i) {
        EXPECT_EQ(a[i].deviation_deg, b[i].deviation_deg);
        EXPECT_EQ(a[i].hk_ratio, b[i].hk_ratio);
        EXPECT_EQ(a[i].compass_course_deg, exact[i].compass_course_deg);  // noise only on δ and H_k/H
        differ += a[i].deviation_deg != c[i].deviation_deg;
    }
    EXPECT_EQ(differ, static_cast<int>(courses.size()));
    const auto no_hk = binnacle::simulate_swing(ship, field, courses, {}, binnacle::SwingCourses::compass, false);
    for (const auto& o : no_hk) EXPECT_FALSE(o.has_hk_ratio);
}

TEST(Simulator, SwingOnMagneticCoursesRecordsTheCompassCourse) {
    const PoissonShip ship{0.05, -0.02, 0.01, 0.03, -0.04, 0.02, 1200, -800};
    const EarthField field;
    const std::vector<double> courses{0, 45, 90, 135, 180, 225, 270, 315};
    const auto sw = binnacle::simulate_swing(ship, field, courses, {}, binnacle::SwingCourses::magnetic);
    for (std::size_t i = 0; i < courses.size(); ++i) {
        const auto h = binnacle::on_magnetic_course(ship, field, deg_to_rad(courses[i]));
        EXPECT_NEAR(sw[i].compass_course_deg, rad_to_deg(h.compass_course_rad), 1e-12);
        EXPECT_NEAR(binnacle::wrap_180(sw[i].compass_course_deg + sw[i].deviation_deg - courses[i]), 0.0, 1e-12);
    }
}

TEST(Simulator, NoiseHasTheStatedStandardDeviation) {
    const PoissonShip ship{0.02, 0.01, 0.0, 0.01, -0.02, 0.0, 500, 300};
    const EarthField field;
    std::vector<double> courses;
    for (int i = 0; i < 4000; ++i) courses.push_back(i * 0.09);
    const auto exact = binnacle::simulate_swing(ship, field, courses, {}, binnacle::SwingCourses::magnetic);
    const auto noisy =
        binnacle::simulate_swing(ship, field, courses, {0.5, 0.02, 4242}, binnacle::SwingCourses::magnetic);
    double s1 = 0, s2 = 0, r1 = 0, r2 = 0;
    for (std::size_t i = 0; i < courses.size(); ++i) {
        const double e = noisy[i].deviation_deg - exact[i].deviation_deg;
        const double r = noisy[i].hk_ratio / exact[i].hk_ratio - 1.0;
        s1 += e, s2 += e * e, r1 += r, r2 += r * r;
    }
    const double n = static_cast<double>(courses.size());
    // Mean 0 within 4 standard errors; SD within 5 % (the SD of a sample SD is σ/√(2n) ≈ 1.1 %).
    EXPECT_NEAR(s1 / n, 0.0, 4 * 0.5 / std::sqrt(n));
    EXPECT_NEAR(std::sqrt(s2 / n), 0.5, 0.025);
    EXPECT_NEAR(r1 / n, 0.0, 4 * 0.02 / std::sqrt(n));
    EXPECT_NEAR(std::sqrt(r2 / n), 0.02, 0.001);
}

TEST(Simulator, SwingRefusesBadNoiseAndCourses) {
    const PoissonShip ship;
    const EarthField field;
    EXPECT_THROW((void)binnacle::simulate_swing(ship, field, {0, 90}, {-0.1, 0, 1}), binnacle::InputError);
    EXPECT_THROW((void)binnacle::simulate_swing(ship, field, {0, 90}, {0, std::nan(""), 1}), binnacle::InputError);
    EXPECT_THROW((void)binnacle::simulate_swing(ship, field, {0, std::nan("")}, {}), binnacle::InputError);
    EXPECT_THROW((void)binnacle::simulate_swing(ship, field, {0, HUGE_VAL}, {}), binnacle::InputError);
}

}  // namespace
