// binnacle/nmea_io/nmea_source.hpp -- where NMEA 0183 lines come from: a log file (plain or gzip), standard input,
// a UDP port (10110 by the marine convention) or a TCP server; and the time stamp a logger put in front of
// each line (docs/nmea.md, "Sources").
//
// A source delivers raw lines, one at a time, with the time the line was received (wall clock, seconds
// since the Unix epoch, for UDP and TCP; absent for files and standard input, which may be a log replayed
// at full speed). The time a line *carries* is read separately by
// split_timestamp: the common log prefixes are
//     2026-06-01T12:00:00.100Z $HCHDG,…        ISO 8601 (T or space, Z or ±hh:mm, optional fraction),
//                                               then a space, tab, comma or semicolon
//     1780315200.100 $HCHDG,…                  Unix seconds (≥ 9 integer digits, optional fraction)
//     \c:1780315200,s:HC*2A\$HCHDG,…           an NMEA 4.10 tag block whose c: is Unix seconds
//                                               (or milliseconds when above 10¹¹)
//     2026-06-01T12:00:00.100Z,NMEA0183,,"$HCHDG,…"   OpenCPN's VDR plugin CSV (header
//                                               "timestamp,type,id,message", the message quoted)
// and a plain line starts with '$' or '!'. These four are the only prefixes recognised: any other text
// before the '$' or '!' (a '#' comment, prose, a time of day alone, leading spaces) leaves the whole line
// as the sentence, which the parser refuses as no_start, so a comment that quotes a sentence
// ("# example from the manual: $HCHDG,101.1,,,7.1,W*3C") is never read as one.
//
// A regular file (or standard input redirected from one) is read in big blocks. Anything else — standard
// input from a pipe (`nc HOST 10110 | binnacle nmea -`), a FIFO, a terminal — is a live stream like UDP
// and TCP: each complete line is handed over as soon as it has arrived (poll, then read what is there),
// and the stream deadlines (idle timeout, duration, the stop flag) apply to it.
//
// Nothing here is fatal for a bad line: a line longer than the limit is cut off at the limit, counted and
// skipped to its end; bytes that are not lines (binary noise) reach the parser, which counts them. A
// network peer that disconnects, floods or sends 64 KB datagrams is survived: a TCP source reconnects
// when asked; a UDP datagram may hold many lines, and a line cut off at the end of a datagram is ended
// there.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "binnacle/nmea/nmea.hpp"

namespace binnacle::nmea {

/// Where the lines come from: "-" (standard input), a path (plain or gzip, told by its first bytes),
/// "udp://[ADDRESS]:PORT" (listen; ADDRESS defaults to 0.0.0.0), "tcp://HOST:PORT" (connect).
struct SourceSpec {
    enum class Kind { file, standard_input, udp, tcp };
    Kind kind = Kind::file;
    std::string path;  ///< file
    std::string host;  ///< udp: the address to bind (0.0.0.0 for every interface); tcp: the server
    std::uint16_t port = 10110;
};

/// Parses a source as a user writes it. Throws InputError naming "source" for a bad scheme, host or port
/// (e.g. "udp://:99999": the port must be 1–65535).
SourceSpec parse_source(std::string_view text);

/// The source in words, for messages: "standard input", "udp://127.0.0.1:10110", a path.
std::string to_string(const SourceSpec& source);

struct SourceOptions {
    std::size_t max_line_bytes = 1024;  ///< longer lines are counted as too_long and skipped (NMEA: 82)
    bool reconnect = true;              ///< tcp: connect again after the server closes or fails
    double reconnect_delay_s = 1.0;     ///< tcp: the wait between attempts, s
    /// Streams end after this much wall-clock time without any input (0: never), s; regular files end at
    /// their end.
    double idle_timeout_s = 0;
    /// Streams end after this long in all (0: never), s.
    double duration_s = 0;
    /// Set by a signal handler (or another thread) to stop a stream cleanly; checked at least every 0.2 s.
    const std::atomic<bool>* stop = nullptr;
    /// Streams: called when every line that has come so far has been handed over and the source is about
    /// to wait for more (once per wait, only after something came): a caller that buffers its output
    /// flushes it here, so that a live feed's answer goes out at once and a fast one is not flushed line
    /// by line. Never called for a regular file.
    std::function<void()> on_wait;
};

struct SourceStats {
    std::uint64_t lines = 0;        ///< lines delivered
    std::uint64_t bytes = 0;        ///< bytes read
    std::uint64_t too_long = 0;     ///< lines longer than max_line_bytes (skipped)
    std::uint64_t datagrams = 0;    ///< udp
    std::uint64_t connections = 0;  ///< tcp: successful connects
    std::uint64_t disconnects = 0;  ///< tcp: the server closed or the connection failed
    bool gzip = false;              ///< the file was gzip-compressed
};

/// One line as received: the text without its CR LF (a view valid during the callback only) and, for
/// UDP and TCP, the wall-clock time it was read (seconds since the Unix epoch).
struct RawLine {
    std::string_view text;
    std::optional<double> received_s;
};

/// Reads the source to its end (a file, standard input at EOF) or until stopped (streams — UDP, TCP and a
/// pipe, FIFO or terminal, also on standard input: stop flag, idle_timeout_s, duration_s; any source: the
/// callback returning false), calling `on_line` for every line.
/// Throws InputError (naming the source) when a file cannot be opened or is not readable, a gzip stream is
/// corrupt, or a UDP port cannot be bound; a TCP server that cannot be reached is an InputError only
/// when reconnect is off (otherwise retried until stopped). Returns normally at the end.
void read_source(const SourceSpec& source, const SourceOptions& options, SourceStats& stats,
                 const std::function<bool(const RawLine&)>& on_line);

/// The time stamp a logger put before the sentence.
enum class TimestampFormat { none, iso8601, unix_seconds, tag_block, opencpn_vdr };
std::string to_string(TimestampFormat format);

struct TimestampedLine {
    std::optional<double> time_s;  ///< seconds since the Unix epoch (UTC), when the line carries one
    std::string_view sentence;     ///< after the time stamp (the whole line when none was recognised)
    TimestampFormat format = TimestampFormat::none;
    bool header = false;           ///< the VDR CSV header line ("timestamp,type,id,message"): no sentence
};

/// Splits a logged line into its time stamp and the sentence. Never throws, never allocates: a line
/// without a recognised prefix (above) leaves time_s empty and the whole line as the sentence — never the
/// text from a '$' or '!' further on.
/// A quoted VDR message may hold "" for a quote; NMEA sentences do not, so the view ends at the closing
/// quote.
TimestampedLine split_timestamp(std::string_view line) noexcept;

struct Rmc;
struct Zda;
struct Gga;

/// The time of each sentence of a feed: its own time stamp (split_timestamp) when the log has them, else
/// the time it was received (streams), else the feed's own GNSS clock — the UTC of the last RMC or ZDA
/// (with their date) or GGA (with the last date seen; without any date, a day count from the first GGA,
/// rolled over at midnight), to the second the sentences give. A log without any of these has no time
/// until its first GNSS sentence: lines before it get none (and are counted by the caller).
class LogClock {
public:
    /// The time for a line: its time stamp, else the receive time, else the GNSS clock (observe() first).
    std::optional<double> time_of(const TimestampedLine& line, std::optional<double> received_s) noexcept;
    /// Tells the clock about a GNSS sentence (call it for every RMC, ZDA, GGA parsed, before time_of, so that
    /// the GNSS sentence itself is timed by its own UTC).
    void observe(const Rmc& rmc) noexcept;
    void observe(const Zda& zda) noexcept;
    void observe(const Gga& gga) noexcept;
    /// Whether any time has been seen yet (lines without time get one only after this is true).
    bool running() const noexcept { return gnss_time_.has_value(); }

private:
    void set(double day_start_s, double seconds_of_day) noexcept;
    std::optional<double> gnss_time_;
    std::optional<double> day_start_s_;  ///< 00:00 UTC of the last date seen (Unix seconds)
};

/// One logged line made a sentence with its time, as `binnacle nmea` reads every source: the logger's time
/// stamp split off (split_timestamp; a VDR header line is no sentence), the sentence parsed, the clock told of
/// every RMC, ZDA and GGA before the line is timed by it (LogClock::time_of). `result` is the parse (its
/// sentence refers to `line`'s text: use it before the line goes); `time_s` is empty for a header, a refused
/// line, and a sentence before the log's first time.
struct TimedSentence {
    ParseResult result = ParseResult(Reason::empty);
    std::optional<double> time_s;
    bool header = false;
};
TimedSentence timed_sentence(std::string_view line, std::optional<double> received_s, LogClock& clock,
                             const ParserOptions& parser = {}) noexcept;

/// Seconds since the Unix epoch of a UTC calendar date and time (proleptic Gregorian), exact for whole
/// seconds: calendar::unix_seconds (core/calendar.hpp), month 1–12, day 1–31.
double unix_seconds(int year, int month, int day, int hour, int minute, double second) noexcept;

}  // namespace binnacle::nmea
