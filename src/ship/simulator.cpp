// The Poisson simulator (docs/model.md §1): forward physics only.
#include "binnacle/ship/simulator.hpp"

#include <cmath>
#include <random>

#include <fmt/format.h>

#include "binnacle/core/angle.hpp"
#include "binnacle/core/error.hpp"

namespace binnacle {

Coefficients PoissonShip::coefficients(const EarthField& fd) const {
    const double l = lambda();
    if (!(l > 0.0)) throw DomainError(fmt::format("the shielding factor λ = {:.6f} must be positive", l));
    if (!(fd.H > 0.0)) throw InputError("the Earth's horizontal intensity H must be positive");
    return {(d - b) / (2.0 * l), (P + c * fd.Z) / (l * fd.H), (Q + f * fd.Z) / (l * fd.H), (a - e) / (2.0 * l),
            (d + b) / (2.0 * l)};
}

PoissonShip PoissonShip::from_coefficients(const Coefficients& k, double lambda, const EarthField& fd) {
    if (!(lambda > 0.0)) throw InputError(fmt::format("λ must be positive (got {})", lambda));
    if (!(fd.H > 0.0)) throw InputError("the Earth's horizontal intensity H must be positive");
    PoissonShip s;
    const double sum = 2.0 * (lambda - 1.0), diff = 2.0 * lambda * k.D;  // a + e, a − e
    s.a = 0.5 * (sum + diff);
    s.e = 0.5 * (sum - diff);
    const double dmb = 2.0 * lambda * k.A, dpb = 2.0 * lambda * k.E;  // d − b, d + b
    s.d = 0.5 * (dpb + dmb);
    s.b = 0.5 * (dpb - dmb);
    s.P = lambda * fd.H * k.B;
    s.Q = lambda * fd.H * k.C;
    return s;
}

SimulatedHeading on_magnetic_course(const PoissonShip& s, const EarthField& fd, double theta) {
    const double X = fd.H * std::cos(theta), Y = -fd.H * std::sin(theta), Z = fd.Z;
    const double Xp = (1.0 + s.a) * X + s.b * Y + s.c * Z + s.P;
    const double Yp = s.d * X + (1.0 + s.e) * Y + s.f * Z + s.Q;
    const double hk = std::hypot(Xp, Yp);
    if (hk == 0.0) throw DomainError("no horizontal field at the compass on this heading");
    SimulatedHeading out;
    out.magnetic_course_rad = deg_to_rad(wrap_360(rad_to_deg(theta)));
    out.compass_course_rad = deg_to_rad(wrap_360(rad_to_deg(-std::atan2(Yp, Xp))));
    out.deviation_rad = wrap_pi(theta - (-std::atan2(Yp, Xp)));
    out.hk_ratio = hk / fd.H;
    return out;
}

SimulatedHeading on_compass_course(const PoissonShip& s, const EarthField& fd, double kk) {
    // g(θ) = KK(θ) − KK wrapped to (−π, π]; its roots are the headings that show KK.
    auto g = [&](double theta) { return wrap_pi(on_magnetic_course(s, fd, theta).compass_course_rad - kk); };
    constexpr int steps = 360;
    const double step = 2.0 * pi / steps;
    // Scan the half-open circle [θ₀, θ₀ + 2π) in 1° cells [tᵢ, tᵢ₊₁); a cell holds a root when g(tᵢ) = 0
    // or g changes sign strictly inside it. A jump through ±π is only the wrap, not a root.
    const double start = kk - 0.5 * step;
    double found = 0;
    int roots = 0;
    double t0 = start, g0 = g(t0);
    for (int i = 1; i <= steps; ++i) {
        const double t1 = start + i * step, g1 = g(t1);
        if (g0 == 0.0) {
            found = t0;
            ++roots;
        } else if (g1 != 0.0 && (g0 < 0.0) != (g1 < 0.0) && std::fabs(g0) < 1.0 && std::fabs(g1) < 1.0) {
            double lo = t0, hi = t1, glo = g0;
            for (int it = 0; it < 200 && hi - lo > 1e-16; ++it) {
                const double mid = 0.5 * (lo + hi), gm = g(mid);
                if (gm == 0.0) {
                    lo = hi = mid;
                    break;
                }
                if ((gm < 0.0) == (glo < 0.0)) {
                    lo = mid;
                    glo = gm;
                } else {
                    hi = mid;
                }
            }
            found = 0.5 * (lo + hi);
            ++roots;
        }
        t0 = t1;
        g0 = g1;
    }
    if (roots == 0)
        throw DomainError(fmt::format("no magnetic heading shows compass course {:.3f}°", wrap_360(rad_to_deg(kk))));
    if (roots > 1)
        throw DomainError(fmt::format("{} magnetic headings show compass course {:.3f}°: the ship's field is too "
                                      "strong for a one-to-one compass",
                                      roots, wrap_360(rad_to_deg(kk))));
    SimulatedHeading h = on_magnetic_course(s, fd, found);
    h.compass_course_rad = deg_to_rad(wrap_360(rad_to_deg(kk)));  // exact by construction, to the last bit
    return h;
}

std::vector<Observation> simulate_swing(const PoissonShip& ship, const EarthField& field,
                                        const std::vector<double>& courses_deg, const SimulationNoise& noise,
                                        SwingCourses courses, bool with_hk_ratio) {
    if (noise.deviation_sd_deg < 0 || noise.hk_ratio_sd < 0 || !std::isfinite(noise.deviation_sd_deg) ||
        !std::isfinite(noise.hk_ratio_sd))
        throw InputError("noise standard deviations must be finite and not negative");
    std::mt19937_64 rng(noise.seed);
    std::normal_distribution<double> unit(0.0, 1.0);
    std::vector<Observation> out;
    out.reserve(courses_deg.size());
    for (double course_deg : courses_deg) {
        if (!std::isfinite(course_deg)) throw InputError("simulated courses must be finite numbers of degrees");
        const SimulatedHeading h = courses == SwingCourses::compass
                                       ? on_compass_course(ship, field, deg_to_rad(course_deg))
                                       : on_magnetic_course(ship, field, deg_to_rad(course_deg));
        Observation o;
        o.compass_course_deg = courses == SwingCourses::compass ? wrap_360(course_deg)
                                                                : wrap_360(rad_to_deg(h.compass_course_rad));
        o.deviation_deg = rad_to_deg(h.deviation_rad);
        if (noise.deviation_sd_deg > 0) o.deviation_deg += noise.deviation_sd_deg * unit(rng);
        o.has_hk_ratio = with_hk_ratio;
        o.hk_ratio = h.hk_ratio;
        if (with_hk_ratio && noise.hk_ratio_sd > 0) o.hk_ratio *= 1.0 + noise.hk_ratio_sd * unit(rng);
        out.push_back(o);
    }
    return out;
}

}  // namespace binnacle
