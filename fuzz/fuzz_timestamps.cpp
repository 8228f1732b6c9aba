// Fuzz target: the logger time stamps (binnacle/nmea_io/nmea_source.hpp split_timestamp) and the time of
// each line (LogClock), as `binnacle nmea` reads a log (docs/fuzzing.md).
//
// The input is a log, split into lines as the parser splits a buffer (nmea::for_each_line). For every line:
//   - split_timestamp is deterministic and its sentence is a part of the line (a view into it, never past
//     its end);
//   - a time stamp is finite and comes with its format; no format, no time; the VDR header has neither
//     time nor sentence;
//   - the sentence parsed, each RMC, ZDA and GGA is told to the clock (as the monitor does), and the line's
//     time is then its own time stamp when it has one, else the receive time when given, else the GNSS
//     clock's, finite;
//   - a line that starts with '#' (a comment, even one quoting a sentence) never parses as a sentence.
#include <optional>
#include <string_view>
#include <variant>

#include "binnacle/nmea/nmea.hpp"
#include "binnacle/nmea_io/nmea_source.hpp"
#include "fuzz_target.hpp"

namespace binnacle::fuzz {

namespace timestamps_target {

using nmea::TimestampedLine;
using nmea::TimestampFormat;

bool within(std::string_view part, std::string_view whole) {
    if (part.empty()) return true;
    const char* b = whole.data();
    return part.data() >= b && part.data() + part.size() <= b + whole.size();
}

void check(const TimestampedLine& t, std::string_view line) {
    BINNACLE_FUZZ_REQUIRE(within(t.sentence, line));
    BINNACLE_FUZZ_REQUIRE(static_cast<int>(t.format) >= 0 && static_cast<int>(t.format) <= 4);
    if (t.time_s) BINNACLE_FUZZ_REQUIRE(std::isfinite(*t.time_s) && t.format != TimestampFormat::none);
    if (t.format == TimestampFormat::none) BINNACLE_FUZZ_REQUIRE(!t.time_s && !t.header);
    if (t.header) BINNACLE_FUZZ_REQUIRE(t.sentence.empty() && !t.time_s);
    if (t.format == TimestampFormat::iso8601 || t.format == TimestampFormat::unix_seconds)
        BINNACLE_FUZZ_REQUIRE(t.time_s.has_value());
}

}  // namespace timestamps_target

void fuzz_timestamps(std::string_view input) {
    using namespace timestamps_target;
    nmea::LogClock clock, received_clock;
    const nmea::ParserOptions options{.require_checksum = false, .max_length = 0};
    nmea::for_each_line(input, [&](std::string_view line) {
        const TimestampedLine t = nmea::split_timestamp(line);
        check(t, line);
        const TimestampedLine again = nmea::split_timestamp(line);
        BINNACLE_FUZZ_REQUIRE(again.sentence.data() == t.sentence.data() &&
                              again.sentence.size() == t.sentence.size());
        BINNACLE_FUZZ_REQUIRE(again.format == t.format && again.header == t.header);
        BINNACLE_FUZZ_REQUIRE(again.time_s == t.time_s);

        const nmea::ParseResult r = nmea::parse_sentence(t.sentence, options);
        // A comment is never a sentence, whatever it quotes (docs/nmea.md: the recognised time stamps).
        if (!line.empty() && line.front() == '#') BINNACLE_FUZZ_REQUIRE(!r.ok());
        if (r.ok()) {
            if (const auto* rmc = std::get_if<nmea::Rmc>(&r.sentence()))
                clock.observe(*rmc), received_clock.observe(*rmc);
            if (const auto* zda = std::get_if<nmea::Zda>(&r.sentence()))
                clock.observe(*zda), received_clock.observe(*zda);
            if (const auto* gga = std::get_if<nmea::Gga>(&r.sentence()))
                clock.observe(*gga), received_clock.observe(*gga);
        }
        const std::optional<double> time = clock.time_of(t, std::nullopt);
        if (t.time_s) BINNACLE_FUZZ_REQUIRE(time == t.time_s);
        if (time) BINNACLE_FUZZ_REQUIRE(std::isfinite(*time));
        BINNACLE_FUZZ_REQUIRE(time.has_value() == (t.time_s.has_value() || clock.running()));
        constexpr double received = 1780315200.25;
        const std::optional<double> by_receipt = received_clock.time_of(t, received);
        BINNACLE_FUZZ_REQUIRE(by_receipt == (t.time_s ? t.time_s : std::optional<double>(received)));
    });
}

}  // namespace binnacle::fuzz
