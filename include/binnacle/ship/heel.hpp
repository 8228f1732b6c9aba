// binnacle/ship/heel.hpp -- Poisson's third equation, heel and trim, heeling error, the vertical force and the
// heeling magnet (docs/heel.md).
//
// The ship of simulator.hpp plus Poisson's vertical equation (Poisson 1824; Smith & Evans 1862)
//     Z' = gX + hY + (1 + k)Z + R        (g, h, k dimensionless; R in nT, along the ship's z, down when upright)
// in the ship's frame (x forward, y starboard, z down). The ship is heeled by i (starboard side down
// positive) and trimmed by t (bow down positive): the ship's frame is the level heading frame rotated first
// by the trim about the athwartship axis, then by the heel about the ship's own fore-and-aft axis. The
// compass card is gimballed (outer gimbal axis fore-and-aft) and stays level: it senses the horizontal
// components of the field at the compass, and its lubber line lies along the horizontal projection of the
// keel, whose azimuth is the magnetic course θ. Everything here is computed from those rotations and the
// three equations; the classical small-heel formulas are derived in docs/heel.md and checked against the
// exact simulation by the tests.
//
// Units: fields in nT; courses, deviations, heeling errors in radians inside (the `_rad` members); heel,
// trim and roll amplitude in degrees at this edge (ShipAttitude); J and the other heeling coefficients are
// dimensionless — radians of deviation per radian of heel, i.e. degrees per degree.
#pragma once

#include "binnacle/ship/simulator.hpp"

namespace binnacle {

/// A ship with all three of Poisson's equations: the horizontal parameters of `PoissonShip` (a..f, P, Q)
/// and the vertical equation's g, h, k (dimensionless) and R (nT, positive down along the ship's z).
struct PoissonShip3D {
    PoissonShip horizontal;       ///< a, b, c, d, e, f, P, Q
    double g = 0, h = 0, k = 0;  ///< vertical soft iron, dimensionless: Z' = gX + hY + (1 + k)Z + R
    double R = 0;                 ///< vertical permanent magnetism at the compass, nT (ship's z, down)
};

/// The ship's attitude, degrees (the user-facing edge).
struct ShipAttitude {
    double heel_deg = 0;  ///< heel i about the fore-and-aft axis, starboard side down positive, |i| ≤ 60°
    double trim_deg = 0;  ///< trim t about the athwartship axis, bow down positive, |t| ≤ 30°
};

/// One heading of the heeled/trimmed ship: the upright quantities of `SimulatedHeading` plus the level
/// (earth-vertical) component of the field at the compass.
struct HeeledHeading {
    double magnetic_course_rad = 0;  ///< θ, azimuth of the keel's horizontal projection, [0, 2π)
    double compass_course_rad = 0;   ///< KK read against the lubber line, [0, 2π)
    double deviation_rad = 0;        ///< δ = θ − KK, (−π, π]
    double hk_ratio = 1;             ///< horizontal field at the compass / H
    double vertical_force = 0;       ///< earth-vertical field at the compass, nT, positive down
};

/// The exact simulation: the ship on magnetic course θ (radians) with the given attitude. Throws InputError
/// for a heel beyond ±60°, a trim beyond ±30°, non-finite input or H ≤ 0; DomainError when there is no
/// horizontal field at the compass. At zero attitude it is `on_magnetic_course(ship.horizontal, …)` plus
/// the vertical force.
HeeledHeading on_magnetic_course(const PoissonShip3D& ship, const EarthField& field, double magnetic_course_rad,
                                 const ShipAttitude& attitude);

/// The heeling error, exact: δ(θ, attitude) − δ(θ, upright), radians, (−π, π]. (On a magnetic course: the
/// ship holds her heading while she heels.)
double heeling_error(const PoissonShip3D& ship, const EarthField& field, double magnetic_course_rad,
                     const ShipAttitude& attitude);

/// The upright vertical force at the compass on magnetic course θ, nT:
///     Z'(θ) = gH cos θ − hH sin θ + (1 + k)Z + R.
double vertical_force_upright(const PoissonShip3D& ship, const EarthField& field, double magnetic_course_rad);

/// What a vertical force instrument (or a dip needle / heeling adjuster balanced ashore) reads aboard,
/// ship upright on magnetic course θ, as a ratio to the shore value: Z'(θ)/Z. Throws DomainError at the
/// magnetic equator (Z = 0).
double vertical_force_ratio(const PoissonShip3D& ship, const EarthField& field, double magnetic_course_rad);

/// μ = 1 + k + R/Z: the vertical force ratio averaged over the headings (the g, h terms average out; it is
/// also the mean of the readings on opposite headings). Throws DomainError when Z = 0.
double mean_vertical_force_ratio(const PoissonShip3D& ship, const EarthField& field);

/// Derivatives of the exact deviation with respect to the attitude at zero attitude, on magnetic course θ:
/// exact in the ship's parameters (closed forms of docs/heel.md §3, §5, §8), dimensionless (rad/rad).
struct AttitudeDerivatives {
    double heel = 0;            ///< ∂δ/∂i
    double heel_second = 0;     ///< ∂²δ/∂i², per radian²
    double heel_field_second = 0;  ///< the direction of the mean field: (Fx Fy'' − Fy Fx'')/ρ², per radian²
    double trim = 0;            ///< ∂δ/∂t
};
AttitudeDerivatives attitude_derivatives(const PoissonShip3D& ship, const EarthField& field,
                                         double magnetic_course_rad);

/// The classical heeling-error coefficients, first order in heel and in the ship's parameters
/// (docs/heel.md §4). With i and t in radians and KK the compass course,
///   heeling error ≈ i·(J0 + J cos KK + J_sin sin KK + J_cos2 cos 2KK + J_sin2 sin 2KK),
///   trim error    ≈ t·(J_trim sin KK + …)   (J_trim only; the rest in docs/heel.md §5),
/// all dimensionless (degrees of deviation per degree of heel):
///   J      = [(e − k)Z − R]/(λH) = [(1 + e) − μ]·(Z/H)/λ,   J_sin = bZ/(λH),
///   J0     = (c − g)/(2λ),   J_cos2 = −(c + g)/(2λ),   J_sin2 = (f + h)/(2λ),
///   J_trim = [(a − k)Z − R]/(λH) = [(1 + a) − μ]·(Z/H)/λ.
struct HeelingCoefficients {
    double J = 0, J_sin = 0, J0 = 0, J_cos2 = 0, J_sin2 = 0;
    double J_trim = 0;
};
HeelingCoefficients heeling_coefficients(const PoissonShip3D& ship, const EarthField& field);

/// The classical approximation of the heeling error, radians, on compass course KK (radians) at heel i
/// (degrees): i·(J0 + J cos KK + J_sin sin KK + J_cos2 cos 2KK + J_sin2 sin 2KK), i in radians.
double heeling_error_classical(const HeelingCoefficients& j, double compass_course_rad, double heel_deg);

/// The vertical force ratio that removes J: μ* = 1 + e = λ(1 − D) (exact identity, D = (a − e)/2λ). The
/// classical rule "set the vertical force instrument to λ times the shore value" is this when D = 0.
double target_vertical_force_ratio(const PoissonShip& ship) noexcept;
/// The same from the swing's λ and exact D (dimensionless): λ(1 − D).
double target_vertical_force_ratio(double lambda, double D) noexcept;

/// The heeling magnet: a vertical permanent magnet under the compass adds ΔR (nT) to R and nothing to the
/// horizontal field when upright. Returns the ship with R + ΔR.
PoissonShip3D with_heeling_magnet(const PoissonShip3D& ship, double delta_R_nT);

/// ΔR (nT) that makes J = 0 at this place: ΔR = (e − k)Z − R (then μ = 1 + e).
double heeling_magnet_for_J(const PoissonShip3D& ship, const EarthField& field);

/// ΔR (nT) that makes the exact first-order heeling error ∂δ/∂i vanish on magnetic course θ. Linear in R:
/// ∂δ/∂i = (Fx·ΔFy − Fy·ΔFx)/ρ² with ∂ΔFy/∂R = −1. Throws DomainError near east/west (|Fx| < 0.1ρ), where a
/// vertical magnet has (almost) no effect on the heeling error.
double heeling_magnet_for_course(const PoissonShip3D& ship, const EarthField& field, double magnetic_course_rad);

/// ΔR (nT) that brings the vertical force instrument, read upright on magnetic course θ, to
/// target_ratio × Z: ΔR = target_ratio·Z − Z'(θ). With target 1 + e on a north or south heading this is
/// heeling_magnet_for_course there whenever b·Fy = 0 (docs/heel.md §6). Throws InputError for a
/// non-finite or non-positive target.
double heeling_magnet_for_vfi(const PoissonShip3D& ship, const EarthField& field, double magnetic_course_rad,
                              double target_ratio);

/// A ship rolling on a steady magnetic course θ: i(t) = i₀ sin(2πt/T) (quasi-static: the card follows the
/// field at every instant; the period T does not enter a time average over whole periods).
struct RollingResult {
    double mean_error_rad = 0;         ///< exact ⟨δ(i(t))⟩ − δ(0) over one period (simulated)
    double amplitude_rad = 0;          ///< exact half peak-to-peak of δ(i(t)) over the period
    double mean_field_error_rad = 0;   ///< exact: direction of the time-averaged horizontal field − δ(0)
    double predicted_mean_rad = 0;     ///< ¼ ∂²δ/∂i² i₀² (the linear term averages to zero)
    double predicted_amplitude_rad = 0;  ///< |∂δ/∂i| i₀
    double predicted_mean_field_rad = 0;  ///< ¼ (Fx Fy'' − Fy Fx'')/ρ² i₀²
};
/// `samples` equally spaced instants per period (the trapezoid rule; ≥ 8). Roll amplitude |i₀| ≤ 60°,
/// degrees; trim_deg a steady trim (≤ 30°) held while rolling (the predictions assume zero trim).
RollingResult rolling_heeling_error(const PoissonShip3D& ship, const EarthField& field, double magnetic_course_rad,
                                    double roll_amplitude_deg, int samples = 720, double trim_deg = 0.0);

}  // namespace binnacle
