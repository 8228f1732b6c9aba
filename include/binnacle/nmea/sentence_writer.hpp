// binnacle/nmea/sentence_writer.hpp -- writing NMEA 0183 sentences: the one framing of every sentence the
// library writes (the corrected heading of heading_output.hpp, the simulated voyage's log).
//
//   $<body>*hh<CR><LF>
// hh is the checksum of the body (nmea.hpp's checksum: the XOR of every byte between '$' and '*', NMEA 0183
// §5.3.1) in two upper-case hexadecimal digits, e.g. "$HEHDT,271.1,T*2A\r\n".
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include "binnacle/nmea/nmea.hpp"

namespace binnacle::nmea {

/// The end of a sentence with checksum `sum`: '*', the checksum in two upper-case hex digits, CR, LF
/// (0x2A → "*2A\r\n"). For writers that build the body in their own buffer.
constexpr std::array<char, 5> sentence_end(std::uint8_t sum) noexcept {
    constexpr char hex[] = "0123456789ABCDEF";
    return {'*', hex[sum >> 4], hex[sum & 15], '\r', '\n'};
}

/// "HCHDG,…" → "$HCHDG,…*hh\r\n". The body must not hold '$', '*', CR or LF (not checked: callers build it
/// from numbers).
std::string with_checksum(std::string_view body);

}  // namespace binnacle::nmea
