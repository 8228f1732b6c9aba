// Internal: the constants and input checks the corrector physics (correctors.cpp) and the correction
// planner (correction.cpp) share. Not part of the public API.
#pragma once

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "binnacle/core/error.hpp"

namespace binnacle::detail {

/// Metres in an inch (exact): corrector bars and magnets are sold in inches.
inline constexpr double metres_per_inch = 0.0254;
/// The most magnets one tray or one correction may hold (a binnacle's trays take a few dozen).
inline constexpr int max_magnets = 100;

/// An InputError naming the corrector field (`field`, e.g. "fore_aft.count") and the reason.
inline InputError bad(const std::string& field, const std::string& reason) { return InputError(reason, {}, 0, field); }

/// Throws bad(field, "<what> must be a finite number") unless v is finite.
inline void check_finite(double v, const std::string& field, const char* what) {
    if (!std::isfinite(v)) throw bad(field, fmt::format("{} must be a finite number", what));
}

}  // namespace binnacle::detail
