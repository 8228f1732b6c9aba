// binnacle/core/text.hpp -- text from outside shown safely: the one escaping of input quoted in a message
// or printed from the record, and the one check of text the record stores.
//
// A file, an argument or a stored name can hold bytes that a terminal or a browser does not show as
// characters: escape sequences (ESC [31m recolours a terminal, ESC ]… retitles it), other control
// characters, bytes that are not UTF-8, and the Unicode bidirectional controls, which reorder the text
// shown around them ("abc" U+202E "def" shows as "abcfed"). quote_input() shows each of them as a
// visible escape and leaves every other character, valid UTF-8 included ("Ø", "°", "Щ"), as it is:
//   C0 controls and DEL     \t \n \r, else \xHH       "\x1b[31m" for ESC [31m
//   C1 controls U+0080–009F \u0085                    (encoded in UTF-8 as two bytes)
//   bidirectional controls  \u061c \u200e \u200f \u202a–\u202e \u2066–\u2069
//   a byte that is not UTF-8 \xHH                     a lone 0xFF is "\xff"; an overlong form or a
//                                                     surrogate is shown byte by byte
// A backslash is left as it is, so the result is printable ASCII or valid UTF-8 without any of the
// characters above, and quoting it again changes nothing: a message may be escaped at every layer it
// passes (InputError, then the CLI's last word on stderr) without growing.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace binnacle {

/// One step of a UTF-8 decoder at byte `i` of `s`: the code point and its length in bytes, or
/// valid = false (length 1) for a byte that does not start a well-formed sequence (a stray continuation
/// byte, a sequence cut short, an overlong form, a surrogate, beyond U+10FFFF, 0xF8–0xFF).
struct Utf8Char {
    char32_t code_point = 0;
    std::size_t length = 1;
    bool valid = false;
};
Utf8Char decode_utf8(std::string_view s, std::size_t i);

/// U+0000–001F, U+007F and U+0080–009F.
bool is_control_character(char32_t c);
/// The bidirectional formatting characters: U+061C, U+200E, U+200F, U+202A–202E, U+2066–2069.
bool is_bidi_control(char32_t c);

/// `text` with every control character, bidirectional control and byte that is not UTF-8 shown as a
/// visible escape (the table above); everything else unchanged.
std::string quote_input(std::string_view text);

/// The first character of `text` that quote_input() would escape (a newline and a tab are allowed when
/// `allow_newline_and_tab`): where it is, what it is in words ("a control character", "a bidirectional
/// control", "a byte that is not UTF-8") and its escape ("\x1b", "\u202e", "\xff"), for a refusal such as
///   field 'name': contains a bidirectional control (\u202e) at byte 4: …
struct UnsafeCharacter {
    std::size_t offset = 0;
    std::string kind;
    std::string escape;
};
std::optional<UnsafeCharacter> find_unsafe_character(std::string_view text, bool allow_newline_and_tab = false);

}  // namespace binnacle
