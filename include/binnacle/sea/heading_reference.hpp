// binnacle/sea/heading_reference.hpp -- deviation from a heading reference read at the same moment as the
// magnetic compass: a gyrocompass (with its known error), a GNSS heading (dual antenna), or, with
// caveats, the course over ground. docs/observations.md, "Heading references".
//
// Degrees at this edge; deviation, variation and the gyro error easterly positive:
//
//   true heading = gyro heading + gyro error        (gyro error "low"/E positive, "high"/W negative)
//   deviation    = true heading − variation − compass heading      (wrapped to (−180, 180])
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "binnacle/sea/known_current.hpp"

namespace binnacle {

/// The standard errors (1σ) behind a heading observation's stated uncertainty.
struct HeadingErrors {
    double compass_heading_deg = 0.5;  ///< reading the magnetic compass against the lubber line (swinging card)
    double reference_deg = 0.2;        ///< the reference: gyro (after its known error), GNSS heading
    double variation_deg = 0;          ///< of the variation used (0 when exact)
};

/// One heading comparison reduced to deviation.
struct HeadingObservation {
    double true_heading_deg = 0;     ///< [0, 360)
    double compass_heading_deg = 0;  ///< the compass course KK read at the same moment, [0, 360)
    double variation_deg = 0;
    double deviation_deg = 0;        ///< (−180, 180]
    double m_deviation_deg = 0;      ///< √(m_compass² + m_reference² + m_variation² [+ COG terms])
    std::vector<std::string> warnings;
};

/// Gyro heading (degrees) corrected by the known gyro error (degrees, true = gyro + error). Throws
/// InputError for a non-finite value or a gyro error larger than 10° (not a working gyro).
HeadingObservation observe_gyro(double gyro_heading_deg, double gyro_error_deg, double compass_heading_deg,
                                double variation_deg, const HeadingErrors& errors = {});

/// Parses a gyro error in the navigator's notation: "0.5 high", "1H", "0.5L", "low 1", "1.5E", "0.5W" or
/// a signed number (true = gyro + error: low/E positive, high/W negative). Throws InputError naming the text.
double parse_gyro_error(const std::string& text);

/// GNSS (dual-antenna) true heading. The default reference error 0.2° suits a ~2 m baseline; pass the
/// receiver's stated heading accuracy.
HeadingObservation observe_gnss_heading(double gnss_heading_deg, double compass_heading_deg, double variation_deg,
                                        const HeadingErrors& errors = {});

/// What the course over ground needs besides HeadingErrors.
struct CogConditions {
    double speed_over_ground_kn = 0;   ///< SOG, knots
    double min_speed_kn = 4;           ///< below this the COG is refused
    double drift_deg = 1.0;            ///< 1σ allowance for the unknown drift angle (current and leeway)
    double sog_noise_kn = 0.1;         ///< 1σ GNSS velocity noise, knots: the COG noise is atan(noise/SOG)
    /// A current known from elsewhere (the last velocity circle, a tidal atlas): taken out of the ground
    /// velocity, so that the heading is the direction of (ground velocity − current) and only the leeway is
    /// left unknown. min_speed_kn then applies to the speed through the water.
    std::optional<KnownCurrent> current;
    double leeway_deg = 0.5;           ///< 1σ allowance for the leeway, degrees (used with `current`)
};

/// The course over ground as a stand-in for the true heading: heading = COG only when there is no
/// current and no leeway, so the stated uncertainty adds the drift allowance and the COG noise at this
/// speed: m = √(m_compass² + drift² + atan(noise/SOG)² + m_variation²). Throws InputError (field
/// "speed") when SOG < min_speed_kn, and for non-finite input. Always warns that current and leeway
/// go straight into the deviation. With conditions.current the current is taken out first:
///   w = SOG·u(COG) − c,  heading = direction of w,
///   m = √(m_compass² + leeway² + ((σ_v² + σ_c⊥²)/|w|²)[rad²] + m_variation²),
/// σ_c⊥ the current's standard error across the heading; the warning then names the current and its source.
HeadingObservation observe_course_over_ground(double cog_deg, double compass_heading_deg, double variation_deg,
                                              const CogConditions& conditions, const HeadingErrors& errors = {});

}  // namespace binnacle
