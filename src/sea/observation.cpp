// One observation of deviation per method: the default standard errors, the rules that combine them into
// m_δ, and the warnings (binnacle/sea/observation.hpp; docs/observations.md).
#include "binnacle/sea/observation.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "binnacle/core/angle.hpp"
#include "binnacle/core/error.hpp"
#include "binnacle/sea/field_uncertainty.hpp"
#include "observation_checks.hpp"

namespace binnacle {

namespace {

/// √(Σ m²) of independent standard errors, degrees.
double root_sum_square(std::initializer_list<double> m) {
    double s = 0;
    for (double v : m) s += v * v;
    return std::sqrt(s);
}

std::string iso_time(const UtcTime& t) {
    return fmt::format("{:04d}-{:02d}-{:02d}T{:02d}:{:02d}:{:02d}Z", t.year, t.month, t.day, t.hour, t.minute,
                       static_cast<int>(t.second));
}

/// The errors of a call tagged with `source` where they have none ("time", "latitude"), so that the
/// caller can name its own input.
template <class F>
auto tagged(const char* source, F&& f) -> decltype(f()) {
    try {
        return f();
    } catch (const InputError& e) {
        throw e.with_context(source, 0, "");
    }
}

ObservationResult directions(const char* method, const char* reference_name, double reference_deg,
                             const char* compass_name, double compass_deg, const ObservationVariation& v) {
    ObservationResult r;
    r.method = method;
    r.reference_name = reference_name;
    r.reference_deg = reference_deg;
    r.compass_name = compass_name;
    r.compass_deg = compass_deg;
    r.compass_error_deg = wrap_180(reference_deg - compass_deg);
    r.deviation_deg = wrap_180(r.compass_error_deg - v.deg);
    r.variation = v;
    return r;
}

void append(std::vector<std::string>& to, const std::vector<std::string>& from) {
    to.insert(to.end(), from.begin(), from.end());
}

}  // namespace

ObservationVariation given_variation(double deg, std::optional<double> m_deg) {
    if (!std::isfinite(deg)) throw InputError("the variation must be a finite number");
    if (std::fabs(deg) > 180) throw InputError("a variation is at most 180°");
    if (m_deg) detail::check_sigma(*m_deg, "the variation", "m_variation");
    ObservationVariation v;
    v.deg = deg;
    v.m_deg = m_deg.value_or(0.0);
    v.how = "given";
    return v;
}

ObservationVariation model_variation(const GeomagneticModel& model, const GeoPosition& where, double decimal_year,
                                     std::optional<double> m_deg) {
    if (m_deg) detail::check_sigma(*m_deg, "the variation", "m_variation");
    const WmmVariation w = wmm_variation(model, where, decimal_year);
    ObservationVariation v;
    v.deg = w.declination_deg;
    v.m_deg = m_deg.value_or(w.standard_error_deg);
    v.how = fmt::format("WMM2025 at {}, {:.3f}", format_position(where), decimal_year);
    v.field = w.field;
    v.warnings = w.warnings;
    return v;
}

Observation swing_observation(const ObservationResult& result, double compass_course_deg, const std::string& source,
                              const std::string& note, std::optional<double> hk_ratio) {
    Observation o;
    o.compass_course_deg = compass_course_deg;
    o.source = source.empty() ? result.default_source : source;
    o.note = note.empty() ? result.default_note : note;
    if (hk_ratio) {
        o.hk_ratio = *hk_ratio;
        o.has_hk_ratio = true;
    }
    // The line carries 0.0001° (the observation is good to a tenth of a degree at best); a zero standard
    // error would be an infinite weight, so 0.01° is the floor.
    o.deviation_deg = std::round(result.deviation_deg * 1e4) / 1e4;
    o.m_deviation_deg = std::max(0.01, std::round(result.m_deviation_deg * 1e4) / 1e4);
    o.has_m_deviation = true;
    return o;
}

// ---------------------------------------------------------------------------------------------- the sun

SunObservationResult observe_sun(const SunObservationRequest& q) {
    detail::check_sigma(q.m_bearing_deg, "the bearing", "m_bearing");
    detail::check_sigma(q.m_time_s, "the time", "m_time");
    detail::check_sigma(q.m_tilt_deg, "the level", "m_tilt");
    const SunBearingObservation s = tagged("time", [&] {
        return observe_sun_bearing(q.time, q.position.lat_deg, q.position.lon_deg, q.compass_bearing_deg,
                                   q.variation.deg);
    });
    if (s.sun.altitude_refracted < -1.0)
        throw InputError(fmt::format("the sun is {:.1f}° below the horizon at that time and place: check that "
                                     "--time is UTC and the position is right",
                                     -s.sun.altitude_refracted),
                         "time");
    SunObservationResult out;
    out.sun = s.sun;
    out.timing_sensitivity = s.timing_sensitivity;
    out.when = iso_time(q.time);
    ObservationResult& r = out.result;
    r = directions("sun", "true azimuth", s.sun.azimuth, "compass bearing", q.compass_bearing_deg, q.variation);
    r.compass_error_deg = s.compass_error;
    r.deviation_deg = s.deviation;
    r.warnings = q.variation.warnings;
    if (s.sun.altitude > 60)
        r.warnings.push_back(fmt::format("the sun is {:.1f}° high: a bearing is hard to take and the azimuth "
                                         "moves {:.3f}°/s; prefer a low sun",
                                         s.sun.altitude, std::fabs(s.sun.azimuth_rate)));
    else if (s.sun.altitude_refracted < 3)
        r.warnings.push_back("the sun is on the horizon: for an amplitude use binnacle observe amplitude");
    if (std::fabs(r.compass_error_deg) > implausible_compass_error_deg)
        r.warnings.push_back(fmt::format("the compass error is {:.1f}°, more than any compass's: check that --time is "
                                         "UTC (an hour off moves the sun about 15°), the position and the bearing",
                                         r.compass_error_deg));
    // The timing error through the azimuth's rate; the azimuth circle's tilt through tan(altitude)
    // (the altitude clamped to 0…85°: the tangent's pole).
    out.m_timing_deg = std::fabs(s.sun.azimuth_rate) * q.m_time_s;
    out.m_tilt_deg = q.m_tilt_deg * std::tan(deg_to_rad(std::clamp(s.sun.altitude_refracted, 0.0, 85.0)));
    r.m_deviation_deg = root_sum_square({q.m_bearing_deg, out.m_timing_deg, out.m_tilt_deg, q.variation.m_deg});
    r.default_source = "sun";
    r.default_note = fmt::format("sun {} {}", out.when, format_position(q.position));
    return out;
}

AmplitudeObservationResult observe_amplitude(const AmplitudeObservationRequest& q) {
    detail::check_sigma(q.m_bearing_deg, "the bearing", "m_bearing");
    detail::check_sigma(q.m_altitude_deg, "the moment", "m_altitude");
    const double bearing = detail::checked_direction(q.compass_bearing_deg, "compass bearing");
    detail::check_variation(q.variation.deg);
    AmplitudeObservationResult out;
    out.sun = tagged("time", [&] { return sun_position(q.time, q.position.lat_deg, q.position.lon_deg, 0.0); });
    // Before the meridian passage (hour angle east, negative) the sun is rising.
    const bool rising = q.rising.value_or(out.sun.hour_angle < 0);
    out.amplitude = tagged("latitude", [&] { return sun_amplitude(out.sun.declination, q.position.lat_deg, rising); });
    out.when = iso_time(q.time);
    ObservationResult& r = out.result;
    r = directions("amplitude", "true azimuth", out.amplitude.true_azimuth, "compass bearing", bearing, q.variation);
    if (std::fabs(out.sun.altitude) > 5)
        r.warnings.push_back(fmt::format("at --time the sun's altitude is {:.1f}°, not near the horizon: check "
                                         "--time (UTC) and --rising/--setting",
                                         out.sun.altitude));
    append(r.warnings, q.variation.warnings);
    // Rising and setting azimuths differ by 180° + 2·amplitude: the wrong one leaves a compass error of
    // that order. When the other choice explains the bearing better, that is the likely slip.
    if (std::fabs(r.compass_error_deg) > implausible_compass_error_deg) {
        const SunAmplitude other = sun_amplitude(out.sun.declination, q.position.lat_deg, !rising);
        const double other_error = wrap_180(other.true_azimuth - bearing);
        const bool other_better = std::fabs(other_error) < std::fabs(r.compass_error_deg);
        const char* slip = !other_better ? "check the compass bearing, --variation and --time"
                           : !q.rising   ? (rising ? "the sun sets at that time, not rises: check --time (UTC) or give --setting"
                                                   : "the sun rises at that time, not sets: check --time (UTC) or give --rising")
                           : rising      ? "--rising given for a setting sun?"
                                         : "--setting given for a rising sun?";
        r.warnings.push_back(fmt::format("the compass error is {:.1f}°, more than any compass's{}: {}",
                                         r.compass_error_deg,
                                         other_better ? fmt::format(" (the sun {} would give {:.1f}°)",
                                                                    rising ? "setting" : "rising", other_error)
                                                      : std::string(),
                                         slip));
    }
    // dAz/dh at h = 0: from cos Az = (sin dec − sin φ sin h)/(cos φ cos h), d(cos Az)/dh = −tan φ, so
    // dAz/dh = tan φ / sin Az = tan φ / cos(amplitude).
    out.m_amplitude_deg = q.m_altitude_deg * std::fabs(std::tan(deg_to_rad(q.position.lat_deg))) /
                          std::cos(deg_to_rad(out.amplitude.amplitude));
    r.m_deviation_deg = root_sum_square({q.m_bearing_deg, out.m_amplitude_deg, q.variation.m_deg});
    r.default_source = "sun amplitude";
    r.default_note = fmt::format("amplitude {} {}", out.when.substr(0, 10), format_position(q.position));
    return out;
}

// -------------------------------------------------------------------------------- leading line, bearing

LeadingLineObservationResult observe_leading_line(const LeadingLineObservationRequest& q) {
    LeadingLineObservationResult out;
    BearingErrors& e = out.errors;
    e.compass_bearing_deg = q.m_bearing_deg;
    e.own_position_m = q.own ? q.m_own_position_m : 0.0;
    e.object_position_m = q.m_object_position_m.value_or(2.0);  // surveyed marks
    e.variation_deg = q.variation.m_deg;
    ObservationResult& r = out.result;
    if (q.line_bearing_deg) {
        // The chart's bearing of the line: no geodesic, its own standard error.
        detail::check_sigma(q.m_line_bearing_deg, "the line's bearing", "m_line_bearing");
        detail::check_sigma(q.m_bearing_deg, "the bearing", "m_bearing");
        const double line = detail::checked_direction(*q.line_bearing_deg, "line bearing");
        const double bearing = detail::checked_direction(q.compass_bearing_deg, "compass bearing");
        detail::check_variation(q.variation.deg);
        r = directions("leading-line", "true bearing", line, "compass bearing", bearing, q.variation);
        r.warnings = q.variation.warnings;
        out.m_true_bearing_deg = q.m_line_bearing_deg;
        r.m_deviation_deg = root_sum_square({q.m_line_bearing_deg, q.m_bearing_deg, q.variation.m_deg});
        r.default_note = fmt::format("leading line {}", format_course(Course::from_degrees(line), 1));
    } else {
        if (!q.front || !q.rear)
            throw InputError("give the marks (front and rear) or the chart's bearing of the line", {}, 0,
                             !q.front ? "front" : "rear");
        const BearingObservation b =
            observe_leading_line(*q.front, *q.rear, q.compass_bearing_deg, q.variation.deg, e, q.own);
        r = directions("leading-line", "true bearing", b.true_bearing_deg, "compass bearing", b.compass_bearing_deg,
                       q.variation);
        r.compass_error_deg = b.compass_error_deg;
        r.deviation_deg = b.deviation_deg;
        r.m_deviation_deg = b.m_deviation_deg;
        r.warnings = q.variation.warnings;
        append(r.warnings, b.warnings);
        out.m_true_bearing_deg = b.m_true_bearing_deg;
        out.mark_separation_m = geodesic_inverse(*q.front, *q.rear).distance_m;
        out.marks = b;
        r.default_note = fmt::format("leading line {} / {}", format_position(*q.front), format_position(*q.rear));
    }
    r.default_source = "leading line";
    return out;
}

BearingObservationResult observe_bearing(const BearingObservationRequest& q) {
    BearingObservationResult out;
    BearingErrors& e = out.errors;
    e.compass_bearing_deg = q.m_bearing_deg;
    e.own_position_m = q.m_own_position_m;
    // A charted object's position to a few metres; an AIS report's antenna position to GNSS accuracy,
    // and the target moved since the report.
    e.object_position_m = q.m_object_position_m.value_or(q.ais ? 20.0 : 5.0);
    e.variation_deg = q.variation.m_deg;
    out.bearing = observe_bearing(q.own, q.target, q.compass_bearing_deg, q.variation.deg, e);
    const BearingObservation& b = out.bearing;
    ObservationResult& r = out.result;
    r = directions("bearing", "true bearing", b.true_bearing_deg, "compass bearing", b.compass_bearing_deg,
                   q.variation);
    r.compass_error_deg = b.compass_error_deg;
    r.deviation_deg = b.deviation_deg;
    r.m_deviation_deg = b.m_deviation_deg;
    r.warnings = q.variation.warnings;
    append(r.warnings, b.warnings);
    if (q.ais)
        r.warnings.push_back("an AIS position is the target's GNSS antenna, reported seconds ago: take the bearing of "
                             "the antenna's place and the report of the same moment");
    r.default_source = q.ais ? "AIS bearing" : "bearing";
    r.default_note = fmt::format("{} {} from {}", q.ais ? "AIS target" : "object", format_position(q.target),
                                 format_position(q.own));
    return out;
}

// ---------------------------------------------------------------------------------- heading references

HeadingObservationResult observe_heading(const HeadingObservationRequest& q) {
    HeadingObservationResult out;
    HeadingErrors& e = out.errors;
    e.compass_heading_deg = q.m_compass_deg;
    e.variation_deg = q.variation.m_deg;
    const char* method = "gnss";
    const char* source = "GNSS heading";
    switch (q.kind) {
        case HeadingReferenceKind::gyro:
            method = "gyro", source = "gyro";
            e.reference_deg = q.m_reference_deg.value_or(0.3);  // a gyro after its known error
            out.heading = observe_gyro(q.reference_deg, q.gyro_error_deg, q.compass_heading_deg, q.variation.deg, e);
            break;
        case HeadingReferenceKind::gnss:
            e.reference_deg = q.m_reference_deg.value_or(0.2);  // a dual-antenna receiver, ~2 m baseline
            out.heading = observe_gnss_heading(q.reference_deg, q.compass_heading_deg, q.variation.deg, e);
            break;
        case HeadingReferenceKind::cog:
            method = "cog", source = "COG";
            e.reference_deg = 0;  // the COG's own terms are in CogConditions
            {
                // A fit's current is checked to be the present one before anything is computed from it.
                const std::string recent = q.cog.current && q.current_is_fit
                                               ? require_recent_current(*q.cog.current, q.at_unix_s, q.position,
                                                                        q.current_limits)
                                               : std::string();
                out.heading =
                    observe_course_over_ground(q.reference_deg, q.compass_heading_deg, q.variation.deg, q.cog, e);
                if (!recent.empty()) out.heading.warnings.push_back("the current: " + recent);
            }
            break;
    }
    const HeadingObservation& h = out.heading;
    ObservationResult& r = out.result;
    r = directions(method, "true heading", h.true_heading_deg, "compass heading", h.compass_heading_deg, q.variation);
    r.deviation_deg = h.deviation_deg;
    r.m_deviation_deg = h.m_deviation_deg;
    r.warnings = q.variation.warnings;
    append(r.warnings, h.warnings);
    r.default_source = source;
    r.default_note = q.date.empty() ? std::string(source) : fmt::format("{} {}", source, q.date);
    return out;
}

}  // namespace binnacle
