# The compass record: real SQLite files on disk (no mocks) in a fresh temporary directory per test;
# the library through its API, the binnacle CLI by fork/exec, and a small library-based writer that
# the kill and concurrency tests SIGKILL at random moments.
add_executable(binnacle_record_writer record_writer.cpp)
target_link_libraries(binnacle_record_writer PRIVATE binnacle binnacle_warnings)

add_executable(binnacle_record_tests
  record_test_util.cpp
  test_record_api.cpp
  test_record_status.cpp
  test_record_damaged.cpp
  test_record_cli.cpp
  test_record_kill.cpp
)
target_link_libraries(binnacle_record_tests PRIVATE
  binnacle GTest::gtest GTest::gtest_main binnacle_warnings SQLite::SQLite3 nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(binnacle_record_tests PRIVATE
  BINNACLE_EXE="$<TARGET_FILE:binnacle_cli>"
  BINNACLE_RECORD_WRITER="$<TARGET_FILE:binnacle_record_writer>"
  BINNACLE_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
# The tests run the CLI and the writer: build them first.
add_dependencies(binnacle_record_tests binnacle_cli binnacle_record_writer)
gtest_discover_tests(binnacle_record_tests
  DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS record TIMEOUT 300)
