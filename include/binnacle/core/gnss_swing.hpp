// binnacle/core/gnss_swing.hpp -- the swing without a gyro: the compass's deviation from GNSS ground
// velocities on several compass courses, the current solved from the velocity circle (docs/gnss-swing.md).
//
// On leg i the ship steers the compass course KKᵢ at constant engine revolutions. Its velocity over the
// ground is its velocity through the water plus the current c (the direction the current flows towards,
// and its speed):
//
//     gᵢ = V·u(ψᵢ) + c,      u(ψ) = (sin ψ, cos ψ)  (east, north),      ψᵢ = KKᵢ + δ(KKᵢ) + varᵢ,
//
// ψᵢ the true heading, δ the deviation of the exact model (core/model.hpp) with coefficients A…E and var the
// variation. The ground velocities therefore lie on a circle of radius V centred on c. Binnacle fits c, V and
// A…E jointly (weighted least squares, Gauss-Newton from the circle's fit) to the legs' mean ground
// velocities, each with its own covariance: the COG's error across the track, the SOG's along it, the leg's
// speed through the water not quite the same as the others' along the heading, the compass read across it.
// The along-heading equations fix c and V (the circle), the across-heading ones the deviation: so the
// current's error is common to all legs and goes into B and C (σ_B ≈ σ_c/V), which the joint covariance
// states and a swing of the legs' deviations alone would not.
//
// Degrees and knots at this edge; radians inside gnss_swing.cpp.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <istream>
#include <ostream>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "binnacle/core/analysis.hpp"
#include "binnacle/core/coefficients.hpp"

namespace binnacle {

/// One leg of a GNSS swing: the means of one steady run on one compass course.
struct GnssLeg {
    double compass_course_deg = 0;  ///< KK, the compass heading steered (its mean over the leg), [0, 360)
    double cog_deg = 0;             ///< course over ground, degrees true: the direction of the mean ground velocity
    double sog_kn = 0;              ///< speed over ground, knots (> 0): the length of the mean ground velocity
    /// Samples the means are of (≥ 1). cog_sd and sog_sd are the samples' standard deviations: the standard
    /// errors of the means are cog_sd/√n and sog_sd/√n (1 Hz GNSS samples are correlated by the yaw: give
    /// the number of independent samples, about the leg's duration over the yaw period, docs/gnss-swing.md).
    int n = 1;
    std::optional<double> cog_sd_deg;  ///< default GnssSwingOptions::cog_sd_deg
    std::optional<double> sog_sd_kn;   ///< default GnssSwingOptions::sog_sd_kn
    std::optional<double> variation_deg;  ///< this leg's variation (easterly positive); default the swing's
    std::string note;
    long line = 0;  ///< source line (0 when not read from a file)
};

/// A deviation observed directly on one compass course (a transit, a charted mark's bearing): the single
/// visual reference of Moncunill Marimón et al. (2023). Checked against the circle, then used as one more
/// equation of the fit.
struct GnssReference {
    double compass_course_deg = 0;  ///< KK the reference was taken on
    double deviation_deg = 0;       ///< δ observed there, easterly positive
    double sd_deg = 0.3;            ///< its standard error, degrees (> 0)
};

/// Parses the reference as --reference takes it: "KK,DEV[,SD]", the compass course (045, NE, 45°30'),
/// the deviation observed there (1.5E, 2W, -0.8) and its standard error in degrees (> 0, at most 10;
/// default 0.3). Throws InputError naming `source` and the part at fault.
GnssReference parse_gnss_reference(const std::string& text, const std::string& source);

struct GnssSwingOptions {
    double variation_deg = 0;  ///< for legs without their own, easterly positive
    /// Standard errors of the leg means, when the leg does not give its own sample standard deviations.
    double cog_sd_deg = 0.5;
    double sog_sd_kn = 0.05;
    /// How far one leg's speed through the water differs from the others' at the same revolutions (knots,
    /// along the heading): the circle's own scatter. 1 % of the speed is a calm day's figure.
    double speed_sd_kn = 0.05;
    /// The compass course as steered and read, the error of its leg mean, degrees (across the heading).
    double compass_sd_deg = 0.3;
    std::optional<GnssReference> reference;
    /// Flag legs whose whitened residual exceeds this (default 3).
    double flag_sigma = 3.0;
    /// A leg slower over the ground than this (knots) gets a warning: receivers' COG is poor or frozen there.
    double slow_sog_kn = 1.0;
};

/// One leg against the fit.
struct GnssLegResult {
    double compass_course_deg = 0;
    double true_heading_deg = 0;   ///< direction of (gᵢ − c): the leg's own true heading, [0, 360)
    double deviation_deg = 0;      ///< true_heading − variation − compass_course: the leg's observed δ
    double m_deviation_deg = 0;    ///< its standard error from the leg's own noise (the current's is common)
    double fitted_deg = 0;         ///< δ of the fitted curve on this compass course
    double residual_deg = 0;       ///< deviation − fitted
    double along_residual_kn = 0;  ///< along the heading: (gᵢ − ĝᵢ)·u(ψᵢ), knots (the circle's misfit)
    double across_residual_kn = 0; ///< across it, knots
    double drift_angle_deg = 0;    ///< COG − true heading: what taking COG for the heading would be off by
    double whitened = 0;           ///< √(eᵢᵀΣᵢ⁻¹eᵢ) of the leg's ground-velocity misfit
    bool flagged = false;
    long line = 0;
};

struct GnssCurrent {
    double set_deg = 0;      ///< direction the current flows towards, degrees true, [0, 360)
    double drift_kn = 0;     ///< its speed, knots
    double east_kn = 0, north_kn = 0;
    std::optional<double> set_sd_deg, drift_sd_kn;  ///< standard errors (absent when nothing is left over)
    std::optional<double> east_sd_kn, north_sd_kn;
};

/// The reference checked against the circle before it is used.
struct GnssReferenceCheck {
    GnssReference reference;
    double circle_deg = 0;      ///< δ on its compass course from the legs alone
    double circle_sd_deg = 0;   ///< that δ's standard error
    double difference_deg = 0;  ///< reference − circle
    double z = 0;               ///< difference / √(sd² + circle_sd²)
};

struct GnssSwing {
    /// The coefficients as a swing analysis: exact A…E and their standard errors (from the joint fit),
    /// the legs' δ as its residuals, the distinct headings, warnings. What `swing record` keeps.
    SwingAnalysis swing;
    GnssCurrent current;
    double speed_kn = 0;                   ///< V, the speed through the water
    std::optional<double> speed_sd_kn;
    std::vector<GnssLegResult> legs;       ///< in input order
    int equations = 0, unknowns = 0;       ///< 2 per leg (+1 with a reference); c, V, A…E
    /// √(χ²/(equations − unknowns)): the scatter against what the legs' errors expect (1 when they are
    /// right). The standard errors are the stated errors' (first order), multiplied by this ratio when it
    /// is above 1, never divided (docs/gnss-swing.md). Absent with no degrees of freedom.
    std::optional<double> scatter_ratio;
    int iterations = 0;
    /// The joint covariance of the exact A…E (row-major 5 × 5, dimensionless², scaled as the standard
    /// errors are), all zero with no degrees of freedom: for the error of the fitted deviation curve on any
    /// course (the deviation monitor without a gyro, monitor.hpp).
    std::array<double, 25> coefficient_covariance{};
    std::optional<GnssReferenceCheck> reference_check;
    std::vector<std::string> warnings;
};

inline constexpr std::size_t gnss_legs_csv_max_line = 4096;
inline constexpr std::size_t gnss_legs_csv_max_rows = 10000;

/// Reads the legs of a GNSS swing from CSV: the header names the columns, in any order, `compass_course`,
/// `cog` and `sog` (required: the means of one leg each, degrees compass, degrees true, knots) and, when
/// wanted, `n`, `cog_sd`, `sog_sd`, `variation` and `note`. Courses in the navigator's notation (045, NE,
/// 45°30'), the variation as 3.5E or -3.5. `source` names the input in messages. Throws InputError naming
/// the line, the column and the reason.
std::vector<GnssLeg> read_gnss_legs_csv(std::istream& in, const std::string& source);

/// The standard errors of one leg's mean ground velocity (knots), as gnss_swing weighs it: along the track
/// the SOG's, sog_sd/√n; across it the COG's times the SOG, sog·cog_sd/√n, never less than the SOG's (a
/// GNSS velocity's noise is about the same in every direction). The leg's own sds, else the options'.
/// What the velocity-circle picture draws as each leg's 1-σ error ellipse (render/pictures.hpp).
struct GnssLegVelocityError {
    double along_kn = 0;   ///< along the COG
    double across_kn = 0;  ///< across it
};
GnssLegVelocityError leg_velocity_error(const GnssLeg& leg, const GnssSwingOptions& options);

/// Writes legs as the CSV read_gnss_legs_csv reads back: the header `compass_course,cog,sog,n,cog_sd,sog_sd`,
/// then `variation` and `note` when some leg has one; the compass course exactly (exact_decimal), COG to
/// 0.01°, SOG and the standard deviations to 0.001 kn or ° (a standard deviation never below 0.001, a COG
/// of 359.995 or more written 0.00), an absent standard deviation or variation as an empty field. Throws
/// InputError (nothing written) for a leg the reader would refuse: a value out of its range or a line
/// longer than gnss_legs_csv_max_line.
void write_gnss_legs_csv(std::ostream& out, std::span<const GnssLeg> legs);

/// The velocity-circle swing. Needs at least 5 legs on distinct compass courses around the circle (A…E):
/// throws InputError naming the reason for fewer, for legs all within one half circle, for a SOG ≤ 0, or
/// when the fit does not converge.
GnssSwing gnss_swing(std::span<const GnssLeg> legs, const GnssSwingOptions& options = {});

/// The circle alone (3 or more legs): c and V, each leg's true heading and δ, no coefficients. For a
/// swing of 3 or 4 legs, and the start of gnss_swing. Throws InputError for fewer than 3 legs or legs
/// that do not determine a circle.
struct VelocityCircle {
    double east_kn = 0, north_kn = 0;  ///< the centre: the current
    double speed_kn = 0;               ///< the radius: V
    double rms_kn = 0;                 ///< RMS distance of the legs' velocities from the circle
};
VelocityCircle fit_velocity_circle(std::span<const GnssLeg> legs);

/// The Monte Carlo check of gnss_swing's standard errors: `runs` swings with the legs' velocities and
/// compass courses redrawn from their stated errors (times the scatter ratio when above 1) about the
/// fitted circle and curve (the reference too), each fitted again. The spreads, to set beside GnssSwing's first-order standard errors.
struct GnssSwingMonteCarlo {
    int runs = 0;
    int failed = 0;                   ///< runs whose fit was refused
    CoefficientsDeg coefficients_sd;  ///< degrees, of the exact coefficients × 180/π
    double east_sd_kn = 0, north_sd_kn = 0, drift_sd_kn = 0, set_sd_deg = 0, speed_sd_kn = 0;
};
GnssSwingMonteCarlo gnss_swing_monte_carlo(std::span<const GnssLeg> legs, const GnssSwingOptions& options,
                                           const GnssSwing& fitted, int runs, std::uint64_t seed = 1);

}  // namespace binnacle
