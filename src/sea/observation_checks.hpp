// Internal: input checks shared by the observation sources (bearing.cpp, heading_reference.cpp). Not part
// of the public API.
#pragma once

#include <cmath>

#include <fmt/format.h>

#include "binnacle/core/angle.hpp"
#include "binnacle/core/error.hpp"

namespace binnacle::detail {

/// A standard error: finite and ≥ 0. Throws InputError naming `field`, the message naming `what`.
inline void check_sigma(double v, const char* what, const char* field) {
    if (!std::isfinite(v) || v < 0.0)
        throw InputError(fmt::format("the standard error of {} ({}) must be a finite number ≥ 0", what, v), {}, 0,
                         field);
}

/// A bearing or heading as typed: finite, 0…360 (360 is north, returned as 0), docs/conventions.md.
/// Throws InputError naming `field`.
inline double checked_direction(double deg, const char* field) {
    if (!std::isfinite(deg) || deg < 0.0 || deg > 360.0)
        throw InputError(fmt::format("{} {} is outside 0…360°", field, deg), {}, 0, field);
    return wrap_360(deg);
}

/// A variation: finite, within ±180°.
inline void check_variation(double deg) {
    if (!std::isfinite(deg) || std::abs(deg) > 180.0)
        throw InputError(fmt::format("variation {} is outside −180…180°", deg), {}, 0, "variation");
}

}  // namespace binnacle::detail
