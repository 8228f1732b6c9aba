# B and C with the magnetic latitude (docs/latitude.md): the permanent/induced split, predictions, the
# Flinders bar, the one-place bracket and the voyage forecast, refereed by the Poisson simulator in the
# WMM2025 field at real places; and the `binnacle latitude` CLI.
add_executable(binnacle_latitude_tests
  test_latitude.cpp
  test_latitude_montecarlo.cpp
  test_voyage.cpp
  test_cli_latitude.cpp
  ${PROJECT_SOURCE_DIR}/tests/cli/cli_harness.cpp
)
target_include_directories(binnacle_latitude_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/cli ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(binnacle_latitude_tests PRIVATE
  binnacle GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json binnacle_warnings)
target_compile_definitions(binnacle_latitude_tests PRIVATE
  BINNACLE_EXE="$<TARGET_FILE:binnacle_cli>"
  BINNACLE_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
  BINNACLE_WMM_DATA_DIR="${PROJECT_SOURCE_DIR}/data/wmm")
# The CLI tests run the executable: build it first.
add_dependencies(binnacle_latitude_tests binnacle_cli)
gtest_discover_tests(binnacle_latitude_tests
  DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS latitude TIMEOUT 120)
