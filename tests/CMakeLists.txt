find_package(GTest REQUIRED)
include(GoogleTest)

# tests/support: what every suite shares, compiled once (the process runner and the CLI fixture, the random
# ship, the test scale), and the precompiled header every suite reuses.
add_subdirectory(support)

# binnacle_test_suite(NAME LABELS label… SOURCES file… [TIMEOUT seconds] [LINK target…])
# One GoogleTest executable, its tests discovered into CTest with the labels. Labels say what a test is:
# `unit` (the library in-process: unit and property tests, refereed by the simulator) or `cli` (runs the
# binnacle executable as a process); scripts/test asan runs the `unit` ones under the sanitizers.
#
# BINNACLE_CLI_TESTS=OFF (the asan preset) leaves out the `cli` suites, but for those also labelled
# `sanitize` (the CLI under hostile input): under ASan every run of the program costs a sanitizer start-up,
# and the whole `cli` set would not fit CI's budget (docs/performance.md says what runs where).
function(binnacle_test_suite name)
  cmake_parse_arguments(PARSE_ARGV 1 s "" "TIMEOUT" "LABELS;SOURCES;LINK")
  if(NOT BINNACLE_CLI_TESTS AND "cli" IN_LIST s_LABELS AND NOT "sanitize" IN_LIST s_LABELS)
    return()
  endif()
  if(NOT s_TIMEOUT)
    set(s_TIMEOUT 120)
  endif()
  add_executable(${name} ${s_SOURCES})
  target_link_libraries(${name} PRIVATE binnacle_test_support ${s_LINK})
  target_precompile_headers(${name} REUSE_FROM binnacle_test_support)
  # A suite's files are compiled six at a time as one translation unit (CMake's unity build): each test
  # file re-instantiates GoogleTest's and the library's templates, which was most of its compile time.
  # File-local names must not collide within a suite: a helper two files need is written once
  # (tests/support/reference_formulas.hpp), a file's own fixtures may sit in a namespace named after the file.
  set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 6)
  # Every suite may run the CLI (the harness's exe_path()): build it first.
  add_dependencies(${name} binnacle_cli)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${s_LABELS}" TIMEOUT ${s_TIMEOUT})
endfunction()

# One folder per library subsystem (docs/architecture.md), then the program's own: the CLI's contracts
# and hostile input, the workbench over HTTP, the golden outputs, the layering rule.
add_subdirectory(core)
add_subdirectory(system)
add_subdirectory(single_course)
add_subdirectory(ship)
add_subdirectory(sea)
add_subdirectory(record)
add_subdirectory(nmea)
add_subdirectory(nmea_io)
add_subdirectory(monitor)
add_subdirectory(simulation)
add_subdirectory(render)
add_subdirectory(cli)
add_subdirectory(workbench)
add_subdirectory(fuzz)
add_subdirectory(layering)
if(BINNACLE_CLI_TESTS)
  add_subdirectory(golden)
  add_subdirectory(install)
  add_subdirectory(service)
endif()
