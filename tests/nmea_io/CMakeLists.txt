# Where NMEA lines come from and where the corrected heading goes (binnacle/nmea_source.hpp,
# binnacle/heading_output.hpp): files plain and gzip, the loggers' time stamps, UDP and TCP on loopback
# with hostile peers; HDG/HDT against published sentences, Signal K deltas; and `binnacle nmea` end to
# end on simulated voyages (binnacle simulate --nmea).
find_package(ZLIB REQUIRED)
add_executable(binnacle_nmea_io_tests
  test_nmea_source.cpp
  test_heading_output.cpp
  test_cli_nmea.cpp
  ${PROJECT_SOURCE_DIR}/tests/cli/cli_harness.cpp
)
target_include_directories(binnacle_nmea_io_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/cli)
target_link_libraries(binnacle_nmea_io_tests PRIVATE
  binnacle ZLIB::ZLIB Threads::Threads GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json fmt::fmt
  binnacle_warnings)
target_compile_definitions(binnacle_nmea_io_tests PRIVATE
  BINNACLE_EXE="$<TARGET_FILE:binnacle_cli>"
  BINNACLE_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
  BINNACLE_WMM_DATA_DIR="${PROJECT_SOURCE_DIR}/data/wmm")
add_dependencies(binnacle_nmea_io_tests binnacle_cli)
gtest_discover_tests(binnacle_nmea_io_tests
  DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS nmea TIMEOUT 300)
