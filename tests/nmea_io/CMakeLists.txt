# Where NMEA lines come from and where the corrected heading goes (binnacle/nmea_io/nmea_source.hpp,
# binnacle/nmea/heading_output.hpp): files plain and gzip, the loggers' time stamps, UDP and TCP on loopback
# with hostile peers; HDG/HDT against published sentences, Signal K deltas; and `binnacle nmea` end to
# end on simulated voyages (binnacle simulate --nmea).
find_package(ZLIB REQUIRED)
binnacle_cli_test_suite(binnacle_nmea_io_tests nmea 300
  test_nmea_source.cpp
  test_heading_output.cpp
  test_cli_nmea.cpp)
target_link_libraries(binnacle_nmea_io_tests PRIVATE ZLIB::ZLIB Threads::Threads fmt::fmt)
