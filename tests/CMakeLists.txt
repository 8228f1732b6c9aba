find_package(GTest REQUIRED)
include(GoogleTest)

# Unit and property tests of the library, refereed by the Poisson simulator.
add_executable(binnacle_tests
  test_angle.cpp
  test_simulator.cpp
  test_model.cpp
  test_errata.cpp
  test_analysis.cpp
  test_analysis_montecarlo.cpp
  test_table.cpp
  test_conversion.cpp
  test_coefficients.cpp
  test_swing_csv.cpp
)
target_link_libraries(binnacle_tests PRIVATE binnacle GTest::gtest GTest::gtest_main binnacle_warnings)
gtest_discover_tests(binnacle_tests DISCOVERY_TIMEOUT 60)

# binnacle_cli_test_suite(NAME LABEL TIMEOUT SOURCE...): a GoogleTest executable whose tests may also run
# the binnacle executable through tests/cli/cli_harness.hpp (which it is linked with and built after).
function(binnacle_cli_test_suite name label timeout)
  add_executable(${name} ${ARGN} ${PROJECT_SOURCE_DIR}/tests/cli/cli_harness.cpp)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/cli ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(${name} PRIVATE
    binnacle GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json binnacle_warnings)
  target_compile_definitions(${name} PRIVATE
    BINNACLE_EXE="$<TARGET_FILE:binnacle_cli>"
    BINNACLE_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
    BINNACLE_WMM_DATA_DIR="${PROJECT_SOURCE_DIR}/data/wmm")
  add_dependencies(${name} binnacle_cli)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${label} TIMEOUT ${timeout})
endfunction()

# End-to-end tests of the binnacle CLI (contracts, exit codes, hostile input).
add_subdirectory(cli)

# The single-course method (actualize, accuracy, study), refereed by the simulator.
add_subdirectory(single_course)

# The compass record (SQLite on disk, no mocks): reliability and CLI tests.
add_subdirectory(record)

# The Earth's field (WMM2025 through GeographicLib): NOAA's test values, the converter, the CLI.
add_subdirectory(geomagnetism)
add_subdirectory(sun)
# Deviation at sea: bearings and leading lines on WGS84 geodesics, heading references, observe, latitude.
add_subdirectory(observe)
add_subdirectory(latitude)
add_subdirectory(heel)
add_subdirectory(correctors)
add_subdirectory(adjustment)
add_subdirectory(nmea)
add_subdirectory(correction)
add_subdirectory(monitor)
add_subdirectory(nmea_io)
add_subdirectory(voyage)
# The pictures (SVG with real text), the deviation card (PDF through poppler), the workbench over HTTP.
add_subdirectory(pictures)
add_subdirectory(card)
add_subdirectory(workbench)
