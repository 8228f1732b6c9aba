#include "binnacle/core/text.hpp"

#include <fmt/format.h>

namespace binnacle {

Utf8Char decode_utf8(std::string_view s, std::size_t i) {
    const auto b0 = static_cast<unsigned char>(s[i]);
    if (b0 < 0x80) return {b0, 1, true};
    std::size_t n = 0;
    char32_t cp = 0;
    if (b0 >= 0xC2 && b0 <= 0xDF) n = 2, cp = b0 & 0x1Fu;       // 0xC0, 0xC1: always overlong
    else if (b0 >= 0xE0 && b0 <= 0xEF) n = 3, cp = b0 & 0x0Fu;
    else if (b0 >= 0xF0 && b0 <= 0xF4) n = 4, cp = b0 & 0x07u;  // 0xF5…: beyond U+10FFFF
    else return {};
    if (i + n > s.size()) return {};
    for (std::size_t k = 1; k < n; ++k) {
        const auto b = static_cast<unsigned char>(s[i + k]);
        if ((b & 0xC0u) != 0x80u) return {};
        cp = (cp << 6) | (b & 0x3Fu);
    }
    if ((n == 3 && cp < 0x800) || (n == 4 && cp < 0x10000) || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF))
        return {};
    return {cp, n, true};
}

bool is_control_character(char32_t c) { return c < 0x20 || (c >= 0x7F && c <= 0x9F); }

bool is_bidi_control(char32_t c) {
    return c == 0x061C || c == 0x200E || c == 0x200F || (c >= 0x202A && c <= 0x202E) || (c >= 0x2066 && c <= 0x2069);
}

namespace {

/// The escape of one decoded character, or empty when it is shown as it is.
std::string escape_of(std::string_view s, std::size_t i, const Utf8Char& u) {
    if (!u.valid) return fmt::format("\\x{:02x}", static_cast<unsigned char>(s[i]));
    const char32_t c = u.code_point;
    if (c == '\t') return "\\t";
    if (c == '\n') return "\\n";
    if (c == '\r') return "\\r";
    if (c < 0x20 || c == 0x7F) return fmt::format("\\x{:02x}", static_cast<unsigned>(c));
    if (is_control_character(c) || is_bidi_control(c)) return fmt::format("\\u{:04x}", static_cast<unsigned>(c));
    return {};
}

}  // namespace

std::string quote_input(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (std::size_t i = 0; i < text.size();) {
        const Utf8Char u = decode_utf8(text, i);
        const std::string esc = escape_of(text, i, u);
        if (esc.empty()) out.append(text.substr(i, u.length));
        else out += esc;
        i += u.length;
    }
    return out;
}

std::optional<UnsafeCharacter> find_unsafe_character(std::string_view text, bool allow_newline_and_tab) {
    for (std::size_t i = 0; i < text.size();) {
        const Utf8Char u = decode_utf8(text, i);
        if (!(allow_newline_and_tab && u.valid && (u.code_point == '\n' || u.code_point == '\t'))) {
            std::string esc = escape_of(text, i, u);
            if (!esc.empty()) {
                const char* kind = !u.valid                          ? "a byte that is not UTF-8"
                                   : is_bidi_control(u.code_point) ? "a bidirectional control"
                                   : u.code_point == 0              ? "a NUL character"
                                                                    : "a control character";
                return UnsafeCharacter{i, kind, std::move(esc)};
            }
        }
        i += u.length;
    }
    return std::nullopt;
}

}  // namespace binnacle
