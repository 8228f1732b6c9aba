// binnacle/ship/simulator.hpp -- the Poisson ship: the referee of every test.
//
// A ship is its Poisson parameters (soft iron a..f, dimensionless) and its permanent magnetism P, Q (nT,
// ship's frame: x forward, y to starboard, z down), in the Earth's field H (horizontal, nT) and Z (vertical,
// nT, positive down). On magnetic course θ the Earth's field in the ship's frame is
//     X = H cos θ,  Y = −H sin θ,  Z,
// and Poisson's equations (Poisson 1824; Smith & Evans 1861) give the field at the compass
//     X' = (1 + a)X + bY + cZ + P,     Y' = dX + (1 + e)Y + fZ + Q.
// The card's north lies along (X', Y'), so the compass course is KK = −atan2(Y', X'), the deviation
// δ = θ − KK and H_k = √(X'² + Y'²). Nothing here uses the coefficients A..E: the simulator computes
// from the physics, and the model of model.hpp is checked against it.
// (The third equation, Z' = gX + hY + (1 + k)Z + R, and heel: binnacle/ship/heel.hpp.)
#pragma once

#include <cstdint>
#include <vector>

#include "binnacle/core/coefficients.hpp"
#include "binnacle/core/earth_field.hpp"
#include "binnacle/core/observation.hpp"

namespace binnacle {

/// Poisson's parameters of a ship at its compass position.
struct PoissonShip {
    double a = 0, b = 0, c = 0, d = 0, e = 0, f = 0;  ///< soft iron, dimensionless
    double P = 0, Q = 0;                              ///< permanent magnetism, nT (forward, starboard)

    /// λ = 1 + (a + e)/2, the shielding factor (mean horizontal directive force / H).
    double lambda() const noexcept { return 1.0 + 0.5 * (a + e); }
    /// The exact coefficients of this ship in the field `f` (the definitions of docs/model.md §2).
    Coefficients coefficients(const EarthField& field) const;
    /// A ship with these exact coefficients and shielding factor λ, with c = f = 0 (the vertical induced
    /// parts folded into P and Q): a + e = 2(λ − 1), a − e = 2λD, d − b = 2λA, d + b = 2λE,
    /// P = λHB, Q = λHC.
    static PoissonShip from_coefficients(const Coefficients& c, double lambda, const EarthField& field);
};

/// One heading of a simulated swing.
struct SimulatedHeading {
    double magnetic_course_rad = 0;  ///< θ, [0, 2π)
    double compass_course_rad = 0;   ///< KK, [0, 2π)
    double deviation_rad = 0;        ///< δ = θ − KK, (-π, π]
    double hk_ratio = 1;             ///< H_k/H, dimensionless
};

/// The ship on magnetic course θ (radians): the forward physics, no approximation.
SimulatedHeading on_magnetic_course(const PoissonShip& ship, const EarthField& field, double magnetic_course_rad);

/// The ship steadied on compass course KK (radians): finds θ with KK(θ) = KK by bracketing the forward
/// physics on a 1° grid and bisecting to machine precision (the referee may iterate; the model may not).
/// Throws DomainError when no heading, or more than one, shows this compass course.
SimulatedHeading on_compass_course(const PoissonShip& ship, const EarthField& field, double compass_course_rad);

/// Gaussian observation noise for a simulated swing.
struct SimulationNoise {
    double deviation_sd_deg = 0;  ///< standard deviation of the observed δ, degrees
    double hk_ratio_sd = 0;       ///< standard deviation of the observed H_k/H, relative (0.01 = 1 %)
    std::uint64_t seed = 1;       ///< mt19937_64 seed: the same seed gives the same swing
};

/// Which course a simulated swing steadies on.
enum class SwingCourses { compass, magnetic };

/// A swing on the given courses (degrees): compass courses (the adjuster steadies the ship on the compass
/// card, on_compass_course) or magnetic courses (on_magnetic_course); then the noise. The observation's
/// compass course is the exact compass course; the noise goes on δ and on H_k/H.
std::vector<Observation> simulate_swing(const PoissonShip& ship, const EarthField& field,
                                        const std::vector<double>& courses_deg, const SimulationNoise& noise,
                                        SwingCourses courses = SwingCourses::compass, bool with_hk_ratio = true);

}  // namespace binnacle
