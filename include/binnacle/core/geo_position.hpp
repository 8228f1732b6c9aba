// binnacle/core/geo_position.hpp -- a position on the WGS84 ellipsoid, degrees.
//
// A vocabulary type shared by the sea observations (bearings, the Earth's field, the voyage forecast) and
// the simulated voyage.
#pragma once

namespace binnacle {

/// A position on WGS84, degrees.
struct GeoPosition {
    double lat_deg = 0;  ///< geodetic latitude, [−90, 90]
    double lon_deg = 0;  ///< longitude, any finite value (reduced to [−180, 180))
};

}  // namespace binnacle
