// binnacle/sea/bearing.hpp -- deviation from terrestrial bearings: a leading line (two charted marks in
// transit), a charted object or an AIS target from own position; true bearings on the WGS84 ellipsoid
// with GeographicLib's geodesics (Karney 2013). docs/observations.md, "Bearings and leading lines".
//
// Degrees at this edge: latitudes north positive, longitudes east positive, azimuths clockwise from true
// north in [0, 360), deviation and variation easterly positive, distances in metres.
//
//   compass error = true bearing − compass bearing,   deviation = compass error − variation
//
// (both wrapped to (−180, 180]).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "binnacle/core/geo_position.hpp"

namespace binnacle {

/// The position as a navigator writes it, degrees and minutes to 0.1': "54°24.0'N 018°42.0'E" (the
/// longitude reduced to [−180, 180)).
std::string format_position(const GeoPosition& p);

/// The geodesic between two points on WGS84 (GeographicLib::Geodesic::WGS84().Inverse).
struct Geodesic {
    double azimuth_deg = 0;      ///< forward azimuth at the first point, [0, 360)
    double end_azimuth_deg = 0;  ///< forward azimuth at the second point (the direction of travel there), [0, 360)
    double distance_m = 0;       ///< length of the geodesic, metres
};

/// The geodesic from `from` to `to`. Throws InputError (field "latitude"/"longitude") for a latitude
/// outside [−90, 90] or a non-finite value, and for coincident points (no direction).
Geodesic geodesic_inverse(const GeoPosition& from, const GeoPosition& to);

/// The point `distance_m` from `from` along the geodesic leaving it at `azimuth_deg`, and the forward
/// azimuth there (GeographicLib::Geodesic::WGS84().Direct). Throws InputError for non-finite input.
struct GeodesicPoint {
    GeoPosition position;
    double azimuth_deg = 0;  ///< forward azimuth at the point reached, [0, 360)
};
GeodesicPoint geodesic_direct(const GeoPosition& from, double azimuth_deg, double distance_m);

/// The standard errors (1σ) that go into a bearing observation's stated uncertainty.
struct BearingErrors {
    double compass_bearing_deg = 0.5;   ///< taking the bearing (azimuth circle or pelorus on the compass)
    double variation_deg = 0;           ///< of the variation used (e.g. WMM's 0.3–0.5°; 0 when exact)
    double own_position_m = 10;         ///< own position (GNSS ~10 m; 0 for a leading line without position)
    double object_position_m = 5;       ///< the charted object's or AIS target's position
};

/// One terrestrial bearing observation reduced to deviation.
struct BearingObservation {
    double true_bearing_deg = 0;      ///< at the observer, [0, 360)
    double distance_m = 0;            ///< to the object (to the front mark of a leading line; 0 when unknown)
    double compass_bearing_deg = 0;   ///< as taken, [0, 360)
    double variation_deg = 0;
    double compass_error_deg = 0;     ///< true − compass, (−180, 180]
    double deviation_deg = 0;         ///< compass error − variation, (−180, 180]
    double m_true_bearing_deg = 0;    ///< standard error of the true bearing from the position errors
    double m_deviation_deg = 0;       ///< standard error of the deviation: √(m_true² + m_compass² + m_var²)
    std::vector<std::string> warnings;  ///< e.g. object too close for the position errors, marks too close
};

/// Deviation from a compass bearing of a charted object or an AIS target's reported position, taken from
/// own position. The true bearing is the geodesic azimuth at own position; its standard error is the
/// angle subtended by the combined position errors, atan(√(m_own² + m_obj²) / distance). Warns when
/// that exceeds 0.5° (the object is too close for the positions) and when the object is beyond 30 km
/// (hard to identify; check the chart's datum). Throws InputError for an invalid position, coincident
/// positions or a non-finite bearing or variation.
BearingObservation observe_bearing(const GeoPosition& own, const GeoPosition& object, double compass_bearing_deg,
                                   double variation_deg, const BearingErrors& errors = {});

/// Deviation from a compass bearing of a leading line (the front and rear marks seen in transit). The
/// line's true bearing is the direction from the front mark away from the observer towards the rear mark,
/// i.e. the azimuth at `front` of the geodesic front → rear; it needs no own position. With `own` the
/// line is followed back from the front mark to the observer's distance and its azimuth there is used
/// (the convergence of the meridians over that distance: small, but applied),
/// and the observer's offset from the line is checked: a warning when own position is more than
/// max(3·own_position_m, 50 m) off the line (not in transit, or a wrong position) or not on the observer's
/// side of the front mark. The standard error of the line's direction is atan(√2·m_obj / separation of
/// the marks); warns when the marks are closer than 1/10 of the distance to the front mark (a weak line)
/// when that distance is known. Throws InputError for invalid or coincident marks.
BearingObservation observe_leading_line(const GeoPosition& front, const GeoPosition& rear, double compass_bearing_deg,
                                        double variation_deg, const BearingErrors& errors = {},
                                        const std::optional<GeoPosition>& own = std::nullopt);

}  // namespace binnacle
