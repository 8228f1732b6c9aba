// The small-angle solution (the seed's eqs. (10)–(12)) against the exact one, and erratum E2.
//
// The small-angle B and C differ from the exact ones only through the small-angle replacements of
// eq. (10): sin δ → δ, cos δ → 1, A sin δ → 0, sin(2KK + δ) → sin 2KK, cos(2KK + δ) → cos 2KK. Each leaves an
// error of second order; bounding them term by term (|sin(x+δ) − sin x| ≤ |δ|, 1 − cos δ ≤ δ²/2,
// |δ − sin δ| ≤ |δ|³/6) and adding the two components of the rotation (8):
//     |B_simplified − B|, |C_simplified − C|
//        ≤ δ²/2 + |δ|³/6 + |A|δ²/2 + (|A| + 2|D| + 2|E|)|δ|                                   (*)
// and, since |δ| ≲ |A| + |B| + |C| + |D| + |E| ≤ 5c (c the largest coefficient, radians), (*) is at most
// about 12.5c² + 25c² < 40c²: k = 40. A first-order mistake (a missing term, a δ in degrees) would be of
// size c, i.e. 1/c ≥ 115 times c² at c ≤ 0.5°, and is caught.
#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "binnacle/core/angle.hpp"
#include "binnacle/ship/simulator.hpp"
#include "binnacle/single_course/single_course.hpp"

namespace {

using binnacle::CompassTable;
using binnacle::deg_to_rad;
using binnacle::EarthField;
using binnacle::PoissonShip;
using binnacle::rad_to_deg;

double largest_coefficient(const binnacle::Coefficients& c) {
    return std::max({std::fabs(c.A), std::fabs(c.B), std::fabs(c.C), std::fabs(c.D), std::fabs(c.E)});
}

bool has_warning(const std::vector<std::string>& w, const std::string& needle) {
    return std::any_of(w.begin(), w.end(), [&](const std::string& s) { return s.find(needle) != std::string::npos; });
}

/// Difference small-angle − exact of B and C (radians) for the ship observed by the simulator on KK.
struct SmallAngleDiff {
    double dB = 0, dC = 0, delta = 0;
};
SmallAngleDiff small_angle_diff(const PoissonShip& table_ship, const PoissonShip& observed, const EarthField& f,
                                double kk_deg) {
    const CompassTable table{table_ship.coefficients(f), table_ship.lambda()};
    const auto h = binnacle::on_compass_course(observed, f, deg_to_rad(kk_deg));
    const auto s = binnacle::actualize(table, {kk_deg, rad_to_deg(h.deviation_rad), h.hk_ratio});
    return {s.B_simplified - s.B, s.C_simplified - s.C, h.deviation_rad};
}

TEST(SmallAngle, SecondOrderForTinyCoefficients) {
    std::mt19937_64 rng(77);
    std::uniform_real_distribution<double> soft(-0.008, 0.008), semi(-0.3, 0.3), course(0, 360), H(10000, 35000),
        Z(-60000, 60000);
    double worst_ratio = 0;
    for (int i = 0; i < 300; ++i) {
        PoissonShip s;
        s.a = soft(rng), s.b = soft(rng), s.d = soft(rng), s.e = soft(rng);  // A, D, E ≤ about 0.46°
        const EarthField f{H(rng), Z(rng)};
        s.P = deg_to_rad(semi(rng)) * s.lambda() * f.H;  // B, C ≤ 0.3° before the drift (c = f = 0)
        s.Q = deg_to_rad(semi(rng)) * s.lambda() * f.H;
        const auto k = s.coefficients(f);
        const double c = largest_coefficient(k);
        ASSERT_LE(rad_to_deg(c), 0.5);
        PoissonShip drifted = s;  // a small drift too, so that B ≠ B_T
        drifted.P += deg_to_rad(0.2) * s.lambda() * f.H;
        const double kk = course(rng);
        const auto d = small_angle_diff(s, drifted, f, kk);
        const double cmax = std::max(c, largest_coefficient(drifted.coefficients(f)));
        ASSERT_LE(rad_to_deg(cmax), 0.5);
        const double ad = std::fabs(d.delta);
        const double bound = ad * ad / 2 + ad * ad * ad / 6 + std::fabs(k.A) * ad * ad / 2 +
                             (std::fabs(k.A) + 2 * std::fabs(k.D) + 2 * std::fabs(k.E)) * ad + 1e-15;
        EXPECT_LE(std::fabs(d.dB), bound) << "ship " << i << " KK " << kk;
        EXPECT_LE(std::fabs(d.dC), bound) << "ship " << i << " KK " << kk;
        EXPECT_LE(std::fabs(d.dB), 40 * cmax * cmax) << "ship " << i << " KK " << kk;
        EXPECT_LE(std::fabs(d.dC), 40 * cmax * cmax) << "ship " << i << " KK " << kk;
        worst_ratio = std::max(worst_ratio, std::max(std::fabs(d.dB), std::fabs(d.dC)) / (cmax * cmax));
    }
    RecordProperty("worst_diff_over_c2", std::to_string(worst_ratio));
}

TEST(SmallAngle, DifferenceScalesAsTheSquare) {
    // The same ship scaled by 1/10 (soft iron and permanent magnetism): every coefficient and δ shrink ten
    // times, so a second-order difference shrinks a hundred times (third-order terms: ±1 % at c ≈ 0.5°).
    const EarthField f{18000, 45000};
    auto ship = [&](double s) {
        PoissonShip p;
        p.a = 0.008 * s, p.b = 0.003 * s, p.d = -0.004 * s, p.e = -0.006 * s;
        p.P = 0.0087 * s * p.lambda() * f.H, p.Q = -0.006 * s * p.lambda() * f.H;
        return p;
    };
    for (double kk : {20.0, 110.0, 200.0, 290.0}) {
        const auto big = small_angle_diff(ship(1.0), ship(1.0), f, kk);
        const auto small = small_angle_diff(ship(0.1), ship(0.1), f, kk);
        const double rb = std::hypot(big.dB, big.dC), rs = std::hypot(small.dB, small.dC);
        ASSERT_GT(rs, 0.0) << kk;
        EXPECT_GT(rb / rs, 85.0) << "KK " << kk << ": " << rb << " vs " << rs;
        EXPECT_LT(rb / rs, 118.0) << "KK " << kk << ": " << rb << " vs " << rs;
    }
}

TEST(SmallAngle, LargeDriftMakesTheSmallAngleFormulasFailAndWarns) {
    // The study's ship; its B moves by +15° and C by −10° (a heavy storm): δ reaches 20°.
    const PoissonShip ship{-0.055, 0.004, 0.010, 0.012, -0.095, -0.006, -200, -100};
    const EarthField f{17500, 46000};
    PoissonShip drifted = ship;
    drifted.P += deg_to_rad(15) * ship.lambda() * f.H;
    drifted.Q -= deg_to_rad(10) * ship.lambda() * f.H;
    const CompassTable table{ship.coefficients(f), ship.lambda()};
    int failing = 0;
    for (int kk = 0; kk < 360; kk += 45) {
        const auto h = binnacle::on_compass_course(drifted, f, deg_to_rad(kk));
        const binnacle::SingleCourseObservation obs{double(kk), rad_to_deg(h.deviation_rad), h.hk_ratio};
        const auto s = binnacle::actualize(table, obs);
        EXPECT_NEAR(s.B, drifted.coefficients(f).B, 1e-9) << kk;  // the exact one still exact
        const double diff = rad_to_deg(std::max(std::fabs(s.B - s.B_simplified), std::fabs(s.C - s.C_simplified)));
        const auto w = binnacle::actualize_warnings(s, obs, {});
        EXPECT_EQ(has_warning(w, "small-angle"), diff > 0.1) << kk << ": diff " << diff;
        if (diff > 0.1) ++failing;
    }
    // On 045° the difference is large (several tenths of a degree and more).
    const auto h = binnacle::on_compass_course(drifted, f, deg_to_rad(45));
    const binnacle::SingleCourseObservation obs{45, rad_to_deg(h.deviation_rad), h.hk_ratio};
    const auto s = binnacle::actualize(table, obs);
    EXPECT_GT(rad_to_deg(std::fabs(s.B - s.B_simplified)) + rad_to_deg(std::fabs(s.C - s.C_simplified)), 0.1);
    EXPECT_TRUE(has_warning(binnacle::actualize_warnings(s, obs, {}), "small-angle"));
    EXPECT_GE(failing, 6) << "a 15° drift should defeat the small-angle formulas on most courses";
}

TEST(SmallAngle, SmallDriftRaisesNoSmallAngleWarning) {
    const PoissonShip ship{-0.01, 0.002, 0, 0.003, -0.012, 0, 50, -30};
    const EarthField f{18000, 45000};
    PoissonShip drifted = ship;
    drifted.P += 60;
    const CompassTable table{ship.coefficients(f), ship.lambda()};
    const auto h = binnacle::on_compass_course(drifted, f, deg_to_rad(135));
    const binnacle::SingleCourseObservation obs{135, rad_to_deg(h.deviation_rad), h.hk_ratio};
    const auto s = binnacle::actualize(table, obs);
    ASSERT_LT(rad_to_deg(std::fabs(s.B - s.B_simplified)), 0.1);
    EXPECT_FALSE(has_warning(binnacle::actualize_warnings(s, obs, {}), "small-angle"));
    // ... unless the user's limit is tighter than the difference.
    binnacle::ActualizeContext strict;
    strict.small_angle_limit_deg = 1e-9;
    EXPECT_TRUE(has_warning(binnacle::actualize_warnings(s, obs, strict), "small-angle"));
}

// Erratum E2: the seed's eq. (11) prints "ΔB = (δ − A + E) sin KK + [H_k/λH − 1 − D] cos KK". On a ship
// whose B and C have not moved since the table, the real correction ΔB = B_T − B is 0, but that expression
// evaluates to B_T itself: it is B, not ΔB.
TEST(Errata, SeedEq11GivesBNotDeltaB) {
    const EarthField f{18000, 45000};
    PoissonShip ship;  // B_T = 3°, C_T = −2°, small soft iron
    ship.a = -0.02, ship.b = 0.003, ship.d = 0.005, ship.e = -0.03;
    ship.P = deg_to_rad(3.0) * ship.lambda() * f.H;
    ship.Q = deg_to_rad(-2.0) * ship.lambda() * f.H;
    const CompassTable table{ship.coefficients(f), ship.lambda()};
    ASSERT_NEAR(rad_to_deg(table.coefficients.B), 3.0, 1e-12);
    for (int kk = 0; kk < 360; kk += 30) {
        const auto h = binnacle::on_compass_course(ship, f, deg_to_rad(kk));  // the ORIGINAL ship: no drift
        const auto s = binnacle::actualize(table, {double(kk), rad_to_deg(h.deviation_rad), h.hk_ratio});
        EXPECT_NEAR(s.dB, 0.0, 1e-12) << kk;
        EXPECT_NEAR(s.dC, 0.0, 1e-12) << kk;
        // The printed "ΔB" of eq. (11) is B_simplified: it is B_T = 3° (to second order), not 0.
        // (Second order: δ reaches 3.6° here, so the small-angle values are off by up to about 0.15°.)
        EXPECT_NEAR(rad_to_deg(s.B_simplified), 3.0, 0.25) << kk;
        EXPECT_NEAR(rad_to_deg(s.C_simplified), -2.0, 0.25) << kk;
        EXPECT_GT(std::fabs(s.B_simplified - s.dB), deg_to_rad(2.9)) << kk;
    }
}

}  // namespace
