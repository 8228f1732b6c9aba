# The deviation monitor (binnacle/monitor/): observations from steady windows, the recursive estimate
# (with Monte Carlo coverage), the alarms, the directive force from a magnetometer, on simulated voyages;
# the legs of a GNSS swing found in a log (test_gnss_log.cpp); the state file a restart resumes from
# (test_monitor_state.cpp).
binnacle_test_suite(binnacle_monitor_tests LABELS unit monitor TIMEOUT 300
  SOURCES test_monitor_observations.cpp test_monitor_estimation.cpp test_monitor_alarms.cpp
          test_monitor_directive_force.cpp test_monitor_variation.cpp test_gnss_log.cpp
          test_monitor_circle.cpp test_monitor_state.cpp)
