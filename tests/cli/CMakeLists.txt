# End-to-end tests of the binnacle CLI: the real executable run in a temporary directory per test
# (fork/exec, no shell, no Python), stdout/stderr/exit status checked, JSON parsed with nlohmann.
add_executable(binnacle_cli_tests
  cli_harness.cpp
  test_cli.cpp
  test_cli_analyze.cpp
  test_cli_table.cpp
  test_cli_hostile.cpp
)
target_link_libraries(binnacle_cli_tests PRIVATE
  GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json binnacle_warnings)
target_compile_definitions(binnacle_cli_tests PRIVATE
  BINNACLE_EXE="$<TARGET_FILE:binnacle_cli>"
  BINNACLE_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
# The tests run the CLI: build it first.
add_dependencies(binnacle_cli_tests binnacle_cli)
gtest_discover_tests(binnacle_cli_tests
  DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS cli TIMEOUT 120)
