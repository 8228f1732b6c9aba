# The workbench (binnacle serve) over real HTTP on loopback: good and hostile requests, the server's life.
binnacle_test_suite(binnacle_workbench_tests LABELS cli workbench TIMEOUT 300
  SOURCES test_workbench_api.cpp server_process.cpp
  LINK PkgConfig::HTTPLIB)
