// The exact deviation model: docs/model.md §3-§5. Radians throughout.
#include "binnacle/core/model.hpp"

#include <cmath>

#include <fmt/format.h>

#include "binnacle/core/angle.hpp"
#include "binnacle/core/error.hpp"

namespace binnacle {

double directive_force_ratio(const Coefficients& c, double kk, double dev) noexcept {
    const double t = 2.0 * kk + dev;
    return std::cos(dev) + c.A * std::sin(dev) + c.B * std::cos(kk) - c.C * std::sin(kk) + c.D * std::cos(t) -
           c.E * std::sin(t);
}

double equation1_residual(const Coefficients& c, double kk, double dev) noexcept {
    const double t = 2.0 * kk + dev;
    return std::sin(dev) - c.A * std::cos(dev) - c.B * std::sin(kk) - c.C * std::cos(kk) - c.D * std::sin(t) -
           c.E * std::cos(t);
}

Equation1Row equation1_row(double kk, double dev) noexcept {
    const double t = 2.0 * kk + dev;
    return {{std::cos(dev), std::sin(kk), std::cos(kk), std::sin(t), std::cos(t)}, std::sin(dev)};
}

double equation1_slope(const Coefficients& c, double kk, double dev) noexcept {
    const double t = 2.0 * kk + dev;
    return std::cos(dev) + c.A * std::sin(dev) - c.D * std::cos(t) + c.E * std::sin(t);
}

HeadingSolution solve_on_compass_course(const Coefficients& c, double kk) {
    // Eq. (1) with sin(2KK+δ), cos(2KK+δ) expanded:  p sin δ − q cos δ = r.
    const double s2 = std::sin(2.0 * kk), c2 = std::cos(2.0 * kk);
    const double p = 1.0 - c.D * c2 + c.E * s2;
    const double q = c.A + c.D * s2 + c.E * c2;
    const double r = c.B * std::sin(kk) + c.C * std::cos(kk);
    const double R = std::hypot(p, q);
    if (!(std::fabs(r) <= R) || R == 0.0)
        throw DomainError(fmt::format(
            "no magnetic heading shows compass course {:.2f}°: the ship's field overpowers the Earth's there "
            "(|B sin KK + C cos KK| = {:.4f} > {:.4f})",
            wrap_360(rad_to_deg(kk)), std::fabs(r), R));
    const double phi = std::atan2(q, p);
    const double alpha = std::asin(r / R);
    // Principal root first; the other root of sin(δ − φ) = r/R is δ = φ + π − α.
    for (double dev : {phi + alpha, phi + pi - alpha}) {
        dev = wrap_pi(dev);
        const double h = directive_force_ratio(c, kk, dev);
        if (h > 0.0) return {dev, h};
    }
    throw DomainError(fmt::format("no magnetic heading shows compass course {:.2f}°: the field at the compass "
                                  "would point to the card's south on both roots",
                                  wrap_360(rad_to_deg(kk))));
}

double deviation_on_compass_course(const Coefficients& c, double kk) {
    return solve_on_compass_course(c, kk).deviation_rad;
}

HeadingSolution solve_on_magnetic_course(const Coefficients& c, double theta) {
    const double s1 = std::sin(theta), c1 = std::cos(theta);
    const double s2 = std::sin(2.0 * theta), c2 = std::cos(2.0 * theta);
    const double im = c.A + c.B * s1 + c.C * c1 + c.D * s2 + c.E * c2;
    const double re = 1.0 + c.B * c1 - c.C * s1 + c.D * c2 - c.E * s2;
    const double h = std::hypot(re, im);
    if (h == 0.0)
        throw DomainError(fmt::format("on magnetic course {:.2f}° the ship's field cancels the Earth's at the "
                                      "compass: the card has no directive force",
                                      wrap_360(rad_to_deg(theta))));
    return {std::atan2(im, re), h};
}

double deviation_on_magnetic_course(const Coefficients& c, double theta) {
    return solve_on_magnetic_course(c, theta).deviation_rad;
}

double approximate_deviation_deg(const CoefficientsDeg& c, double kk_deg) noexcept {
    const double k = deg_to_rad(kk_deg);
    return c.A + c.B * std::sin(k) + c.C * std::cos(k) + c.D * std::sin(2.0 * k) + c.E * std::cos(2.0 * k);
}

}  // namespace binnacle
