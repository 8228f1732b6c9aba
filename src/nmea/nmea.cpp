// The NMEA 0183 parser (binnacle/nmea/nmea.hpp): framing, checksum, address, then one parser per sentence.
//
// Everything works on the caller's bytes through pointers bounded by the view: no copy of the line, no
// allocation, no locale. The frame (printable bytes, commas, the '*') is checked eight bytes at a time
// (scan_body, its bit arithmetic documented there), the checksum with nmea.hpp's checksum (the writers' too).
// Numbers are read by hand (digits, one optional '.', an optional sign where the field may be negative; nothing else, so "1e5", "nan", "inf", "0x10", "1.2.3" and " 1" are refused) into
// an integer mantissa and a count of decimals, and converted with one correctly rounded division by an
// exact power of ten when both fit (Clinger's fast path: mantissa ≤ 2^53, ≤ 22 decimals); longer numbers
// go to std::from_chars, which is also exact. Latitude and longitude are split into degrees and minutes
// in integer arithmetic before the one division by 60.
#include "binnacle/nmea/nmea.hpp"

#include <bit>
#include <charconv>
#include <cstring>
#include <cmath>
#include <system_error>

#include "binnacle/core/calendar.hpp"

namespace binnacle::nmea {
namespace {

constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                             1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
constexpr std::uint64_t kPow10Int[] = {1ULL,
                                       10ULL,
                                       100ULL,
                                       1000ULL,
                                       10000ULL,
                                       100000ULL,
                                       1000000ULL,
                                       10000000ULL,
                                       100000000ULL,
                                       1000000000ULL,
                                       10000000000ULL,
                                       100000000000ULL,
                                       1000000000000ULL,
                                       10000000000000ULL,
                                       100000000000000ULL,
                                       1000000000000000ULL,
                                       10000000000000000ULL,
                                       100000000000000000ULL,
                                       1000000000000000000ULL};

constexpr bool is_digit(char c) noexcept { return c >= '0' && c <= '9'; }
constexpr bool is_upper(char c) noexcept { return c >= 'A' && c <= 'Z'; }
constexpr unsigned digit(char c) noexcept { return static_cast<unsigned>(c - '0'); }

constexpr int hex_value(unsigned char c) noexcept {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    return -1;
}

// ---------------------------------------------------------------------------------------------------
// The body scan, eight bytes at a time
//
// SWAR ("SIMD within a register"): a 64-bit word holds 8 bytes b0…b7 of the line, b0 in the low byte
// (little-endian load). With H = 0x80 in every byte and L = 0x7F in every byte, and no carry ever crossing
// from one byte into the next (each sum below stays ≤ 0xFE):
//   zero(w)   = ~(((w & L) + L) | w | L)           0x80 exactly in the bytes of w that are 0x00
//   match(w,c) = zero(w ^ c·0x0101…01)             0x80 exactly in the bytes equal to c
//   bad(w)    = (w | ~((w & L) + 0x60…60) | ((w & L) + 0x01…01)) & H
//                                                   0x80 exactly in the bytes outside 0x20–0x7E: bit 7
//                                                   set, or (b & 0x7F) + 0x60 < 0x80 (b < 0x20), or
//                                                   (b & 0x7F) + 0x01 ≥ 0x80 (b = 0x7F)
// A count of 0x80 marks is ((m >> 7) · 0x0101…01) >> 56. The first '*' is the lowest match; the bytes of
// that word before it are kept with a mask. The last partial word is the 8 bytes ending at the end of
// the line, shifted down past the bytes already seen (so nothing outside the line is read); lines under
// 8 bytes, and big-endian machines, take the byte loop.

constexpr std::uint64_t kOnes = 0x0101010101010101ULL;
constexpr std::uint64_t kHigh = 0x8080808080808080ULL;
constexpr std::uint64_t kLow = 0x7F7F7F7F7F7F7F7FULL;

inline std::uint64_t load8(const char* p) noexcept {
    std::uint64_t w;
    std::memcpy(&w, p, sizeof w);
    return w;
}
constexpr std::uint64_t zero_bytes(std::uint64_t w) noexcept { return ~(((w & kLow) + kLow) | w | kLow); }
constexpr std::uint64_t matching_bytes(std::uint64_t w, char c) noexcept {
    return zero_bytes(w ^ (kOnes * static_cast<unsigned char>(c)));
}
constexpr std::uint64_t non_printable_bytes(std::uint64_t w) noexcept {
    const std::uint64_t low = w & kLow;
    return (w | ~(low + kOnes * 0x60U) | (low + kOnes)) & kHigh;
}
constexpr std::size_t count_marks(std::uint64_t marks) noexcept {
    return static_cast<std::size_t>(((marks >> 7) * kOnes) >> 56);
}
/// The mask of the low `k` bytes, 0 ≤ k ≤ 8.
constexpr std::uint64_t low_bytes(unsigned k) noexcept { return k >= 8 ? ~0ULL : (1ULL << (8 * k)) - 1; }

struct BodyScan {
    std::size_t star;    // index of the first '*', or n
    std::size_t commas;  // commas in s[1, star)
    bool non_printable;  // a byte of s[1, star) outside 0x20–0x7E
};

/// Scans s[1, n) up to the first '*'.
BodyScan scan_body(const char* s, std::size_t n) noexcept {
    std::uint64_t bad = 0;
    std::size_t commas = 0, i = 1;
    // Takes the bytes of `w` selected by `keep` (whole bytes, low first); returns true at a '*'.
    const auto take = [&](std::uint64_t w, std::uint64_t keep) noexcept {
        const std::uint64_t stars = matching_bytes(w, '*') & keep & kHigh;
        std::size_t used = count_marks(keep & kHigh);
        if (stars != 0) {
            used = static_cast<std::size_t>(std::countr_zero(stars)) / 8;
            keep &= low_bytes(static_cast<unsigned>(used));
        }
        w &= keep;
        commas += count_marks(matching_bytes(w, ',') & keep & kHigh);
        bad |= non_printable_bytes(w) & keep;
        i += used;
        return stars != 0;
    };
    bool star_found = false;
    if constexpr (std::endian::native == std::endian::little) {
        // Whole words without a '*' (zero_bytes marks only bit 7 of each byte, so no mask is needed).
        for (; i + 8 <= n; i += 8) {
            const std::uint64_t w = load8(s + i);
            if (matching_bytes(w, '*') != 0) break;
            commas += count_marks(matching_bytes(w, ','));
            bad |= non_printable_bytes(w);
        }
        if (i + 8 <= n) star_found = take(load8(s + i), ~0ULL);  // the word with the '*'

        if (!star_found && i < n && n >= 8) {
            const auto rest = static_cast<unsigned>(n - i);  // 1…7 bytes, the last of the line
            star_found = take(load8(s + n - 8) >> (8 * (8 - rest)), low_bytes(rest));
        }
    }
    bool byte_bad = false;
    for (; !star_found && i < n; ++i) {
        const auto c = static_cast<unsigned char>(s[i]);
        if (c == '*') break;
        byte_bad |= c - 0x20U > 0x5EU;
        commas += c == ',';
    }
    return {i, commas, byte_bad || bad != 0};
}

// ---------------------------------------------------------------------------------------------------
// Fields

/// The data fields of a sentence (after the address, before '*'), read left to right. `count` is known
/// from the framing scan, so a parser checks it once and then takes fields without bounds bookkeeping;
/// past the end next() returns empty views, never reading outside the line.
class Fields {
public:
    Fields(const char* begin, const char* end, std::size_t count) noexcept : p_(begin), end_(end), count_(count) {}

    std::size_t count() const noexcept { return count_; }
    /// A parser that took a short form says which (ParseResult::short_form).
    void took(ShortForm form) noexcept { short_form_ = static_cast<std::uint8_t>(form); }
    std::uint8_t short_form() const noexcept { return short_form_; }

    std::string_view next() noexcept {
        const char* start = p_;
        while (p_ < end_ && *p_ != ',') ++p_;
        const std::string_view f(start, static_cast<std::size_t>(p_ - start));
        if (p_ < end_) ++p_;  // the comma
        return f;
    }

private:
    const char* p_;
    const char* end_;
    std::size_t count_;
    std::uint8_t short_form_ = 0xFF;  // ParseResult::kStandard
};

// ---------------------------------------------------------------------------------------------------
// Numbers

enum class Fixed : std::uint8_t { ok, long_number, bad };

/// Reads `digits[.digits]` (at least one digit, at most one '.') into mantissa and number of decimals.
/// long_number: valid, but more than 19 digits (the mantissa is then incomplete).
[[gnu::always_inline]] inline Fixed read_fixed(const char* p, const char* end, std::uint64_t& mantissa,
                                               unsigned& decimals) noexcept {
    if (end - p <= 19) {  // at most 19 digits: the mantissa cannot overflow, no count needed
        std::uint64_t m = 0;
        const char* q = p;
        for (; q < end && is_digit(*q); ++q) m = m * 10 + digit(*q);
        const bool integer_digits = q != p;
        unsigned ndec = 0;
        if (q < end && *q == '.') {
            const char* const first = ++q;
            for (; q < end && is_digit(*q); ++q) m = m * 10 + digit(*q);
            ndec = static_cast<unsigned>(q - first);
        }
        if (q != end || (!integer_digits && ndec == 0)) return Fixed::bad;
        mantissa = m;
        decimals = ndec;
        return Fixed::ok;
    }
    std::uint64_t m = 0;
    unsigned ndigits = 0, ndec = 0;
    bool dot = false;
    for (; p < end; ++p) {
        const char c = *p;
        if (is_digit(c)) {
            if (ndigits < 19) m = m * 10 + digit(c);
            ++ndigits;
            ndec += dot ? 1U : 0U;
        } else if (c == '.' && !dot) {
            dot = true;
        } else {
            return Fixed::bad;
        }
    }
    if (ndigits == 0) return Fixed::bad;
    mantissa = m;
    decimals = ndec;
    return ndigits <= 19 ? Fixed::ok : Fixed::long_number;
}

/// A decimal number field: empty → absent (true); `[-+]digits[.digits]` → the value (a sign only when
/// `allow_sign`); anything else → false.
bool read_number(std::string_view f, std::optional<double>& out, bool allow_sign) noexcept {
    if (f.empty()) return true;
    const char* p = f.data();
    const char* const end = p + f.size();
    bool negative = false;
    if (*p == '-' || *p == '+') {
        if (!allow_sign) return false;
        negative = *p == '-';
        ++p;
    }
    std::uint64_t m = 0;
    unsigned k = 0;
    const Fixed r = read_fixed(p, end, m, k);
    if (r == Fixed::bad) return false;
    double v;
    if (r == Fixed::ok && m <= (1ULL << 53) && k <= 22) {
        v = static_cast<double>(m) / kPow10[k];
    } else {
        // Many digits: std::from_chars rounds correctly. The text is already checked to be plain
        // digits with at most one point, so only out_of_range can fail here (e.g. 400 digits).
        const auto [ptr, ec] = std::from_chars(p, end, v, std::chars_format::fixed);
        if (ec != std::errc{} || ptr != end || !std::isfinite(v)) return false;
    }
    out = negative ? -v : v;
    return true;
}

/// An unsigned integer field of 1–`max_digits` digits, ≤ max.
template <class T>
bool read_uint(std::string_view f, std::optional<T>& out, unsigned max_digits, unsigned max) noexcept {
    if (f.empty()) return true;
    if (f.size() > max_digits) return false;
    unsigned v = 0;
    for (const char c : f) {
        if (!is_digit(c)) return false;
        v = v * 10 + digit(c);
    }
    if (v > max) return false;
    out = static_cast<T>(v);
    return true;
}

/// A heading or course: unsigned, 0…360.
bool read_direction(std::string_view f, std::optional<double>& out) noexcept {
    return read_number(f, out, false) && (!out || *out <= 360.0);
}

/// An unsigned quantity (speed, HDOP, age).
bool read_unsigned(std::string_view f, std::optional<double>& out) noexcept { return read_number(f, out, false); }

// ---------------------------------------------------------------------------------------------------
// Letters

/// A one-letter field that must be `expected` or null (the 'T' after a true heading, the 'M' of metres).
bool expect_letter(std::string_view f, char expected) noexcept {
    return f.empty() || (f.size() == 1 && f[0] == expected);
}

bool read_status(std::string_view f, std::optional<Status>& out) noexcept {
    if (f.empty()) return true;
    if (f.size() != 1 || (f[0] != 'A' && f[0] != 'V')) return false;
    out = static_cast<Status>(f[0]);
    return true;
}

bool read_mode(std::string_view f, std::optional<Mode>& out) noexcept {
    if (f.empty()) return true;
    if (f.size() != 1) return false;
    switch (f[0]) {
        case 'A': case 'D': case 'E': case 'F': case 'M': case 'N': case 'P': case 'R': case 'S': case 'V':
            out = static_cast<Mode>(f[0]);
            return true;
        default:
            return false;
    }
}

/// A magnitude with its E/W letter (deviation, variation): east positive. The magnitude is unsigned
/// (a sign and a letter would be ambiguous) and at most 180°; a non-zero magnitude needs its letter; a
/// letter without a magnitude is checked and ignored.
bool read_east_west(std::string_view value, std::string_view letter, std::optional<double>& out) noexcept {
    if (!letter.empty() && (letter.size() != 1 || (letter[0] != 'E' && letter[0] != 'W'))) return false;
    std::optional<double> v;
    if (!read_number(value, v, false)) return false;
    if (!v) return true;
    if (*v > 180.0) return false;
    if (letter.empty()) {
        if (*v != 0.0) return false;
        out = 0.0;
        return true;
    }
    out = letter[0] == 'W' ? -*v : *v;
    return true;
}

/// Latitude `ddmm.mmm` with N/S, or longitude `dddmm.mmm` with E/W, to signed decimal degrees (north,
/// east positive). Minutes < 60, |latitude| ≤ 90, |longitude| ≤ 180; a value needs its letter.
bool read_coordinate(std::string_view value, std::string_view letter, char positive, char negative,
                     double max_deg, std::optional<double>& out) noexcept {
    if (!letter.empty() && (letter.size() != 1 || (letter[0] != positive && letter[0] != negative))) return false;
    if (value.empty()) return true;
    if (letter.empty()) return false;
    std::uint64_t m = 0;
    unsigned k = 0;
    if (read_fixed(value.data(), value.data() + value.size(), m, k) != Fixed::ok || k > 16) return false;
    const std::uint64_t per_degree = 100 * kPow10Int[k];  // ≤ 10^18
    const std::uint64_t degrees = m / per_degree;
    const std::uint64_t minutes_scaled = m % per_degree;
    if (minutes_scaled >= 60 * kPow10Int[k]) return false;
    const double deg = static_cast<double>(degrees) + static_cast<double>(minutes_scaled) / kPow10[k] / 60.0;
    if (deg > max_deg) return false;
    out = letter[0] == negative ? -deg : deg;
    return true;
}

// ---------------------------------------------------------------------------------------------------
// Time and date

/// `hhmmss` or `hhmmss.s…` (UTC): hour ≤ 23, minute ≤ 59, second < 61. The fraction keeps at most 9
/// decimals (1 ns) and drops the rest (truncation, not rounding): with more, 0.999… rounds to 1.0 in a
/// double and 60.999… (a leap second) would read 61, 59.999… would read 60. 10^9 − 1 over 10^9 is below 1.
bool read_time(std::string_view f, std::optional<UtcTime>& out) noexcept {
    if (f.empty()) return true;
    if (f.size() < 6) return false;
    for (std::size_t i = 0; i < 6; ++i)
        if (!is_digit(f[i])) return false;
    const unsigned hh = digit(f[0]) * 10 + digit(f[1]);
    const unsigned mm = digit(f[2]) * 10 + digit(f[3]);
    const unsigned ss = digit(f[4]) * 10 + digit(f[5]);
    if (hh > 23 || mm > 59 || ss > 60) return false;
    double frac = 0.0;
    if (f.size() > 6) {
        if (f[6] != '.' || f.size() == 7) return false;
        std::uint64_t m = 0;
        unsigned n = 0;
        for (std::size_t i = 7; i < f.size(); ++i) {
            if (!is_digit(f[i])) return false;
            if (n < 9) m = m * 10 + digit(f[i]), ++n;  // finer than 1 ns is noise (see above)
        }
        frac = static_cast<double>(m) / kPow10[n];
    }
    out = UtcTime{static_cast<std::uint8_t>(hh), static_cast<std::uint8_t>(mm), ss + frac};
    return true;
}

bool make_date(int year, unsigned month, unsigned day, std::optional<Date>& out) noexcept {
    if (calendar::date_problem(year, month, day) != calendar::DateProblem::none) return false;
    out = Date{static_cast<std::int16_t>(year), static_cast<std::uint8_t>(month), static_cast<std::uint8_t>(day)};
    return true;
}

/// RMC's `ddmmyy`: yy 80–99 → 19yy (GPS began in 1980), 00–79 → 20yy.
bool read_date6(std::string_view f, std::optional<Date>& out) noexcept {
    if (f.empty()) return true;
    if (f.size() != 6) return false;
    for (const char c : f)
        if (!is_digit(c)) return false;
    const unsigned dd = digit(f[0]) * 10 + digit(f[1]);
    const unsigned mm = digit(f[2]) * 10 + digit(f[3]);
    const unsigned yy = digit(f[4]) * 10 + digit(f[5]);
    return make_date(static_cast<int>(yy >= 80 ? 1900 + yy : 2000 + yy), mm, dd, out);
}

// ---------------------------------------------------------------------------------------------------
// The sentences. Each parser is given the fields after the address; parse_sentence has already checked
// that there are at least as many as the sentence's oldest standard form has (more are allowed: later
// editions append fields, which are ignored). A parser returns false when a field does not read.

/// HDG — Heading, deviation and variation.
///
///     $--HDG,x.x,x.x,a,x.x,a*hh
///            1   2   3 4   5
///     1 magnetic sensor heading, degrees (the compass heading)
///     2 magnetic deviation, degrees      3 its direction, E or W
///     4 magnetic variation, degrees      5 its direction, E or W
///
/// E → positive, W → negative. A deviation or variation given without its letter is refused unless it
/// is zero; `$HCHDG,101.1,,,7.1,W*3C` is heading 101.1°, no deviation, variation −7.1°.
///
/// The heading field's characters are kept too (Hdg::heading_text, when they fit), so that the HDG sent
/// back carries the heading with the digits it came with.
bool parse_hdg(Fields& f, Hdg& s) noexcept {
    const std::string_view heading = f.next();
    if (!read_direction(heading, s.heading_deg)) return false;
    if (heading.size() <= FieldText::capacity) {
        std::memcpy(s.heading_text.chars.data(), heading.data(), heading.size());
        s.heading_text.size = static_cast<std::uint8_t>(heading.size());
    }
    const std::string_view dev = f.next(), dev_ew = f.next();
    const std::string_view var = f.next(), var_ew = f.next();
    return read_east_west(dev, dev_ew, s.deviation_deg) && read_east_west(var, var_ew, s.variation_deg);
}

/// HDM — Heading, magnetic.
///
///     $--HDM,x.x,M*hh
///            1   2
///     1 heading, degrees magnetic        2 M (magnetic), or null
bool parse_hdm(Fields& f, Hdm& s) noexcept {
    return read_direction(f.next(), s.heading_deg) && expect_letter(f.next(), 'M');
}

/// HDT — Heading, true.
///
///     $--HDT,x.x,T*hh
///            1   2
///     1 heading, degrees true            2 T (true), or null
bool parse_hdt(Fields& f, Hdt& s) noexcept {
    return read_direction(f.next(), s.heading_deg) && expect_letter(f.next(), 'T');
}

/// THS — True heading and status.
///
///     $--THS,x.x,a*hh
///            1   2
///     1 heading, degrees true
///     2 mode indicator: A autonomous, E estimated (dead reckoning), M manual input, S simulator,
///       V data not valid (the other FAA mode letters are accepted too)
bool parse_ths(Fields& f, Ths& s) noexcept {
    return read_direction(f.next(), s.heading_deg) && read_mode(f.next(), s.mode);
}

/// ROT — Rate of turn.
///
///     $--ROT,x.x,A*hh
///            1   2
///     1 rate of turn, degrees per minute, negative when the bow turns to port
///     2 status: A data valid, V data invalid
bool parse_rot(Fields& f, Rot& s) noexcept {
    return read_number(f.next(), s.rate_deg_per_min, true) && read_status(f.next(), s.status);
}

/// RMC — Recommended minimum specific GNSS data.
///
///     $--RMC,hhmmss.ss,A,llll.ll,a,yyyyy.yy,a,x.x,x.x,ddmmyy,x.x,a,m*hh
///            1         2 3       4 5        6 7   8   9      10  11 12
///     1 UTC time            2 status: A valid, V warning
///     3 latitude ddmm.mm    4 N or S        5 longitude dddmm.mm    6 E or W
///     7 speed over ground, knots            8 course over ground, degrees true
///     9 date ddmmyy         10 magnetic variation, degrees          11 E or W
///     12 mode indicator (NMEA 2.3+; A D E F M N P R S)   [13 navigational status, NMEA 4.1: ignored]
///
/// The short form rmc_no_variation_hemisphere (Saab R4): exactly 11 fields, the variation null and the
/// mode letter in the 11th field, where E/W belongs: `…,010611,,A*6A`. Only a mode letter other than E
/// (which reads as the hemisphere of a null variation, the standard form) is taken so; a variation with
/// a value, or any other letter, is still bad_field.
bool parse_rmc(Fields& f, Rmc& s) noexcept {
    if (!read_time(f.next(), s.time) || !read_status(f.next(), s.status)) return false;
    const std::string_view lat = f.next(), ns = f.next(), lon = f.next(), ew = f.next();
    if (!read_coordinate(lat, ns, 'N', 'S', 90.0, s.latitude_deg) ||
        !read_coordinate(lon, ew, 'E', 'W', 180.0, s.longitude_deg))
        return false;
    if (!read_unsigned(f.next(), s.speed_knots) || !read_direction(f.next(), s.course_true_deg) ||
        !read_date6(f.next(), s.date))
        return false;
    const std::string_view var = f.next(), var_ew = f.next();
    if (f.count() == 11 && var.empty() && var_ew.size() == 1 && var_ew[0] != 'E' && var_ew[0] != 'W') {
        if (!read_mode(var_ew, s.mode)) return false;
        f.took(ShortForm::rmc_no_variation_hemisphere);
        return true;
    }
    if (!read_east_west(var, var_ew, s.variation_deg)) return false;
    return f.count() < 12 || read_mode(f.next(), s.mode);
}

/// GGA — Global positioning system fix data.
///
///     $--GGA,hhmmss.ss,llll.ll,a,yyyyy.yy,a,x,xx,x.x,x.x,M,x.x,M,x.x,xxxx*hh
///            1         2       3 4        5 6 7  8   9   10 11 12 13  14
///     1 UTC time            2 latitude ddmm.mm    3 N or S    4 longitude dddmm.mm    5 E or W
///     6 fix quality: 0 none, 1 GPS, 2 DGPS, 3 PPS, 4 RTK, 5 float RTK, 6 estimated, 7 manual, 8 simulator
///     7 satellites in use   8 HDOP
///     9 antenna altitude above mean sea level   10 M (metres)
///     11 geoidal separation (geoid above ellipsoid)   12 M (metres)
///     13 age of differential data, seconds      14 differential reference station ID, 0000–1023
///
/// The short form gga_13_fields (Saab R4): the 14th field left out, `…,W,2,,,,,,,*6A`; the station is
/// then absent. Fewer than 13 fields is truncated (parse_sentence).
bool parse_gga(Fields& f, Gga& s) noexcept {
    if (f.count() == 13) f.took(ShortForm::gga_13_fields);
    if (!read_time(f.next(), s.time)) return false;
    const std::string_view lat = f.next(), ns = f.next(), lon = f.next(), ew = f.next();
    if (!read_coordinate(lat, ns, 'N', 'S', 90.0, s.latitude_deg) ||
        !read_coordinate(lon, ew, 'E', 'W', 180.0, s.longitude_deg))
        return false;
    return read_uint(f.next(), s.fix_quality, 1, 9) && read_uint(f.next(), s.satellites, 2, 99) &&
           read_unsigned(f.next(), s.hdop) && read_number(f.next(), s.altitude_m, true) &&
           expect_letter(f.next(), 'M') && read_number(f.next(), s.geoid_separation_m, true) &&
           expect_letter(f.next(), 'M') && read_unsigned(f.next(), s.dgps_age_s) &&
           read_uint(f.next(), s.dgps_station, 4, 1023);
}

/// VTG — Course over ground and ground speed.
///
///     $--VTG,x.x,T,x.x,M,x.x,N,x.x,K,m*hh        (NMEA 2.3 and later; the mode m from 2.3)
///            1   2 3   4 5   6 7   8 9
///     1 course over ground, degrees true      2 T      3 course over ground, degrees magnetic   4 M
///     5 speed over ground, knots              6 N      7 speed over ground, km/h                8 K
///     9 mode indicator (A D E F M N P R S)
///
///     $--VTG,x.x,x.x,x.x,x.x*hh                   (the older form: the same four numbers, no letters)
bool parse_vtg(Fields& f, Vtg& s) noexcept {
    if (f.count() < 8) {  // the older form (parse_sentence let only exactly 4 fields through)
        return read_direction(f.next(), s.course_true_deg) && read_direction(f.next(), s.course_magnetic_deg) &&
               read_unsigned(f.next(), s.speed_knots) && read_unsigned(f.next(), s.speed_kmh);
    }
    return read_direction(f.next(), s.course_true_deg) && expect_letter(f.next(), 'T') &&
           read_direction(f.next(), s.course_magnetic_deg) && expect_letter(f.next(), 'M') &&
           read_unsigned(f.next(), s.speed_knots) && expect_letter(f.next(), 'N') &&
           read_unsigned(f.next(), s.speed_kmh) && expect_letter(f.next(), 'K') &&
           (f.count() < 9 || read_mode(f.next(), s.mode));
}

/// ZDA — Time and date.
///
///     $--ZDA,hhmmss.ss,xx,xx,xxxx,xx,xx*hh
///            1         2  3  4    5  6
///     1 UTC time        2 day, 01–31      3 month, 01–12      4 year, four digits
///     5 local zone hours, −13…+13          6 local zone minutes, 00–59 (kept as sent)
///
/// Day, month and year come all three or not at all.
bool parse_zda(Fields& f, Zda& s) noexcept {
    if (!read_time(f.next(), s.time)) return false;
    const std::string_view day = f.next(), month = f.next(), year = f.next();
    if (!day.empty() || !month.empty() || !year.empty()) {
        std::optional<unsigned> d, m, y;
        if (day.empty() || month.empty() || year.size() != 4 || !read_uint(day, d, 2, 31) ||
            !read_uint(month, m, 2, 12) || !read_uint(year, y, 4, 9999) ||
            !make_date(static_cast<int>(*y), *m, *d, s.date))
            return false;
    }
    std::string_view zone = f.next();
    if (!zone.empty()) {
        const bool negative = zone[0] == '-';
        if (zone[0] == '-' || zone[0] == '+') zone.remove_prefix(1);
        std::optional<unsigned> h;
        if (zone.empty() || !read_uint(zone, h, 2, 13)) return false;
        s.zone_hours = static_cast<std::int8_t>(negative ? -static_cast<int>(*h) : static_cast<int>(*h));
    }
    return read_uint(f.next(), s.zone_minutes, 2, 59);
}

/// XDR — Transducer measurements: one or more quadruplets.
///
///     $--XDR,a,x.x,a,c--c,a,x.x,a,c--c,…*hh
///            1 2   3 4    (repeated)
///     1 transducer type (one letter: A angular displacement, C temperature, G generic, P pressure, …)
///     2 measurement (signed)
///     3 units (one letter: D degrees, C Celsius, B bars, P pascal or percent, …; null for generic)
///     4 transducer name (≤ 15 characters)
///
/// A magnetometer (Honeywell HMR3000 convention, the example in gpsd's "NMEA Revealed"):
///     $HCXDR,A,171,D,PITCH,A,-37,D,ROLL,G,367,,MAGX,G,2420,,MAGY,G,-8984,,MAGZ*41
/// — see magnetometer() and XdrMagnetometer. The last quadruplet may lack its name (`$YXXDR,C,7,C*54`,
/// a temperature, is sent so); any other incomplete quadruplet is refused as truncated (by
/// parse_sentence), more than Xdr::capacity quadruplets as bad_field.
bool parse_xdr(Fields& f, Xdr& s) noexcept {
    const std::size_t n = (f.count() + 1) / 4;
    if (n > Xdr::capacity) return false;
    for (std::size_t i = 0; i < n; ++i) {
        XdrMeasurement& m = s.measurements[i];
        const std::string_view type = f.next();
        if (type.size() > 1 || (type.size() == 1 && !is_upper(type[0]))) return false;
        m.type = type.empty() ? '\0' : type[0];
        if (!read_number(f.next(), m.value, true)) return false;
        const std::string_view unit = f.next();
        if (unit.size() > 1 || (unit.size() == 1 && !is_upper(unit[0]) && !(unit[0] >= 'a' && unit[0] <= 'z')))
            return false;
        m.unit = unit.empty() ? '\0' : unit[0];
        const std::string_view name = f.next();
        if (name.size() > TransducerName::capacity) return false;
        for (std::size_t j = 0; j < name.size(); ++j) m.name.chars[j] = name[j];
        m.name.size = static_cast<std::uint8_t>(name.size());
    }
    s.count = static_cast<std::uint8_t>(n);
    return true;
}

constexpr std::uint32_t key(char a, char b, char c) noexcept {
    return static_cast<std::uint32_t>(static_cast<unsigned char>(a)) << 16 |
           static_cast<std::uint32_t>(static_cast<unsigned char>(b)) << 8 |
           static_cast<std::uint32_t>(static_cast<unsigned char>(c));
}

bool equals_ignoring_case(std::string_view a, std::string_view upper) noexcept {
    if (a.size() != upper.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        const char c = (a[i] >= 'a' && a[i] <= 'z') ? static_cast<char>(a[i] - 'a' + 'A') : a[i];
        if (c != upper[i]) return false;
    }
    return true;
}

}  // namespace

ParseResult parse_sentence(std::string_view line, const ParserOptions& options) noexcept {
    // One object, returned from every path, so that it is built in the caller's storage (NRVO).
    ParseResult result(Reason::empty);
    const auto refuse = [&result](Reason r) noexcept { result.reason_ = r; };

    std::size_t n = line.size();
    if (n > 0 && line[n - 1] == '\n') --n;
    if (n > 0 && line[n - 1] == '\r') --n;
    if (n == 0) return result;
    if (options.max_length != 0 && n + 2 > options.max_length) {
        refuse(Reason::too_long);
        return result;
    }
    const char* const s = line.data();
    if (s[0] != '$' && s[0] != '!') {
        refuse(Reason::no_start);
        return result;
    }

    // One pass over the body: where it ends, whether every byte is printable, and the commas.
    const BodyScan body = scan_body(s, n);
    const std::size_t star = body.star, commas = body.commas;
    // After the '*': printable too. Two hex digits (the usual case) are; anything else is looked at.
    const int hi = n - star == 3 ? hex_value(static_cast<unsigned char>(s[star + 1])) : -1;
    const int lo = n - star == 3 ? hex_value(static_cast<unsigned char>(s[star + 2])) : -1;
    bool bad = body.non_printable;
    if (hi < 0 || lo < 0)
        for (std::size_t i = star; i < n; ++i) bad |= static_cast<unsigned char>(s[i]) - 0x20U > 0x5EU;
    if (bad) {
        refuse(Reason::non_printable);
        return result;
    }
    if (star == n) {
        if (options.require_checksum) {
            refuse(Reason::missing_checksum);
            return result;
        }
    } else {
        if (hi < 0 || lo < 0 || static_cast<unsigned>(hi * 16 + lo) != checksum({s + 1, star - 1})) {
            refuse(Reason::bad_checksum);
            return result;
        }
    }

    // The address: a two-character talker and a three-letter formatter; $P… is proprietary. The address
    // is s[1..5], followed by the first comma (s[6]) or by the end of the body (star == 6); five
    // letters or digits contain no comma, so that is all there is to check.
    if (star > 1 && s[1] == 'P') {
        refuse(Reason::unknown_sentence);
        return result;
    }
    const char* const a = s + 1;
    if (star < 6 || (star > 6 && s[6] != ',') || !(is_upper(a[0]) || is_digit(a[0])) ||
        !(is_upper(a[1]) || is_digit(a[1])) || !is_upper(a[2]) || !is_upper(a[3]) || !is_upper(a[4])) {
        refuse(Reason::bad_address);
        return result;
    }
    const Talker talker{{a[0], a[1]}};
    Fields fields(commas > 0 ? a + 6 : a + 5, s + star, commas);

    // Dispatch: the minimum field count of each sentence, then its parser on the sentence built in place.
    const auto run = [&]<class T>(std::size_t min_fields, bool (*parse)(Fields&, T&)) noexcept {
        if (commas < min_fields) {
            refuse(Reason::truncated);
            return;
        }
        T& sentence = result.sentence_.template emplace<T>();
        sentence.talker = talker;
        if (parse(fields, sentence)) {
            result.ok_ = true;
            result.short_form_ = fields.short_form();
            result.over_82_ = n + 2 > ParserOptions::standard_max_length;
        } else {
            refuse(Reason::bad_field);
        }
    };
    switch (key(a[2], a[3], a[4])) {
        case key('H', 'D', 'G'): run(5, &parse_hdg); break;
        case key('H', 'D', 'M'): run(2, &parse_hdm); break;
        case key('H', 'D', 'T'): run(2, &parse_hdt); break;
        case key('T', 'H', 'S'): run(2, &parse_ths); break;
        case key('R', 'O', 'T'): run(2, &parse_rot); break;
        case key('R', 'M', 'C'): run(11, &parse_rmc); break;
        case key('G', 'G', 'A'): run(13, &parse_gga); break;  // 13: the short form gga_13_fields
        case key('V', 'T', 'G'):
            if (commas == 4 || commas >= 8)
                run(4, &parse_vtg);
            else
                refuse(Reason::truncated);
            break;
        case key('Z', 'D', 'A'): run(6, &parse_zda); break;
        case key('X', 'D', 'R'):
            if (commas % 4 == 1 || commas % 4 == 2)
                refuse(Reason::truncated);
            else
                run(3, &parse_xdr);
            break;
        default: refuse(Reason::unknown_sentence); break;
    }
    return result;
}

XdrMagnetometer magnetometer(const Xdr& xdr) noexcept {
    XdrMagnetometer out;
    for (const XdrMeasurement& m : xdr.view()) {
        const std::string_view nm = m.name.view();
        if (m.type == 'G') {
            if (equals_ignoring_case(nm, "MAGX")) out.x = m.value;
            else if (equals_ignoring_case(nm, "MAGY")) out.y = m.value;
            else if (equals_ignoring_case(nm, "MAGZ")) out.z = m.value;
            else if (equals_ignoring_case(nm, "MAGT")) out.total = m.value;
        } else if (m.type == 'A' && (m.unit == 'D' || m.unit == '\0')) {
            if (equals_ignoring_case(nm, "PITCH")) out.pitch_deg = m.value;
            else if (equals_ignoring_case(nm, "ROLL")) out.roll_deg = m.value;
        }
    }
    return out;
}

std::string_view name(SentenceType type) noexcept {
    constexpr std::string_view names[] = {"HDG", "HDM", "HDT", "THS", "ROT", "RMC", "GGA", "VTG", "ZDA", "XDR"};
    const auto i = static_cast<std::size_t>(type);
    return i < sentence_type_count ? names[i] : std::string_view("?");
}

std::string_view name(Reason reason) noexcept {
    constexpr std::string_view names[] = {"empty",       "too_long",    "no_start",         "non_printable",
                                          "missing_checksum", "bad_checksum", "bad_address", "unknown_sentence",
                                          "truncated",   "bad_field"};
    const auto i = static_cast<std::size_t>(reason);
    return i < reason_count ? names[i] : std::string_view("?");
}

std::string_view describe(Reason reason) noexcept {
    constexpr std::string_view words[] = {"an empty line",
                                          "longer than the limit",
                                          "does not start with $ or !",
                                          "a byte that is not printable ASCII",
                                          "no checksum",
                                          "a wrong or malformed checksum",
                                          "not a talker and sentence formatter",
                                          "a sentence this parser does not read",
                                          "fewer fields than the sentence has",
                                          "a field that does not read"};
    const auto i = static_cast<std::size_t>(reason);
    return i < reason_count ? words[i] : std::string_view("?");
}

std::string_view name(ShortForm form) noexcept {
    constexpr std::string_view names[] = {"rmc_no_variation_hemisphere", "gga_13_fields"};
    const auto i = static_cast<std::size_t>(form);
    return i < short_form_count ? names[i] : std::string_view("?");
}

std::string_view describe(ShortForm form) noexcept {
    constexpr std::string_view words[] = {"RMC with the mode letter where the variation's E/W belongs",
                                          "GGA without the station ID"};
    const auto i = static_cast<std::size_t>(form);
    return i < short_form_count ? words[i] : std::string_view("?");
}

std::uint64_t ParseStats::lenient_total() const noexcept {
    std::uint64_t t = 0;
    for (const auto c : lenient) t += c;
    return t;
}

std::uint64_t ParseStats::parsed_total() const noexcept {
    std::uint64_t t = 0;
    for (const auto c : parsed) t += c;
    return t;
}

std::uint64_t ParseStats::refused_total() const noexcept {
    std::uint64_t t = 0;
    for (const auto c : refused) t += c;
    return t;
}

ParseStats& ParseStats::operator+=(const ParseStats& other) noexcept {
    lines += other.lines;
    for (std::size_t i = 0; i < parsed.size(); ++i) parsed[i] += other.parsed[i];
    for (std::size_t i = 0; i < refused.size(); ++i) refused[i] += other.refused[i];
    for (std::size_t i = 0; i < lenient.size(); ++i) lenient[i] += other.lenient[i];
    over_82 += other.over_82;
    return *this;
}

}  // namespace binnacle::nmea
