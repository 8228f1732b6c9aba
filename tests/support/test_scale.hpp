// How many trials the heavy Monte Carlo and voyage tests run. The sanitizer preset (asan) is a Debug
// build: -O0 with AddressSanitizer runs this numerical code some 10–50 times slower than the Release
// build, so there the same tests run on fewer ships, voyages or samples — the same checks, with bounds
// that are stated for the smaller samples where they depend on the count.
#pragma once

namespace binnacle::testing_scale {

#ifdef NDEBUG
inline constexpr bool reduced = false;
#else
inline constexpr bool reduced = true;
#endif

/// `full` trials in an optimised build, `few` in a Debug (sanitizer) build.
constexpr int trials(int full, int few) noexcept { return reduced ? few : full; }

}  // namespace binnacle::testing_scale
