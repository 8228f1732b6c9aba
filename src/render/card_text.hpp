// The deviation card's text (private to src/render/): valid UTF-8 without control characters, and cut at
// code points (card_text.cpp).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace binnacle::card_detail {

/// The text as valid UTF-8 with no control characters: an invalid byte becomes U+FFFD, a control
/// character (C0, DEL, C1, tab, newline) a space, a bidirectional control its escape ("\u202e").
std::string clean_utf8(const std::string& s);

/// Byte offsets where the code points of valid UTF-8 start, and the end.
std::vector<std::size_t> code_point_starts(const std::string& s);

/// The text without its trailing spaces.
std::string trim_right(std::string s);

inline constexpr const char* ellipsis = "\xE2\x80\xA6";  // …

}  // namespace binnacle::card_detail
