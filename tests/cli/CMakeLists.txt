# End-to-end tests of the binnacle CLI: the real executable run in a temporary directory per test
# (fork/exec, no shell), stdout/stderr/exit status checked, JSON parsed with nlohmann; the contracts of
# the README, and hostile input (its own suite, labelled `sanitize` too: the asan preset runs it).
binnacle_test_suite(binnacle_cli_tests LABELS cli
  SOURCES test_cli.cpp test_cli_analyze.cpp test_cli_table.cpp test_cli_help_defaults.cpp
          test_cli_gnss.cpp)
target_compile_definitions(binnacle_cli_tests PRIVATE BINNACLE_PROJECT_VERSION="${PROJECT_VERSION}")
binnacle_test_suite(binnacle_cli_hostile_tests LABELS cli sanitize TIMEOUT 600
  SOURCES test_cli_hostile.cpp)
