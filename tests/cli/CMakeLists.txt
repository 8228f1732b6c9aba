# End-to-end tests of the binnacle CLI: the real executable run in a temporary directory per test
# (fork/exec, no shell), stdout/stderr/exit status checked, JSON parsed with nlohmann; the contracts of
# the README, and hostile input (its own suite, labelled `sanitize` too: the asan preset runs it).
binnacle_test_suite(binnacle_cli_tests LABELS cli
  SOURCES test_cli.cpp test_cli_analyze.cpp test_cli_table.cpp test_cli_help_defaults.cpp
          test_cli_gnss.cpp)
if(TARGET binnacle_cli_tests)  # not in the asan preset (BINNACLE_CLI_TESTS off)
  target_compile_definitions(binnacle_cli_tests PRIVATE BINNACLE_PROJECT_VERSION="${PROJECT_VERSION}")
endif()
binnacle_test_suite(binnacle_cli_hostile_tests LABELS cli sanitize TIMEOUT 600
  SOURCES test_cli_hostile.cpp)

# The man pages and the shell completion (issue 17; cmake/man_and_completion.cmake). The roff escaping on
# hand-made text, with the generator compiled in; then the pages and the bash and zsh scripts the build
# wrote, against the program's own --help and its record.
binnacle_test_suite(binnacle_man_page_tests LABELS cli
  SOURCES test_man_page_roff.cpp ${PROJECT_SOURCE_DIR}/apps/binnacle/man_pages.cpp
  LINK CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt)
if(BINNACLE_CLI_TESTS)
  target_include_directories(binnacle_man_page_tests PRIVATE ${PROJECT_SOURCE_DIR}/apps/binnacle)
  add_dependencies(binnacle_man_page_tests binnacle_man_and_completion)  # the pages and scripts the tests read
  find_program(BINNACLE_PYTHON3 python3 REQUIRED)
  add_test(NAME man_pages COMMAND ${BINNACLE_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/man_pages_test.py
    $<TARGET_FILE:binnacle_cli> ${PROJECT_BINARY_DIR}/man/man1)
  add_test(NAME shell_completion COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/completion_test.sh
    $<TARGET_FILE:binnacle_cli> ${PROJECT_BINARY_DIR}/completion)
  set_tests_properties(man_pages shell_completion PROPERTIES LABELS cli TIMEOUT 300)
endif()
