// The ship file of `binnacle simulate` and `binnacle adjust --simulate`: Poisson's parameters (or
// coefficients and λ) and the Earth's field, as JSON (README, "simulate").
#pragma once

#include <string>

#include "binnacle/ship/heel.hpp"

namespace binnacle::cli {

/// Reads the ship file `name` ("-" for stdin): {a..f (dimensionless), P, Q (nT)} or {coefficients {A..E}
/// (degrees), lambda}, with optional g, h, k (dimensionless), R (nT) of the vertical equation (0 when
/// absent) and H, Z (nT), which set `field` unless the command line gave them (H_given, Z_given). Unknown
/// keys, non-numbers and non-finite values are refused (InputError naming the file and the key).
PoissonShip3D read_ship(const std::string& name, EarthField& field, bool H_given, bool Z_given);

}  // namespace binnacle::cli
