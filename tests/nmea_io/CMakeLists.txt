# Where NMEA lines come from (binnacle/nmea_io/): files plain and gzip, the loggers' time stamps, UDP and
# TCP on loopback with hostile peers; and `binnacle nmea` end to end on simulated voyages.
binnacle_test_suite(binnacle_nmea_io_tests LABELS unit nmea_io TIMEOUT 300
  SOURCES test_nmea_source.cpp
  LINK ZLIB::ZLIB)
binnacle_test_suite(binnacle_nmea_io_cli_tests LABELS cli nmea_io TIMEOUT 300
  SOURCES test_cli_nmea.cpp
  LINK ZLIB::ZLIB)
