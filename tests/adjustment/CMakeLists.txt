# Airy's method, guided (docs/adjustment.md): the session's instructions and estimate, refereed by a
# simulated adjuster who moves physical correctors (correctors.hpp) on a simulated Poisson ship.
add_executable(binnacle_adjustment_tests
  test_adjustment.cpp
  test_adjustment_end_to_end.cpp
)
target_include_directories(binnacle_adjustment_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(binnacle_adjustment_tests PRIVATE binnacle GTest::gtest GTest::gtest_main binnacle_warnings)
gtest_discover_tests(binnacle_adjustment_tests
  DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS adjustment TIMEOUT 300)
