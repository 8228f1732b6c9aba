// The example ship of examples/ship.json as the single-course suites build it, and the field it sails in.
#pragma once

#include "binnacle/core/earth_field.hpp"
#include "binnacle/ship/simulator.hpp"

namespace binnacle::testing {

/// Poisson's a…f and P, Q (nT) of examples/ship.json.
inline const PoissonShip kShip{-0.055, 0.004, 0.010, 0.012, -0.095, -0.006, -200, -100};
/// H, Z (nT) of the example's place.
inline const EarthField kField{17500, 46000};

}  // namespace binnacle::testing
