// Internal: where a function of the compass course is largest in magnitude (the largest deviation of a
// table, the largest change between two tables). Not part of the public API.
#pragma once

#include <cmath>

namespace binnacle::detail {

/// The compass course (degrees, possibly just outside [0, 360): wrap it) where |f(KK)| is largest, `f` a
/// smooth function of the course in degrees: a 0.1° grid over [0, 360), then golden-section search within
/// ±0.1° of the grid's best (60 steps: far below 1e-9°); the grid point when the search does not beat it
/// (a flat top).
template <class F>
double course_of_largest(F&& f) {
    auto absf = [&](double kk) { return std::fabs(f(kk)); };
    double best = -1, at = 0;
    for (int i = 0; i < 3600; ++i) {
        const double k = i * 0.1, v = absf(k);
        if (v > best) {
            best = v;
            at = k;
        }
    }
    double lo = at - 0.1, hi = at + 0.1;
    const double g = 0.5 * (std::sqrt(5.0) - 1.0);
    double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo), f1 = absf(x1), f2 = absf(x2);
    for (int it = 0; it < 60; ++it) {
        if (f1 > f2) {
            hi = x2;
            x2 = x1;
            f2 = f1;
            x1 = hi - g * (hi - lo);
            f1 = absf(x1);
        } else {
            lo = x1;
            x1 = x2;
            f1 = f2;
            x2 = lo + g * (hi - lo);
            f2 = absf(x2);
        }
    }
    const double kk = 0.5 * (lo + hi);
    return absf(kk) < best ? at : kk;
}

}  // namespace binnacle::detail
