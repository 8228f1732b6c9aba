# The single-setting correction from a swing (docs/correctors.md §7): correction.hpp refereed by the Poisson
# simulator (the true bare ship fitted with the settings found, swung again), random ships, whole magnets and
# limits, refusals, the Flinders bar from latitude.hpp's advice; and the `binnacle correct` CLI.
add_executable(binnacle_correction_tests
  test_correction.cpp
  test_cli_correct.cpp
  ${PROJECT_SOURCE_DIR}/tests/cli/cli_harness.cpp
)
target_include_directories(binnacle_correction_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/cli ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(binnacle_correction_tests PRIVATE
  binnacle GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json binnacle_warnings)
target_compile_definitions(binnacle_correction_tests PRIVATE
  BINNACLE_EXE="$<TARGET_FILE:binnacle_cli>"
  BINNACLE_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
  BINNACLE_WMM_DATA_DIR="${PROJECT_SOURCE_DIR}/data/wmm")
# The CLI tests run the executable: build it first.
add_dependencies(binnacle_correction_tests binnacle_cli)
gtest_discover_tests(binnacle_correction_tests
  DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS correction TIMEOUT 120)
