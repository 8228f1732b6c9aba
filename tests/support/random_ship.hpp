// Test support: random Poisson ships for the property tests (one generator, used by every suite).
#pragma once

#include <random>

#include "binnacle/core/angle.hpp"
#include "binnacle/ship/simulator.hpp"

namespace binnacle::testing {

struct Scenario {
    PoissonShip ship;
    EarthField field;
};

/// A random ship: a..f uniform in ±soft, H in 10000–35000 nT, Z in ±60000 nT, and P, Q chosen so that the
/// semicircular coefficients (P + cZ)/λH and (Q + fZ)/λH are uniform in ±bc_deg degrees.
inline Scenario random_scenario(std::mt19937_64& rng, double soft = 0.15, double bc_deg = 20.0) {
    std::uniform_real_distribution<double> u(-1.0, 1.0), uh(10000.0, 35000.0);
    Scenario s;
    s.ship = {soft * u(rng), soft * u(rng), soft * u(rng), soft * u(rng), soft * u(rng), soft * u(rng), 0, 0};
    s.field.H = uh(rng);
    s.field.Z = 60000.0 * u(rng);
    const double lh = s.ship.lambda() * s.field.H;
    s.ship.P = lh * deg_to_rad(bc_deg * u(rng)) - s.ship.c * s.field.Z;
    s.ship.Q = lh * deg_to_rad(bc_deg * u(rng)) - s.ship.f * s.field.Z;
    return s;
}

}  // namespace binnacle::testing
