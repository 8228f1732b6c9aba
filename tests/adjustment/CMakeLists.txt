# Airy's method, guided (docs/adjustment.md): the session's instructions and estimate, refereed by a
# simulated adjuster who moves physical correctors (correctors.hpp) on a simulated Poisson ship; and the
# `binnacle adjust` CLI (session files, standard input, --json, hostile input, the teaching mode).
add_executable(binnacle_adjustment_tests
  test_adjustment.cpp
  test_adjustment_end_to_end.cpp
  test_cli_adjust.cpp
  ${PROJECT_SOURCE_DIR}/tests/cli/cli_harness.cpp
)
target_include_directories(binnacle_adjustment_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/tests/cli)
target_link_libraries(binnacle_adjustment_tests PRIVATE
  binnacle GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json binnacle_warnings)
target_compile_definitions(binnacle_adjustment_tests PRIVATE
  BINNACLE_EXE="$<TARGET_FILE:binnacle_cli>"
  BINNACLE_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
  BINNACLE_WMM_DATA_DIR="${PROJECT_SOURCE_DIR}/data/wmm")
add_dependencies(binnacle_adjustment_tests binnacle_cli)
gtest_discover_tests(binnacle_adjustment_tests
  DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS adjustment TIMEOUT 300)
