#include "binnacle/core/coefficients.hpp"

#include <cmath>
#include <vector>

#include "binnacle/core/angle.hpp"
#include "binnacle/core/error.hpp"
#include "binnacle/core/model.hpp"
#include "least_squares.hpp"

namespace binnacle {

CoefficientsDeg to_degrees(const Coefficients& c) noexcept {
    return {rad_to_deg(c.A), rad_to_deg(c.B), rad_to_deg(c.C), rad_to_deg(c.D), rad_to_deg(c.E)};
}

Coefficients from_degrees(const CoefficientsDeg& c) {
    for (double v : {c.A, c.B, c.C, c.D, c.E})
        if (!std::isfinite(v)) throw InputError("coefficients must be finite numbers of degrees");
    return {deg_to_rad(c.A), deg_to_rad(c.B), deg_to_rad(c.C), deg_to_rad(c.D), deg_to_rad(c.E)};
}

namespace {
constexpr int conversion_courses = 720;
}

CoefficientsDeg fourier_coefficients(const Coefficients& exact) {
    CoefficientsDeg out;
    for (int i = 0; i < conversion_courses; ++i) {
        const double k = 2.0 * pi * i / conversion_courses;
        const double d = rad_to_deg(deviation_on_compass_course(exact, k));
        out.A += d;
        out.B += 2.0 * d * std::sin(k);
        out.C += 2.0 * d * std::cos(k);
        out.D += 2.0 * d * std::sin(2.0 * k);
        out.E += 2.0 * d * std::cos(2.0 * k);
    }
    const double n = conversion_courses;
    return {out.A / n, out.B / n, out.C / n, out.D / n, out.E / n};
}

Coefficients exact_from_approximate(const CoefficientsDeg& approximate) {
    std::vector<double> kk(conversion_courses), dev(conversion_courses);
    for (int i = 0; i < conversion_courses; ++i) {
        const auto u = static_cast<std::size_t>(i);
        kk[u] = 2.0 * pi * i / conversion_courses;
        dev[u] = deg_to_rad(approximate_deviation_deg(approximate, rad_to_deg(kk[u])));
    }
    return detail::fit_equation1(kk, dev);
}

SeedConstants seed_constants(const Coefficients& c) noexcept {
    return {c.A - c.E, 1.0 + c.D, c.A + c.E, 1.0 - c.D};
}

}  // namespace binnacle
