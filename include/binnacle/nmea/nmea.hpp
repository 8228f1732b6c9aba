// binnacle/nmea/nmea.hpp -- an NMEA 0183 parser for the sentences a compass deviation monitor listens to.
//
//   HDG HDM HDT THS ROT   heading (magnetic sensor, magnetic, true), true heading with mode, rate of turn
//   RMC GGA VTG ZDA       position, course and speed over ground, time and date
//   XDR                   transducer quadruplets, among them a magnetometer's MAGX/MAGY/MAGZ/MAGT
//
// One line in, one value out: `parse_sentence(line)` takes a std::string_view and returns a
// ParseResult that holds either a Sentence (a std::variant of the ten structs below) or the Reason the
// line was refused. It never throws, never allocates and never reads outside the view; every line,
// however hostile (binary noise, NUL bytes, a line cut short, a wrong checksum, 1e400 in a field), is
// either parsed or refused with one reason. `for_each_sentence(buffer, options, stats, callback)` splits
// a whole buffer into lines (LF or CR LF), parses each, counts every line in a ParseStats by sentence
// type or by reason, and calls back with the sentences only: a malformed line is counted and skipped,
// never fatal.
//
// Real devices do not all keep to the standard. Two of their departures are taken, each named (ShortForm)
// and counted apart in ParseStats::lenient: RMC without the variation's E/W (Saab R4) and GGA of 13 fields
// (no station ID). Lines longer than the standard's 82 characters are taken up to ParserOptions::max_length
// (164 by default) and counted in ParseStats::over_82; `max_length = standard_max_length` is the strict limit.
//
// Conventions at this edge (raw sentence values, not yet Binnacle's internal radians):
//   - a null field (nothing between the commas) is an absent std::optional, never 0.0;
//   - angles in degrees: headings and courses as sent (0 ≤ h ≤ 360, 360 kept as 360), deviation and
//     variation signed **east positive** (E → +, W → −), latitude north positive, longitude east
//     positive, both in decimal degrees;
//   - rate of turn in degrees per minute, negative when the bow turns to port;
//   - speeds in knots (speed_knots) and km/h (speed_kmh), as sent;
//   - UTC time of day as hour, minute and (fractional) second; the date comes from RMC or ZDA only.
// docs/nmea.md describes each sentence, what counts as malformed, and the options.
#pragma once

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <optional>
#include <span>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>

namespace binnacle::nmea {

// ---------------------------------------------------------------------------------------------------
// Values

/// The talker ID: the two characters after `$` ("HC" magnetic compass, "HE" north-seeking gyro, "GP",
/// "GN", "II" integrated instrumentation, ...), kept as sent.
struct Talker {
    std::array<char, 2> id{};

    constexpr std::string_view view() const noexcept { return {id.data(), id.size()}; }
    friend constexpr bool operator==(const Talker&, const Talker&) = default;
    friend constexpr bool operator==(const Talker& t, std::string_view s) noexcept { return t.view() == s; }
};

/// A/V status of RMC and ROT.
enum class Status : char { valid = 'A', invalid = 'V' };

/// The mode indicator of RMC and VTG (NMEA 2.3 and later, the "FAA mode") and of THS. 'N' is RMC/VTG's
/// "data not valid", 'V' is THS's; both mean the value must not be used.
enum class Mode : char {
    autonomous = 'A',
    differential = 'D',
    estimated = 'E',  // dead reckoning
    float_rtk = 'F',
    manual = 'M',
    not_valid = 'N',
    precise = 'P',
    rtk = 'R',
    simulator = 'S',
    invalid = 'V',
};

/// UTC time of day from an `hhmmss[.s…]` field: 0 ≤ hour ≤ 23, 0 ≤ minute ≤ 59, 0 ≤ second < 61 (a
/// leap second reads 60.x).
struct UtcTime {
    std::uint8_t hour = 0;
    std::uint8_t minute = 0;
    double second = 0.0;

    constexpr double seconds_of_day() const noexcept { return hour * 3600.0 + minute * 60.0 + second; }
    friend constexpr bool operator==(const UtcTime&, const UtcTime&) = default;
};

/// A calendar date (checked: month 1–12, day within the month).
struct Date {
    std::int16_t year = 0;
    std::uint8_t month = 0;
    std::uint8_t day = 0;

    friend constexpr bool operator==(const Date&, const Date&) = default;
};

// ---------------------------------------------------------------------------------------------------
// The sentences. Every struct starts with the talker; every optional is absent when its field was null.
// The wire format of each is in the doc comment above its parser in src/nmea/nmea.cpp and in docs/nmea.md.

/// A number field's characters exactly as sent ("123.456", "360.0", "045"), kept so that a value can be
/// sent back with the digits it came with. Empty when the field was null, or longer than `capacity`
/// (possible only with padding such as "0000000000000000000000274.07").
struct FieldText {
    static constexpr std::size_t capacity = 23;
    std::array<char, capacity> chars{};
    std::uint8_t size = 0;

    constexpr std::string_view view() const noexcept { return {chars.data(), size}; }
};

/// HDG — heading, deviation and variation. The heading is the magnetic sensor's, i.e. the **compass**
/// heading before deviation is applied: magnetic = heading + deviation, true = magnetic + variation.
struct Hdg {
    Talker talker;
    std::optional<double> heading_deg;    // magnetic sensor (compass) heading, 0…360
    std::optional<double> deviation_deg;  // east positive, |δ| ≤ 180
    std::optional<double> variation_deg;  // east positive, |d| ≤ 180
    FieldText heading_text;               // the heading field as sent (heading_output.hpp sends it back)
};

/// HDM — heading, magnetic (deviation already applied by the sender).
struct Hdm {
    Talker talker;
    std::optional<double> heading_deg;  // 0…360
};

/// HDT — heading, true.
struct Hdt {
    Talker talker;
    std::optional<double> heading_deg;  // 0…360
};

/// THS — true heading and status (replaces HDT in IEC 61162-1 ed. 4).
struct Ths {
    Talker talker;
    std::optional<double> heading_deg;  // 0…360
    std::optional<Mode> mode;           // A, E, M, S, V (D and the other FAA letters also accepted)
};

/// ROT — rate of turn.
struct Rot {
    Talker talker;
    std::optional<double> rate_deg_per_min;  // negative: bow turning to port
    std::optional<Status> status;
};

/// RMC — recommended minimum data: time, status, position, speed and course over ground, date,
/// variation, and (NMEA 2.3+) the mode indicator.
struct Rmc {
    Talker talker;
    std::optional<UtcTime> time;
    std::optional<Status> status;
    std::optional<double> latitude_deg;   // north positive
    std::optional<double> longitude_deg;  // east positive
    std::optional<double> speed_knots;    // speed over ground, ≥ 0
    std::optional<double> course_true_deg;  // course (track made good) over ground, 0…360
    std::optional<Date> date;             // ddmmyy: yy 80–99 → 19yy, 00–79 → 20yy
    std::optional<double> variation_deg;  // east positive
    std::optional<Mode> mode;
};

/// GGA — GNSS fix data.
struct Gga {
    Talker talker;
    std::optional<UtcTime> time;
    std::optional<double> latitude_deg;   // north positive
    std::optional<double> longitude_deg;  // east positive
    std::optional<std::uint8_t> fix_quality;  // 0 no fix, 1 GPS, 2 DGPS, 3 PPS, 4 RTK, 5 float RTK,
                                              // 6 estimated, 7 manual, 8 simulator (9 accepted)
    std::optional<std::uint8_t> satellites;   // in use, 0…99
    std::optional<double> hdop;
    std::optional<double> altitude_m;          // antenna above mean sea level (geoid)
    std::optional<double> geoid_separation_m;  // geoid above the WGS84 ellipsoid
    std::optional<double> dgps_age_s;
    std::optional<std::uint16_t> dgps_station;  // 0…1023
};

/// VTG — course and speed over ground (the NMEA 2.3+ form with T/M/N/K letters, and the older form
/// of four bare numbers).
struct Vtg {
    Talker talker;
    std::optional<double> course_true_deg;      // 0…360
    std::optional<double> course_magnetic_deg;  // 0…360
    std::optional<double> speed_knots;          // ≥ 0
    std::optional<double> speed_kmh;            // ≥ 0
    std::optional<Mode> mode;
};

/// ZDA — time and date, with the local zone as sent (its sign convention varies between makers, so it
/// is kept raw: hours −13…13, minutes 0…59).
struct Zda {
    Talker talker;
    std::optional<UtcTime> time;
    std::optional<Date> date;  // all three of day, month, year, or none
    std::optional<std::int8_t> zone_hours;
    std::optional<std::uint8_t> zone_minutes;
};

/// The name of an XDR transducer ("MAGX", "PITCH", "Baro#1"), at most 15 characters.
struct TransducerName {
    static constexpr std::size_t capacity = 15;
    std::array<char, capacity> chars{};
    std::uint8_t size = 0;

    constexpr std::string_view view() const noexcept { return {chars.data(), size}; }
};

/// One XDR quadruplet: transducer type, measurement, unit, name. `type` and `unit` are the single
/// letters as sent, '\0' when null.
struct XdrMeasurement {
    char type = '\0';  // e.g. 'A' angular displacement, 'C' temperature, 'G' generic, 'P' pressure
    char unit = '\0';  // e.g. 'D' degrees, 'C' Celsius, 'B' bars; null for the magnetometer (see below)
    TransducerName name;
    std::optional<double> value;
};

/// XDR — transducer measurements, up to `capacity` quadruplets (a sentence with more is refused as
/// bad_field: within the standard's 82 characters that is only possible with empty quadruplets).
struct Xdr {
    static constexpr std::size_t capacity = 16;
    Talker talker;
    std::uint8_t count = 0;
    std::array<XdrMeasurement, capacity> measurements{};

    std::span<const XdrMeasurement> view() const noexcept { return {measurements.data(), count}; }
};

/// What a magnetometer reports in XDR, in the convention of Honeywell's HMR3000 (also gpsd's example
/// `$HCXDR,A,171,D,PITCH,A,-37,D,ROLL,G,367,,MAGX,G,2420,,MAGY,G,-8984,,MAGZ*41`): generic ('G')
/// transducers named MAGX (along the sensor's fore-and-aft axis), MAGY, MAGZ (perpendicular to its
/// plane) and MAGT (total), with a **null unit field** — the values are in the device's engineering
/// units (the HMR3000's default is milligauss, set by a tunable factor) and are kept as sent. PITCH
/// and ROLL are angular ('A') transducers in degrees ('D' or null unit). Names compare case-insensitively.
struct XdrMagnetometer {
    std::optional<double> x, y, z, total;
    std::optional<double> pitch_deg, roll_deg;

    bool any() const noexcept { return x || y || z || total; }
};

/// The magnetometer axes (and pitch and roll) found among an XDR's quadruplets; absent where missing.
XdrMagnetometer magnetometer(const Xdr& xdr) noexcept;

using Sentence = std::variant<Hdg, Hdm, Hdt, Ths, Rot, Rmc, Gga, Vtg, Zda, Xdr>;

/// The sentence types, in the order of the Sentence variant (so `type_of(s) == s.index()`).
enum class SentenceType : std::uint8_t { hdg, hdm, hdt, ths, rot, rmc, gga, vtg, zda, xdr };
inline constexpr std::size_t sentence_type_count = 10;
static_assert(std::variant_size_v<Sentence> == sentence_type_count);

constexpr SentenceType type_of(const Sentence& s) noexcept { return static_cast<SentenceType>(s.index()); }
/// "HDG", "HDM", … "XDR".
std::string_view name(SentenceType type) noexcept;

// ---------------------------------------------------------------------------------------------------
// Why a line is refused. The checks run in this order and the first that fails is the reason.

enum class Reason : std::uint8_t {
    empty,             // nothing on the line (after removing CR/LF)
    too_long,          // longer than ParserOptions::max_length
    no_start,          // does not start with '$' or '!'
    non_printable,     // a byte outside printable ASCII 0x20–0x7E (NUL, TAB, CR inside, binary)
    missing_checksum,  // no '*hh' and ParserOptions::require_checksum
    bad_checksum,      // '*' not followed by exactly two hex digits at the end, or a wrong checksum
    bad_address,       // the address field is not a 2-character talker and a 3-letter formatter
    unknown_sentence,  // well formed, but not one of the ten (proprietary $P… sentences land here)
    truncated,         // fewer fields than the sentence has (or an XDR quadruplet short of more than its name)
    bad_field,         // a field that does not read: text in a number, 1e400, nan, 1.2.3, 61 minutes …
};
inline constexpr std::size_t reason_count = 10;

/// "empty", "too_long", … "bad_field" (the enumerator's name).
std::string_view name(Reason reason) noexcept;
/// The reason in a few words, for messages ("wrong checksum", "a field does not read", …).
std::string_view describe(Reason reason) noexcept;

// ---------------------------------------------------------------------------------------------------
// The short forms devices in the field send, taken although the standard does not have them. Each is one
// exact shape (docs/nmea.md, "Short forms"); a line that is near one of them but not it is still refused.
// gpsd, the reference for what is sane here, decodes both.

enum class ShortForm : std::uint8_t {
    /// RMC of 11 fields whose variation is null and whose 11th field, the variation's E/W, holds the mode
    /// letter instead (a letter other than E and W): the Saab R4's
    /// `$GPRMC,130711.00,A,5012.790800,N,00806.879600,W,0.5,3.0,010611,,A*6A`. The letter is the mode.
    rmc_no_variation_hemisphere,
    /// GGA of 13 fields, the differential station ID (the 14th) left out: the Saab R4's
    /// `$GPGGA,130711,5012.790800,N,00806.879600,W,2,,,,,,,*6A`. The station is absent.
    gga_13_fields,
};
inline constexpr std::size_t short_form_count = 2;

/// "rmc_no_variation_hemisphere", "gga_13_fields" (the enumerator's name).
std::string_view name(ShortForm form) noexcept;
/// The form in a few words, for reports.
std::string_view describe(ShortForm form) noexcept;

// ---------------------------------------------------------------------------------------------------
// Parsing

struct ParserOptions {
    /// Refuse a sentence without `*hh` (missing_checksum). On by default: NMEA 0183 makes the checksum
    /// mandatory for every sentence parsed here, bridge equipment (IEC 61162-1) always sends it, and
    /// without it one flipped bit on a serial line becomes a wrong heading that nothing can detect.
    /// Turn it off only for hand-written or re-typed logs. A checksum that is present is always checked.
    bool require_checksum = true;
    /// The longest line accepted, counted as the standard counts it: from '$' through CR LF, whether
    /// or not the line came with them (so 82 allows 80 characters before the line end). 0 = no limit.
    /// The default is twice the standard's 82 (default_max_length): receivers with extra precision
    /// exceed 82 (the SkyTraq PX1172RH's GGA is 94, its PSTI 105; gpsd allows 130 after a 119-character
    /// sentence seen in the field), while a run-on line of noise is still refused early.
    /// standard_max_length (82) is the strict limit (`binnacle nmea --strict-length`).
    std::size_t max_length = default_max_length;

    static constexpr std::size_t standard_max_length = 82;
    static constexpr std::size_t default_max_length = 2 * standard_max_length;
};

/// A parsed sentence, or why the line was refused.
class ParseResult {
public:
    ParseResult(Reason reason) noexcept : reason_(reason), ok_(false) {}  // NOLINT: implicit by design
    template <class T>
        requires std::is_constructible_v<Sentence, T&&>
    ParseResult(T&& sentence) noexcept : sentence_(std::forward<T>(sentence)) {}  // NOLINT

    bool ok() const noexcept { return ok_; }
    explicit operator bool() const noexcept { return ok_; }
    /// Why the line was refused; only meaningful when !ok().
    Reason reason() const noexcept { return reason_; }
    /// The short form the sentence came in, when it is one of them (only when ok()).
    std::optional<ShortForm> short_form() const noexcept {
        if (!ok_ || short_form_ == kStandard) return std::nullopt;
        return static_cast<ShortForm>(short_form_);
    }
    /// The sentence was longer than the standard's 82 characters (counted with CR LF; only when ok()).
    bool over_82() const noexcept { return ok_ && over_82_; }
    /// The sentence; only meaningful when ok().
    const Sentence& sentence() const noexcept { return sentence_; }
    SentenceType type() const noexcept { return type_of(sentence_); }
    /// The sentence as T, or nullptr when the line was refused or is another sentence.
    template <class T>
    const T* get_if() const noexcept {
        return ok_ ? std::get_if<T>(&sentence_) : nullptr;
    }

private:
    friend ParseResult parse_sentence(std::string_view line, const ParserOptions& options) noexcept;
    static constexpr std::uint8_t kStandard = 0xFF;
    Sentence sentence_;
    Reason reason_ = Reason::empty;
    bool ok_ = true;
    bool over_82_ = false;
    std::uint8_t short_form_ = kStandard;
};

/// Parses one line. The line may end with LF, CR LF or nothing. Never throws, never allocates.
ParseResult parse_sentence(std::string_view line, const ParserOptions& options = {}) noexcept;

/// Lines seen, sentences parsed by type, lines refused by reason. Every line counted is in exactly one
/// of `parsed` or `refused`: lines == parsed_total() + refused_total(). Of the sentences parsed, those in
/// a short form are also counted by form in `lenient`, and those longer than the standard's 82
/// characters in `over_82`.
struct ParseStats {
    std::uint64_t lines = 0;
    std::array<std::uint64_t, sentence_type_count> parsed{};
    std::array<std::uint64_t, reason_count> refused{};
    std::array<std::uint64_t, short_form_count> lenient{};
    std::uint64_t over_82 = 0;

    void count(const ParseResult& result) noexcept {
        ++lines;
        if (result.ok()) {
            ++parsed[static_cast<std::size_t>(result.type())];
            if (const auto form = result.short_form()) ++lenient[static_cast<std::size_t>(*form)];
            over_82 += result.over_82() ? 1U : 0U;
        } else {
            ++refused[static_cast<std::size_t>(result.reason())];
        }
    }
    std::uint64_t lenient_count(ShortForm f) const noexcept { return lenient[static_cast<std::size_t>(f)]; }
    std::uint64_t lenient_total() const noexcept;
    std::uint64_t parsed_count(SentenceType t) const noexcept { return parsed[static_cast<std::size_t>(t)]; }
    std::uint64_t refused_count(Reason r) const noexcept { return refused[static_cast<std::size_t>(r)]; }
    std::uint64_t parsed_total() const noexcept;
    std::uint64_t refused_total() const noexcept;
    ParseStats& operator+=(const ParseStats& other) noexcept;
};

/// Calls `f(line)` for every line of `buffer`, without its LF or CR LF; blank lines too (as empty
/// views), but not the empty remainder after a final line end. A CR inside a line (not followed by LF)
/// stays in it (and parse_sentence refuses it as non_printable); a lone CR at the very end of the buffer
/// is taken off like a line end (as parse_sentence does). No allocation; the views point into `buffer`.
template <class F>
void for_each_line(std::string_view buffer, F&& f) {
    const char* p = buffer.data();
    const char* const end = p + buffer.size();
    while (p < end) {
        const void* nl = std::memchr(p, '\n', static_cast<std::size_t>(end - p));
        const char* stop = nl ? static_cast<const char*>(nl) : end;
        const char* next = nl ? stop + 1 : end;
        if (stop > p && stop[-1] == '\r') --stop;
        f(std::string_view(p, static_cast<std::size_t>(stop - p)));
        p = next;
    }
}

/// Parses every line of `buffer`, counts each in `stats`, and calls `on_sentence(const Sentence&)` for
/// each sentence parsed. Refused lines are counted and skipped.
template <class F>
void for_each_sentence(std::string_view buffer, const ParserOptions& options, ParseStats& stats,
                       F&& on_sentence) {
    for_each_line(buffer, [&](std::string_view line) {
        const ParseResult r = parse_sentence(line, options);
        stats.count(r);
        if (r.ok()) on_sentence(r.sentence());
    });
}

/// The checksum of a sentence body: the XOR of every byte of `body` (the text between '$' or '!' and
/// '*'), NMEA 0183 §5.3.1. The one checksum: parse_sentence verifies it, sentence_writer.hpp writes it.
/// At run time a body of eight bytes or more is read eight bytes at a time, the last word being the eight
/// bytes that end the body shifted past those already read (nothing outside the body is read), and the
/// XOR of the words is folded into one byte: the XOR of bytes does not depend on their order.
constexpr std::uint8_t checksum(std::string_view body) noexcept {
    const std::size_t n = body.size();
    std::size_t i = 0;
    std::uint64_t x = 0;
    if (!std::is_constant_evaluated() && n >= 8) {
        const auto load = [p = body.data()](std::size_t at) noexcept {
            std::uint64_t w;
            std::memcpy(&w, p + at, sizeof w);
            return w;
        };
        for (; i + 8 <= n; i += 8) x ^= load(i);
        if (i < n) {
            const auto seen = static_cast<unsigned>(8 - (n - i));  // bytes of the last word already read
            const std::uint64_t w = load(n - 8);
            x ^= std::endian::native == std::endian::little ? w >> (8 * seen) : w << (8 * seen);
            i = n;
        }
        x ^= x >> 32;
        x ^= x >> 16;
        x ^= x >> 8;
    }
    auto sum = static_cast<std::uint8_t>(x);
    for (; i < n; ++i) sum = static_cast<std::uint8_t>(sum ^ static_cast<std::uint8_t>(body[i]));
    return sum;
}

}  // namespace binnacle::nmea
