// binnacle/core/coefficients.hpp -- the deviation coefficients A..E, exact and approximate.
//
// Exact coefficients (Smith & Evans' 𝔄, 𝔅, ℭ, 𝔇, 𝔈; the seed's A..E in eq. (1)) are dimensionless ratios
// of forces (docs/model.md §2):
//     A = (d - b)/2λ,  B = (P + cZ)/λH,  C = (Q + fZ)/λH,  D = (a - e)/2λ,  E = (d + b)/2λ,
//     λ = 1 + (a + e)/2.
// The approximate model δ ≈ A° + B° sin KK + C° cos KK + D° sin 2KK + E° cos 2KK works with degrees.
// Binnacle's user-facing "coefficients in degrees" are the exact ones × 180/π (the first-order relation,
// and the contract of `binnacle analyze --json`); `fourier_coefficients` gives the approximate model that
// fits the exact curve best, when the difference matters.
#pragma once

#include <array>

namespace binnacle {

/// Exact deviation coefficients, dimensionless.
struct Coefficients {
    double A = 0, B = 0, C = 0, D = 0, E = 0;
    friend constexpr bool operator==(const Coefficients&, const Coefficients&) = default;
};

/// Coefficients in degrees (exact × 180/π, or the approximate model's own degree coefficients).
struct CoefficientsDeg {
    double A = 0, B = 0, C = 0, D = 0, E = 0;
    friend constexpr bool operator==(const CoefficientsDeg&, const CoefficientsDeg&) = default;
};

/// The five values in the order A, B, C, D, E.
constexpr std::array<double, 5> as_array(const CoefficientsDeg& c) noexcept { return {c.A, c.B, c.C, c.D, c.E}; }
constexpr std::array<double, 5> as_array(const Coefficients& c) noexcept { return {c.A, c.B, c.C, c.D, c.E}; }

/// Exact (dimensionless) → degrees, × 180/π each.
CoefficientsDeg to_degrees(const Coefficients& c) noexcept;
/// Degrees → exact (dimensionless), × π/180 each. Throws InputError if any is not finite.
Coefficients from_degrees(const CoefficientsDeg& c);

/// The approximate model's coefficients (degrees) that fit the exact deviation curve δ(KK) best in the
/// least-squares sense over the whole circle: the Fourier coefficients of δ(KK) up to 2KK,
///   A° = mean δ, B° = 2·mean(δ sin KK), C° = 2·mean(δ cos KK), D° = 2·mean(δ sin 2KK), E° = 2·mean(δ cos 2KK),
/// evaluated on 720 equally spaced compass courses (the trapezoid rule, spectrally exact for this smooth
/// periodic curve). Throws DomainError if the ship cannot show every compass course.
CoefficientsDeg fourier_coefficients(const Coefficients& exact);

/// The inverse: the exact coefficients whose curve fits the approximate curve (degrees) best, by the exact
/// linear least squares of eq. (1) on 720 equally spaced compass courses. Round trip with
/// fourier_coefficients is exact only where the approximate curve is itself an exact curve.
Coefficients exact_from_approximate(const CoefficientsDeg& approximate);

/// The seed's constants for the single-course method (eqs. (12)), kept after each full adjustment:
/// M = A − E, N = 1 + D, U = A + E, V = 1 − D with the exact (dimensionless) A, D, E.
/// M and U are angles in radians here (print them × 180/π); N and V are dimensionless.
struct SeedConstants {
    double M = 0, N = 1, U = 0, V = 1;
};
SeedConstants seed_constants(const Coefficients& c) noexcept;

}  // namespace binnacle
