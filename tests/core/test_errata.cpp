// The errata of docs/errata.md, shown by the simulator. docs/errata.md cites these tests by name.
//
// E1: the seed prints D = (a + e)/2λ after eq. (1); Poisson's equations give D = (a − e)/2λ. The seed's
// eqs. (1) and (4) themselves are right as printed.
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "binnacle/core/analysis.hpp"
#include "binnacle/core/angle.hpp"
#include "binnacle/core/coefficients.hpp"
#include "binnacle/ship/simulator.hpp"
#include "reference_formulas.hpp"

namespace {

using binnacle::testing::every;
using binnacle::testing::seed_eq1;

using binnacle::Coefficients;
using binnacle::deg_to_rad;
using binnacle::EarthField;
using binnacle::pi;
using binnacle::PoissonShip;
using binnacle::rad_to_deg;

// The seed's formulas, typed from the paper (not taken from the library).
double seed_lambda(const PoissonShip& s) { return 1.0 + (s.a + s.e) / 2.0; }
double seed_printed_D(const PoissonShip& s) { return (s.a + s.e) / (2.0 * seed_lambda(s)); }
Coefficients hand_coefficients(const PoissonShip& s, const EarthField& f) {  // docs/model.md §2, D corrected
    const double l = seed_lambda(s);
    return {(s.d - s.b) / (2 * l), (s.P + s.c * f.Z) / (l * f.H), (s.Q + s.f * f.Z) / (l * f.H), (s.a - s.e) / (2 * l),
            (s.d + s.b) / (2 * l)};
}
// Eq. (4): H_k = λH[cos δ + A sin δ + B cos KK − C sin KK + D cos(2KK + δ) − E sin(2KK + δ)], as H_k/H.
double seed_eq4(const Coefficients& c, double lambda, double kk, double dev) {
    return lambda * (std::cos(dev) + c.A * std::sin(dev) + c.B * std::cos(kk) - c.C * std::sin(kk) +
                     c.D * std::cos(2 * kk + dev) - c.E * std::sin(2 * kk + dev));
}


TEST(Errata, SeedDPrintedWithPlusIsWrong) {
    // 1. a = e = 0.1, b = d = 0 (a − e = 0): the iron shields the compass equally on every heading.
    const EarthField field{18000, 0};
    PoissonShip box;
    box.a = 0.1;
    box.e = 0.1;
    EXPECT_NEAR(seed_printed_D(box), 0.2 / 2.2, 1e-16);  // what the seed would claim: 0.0909 rad
    EXPECT_NEAR(rad_to_deg(seed_printed_D(box)), 5.2087, 1e-4);
    // The physics: no deviation at all, on any heading.
    for (int k = 0; k < 360; k += 5) {
        const auto h = binnacle::on_magnetic_course(box, field, deg_to_rad(k));
        EXPECT_NEAR(h.deviation_rad, 0.0, 1e-15) << k;
        EXPECT_NEAR(h.hk_ratio, 1.1, 1e-15) << k;
    }
    {
        const auto swing = binnacle::simulate_swing(box, field, every(45), {});
        const auto an = binnacle::analyze_swing(swing);
        EXPECT_NEAR(an.coefficients.D, 0.0, 1e-12);
        EXPECT_NEAR(an.coefficients.A, 0.0, 1e-12);
        EXPECT_NEAR(an.coefficients.E, 0.0, 1e-12);
        ASSERT_TRUE(an.lambda.has_value());
        EXPECT_NEAR(an.lambda->lambda, 1.1, 1e-12);  // λ = 1 + (a+e)/2 is printed correctly
        // The printed D does not describe the swing: on NE its eq. (1) misses by about D itself.
        Coefficients printed = hand_coefficients(box, field);
        printed.D = seed_printed_D(box);
        const double kk_ne = deg_to_rad(45);
        EXPECT_GT(std::fabs(seed_eq1(printed, kk_ne, deg_to_rad(swing[1].deviation_deg))), 0.09);
        EXPECT_NEAR(seed_eq1(hand_coefficients(box, field), kk_ne, deg_to_rad(swing[1].deviation_deg)), 0.0, 1e-15);
    }
    // The same with semicircular and vertical-iron terms, so that the swing is not trivial.
    {
        PoissonShip s = box;
        s.c = 0.02;
        s.f = -0.01;
        s.P = 900;
        s.Q = -600;
        const EarthField f2{18000, 45000};
        const auto an = binnacle::analyze_swing(binnacle::simulate_swing(s, f2, every(15), {}));
        EXPECT_NEAR(an.coefficients.D, 0.0, 1e-12);
        EXPECT_GT(std::fabs(an.coefficients.B), 0.05);
        EXPECT_NEAR(an.coefficients.B, (900 + 0.02 * 45000) / (1.1 * 18000), 1e-12);
        EXPECT_NEAR(an.coefficients.C, (-600 - 0.01 * 45000) / (1.1 * 18000), 1e-12);
    }
    // 2. a = 0.1, e = −0.1 (λ = 1): D = (a − e)/2λ = 0.1 exactly; the printed formula gives 0.
    PoissonShip quad;
    quad.a = 0.1;
    quad.e = -0.1;
    EXPECT_EQ(seed_printed_D(quad), 0.0);
    EXPECT_EQ(seed_lambda(quad), 1.0);
    {
        const auto an = binnacle::analyze_swing(binnacle::simulate_swing(quad, field, every(45), {}));
        EXPECT_NEAR(an.coefficients.D, 0.1, 1e-12);
        EXPECT_NEAR(rad_to_deg(an.coefficients.D), 5.729577951308232, 1e-10);
        EXPECT_NEAR(an.coefficients.A, 0.0, 1e-12);
        EXPECT_NEAR(an.coefficients.B, 0.0, 1e-12);
        EXPECT_NEAR(an.coefficients.C, 0.0, 1e-12);
        EXPECT_NEAR(an.coefficients.E, 0.0, 1e-12);
        EXPECT_NEAR(an.lambda->lambda, 1.0, 1e-12);
    }
    // And the library's own definition agrees with the corrected formula.
    EXPECT_EQ(box.coefficients(field).D, 0.0);
    EXPECT_NEAR(quad.coefficients(field).D, 0.1, 1e-16);
}

TEST(Errata, SeedEquations1And4AsPrintedHoldOnSimulatedData) {
    // Eq. (1) and eq. (4), typed from the paper with the corrected D, on random ships and headings.
    std::mt19937_64 rng(0x5eed0301);
    std::uniform_real_distribution<double> u(-1.0, 1.0), uh(10000, 35000), uth(0, 2 * pi);
    double worst1 = 0, worst4 = 0, printed_worst = 0;
    for (int i = 0; i < 500; ++i) {
        PoissonShip s{0.15 * u(rng), 0.15 * u(rng), 0.15 * u(rng), 0.15 * u(rng),
                      0.15 * u(rng), 0.15 * u(rng), 0,             0};
        const EarthField f{uh(rng), 60000 * u(rng)};
        s.P = 0.3 * f.H * u(rng);
        s.Q = 0.3 * f.H * u(rng);
        const Coefficients c = hand_coefficients(s, f);
        Coefficients printed = c;
        printed.D = seed_printed_D(s);
        for (int j = 0; j < 4; ++j) {
            const auto h = binnacle::on_magnetic_course(s, f, uth(rng));
            worst1 = std::max(worst1, std::fabs(seed_eq1(c, h.compass_course_rad, h.deviation_rad)));
            worst4 = std::max(worst4, std::fabs(seed_eq4(c, seed_lambda(s), h.compass_course_rad, h.deviation_rad) /
                                                    h.hk_ratio -
                                                1.0));
            printed_worst =
                std::max(printed_worst, std::fabs(seed_eq1(printed, h.compass_course_rad, h.deviation_rad)));
        }
    }
    EXPECT_LE(worst1, 1e-12);
    EXPECT_LE(worst4, 1e-12);
    EXPECT_GT(printed_worst, 0.05);  // with the printed D, eq. (1) fails by whole degrees
}

}  // namespace
