add_executable(binnacle_record_tests
  test_placeholder.cpp
)
target_link_libraries(binnacle_record_tests PRIVATE binnacle GTest::gtest GTest::gtest_main binnacle_warnings)
gtest_discover_tests(binnacle_record_tests DISCOVERY_TIMEOUT 60)
