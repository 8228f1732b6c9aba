// Conventions (docs/conventions.md): courses [0, 360) clockwise from north; corrections easterly positive.
#include "binnacle/core/angle.hpp"

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <optional>

#include <fmt/format.h>

#include "binnacle/core/error.hpp"

namespace binnacle {

double wrap_360(double deg) noexcept {
    double r = std::remainder(deg, 360.0);  // exact, in [-180, 180]
    if (r < 0) r += 360.0;
    return r >= 360.0 ? 0.0 : (r == 0.0 ? 0.0 : r);  // also turns -0 into +0
}

double wrap_180(double deg) noexcept {
    double r = std::remainder(deg, 360.0);  // [-180, 180]
    if (r <= -180.0) r += 360.0;
    return r == 0.0 ? 0.0 : r;
}

double wrap_pi(double rad) noexcept {
    double r = std::remainder(rad, 2.0 * pi);
    if (r <= -pi) r += 2.0 * pi;
    return r;
}

namespace {

std::string quoted(std::string_view text) {
    constexpr std::size_t shown = 40;
    if (text.size() > shown) return fmt::format("\"{}...\" ({} characters)", text.substr(0, shown), text.size());
    return fmt::format("\"{}\"", text);
}

void require_finite(double deg, const char* what) {
    if (!std::isfinite(deg)) throw InputError(fmt::format("{} must be a finite number of degrees", what));
}

/// A cursor over the text with the few lexical pieces of degree-minute-second notation.
struct Lexer {
    std::string_view s;
    std::size_t i = 0;

    bool done() const { return i >= s.size(); }
    void skip_space() {
        while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
    }
    bool eat(std::string_view tok) {
        if (s.substr(i, tok.size()) == tok) {
            i += tok.size();
            return true;
        }
        return false;
    }
    /// An unsigned decimal number without exponent ("3", "3.5", ".5"). nullopt when none is here.
    std::optional<double> number(bool* had_fraction) {
        if (i >= s.size() || !(std::isdigit(static_cast<unsigned char>(s[i])) || s[i] == '.')) return std::nullopt;
        double v = 0;
        auto [p, ec] = std::from_chars(s.data() + i, s.data() + s.size(), v, std::chars_format::fixed);
        if (ec != std::errc()) return std::nullopt;
        std::string_view tok = s.substr(i, static_cast<std::size_t>(p - (s.data() + i)));
        *had_fraction = tok.find('.') != std::string_view::npos;
        i = static_cast<std::size_t>(p - s.data());
        return v;
    }
};

struct Dms {
    double value = 0;     // degrees, unsigned
    int sign = 0;         // -1, +1, or 0 when no sign was written
    char hemisphere = 0;  // 'E', 'W' or 0
};

bool is_degree_mark(Lexer& lx) { return lx.eat("\xC2\xB0") || lx.eat("\xC2\xBA") || lx.eat("d") || lx.eat("D"); }
bool is_minute_mark(Lexer& lx) { return lx.eat("'") || lx.eat("\xE2\x80\xB2") || lx.eat("\xE2\x80\x99"); }
bool is_second_mark(Lexer& lx) { return lx.eat("\"") || lx.eat("\xE2\x80\xB3") || lx.eat("''"); }

/// Parses [sign] deg [°] [min ['] [sec ["]]] [E|W]; throws InputError with `what` in the message.
Dms parse_dms(std::string_view text, const char* what, const char* examples, bool allow_sign_and_letter) {
    auto fail = [&](const std::string& why) -> InputError {
        return InputError(fmt::format("{} is not {} ({}; expected e.g. {})", quoted(text), what, why, examples));
    };
    Lexer lx{text};
    lx.skip_space();
    Dms out;
    if (lx.eat("+")) out.sign = +1;
    else if (lx.eat("-") || lx.eat("\xE2\x88\x92")) out.sign = -1;
    lx.skip_space();
    bool frac = false;
    auto deg = lx.number(&frac);
    if (!deg) throw fail(lx.done() ? "no number" : "it does not start with a number");
    out.value = *deg;
    bool deg_frac = frac;
    bool marked = is_degree_mark(lx);
    lx.skip_space();
    if (auto min = lx.number(&frac)) {
        if (deg_frac) throw fail("minutes after fractional degrees");
        if (*min >= 60.0) throw fail("minutes must be less than 60");
        out.value += *min / 60.0;
        bool min_frac = frac;
        is_minute_mark(lx);
        lx.skip_space();
        if (auto sec = lx.number(&frac)) {
            if (min_frac) throw fail("seconds after fractional minutes");
            if (*sec >= 60.0) throw fail("seconds must be less than 60");
            out.value += *sec / 3600.0;
            is_second_mark(lx);
            lx.skip_space();
        }
    } else if (!marked) {
        // nothing
    }
    if (!lx.done() && allow_sign_and_letter) {
        char c = static_cast<char>(std::toupper(static_cast<unsigned char>(lx.s[lx.i])));
        if (c == 'E' || c == 'W') {
            out.hemisphere = c;
            ++lx.i;
            lx.skip_space();
        }
    }
    if (!lx.done()) {
        if (out.hemisphere && (std::isdigit(static_cast<unsigned char>(lx.s[lx.i])) || lx.s[lx.i] == '-' || lx.s[lx.i] == '+'))
            throw fail("exponent notation is not accepted: E means east");
        throw fail(fmt::format("unexpected {}", quoted(text.substr(lx.i))));
    }
    if (!std::isfinite(out.value)) throw fail("not a finite number");
    return out;
}

constexpr std::array<std::string_view, 16> point_names = {"N",  "NNE", "NE", "ENE", "E",  "ESE", "SE", "SSE",
                                                          "S",  "SSW", "SW", "WSW", "W",  "WNW", "NW", "NNW"};

std::optional<double> parse_point(std::string_view t) {
    while (!t.empty() && (t.front() == ' ' || t.front() == '\t')) t.remove_prefix(1);
    while (!t.empty() && (t.back() == ' ' || t.back() == '\t')) t.remove_suffix(1);
    if (t.empty() || t.size() > 3) return std::nullopt;
    std::string up;
    for (char c : t) up += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    for (std::size_t k = 0; k < point_names.size(); ++k)
        if (up == point_names[k]) return 22.5 * static_cast<double>(k);
    return std::nullopt;
}

}  // namespace

Course Course::from_degrees(double deg) {
    require_finite(deg, "a course");
    return Course(wrap_360(deg));
}
Course Course::from_radians(double rad) { return from_degrees(rad_to_deg(rad)); }

Course Course::parse(std::string_view text) {
    if (auto p = parse_point(text)) return Course(*p);
    Dms d = parse_dms(text, "a course", "045, 45.5, 45°30', NE", false);
    if (d.sign < 0 && d.value != 0.0)
        throw InputError(fmt::format("{} is not a course (courses run 0 to 360 clockwise from north)", quoted(text)));
    if (d.value > 360.0)
        throw InputError(
            fmt::format("{} is out of range for a course (courses run 0 to 360 clockwise from north)", quoted(text)));
    return Course(wrap_360(d.value));
}

Course Course::operator+(Correction c) const { return from_degrees(deg_ + c.degrees()); }
Course Course::operator-(Correction c) const { return from_degrees(deg_ - c.degrees()); }
Correction Course::operator-(Course from) const { return Correction::from_degrees(deg_ - from.deg_); }

Correction Correction::from_degrees(double deg) {
    require_finite(deg, "a correction");
    return Correction(wrap_180(deg));
}
Correction Correction::from_radians(double rad) { return from_degrees(rad_to_deg(rad)); }

Correction Correction::parse(std::string_view text) {
    Dms d = parse_dms(text, "a deviation or variation", "3.5, -2, 3.5E, 2W, 3°30'E", true);
    if (d.sign != 0 && d.hemisphere != 0)
        throw InputError(fmt::format(
            "{} is ambiguous: write either a sign (east positive) or E/W, not both", quoted(text)));
    if (d.value > 180.0)
        throw InputError(fmt::format("{} is out of range for a deviation or variation (at most 180°)", quoted(text)));
    double v = d.value;
    if (d.sign < 0 || d.hemisphere == 'W') v = -v;
    return from_degrees(v);
}

Correction Correction::operator+(Correction o) const { return from_degrees(deg_ + o.deg_); }
Correction Correction::operator-() const { return from_degrees(-deg_); }

namespace {
int clamp_decimals(int d) { return d < 0 ? 0 : (d > 6 ? 6 : d); }

std::string correction_text(Correction c, int decimals, const char* degree_mark) {
    decimals = clamp_decimals(decimals);
    double v = c.degrees();
    std::string mag = fmt::format("{:.{}f}", std::fabs(v), decimals);
    // A value that rounds to zero at this precision gets no letter (and never "-0.0").
    bool zero = mag.find_first_not_of("0.") == std::string::npos;
    if (zero) return mag + degree_mark;
    return mag + degree_mark + (v > 0 ? "E" : "W");
}
}  // namespace

std::string format_number(double v, int decimals, bool plus) {
    decimals = clamp_decimals(decimals);
    std::string s = fmt::format("{:.{}f}", v, decimals);
    if (s.find_first_not_of("-0.") == std::string::npos) s = fmt::format("{:.{}f}", 0.0, decimals);
    if (plus && s[0] != '-') s = "+" + s;
    return s;
}

std::string exact_decimal(double v) {
    if (!std::isfinite(v)) throw DomainError("exact_decimal: the value is not finite");
    if (v == 0.0) return "0";
    std::string s = fmt::format("{}", v);  // shortest round-trip text (fmt's Dragonbox)
    const std::size_t e = s.find_first_of("eE");
    if (e == std::string::npos) return s;
    const int exponent = std::stoi(s.substr(e + 1));
    std::string mantissa = s.substr(0, e);
    const bool negative = mantissa[0] == '-';
    if (negative) mantissa.erase(0, 1);
    // mantissa is "D" or "D.DDD": its digits, and the position of the point after the first of them.
    std::string digits;
    for (char c : mantissa)
        if (c != '.') digits.push_back(c);
    const long point = 1 + static_cast<long>(exponent);  // digits before the point
    std::string out;
    if (point <= 0) {
        out = "0." + std::string(static_cast<std::size_t>(-point), '0') + digits;
    } else if (point >= static_cast<long>(digits.size())) {
        out = digits + std::string(static_cast<std::size_t>(point) - digits.size(), '0');
    } else {
        out = digits.substr(0, static_cast<std::size_t>(point)) + "." + digits.substr(static_cast<std::size_t>(point));
    }
    return negative ? "-" + out : out;
}

std::string format_course(Course c, int decimals) {
    decimals = clamp_decimals(decimals);
    std::string s = fmt::format("{:0{}.{}f}", c.degrees(), decimals > 0 ? 4 + decimals : 3, decimals);
    if (s.rfind("360", 0) == 0) s = fmt::format("{:0{}.{}f}", 0.0, decimals > 0 ? 4 + decimals : 3, decimals);
    return s + "\xC2\xB0";
}

std::string format_correction(Correction c, int decimals) { return correction_text(c, decimals, "\xC2\xB0"); }
std::string format_correction_ascii(Correction c, int decimals) { return correction_text(c, decimals, ""); }

}  // namespace binnacle
