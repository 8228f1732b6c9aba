// Formulas the suites write out themselves, independent of the library under test (so that a test
// can fail when the library is wrong): an angle difference, the courses of a regular swing, and the
// seed's eq. (1) typed from the paper. One copy here, shared by every suite that needs one.
#pragma once

#include <cmath>
#include <numbers>
#include <vector>

#include "binnacle/core/coefficients.hpp"

namespace binnacle::testing {

/// Radians per degree (the tests' own constant, not binnacle's deg_to_rad).
inline constexpr double kDeg = std::numbers::pi / 180.0;

/// a − b in degrees reduced to (−180, 180] (written out here, independent of binnacle's wrap_180).
inline double angdiff(double a, double b) {
    double d = std::fmod(a - b, 360.0);
    if (d > 180.0) d -= 360.0;
    if (d <= -180.0) d += 360.0;
    return d;
}

/// The courses 0, step, 2·step, … below 360 (degrees): a regular swing.
inline std::vector<double> every(double step_deg) {
    std::vector<double> v;
    for (double k = 0; k < 360; k += step_deg) v.push_back(k);
    return v;
}

/// The seed's eq. (1), typed from the paper, as a residual (radians):
/// sin δ − [A cos δ + B sin KK + C cos KK + D sin(2KK + δ) + E cos(2KK + δ)].
inline double seed_eq1(const Coefficients& c, double kk, double dev) {
    return std::sin(dev) - (c.A * std::cos(dev) + c.B * std::sin(kk) + c.C * std::cos(kk) + c.D * std::sin(2 * kk + dev) +
                            c.E * std::cos(2 * kk + dev));
}

}  // namespace binnacle::testing
