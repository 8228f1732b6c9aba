// binnacle/core/earth_field.hpp -- the Earth's magnetic field at the ship, as the ship's physics sees it.
//
// A vocabulary type shared by the ship's physics (ship/), the magnetic latitude (sea/latitude.hpp) and the
// simulations: the horizontal intensity H and the vertical intensity Z, both in nT (docs/model.md §2).
#pragma once

namespace binnacle {

/// The Earth's field at the ship, nT.
struct EarthField {
    double H = 18000.0;  ///< horizontal intensity, nT, > 0
    double Z = 45000.0;  ///< vertical intensity, nT, positive downward (northern magnetic hemisphere)
};

}  // namespace binnacle
