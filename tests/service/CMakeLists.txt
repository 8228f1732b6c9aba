# The monitor as a service (packaging/systemd/binnacle-monitor.service, docs/monitor.md §As a service): the
# unit's own command line run under a supervisor of the test's (no systemd), killed with SIGKILL mid-feed,
# restarted, stopped with SIGTERM; the estimate continues from the state file. Listens on a free loopback port.
add_test(NAME service_kill_and_resume
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_service.py $<TARGET_FILE:binnacle_cli> ${PROJECT_SOURCE_DIR})
set_tests_properties(service_kill_and_resume PROPERTIES LABELS "cli;service" TIMEOUT 120)
