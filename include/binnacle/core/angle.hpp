// binnacle/core/angle.hpp -- the conventions of docs/conventions.md, enforced in two small value types.
//
//  * Course: a course or bearing, degrees clockwise from north, kept in [0, 360).
//    (compass course KK, magnetic course, true course, compass bearing, true bearing)
//  * Correction: a signed angle between two norths, degrees, easterly positive, kept in (-180, 180].
//    (deviation δ, variation, compass error, gyro error)
//
//  magnetic course = compass course + deviation;  true course = magnetic course + variation.
//
// Degrees at this (user-facing) edge, radians inside the model: both types give either.
// Parsing accepts a navigator's notation: "3.5", "-2", "3.5E", "2W", "3°30'E", "3 30 W", "045", "NE".
#pragma once

#include <numbers>
#include <string>
#include <string_view>

namespace binnacle {

inline constexpr double pi = std::numbers::pi;
inline constexpr double deg_per_rad = 180.0 / std::numbers::pi;

constexpr double deg_to_rad(double deg) noexcept { return deg / deg_per_rad; }
constexpr double rad_to_deg(double rad) noexcept { return rad * deg_per_rad; }

/// An angle in degrees reduced to [0, 360). Exact for integral multiples of 360 (uses std::remainder).
double wrap_360(double deg) noexcept;
/// An angle in degrees reduced to (-180, 180].
double wrap_180(double deg) noexcept;
/// An angle in radians reduced to (-π, π].
double wrap_pi(double rad) noexcept;

class Correction;

/// A course or bearing: degrees clockwise from north in [0, 360).
class Course {
public:
    constexpr Course() = default;
    /// Any finite value; 360 becomes 0, -10 becomes 350. Throws InputError for NaN or infinity.
    static Course from_degrees(double deg);
    static Course from_radians(double rad);
    /// Parses "045", "45.5", "45°30'", "45 30", "N", "NE", "SSW" (16 points). Values must lie in [0, 360]
    /// ("360" means north). Throws InputError naming the text and the reason.
    static Course parse(std::string_view text);

    constexpr double degrees() const noexcept { return deg_; }
    double radians() const noexcept { return deg_to_rad(deg_); }

    Course operator+(Correction c) const;
    Course operator-(Correction c) const;
    /// The signed angle from `from` to this course, (-180, 180]: e.g. magnetic - compass = deviation.
    Correction operator-(Course from) const;
    friend constexpr bool operator==(Course, Course) = default;

private:
    explicit constexpr Course(double deg) : deg_(deg) {}
    double deg_ = 0.0;
};

/// A signed correction between two norths: degrees, easterly positive, in (-180, 180].
class Correction {
public:
    constexpr Correction() = default;
    static Correction from_degrees(double deg);
    static Correction from_radians(double rad);
    /// Parses "3.5", "-2", "+1.25", "3.5E", "2W", "3°30'E", "3°30′W", "3 30 E", "0.5 e". A sign together
    /// with E/W is refused as ambiguous. Throws InputError naming the text and the reason.
    static Correction parse(std::string_view text);

    constexpr double degrees() const noexcept { return deg_; }
    double radians() const noexcept { return deg_to_rad(deg_); }
    constexpr bool easterly() const noexcept { return deg_ > 0.0; }

    Correction operator+(Correction o) const;
    Correction operator-() const;
    friend constexpr bool operator==(Correction, Correction) = default;

private:
    explicit constexpr Correction(double deg) : deg_(deg) {}
    double deg_ = 0.0;
};

using Deviation = Correction;
using Variation = Correction;

/// A plain fixed-point number that never prints "-0.00": "1.25", "+1.25" with `plus`.
std::string format_number(double v, int decimals, bool plus = false);

/// The shortest decimal text that reads back (strtod) to exactly `v`, but never in exponent notation:
/// the readers of Binnacle's own files refuse exponents ("3.5E" is 3.5° east), so a value that fmt
/// would print as "1.5e-07" is written "0.00000015", the same digits with the point moved, hence the
/// same double. `v` must be finite. Used by every writer whose file a Binnacle reader reads back.
std::string exact_decimal(double v);

/// "045.0°" (three-digit degrees, as courses are spoken); decimals in [0, 6].
std::string format_course(Course c, int decimals = 1);
/// "3.5°E", "2.0°W", "0.0°" -- the navigator's notation; decimals in [0, 6]. A value that rounds to
/// zero prints without a letter.
std::string format_correction(Correction c, int decimals = 1);
/// The same in plain ASCII for CSV: "3.5E", "2.0W", "0.0".
std::string format_correction_ascii(Correction c, int decimals = 1);

}  // namespace binnacle
