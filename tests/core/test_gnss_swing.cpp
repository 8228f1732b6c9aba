// The velocity-circle swing (core/gnss_swing.hpp) against the Poisson simulator: ships steered on compass
// courses in a current, their GNSS velocity sampled with noise and yaw (simulation/gnss_legs.hpp).
#include <cmath>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "binnacle/core/angle.hpp"
#include "binnacle/core/error.hpp"
#include "binnacle/core/gnss_swing.hpp"
#include "binnacle/simulation/gnss_legs.hpp"

namespace gnss_swing_test {

using namespace binnacle;

std::vector<GnssLeg> legs_of(const std::vector<SimulatedGnssLeg>& sim) {
    std::vector<GnssLeg> out;
    for (const auto& s : sim) out.push_back(s.leg);
    return out;
}

GnssSwingScenario example() {
    GnssSwingScenario s;
    s.ship = PoissonShip{0.05, -0.01, 0.02, 0.03, -0.04, 0.01, 2500, -1800};
    s.variation_deg = 4.5;
    s.speed_kn = 6.0;
    s.current_set_deg = 70;
    s.current_drift_kn = 0.8;
    return s;
}

double deg(double rad) { return rad_to_deg(rad); }

TEST(GnssSwing, WithoutNoiseItRecoversTheShipAndTheCurrentExactly) {
    GnssSwingScenario s = example();
    s.velocity_noise_kn = 0;
    s.yaw_amplitude_deg = 0;
    const auto sim = simulate_gnss_legs(s);
    GnssSwingOptions o;
    o.variation_deg = s.variation_deg;
    const GnssSwing r = gnss_swing(legs_of(sim), o);
    const Coefficients truth = s.ship.coefficients(s.field);
    EXPECT_NEAR(deg(r.swing.coefficients.A), deg(truth.A), 1e-7);
    EXPECT_NEAR(deg(r.swing.coefficients.B), deg(truth.B), 1e-7);
    EXPECT_NEAR(deg(r.swing.coefficients.C), deg(truth.C), 1e-7);
    EXPECT_NEAR(deg(r.swing.coefficients.D), deg(truth.D), 1e-7);
    EXPECT_NEAR(deg(r.swing.coefficients.E), deg(truth.E), 1e-7);
    EXPECT_NEAR(r.current.set_deg, 70.0, 1e-6);
    EXPECT_NEAR(r.current.drift_kn, 0.8, 1e-8);
    EXPECT_NEAR(r.speed_kn, 6.0, 1e-8);
    for (std::size_t i = 0; i < sim.size(); ++i) {
        EXPECT_NEAR(r.legs[i].deviation_deg, sim[i].deviation_deg, 1e-7);
        EXPECT_NEAR(r.legs[i].true_heading_deg, sim[i].true_heading_deg, 1e-7);
    }
}

}  // namespace gnss_swing_test
