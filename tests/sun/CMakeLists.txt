# The sun (ERFA): independent checks (solstice/equinox declination, the noon altitude, the meridian
# transit and its symmetry, the Astronomical Almanac's low-precision formulas, Meeus' example 25.a), the
# amplitude, the time-azimuth method, the UTC parser, and the `binnacle sun` CLI.
add_executable(binnacle_sun_tests
  test_sun.cpp
  test_cli_sun.cpp
  ${PROJECT_SOURCE_DIR}/tests/cli/cli_harness.cpp
)
target_include_directories(binnacle_sun_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/cli)
target_link_libraries(binnacle_sun_tests PRIVATE
  binnacle GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json binnacle_warnings)
target_compile_definitions(binnacle_sun_tests PRIVATE
  BINNACLE_EXE="$<TARGET_FILE:binnacle_cli>"
  BINNACLE_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
# The CLI tests run the executable: build it first.
add_dependencies(binnacle_sun_tests binnacle_cli)
gtest_discover_tests(binnacle_sun_tests
  DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS sun TIMEOUT 60)
