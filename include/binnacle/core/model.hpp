// binnacle/core/model.hpp -- the exact deviation model (docs/model.md §3-§5).
//
// From Poisson's equations in the ship's frame (x forward, y to starboard, z down) the field at the compass,
// divided by λH and written as a complex number in the frame of magnetic north, is
//
//     h·e^{iδ} = (1 + iA) + (B + iC)·e^{iθ} + (D + iE)·e^{2iθ},      h = H_k/(λH),
//
// θ the magnetic course, δ the deviation, H_k the horizontal field at the compass, H the Earth's.
// Its imaginary and real parts on the compass course KK = θ − δ are the seed's eqs. (1) and (4):
//
//     sin δ = A cos δ + B sin KK + C cos KK + D sin(2KK + δ) + E cos(2KK + δ)              (1)
//     H_k/(λH) = cos δ + A sin δ + B cos KK − C sin KK + D cos(2KK + δ) − E sin(2KK + δ)    (4)
//
// All angles in radians here; the CLI and the value types of angle.hpp carry degrees.
#pragma once

#include <array>

#include "binnacle/core/coefficients.hpp"

namespace binnacle {

/// Deviation and directive-force ratio on one heading.
struct HeadingSolution {
    double deviation_rad = 0;  ///< δ, easterly positive, (-π, π]
    double hk_ratio = 1;       ///< H_k/(λH), dimensionless, > 0
};

/// δ on the compass course KK: eq. (1) solved in closed form. Writing
///     p = 1 − D cos 2KK + E sin 2KK,  q = A + D sin 2KK + E cos 2KK,  r = B sin KK + C cos KK,
/// eq. (1) is p sin δ − q cos δ = r, i.e. sin(δ − φ) = r/R with R = √(p² + q²), φ = atan2(q, p); of the
/// two roots the one with H_k > 0 (the north end of the card toward the field) is taken, the principal
/// root first. Throws DomainError when |r| > R: no magnetic heading shows this compass course (a ship's
/// field comparable to the Earth's).
HeadingSolution solve_on_compass_course(const Coefficients& c, double compass_course_rad);

/// δ on the compass course KK (radians): solve_on_compass_course(...).deviation_rad.
double deviation_on_compass_course(const Coefficients& c, double compass_course_rad);

/// δ and H_k/(λH) on the magnetic course θ, exactly: the argument and modulus of
///     h e^{iδ} = (1 + iA) + (B + iC)e^{iθ} + (D + iE)e^{2iθ}.
HeadingSolution solve_on_magnetic_course(const Coefficients& c, double magnetic_course_rad);
double deviation_on_magnetic_course(const Coefficients& c, double magnetic_course_rad);

/// The seed's eq. (4): H_k/(λH) on compass course KK with deviation δ (radians).
double directive_force_ratio(const Coefficients& c, double compass_course_rad, double deviation_rad) noexcept;

/// The residual of eq. (1): sin δ − A cos δ − B sin KK − C cos KK − D sin(2KK+δ) − E cos(2KK+δ).
/// Zero on the model's curve.
double equation1_residual(const Coefficients& c, double compass_course_rad, double deviation_rad) noexcept;

/// One observation's row of eq. (1) as a linear equation in A…E, with δ observed on the compass course KK
/// (radians): a·(A, B, C, D, E) = rhs, a = [cos δ, sin KK, cos KK, sin(2KK+δ), cos(2KK+δ)], rhs = sin δ,
/// all dimensionless. The swing's least squares (analyze_swing) and the monitor's running estimate are
/// built of these rows (each divided by equation1_slope to make the misfit radians of δ).
struct Equation1Row {
    std::array<double, 5> a{};  ///< the coefficients of A, B, C, D, E
    double rhs = 0;             ///< sin δ
};
Equation1Row equation1_row(double compass_course_rad, double deviation_rad) noexcept;

/// ∂(eq. (1) residual)/∂δ = cos δ + A sin δ − D cos(2KK+δ) + E sin(2KK+δ): converts a misfit of eq. (1)
/// into radians of deviation.
double equation1_slope(const Coefficients& c, double compass_course_rad, double deviation_rad) noexcept;

/// The approximate model, all in degrees: A + B sin KK + C cos KK + D sin 2KK + E cos 2KK.
double approximate_deviation_deg(const CoefficientsDeg& c, double compass_course_deg) noexcept;

}  // namespace binnacle
