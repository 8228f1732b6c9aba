// conversion.hpp: compass ↔ magnetic ↔ true against the simulator, with the navigator's variations.
//   magnetic = compass + deviation,  true = magnetic + variation,  compass error = deviation + variation.
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "random_ship.hpp"

#include "binnacle/core/angle.hpp"
#include "binnacle/core/conversion.hpp"
#include "binnacle/ship/simulator.hpp"

namespace {

using binnacle::Correction;
using binnacle::Course;
using binnacle::deg_to_rad;
using binnacle::EarthField;
using binnacle::PoissonShip;
using binnacle::rad_to_deg;

using binnacle::testing::random_scenario;
using binnacle::testing::Scenario;

double gap(Course a, double b_deg) { return std::fabs(binnacle::wrap_180(a.degrees() - b_deg)); }
double gap(Correction a, double b_deg) { return std::fabs(binnacle::wrap_180(a.degrees() - b_deg)); }

const std::vector<Correction> variations{Correction::parse("3W"), Correction::parse("10E"), Correction{}};

TEST(Conversion, VariationsAsTyped) {
    EXPECT_EQ(variations[0].degrees(), -3.0);
    EXPECT_EQ(variations[1].degrees(), 10.0);
}

TEST(Conversion, FromCompassCourseAgreesWithTheSimulator) {
    std::mt19937_64 rng(0x5eed0701);
    std::uniform_real_distribution<double> uk(0.0, 360.0);
    for (int i = 0; i < 30; ++i) {
        const Scenario s = random_scenario(rng);
        const auto c = s.ship.coefficients(s.field);
        for (int j = 0; j < 3; ++j) {
            const Course kk = Course::from_degrees(j == 0 ? 359.9 : uk(rng));
            const auto sim = binnacle::on_compass_course(s.ship, s.field, kk.radians());
            const double dev = rad_to_deg(sim.deviation_rad), mag = rad_to_deg(sim.magnetic_course_rad);
            for (const Correction var : variations) {
                const auto set = binnacle::from_compass_course(c, kk, var);
                EXPECT_EQ(set.compass, kk);
                EXPECT_LT(gap(set.deviation, dev), 1e-9);
                EXPECT_LT(gap(set.magnetic, mag), 1e-9);
                EXPECT_EQ(set.variation, var);
                EXPECT_LT(gap(set.true_course, mag + var.degrees()), 1e-9);
                EXPECT_LT(gap(set.compass_error, dev + var.degrees()), 1e-9);
                // true = compass + compass error
                EXPECT_LT(gap(set.true_course, kk.degrees() + set.compass_error.degrees()), 1e-9);
            }
        }
    }
}

TEST(Conversion, FromMagneticCourseAgreesWithTheSimulator) {
    std::mt19937_64 rng(0x5eed0702);
    std::uniform_real_distribution<double> uk(0.0, 360.0);
    for (int i = 0; i < 30; ++i) {
        const Scenario s = random_scenario(rng);
        const auto c = s.ship.coefficients(s.field);
        for (int j = 0; j < 3; ++j) {
            const Course mk = Course::from_degrees(j == 0 ? 0.05 : uk(rng));
            const auto sim = binnacle::on_magnetic_course(s.ship, s.field, mk.radians());
            const double dev = rad_to_deg(sim.deviation_rad), kk = rad_to_deg(sim.compass_course_rad);
            for (const Correction var : variations) {
                const auto set = binnacle::from_magnetic_course(c, mk, var);
                EXPECT_EQ(set.magnetic, mk);  // exact as given
                EXPECT_LT(gap(set.compass, kk), 1e-9);
                EXPECT_LT(gap(set.deviation, dev), 1e-9);
                EXPECT_LT(gap(set.true_course, mk.degrees() + var.degrees()), 1e-12);
                EXPECT_LT(gap(set.compass_error, dev + var.degrees()), 1e-9);
                // Round trip: steering the compass course given brings the ship to the magnetic course.
                const auto back = binnacle::from_compass_course(c, set.compass, var);
                EXPECT_LT(gap(back.magnetic, mk.degrees()), 1e-9);
            }
        }
    }
}

TEST(Conversion, FromTrueCourseAgreesWithTheSimulator) {
    std::mt19937_64 rng(0x5eed0703);
    std::uniform_real_distribution<double> uk(0.0, 360.0);
    for (int i = 0; i < 30; ++i) {
        const Scenario s = random_scenario(rng);
        const auto c = s.ship.coefficients(s.field);
        const Course tk = Course::from_degrees(uk(rng));
        for (const Correction var : variations) {
            const auto set = binnacle::from_true_course(c, tk, var);
            EXPECT_EQ(set.true_course, tk);
            const double mag = tk.degrees() - var.degrees();  // magnetic = true − variation
            EXPECT_LT(gap(set.magnetic, mag), 1e-12);
            const auto sim = binnacle::on_magnetic_course(s.ship, s.field, deg_to_rad(mag));
            EXPECT_LT(gap(set.deviation, rad_to_deg(sim.deviation_rad)), 1e-9);
            EXPECT_LT(gap(set.compass, rad_to_deg(sim.compass_course_rad)), 1e-9);
            EXPECT_LT(gap(set.compass_error, rad_to_deg(sim.deviation_rad) + var.degrees()), 1e-9);
            // Round trip through the compass.
            const auto back = binnacle::from_compass_course(c, set.compass, var);
            EXPECT_LT(gap(back.true_course, tk.degrees()), 1e-9);
        }
    }
}

TEST(Conversion, HandExampleAcrossNorth) {
    // A constant deviation of atan(0.05) = 2.862405226111748°E and variation 3°W: compass 359° gives
    // magnetic 001.862…°, true 358.862…°, compass error 0.1376°W.
    const binnacle::Coefficients c{0.05, 0, 0, 0, 0};
    const auto set = binnacle::from_compass_course(c, Course::from_degrees(359), Correction::parse("3W"));
    EXPECT_NEAR(set.deviation.degrees(), 2.862405226111748, 1e-12);
    EXPECT_NEAR(set.magnetic.degrees(), 1.862405226111748, 1e-12);
    EXPECT_NEAR(set.true_course.degrees(), 358.862405226111748, 1e-12);
    EXPECT_NEAR(set.compass_error.degrees(), -0.137594773888252, 1e-12);
    const auto back = binnacle::from_true_course(c, set.true_course, Correction::parse("3W"));
    EXPECT_NEAR(back.compass.degrees(), 359.0, 1e-12);
}

}  // namespace
