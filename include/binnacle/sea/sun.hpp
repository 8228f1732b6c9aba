// binnacle/sea/sun.hpp -- the sun's true azimuth and altitude (ERFA), and deviation from the sun
// (docs/observations.md). Angles in degrees at this edge.
#pragma once

#include <string>

namespace binnacle {

/// A UTC instant (the civil calendar; leap seconds as ERFA knows them).
struct UtcTime {
    int year = 2000, month = 1, day = 1, hour = 0, minute = 0;
    double second = 0;
};

/// "2026-06-21T10:00:00Z" (also without the seconds, with fractional seconds, or with "+00:00").
/// Throws InputError naming the text and the reason.
UtcTime parse_utc_time(const std::string& text);

/// The instant as seconds since 1970-01-01T00:00:00Z (calendar::unix_seconds).
double unix_seconds(const UtcTime& t) noexcept;

/// The sun seen from a place on WGS84 at a UTC instant.
struct SunPosition {
    double azimuth = 0;          ///< true azimuth of the centre, degrees clockwise from true north, [0, 360)
    double altitude = 0;         ///< altitude of the centre above the astronomical horizon, degrees
    double altitude_refracted = 0;  ///< the same as observed, with standard refraction
    double declination = 0;      ///< apparent declination, degrees
    double hour_angle = 0;       ///< local hour angle, degrees west, (−180, 180]
    double azimuth_rate = 0;     ///< d(azimuth)/dt, degrees per second of time (the timing sensitivity)
};

/// The sun's position (ERFA: apparent place for the date, topocentric, no refraction in `azimuth` and
/// `altitude`). Throws InputError for |lat| > 90, |lon| > 180, non-finite input or a date ERFA rejects.
SunPosition sun_position(const UtcTime& t, double lat_deg, double lon_deg, double height_m = 0);

/// Compass error and deviation from a compass bearing of the sun (time-azimuth method):
/// compass error = true azimuth − compass bearing; deviation = compass error − variation.
struct SunBearingObservation {
    SunPosition sun;
    double compass_bearing = 0;   ///< as taken, degrees
    double compass_error = 0;     ///< degrees, easterly positive
    double variation = 0;         ///< degrees, easterly positive
    double deviation = 0;         ///< degrees, easterly positive
    double timing_sensitivity = 0;  ///< degrees of deviation per second of timing error
};
SunBearingObservation observe_sun_bearing(const UtcTime& t, double lat_deg, double lon_deg,
                                          double compass_bearing_deg, double variation_deg);

/// The theoretical amplitude at rising or setting: the true azimuth of the centre when its true
/// altitude is 0 (sin(amplitude) = sin(declination)/cos(latitude), measured from east at rising, west at
/// setting); the convention for the observed body (centre on the horizon, lower limb about half a
/// diameter above it because of refraction and dip) is documented in docs/observations.md.
struct SunAmplitude {
    double true_azimuth = 0;  ///< degrees
    double amplitude = 0;     ///< degrees north (+) or south (−) of east/west
    bool rising = true;
};
SunAmplitude sun_amplitude(double declination_deg, double lat_deg, bool rising);

}  // namespace binnacle
