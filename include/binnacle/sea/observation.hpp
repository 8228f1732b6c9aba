// binnacle/sea/observation.hpp -- one observation of deviation on the present course, each method one call:
// the sun by time-azimuth or at its amplitude, a leading line, a bearing of a charted object or an AIS
// target, a gyro, a GNSS heading, the course over ground (docs/observations.md). A request in (the
// readings, the variation, the standard errors with their defaults), a result out (the true and the
// compass direction, the compass error, δ, its standard error, the warnings, the swing line's default
// source and note); swing_observation() makes the result the swing file's line (core/swing_csv.hpp).
//
// Degrees at this edge, easterly positive; standard errors are 1σ. For every method
//
//   compass error = true direction − compass direction,   δ = compass error − variation   (both (−180, 180])
//   m_δ = √(Σ m_i²) over the independent parts named at each method (the variation's m always among them).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "binnacle/core/geo_position.hpp"
#include "binnacle/core/observation.hpp"
#include "binnacle/sea/bearing.hpp"
#include "binnacle/sea/geomagnetism.hpp"
#include "binnacle/sea/heading_reference.hpp"
#include "binnacle/sea/sun.hpp"

namespace binnacle {

/// The variation an observation is reduced with.
struct ObservationVariation {
    double deg = 0;     ///< east positive
    double m_deg = 0;   ///< its standard error
    std::string how;    ///< "given", or "WMM2025 at 54°30.0'N 018°40.0'E, 2026.470"
    std::optional<FieldElements> field;  ///< the model's elements there (from the model only)
    std::vector<std::string> warnings;   ///< the model's (the Caution Zone)
};

/// A variation as given (degrees east positive), with its standard error `m_deg` (default 0: exact).
/// Throws InputError when it is not finite or beyond ±180°, or `m_deg` is negative or not finite.
ObservationVariation given_variation(double deg, std::optional<double> m_deg = std::nullopt);

/// The variation from `model` at `where` and `decimal_year` (field_uncertainty.hpp's wmm_variation), with
/// NOAA's declination uncertainty there unless `m_deg` is given. Throws InputError as wmm_variation does.
ObservationVariation model_variation(const GeomagneticModel& model, const GeoPosition& where, double decimal_year,
                                     std::optional<double> m_deg = std::nullopt);

/// What every method returns.
struct ObservationResult {
    std::string method;          ///< "sun", "amplitude", "leading-line", "bearing", "gyro", "gnss", "cog"
    std::string reference_name;  ///< "true azimuth", "true bearing" or "true heading"
    double reference_deg = 0;    ///< the true direction, [0, 360)
    std::string compass_name;    ///< "compass bearing" or "compass heading"
    double compass_deg = 0;      ///< the compass direction as read, [0, 360)
    double compass_error_deg = 0;
    double deviation_deg = 0;
    double m_deviation_deg = 0;
    ObservationVariation variation;
    std::vector<std::string> warnings;  ///< the method's and the variation's, in the order they arose
    std::string default_source;  ///< for the swing line's source column ("sun", "leading line", "AIS bearing" …)
    std::string default_note;    ///< for its note column (time and position, the marks …)
};

/// The swing file's line from a result: δ and m_δ to 0.0001° (the line's resolution), m_δ at least 0.01°
/// (a zero would be an infinite weight); `source` and `note` the result's defaults when empty; H_k/H when
/// measured on the same course.
Observation swing_observation(const ObservationResult& result, double compass_course_deg, const std::string& source,
                              const std::string& note, std::optional<double> hk_ratio = std::nullopt);

/// Beyond this |compass error| (degrees) a reading is not a compass's: the warning names the likely slip.
/// No magnetic compass in use outside NOAA's Caution Zone has a deviation and variation that add up to a
/// quarter of the circle, while taking a rising sun for a setting one (or the reverse) moves the true
/// azimuth by 180° + 2·amplitude, and a time zone taken for UTC moves it by about 15° an hour.
inline constexpr double implausible_compass_error_deg = 90.0;

// ---------------------------------------------------------------------------------------------- the sun

/// A compass bearing of the sun's centre at a UTC time (time-azimuth method).
struct SunObservationRequest {
    UtcTime time;
    GeoPosition position;
    double compass_bearing_deg = 0;
    ObservationVariation variation;
    double m_bearing_deg = 0.5;  ///< taking the bearing
    double m_time_s = 1.0;       ///< the time: gives |dAz/dt|·m_time
    double m_tilt_deg = 0.5;     ///< the azimuth circle's level: gives m_tilt·tan(observed altitude)
};
struct SunObservationResult {
    ObservationResult result;    ///< method "sun", reference "true azimuth"
    SunPosition sun;
    double timing_sensitivity = 0;  ///< degrees of δ per second of timing error
    double m_timing_deg = 0;        ///< |dAz/dt|·m_time
    double m_tilt_deg = 0;          ///< m_tilt·tan(observed altitude clamped to 0…85°)
    std::string when;               ///< "2026-06-21T05:10:00Z"
};
/// m_δ = √(m_bearing² + m_timing² + m_tilt² + m_variation²). Warns for a sun above 60° (hard to take, the
/// azimuth moves fast), on the horizon (an amplitude instead) and for |compass error| beyond
/// implausible_compass_error_deg (the time not UTC?). Throws InputError (field "--time") when the sun is
/// more than 1° below the horizon, and as sun_position does.
SunObservationResult observe_sun(const SunObservationRequest& request);

/// A compass bearing of the sun at its theoretical rising or setting (centre at true altitude 0).
struct AmplitudeObservationRequest {
    UtcTime time;                  ///< to within an hour: the declination
    GeoPosition position;
    double compass_bearing_deg = 0;
    std::optional<bool> rising;    ///< empty: from the time (rising before the meridian passage)
    ObservationVariation variation;
    double m_bearing_deg = 0.5;    ///< taking the bearing
    double m_altitude_deg = 0.15;  ///< judging the theoretical moment (refraction), degrees of altitude
};
struct AmplitudeObservationResult {
    ObservationResult result;    ///< method "amplitude", reference "true azimuth"
    SunPosition sun;             ///< at the time given
    SunAmplitude amplitude;
    double m_amplitude_deg = 0;  ///< m_altitude·|tan φ| / cos(amplitude)
    std::string when;            ///< "2026-06-21T02:30:00Z"
};
/// m_δ = √(m_bearing² + m_amplitude² + m_variation²), where dAz/dh at h = 0 is tan φ / cos(amplitude)
/// (from cos Az = (sin dec − sin φ sin h)/(cos φ cos h)). Warns when the sun is more than 5° from the
/// horizon at the time, and when |compass error| exceeds implausible_compass_error_deg — naming a rising
/// sun taken for a setting one (or the reverse) when the other choice explains the bearing better.
/// Throws InputError as sun_position (field "--time") and sun_amplitude (field "--lat") do.
AmplitudeObservationResult observe_amplitude(const AmplitudeObservationRequest& request);

// -------------------------------------------------------------------------------- leading line, bearing

/// A compass bearing of a leading line: its two marks, or the chart's printed bearing of the line.
struct LeadingLineObservationRequest {
    std::optional<GeoPosition> front, rear;   ///< the marks (both), or
    std::optional<double> line_bearing_deg;   ///< the chart's true bearing of the line, towards the marks
    double m_line_bearing_deg = 0.05;         ///< its standard error (a bearing printed to 0.1°)
    std::optional<GeoPosition> own;           ///< own position: the line's direction at the ship, and a check
    double compass_bearing_deg = 0;
    ObservationVariation variation;
    double m_bearing_deg = 0.5;               ///< taking the bearing
    double m_own_position_m = 10;             ///< own position (used only with `own`)
    std::optional<double> m_object_position_m;  ///< the marks' positions; default 2 m (surveyed marks)
    std::string date;                         ///< YYYY-MM-DD for the result, or empty
};
struct LeadingLineObservationResult {
    ObservationResult result;          ///< method "leading-line", reference "true bearing"
    std::optional<BearingObservation> marks;  ///< from the marks (empty with line_bearing_deg)
    double m_true_bearing_deg = 0;     ///< of the line's direction
    double mark_separation_m = 0;      ///< from the marks
    BearingErrors errors;              ///< the standard errors used
};
/// From the marks: bearing.hpp's observe_leading_line. From the chart's bearing: no geodesic,
/// m_δ = √(m_line² + m_bearing² + m_variation²). Throws InputError as observe_leading_line does, and
/// (field "--front"/"--rear") when neither the marks nor the line's bearing are given.
LeadingLineObservationResult observe_leading_line(const LeadingLineObservationRequest& request);

/// A compass bearing of a charted object or of an AIS target's reported position, from own position.
struct BearingObservationRequest {
    GeoPosition own, target;
    bool ais = false;                 ///< the target is an AIS report
    double compass_bearing_deg = 0;
    ObservationVariation variation;
    double m_bearing_deg = 0.5;       ///< taking the bearing
    double m_own_position_m = 10;     ///< own position (GNSS)
    std::optional<double> m_object_position_m;  ///< default 5 m for a charted object, 20 m for an AIS target
};
struct BearingObservationResult {
    ObservationResult result;         ///< method "bearing", reference "true bearing"
    BearingObservation bearing;
    BearingErrors errors;             ///< the standard errors used
};
/// bearing.hpp's observe_bearing; an AIS target always warns (its antenna, reported seconds ago).
BearingObservationResult observe_bearing(const BearingObservationRequest& request);

// ---------------------------------------------------------------------------------- heading references

enum class HeadingReferenceKind { gyro, gnss, cog };

/// A heading reference read at the moment the compass course is read.
struct HeadingObservationRequest {
    HeadingReferenceKind kind = HeadingReferenceKind::gnss;
    double reference_deg = 0;            ///< the gyro heading, the GNSS heading or the COG
    double gyro_error_deg = 0;           ///< gyro: true = gyro + error
    double compass_heading_deg = 0;      ///< the compass course KK
    ObservationVariation variation;
    double m_compass_deg = 0.5;          ///< reading the compass
    std::optional<double> m_reference_deg;  ///< default 0.3° for a gyro (after its error), 0.2° for GNSS; none for COG
    CogConditions cog;                   ///< cog: speed, drift allowance, velocity noise, a known current
    /// cog with cog.current from a velocity-circle fit: checked to be recent (require_recent_current) at
    /// `at_unix_s` and `position` before it is used; the check's note goes into the warnings.
    bool current_is_fit = false;
    double at_unix_s = 0;                ///< when the COG was read (UTC, seconds since 1970)
    std::optional<GeoPosition> position; ///< where, when known
    CurrentLimits current_limits;
    std::string date;                    ///< YYYY-MM-DD for the default note, or empty
};
struct HeadingObservationResult {
    ObservationResult result;            ///< method "gyro", "gnss" or "cog", reference "true heading"
    HeadingObservation heading;
    HeadingErrors errors;                ///< the standard errors used
};
/// heading_reference.hpp's observe_gyro, observe_gnss_heading or observe_course_over_ground, and throws as
/// they do.
HeadingObservationResult observe_heading(const HeadingObservationRequest& request);

}  // namespace binnacle
