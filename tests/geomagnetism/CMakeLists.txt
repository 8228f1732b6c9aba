# The Earth's field (WMM2025 through GeographicLib): NOAA's published test values, the validity and
# input checks, the converter's output against its JSON source, and the `binnacle field` CLI.
add_executable(binnacle_geomagnetism_tests
  test_wmm2025.cpp
  test_converter.cpp
  test_cli_field.cpp
  ${PROJECT_SOURCE_DIR}/tests/cli/cli_harness.cpp
)
target_include_directories(binnacle_geomagnetism_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/cli)
target_link_libraries(binnacle_geomagnetism_tests PRIVATE
  binnacle GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json binnacle_warnings)
target_compile_definitions(binnacle_geomagnetism_tests PRIVATE
  BINNACLE_EXE="$<TARGET_FILE:binnacle_cli>"
  BINNACLE_WMM_CONVERT_EXE="$<TARGET_FILE:binnacle_wmm_convert>"
  BINNACLE_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
  BINNACLE_WMM_DATA_DIR="${PROJECT_SOURCE_DIR}/data/wmm"
  BINNACLE_WMM_JSON="${CMAKE_CURRENT_SOURCE_DIR}/wmm-2025.json")
# The tests run the CLI and the converter: build them first.
add_dependencies(binnacle_geomagnetism_tests binnacle_cli binnacle_wmm_convert)
gtest_discover_tests(binnacle_geomagnetism_tests
  DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS geomagnetism TIMEOUT 60)
