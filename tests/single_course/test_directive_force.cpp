// H_k/H from a deflector, from periods of oscillation, from intensities: against the simulator's H_k/H
// and against standard errors computed by hand.
#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "binnacle/core/angle.hpp"
#include "binnacle/single_course/directive_force.hpp"
#include "binnacle/core/error.hpp"
#include "binnacle/ship/simulator.hpp"
#include "example_ship.hpp"

namespace {

using binnacle::deg_to_rad;
using binnacle::InputError;

using binnacle::testing::kField;
using binnacle::testing::kShip;

/// H_k (nT) of the example ship on a compass course, from the simulator.
double hk_nT(double kk_deg) { return binnacle::on_compass_course(kShip, kField, deg_to_rad(kk_deg)).hk_ratio * kField.H; }

TEST(DirectiveForce, DeflectorReadingsProportionalToForce) {
    // A deflector's scale reads k·(force): ashore k·H, aboard k·H_k.
    for (double kk : {0.0, 45.0, 130.0, 250.0}) {
        const double Hk = hk_nT(kk), k = 96.0 / kField.H;
        const std::vector<double> ashore{k * kField.H, k * kField.H * (1 + 1e-3), k * kField.H * (1 - 1e-3)};
        const std::vector<double> aboard{k * Hk * (1 + 2e-3), k * Hk * (1 - 2e-3)};
        const auto r = binnacle::ratio_from_deflector(ashore, aboard);
        EXPECT_NEAR(r.ratio, Hk / kField.H, 1e-12) << kk;
        EXPECT_EQ(r.method, "deflector");
        EXPECT_FALSE(r.detail.empty());
    }
}

TEST(DirectiveForce, DeflectorUncertaintyByHand) {
    // Ashore 96.0, 96.2 (mean 96.1, s = 0.141421, s/√2 = 0.1); aboard 91.3, 91.5 (mean 91.4, s/√2 = 0.1).
    // One reading ±0.2: 0.2/√2 = 0.141421 > 0.1, so the stated error rules: m_H = 0.141421/96.1 =
    // 0.0014716062043, m_Hk = 0.141421/91.4 = 0.0015472796087; ratio 91.4/96.1 = 0.95109261186264.
    const std::vector<double> ashore{96.0, 96.2}, aboard{91.3, 91.5};
    const auto r = binnacle::ratio_from_deflector(ashore, aboard, 0.2);
    EXPECT_NEAR(r.ratio, 0.9510926118626432, 1e-13);
    EXPECT_NEAR(r.m_h_rel, 0.0014716062043424506, 1e-13);
    EXPECT_NEAR(r.m_hk_rel, 0.0015472796087232987, 1e-13);
    EXPECT_NEAR(r.m_ratio_rel(), std::hypot(0.0014716062043424506, 0.0015472796087232987), 1e-13);
    // Without a stated error the scatter alone: 0.1/96.1 and 0.1/91.4.
    const auto s = binnacle::ratio_from_deflector(ashore, aboard);
    EXPECT_NEAR(s.m_h_rel, 0.1 / 96.1, 1e-12);
    EXPECT_NEAR(s.m_hk_rel, 0.1 / 91.4, 1e-12);
    // One reading each and no stated error: no uncertainty known.
    const std::vector<double> one{96.1}, two{91.4};
    const auto u = binnacle::ratio_from_deflector(one, two);
    EXPECT_EQ(u.m_h_rel, 0.0);
    EXPECT_EQ(u.m_hk_rel, 0.0);
}

TEST(DirectiveForce, PeriodsFollowTheSquareLaw) {
    // T = 2π√(I/(mH)) = c/√H: ashore c/√H, aboard c/√H_k, so (T_ashore/T_aboard)² = H_k/H.
    const double c = 12.0 * std::sqrt(kField.H);  // a card swinging in 12 s ashore
    for (double kk : {10.0, 90.0, 200.0, 315.0}) {
        const double Hk = hk_nT(kk);
        const std::vector<double> ashore{c / std::sqrt(kField.H)}, aboard{c / std::sqrt(Hk)};
        const auto r = binnacle::ratio_from_periods(ashore, aboard);
        EXPECT_NEAR(r.ratio, Hk / kField.H, 1e-12) << kk;
        EXPECT_EQ(r.method, "periods");
    }
}

TEST(DirectiveForce, PeriodsUncertaintyByHand) {
    // Ashore 12.10, 12.14, 12.08 s: mean 12.106667, s = 0.030551, s/√3 = 0.0176383;
    // aboard 12.61, 12.55, 12.60 s: mean 12.586667, s/√3 = 0.0185592.
    // The force goes as 1/T², so its relative error is twice the period's:
    //   m_H = 2·0.0176383/12.106667 = 0.0029138230, m_Hk = 2·0.0185592/12.586667 = 0.0029490277;
    // ratio (12.106667/12.586667)² = 0.92518313703.
    const std::vector<double> ashore{12.10, 12.14, 12.08}, aboard{12.61, 12.55, 12.60};
    const auto r = binnacle::ratio_from_periods(ashore, aboard);
    EXPECT_NEAR(r.ratio, 0.9251831370295894, 1e-12);
    EXPECT_NEAR(r.m_h_rel, 0.0029138230298068482, 1e-12);
    EXPECT_NEAR(r.m_hk_rel, 0.0029490277345497373, 1e-12);
    // A stated error of one period of 0.05 s: 0.05/√3 = 0.0288675 exceeds both scatters:
    // m_H = 2·0.0288675/12.106667 = 0.0047688624, m_Hk = 2·0.0288675/12.586667 = 0.0045869970.
    const auto m = binnacle::ratio_from_periods(ashore, aboard, 0.05);
    EXPECT_NEAR(m.m_h_rel, 0.004768862355641182, 1e-12);
    EXPECT_NEAR(m.m_hk_rel, 0.004586998960722663, 1e-12);
}

TEST(DirectiveForce, Intensities) {
    const double Hk = hk_nT(75);
    const auto r = binnacle::ratio_from_intensities(Hk, kField.H, 50, 100);
    EXPECT_NEAR(r.ratio, Hk / kField.H, 1e-14);
    EXPECT_NEAR(r.m_hk_rel, 50 / Hk, 1e-15);
    EXPECT_NEAR(r.m_h_rel, 100 / kField.H, 1e-15);
    EXPECT_EQ(r.method, "magnetometer");
    // 16150 nT over 17500 nT, by hand: 0.92285714285714.
    EXPECT_NEAR(binnacle::ratio_from_intensities(16150, 17500).ratio, 0.9228571428571428, 1e-15);
}

TEST(DirectiveForce, PlainRatio) {
    const auto r = binnacle::ratio_from_value(0.951, 0.01, 0.02);
    EXPECT_EQ(r.ratio, 0.951);
    EXPECT_EQ(r.m_hk_rel, 0.01);
    EXPECT_EQ(r.m_h_rel, 0.02);
    EXPECT_NEAR(r.m_ratio_rel(), std::sqrt(0.0005), 1e-15);
    EXPECT_EQ(r.method, "ratio");
}

TEST(DirectiveForceHostile, EmptyZeroNegativeNaN) {
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    const std::vector<double> good{96.0, 96.2}, empty{};
    for (const std::vector<double>& bad : std::vector<std::vector<double>>{empty, {0.0}, {-96.0}, {96.0, nan}, {inf}}) {
        EXPECT_THROW((void)binnacle::ratio_from_deflector(bad, good), InputError);
        EXPECT_THROW((void)binnacle::ratio_from_deflector(good, bad), InputError);
        EXPECT_THROW((void)binnacle::ratio_from_periods(bad, good), InputError);
        EXPECT_THROW((void)binnacle::ratio_from_periods(good, bad), InputError);
    }
    for (double m : {-0.1, nan, inf}) {
        EXPECT_THROW((void)binnacle::ratio_from_deflector(good, good, m), InputError) << m;
        EXPECT_THROW((void)binnacle::ratio_from_periods(good, good, m), InputError) << m;
    }
    for (double v : {0.0, -1.0, nan, inf}) {
        EXPECT_THROW((void)binnacle::ratio_from_intensities(v, 17500), InputError) << v;
        EXPECT_THROW((void)binnacle::ratio_from_intensities(16000, v), InputError) << v;
        EXPECT_THROW((void)binnacle::ratio_from_value(v), InputError) << v;
    }
    for (double m : {-1.0, nan}) {
        EXPECT_THROW((void)binnacle::ratio_from_intensities(16000, 17500, m, 0), InputError) << m;
        EXPECT_THROW((void)binnacle::ratio_from_intensities(16000, 17500, 0, m), InputError) << m;
        EXPECT_THROW((void)binnacle::ratio_from_value(0.95, m, 0), InputError) << m;
        EXPECT_THROW((void)binnacle::ratio_from_value(0.95, 0, m), InputError) << m;
    }
}

}  // namespace
