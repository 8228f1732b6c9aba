# The workbench (binnacle serve) over real HTTP on loopback: good and hostile requests, the server's life.
binnacle_cli_test_suite(binnacle_workbench_tests workbench 300 test_workbench_api.cpp server_process.cpp)
target_link_libraries(binnacle_workbench_tests PRIVATE PkgConfig::HTTPLIB Threads::Threads)
