// Deviation from terrestrial bearings: a charted object or AIS target from own position, and a leading
// line (two charted marks in transit). docs/observations.md, "Bearings and leading lines".
//
// True bearings are geodesic azimuths on the WGS84 ellipsoid (a = 6378137 m, f = 1/298.257223563)
// from GeographicLib's Geodesic class: C. F. F. Karney, "Algorithms for geodesics", J. Geodesy 87,
// 43–55 (2013), doi:10.1007/s00190-012-0578-z; accurate to about 15 nm in position and round-off in
// azimuth for WGS84. Degrees at this edge (latitude north, longitude east, azimuths clockwise from true
// north in [0, 360)), metres for distances.
//
//   compass error Δk = true bearing − compass bearing        (wrapped to (−180, 180], easterly positive)
//   deviation     δ  = Δk − variation                        (docs/conventions.md: IK = KK + δ + d)
#include "binnacle/sea/bearing.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>
#include <GeographicLib/Geodesic.hpp>

#include "binnacle/core/angle.hpp"
#include "binnacle/core/error.hpp"
#include "observation_checks.hpp"

namespace binnacle {

namespace {

/// Above this standard error of the true bearing (degrees) an object is too close for the positions.
constexpr double kMaxTrueBearingError = 0.5;
/// Beyond this distance (metres) an object is hard to identify and the chart's datum matters.
constexpr double kFarObject = 30000.0;
/// The largest distance accepted for geodesic_direct, metres (25 times round the Earth; anything larger
/// is a typing error, and GeographicLib's series lose accuracy far beyond one circuit).
constexpr double kMaxDirectDistance = 1.0e9;
constexpr double kMetresPerNauticalMile = 1852.0;

const GeographicLib::Geodesic& wgs84() { return GeographicLib::Geodesic::WGS84(); }

/// `who` names the point in messages ("the front mark's", "own position's"); field "latitude"/"longitude".
void check_position(const GeoPosition& p, const std::string& who) {
    if (!std::isfinite(p.lat_deg))
        throw InputError(fmt::format("{} latitude {} is not a finite number of degrees", who, p.lat_deg), {}, 0,
                         "latitude");
    if (std::abs(p.lat_deg) > 90.0)
        throw InputError(fmt::format("{} latitude {}° is outside −90…90°", who, p.lat_deg), {}, 0, "latitude");
    if (!std::isfinite(p.lon_deg))
        throw InputError(fmt::format("{} longitude {} is not a finite number of degrees", who, p.lon_deg), {}, 0,
                         "longitude");
}

/// A longitude reduced to [−180, 180). std::remainder is exact, giving [−180, 180]; +180 becomes −180.
double reduce_longitude(double lon_deg) {
    double r = std::remainder(lon_deg, 360.0);
    if (r >= 180.0) r -= 360.0;
    return r == 0.0 ? 0.0 : r;  // no −0
}

void check_errors(const BearingErrors& e) {
    detail::check_sigma(e.compass_bearing_deg, "the compass bearing", "compass bearing");
    detail::check_sigma(e.variation_deg, "the variation", "variation");
    detail::check_sigma(e.own_position_m, "own position", "own position");
    detail::check_sigma(e.object_position_m, "the object's position", "object position");
}

/// "850 m" below 10 km, "12.3 km (6.6 nmi)" above: distances as a navigator reads them.
std::string spoken_distance(double m) {
    if (m < 10000.0) return fmt::format("{:.0f} m", m);
    return fmt::format("{:.1f} km ({:.1f} nmi)", m / 1000.0, m / kMetresPerNauticalMile);
}

/// Fills the compass error and the deviation from the true and the compass bearing.
void reduce(BearingObservation& ob, double compass_bearing_deg, double variation_deg, const BearingErrors& e) {
    ob.compass_bearing_deg = compass_bearing_deg;
    ob.variation_deg = variation_deg;
    ob.compass_error_deg = wrap_180(ob.true_bearing_deg - compass_bearing_deg);
    ob.deviation_deg = wrap_180(ob.compass_error_deg - variation_deg);
    // Independent errors add in quadrature: δ = T − C − d, so m_δ² = m_T² + m_C² + m_d².
    ob.m_deviation_deg = std::sqrt(ob.m_true_bearing_deg * ob.m_true_bearing_deg +
                                   e.compass_bearing_deg * e.compass_bearing_deg +
                                   e.variation_deg * e.variation_deg);
}

}  // namespace

Geodesic geodesic_inverse(const GeoPosition& from, const GeoPosition& to) {
    check_position(from, "the first point's");
    check_position(to, "the second point's");
    double s12 = 0, azi1 = 0, azi2 = 0;
    // Geodesic::Inverse: s12 in metres, azi1/azi2 the forward azimuths at the two ends in [−180, 180].
    wgs84().Inverse(from.lat_deg, from.lon_deg, to.lat_deg, to.lon_deg, s12, azi1, azi2);
    if (!(s12 > 0.0))
        throw InputError(
            fmt::format("the positions {:.6f}°, {:.6f}° and {:.6f}°, {:.6f}° coincide: there is no direction "
                        "between them",
                        from.lat_deg, reduce_longitude(from.lon_deg), to.lat_deg, reduce_longitude(to.lon_deg)));
    Geodesic g;
    g.azimuth_deg = wrap_360(azi1);
    g.end_azimuth_deg = wrap_360(azi2);
    g.distance_m = s12;
    return g;
}

GeodesicPoint geodesic_direct(const GeoPosition& from, double azimuth_deg, double distance_m) {
    check_position(from, "the starting point's");
    if (!std::isfinite(azimuth_deg))
        throw InputError(fmt::format("azimuth {} is not a finite number of degrees", azimuth_deg), {}, 0, "azimuth");
    if (!std::isfinite(distance_m) || std::abs(distance_m) > kMaxDirectDistance)
        throw InputError(fmt::format("distance {} m is not a finite distance up to 10⁹ m", distance_m), {}, 0,
                         "distance");
    double lat2 = 0, lon2 = 0, azi2 = 0;
    // Geodesic::Direct: a negative distance follows the geodesic backwards; azi2 is still the forward
    // azimuth (the direction of increasing distance) at the point reached.
    wgs84().Direct(from.lat_deg, from.lon_deg, azimuth_deg, distance_m, lat2, lon2, azi2);
    GeodesicPoint p;
    p.position.lat_deg = lat2;
    p.position.lon_deg = reduce_longitude(lon2);
    p.azimuth_deg = wrap_360(azi2);
    return p;
}

BearingObservation observe_bearing(const GeoPosition& own, const GeoPosition& object, double compass_bearing_deg,
                                   double variation_deg, const BearingErrors& errors) {
    check_position(own, "own position's");
    check_position(object, "the object's");
    const double compass = detail::checked_direction(compass_bearing_deg, "compass bearing");
    detail::check_variation(variation_deg);
    check_errors(errors);

    double s12 = 0, azi1 = 0, azi2 = 0;
    wgs84().Inverse(own.lat_deg, own.lon_deg, object.lat_deg, object.lon_deg, s12, azi1, azi2);
    if (!(s12 > 0.0))
        throw InputError("own position and the object's position coincide: there is no bearing to take", {}, 0,
                         "own position");

    BearingObservation ob;
    ob.true_bearing_deg = wrap_360(azi1);
    ob.distance_m = s12;
    // The position errors m_own and m_obj (1σ, metres, independent, isotropic) displace the object
    // relative to the observer by √(m_own² + m_obj²) across the line of sight; seen from distance s12 that
    // subtends atan(√(m_own² + m_obj²) / s12).
    const double m_pos = std::hypot(errors.own_position_m, errors.object_position_m);
    ob.m_true_bearing_deg = rad_to_deg(std::atan(m_pos / s12));
    reduce(ob, compass, variation_deg, errors);

    if (ob.m_true_bearing_deg > kMaxTrueBearingError)
        ob.warnings.push_back(fmt::format(
            "the object is only {} away: with own position good to {:.0f} m and the object's to {:.0f} m the true "
            "bearing is uncertain by ±{:.2f}° (more than {:.1f}°); take a bearing of a more distant object",
            spoken_distance(s12), errors.own_position_m, errors.object_position_m, ob.m_true_bearing_deg,
            kMaxTrueBearingError));
    if (s12 > kFarObject)
        ob.warnings.push_back(fmt::format(
            "the object is {} away (beyond {:.0f} km): make sure it is the charted object, and that the chart "
            "and own position use the same datum (WGS84)",
            spoken_distance(s12), kFarObject / 1000.0));
    return ob;
}

BearingObservation observe_leading_line(const GeoPosition& front, const GeoPosition& rear, double compass_bearing_deg,
                                        double variation_deg, const BearingErrors& errors,
                                        const std::optional<GeoPosition>& own) {
    check_position(front, "the front mark's");
    check_position(rear, "the rear mark's");
    if (own) check_position(*own, "own position's");
    const double compass = detail::checked_direction(compass_bearing_deg, "compass bearing");
    detail::check_variation(variation_deg);
    check_errors(errors);

    // The line: the geodesic front → rear. Seen in transit, the observer, the front and the rear mark lie
    // on it in that order, so the bearing of the transit is the line's forward azimuth.
    double sep = 0, line_azi = 0, rear_azi = 0;
    wgs84().Inverse(front.lat_deg, front.lon_deg, rear.lat_deg, rear.lon_deg, sep, line_azi, rear_azi);
    if (!(sep > 0.0))
        throw InputError("the front and the rear mark are at the same position: they make no leading line", {}, 0,
                         "rear mark");

    BearingObservation ob;
    ob.true_bearing_deg = wrap_360(line_azi);
    // Each mark's charted position is off by m_obj (1σ) in any direction; the component across the line
    // of the difference of two independent errors has standard error √2·m_obj, which turns the line by
    // atan(√2·m_obj / separation).
    ob.m_true_bearing_deg = rad_to_deg(std::atan(std::numbers::sqrt2 * errors.object_position_m / sep));

    if (own) {
        // Own position as seen from the front mark: distance d and azimuth β (Geodesic::Inverse).
        double d = 0, to_own = 0, at_own = 0;
        wgs84().Inverse(front.lat_deg, front.lon_deg, own->lat_deg, own->lon_deg, d, to_own, at_own);
        if (!(d > 0.0))
            throw InputError("own position is on the front mark: the leading line has no bearing there", {}, 0,
                             "own position");
        ob.distance_m = d;
        // Follow the line back (a negative distance along the geodesic front → rear) to the observer's
        // distance from the front mark; the forward azimuth there is the bearing of the marks from that
        // point. It differs from the azimuth at the front mark by the convergence of the meridians over
        // d, ≈ Δλ·sin φ (on the ellipsoid exactly Clairaut's cos β sin α = const, β the reduced latitude).
        double lat_p = 0, lon_p = 0, azi_p = 0;
        wgs84().Direct(front.lat_deg, front.lon_deg, line_azi, -d, lat_p, lon_p, azi_p);
        ob.true_bearing_deg = wrap_360(azi_p);

        // The angle θ at the front mark between the line extended seaward (azimuth line_azi + 180°) and the
        // direction to own position. |θ| > 90°: own position is on the rear mark's side of the front mark.
        // Otherwise the offset from the line is d·sin θ (plane approximation at the front mark: the error
        // is of order d³/R², below a millimetre for d < 50 km, and only used for a warning).
        const double theta = wrap_180(to_own - (line_azi + 180.0));
        if (std::abs(theta) > 90.0) {
            ob.warnings.push_back(fmt::format(
                "own position is not seaward of the front mark (it is {} from it, {:.0f}° off the line "
                "extended seaward): in transit the front mark is between you and the rear mark; check the "
                "marks and the position",
                spoken_distance(d), std::abs(theta)));
        } else {
            const double offset = d * std::sin(deg_to_rad(std::abs(theta)));
            const double allowed = std::max(3.0 * errors.own_position_m, 50.0);
            if (offset > allowed)
                ob.warnings.push_back(fmt::format(
                    "own position is {:.0f} m off the leading line (more than {:.0f} m): the marks are not in "
                    "transit from there, or the position is wrong; check before using this bearing",
                    offset, allowed));
        }
        if (sep < d / 10.0)
            ob.warnings.push_back(fmt::format(
                "the marks are only {} apart, less than 1/10 of your {} from the front mark: a weak transit, "
                "hard to judge exactly; prefer marks further apart or come closer",
                spoken_distance(sep), spoken_distance(d)));
    }
    reduce(ob, compass, variation_deg, errors);
    return ob;
}

namespace {
std::string latlon_text(double v, char pos, char neg, int width) {
    const double a = std::abs(v);
    double deg = std::floor(a);
    double min = (a - deg) * 60.0;
    if (std::round(min * 10) >= 600) {  // 59.96' prints as 60.0': carry into the degrees
        deg += 1;
        min = 0;
    }
    return fmt::format("{:0{}.0f}°{:04.1f}'{}", deg, width, min, v < 0 ? neg : pos);
}
}  // namespace

std::string format_position(const GeoPosition& p) {
    const double lon = std::remainder(p.lon_deg, 360.0) == 180.0 ? -180.0 : std::remainder(p.lon_deg, 360.0);
    return latlon_text(p.lat_deg, 'N', 'S', 2) + " " + latlon_text(lon, 'E', 'W', 3);
}

}  // namespace binnacle
