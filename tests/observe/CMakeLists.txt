# Deviation at sea from terrestrial bearings and heading references: GeographicLib's own published
# geodesic test data (Karney) through the wrappers, independent geometry, hand-computed bearing,
# leading-line and heading-reference cases, and the `binnacle observe` CLI.
add_executable(binnacle_observe_tests
  test_bearing.cpp
  test_heading_reference.cpp
  test_geodesic_published.cpp
  test_cli_observe.cpp
  ${PROJECT_SOURCE_DIR}/tests/cli/cli_harness.cpp
)
target_include_directories(binnacle_observe_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/cli)
target_link_libraries(binnacle_observe_tests PRIVATE
  binnacle GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json binnacle_warnings)
target_compile_definitions(binnacle_observe_tests PRIVATE
  BINNACLE_EXE="$<TARGET_FILE:binnacle_cli>"
  BINNACLE_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
# The CLI tests run the executable: build it first.
add_dependencies(binnacle_observe_tests binnacle_cli)
gtest_discover_tests(binnacle_observe_tests
  DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS observe TIMEOUT 120)
