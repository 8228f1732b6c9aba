# Where NMEA lines come from and where the corrected heading goes (binnacle/nmea_source.hpp,
# binnacle/heading_output.hpp): files plain and gzip, the loggers' time stamps, UDP and TCP on loopback
# with hostile peers; HDG/HDT against published sentences, Signal K deltas.
find_package(ZLIB REQUIRED)
add_executable(binnacle_nmea_io_tests
  test_nmea_source.cpp
  test_heading_output.cpp
)
target_link_libraries(binnacle_nmea_io_tests PRIVATE
  binnacle ZLIB::ZLIB Threads::Threads GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json binnacle_warnings)
gtest_discover_tests(binnacle_nmea_io_tests
  DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS nmea TIMEOUT 120)
