// binnacle/core/compass_table.hpp -- what the last full adjustment left for the single-course method: the
// exact coefficients A..E of the table and the shielding factor λ (the seed's "constant" A, D, E, λ; its B_T,
// C_T are this table's B and C).
//
// A vocabulary type shared by the single-course method, the monitor, the magnetic latitude and the pictures.
#pragma once

#include "binnacle/core/coefficients.hpp"

namespace binnacle {

/// What the last full adjustment left: the table's exact coefficients (its B and C are B_T and C_T) and λ.
struct CompassTable {
    Coefficients coefficients;  ///< exact, dimensionless
    double lambda = 1;          ///< shielding factor, dimensionless, > 0
};

}  // namespace binnacle
