// The NMEA sources and the loggers' time stamps (binnacle/nmea_io/nmea_source.hpp, docs/nmea.md "Sources").
#include "binnacle/nmea_io/nmea_source.hpp"

#include <arpa/inet.h>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <thread>
#include <unistd.h>
#include <vector>

#include <fmt/format.h>
#include <zlib.h>

#include "binnacle/core/calendar.hpp"
#include "binnacle/core/error.hpp"
#include "binnacle/nmea/nmea.hpp"

namespace binnacle::nmea {
namespace {

double wall_clock_s() { return calendar::now_unix_seconds(); }

double monotonic_s() {
    using namespace std::chrono;
    return duration<double>(steady_clock::now().time_since_epoch()).count();
}

/// Splits a byte stream into lines (LF, with an optional CR before it), keeping a partial line between
/// chunks. A line longer than the limit is counted and dropped up to its LF.
class LineSplitter {
public:
    LineSplitter(std::size_t max_line, SourceStats& stats) : max_(max_line), stats_(stats) { buf_.reserve(max_line + 1); }

    /// Feeds a chunk; false when the callback asked to stop.
    bool feed(const char* data, std::size_t n, std::optional<double> received,
              const std::function<bool(const RawLine&)>& on_line) {
        stats_.bytes += n;
        for (std::size_t i = 0; i < n; ++i) {
            const char ch = data[i];
            if (ch == '\n') {
                if (!flush(received, on_line)) return false;
                continue;
            }
            if (skipping_) continue;
            if (buf_.size() >= max_) {
                ++stats_.too_long;
                skipping_ = true;
                buf_.clear();
                continue;
            }
            buf_.push_back(ch);
        }
        return true;
    }

    /// The end of the stream (or of a datagram): a last line without LF.
    bool finish(std::optional<double> received, const std::function<bool(const RawLine&)>& on_line) {
        if (buf_.empty() && !skipping_) return true;
        return flush(received, on_line);
    }

private:
    bool flush(std::optional<double> received, const std::function<bool(const RawLine&)>& on_line) {
        if (skipping_) {
            skipping_ = false;
            buf_.clear();
            return true;
        }
        std::string_view text(buf_.data(), buf_.size());
        if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
        ++stats_.lines;
        const bool go_on = on_line(RawLine{text, received});
        buf_.clear();
        return go_on;
    }

    std::size_t max_;
    SourceStats& stats_;
    std::string buf_;
    bool skipping_ = false;
};

bool stopped(const SourceOptions& o) { return o.stop && o.stop->load(std::memory_order_relaxed); }

/// A regular file (or standard input redirected from one), plain or gzip (zlib reads a file that is not
/// gzip as it is), in big blocks: the whole file is there, nothing to wait for.
void read_blocks(int fd, const std::string& name, const SourceOptions& o, SourceStats& stats,
                 const std::function<bool(const RawLine&)>& on_line) {
    gzFile gz = ::gzdopen(fd, "rb");
    if (!gz) {
        ::close(fd);
        throw InputError("cannot read (out of memory)", name);
    }
    ::gzbuffer(gz, 1u << 17);
    LineSplitter split(o.max_line_bytes, stats);
    std::vector<char> chunk(1u << 16);
    bool go_on = true;
    for (;;) {
        if (stopped(o)) break;
        const int n = ::gzread(gz, chunk.data(), static_cast<unsigned>(chunk.size()));
        if (n < 0) {
            int code = 0;
            const char* msg = ::gzerror(gz, &code);
            const std::string why = code == Z_ERRNO ? std::string(std::strerror(errno)) : std::string(msg ? msg : "");
            ::gzclose(gz);
            throw InputError(fmt::format("cannot read: {}", why.empty() ? "a corrupt gzip stream" : why), name);
        }
        if (n == 0) break;
        if (!::gzdirect(gz)) stats.gzip = true;
        if (!split.feed(chunk.data(), static_cast<std::size_t>(n), std::nullopt, on_line)) {
            go_on = false;
            break;
        }
    }
    // gzread reports a gzip stream cut short as an error above; gzclose reports what is left.
    const int rc = ::gzclose(gz);
    if (go_on) split.finish(std::nullopt, on_line);
    if (rc != Z_OK && go_on) throw InputError("a corrupt or truncated gzip stream", name);
}

/// A gzip stream decompressed as its bytes arrive (zlib's inflate, gzip framing; members one after
/// another are read as one stream, as gzread does, and bytes after the last member that are not another
/// member are ignored, as gzread ignores them).
class GzipStream {
public:
    explicit GzipStream(const std::string& name) : name_(name) {
        if (::inflateInit2(&z_, 16 + MAX_WBITS) != Z_OK) throw InputError("cannot read (out of memory)", name);
    }
    GzipStream(const GzipStream&) = delete;
    GzipStream& operator=(const GzipStream&) = delete;
    ~GzipStream() { ::inflateEnd(&z_); }

    /// Inflates the bytes, handing each decompressed piece to `out`; false when `out` asked to stop.
    template <typename Out>
    bool feed(const char* data, std::size_t n, Out&& out) {
        z_.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data));
        z_.avail_in = static_cast<uInt>(n);
        while (z_.avail_in > 0 && !trailing_) {
            if (ended_) {
                // Another member only when it starts with the gzip magic; anything else is trailing garbage.
                if (z_.avail_in >= 2 && (z_.next_in[0] != 0x1f || z_.next_in[1] != 0x8b)) {
                    trailing_ = true;
                    break;
                }
                ::inflateReset(&z_);
                ended_ = false;
            }
            z_.next_out = reinterpret_cast<Bytef*>(buf_);
            z_.avail_out = sizeof buf_;
            const int rc = ::inflate(&z_, Z_NO_FLUSH);
            if (rc != Z_OK && rc != Z_STREAM_END && rc != Z_BUF_ERROR)
                throw InputError(fmt::format("cannot read: a corrupt gzip stream ({})", z_.msg ? z_.msg : "bad data"), name_);
            const std::size_t got = sizeof buf_ - z_.avail_out;
            if (rc == Z_STREAM_END) ended_ = true;
            if (got > 0 && !out(buf_, got)) return false;
            if (rc == Z_BUF_ERROR && got == 0) break;
        }
        return true;
    }

    /// At the end of the input: a member begun and not finished is a truncated stream.
    void finish() const {
        if (!ended_ && !trailing_) throw InputError("a corrupt or truncated gzip stream", name_);
    }

private:
    std::string name_;
    z_stream z_{};
    char buf_[1u << 16];
    bool ended_ = false, trailing_ = false;
};

/// The deadline checks shared by the streams: true when the stream should end now.
struct Deadlines {
    const SourceOptions& o;
    double start = monotonic_s();
    double last_line = start;
    bool over() const {
        const double now = monotonic_s();
        if (stopped(o)) return true;
        if (o.duration_s > 0 && now - start >= o.duration_s) return true;
        if (o.idle_timeout_s > 0 && now - last_line >= o.idle_timeout_s) return true;
        return false;
    }
};

/// Whether the descriptor has something to read now (or its end): poll() without waiting.
bool readable_now(int fd) {
    pollfd p{fd, POLLIN, 0};
    return ::poll(&p, 1, 0) > 0;
}

/// Waits up to 0.2 s for the descriptor to be readable; false on timeout.
bool wait_readable(int fd) {
    pollfd p{fd, POLLIN, 0};
    for (;;) {
        const int r = ::poll(&p, 1, 200);
        if (r < 0 && errno == EINTR) return false;
        return r > 0;
    }
}

/// Before a stream waits for more input: tells the caller (SourceOptions::on_wait) that every line that
/// came so far has been handed over, once per wait.
struct WaitNotice {
    const SourceOptions& o;
    bool pending = false;  ///< bytes came since the last notice
    void before_wait() {
        if (pending && o.on_wait) o.on_wait();
        pending = false;
    }
};

/// A pipe, FIFO, terminal or socket (standard input as `nc HOST 10110 | binnacle nmea -` gives it): read
/// what is there as soon as it is there (poll, then read), each complete line handed over at once; gzip
/// recognised by its first two bytes and decompressed as it comes. The stream deadlines apply (idle
/// timeout, duration, the stop flag); its end is the writer closing it. The lines carry no receive time:
/// a pipe may as well carry a log replayed at full speed, whose own time stamps or GNSS clock time it.
void read_live(int fd_in, const std::string& name, const SourceOptions& o, SourceStats& stats,
               const std::function<bool(const RawLine&)>& on_line) {
    struct Closer {
        int fd;
        ~Closer() { ::close(fd); }
    } closer{fd_in};
    const int fd = fd_in;
    Deadlines d{o};
    WaitNotice notice{o};
    LineSplitter split(o.max_line_bytes, stats);
    std::vector<char> chunk(1u << 16);
    std::string head;  // the first bytes, until two tell whether it is gzip
    std::optional<GzipStream> gz;
    bool decided = false;
    auto to_lines = [&](const char* p, std::size_t n) { return split.feed(p, n, std::nullopt, on_line); };
    auto deliver = [&](const char* p, std::size_t n) {
        if (!gz) return to_lines(p, n);
        return gz->feed(p, n, to_lines);
    };
    for (;;) {
        if (d.over()) break;
        if (!readable_now(fd)) {
            notice.before_wait();
            if (!wait_readable(fd)) continue;
        }
        const ssize_t n = ::read(fd, chunk.data(), chunk.size());
        if (n < 0) {
            if (errno == EINTR || errno == EAGAIN || errno == EWOULDBLOCK) continue;
            throw InputError(fmt::format("cannot read: {}", std::strerror(errno)), name);
        }
        if (n == 0) break;
        d.last_line = monotonic_s();
        notice.pending = true;
        const char* p = chunk.data();
        std::size_t len = static_cast<std::size_t>(n);
        if (!decided) {
            head.append(p, len);
            if (head.size() < 2) continue;
            decided = true;
            if (static_cast<unsigned char>(head[0]) == 0x1f && static_cast<unsigned char>(head[1]) == 0x8b) {
                gz.emplace(name);
                stats.gzip = true;
            }
            p = head.data();
            len = head.size();
        }
        // LineSplitter counts the bytes it is fed: for gzip, the decompressed ones, as gzread gives them.
        if (!deliver(p, len)) return;
        if (!head.empty()) head.clear(), head.shrink_to_fit();
    }
    if (!decided && !head.empty() && !to_lines(head.data(), head.size())) return;
    if (gz) gz->finish();
    split.finish(std::nullopt, on_line);
}

/// A file or standard input: a regular file in big blocks, anything else (a pipe, a FIFO, a terminal, a
/// socket) as a live stream, each line as it comes.
void read_file(const SourceSpec& s, const SourceOptions& o, SourceStats& stats,
               const std::function<bool(const RawLine&)>& on_line) {
    const bool is_stdin = s.kind == SourceSpec::Kind::standard_input;
    const std::string name = is_stdin ? "standard input" : s.path;
    int fd = is_stdin ? ::fcntl(0, F_DUPFD_CLOEXEC, 0) : ::open(s.path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw InputError(fmt::format("cannot open: {}", std::strerror(errno)), name);
    struct stat st{};
    const bool live = ::fstat(fd, &st) == 0 && (S_ISFIFO(st.st_mode) || S_ISSOCK(st.st_mode) || S_ISCHR(st.st_mode));
    if (live) read_live(fd, name, o, stats, on_line);
    else read_blocks(fd, name, o, stats, on_line);
}

struct Fd {
    int fd = -1;
    explicit Fd(int f) : fd(f) {}
    Fd(const Fd&) = delete;
    Fd& operator=(const Fd&) = delete;
    ~Fd() {
        if (fd >= 0) ::close(fd);
    }
};

void read_udp(const SourceSpec& s, const SourceOptions& o, SourceStats& stats,
              const std::function<bool(const RawLine&)>& on_line) {
    const std::string name = to_string(s);
    Fd sock(::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0));
    if (sock.fd < 0) throw InputError(fmt::format("cannot open a UDP socket: {}", std::strerror(errno)), name);
    const int yes = 1;
    ::setsockopt(sock.fd, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    int rcvbuf = 1 << 21;  // a flood is absorbed by the kernel while a line is being processed
    ::setsockopt(sock.fd, SOL_SOCKET, SO_RCVBUF, &rcvbuf, sizeof rcvbuf);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(s.port);
    if (::inet_pton(AF_INET, s.host.c_str(), &addr.sin_addr) != 1)
        throw InputError(fmt::format("\"{}\" is not an IPv4 address to listen on", s.host), name, 0, "source");
    if (::bind(sock.fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0)
        throw InputError(fmt::format("cannot listen on UDP port {}: {}", s.port, std::strerror(errno)), name);
    std::vector<char> datagram(65536);
    Deadlines d{o};
    WaitNotice notice{o};
    LineSplitter split(o.max_line_bytes, stats);
    while (!d.over()) {
        if (!readable_now(sock.fd)) {
            notice.before_wait();
            if (!wait_readable(sock.fd)) continue;
        }
        const ssize_t n = ::recv(sock.fd, datagram.data(), datagram.size(), MSG_DONTWAIT);
        if (n < 0) {
            if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) continue;
            throw InputError(fmt::format("cannot read UDP: {}", std::strerror(errno)), name);
        }
        ++stats.datagrams;
        d.last_line = monotonic_s();
        notice.pending = true;
        const double now = wall_clock_s();
        // Each datagram ends its last line: a sender that omits the final CR LF loses nothing.
        if (!split.feed(datagram.data(), static_cast<std::size_t>(n), now, on_line)) return;
        if (!split.finish(now, on_line)) return;
    }
}

/// Connects to host:port (IPv4 or IPv6, by name or number); -1 with errno on failure.
int connect_tcp(const SourceSpec& s, std::string& why) {
    addrinfo hints{};
    hints.ai_family = AF_UNSPEC;
    hints.ai_socktype = SOCK_STREAM;
    addrinfo* found = nullptr;
    const std::string port = std::to_string(s.port);
    const int rc = ::getaddrinfo(s.host.c_str(), port.c_str(), &hints, &found);
    if (rc != 0) {
        why = ::gai_strerror(rc);
        return -1;
    }
    int fd = -1;
    for (addrinfo* a = found; a; a = a->ai_next) {
        fd = ::socket(a->ai_family, a->ai_socktype | SOCK_CLOEXEC, a->ai_protocol);
        if (fd < 0) continue;
        if (::connect(fd, a->ai_addr, a->ai_addrlen) == 0) break;
        why = std::strerror(errno);
        ::close(fd);
        fd = -1;
    }
    ::freeaddrinfo(found);
    return fd;
}

void read_tcp(const SourceSpec& s, const SourceOptions& o, SourceStats& stats,
              const std::function<bool(const RawLine&)>& on_line) {
    const std::string name = to_string(s);
    Deadlines d{o};
    WaitNotice notice{o};
    std::vector<char> chunk(1u << 16);
    while (!d.over()) {
        std::string why;
        Fd sock(connect_tcp(s, why));
        if (sock.fd < 0) {
            if (!o.reconnect) throw InputError(fmt::format("cannot connect: {}", why), name);
            const double until = monotonic_s() + std::max(0.05, o.reconnect_delay_s);
            while (monotonic_s() < until && !d.over()) std::this_thread::sleep_for(std::chrono::milliseconds(50));
            continue;
        }
        ++stats.connections;
        LineSplitter split(o.max_line_bytes, stats);
        for (;;) {
            if (d.over()) return;
            if (!readable_now(sock.fd)) {
                notice.before_wait();
                if (!wait_readable(sock.fd)) continue;
            }
            const ssize_t n = ::recv(sock.fd, chunk.data(), chunk.size(), MSG_DONTWAIT);
            if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)) continue;
            if (n <= 0) {
                ++stats.disconnects;
                if (!split.finish(wall_clock_s(), on_line)) return;
                break;
            }
            d.last_line = monotonic_s();
            notice.pending = true;
            if (!split.feed(chunk.data(), static_cast<std::size_t>(n), wall_clock_s(), on_line)) return;
        }
        if (!o.reconnect) return;
    }
}

// --- time stamps -------------------------------------------------------------------------------------------

constexpr bool digit(char c) noexcept { return c >= '0' && c <= '9'; }

/// Reads exactly n digits at s[i…]; false when they are not all digits.
constexpr bool digits(std::string_view s, std::size_t i, int n, int& value) noexcept {
    if (i + static_cast<std::size_t>(n) > s.size()) return false;
    int v = 0;
    for (int k = 0; k < n; ++k) {
        const char c = s[i + static_cast<std::size_t>(k)];
        if (!digit(c)) return false;
        v = v * 10 + (c - '0');
    }
    value = v;
    return true;
}

/// A fraction ".ddd" at s[i…] (any number of digits, at most 9 used); returns the index after it.
std::size_t fraction(std::string_view s, std::size_t i, double& value) noexcept {
    value = 0;
    // ISO 8601 also allows a decimal comma, but after the seconds a comma is far more often the CSV
    // separator: only '.' starts a fraction here.
    if (i >= s.size() || s[i] != '.') return i;
    std::size_t j = i + 1;
    double scale = 0.1;
    int used = 0;
    while (j < s.size() && digit(s[j])) {
        if (used < 9) value += (s[j] - '0') * scale;
        scale /= 10;
        ++used;
        ++j;
    }
    return used > 0 ? j : i;
}

constexpr bool separator(char c) noexcept { return c == ' ' || c == '\t' || c == ',' || c == ';'; }

/// ISO 8601 at the start: YYYY-MM-DD[T ]hh:mm:ss[.f][Z|±hh:mm|±hhmm]. Returns the index after it, 0 when
/// there is none.
std::size_t iso8601(std::string_view s, double& t) noexcept {
    int Y = 0, M = 0, D = 0, h = 0, m = 0, sec = 0;
    if (!digits(s, 0, 4, Y) || s.size() < 19 || s[4] != '-' || !digits(s, 5, 2, M) || s[7] != '-' ||
        !digits(s, 8, 2, D) || (s[10] != 'T' && s[10] != ' ' && s[10] != 't') || !digits(s, 11, 2, h) ||
        s[13] != ':' || !digits(s, 14, 2, m) || s[16] != ':' || !digits(s, 17, 2, sec))
        return 0;
    if (M < 1 || M > 12 || D < 1 || D > 31 || h > 23 || m > 59 || sec > 60) return 0;
    double f = 0;
    std::size_t i = fraction(s, 19, f);
    double offset_s = 0;
    if (i < s.size() && (s[i] == 'Z' || s[i] == 'z')) {
        ++i;
    } else if (i < s.size() && (s[i] == '+' || s[i] == '-')) {
        const int sign = s[i] == '+' ? 1 : -1;
        int oh = 0, om = 0;
        if (!digits(s, i + 1, 2, oh)) return 0;
        std::size_t j = i + 3;
        if (j < s.size() && s[j] == ':') ++j;
        if (!digits(s, j, 2, om)) return 0;
        if (oh > 23 || om > 59) return 0;
        offset_s = sign * (oh * 3600.0 + om * 60.0);
        i = j + 2;
    }
    t = unix_seconds(Y, M, D, h, m, sec + f) - offset_s;
    return i;
}

}  // namespace

double unix_seconds(int year, int month, int day, int hour, int minute, double second) noexcept {
    return calendar::unix_seconds(year, static_cast<unsigned>(month), day, hour, minute, second);
}

std::string to_string(TimestampFormat format) {
    switch (format) {
        case TimestampFormat::none: return "none";
        case TimestampFormat::iso8601: return "ISO 8601";
        case TimestampFormat::unix_seconds: return "Unix seconds";
        case TimestampFormat::tag_block: return "NMEA tag block";
        case TimestampFormat::opencpn_vdr: return "OpenCPN VDR CSV";
    }
    return "none";
}

TimestampedLine split_timestamp(std::string_view line) noexcept {
    TimestampedLine out;
    out.sentence = line;
    if (line.empty()) return out;
    if (line[0] == '$' || line[0] == '!') return out;
    if (line == "timestamp,type,id,message") {
        out.header = true;
        out.format = TimestampFormat::opencpn_vdr;
        out.sentence = {};
        return out;
    }
    // An NMEA 4.10 tag block: \field,field*hh\ before the sentence; c: is the Unix time.
    if (line[0] == '\\') {
        const std::size_t end = line.find('\\', 1);
        if (end != std::string_view::npos) {
            const std::string_view block = line.substr(1, end - 1);
            out.sentence = line.substr(end + 1);
            std::size_t i = 0;
            while (i < block.size()) {
                std::size_t j = block.find_first_of(",*", i);
                if (j == std::string_view::npos) j = block.size();
                const std::string_view f = block.substr(i, j - i);
                if (f.size() > 2 && f[0] == 'c' && f[1] == ':') {
                    double v = 0;
                    bool ok = f.size() <= 2 + 15;
                    for (std::size_t k = 2; k < f.size() && ok; ++k) {
                        ok = digit(f[k]);
                        v = v * 10 + (f[k] - '0');
                    }
                    if (ok) {
                        out.time_s = v > 1e11 ? v / 1000.0 : v;
                        out.format = TimestampFormat::tag_block;
                    }
                }
                if (j >= block.size() || block[j] == '*') break;
                i = j + 1;
            }
            return out;
        }
    }
    double t = 0;
    std::size_t after = iso8601(line, t);
    TimestampFormat fmt_found = TimestampFormat::iso8601;
    if (after == 0) {
        // Unix seconds: at least 9 integer digits (from 1973 on), an optional fraction.
        std::size_t i = 0;
        double v = 0;
        while (i < line.size() && digit(line[i]) && i < 12) {
            v = v * 10 + (line[i] - '0');
            ++i;
        }
        if (i >= 9 && i < line.size() && (line[i] == '.' || separator(line[i]))) {
            double f = 0;
            const std::size_t j = fraction(line, i, f);
            if (j < line.size() && separator(line[j])) {
                t = v + f;
                after = j;
                fmt_found = TimestampFormat::unix_seconds;
            }
        }
    }
    if (after == 0 || after >= line.size() || !separator(line[after])) {
        // Not a time stamp we know: the whole line, which the parser refuses as no_start unless it starts
        // with '$' or '!'. A '$' further on is never looked for: in "# example: $HCHDG,…" it is a comment.
        return out;
    }
    std::string_view rest = line.substr(after + 1);
    // OpenCPN VDR CSV: TIMESTAMP,TYPE,ID,"MESSAGE"
    if (line[after] == ',' && fmt_found == TimestampFormat::iso8601) {
        const std::size_t c1 = rest.find(',');
        if (c1 != std::string_view::npos) {
            const std::size_t c2 = rest.find(',', c1 + 1);
            if (c2 != std::string_view::npos && c2 + 1 < rest.size() && rest[c2 + 1] == '"') {
                std::string_view msg = rest.substr(c2 + 2);
                const std::size_t q = msg.find('"');
                if (q != std::string_view::npos) msg = msg.substr(0, q);
                out.time_s = t;
                out.sentence = msg;
                out.format = TimestampFormat::opencpn_vdr;
                return out;
            }
        }
    }
    while (!rest.empty() && (rest[0] == ' ' || rest[0] == '\t')) rest.remove_prefix(1);
    out.time_s = t;
    out.format = fmt_found;
    out.sentence = rest;
    return out;
}

std::optional<double> LogClock::time_of(const TimestampedLine& line, std::optional<double> received_s) noexcept {
    if (line.time_s) return line.time_s;
    if (received_s) return received_s;
    return gnss_time_;
}

void LogClock::set(double day_start_s, double seconds_of_day) noexcept {
    double t = day_start_s + seconds_of_day;
    // A time of day without a new date that goes back by more than half a day is the next day.
    if (gnss_time_ && t < *gnss_time_ - 43200.0) {
        day_start_s_ = day_start_s + 86400.0;
        t += 86400.0;
    }
    gnss_time_ = t;
}

void LogClock::observe(const Rmc& rmc) noexcept {
    if (rmc.date) day_start_s_ = unix_seconds(rmc.date->year, rmc.date->month, rmc.date->day, 0, 0, 0);
    if (rmc.time && day_start_s_) set(*day_start_s_, rmc.time->seconds_of_day());
}

void LogClock::observe(const Zda& zda) noexcept {
    if (zda.date) day_start_s_ = unix_seconds(zda.date->year, zda.date->month, zda.date->day, 0, 0, 0);
    if (zda.time && day_start_s_) set(*day_start_s_, zda.time->seconds_of_day());
}

void LogClock::observe(const Gga& gga) noexcept {
    if (!gga.time) return;
    if (!day_start_s_) day_start_s_ = 0.0;  // no date yet: a clock that starts on day 0 (1970-01-01)
    set(*day_start_s_, gga.time->seconds_of_day());
}

SourceSpec parse_source(std::string_view text) {
    SourceSpec s;
    const std::string shown(text.substr(0, 80));
    auto bad = [&](const std::string& why) { return InputError(why, shown, 0, "source"); };
    if (text.empty()) throw bad("no source: give a file, - (standard input), udp://:10110 or tcp://HOST:PORT");
    if (text == "-") {
        s.kind = SourceSpec::Kind::standard_input;
        return s;
    }
    auto port_of = [&](std::string_view p) {
        if (p.empty() || p.size() > 5) throw bad("the port must be a number 1–65535");
        unsigned v = 0;
        for (char c : p) {
            if (!digit(c)) throw bad("the port must be a number 1–65535");
            v = v * 10 + static_cast<unsigned>(c - '0');
        }
        if (v < 1 || v > 65535) throw bad("the port must be a number 1–65535");
        return static_cast<std::uint16_t>(v);
    };
    for (auto [scheme, kind] : {std::pair{std::string_view("udp://"), SourceSpec::Kind::udp},
                                std::pair{std::string_view("tcp://"), SourceSpec::Kind::tcp}}) {
        if (text.substr(0, scheme.size()) != scheme) continue;
        s.kind = kind;
        std::string_view rest = text.substr(scheme.size());
        std::string_view host = rest, port;
        if (!rest.empty() && rest[0] == '[') {  // [IPv6]:port
            const std::size_t close = rest.find(']');
            if (close == std::string_view::npos) throw bad("an IPv6 address needs its closing ]");
            host = rest.substr(1, close - 1);
            rest = rest.substr(close + 1);
            if (!rest.empty() && rest[0] != ':') throw bad("expected :PORT after the address");
            port = rest.empty() ? std::string_view{} : rest.substr(1);
        } else {
            const std::size_t colon = rest.rfind(':');
            if (colon != std::string_view::npos) {
                host = rest.substr(0, colon);
                port = rest.substr(colon + 1);
            }
        }
        if (!port.empty() || kind == SourceSpec::Kind::tcp) s.port = port_of(port);
        if (kind == SourceSpec::Kind::udp) {
            s.host = host.empty() ? "0.0.0.0" : std::string(host);
        } else {
            if (host.empty()) throw bad("a TCP source needs the server's host, e.g. tcp://192.168.1.10:10110");
            s.host = std::string(host);
        }
        if (s.host.size() > 253) throw bad("the host name is too long");
        return s;
    }
    if (text.find("://") != std::string_view::npos)
        throw bad("unknown scheme: a source is a file, -, udp://[ADDRESS]:PORT or tcp://HOST:PORT");
    s.kind = SourceSpec::Kind::file;
    s.path = std::string(text);
    return s;
}

std::string to_string(const SourceSpec& s) {
    switch (s.kind) {
        case SourceSpec::Kind::standard_input: return "standard input";
        case SourceSpec::Kind::file: return s.path;
        case SourceSpec::Kind::udp: return fmt::format("udp://{}:{}", s.host, s.port);
        case SourceSpec::Kind::tcp: return fmt::format("tcp://{}:{}", s.host, s.port);
    }
    return s.path;
}

void read_source(const SourceSpec& source, const SourceOptions& options, SourceStats& stats,
                 const std::function<bool(const RawLine&)>& on_line) {
    if (options.max_line_bytes < 1 || options.max_line_bytes > (1u << 20))
        throw InputError("the longest line must be 1 byte to 1 MiB", "", 0, "max_line_bytes");
    switch (source.kind) {
        case SourceSpec::Kind::file:
        case SourceSpec::Kind::standard_input: read_file(source, options, stats, on_line); return;
        case SourceSpec::Kind::udp: read_udp(source, options, stats, on_line); return;
        case SourceSpec::Kind::tcp: read_tcp(source, options, stats, on_line); return;
    }
}

TimedSentence timed_sentence(std::string_view line, std::optional<double> received_s, LogClock& clock,
                             const ParserOptions& parser) noexcept {
    TimedSentence out;
    const TimestampedLine tl = split_timestamp(line);
    if (tl.header) {
        out.header = true;
        return out;
    }
    out.result = parse_sentence(tl.sentence, parser);
    if (!out.result.ok()) return out;
    const Sentence& s = out.result.sentence();
    if (const auto* rmc = std::get_if<Rmc>(&s)) clock.observe(*rmc);
    else if (const auto* zda = std::get_if<Zda>(&s)) clock.observe(*zda);
    else if (const auto* gga = std::get_if<Gga>(&s)) clock.observe(*gga);
    out.time_s = clock.time_of(tl, received_s);
    return out;
}

}  // namespace binnacle::nmea
