# The deviation monitor (binnacle/monitor/monitor.hpp): observations, estimation, alarms and report, driven by NMEA
# sentences of a simulated voyage (the Poisson ship of simulator.hpp is the referee).
add_executable(binnacle_monitor_tests
  test_monitor_observations.cpp
  test_monitor_estimation.cpp
  test_monitor_alarms.cpp
  test_monitor_directive_force.cpp
)
target_include_directories(binnacle_monitor_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(binnacle_monitor_tests PRIVATE
  binnacle GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json binnacle_warnings)
gtest_discover_tests(binnacle_monitor_tests
  DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS monitor TIMEOUT 300)
