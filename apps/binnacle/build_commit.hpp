// The commit the program was built from, for `binnacle --version` (written at build time by
// cmake/build_commit.cmake: 12 hex digits, "-dirty" when the tree differed from it, or "unknown").
// The version is binnacle::version_string (binnacle/version.hpp, from project(VERSION) in CMakeLists.txt).
#pragma once

#include <string>

#include "binnacle/version.hpp"

namespace binnacle::cli {

extern const char* const build_commit;

/// "binnacle 0.1.0 (commit 0123456789ab)": what `binnacle --version` prints.
inline std::string version_text() {
    return std::string("binnacle ") + binnacle::version_string + " (commit " + build_commit + ")";
}

}  // namespace binnacle::cli
