# The NMEA 0183 parser (binnacle/nmea/nmea.hpp): published example sentences with their sources, every field,
# null fields, E/W signs, the framing rules and options, hostile input (garbage, binary bytes, truncated
# lines, wrong checksums, 1e400/nan/inf/1.2.3, thousands of commas), a 100 000-line random-bytes property
# test, and a check that parsing a whole log allocates nothing.
add_executable(binnacle_nmea_tests
  test_nmea_sentences.cpp
  test_nmea_framing.cpp
  test_nmea_hostile.cpp
  test_nmea_no_allocation.cpp
)
target_link_libraries(binnacle_nmea_tests PRIVATE binnacle GTest::gtest GTest::gtest_main binnacle_warnings)
gtest_discover_tests(binnacle_nmea_tests
  DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS nmea TIMEOUT 60)
