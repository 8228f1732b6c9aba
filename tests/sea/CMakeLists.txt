# Deviation at sea (binnacle/sea/): WMM2025 against NOAA's test values, the sun (ERFA) against the
# almanac's formulas and Meeus, bearings on WGS84 geodesics against GeographicLib's published tests,
# heading references, B and C with the magnetic latitude (with Monte Carlo) and the voyage forecast; the
# WMM converter, and `binnacle field`, `sun`, `observe`, `latitude` end to end.
set(sea_definitions
  BINNACLE_WMM_CONVERT_EXE="$<TARGET_FILE:binnacle_wmm_convert>"
  BINNACLE_WMM_JSON="${CMAKE_CURRENT_SOURCE_DIR}/wmm-2025.json")
binnacle_test_suite(binnacle_sea_tests LABELS unit sea TIMEOUT 120
  SOURCES test_wmm2025.cpp test_sun.cpp test_bearing.cpp test_heading_reference.cpp
          test_geodesic_published.cpp test_latitude.cpp test_latitude_montecarlo.cpp test_voyage.cpp
          test_field_uncertainty.cpp test_latitude_study.cpp test_observation.cpp test_known_current.cpp)
binnacle_test_suite(binnacle_sea_cli_tests LABELS cli sea TIMEOUT 120
  SOURCES test_converter.cpp test_cli_field.cpp test_cli_sun.cpp test_cli_observe.cpp test_cli_latitude.cpp)
if(TARGET binnacle_sea_cli_tests)  # not in the asan preset (BINNACLE_CLI_TESTS=OFF)
  target_compile_definitions(binnacle_sea_cli_tests PRIVATE ${sea_definitions})
  add_dependencies(binnacle_sea_cli_tests binnacle_wmm_convert)
endif()
