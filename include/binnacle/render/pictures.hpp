// binnacle/render/pictures.hpp -- the pictures adjusters use, as standalone SVG documents with real <text>
// (docs/pictures.md): the deviation curve against the observations, the Napier diagram, the accuracy of
// the single-course method by compass course (the seed's Fig. 1), the history of B and C, and the
// velocity circle of a GNSS swing.
//
// Conventions (docs/conventions.md): degrees at this edge, radians inside; deviation easterly positive,
// labelled in the navigator's notation ("2°E", "1.5°W"); courses in three digits ("045°").
// Every drawn datum that a program may want to check carries data-* attributes with the plotted value in
// degrees (data-compass-course, data-deviation, data-value …); the pixel position follows from the
// picture's documented geometry (the chart frames carry their data ranges: <rect class="plot-frame"
// data-x-min … data-y-max>). Curves are additionally sampled as <circle r="0" class="…-sample"> (not
// drawn) every 5° of compass course, at the exact curve value.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "binnacle/single_course/accuracy.hpp"
#include "binnacle/core/coefficients.hpp"
#include "binnacle/core/gnss_swing.hpp"
#include "binnacle/core/observation.hpp"
#include "binnacle/record/record.hpp"
#include "binnacle/single_course/single_course.hpp"

namespace binnacle {

/// What the curve pictures say about the table they draw.
struct TableLabel {
    std::string title;             ///< the picture's title; a default when empty
    std::optional<double> lambda;  ///< λ of the table, shown in the note when known
    std::string note;              ///< appended to the note line (e.g. the table's source and date)
};

// ---- 1. the deviation curve against the observations ---------------------------------------------

struct CurvePictureOptions {
    TableLabel label;
    /// The ±limit band (degrees, > 0), e.g. the Register's 3°; nullopt: no band.
    std::optional<double> limit_deg = 3.0;
};

/// The exact deviation curve δ(KK) of the table (model.hpp deviation_on_compass_course, eq. (1) in closed
/// form) over compass course KK = 0…360° (a path sampled every 0.5°), the observations as dots with a stem
/// from the curve to each (its residual r = δ_observed − δ(KK)), and, when there are observations, a second
/// panel of the residuals alone. The ±limit band is shaded. The x axis is KK in degrees (000…360, ticks
/// every 45°); the y axis δ in degrees with ticks labelled E/W ("2°E", "0°", "2°W").
/// Markup: <circle class="curve-sample" data-compass-course data-deviation> every 5°;
/// <circle class="observation" data-compass-course data-deviation data-curve data-residual> per observation;
/// <line class="residual-bar" …> in the residual panel; frames "curve" and "residuals".
/// Throws DomainError when the table's ship cannot show every compass course (model.hpp), InputError for a
/// non-finite observation or limit.
std::string deviation_curve_svg(const Coefficients& table, std::span<const Observation> observations,
                                const CurvePictureOptions& options = {});

// ---- 2. the Napier diagram -------------------------------------------------------------------------

struct NapierPictureOptions {
    TableLabel label;
};

/// The Napier diagram (J. R. Napier, 1850s; Bowditch, Admiralty Manual of Navigation): a vertical centre
/// line graduated in compass course, 000° at the top increasing downward, crossed at every 15° by a
/// "dotted" line and a "plain" line, each at 60° to it, so that the three lines form equilateral
/// triangles. Deviation is laid off along the dotted line through the compass course, easterly to the
/// right, westerly to the left, at the scale of the centre line (s pixels per degree for both).
///
/// Geometry (pixels, x to the right, y downward; the centre line at x = x_c, course v at y = y(v) =
/// y_0 + s·v): the dotted line through KK has the direction (sin 60°, cos 60°), i.e. down and to the right;
/// the plain lines the direction (−sin 60°, cos 60°). The point for compass course KK and deviation δ
/// (degrees, east +) is therefore
///     x = x_c + s·δ·sin 60° = x_c + s·δ·√3/2,      y = y(KK) + s·δ·cos 60° = y(KK + δ/2),
/// at distance s·|δ| from the centre line's KK, on the right for δ > 0. Going back from it along the plain
/// line, x_c − x = −s·δ√3/2 = t·(−sin 60°) gives t = s·δ, so the plain line meets the centre line at
/// y(KK + δ/2) + s·δ·cos 60° = y(KK + δ): the magnetic course MK = KK + δ (compass → magnetic: out along
/// the dotted line, back along the plain line; magnetic → compass the other way round). The curve through
/// these points for every KK is the deviation curve; observations are plotted the same way, with their
/// residual drawn along the dotted line from the curve's point to the observation's.
/// The centre line is cut into four columns (000–090, 090–180, 180–270, 270–360), each drawn a little
/// beyond its ends (by half the deviation scale) so that the curve near a column's end is seen whole;
/// s = 8 px/° while the largest deviation is within 10°, smaller beyond (the columns get shorter).
/// Markup: <g class="napier-column" data-course-start data-course-end data-centre-x data-y0 data-scale>
/// (y0: the y of course 0 for this column, so y(v) = y0 + s·v with v continued beyond 360 or below 0);
/// <line class="centre-tick" data-course>; <circle class="curve-sample" data-compass-course
/// data-deviation> every 5° of KK; <circle class="observation" data-compass-course data-deviation
/// data-residual>. A course near a column end appears in both columns it is drawn in.
/// Throws as deviation_curve_svg.
std::string napier_diagram_svg(const Coefficients& table, std::span<const Observation> observations,
                               const NapierPictureOptions& options = {});

// ---- 3. the accuracy of the single-course method (the seed's Fig. 1) ------------------------------

/// The two drawings of Fig. 1 the program makes (each output is fixed by the golden set).
enum class AccuracyPictureStyle {
    full,       ///< `binnacle plot accuracy`: eq. (16) dashed, the best courses, the observed course (below)
    line_plot,  ///< `binnacle accuracy --plot`: through render_line_plot, solid the exact solution's m_ΔB and
                ///< m_ΔC on KK = 0…360° every 1°, dashed the seed's eq. (17) (not for the seed's own ship);
                ///< only `seed_ship` below applies
};

struct AccuracyPictureOptions {
    std::string title;                            ///< a default when empty
    std::optional<double> observed_course_deg;   ///< marks the course of an observation (0…360)
    std::string note;                             ///< appended to the note line
    AccuracyPictureStyle style = AccuracyPictureStyle::full;
    /// line_plot: the table is the seed's ideal ship (H_k ≈ H, λ ≈ 1, no table given): the eq. (17) curves
    /// coincide with the exact ones and are left out, and the note says so.
    bool seed_ship = false;
};

/// m_ΔB and m_ΔC (degrees) against compass course KK = 0…360° for these error levels (accuracy.hpp
/// accuracy_on_course, every 1°): solid, the general first-order form through the exact solution; dashed,
/// the seed's eq. (16),
///     m_ΔB² = m_δ² sin²KK + [m_Hk²/(λ²H²) + H_k² m_H²/(λ²H⁴) + H_k² m_λ²/(λ⁴H²)] cos²KK,
///     m_ΔC² = m_δ² cos²KK + [same bracket] sin²KK,
/// with H_k/H the table's on each course. The best courses (best_courses: B and C together, B alone,
/// C alone) are marked and labelled; the observed course, when given, by a vertical line with both values.
/// The note gives the error levels m_δ (°), m_Hk, m_H, m_λ (%).
/// Markup: <circle class="accuracy-sample" data-series="m_dB|m_dC|m_dB_eq16|m_dC_eq16"
/// data-compass-course data-value> every 5°; <g class="best-course" data-kind="balanced|B|C"
/// data-compass-course data-value>; <g class="observed-course" data-compass-course data-m-db data-m-dc>.
/// The line_plot style is described with AccuracyPictureStyle.
/// Throws InputError for bad error levels or course, DomainError for an unphysical table.
std::string accuracy_svg(const CompassTable& table, const ActualizeErrors& errors,
                         const AccuracyPictureOptions& options = {});

// ---- 4. the history of B and C ---------------------------------------------------------------------

struct HistoryPictureOptions {
    std::string title;  ///< a default when empty
    std::string note;   ///< appended to the note line (vessel, compass)
};

/// B and C (degrees) of one compass against the date, in two panels (B above, C below) on one time axis
/// (days; ticks on the first of January, or of every 1/2/3/6 months for a short record, labelled "2027" or
/// "2027-04"). Full adjustments: filled squares with ±se_B, ±se_C error bars where the standard errors
/// exist; actualizations: open circles at the restored B, C with ±m_ΔB, ±m_ΔC bars where stored. The
/// table's B_T, C_T (the B, C of each full adjustment) are drawn as a dashed step line from each
/// adjustment's date to the next one's (the last to the axis end). Adjustments and actualizations on the
/// same date are both drawn (square and circle, same x). A single point gets a year's axis around it.
/// No adjustment and no actualization at all: a valid picture saying "No full adjustment or
/// actualization recorded" (not an error: the workbench shows it as it is).
/// Markup: <g class="history-point" data-kind="adjustment|actualization" data-coefficient="B|C"
/// data-date data-value [data-se]> with a <line class="error-bar"> inside when there is a standard error;
/// <line class="table-reference" data-coefficient data-from data-to data-value>.
/// Throws InputError (field "date") for a date that is not YYYY-MM-DD, or a non-finite value.
std::string history_svg(const std::vector<Adjustment>& adjustments, const std::vector<Actualization>& actualizations,
                        const HistoryPictureOptions& options = {});

// ---- 5. the velocity circle of a GNSS swing ----------------------------------------------------------

struct VelocityCirclePictureOptions {
    std::string title;  ///< a default when empty
    std::string note;   ///< appended to the note line (the legs' source)
    /// The options the swing was fitted with: the legs' default COG/SOG standard deviations, for the
    /// error ellipses (leg_velocity_error).
    GnssSwingOptions swing_options;
    /// How many times the residual arrows are drawn longer than they are (> 0, at most 1000); nullopt:
    /// chosen so that the largest is about a tenth of the circle's radius (1, 2 or 5 × 10ⁿ, at least 1).
    /// The factor is written in the legend and on <g class="residuals" data-exaggeration>.
    std::optional<double> residual_exaggeration;
};

/// The velocity circle of a GNSS swing (core/gnss_swing.hpp; docs/gnss-swing.md), two panels.
///
/// Above, the plane of ground velocities in knots, north up and east to the right at one scale in both
/// directions (ticks in knots on both axes; frame "velocity", data x = east, y = north): the fitted circle
/// of radius V (the speed through the water) about the current c; the origin; the current vector from the
/// origin to the centre, labelled with its set (degrees true, where it flows to) and drift; each leg's
/// measured mean ground velocity gᵢ (COG, SOG) as a dot with its 1-σ error ellipse (leg_velocity_error:
/// along and across the COG); the leg's line from the centre in the direction of its true heading ψᵢ (the
/// direction of gᵢ − c), labelled beyond the circle with the compass course steered; and the residual
/// eᵢ = gᵢ − ĝᵢ, ĝᵢ = c + V·u(ψ̂ᵢ) the fitted curve's point on the circle (ψ̂ᵢ = ψᵢ − residualᵢ), as an
/// arrow from ĝᵢ of k·eᵢ (k the stated exaggeration). A flagged leg is drawn in red.
/// Below, the legs' deviations δᵢ (dots with ±m_δᵢ bars) against the compass course with the fitted
/// curve (frame "deviations", as deviation_curve_svg), and, as open circles, what taking COG for the
/// heading would have given (δᵢ + drift angleᵢ).
/// Markup: <circle class="velocity-circle" data-east-kn data-north-kn data-radius-kn>; <line
/// class="current-vector" data-set data-drift-kn>; per leg <g class="leg" data-line data-compass-course
/// data-cog data-sog data-true-heading data-deviation data-residual data-flagged> holding a <title> (its
/// note), <circle class="leg-velocity" data-east-kn data-north-kn>, <ellipse class="leg-ellipse"
/// data-along-kn data-across-kn>, <line class="heading-line">, <line class="residual-arrow"
/// data-east-kn data-north-kn> (the unexaggerated eᵢ); <circle class="leg-deviation" data-compass-course
/// data-deviation data-fitted data-residual>, <circle class="cog-deviation" …>; <circle
/// class="curve-sample" data-compass-course data-deviation> every 5°.
/// Throws InputError when the legs are not the ones the swing was fitted to (their number differs), or
/// for a bad exaggeration; DomainError for an unphysical curve.
std::string velocity_circle_svg(const GnssSwing& swing, const std::vector<GnssLeg>& legs,
                                const VelocityCirclePictureOptions& options = {});

}  // namespace binnacle
