# NMEA 0183 (binnacle/nmea/): every sentence against published examples, framing and checksums, hostile
# lines, no allocation while parsing; the sentence writer and its checksum; HDG/HDT and Signal K deltas
# written back.
binnacle_test_suite(binnacle_nmea_tests LABELS unit nmea
  SOURCES test_nmea_sentences.cpp test_nmea_framing.cpp test_nmea_hostile.cpp test_nmea_no_allocation.cpp
          test_heading_output.cpp test_sentence_writer.cpp)
