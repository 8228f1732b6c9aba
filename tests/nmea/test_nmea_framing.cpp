// The frame around the fields: start character, line ends, length limit, checksum, address and talker,
// the options, the line splitter, for_each_sentence and ParseStats.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "nmea_test_util.hpp"

namespace {

using namespace nmea_test;

TEST(NmeaFraming, LineEndsLfCrLfOrNone) {
    for (const char* line : {"$GPHDT,274.07,T*03", "$GPHDT,274.07,T*03\n", "$GPHDT,274.07,T*03\r\n",
                             "$GPHDT,274.07,T*03\r"})
        EXPECT_EQ(parse_as<Hdt>(line).heading_deg, 274.07) << line;
    EXPECT_EQ(refusal("$GPHDT,274.07,T*03\r\r\n"), Reason::non_printable);
    EXPECT_EQ(refusal("$GPHDT,274.07,T*03\n\n"), Reason::non_printable);
}

TEST(NmeaFraming, StartCharacter) {
    EXPECT_EQ(parse_as<Hdt>("!GPHDT,274.07,T*03").heading_deg, 274.07);  // '!' (encapsulation) start accepted
    EXPECT_EQ(refusal("GPHDT,274.07,T*03"), Reason::no_start);
    EXPECT_EQ(refusal(" $GPHDT,274.07,T*03"), Reason::no_start);
    EXPECT_EQ(refusal("$$GPHDT,274.07,T*03"), Reason::bad_checksum);  // the second '$' is in the checksum
    EXPECT_EQ(refusal("\\s:r003669945,c:1241544035*4A\\$GPHDT,274.07,T*03"), Reason::no_start);  // TAG block
    // AIS, well framed but not one of ours.
    EXPECT_EQ(refusal("!AIVDM,1,1,,B,177KQJ5000G?tO`K>RA1wUbN0TKH,0*5C"), Reason::unknown_sentence);
}

TEST(NmeaFraming, EmptyLines) {
    EXPECT_EQ(refusal(""), Reason::empty);
    EXPECT_EQ(refusal("\n"), Reason::empty);
    EXPECT_EQ(refusal("\r\n"), Reason::empty);
}

std::string padded_hdt(std::size_t size) {  // a true heading of 274.07 with trailing zeros, `size` characters
    std::string body = "HEHDT,274.07";
    while (sentence(body + ",T").size() < size) body += '0';
    return sentence(body + ",T");
}

TEST(NmeaFraming, StrictLengthLimitCountsCrLf) {
    // 80 characters before the line end is the most the standard allows (82 with CR LF).
    const ParserOptions strict{.max_length = ParserOptions::standard_max_length};
    ASSERT_EQ(strict.max_length, 82U);
    const std::string longest = padded_hdt(80);
    ASSERT_EQ(longest.size(), 80U);
    EXPECT_TRUE(parse_sentence(longest, strict).ok());
    EXPECT_TRUE(parse_sentence(longest + "\r\n", strict).ok());
    EXPECT_TRUE(parse_sentence(longest + "\n", strict).ok());
    EXPECT_FALSE(parse_sentence(longest, strict).over_82());
    const std::string too_long = padded_hdt(81);
    ASSERT_EQ(too_long.size(), 81U);
    EXPECT_EQ(refusal(too_long, strict), Reason::too_long);
    EXPECT_EQ(refusal(too_long + "\r\n", strict), Reason::too_long);
    EXPECT_TRUE(parse_sentence(too_long, {.max_length = 83}).ok());
    EXPECT_TRUE(parse_sentence(too_long, {.max_length = 0}).ok());  // no limit
    EXPECT_EQ(refusal(std::string(100000, 'x')), Reason::too_long);  // checked before anything is scanned
}

TEST(NmeaFraming, LongerLinesUpTo164ByDefaultCountedOver82) {
    EXPECT_EQ(ParserOptions{}.max_length, 164U);
    // 81 characters + CR LF = 83: over the standard's 82, taken by default and marked.
    const ParseResult r81 = parse_sentence(padded_hdt(81) + "\r\n");
    ASSERT_TRUE(r81.ok());
    EXPECT_TRUE(r81.over_82());
    EXPECT_FALSE(parse_sentence(padded_hdt(80)).over_82());
    // 162 characters + CR LF = 164, the most; one more is too long.
    EXPECT_TRUE(parse_sentence(padded_hdt(162)).ok());
    EXPECT_TRUE(parse_sentence(padded_hdt(162)).over_82());
    EXPECT_EQ(refusal(padded_hdt(163)), Reason::too_long);
    // The SkyTraq PX1172RH_DS's GGA (gpsd's test/daemon/skytraq-PX1172RH_DS.log), 92 characters + CR LF.
    const std::string skytraq =
        "$GPGGA,003832.000,4404.1271062,N,12118.8438377,W,5,14,0.8,1127.630,M,-20.300,M,1.000,0000*74";
    ASSERT_EQ(skytraq.size(), 92U);
    const ParseResult gga = parse_sentence(skytraq);
    ASSERT_TRUE(gga.ok()) << name(gga.reason());
    EXPECT_TRUE(gga.over_82());
    EXPECT_FALSE(gga.short_form());
    EXPECT_EQ(gga.get_if<Gga>()->fix_quality, 5);
    EXPECT_EQ(gga.get_if<Gga>()->dgps_station, 0);
    EXPECT_EQ(refusal(skytraq, {.max_length = ParserOptions::standard_max_length}), Reason::too_long);
    // Counted: 2 over 82 of 3 parsed, and the refused line is not counted over 82.
    ParseStats stats;
    for_each_sentence(skytraq + "\r\n" + padded_hdt(80) + "\r\n" + padded_hdt(100) + "\r\n" + padded_hdt(170),
                      {}, stats, [](const Sentence&) {});
    EXPECT_EQ(stats.parsed_total(), 3U);
    EXPECT_EQ(stats.over_82, 2U);
    EXPECT_EQ(stats.refused_count(Reason::too_long), 1U);
}

TEST(NmeaFraming, EveryLengthAndEveryPositionOfTheEightByteScan) {
    // The frame is checked eight bytes at a time, with the last partial word read as the 8 bytes ending
    // at the line's end: at every line length and every position of the body, a byte outside 0x20–0x7E
    // is seen, a '*' ends the checksummed text, and every comma is counted (a lost comma would make
    // the sentence truncated, an extra one would misplace the 'T').
    const ParserOptions unlimited{.max_length = 0};
    for (std::size_t pad = 0; pad < 64; ++pad) {
        std::string body = "HEHDT,274.";
        body.append(pad, '0');
        body += ",T";
        const std::string good = sentence(body);
        ASSERT_EQ(parse_as<Hdt>(good, unlimited).heading_deg, 274.0) << good;
        EXPECT_EQ(refusal(good.substr(0, good.size() - 1) + (good.back() == '0' ? "1" : "0"), unlimited),
                  Reason::bad_checksum) << good;
        EXPECT_EQ(parse_as<Hdt>(sentence(body + ",,"), unlimited).heading_deg, 274.0);  // later fields ignored
        for (std::size_t i = 0; i < body.size(); ++i) {
            for (const char b : {'\x01', '\x1f', '\x7f', '\x80', '\xff'}) {
                std::string m = body;
                m[i] = b;
                EXPECT_EQ(refusal(sentence(m), unlimited), Reason::non_printable) << "pad " << pad << " at " << i;
            }
            // A '*' inside: the checksummed text ends there, and what follows is no '*hh'.
            std::string star = body;
            star[i] = '*';
            EXPECT_EQ(refusal(sentence(star), unlimited), Reason::bad_checksum) << star;
            // One more comma among the trailing zeros: field 2 becomes the zeros after it, which is no
            // 'T' — unless the comma was the last zero, leaving field 2 null and the 'T' in field 3.
            if (i > 10 && body[i] == '0') {
                std::string comma = body;
                comma[i] = ',';
                if (body[i + 1] == ',') {
                    EXPECT_EQ(parse_as<Hdt>(sentence(comma), unlimited).heading_deg, 274.0) << comma;
                } else {
                    EXPECT_EQ(refusal(sentence(comma), unlimited), Reason::bad_field) << comma;
                }
            }
        }
    }
}

TEST(NmeaFraming, ChecksumHexEitherCase) {
    EXPECT_TRUE(parse_sentence("$GPROT,,*5E").ok());  // [marnav]
    EXPECT_TRUE(parse_sentence("$GPROT,,*5e").ok());
    EXPECT_TRUE(parse_sentence("$HETHS,123.456,V*3d").ok());
}

TEST(NmeaFraming, WrongOrMalformedChecksums) {
    EXPECT_EQ(refusal("$GPHDT,274.07,T*04"), Reason::bad_checksum);
    EXPECT_EQ(refusal("$GPHDT,274.07,T*30"), Reason::bad_checksum);  // digits swapped
    EXPECT_EQ(refusal("$GPHDT,274.08,T*03"), Reason::bad_checksum);  // one digit changed
    EXPECT_EQ(refusal("$GPHDT,274.07,T*0"), Reason::bad_checksum);
    EXPECT_EQ(refusal("$GPHDT,274.07,T*"), Reason::bad_checksum);
    EXPECT_EQ(refusal("$GPHDT,274.07,T*033"), Reason::bad_checksum);
    EXPECT_EQ(refusal("$GPHDT,274.07,T*G3"), Reason::bad_checksum);
    EXPECT_EQ(refusal("$GPHDT,274.07,T*03 "), Reason::bad_checksum);
    EXPECT_EQ(refusal("$GPHDT,274.07,T* 03"), Reason::bad_checksum);
    EXPECT_EQ(refusal("$GPHDT,274.07*T*03"), Reason::bad_checksum);
    // A wrong checksum is refused even when a checksum is not required.
    EXPECT_EQ(refusal("$GPHDT,274.07,T*04", {.require_checksum = false}), Reason::bad_checksum);
}

TEST(NmeaFraming, MissingChecksumIsAnOption) {
    EXPECT_EQ(refusal("$GPHDT,274.07,T"), Reason::missing_checksum);
    EXPECT_EQ(refusal("$GPHDT,274.07,T\r\n"), Reason::missing_checksum);
    const ParserOptions lenient{.require_checksum = false};
    EXPECT_EQ(parse_as<Hdt>("$GPHDT,274.07,T", lenient).heading_deg, 274.07);
    EXPECT_EQ(parse_as<Hdt>("$GPHDT,274.07,T*03", lenient).heading_deg, 274.07);
}

TEST(NmeaFraming, AddressAndTalker) {
    EXPECT_EQ(parse_as<Hdt>(sentence("IIHDT,1,T")).talker, "II");
    EXPECT_EQ(parse_as<Hdt>(sentence("U3HDT,1,T")).talker, "U3");  // user-configured talker U0–U9
    EXPECT_EQ(refusal(sentence("gpHDT,1,T")), Reason::bad_address);
    EXPECT_EQ(refusal(sentence("GPhdt,1,T")), Reason::bad_address);
    EXPECT_EQ(refusal(sentence("GPHD1,1,T")), Reason::bad_address);
    EXPECT_EQ(refusal(sentence("GPHD,1,T")), Reason::bad_address);
    EXPECT_EQ(refusal(sentence("GPHDTX,1,T")), Reason::bad_address);
    EXPECT_EQ(refusal(sentence(",1,T")), Reason::bad_address);
    EXPECT_EQ(refusal(sentence("")), Reason::bad_address);
    EXPECT_EQ(refusal("$"), Reason::missing_checksum);
    EXPECT_EQ(refusal("$", {.require_checksum = false}), Reason::bad_address);
}

TEST(NmeaFraming, UnknownAndProprietarySentences) {
    // gpsd's Garmin PGRME example carries a wrong checksum (*22; the XOR of its body is 1C): refused as
    // such. With a good checksum it is a proprietary sentence, unknown here.
    EXPECT_EQ(refusal("$PGRME,15.0,M,45.0,M,25.0,M*22"), Reason::bad_checksum);          // [gpsd]
    EXPECT_EQ(refusal("$PGRME,15.0,M,45.0,M,25.0,M*1C"), Reason::unknown_sentence);
    EXPECT_EQ(refusal("$GPTXT,01,01,02,ANTSTATUS=INIT*25"), Reason::unknown_sentence);   // [minmea]
    EXPECT_EQ(refusal("$GPGSA,A,3,02,08,09,05,04,26,,,,,,,4.92,3.86,3.05*00"), Reason::unknown_sentence);  // [minmea]
    EXPECT_EQ(refusal(sentence("PSXN,23,0.02,-0.76,330.56,*0B")), Reason::bad_checksum);  // a '*' in the body
    EXPECT_EQ(refusal(sentence("PSXN,23,0.02,-0.76,330.56")), Reason::unknown_sentence);
}

TEST(NmeaFraming, ForEachLineSplitsLfAndCrLf) {
    std::vector<std::string> lines;
    for_each_line("a\r\nb\n\nc\r\rd\r\n\r\ne", [&](std::string_view l) { lines.emplace_back(l); });
    EXPECT_EQ(lines, (std::vector<std::string>{"a", "b", "", "c\r\rd", "", "e"}));
    lines.clear();
    for_each_line("x\r\n", [&](std::string_view l) { lines.emplace_back(l); });
    EXPECT_EQ(lines, (std::vector<std::string>{"x"}));  // no empty remainder after the last line end
    lines.clear();
    for_each_line("", [&](std::string_view l) { lines.emplace_back(l); });
    EXPECT_TRUE(lines.empty());
}

TEST(NmeaFraming, ForEachSentenceCountsEveryLine) {
    const std::string log =
        "$HCHDG,45.8,,,0.6,E*16\r\n"
        "$GPHDT,274.07,T*03\r\n"
        "$GPHDT,274.07,T*04\r\n"                  // wrong checksum
        "\r\n"                                    // blank
        "$GPGSA,A,3,02,08,09,05,04,26,,,,,,,4.92,3.86,3.05*00\r\n"  // unknown
        "$GNRMC,001031.00,A,4404.13993,N,12118.8\r\n"              // cut short
        "$HEROT,0.0,A*2B\r\n"
        "$HEROT,0.0,A*2B";                        // the last line has no line end
    ParseStats stats;
    std::vector<SentenceType> seen;
    for_each_sentence(log, {}, stats, [&](const Sentence& s) { seen.push_back(type_of(s)); });
    EXPECT_EQ(seen, (std::vector<SentenceType>{SentenceType::hdg, SentenceType::hdt, SentenceType::rot,
                                               SentenceType::rot}));
    EXPECT_EQ(stats.lines, 8U);
    EXPECT_EQ(stats.parsed_total(), 4U);
    EXPECT_EQ(stats.refused_total(), 4U);
    EXPECT_EQ(stats.parsed_count(SentenceType::rot), 2U);
    EXPECT_EQ(stats.refused_count(Reason::bad_checksum), 1U);
    EXPECT_EQ(stats.refused_count(Reason::empty), 1U);
    EXPECT_EQ(stats.refused_count(Reason::unknown_sentence), 1U);
    EXPECT_EQ(stats.refused_count(Reason::missing_checksum), 1U);
    ParseStats twice = stats;
    twice += stats;
    EXPECT_EQ(twice.lines, 16U);
    EXPECT_EQ(twice.refused_count(Reason::bad_checksum), 2U);
}

TEST(NmeaFraming, NamesOfTypesAndReasons) {
    EXPECT_EQ(name(SentenceType::hdg), "HDG");
    EXPECT_EQ(name(SentenceType::xdr), "XDR");
    EXPECT_EQ(name(Reason::empty), "empty");
    EXPECT_EQ(name(Reason::bad_field), "bad_field");
    for (std::size_t i = 0; i < reason_count; ++i) {
        EXPECT_NE(name(static_cast<Reason>(i)), "?");
        EXPECT_NE(describe(static_cast<Reason>(i)), "?");
    }
    for (std::size_t i = 0; i < sentence_type_count; ++i) EXPECT_EQ(name(static_cast<SentenceType>(i)).size(), 3U);
    // The variant order is the SentenceType order.
    EXPECT_EQ(parse_sentence("$HCXDR,A,171,D,PITCH,A,-37,D,ROLL,G,367,,MAGX,G,2420,,MAGY,G,-8984,,MAGZ*41").type(),
              SentenceType::xdr);
    EXPECT_EQ(parse_sentence("$GPZDA,160012.71,11,03,2004,-1,00*7D").type(), SentenceType::zda);
}

}  // namespace
