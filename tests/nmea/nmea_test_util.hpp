// Helpers shared by the NMEA parser tests.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <string_view>

#include <fmt/format.h>

#include "binnacle/nmea/nmea.hpp"

namespace nmea_test {

using namespace binnacle::nmea;

/// "$" + body + "*hh" with the body's genuine checksum (for sentences made up by the tests).
inline std::string sentence(std::string_view body, char start = '$') {
    return fmt::format("{}{}*{:02X}", start, body, checksum(body));
}

/// Parses `line`, expects a T, and returns it (a default T after a test failure).
template <class T>
T parse_as(std::string_view line, const ParserOptions& options = {}) {
    const ParseResult r = parse_sentence(line, options);
    if (!r.ok()) {
        ADD_FAILURE() << "refused (" << name(r.reason()) << "): " << line;
        return T{};
    }
    const T* s = r.get_if<T>();
    if (s == nullptr) {
        ADD_FAILURE() << "parsed as " << name(r.type()) << ", not the expected sentence: " << line;
        return T{};
    }
    return *s;
}

/// The reason `line` is refused (a test failure, and Reason::empty, if it is parsed).
inline Reason refusal(std::string_view line, const ParserOptions& options = {}) {
    const ParseResult r = parse_sentence(line, options);
    if (r.ok()) {
        ADD_FAILURE() << "parsed as " << name(r.type()) << ", expected a refusal: " << line;
        return Reason::empty;
    }
    return r.reason();
}

}  // namespace nmea_test

namespace binnacle::nmea {
// So that EXPECT_EQ on reasons prints their names.
inline void PrintTo(Reason r, std::ostream* os) { *os << name(r); }
}  // namespace binnacle::nmea
