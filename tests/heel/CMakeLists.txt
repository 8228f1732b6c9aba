# Heel, trim, the vertical force and the heeling magnet (docs/heel.md), refereed by the exact simulation
# of Poisson's three equations with the rotations for heel and trim.
add_executable(binnacle_heel_tests
  test_heel.cpp
)
target_include_directories(binnacle_heel_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(binnacle_heel_tests PRIVATE binnacle GTest::gtest GTest::gtest_main binnacle_warnings)
gtest_discover_tests(binnacle_heel_tests
  DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS heel TIMEOUT 120)
