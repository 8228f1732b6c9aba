// Fuzz target: the NMEA 0183 parser (binnacle/nmea/nmea.hpp); seeds fuzz/corpus/ and the real logs,
// dictionary fuzz/nmea.dict (docs/fuzzing.md).
//
// For each input (any bytes, libFuzzer hands them over in a heap block of exactly their size, so any read
// past the end is an AddressSanitizer error):
//   1. the whole input as one line, under the three option sets (defaults; no checksum required; no
//      length limit);
//   2. the input as a buffer of lines (for_each_sentence), under the same three, counting every line;
//   3. each line again with its checksum made good: the text between the start character and the first
//      '*' (or the end), with `*hh` of its genuine checksum appended, in a stack buffer — so mutations
//      reach the field parsers instead of dying at the checksum.
// and it checks what must hold of every answer (a violation throws InvariantBroken, fuzz_target.hpp):
//   - every line is counted once: lines == parsed + refused; the reason is one of Reason's;
//   - parsing is deterministic: the same line twice gives the same answer;
//   - a parsed line starts with '$' or '!', fits the length limit, and every value is finite and within
//     its range (headings 0–360, |deviation|, |variation| ≤ 180, |latitude| ≤ 90, |longitude| ≤ 180,
//     time 00:00:00 ≤ t < 24:00:00 with second < 61, a real calendar date, speeds ≥ 0, GGA's quality ≤ 9,
//     station ≤ 1023, zone |h| ≤ 13, minutes ≤ 59, XDR count ≤ capacity and names ≤ 15 characters).
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <type_traits>
#include <variant>

#include "binnacle/nmea/nmea.hpp"
#include "fuzz_target.hpp"

namespace binnacle::fuzz::nmea_target {

using namespace binnacle::nmea;


void check_direction(const std::optional<double>& v) {
    BINNACLE_FUZZ_REQUIRE(!v || (std::isfinite(*v) && *v >= 0.0 && *v <= 360.0));
}
void check_signed(const std::optional<double>& v, double limit) {
    BINNACLE_FUZZ_REQUIRE(!v || (std::isfinite(*v) && std::fabs(*v) <= limit));
}
void check_finite(const std::optional<double>& v) { BINNACLE_FUZZ_REQUIRE(!v || std::isfinite(*v)); }
void check_nonnegative(const std::optional<double>& v) {
    BINNACLE_FUZZ_REQUIRE(!v || (std::isfinite(*v) && *v >= 0.0));
}
void check_time(const std::optional<UtcTime>& t) {
    BINNACLE_FUZZ_REQUIRE(!t || (t->hour <= 23 && t->minute <= 59 && t->second >= 0.0 && t->second < 61.0));
}
void check_date(const std::optional<Date>& d) {
    if (!d) return;
    constexpr int days[] = {31, 29, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
    BINNACLE_FUZZ_REQUIRE(d->month >= 1 && d->month <= 12 && d->day >= 1 && d->day <= days[d->month - 1]);
    const bool leap = (d->year % 4 == 0 && d->year % 100 != 0) || d->year % 400 == 0;
    BINNACLE_FUZZ_REQUIRE(!(d->month == 2 && d->day == 29 && !leap));
}

void check_sentence(const Sentence& sentence) {
    std::visit(
        [](const auto& s) {
            using T = std::decay_t<decltype(s)>;
            for (const char c : s.talker.id) BINNACLE_FUZZ_REQUIRE((c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9'));
            if constexpr (std::is_same_v<T, Hdg>) {
                check_direction(s.heading_deg);
                check_signed(s.deviation_deg, 180.0);
                check_signed(s.variation_deg, 180.0);
            } else if constexpr (std::is_same_v<T, Hdm> || std::is_same_v<T, Hdt> || std::is_same_v<T, Ths>) {
                check_direction(s.heading_deg);
            } else if constexpr (std::is_same_v<T, Rot>) {
                check_finite(s.rate_deg_per_min);
            } else if constexpr (std::is_same_v<T, Rmc>) {
                check_time(s.time);
                check_signed(s.latitude_deg, 90.0);
                check_signed(s.longitude_deg, 180.0);
                check_nonnegative(s.speed_knots);
                check_direction(s.course_true_deg);
                check_date(s.date);
                check_signed(s.variation_deg, 180.0);
            } else if constexpr (std::is_same_v<T, Gga>) {
                check_time(s.time);
                check_signed(s.latitude_deg, 90.0);
                check_signed(s.longitude_deg, 180.0);
                BINNACLE_FUZZ_REQUIRE(!s.fix_quality || *s.fix_quality <= 9);
                BINNACLE_FUZZ_REQUIRE(!s.satellites || *s.satellites <= 99);
                check_nonnegative(s.hdop);
                check_finite(s.altitude_m);
                check_finite(s.geoid_separation_m);
                check_nonnegative(s.dgps_age_s);
                BINNACLE_FUZZ_REQUIRE(!s.dgps_station || *s.dgps_station <= 1023);
            } else if constexpr (std::is_same_v<T, Vtg>) {
                check_direction(s.course_true_deg);
                check_direction(s.course_magnetic_deg);
                check_nonnegative(s.speed_knots);
                check_nonnegative(s.speed_kmh);
            } else if constexpr (std::is_same_v<T, Zda>) {
                check_time(s.time);
                check_date(s.date);
                BINNACLE_FUZZ_REQUIRE(!s.zone_hours || (*s.zone_hours >= -13 && *s.zone_hours <= 13));
                BINNACLE_FUZZ_REQUIRE(!s.zone_minutes || *s.zone_minutes <= 59);
            } else if constexpr (std::is_same_v<T, Xdr>) {
                BINNACLE_FUZZ_REQUIRE(s.count <= Xdr::capacity);
                for (const XdrMeasurement& m : s.view()) {
                    check_finite(m.value);
                    BINNACLE_FUZZ_REQUIRE(m.name.size <= TransducerName::capacity);
                }
                const XdrMagnetometer mag = magnetometer(s);
                check_finite(mag.x), check_finite(mag.y), check_finite(mag.z), check_finite(mag.total);
                check_finite(mag.pitch_deg), check_finite(mag.roll_deg);
            }
        },
        sentence);
}

constexpr ParserOptions kOptions[] = {{}, {.require_checksum = false}, {.max_length = 0},
                                      {.max_length = ParserOptions::standard_max_length}};

/// Parses one line under `options` twice and checks the answer.
void check_line(std::string_view line, const ParserOptions& options) {
    const ParseResult r = parse_sentence(line, options);
    const ParseResult again = parse_sentence(line, options);
    BINNACLE_FUZZ_REQUIRE(r.ok() == again.ok());
    if (!r.ok()) {
        BINNACLE_FUZZ_REQUIRE(static_cast<std::size_t>(r.reason()) < reason_count);
        BINNACLE_FUZZ_REQUIRE(again.reason() == r.reason());
        BINNACLE_FUZZ_REQUIRE(!name(r.reason()).empty() && !describe(r.reason()).empty());
        BINNACLE_FUZZ_REQUIRE(!r.short_form() && !r.over_82());
        return;
    }
    BINNACLE_FUZZ_REQUIRE(r.short_form() == again.short_form() && r.over_82() == again.over_82());
    if (const auto form = r.short_form()) {
        BINNACLE_FUZZ_REQUIRE(static_cast<std::size_t>(*form) < short_form_count);
        BINNACLE_FUZZ_REQUIRE(r.type() == SentenceType::rmc || r.type() == SentenceType::gga);
    }
    BINNACLE_FUZZ_REQUIRE(r.type() == again.type());
    std::string_view body = line;
    if (!body.empty() && body.back() == '\n') body.remove_suffix(1);
    if (!body.empty() && body.back() == '\r') body.remove_suffix(1);
    BINNACLE_FUZZ_REQUIRE(!body.empty() && (body[0] == '$' || body[0] == '!'));
    BINNACLE_FUZZ_REQUIRE(options.max_length == 0 || body.size() + 2 <= options.max_length);
    BINNACLE_FUZZ_REQUIRE(r.over_82() == (body.size() + 2 > ParserOptions::standard_max_length));
    BINNACLE_FUZZ_REQUIRE(static_cast<std::size_t>(r.type()) < sentence_type_count);
    check_sentence(r.sentence());
}

/// The line with its checksum made good (see the top of the file), in `buffer`; empty if it does not fit
/// or has no start character.
std::string_view with_good_checksum(std::string_view line, std::array<char, 4096>& buffer) {
    if (line.empty() || (line[0] != '$' && line[0] != '!')) return {};
    const std::size_t star = line.find('*');
    const std::string_view body = line.substr(1, star == std::string_view::npos ? std::string_view::npos : star - 1);
    if (body.size() + 4 > buffer.size()) return {};
    constexpr char hex[] = "0123456789ABCDEF";
    const std::uint8_t sum = checksum(body);
    buffer[0] = line[0];
    for (std::size_t i = 0; i < body.size(); ++i) buffer[1 + i] = body[i];
    buffer[1 + body.size()] = '*';
    buffer[2 + body.size()] = hex[sum >> 4];
    buffer[3 + body.size()] = hex[sum & 0xF];
    return {buffer.data(), body.size() + 4};
}

}  // namespace binnacle::fuzz::nmea_target

namespace binnacle::fuzz {

void fuzz_nmea(std::string_view input) {
    using namespace nmea_target;
    for (const ParserOptions& options : kOptions) check_line(input, options);

    std::array<char, 4096> buffer{};
    for (const ParserOptions& options : kOptions) {
        ParseStats stats;
        std::uint64_t sentences = 0;
        for_each_sentence(input, options, stats, [&](const Sentence& s) {
            ++sentences;
            check_sentence(s);
        });
        BINNACLE_FUZZ_REQUIRE(stats.lines == stats.parsed_total() + stats.refused_total());
        BINNACLE_FUZZ_REQUIRE(stats.parsed_total() == sentences);
        std::uint64_t lines = 0;
        for_each_line(input, [&](std::string_view line) {
            ++lines;
            check_line(line, options);
            const std::string_view fixed = with_good_checksum(line, buffer);
            if (!fixed.empty()) check_line(fixed, options);
        });
        BINNACLE_FUZZ_REQUIRE(lines == stats.lines);
    }
}

}  // namespace binnacle::fuzz
