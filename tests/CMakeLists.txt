find_package(GTest REQUIRED)
include(GoogleTest)

# Unit and property tests of the library, refereed by the Poisson simulator.
add_executable(binnacle_tests
  test_main_placeholder.cpp
)
target_link_libraries(binnacle_tests PRIVATE binnacle GTest::gtest GTest::gtest_main binnacle_warnings)
gtest_discover_tests(binnacle_tests DISCOVERY_TIMEOUT 60)

# End-to-end tests of the binnacle CLI (contracts, exit codes, hostile input).
add_subdirectory(cli)
