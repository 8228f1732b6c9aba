// Hostile input: garbage, binary bytes (NUL included), truncated lines, wrong checksums, fields holding
// 1e400 / nan / inf / 1.2.3, 400-digit numbers, thousands of commas, and a property test over 100 000
// random lines (random bytes, printable noise, mutated real sentences, and well-framed sentences of random
// fields): the parser never crashes, never reads outside the line (each line sits in its own exact-size
// heap block, so AddressSanitizer sees any over-read), and every line is either parsed or refused with
// one reason. Parsed values are always finite and within their ranges, and a null field is always absent.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "nmea_test_util.hpp"

namespace {

using namespace nmea_test;

/// Published examples (sources in test_nmea_sentences.cpp), one of each sentence and more.
const std::vector<std::string> kValid = {
    "$HCHDG,45.8,,,0.6,E*16",
    "$INHDG,180,5,W,10,W*6D",
    "$HCHDM,45.8,M*10",
    "$GPHDT,274.07,T*03",
    "$GPTHS,123.456,A*30",
    "$HEROT,0.0,A*2B",
    "$GNRMC,001031.00,A,4404.13993,N,12118.86023,W,0.146,,100117,,,A*7B",
    "$GPRMC,225446,A,4916.45,N,12311.12,W,000.5,054.7,191194,020.3,E*68",
    "$GNGGA,001043.00,4404.14036,N,12118.85961,W,1,12,0.98,1113.0,M,-21.3,M,,*47",
    "$GPGGA,184353.07,1929.045,S,02410.506,E,1,04,2.6,100.00,M,-33.9,M,,0000*6D",
    "$GPVTG,220.86,T,,M,2.550,N,4.724,K,A*34",
    "$GPZDA,160012.71,11,03,2004,-1,00*7D",
    "$HCXDR,A,171,D,PITCH,A,-37,D,ROLL,G,367,,MAGX,G,2420,,MAGY,G,-8984,,MAGZ*41",
    "$YXXDR,A,-64.437,M,N,A,054.454,D,E,C,17.09,C,T-N1052*46",
};

/// The line in a heap block of exactly its size, so that reading one byte past it is an ASan error.
struct ExactLine {
    std::unique_ptr<char[]> bytes;
    std::size_t size;
    explicit ExactLine(std::string_view s) : bytes(new char[s.size()]), size(s.size()) {
        if (size > 0) std::memcpy(bytes.get(), s.data(), size);
    }
    std::string_view view() const { return {bytes.get(), size}; }
};

TEST(NmeaHostile, PublishedExamplesAllParse) {
    for (const std::string& line : kValid) EXPECT_TRUE(parse_sentence(line).ok()) << line;
}

TEST(NmeaHostile, Garbage) {
    EXPECT_EQ(refusal("hello, world"), Reason::no_start);
    EXPECT_EQ(refusal("*"), Reason::no_start);
    EXPECT_EQ(refusal(",,,,,,"), Reason::no_start);
    EXPECT_EQ(refusal("$,,,,,,*2C", {.require_checksum = false}), Reason::bad_checksum);
    EXPECT_EQ(refusal(sentence(",,,,,,")), Reason::bad_address);
    EXPECT_EQ(refusal(sentence("$$$$$")), Reason::bad_address);
    EXPECT_EQ(refusal(sentence("*")), Reason::bad_checksum);
    EXPECT_EQ(refusal("$GPHDT,274.07,T*03$GPHDT,274.07,T*03"), Reason::bad_checksum);  // two glued lines
    EXPECT_EQ(refusal(sentence("GPHDT,274.07,T$GPHDT,274.07,T")), Reason::bad_field);
}

TEST(NmeaHostile, BinaryBytesIncludingNul) {
    using namespace std::string_literals;
    EXPECT_EQ(refusal("\0\0\0\0"s), Reason::no_start);
    EXPECT_EQ(refusal("\xff\xfe$GPHDT,274.07,T*03"s), Reason::no_start);
    EXPECT_EQ(refusal("$\0GPHDT,274.07,T*03"s), Reason::non_printable);
    EXPECT_EQ(refusal(sentence("GPHDT,274.07\0,T"s)), Reason::non_printable);  // NUL, genuine checksum
    EXPECT_EQ(refusal(sentence("GPHDT,274.07,T\t")), Reason::non_printable);
    EXPECT_EQ(refusal(sentence("GPHDT,274\xc2\xb0,T")), Reason::non_printable);  // UTF-8 degree sign
    EXPECT_EQ(refusal(sentence("GPHDT,274.07,T\x7f")), Reason::non_printable);   // DEL
    EXPECT_EQ(refusal("$GPHDT,274.07,T*0\x03"s), Reason::non_printable);         // in the checksum
    EXPECT_EQ(refusal("$GPHDT,274.07,T*03\0"s), Reason::non_printable);          // after it
    // Every single byte value at every position of a real sentence: never parsed unless it is the
    // original byte (the checksum catches every single-byte change).
    const std::string line = "$GPHDT,274.07,T*03";
    for (std::size_t i = 0; i < line.size(); ++i) {
        for (int b = 0; b < 256; ++b) {
            std::string m = line;
            m[i] = static_cast<char>(b);
            const ParseResult r = parse_sentence(ExactLine(m).view());
            if (m == line) {
                EXPECT_TRUE(r.ok());
            } else {
                // The checksum catches every single-byte change; only the start character is outside
                // it, and '!' is a start character too.
                EXPECT_TRUE(!r.ok() || (i == 0 && b == '!')) << "position " << i << " byte " << b;
            }
        }
    }
}

TEST(NmeaHostile, TruncatedLines) {
    for (const std::string& line : kValid) {
        for (std::size_t n = 0; n < line.size(); ++n) {
            const ExactLine cut(std::string_view(line).substr(0, n));
            const ParseResult strict = parse_sentence(cut.view());
            EXPECT_FALSE(strict.ok()) << cut.view();
            // Without a required checksum a cut line may be a shorter valid sentence (RMC without its
            // mode, XDR with fewer quadruplets) or is refused; it is never misread.
            const ParseResult lenient = parse_sentence(cut.view(), {.require_checksum = false});
            if (!lenient.ok()) {
                EXPECT_LT(static_cast<std::size_t>(lenient.reason()), reason_count);
            }
        }
    }
    EXPECT_EQ(refusal("$GNRMC,001031.00,A,4404.13993,N,12118", {.require_checksum = false}), Reason::truncated);
    EXPECT_EQ(refusal("$GNRMC,001031.00,A,4404.1399", {.require_checksum = false}), Reason::truncated);
    EXPECT_EQ(refusal("$GPHDT,274.07", {.require_checksum = false}), Reason::truncated);
    EXPECT_EQ(refusal("$GPHDT", {.require_checksum = false}), Reason::truncated);
    EXPECT_EQ(refusal("$GNGGA,001043.00,4404.14036,N,12118.85961,W,1,12,0.98,1113.0,M,-21.3,M,*47"),
              Reason::bad_checksum);
}

TEST(NmeaHostile, EveryWrongChecksumOfEveryExample) {
    for (const std::string& line : kValid) {
        const std::size_t star = line.rfind('*');
        const std::string body = line.substr(0, star + 1);
        for (int v = 0; v < 256; ++v) {
            const std::string m = fmt::format("{}{:02X}", body, v);
            if (m == line) continue;
            EXPECT_EQ(refusal(m), Reason::bad_checksum) << m;
        }
    }
}

TEST(NmeaHostile, NumbersThatAreNotNmeaNumbers) {
    for (const char* bad : {"1e400", "1e5", "1E5", "nan", "NaN", "inf", "-inf", "infinity", "1.2.3", "0x1A",
                            " 45", "45 ", "4 5", "+-1", "--1", "1-", "-", "+", ".", "..", "1..2", "e",
                            "1_000", "١٢"}) {
        const std::string_view b(bad);
        const bool ascii = std::all_of(b.begin(), b.end(), [](char c) { return c >= 0x20 && c < 0x7f; });
        const Reason expected = ascii ? Reason::bad_field : Reason::non_printable;
        EXPECT_EQ(refusal(sentence(fmt::format("HEHDT,{},T", bad))), expected) << bad;
        EXPECT_EQ(refusal(sentence(fmt::format("HEROT,{},A", bad))), expected) << bad;
        EXPECT_EQ(refusal(sentence(fmt::format("HCXDR,G,{},,MAGX", bad))), expected) << bad;
        EXPECT_EQ(refusal(sentence(fmt::format("GPRMC,120000,A,{},N,,,,,010626,,", bad))), expected) << bad;
        EXPECT_EQ(refusal(sentence(fmt::format("GPRMC,{},A,,,,,,,010626,,", bad))), expected) << bad;
        EXPECT_EQ(refusal(sentence(fmt::format("GPRMC,120000,A,,,,,,,{},,", bad))), expected) << bad;
        EXPECT_EQ(refusal(sentence(fmt::format("GPGGA,120000,,,,,1,09,1.1,{},M,,M,,", bad))), expected) << bad;
        EXPECT_EQ(refusal(sentence(fmt::format("GPZDA,120000,11,03,{},,", bad))), expected) << bad;
    }
}

TEST(NmeaHostile, HugeNumbers) {
    const ParserOptions unlimited{.max_length = 0};
    const std::string big(400, '9');
    EXPECT_EQ(refusal(sentence("HEROT," + big + ",A"), unlimited), Reason::bad_field);  // overflows a double
    EXPECT_EQ(refusal(sentence("HEHDT," + big + ",T"), unlimited), Reason::bad_field);
    EXPECT_EQ(refusal(sentence("HCXDR,G,-" + big + ",,MAGX"), unlimited), Reason::bad_field);
    EXPECT_EQ(refusal(sentence("GPRMC,120000,A," + big + ",N,,,,,010626,,"), unlimited), Reason::bad_field);
    EXPECT_EQ(refusal(sentence("GPGGA,120000,,,,,1," + big + ",1.1,,M,,M,,"), unlimited), Reason::bad_field);
    EXPECT_EQ(refusal(sentence("GPZDA,120000,11,03," + big + ",,"), unlimited), Reason::bad_field);
    // 308 nines are still a double; a rate of turn has no range, so it is kept.
    const Rot r = parse_as<Rot>(sentence("HEROT," + std::string(308, '9') + ",A"), unlimited);
    ASSERT_TRUE(r.rate_deg_per_min);
    EXPECT_TRUE(std::isfinite(*r.rate_deg_per_min));
    // A vanishingly small number is refused or read as a tiny finite value, never as garbage.
    const ParseResult tiny = parse_sentence(sentence("HEROT,0." + std::string(400, '0') + "1,A"), unlimited);
    if (tiny.ok()) {
        EXPECT_TRUE(std::isfinite(*tiny.get_if<Rot>()->rate_deg_per_min));
    }
}

TEST(NmeaHostile, HugeNumbersOfCommas) {
    const ParserOptions unlimited{.max_length = 0};
    const std::string commas(10000, ',');
    EXPECT_EQ(refusal(sentence("GPHDT,274.07,T" + commas)), Reason::too_long);
    // Extra (later-edition) fields are ignored, however many.
    EXPECT_EQ(parse_as<Hdt>(sentence("GPHDT,274.07,T" + commas), unlimited).heading_deg, 274.07);
    EXPECT_EQ(refusal(sentence("HCXDR" + commas), unlimited), Reason::bad_field);  // 2500 empty quadruplets
    EXPECT_EQ(refusal(sentence("HCXDR" + commas + ","), unlimited), Reason::truncated);
    EXPECT_EQ(refusal(sentence(commas), unlimited), Reason::bad_address);
    EXPECT_FALSE(parse_as<Rmc>(sentence("GPRMC" + commas), unlimited).time);  // every field null
}

// ------------------------------------------------------------------------------------ property test

/// Checks what must hold of any parse result; returns false (with a test failure) if something doesn't.
void check_invariants(std::string_view line, const ParseResult& r, const ParserOptions& options) {
    if (!r.ok()) {
        ASSERT_LT(static_cast<std::size_t>(r.reason()), reason_count) << line;
        return;
    }
    ASSERT_FALSE(line.empty());
    ASSERT_TRUE(line[0] == '$' || line[0] == '!') << line;
    ASSERT_TRUE(options.max_length == 0 || line.size() <= options.max_length) << line;
    const auto finite = [&](const std::optional<double>& v) { EXPECT_TRUE(!v || std::isfinite(*v)) << line; };
    const auto direction = [&](const std::optional<double>& v) {
        EXPECT_TRUE(!v || (*v >= 0.0 && *v <= 360.0)) << line;
    };
    const auto ew = [&](const std::optional<double>& v) { EXPECT_TRUE(!v || std::fabs(*v) <= 180.0) << line; };
    const auto time = [&](const std::optional<UtcTime>& t) {
        EXPECT_TRUE(!t || (t->hour <= 23 && t->minute <= 59 && t->second >= 0.0 && t->second < 61.0)) << line;
    };
    const auto date = [&](const std::optional<Date>& d) {
        EXPECT_TRUE(!d || (d->month >= 1 && d->month <= 12 && d->day >= 1 && d->day <= 31)) << line;
    };
    const auto position = [&](const std::optional<double>& lat, const std::optional<double>& lon) {
        EXPECT_TRUE(!lat || std::fabs(*lat) <= 90.0) << line;
        EXPECT_TRUE(!lon || std::fabs(*lon) <= 180.0) << line;
    };
    std::visit(
        [&](const auto& s) {
            using T = std::decay_t<decltype(s)>;
            if constexpr (std::is_same_v<T, Hdg>) {
                direction(s.heading_deg), ew(s.deviation_deg), ew(s.variation_deg);
            } else if constexpr (std::is_same_v<T, Hdm> || std::is_same_v<T, Hdt> || std::is_same_v<T, Ths>) {
                direction(s.heading_deg);
            } else if constexpr (std::is_same_v<T, Rot>) {
                finite(s.rate_deg_per_min);
            } else if constexpr (std::is_same_v<T, Rmc>) {
                time(s.time), position(s.latitude_deg, s.longitude_deg), finite(s.speed_knots);
                direction(s.course_true_deg), date(s.date), ew(s.variation_deg);
                EXPECT_TRUE(!s.speed_knots || *s.speed_knots >= 0.0);
            } else if constexpr (std::is_same_v<T, Gga>) {
                time(s.time), position(s.latitude_deg, s.longitude_deg), finite(s.hdop), finite(s.altitude_m);
                finite(s.geoid_separation_m), finite(s.dgps_age_s);
                EXPECT_TRUE(!s.fix_quality || *s.fix_quality <= 9);
                EXPECT_TRUE(!s.dgps_station || *s.dgps_station <= 1023);
            } else if constexpr (std::is_same_v<T, Vtg>) {
                direction(s.course_true_deg), direction(s.course_magnetic_deg);
                finite(s.speed_knots), finite(s.speed_kmh);
            } else if constexpr (std::is_same_v<T, Zda>) {
                time(s.time), date(s.date);
                EXPECT_TRUE(!s.zone_hours || std::abs(*s.zone_hours) <= 13);
            } else if constexpr (std::is_same_v<T, Xdr>) {
                EXPECT_LE(s.count, Xdr::capacity);
                for (const XdrMeasurement& m : s.view()) {
                    finite(m.value);
                    EXPECT_LE(m.name.size, TransducerName::capacity);
                }
            }
        },
        r.sentence());
}

TEST(NmeaProperty, HundredThousandRandomLinesNeverCrashAndAreAllCounted) {
    std::mt19937_64 rng(20261213);
    const auto uniform = [&](std::size_t n) { return static_cast<std::size_t>(rng() % n); };
    static constexpr std::string_view kNoise = "$!*,,,,,..--+0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefxyz \\^~";
    static constexpr std::string_view kFormatters[] = {"HDG", "HDM", "HDT", "THS", "ROT",
                                                       "RMC", "GGA", "VTG", "ZDA", "XDR"};
    static constexpr std::string_view kTokens[] = {
        "",     "",      "",      "",      "",      "",      "0",     "1",    "45.8",   "-12.5", "359.99", "360", "360.1", "180",
        "4404.13993", "12118.86023", "5960.0", "9000.0", "18000.0", "001031.00", "235960", "240000",
        "100117", "290224", "310426", "2004", "-1", "+13", "14", "A", "V", "N", "S", "E", "W", "T", "M",
        "K", "G", "D", "MAGX", "PITCH", "1e400", "nan", "inf", "1.2.3", "-", ".", "+-1", "0x10",
        "99999999999999999999999", "0.0000000000000000000000001", "ABCDEFGHIJKLMNOPQ",
        "235960.999999999999999999", "235959.9999999999"};

    const ParserOptions options_list[] = {{}, {.require_checksum = false}, {.max_length = 0}};
    ParseStats stats;
    std::size_t parsed = 0;
    constexpr std::size_t kLines = 100000;
    for (std::size_t i = 0; i < kLines; ++i) {
        std::string line;
        switch (i % 4) {
            case 0: {  // random bytes
                const std::size_t n = uniform(100);
                for (std::size_t k = 0; k < n; ++k) line += static_cast<char>(rng() & 0xFF);
                if (uniform(2) == 0) line.insert(0, "$");
                break;
            }
            case 1: {  // printable noise
                const std::size_t n = uniform(100);
                line = "$";
                for (std::size_t k = 0; k < n; ++k) line += kNoise[uniform(kNoise.size())];
                break;
            }
            case 2: {  // a real sentence with a few edits, sometimes with its checksum made good again
                line = kValid[uniform(kValid.size())];
                const std::size_t edits = 1 + uniform(3);
                for (std::size_t e = 0; e < edits && !line.empty(); ++e) {
                    const std::size_t pos = uniform(line.size());
                    switch (uniform(4)) {
                        case 0: line[pos] = kNoise[uniform(kNoise.size())]; break;
                        case 1: line[pos] = static_cast<char>(rng() & 0xFF); break;
                        case 2: line.erase(pos, 1 + uniform(5)); break;
                        default: line.insert(pos, 1, kNoise[uniform(kNoise.size())]); break;
                    }
                }
                const std::size_t star = line.rfind('*');
                if (uniform(2) == 0 && star != std::string::npos && line.size() > 1)
                    line = sentence(std::string_view(line).substr(1, star - 1));
                break;
            }
            default: {  // a well-framed sentence: random fields, or a real one's fields with a few replaced
                static constexpr std::size_t kFieldCounts[] = {5, 2, 2, 2, 2, 12, 14, 9, 6, 8};
                // One valid field list of each type (kFieldCounts[type] fields each), in kFormatters' order.
                static constexpr std::string_view kTemplates[][14] = {
                    {"45.8", "1.5", "W", "0.6", "E"},
                    {"45.8", "M"},
                    {"274.07", "T"},
                    {"123.456", "A"},
                    {"-12.5", "A"},
                    {"001031.00", "A", "4404.13993", "N", "12118.86023", "W", "0.146", "54.7", "100117", "3.5",
                     "W", "A"},
                    {"001043.00", "4404.14036", "N", "12118.85961", "W", "1", "12", "0.98", "1113.0", "M", "-21.3",
                     "M", "3.2", "0000"},
                    {"220.86", "T", "200.1", "M", "2.550", "N", "4.724", "K", "A"},
                    {"160012.71", "11", "03", "2004", "-1", "00"},
                    {"G", "367", "", "MAGX", "G", "2420", "", "MAGY"},
                };
                const std::size_t type = uniform(std::size(kFormatters));
                std::string body = "GP";
                body += kFormatters[type];
                // Mostly the sentence's own field count (give or take one), so that the fields are read.
                const std::size_t fields =
                    uniform(5) == 0 ? uniform(16) : kFieldCounts[type] + uniform(3) - (kFieldCounts[type] > 2 ? 1 : 0);
                // All fields random (which a field parser nearly always refuses: 2 % of such lines parse),
                // or the template's fields with 0–2 of them replaced by random tokens, so that every type
                // parses often and edge values (360, 235960, 5960.0, 18000.0 …) land in every position.
                const bool all_random = uniform(2) == 0;
                std::size_t replaced[2] = {kFieldCounts[type], kFieldCounts[type]};  // none by default
                const std::size_t edits = uniform(3);
                for (std::size_t e = 0; e < edits; ++e) replaced[e] = uniform(kFieldCounts[type]);
                for (std::size_t k = 0; k < fields; ++k) {
                    body += ',';
                    const bool from_template = !all_random && k < kFieldCounts[type] && k != replaced[0] && k != replaced[1];
                    body += from_template ? kTemplates[type][k] : kTokens[uniform(std::size(kTokens))];
                }
                line = sentence(body);
                if (uniform(4) == 0) line += "\r\n";
                break;
            }
        }
        const ExactLine exact(line);
        const ParserOptions& options = options_list[i % 3];
        const ParseResult r = parse_sentence(exact.view(), options);
        stats.count(r);
        parsed += r.ok() ? 1 : 0;
        std::string_view stripped = exact.view();
        if (!stripped.empty() && stripped.back() == '\n') stripped.remove_suffix(1);
        if (!stripped.empty() && stripped.back() == '\r') stripped.remove_suffix(1);
        ParserOptions counted = options;
        if (counted.max_length != 0) counted.max_length -= 2;  // the limit counts CR LF
        check_invariants(stripped, r, counted);
        if (HasFatalFailure()) return;
        // Deterministic: the same line gives the same answer.
        const ParseResult again = parse_sentence(exact.view(), options);
        ASSERT_EQ(again.ok(), r.ok());
        if (!r.ok()) {
            ASSERT_EQ(again.reason(), r.reason());
        }
    }
    EXPECT_EQ(stats.lines, kLines);
    EXPECT_EQ(stats.parsed_total() + stats.refused_total(), kLines);
    EXPECT_EQ(stats.parsed_total(), parsed);
    // The generators reach the field parsers: a good share of lines parse, and every reason occurs.
    EXPECT_GT(parsed, kLines / 20);
    for (std::size_t k = 0; k < reason_count; ++k)
        EXPECT_GT(stats.refused[k], 0U) << "reason " << name(static_cast<Reason>(k)) << " never produced";
    for (std::size_t k = 0; k < sentence_type_count; ++k)
        EXPECT_GT(stats.parsed[k], 0U) << "type " << name(static_cast<SentenceType>(k)) << " never parsed";
}

TEST(NmeaProperty, NullFieldsAreAbsentAndGivenFieldsPresent) {
    // Each field either null or a valid value, at random: presence must follow the text exactly.
    std::mt19937_64 rng(7);
    for (int i = 0; i < 2000; ++i) {
        const bool h = rng() & 1, d = rng() & 1, v = rng() & 1;
        const std::string body = fmt::format("HCHDG,{},{},{}", h ? "12.5" : "", d ? "1.5,W" : ",", v ? "0.0,E" : ",");
        const Hdg s = parse_as<Hdg>(sentence(body));
        EXPECT_EQ(s.heading_deg.has_value(), h) << body;
        EXPECT_EQ(s.deviation_deg.has_value(), d) << body;
        EXPECT_EQ(s.variation_deg.has_value(), v) << body;
        if (d) {
            EXPECT_EQ(*s.deviation_deg, -1.5);
        }

        const bool t = rng() & 1, p = rng() & 1, g = rng() & 1, c = rng() & 1, dt = rng() & 1;
        const std::string rmc = fmt::format("GPRMC,{},A,{},{},{},{},,", t ? "120000" : "",
                                            p ? "5430.5,N,01840.25,E" : ",,,", g ? "0.0" : "", c ? "0.0" : "",
                                            dt ? "010626" : "");
        const Rmc r = parse_as<Rmc>(sentence(rmc));
        EXPECT_EQ(r.time.has_value(), t) << rmc;
        EXPECT_EQ(r.latitude_deg.has_value(), p) << rmc;
        EXPECT_EQ(r.longitude_deg.has_value(), p) << rmc;
        EXPECT_EQ(r.speed_knots.has_value(), g) << rmc;  // 0.0 when sent as 0.0, absent when null
        EXPECT_EQ(r.course_true_deg.has_value(), c) << rmc;
        EXPECT_EQ(r.date.has_value(), dt) << rmc;
        EXPECT_FALSE(r.variation_deg) << rmc;
    }
}

}  // namespace
