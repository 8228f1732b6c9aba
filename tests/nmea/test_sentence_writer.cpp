// The sentence writer and the one checksum (binnacle/nmea/sentence_writer.hpp, nmea.hpp's checksum): the
// published sentences of gpsd, pynmea2, minmea, marnav and Signal K (sources in test_nmea_sentences.cpp),
// each with its publisher's checksum, taken apart and written again; every body length against the
// byte-by-byte XOR of the standard, at run time and at compile time.
#include <cstdint>
#include <string>
#include <string_view>

#include <gtest/gtest.h>

#include "binnacle/nmea/nmea.hpp"
#include "binnacle/nmea/sentence_writer.hpp"

namespace binnacle::nmea {
namespace {

constexpr std::string_view published[] = {
    "$HCHDG,45.8,,,0.6,E*16",                                                        // marnav
    "$INHDG,180,5,E,10,W*7F",                                                        // Signal K
    "$HCHDG,,,,,*6C",                                                                // marnav
    "$HCHDM,45.8,M*10",                                                              // marnav
    "$GPHDT,274.07,T*03",                                                            // gpsd
    "$GPTHS,123.456,A*30",                                                           // Signal K
    "$HEROT,0.0,A*2B",                                                               // gpsd
    "$GNRMC,001031.00,A,4404.13993,N,12118.86023,W,0.146,,100117,,,A*7B",            // gpsd
    "$GPRMC,225446,A,4916.45,N,12311.12,W,000.5,054.7,191194,020.3,E*68",            // pynmea2
    "$GPGGA,184353.07,1929.045,S,02410.506,E,1,04,2.6,100.00,M,-33.9,M,,0000*6D",    // pynmea2
    "$GPVTG,220.86,T,,M,2.550,N,4.724,K,A*34",                                       // gpsd
    "$GPZDA,160012.71,11,03,2004,-1,00*7D",                                          // gpsd, minmea
    "$HCXDR,A,171,D,PITCH,A,-37,D,ROLL,G,367,,MAGX,G,2420,,MAGY,G,-8984,,MAGZ*41",  // gpsd
    "$YXXDR,C,7,C*54",                                                               // Signal K
    "$HCHDG,98.3,0.0,E,12.6,W*57",                                                   // gpsd's HDG
};

unsigned hex(char c) { return c <= '9' ? static_cast<unsigned>(c - '0') : static_cast<unsigned>(c - 'A' + 10); }

TEST(SentenceWriter, PublishedChecksums) {
    for (const std::string_view line : published) {
        const std::size_t star = line.find('*');
        ASSERT_NE(star, std::string_view::npos) << line;
        const std::string_view body = line.substr(1, star - 1);
        const unsigned want = hex(line[star + 1]) * 16 + hex(line[star + 2]);
        EXPECT_EQ(checksum(body), want) << line;
        EXPECT_EQ(with_checksum(body), std::string(line) + "\r\n");
        EXPECT_TRUE(parse_sentence(line).ok()) << line;
    }
}

TEST(SentenceWriter, AtCompileTime) {
    static_assert(checksum("HEHDT,271.1,T") == 0x2A);  // Binnacle's own HDT, format_hdg's test
    static_assert(checksum("GPHDT,274.07,T") == 0x03);  // gpsd
    static_assert(checksum("HCXDR,A,171,D,PITCH,A,-37,D,ROLL,G,367,,MAGX,G,2420,,MAGY,G,-8984,,MAGZ") == 0x41);
    static_assert(checksum("") == 0);
    constexpr auto end = sentence_end(0x2A);
    static_assert(std::string_view(end.data(), end.size()) == "*2A\r\n");
}

TEST(SentenceWriter, EndOfSentence) {
    const auto text = [](std::uint8_t sum) {
        const auto e = sentence_end(sum);
        return std::string(e.data(), e.size());
    };
    EXPECT_EQ(text(0x00), "*00\r\n");
    EXPECT_EQ(text(0x0A), "*0A\r\n");  // upper case, two digits
    EXPECT_EQ(text(0xA0), "*A0\r\n");
    EXPECT_EQ(text(0xFF), "*FF\r\n");
    EXPECT_EQ(with_checksum(""), "$*00\r\n");
}

TEST(SentenceWriter, EveryLengthAndEveryByte) {
    // The run-time checksum reads eight bytes at a time and the last word shifted; every length from 0 to
    // 100 and every start within a buffer (alignment), against the XOR of the bytes one by one.
    std::string buffer;
    for (int k = 0; k < 120; ++k) buffer.push_back(static_cast<char>(0x20 + (k * 37 + 11) % 0x5F));
    for (std::size_t start = 0; start < 8; ++start)
        for (std::size_t n = 0; n + start <= 108; ++n) {
            const std::string_view body(buffer.data() + start, n);
            std::uint8_t want = 0;
            for (const char c : body) want = static_cast<std::uint8_t>(want ^ static_cast<unsigned char>(c));
            ASSERT_EQ(checksum(body), want) << "start " << start << ", length " << n;
        }
    // Each bit of each byte position reaches the sum (bytes outside printable ASCII too: 0x80-0xFF).
    for (std::size_t n : {1u, 7u, 8u, 9u, 15u, 16u, 17u, 80u})
        for (std::size_t at = 0; at < n; ++at)
            for (unsigned bit = 0; bit < 8; ++bit) {
                std::string body(n, 'A');
                body[at] = static_cast<char>('A' ^ (1u << bit));
                std::uint8_t want = (n % 2 == 1) ? 'A' : 0;
                want = static_cast<std::uint8_t>(want ^ (1u << bit));
                ASSERT_EQ(checksum(body), want) << n << ' ' << at << ' ' << bit;
            }
}

}  // namespace
}  // namespace binnacle::nmea
