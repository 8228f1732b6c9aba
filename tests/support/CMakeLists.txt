# What the suites share, compiled once: the process runner and the CLI fixture (cli_harness), the random
# ship (random_ship.hpp), the test scale of the sanitizer build (test_scale.hpp).
add_library(binnacle_test_support STATIC cli_harness.cpp)
target_include_directories(binnacle_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(binnacle_test_support PUBLIC
  binnacle GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json Threads::Threads binnacle_warnings)
# The real device logs (tests/data/nmea-real, a copy of the shared corpus; its README names each source):
# the corpus suites skip, saying so, when the directory is absent; the environment variable of the same
# name overrides it when the tests run.
set(BINNACLE_NMEA_REAL_DIR "${PROJECT_SOURCE_DIR}/tests/data/nmea-real" CACHE PATH
    "the directory of real NMEA 0183 logs for the corpus tests")
# The same definitions for every suite, so that they can all reuse one precompiled header.
target_compile_definitions(binnacle_test_support PUBLIC
  BINNACLE_EXE="$<TARGET_FILE:binnacle_cli>"
  BINNACLE_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
  BINNACLE_WMM_DATA_DIR="${PROJECT_SOURCE_DIR}/data/wmm"
  BINNACLE_NMEA_REAL_DIR="${BINNACLE_NMEA_REAL_DIR}")
# The test code itself is compiled without optimisation (-O0) in the optimised builds too: the library and
# keeps -O3 as shipped; the tests' own code is glue around its calls, and -O0 with the
# precompiled header compiles it in half the time of -O3 (docs/performance.md).
target_compile_options(binnacle_test_support PUBLIC $<$<CONFIG:Release>:-O0>)
# The headers nearly every test file includes, parsed once for all suites (tests/CMakeLists.txt reuses it).
target_precompile_headers(binnacle_test_support PRIVATE
  <algorithm> <cmath> <filesystem> <optional> <random> <string> <vector>
  <gtest/gtest.h> <nlohmann/json.hpp> <fmt/format.h>)
