// The real device logs of tests/data/nmea-real/ (a copy of the shared corpus; its README names each device and source) as a test suite:
// for every file, the sentences the program's path parses (split_timestamp, then parse_sentence, as
// `binnacle nmea` reads a log) are, type by type, the lines this test finds by its OWN framing rules
// below (a start character at the line's start or after a time stamp it recognises, the checksum XORed
// here, the address, the type's least field count) — and the totals counted by hand with grep, written
// out. No '#' comment line is ever parsed, whatever it quotes. Every HDG's heading goes back out with
// the characters it came with. The directory is BINNACLE_NMEA_REAL_DIR (environment, else the compile
// definition: tests/data/nmea-real); the suite is skipped, saying so, without it.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "binnacle/nmea/heading_output.hpp"
#include "binnacle/nmea/nmea.hpp"
#include "binnacle/nmea_io/nmea_source.hpp"

namespace binnacle::nmea {
namespace real_logs_test {

namespace fs = std::filesystem;

fs::path corpus_dir() {
    if (const char* env = std::getenv("BINNACLE_NMEA_REAL_DIR"); env && *env) return env;
    return BINNACLE_NMEA_REAL_DIR;
}

std::vector<fs::path> corpus_files() {
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(corpus_dir()))
        if (e.is_regular_file() && e.path().filename() != "README.md") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    return files;
}

std::vector<std::string> lines_of(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::vector<std::string> lines;
    std::string line;
    while (std::getline(in, line)) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        lines.push_back(line);
    }
    return lines;
}

// --- the test's own framing rules -------------------------------------------------------------------

/// The sentence of a line: from its start when it starts with '$' or '!', or after an ISO 8601 or Unix
/// seconds time stamp and a separator; nothing otherwise (a comment, prose, JSON).
std::optional<std::string> own_sentence(const std::string& line) {
    if (!line.empty() && (line[0] == '$' || line[0] == '!')) return line;
    static const std::regex stamped(
        R"(^(\d{4}-\d\d-\d\d[T ]\d\d:\d\d:\d\d(\.\d+)?(Z|[+-]\d\d:?\d\d)?|\d{9,12}(\.\d+)?)[ \t,;]\s*([$!].*)$)");
    std::smatch m;
    if (std::regex_match(line, m, stamped)) return m[5].str();
    return std::nullopt;
}

/// '*' and two hex digits end the sentence, and they are the XOR of every byte between the start and '*'.
bool own_checksum_ok(const std::string& s) {
    const std::size_t star = s.rfind('*');
    if (star == std::string::npos || star + 3 != s.size()) return false;
    unsigned x = 0;
    for (std::size_t i = 1; i < star; ++i) x ^= static_cast<unsigned char>(s[i]);
    unsigned want = 0;
    for (std::size_t i = star + 1; i < s.size(); ++i) {
        const char c = s[i];
        const int v = c >= '0' && c <= '9' ? c - '0' : c >= 'A' && c <= 'F' ? c - 'A' + 10 : c >= 'a' && c <= 'f' ? c - 'a' + 10 : -1;
        if (v < 0) return false;
        want = want * 16 + static_cast<unsigned>(v);
    }
    return x == want;
}

/// The fields a sentence needs at least (its oldest form; GGA's 13 is the Saab R4's short form).
const std::map<std::string, std::size_t> kLeastFields = {{"HDG", 5}, {"HDM", 2}, {"HDT", 2},  {"THS", 2},
                                                         {"ROT", 2}, {"RMC", 11}, {"GGA", 13}, {"VTG", 4},
                                                         {"ZDA", 6}, {"XDR", 3}};

/// The type ("HDG") of a well-framed line of one of the ten types, by the test's rules; "" otherwise.
std::string own_type(const std::string& s) {
    if (s.size() + 2 > 164) return "";  // the default length bound, counted with CR LF
    for (const char c : s)
        if (c < 0x20 || c > 0x7E) return "";
    if (!own_checksum_ok(s)) return "";
    const std::size_t star = s.rfind('*');
    const std::string body = s.substr(1, star - 1);
    const std::string address = body.substr(0, body.find(','));
    if (address.size() != 5 || address[0] == 'P') return "";
    for (std::size_t i = 0; i < 5; ++i)
        if (!((address[i] >= 'A' && address[i] <= 'Z') || (i < 2 && address[i] >= '0' && address[i] <= '9'))) return "";
    const std::string type = address.substr(2);
    const auto least = kLeastFields.find(type);
    if (least == kLeastFields.end()) return "";
    const auto fields = static_cast<std::size_t>(std::count(body.begin(), body.end(), ','));
    if (fields < least->second) return "";  // malformed by the test's rules: short of fields
    return type;
}

/// Field `k` (1-based) of a sentence, by splitting at commas before the '*'.
std::string field(const std::string& s, std::size_t k) {
    std::string body = s.substr(0, s.rfind('*'));
    std::istringstream in(body);
    std::string f;
    for (std::size_t i = 0; i <= k && std::getline(in, f, ','); ++i) {
    }
    return f;
}

// --- the totals counted by hand (grep -cE '^[$!][A-Z0-9]{2}TYPE[,*]' on each file, CR removed) --------

using Counts = std::map<std::string, std::uint64_t>;
const std::map<std::string, Counts> kCountedByHand = {
    {"gpsd-bundg_zeus_9.log", {{"HDG", 1457}, {"RMC", 146}, {"GGA", 138}, {"VTG", 148}, {"ZDA", 154}, {"XDR", 148}}},
    {"gpsd-hemi.log", {{"HDT", 215}, {"GGA", 215}, {"VTG", 215}, {"ZDA", 108}}},
    {"gpsd-pypilot.log", {{"HDM", 7}, {"ROT", 7}, {"XDR", 15}}},
    {"gpsd-rst39.log", {{"HDT", 4}, {"RMC", 4}, {"GGA", 40}, {"ZDA", 4}}},
    {"gpsd-saab-r4.log", {{"HDT", 12}, {"ROT", 12}, {"RMC", 12}, {"GGA", 12}, {"VTG", 12}, {"ZDA", 12}}},
    {"gpsd-skytraq-PX1172RH_DS.log", {{"HDT", 9}, {"THS", 9}, {"RMC", 9}, {"GGA", 9}, {"VTG", 9}, {"ZDA", 9}}},
    {"gpsd-tnt-revolution.log", {{"XDR", 10}}},
    // ROT: 3 lines, one with a wrong checksum on purpose (the README), so 2.
    {"published-sentences.nmea", {{"HDG", 5}, {"HDM", 2}, {"HDT", 2}, {"THS", 1}, {"ROT", 2}, {"XDR", 1}}},
};

class RealLogs : public ::testing::Test {
protected:
    void SetUp() override {
        if (!fs::is_directory(corpus_dir()))
            GTEST_SKIP() << "the real NMEA logs are not here: " << corpus_dir()
                         << " (set BINNACLE_NMEA_REAL_DIR to the nmea-real directory to run this suite)";
    }
};

TEST_F(RealLogs, EverySentenceWithAGoodChecksumIsParsedAndNothingElse) {
    const std::vector<fs::path> files = corpus_files();
    ASSERT_FALSE(files.empty());
    std::size_t with_table = 0;
    for (const fs::path& file : files) {
        const std::string fname = file.filename().string();
        Counts own, parsed;
        ParseStats stats;
        std::size_t index = 0;
        for (const std::string& line : lines_of(file)) {
            ++index;
            if (const auto s = own_sentence(line)) {
                const std::string t = own_type(*s);
                if (!t.empty()) ++own[t];
            }
            const TimestampedLine tl = split_timestamp(line);
            const ParseResult r = parse_sentence(tl.sentence);
            stats.count(r);
            if (r.ok()) ++parsed[std::string(name(r.type()))];
            if (!line.empty() && line[0] == '#') {
                EXPECT_FALSE(r.ok()) << fname << ":" << index << ": a comment was parsed as a sentence: " << line;
            }
            if (r.ok()) {
                // Parsed only what the test's own rules frame as a sentence of that type.
                const auto s = own_sentence(line);
                EXPECT_TRUE(s && own_type(*s) == name(r.type())) << fname << ":" << index << ": " << line;
            }
        }
        EXPECT_EQ(parsed, own) << fname;
        EXPECT_EQ(stats.lines, index) << fname;
        EXPECT_EQ(stats.parsed_total() + stats.refused_total(), stats.lines) << fname;
        if (const auto hand = kCountedByHand.find(fname); hand != kCountedByHand.end()) {
            ++with_table;
            EXPECT_EQ(parsed, hand->second) << fname << ": not the totals counted by hand";
        }
        // The short forms and long lines, counted by hand: the Saab R4 sends 12 RMC and 12 GGA in its
        // short forms; the SkyTraq's 9 GGA are 94 characters with CR LF.
        const bool saab = fname == "gpsd-saab-r4.log", skytraq = fname == "gpsd-skytraq-PX1172RH_DS.log";
        if (kCountedByHand.count(fname)) {
            EXPECT_EQ(stats.lenient_count(ShortForm::rmc_no_variation_hemisphere), saab ? 12U : 0U) << fname;
            EXPECT_EQ(stats.lenient_count(ShortForm::gga_13_fields), saab ? 12U : 0U) << fname;
            EXPECT_EQ(stats.over_82, skytraq ? 9U : 0U) << fname;
        }
    }
    EXPECT_EQ(with_table, kCountedByHand.size()) << "a file counted by hand is missing from " << corpus_dir();
}

TEST_F(RealLogs, StrictLengthRefusesOnlyTheLongLines) {
    // With the standard's 82, exactly the SkyTraq's 9 long GGA are lost (its PSTI are not ours anyway).
    for (const fs::path& file : corpus_files()) {
        ParseStats normal, strict;
        for (const std::string& line : lines_of(file)) {
            const TimestampedLine tl = split_timestamp(line);
            normal.count(parse_sentence(tl.sentence));
            strict.count(parse_sentence(tl.sentence, {.max_length = ParserOptions::standard_max_length}));
        }
        EXPECT_EQ(normal.parsed_total() - strict.parsed_total(), normal.over_82) << file;
        EXPECT_EQ(strict.over_82, 0U) << file;
    }
}

TEST_F(RealLogs, EveryHdgSentBackCarriesItsHeadingAsReceived) {
    std::size_t hdgs = 0;
    for (const fs::path& file : corpus_files()) {
        for (const std::string& line : lines_of(file)) {
            const ParseResult r = parse_sentence(split_timestamp(line).sentence);
            const Hdg* hdg = r.get_if<Hdg>();
            if (!hdg || !hdg->heading_deg) continue;
            ++hdgs;
            const std::string out = format_hdg("HC", *hdg, 1.25, hdg->variation_deg);
            const std::string sent = out.substr(0, out.size() - 2);  // without CR LF
            ASSERT_TRUE(own_checksum_ok(sent)) << sent;
            // The heading field as the test splits it, received and sent: the same characters.
            EXPECT_EQ(field(sent, 1), field(line, 1)) << line << " → " << sent;
            EXPECT_EQ(field(sent, 2), "1.3");
            // The variation read, sent back (to the 0.1° written; the corpus's have one decimal or none).
            const ParseResult back = parse_sentence(sent);
            ASSERT_TRUE(back.ok()) << sent;
            EXPECT_EQ(back.get_if<Hdg>()->variation_deg, hdg->variation_deg) << line << " → " << sent;
        }
    }
    // 1457 from the Zeus², 4 of the 5 published ($SDHDG,,,,, has no heading), counted by hand.
    EXPECT_EQ(hdgs, 1457U + 4U);
}

}  // namespace real_logs_test
}  // namespace binnacle::nmea
