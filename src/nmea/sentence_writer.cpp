// Writing NMEA 0183 sentences (binnacle/nmea/sentence_writer.hpp).
#include "binnacle/nmea/sentence_writer.hpp"

namespace binnacle::nmea {

std::string with_checksum(std::string_view body) {
    const std::array<char, 5> end = sentence_end(checksum(body));
    std::string s;
    s.reserve(body.size() + 1 + end.size());
    s.push_back('$');
    s.append(body);
    s.append(end.data(), end.size());
    return s;
}

}  // namespace binnacle::nmea
