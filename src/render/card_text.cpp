// The deviation card's text: UTF-8 cleaned and cut at code points (card_text.hpp).
#include "card_text.hpp"

#include <cstdint>

#include "binnacle/core/text.hpp"

namespace binnacle::card_detail {

/// The text as valid UTF-8 with no control characters: an invalid byte becomes U+FFFD, a control
/// character (C0, DEL, C1, tab, newline) a space, and a bidirectional control its visible escape
/// ("\u202e", as quote_input shows it), so that the card never shows a name in another order than stored.
std::string clean_utf8(const std::string& s) {
    std::string out;
    out.reserve(s.size());
    for (std::size_t i = 0; i < s.size();) {
        const Utf8Char u = decode_utf8(s, i);
        if (!u.valid) out += "\xEF\xBF\xBD";
        else if (is_control_character(u.code_point)) out += ' ';
        else if (is_bidi_control(u.code_point)) out += quote_input(std::string_view(s).substr(i, u.length));
        else out.append(s, i, u.length);
        i += u.length;
    }
    return out;
}

/// Byte offsets where the code points of valid UTF-8 start, and the end.
std::vector<std::size_t> code_point_starts(const std::string& s) {
    std::vector<std::size_t> v;
    for (std::size_t i = 0; i < s.size(); ++i)
        if ((static_cast<unsigned char>(s[i]) & 0xC0u) != 0x80u) v.push_back(i);
    v.push_back(s.size());
    return v;
}

std::string trim_right(std::string s) {
    while (!s.empty() && s.back() == ' ') s.pop_back();
    return s;
}

}  // namespace binnacle::card_detail
