# The compass correctors (docs/correctors.md): B and C magnets, quadrantal spheres, the Flinders bar and the
# heeling magnet as changes of Poisson's parameters, refereed by the exact simulation of the corrected ship
# and by an independent vector-form sum of the dipole fields.
add_executable(binnacle_correctors_tests
  test_correctors.cpp
)
target_include_directories(binnacle_correctors_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(binnacle_correctors_tests PRIVATE binnacle GTest::gtest GTest::gtest_main binnacle_warnings)
gtest_discover_tests(binnacle_correctors_tests
  DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS correctors TIMEOUT 120)
