// Deviation from a heading reference read at the same moment as the magnetic compass: a gyrocompass
// with its known error, a dual-antenna GNSS heading, or the course over ground with its caveats.
// docs/observations.md, "Heading references".
//
// Degrees at this edge; deviation, variation and gyro error easterly positive (docs/conventions.md):
//
//   true heading = gyro heading + gyro error       (a gyro reading "high" has a westerly, negative error)
//   deviation    = true heading − variation − compass heading       (wrapped to (−180, 180])
//
// i.e. IK = KK + δ + d solved for δ. The stated uncertainty adds independent 1σ errors in quadrature.
#include "binnacle/sea/heading_reference.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <optional>
#include <string_view>

#include <fmt/format.h>

#include "binnacle/core/angle.hpp"
#include "binnacle/core/error.hpp"
#include "observation_checks.hpp"

namespace binnacle {

namespace {

/// A gyro error beyond this (degrees) is not a working gyro.
constexpr double kMaxGyroError = 10.0;

void check_gyro_error(double deg) {
    if (!std::isfinite(deg))
        throw InputError(fmt::format("gyro error {} is not a finite number of degrees", deg), {}, 0, "gyro error");
    if (std::abs(deg) > kMaxGyroError)
        throw InputError(
            fmt::format("gyro error {}° is larger than {:.0f}°: that is not a working gyro; have it checked "
                        "before using it as a reference",
                        deg, kMaxGyroError),
            {}, 0, "gyro error");
}

void check_errors(const HeadingErrors& e) {
    detail::check_sigma(e.compass_heading_deg, "the compass heading", "compass heading");
    detail::check_sigma(e.reference_deg, "the reference heading", "reference");
    detail::check_sigma(e.variation_deg, "the variation", "variation");
}

/// The comparison common to every reference: true heading T, compass heading C, variation d.
HeadingObservation compare(double true_heading, double compass, double variation, double m_reference,
                           const HeadingErrors& e) {
    HeadingObservation ob;
    ob.true_heading_deg = wrap_360(true_heading);
    ob.compass_heading_deg = compass;
    ob.variation_deg = variation;
    ob.deviation_deg = wrap_180(ob.true_heading_deg - variation - compass);
    ob.m_deviation_deg = std::sqrt(e.compass_heading_deg * e.compass_heading_deg + m_reference * m_reference +
                                   e.variation_deg * e.variation_deg);
    return ob;
}

[[noreturn]] void bad_gyro_error(const std::string& text, const std::string& why) {
    constexpr std::size_t shown = 40;
    const std::string quoted = text.size() > shown ? fmt::format("\"{}...\"", text.substr(0, shown))
                                                   : fmt::format("\"{}\"", text);
    throw InputError(fmt::format("{} is not a gyro error ({}; expected e.g. 0.5 high, 1H, 0.5L, low 1, 1.5E, "
                                 "0.5W or a signed number such as -0.5)",
                                 quoted, why),
                     {}, 0, "gyro error");
}

bool is_space(char c) { return c == ' ' || c == '\t'; }

}  // namespace

HeadingObservation observe_gyro(double gyro_heading_deg, double gyro_error_deg, double compass_heading_deg,
                                double variation_deg, const HeadingErrors& errors) {
    const double gyro = detail::checked_direction(gyro_heading_deg, "gyro heading");
    check_gyro_error(gyro_error_deg);
    const double compass = detail::checked_direction(compass_heading_deg, "compass heading");
    detail::check_variation(variation_deg);
    check_errors(errors);
    // True heading = gyro heading + gyro error (the error as known, e.g. from an azimuth or a transit).
    return compare(gyro + gyro_error_deg, compass, variation_deg, errors.reference_deg, errors);
}

double parse_gyro_error(const std::string& text) {
    // Grammar (ASCII letters in any case, blanks between the parts optional):
    //   [high | low] [+|-] number [°] [high | h | low | l | e | w | east | west]
    // number: digits with an optional decimal fraction, no exponent. A sign together with a word or
    // letter, or a word both before and after the number, is ambiguous and refused.
    std::string s;
    s.reserve(text.size());
    for (char c : text) s.push_back(c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c);
    std::string_view v = s;
    while (!v.empty() && (is_space(v.front()) || v.front() == '\n' || v.front() == '\r')) v.remove_prefix(1);
    while (!v.empty() && (is_space(v.back()) || v.back() == '\n' || v.back() == '\r')) v.remove_suffix(1);
    if (v.empty()) bad_gyro_error(text, "empty");

    auto skip_blanks = [&v] {
        while (!v.empty() && is_space(v.front())) v.remove_prefix(1);
    };
    auto eat = [&v](std::string_view word) {
        if (v.substr(0, word.size()) != word) return false;
        v.remove_prefix(word.size());
        return true;
    };

    int word_sign = 0;  // +1 low/E, −1 high/W, 0 none
    if (eat("high")) word_sign = -1;
    else if (eat("low")) word_sign = +1;
    skip_blanks();

    int sign = 0;
    if (!v.empty() && (v.front() == '+' || v.front() == '-')) {
        sign = v.front() == '-' ? -1 : +1;
        v.remove_prefix(1);
    }
    // The number: only digits and one decimal point (std::from_chars would also take "inf" and "nan").
    std::size_t n = 0;
    bool digit = false, point = false;
    while (n < v.size() && (std::isdigit(static_cast<unsigned char>(v[n])) || (v[n] == '.' && !point))) {
        digit = digit || v[n] != '.';
        point = point || v[n] == '.';
        ++n;
    }
    if (!digit) bad_gyro_error(text, "no number of degrees");
    double value = 0;
    const auto [end, ec] = std::from_chars(v.data(), v.data() + n, value, std::chars_format::fixed);
    if (ec != std::errc() || end != v.data() + n) bad_gyro_error(text, "not a number of degrees");
    v.remove_prefix(n);
    (void)eat("°");
    skip_blanks();

    int suffix_sign = 0;
    if (eat("high") || eat("h")) suffix_sign = -1;
    else if (eat("low") || eat("l")) suffix_sign = +1;
    else if (eat("east") || eat("e")) suffix_sign = +1;
    else if (eat("west") || eat("w")) suffix_sign = -1;
    skip_blanks();
    if (!v.empty()) bad_gyro_error(text, fmt::format("unexpected \"{}\"", v));
    if (word_sign != 0 && suffix_sign != 0) bad_gyro_error(text, "a word both before and after the number");
    if (sign != 0 && (word_sign != 0 || suffix_sign != 0))
        bad_gyro_error(text, "a sign together with high/low or E/W is ambiguous");

    const int dir = word_sign != 0 ? word_sign : suffix_sign != 0 ? suffix_sign : (sign != 0 ? sign : +1);
    const double deg = dir * value;
    if (value > kMaxGyroError)
        throw InputError(fmt::format("gyro error \"{}\" is larger than {:.0f}°: that is not a working gyro; have "
                                     "it checked before using it as a reference",
                                     text, kMaxGyroError),
                         {}, 0, "gyro error");
    return deg == 0.0 ? 0.0 : deg;  // no −0
}

HeadingObservation observe_gnss_heading(double gnss_heading_deg, double compass_heading_deg, double variation_deg,
                                        const HeadingErrors& errors) {
    const double gnss = detail::checked_direction(gnss_heading_deg, "GNSS heading");
    const double compass = detail::checked_direction(compass_heading_deg, "compass heading");
    detail::check_variation(variation_deg);
    check_errors(errors);
    return compare(gnss, compass, variation_deg, errors.reference_deg, errors);
}

HeadingObservation observe_course_over_ground(double cog_deg, double compass_heading_deg, double variation_deg,
                                              const CogConditions& conditions, const HeadingErrors& errors) {
    const double cog = detail::checked_direction(cog_deg, "course over ground");
    const double compass = detail::checked_direction(compass_heading_deg, "compass heading");
    detail::check_variation(variation_deg);
    check_errors(errors);
    const double sog = conditions.speed_over_ground_kn;
    if (!std::isfinite(sog) || sog < 0.0)
        throw InputError(fmt::format("speed over ground {} kn is not a finite speed ≥ 0", sog), {}, 0, "speed");
    if (!std::isfinite(conditions.min_speed_kn) || conditions.min_speed_kn < 0.0)
        throw InputError(fmt::format("the least speed for the course over ground ({} kn) must be a finite speed ≥ 0",
                                     conditions.min_speed_kn),
                         {}, 0, "minimum speed");
    detail::check_sigma(conditions.drift_deg, "the drift angle", "drift");
    detail::check_sigma(conditions.sog_noise_kn, "the GNSS velocity", "speed noise");
    if (sog < conditions.min_speed_kn || !(sog > 0.0))
        throw InputError(fmt::format("speed over ground {:.1f} kn is below {:.1f} kn: at this speed the course "
                                     "over ground is too noisy to stand for the heading",
                                     sog, conditions.min_speed_kn),
                         {}, 0, "speed");

    if (conditions.current) {
        // docs/gnss-swing.md §12: the ground velocity less the known current is the velocity through the
        // water, along the heading but for the leeway.
        const KnownCurrent& c = *conditions.current;
        detail::check_sigma(conditions.leeway_deg, "the leeway", "leeway");
        const double ge = sog * std::sin(deg_to_rad(cog)), gn = sog * std::cos(deg_to_rad(cog));
        const double we = ge - c.east_kn, wn = gn - c.north_kn;
        const double speed = std::hypot(we, wn);
        if (!(speed >= conditions.min_speed_kn) || !(speed > 0.0))
            throw InputError(fmt::format("the speed through the water, {:.1f} kn once the current is taken out, is below "
                                         "{:.1f} kn: the heading cannot be told from so slow a motion",
                                         speed, conditions.min_speed_kn),
                             {}, 0, "speed");
        const double heading = wrap_360(rad_to_deg(std::atan2(we, wn)));
        // The current's error across the heading (starboard unit (cos ψ, −sin ψ)), east and north independent.
        const double h = deg_to_rad(heading);
        const double across_c = std::hypot(c.east_sd_kn * std::cos(h), c.north_sd_kn * std::sin(h));
        const double m_velocity = rad_to_deg(std::sqrt(conditions.sog_noise_kn * conditions.sog_noise_kn +
                                                       across_c * across_c) / speed);
        const double m_reference = std::hypot(conditions.leeway_deg, m_velocity);
        HeadingObservation ob = compare(heading, compass, variation_deg, m_reference, errors);
        const double drift = std::hypot(c.east_kn, c.north_kn);
        ob.warnings.push_back(fmt::format(
            "the current ({:.2f} kn setting {}, {}) is taken out of the course over ground: the heading is {} "
            "where COG alone says {}; the leeway is not known and goes into the deviation (allowed for as ±{:.1f}°), "
            "with ±{:.2f}° from the GNSS noise and the current's error",
            drift, format_course(Course::from_degrees(wrap_360(rad_to_deg(std::atan2(c.east_kn, c.north_kn)))), 0),
            c.source, format_course(Course::from_degrees(heading), 1), format_course(Course::from_degrees(cog), 1),
            conditions.leeway_deg, m_velocity));
        return ob;
    }

    // The COG's own noise: a velocity error of σ_v knots across a speed of SOG knots turns the velocity
    // vector by atan(σ_v / SOG). The drift angle (current and leeway) is unknown: its allowance
    // conditions.drift_deg enters as another independent 1σ term. The reference_deg of HeadingErrors is
    // not used here (the header's formula): COG has these two terms instead.
    const double m_noise = rad_to_deg(std::atan(conditions.sog_noise_kn / sog));
    const double m_reference = std::hypot(conditions.drift_deg, m_noise);
    HeadingObservation ob = compare(cog, compass, variation_deg, m_reference, errors);
    ob.warnings.push_back(fmt::format(
        "the course over ground is the heading only when there is no current and no leeway: any drift angle "
        "goes straight into this deviation (allowed for as ±{:.1f}°, and ±{:.1f}° of GNSS noise at {:.1f} kn); "
        "prefer a gyro or GNSS heading, take it in slack water with little wind, or take the current out with the "
        "last velocity circle (binnacle swing gnss, then --current-from; docs/gnss-swing.md)",
        conditions.drift_deg, m_noise, sog));
    return ob;
}

}  // namespace binnacle
