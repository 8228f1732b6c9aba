# Where NMEA lines come from (binnacle/nmea_io/): files plain and gzip, the loggers' time stamps, UDP and
# TCP on loopback with hostile peers; the real device logs of tests/data/nmea-real (BINNACLE_NMEA_REAL_DIR)
# against the test's own framing; and `binnacle nmea` end to end on simulated voyages and the real logs.
binnacle_test_suite(binnacle_nmea_io_tests LABELS unit nmea_io TIMEOUT 300
  SOURCES test_nmea_source.cpp test_nmea_real_logs.cpp
  LINK ZLIB::ZLIB)
binnacle_test_suite(binnacle_nmea_io_cli_tests LABELS cli nmea_io TIMEOUT 300
  SOURCES test_cli_nmea.cpp
  LINK ZLIB::ZLIB)
