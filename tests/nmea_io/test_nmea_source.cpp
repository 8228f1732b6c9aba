// The NMEA sources (binnacle/nmea_io/nmea_source.hpp): source names, the loggers' time stamps (checked against
// calendar.timegm values computed independently), files plain and gzip (written by zlib, the referee),
// long lines, a truncated gzip, live streams (a FIFO, read like standard input from a pipe) with a slow
// writer, an idle one and gzip arriving in pieces, and UDP and TCP on 127.0.0.1 with peers that flood, send 64 KB
// datagrams and disconnect.
#include <arpa/inet.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <netinet/in.h>
#include <random>
#include <string>
#include <sys/socket.h>
#include <thread>
#include <unistd.h>
#include <vector>

#include <gtest/gtest.h>
#include <zlib.h>

#include "binnacle/core/error.hpp"
#include "binnacle/nmea/nmea.hpp"
#include "binnacle/nmea_io/nmea_source.hpp"

namespace binnacle::nmea {
namespace {

namespace fs = std::filesystem;

TEST(NmeaSourceSpec, ParsesWhatUsersWrite) {
    EXPECT_EQ(parse_source("-").kind, SourceSpec::Kind::standard_input);
    const SourceSpec f = parse_source("logs/day1.nmea.gz");
    EXPECT_EQ(f.kind, SourceSpec::Kind::file);
    EXPECT_EQ(f.path, "logs/day1.nmea.gz");
    const SourceSpec u = parse_source("udp://:10110");
    EXPECT_EQ(u.kind, SourceSpec::Kind::udp);
    EXPECT_EQ(u.host, "0.0.0.0");
    EXPECT_EQ(u.port, 10110);
    EXPECT_EQ(parse_source("udp://").port, 10110) << "the marine default";
    EXPECT_EQ(parse_source("udp://127.0.0.1:2000").host, "127.0.0.1");
    const SourceSpec t = parse_source("tcp://192.168.1.10:10110");
    EXPECT_EQ(t.kind, SourceSpec::Kind::tcp);
    EXPECT_EQ(t.host, "192.168.1.10");
    EXPECT_EQ(parse_source("tcp://[::1]:39150").host, "::1");
    EXPECT_EQ(to_string(t), "tcp://192.168.1.10:10110");
    for (const char* bad : {"", "udp://:0", "udp://:65536", "udp://:12a", "tcp://:10110", "tcp://host", "http://x:1",
                            "tcp://[::1", "udp://:999999999999"})
        EXPECT_THROW(parse_source(bad), InputError) << bad;
}

TEST(NmeaTimestamp, EveryFormatGivesTheSameInstant) {
    // calendar.timegm((2026, 6, 1, 12, 0, 0)) = 1780315200.
    const double t0 = 1780315200.0;
    struct Case {
        const char* line;
        double t;
        TimestampFormat f;
    };
    for (const Case& c : std::vector<Case>{
             {"2026-06-01T12:00:00.100Z $HCHDG,98.3,0.0,E,12.6,W*57", t0 + 0.1, TimestampFormat::iso8601},
             {"2026-06-01 12:00:00Z\t$HCHDG,98.3,0.0,E,12.6,W*57", t0, TimestampFormat::iso8601},
             {"2026-06-01T14:00:00+02:00 $HCHDG,98.3,0.0,E,12.6,W*57", t0, TimestampFormat::iso8601},
             {"2026-06-01T07:30:00-0430,$HCHDG,98.3,0.0,E,12.6,W*57", t0, TimestampFormat::iso8601},
             {"1780315200.250 $HCHDG,98.3,0.0,E,12.6,W*57", t0 + 0.25, TimestampFormat::unix_seconds},
             {"1780315200;$HCHDG,98.3,0.0,E,12.6,W*57", t0, TimestampFormat::unix_seconds},
             {"\\c:1780315200,s:HC01*00\\$HCHDG,98.3,0.0,E,12.6,W*57", t0, TimestampFormat::tag_block},
             {"\\s:HC01,c:1780315200500*00\\$HCHDG,98.3,0.0,E,12.6,W*57", t0 + 0.5, TimestampFormat::tag_block},
             {"2026-06-01T12:00:00.000Z,NMEA0183,,\"$HCHDG,98.3,0.0,E,12.6,W*57\"", t0, TimestampFormat::opencpn_vdr},
         }) {
        const TimestampedLine l = split_timestamp(c.line);
        ASSERT_TRUE(l.time_s.has_value()) << c.line;
        EXPECT_NEAR(*l.time_s, c.t, 1e-6) << c.line;
        EXPECT_EQ(l.format, c.f) << c.line;
        EXPECT_EQ(l.sentence, "$HCHDG,98.3,0.0,E,12.6,W*57") << c.line;
        EXPECT_TRUE(parse_sentence(l.sentence).ok()) << c.line;
    }
    // calendar.timegm((2000, 2, 29, 23, 59, 59)) = 951868799: a leap day.
    EXPECT_DOUBLE_EQ(*split_timestamp("2000-02-29T23:59:59Z $X").time_s, 951868799.0);
    EXPECT_DOUBLE_EQ(unix_seconds(1970, 1, 1, 0, 0, 0), 0.0);
    EXPECT_DOUBLE_EQ(unix_seconds(1969, 12, 31, 23, 59, 59), -1.0);
}

TEST(NmeaTimestamp, PlainAndUnknownPrefixes) {
    const TimestampedLine plain = split_timestamp("$HEHDT,271.1,T*2A");
    EXPECT_FALSE(plain.time_s);
    EXPECT_EQ(plain.sentence, "$HEHDT,271.1,T*2A");
    EXPECT_TRUE(split_timestamp("timestamp,type,id,message").header);
    // Not a recognised time stamp: no time, and the whole line is the "sentence", which the parser refuses
    // as no_start — text before a '$' that is not one of the four prefixes never yields a sentence.
    for (const char* s : {"12:00:00 $HEHDT,271.1,T*2A", "2026-13-01T12:00:00Z $HEHDT,271.1,T*2A",
                          "12345 $HEHDT,271.1,T*2A", "2026-06-01T25:00:00Z $HEHDT,271.1,T*2A",
                          " $HEHDT,271.1,T*2A", "# example from the manual: $HCHDG,101.1,,,7.1,W*3C",
                          "# Note: Use of $AP prefix", "see !AIVDM,1,1,,A,13aEOK?P00PD2wVMdLDRhgvL289?,0*26",
                          "\\c:1780315200 no closing backslash $HEHDT,271.1,T*2A"}) {
        const TimestampedLine l = split_timestamp(s);
        EXPECT_FALSE(l.time_s) << s;
        EXPECT_EQ(l.format, TimestampFormat::none) << s;
        EXPECT_EQ(l.sentence, s) << s;
        EXPECT_EQ(parse_sentence(l.sentence).reason(), Reason::no_start) << s;
    }
    // Hostile: never crashes, never reads outside.
    std::mt19937_64 rng(5);
    std::uniform_int_distribution<int> byte(0, 255), len(0, 60);
    const std::string alphabet = "0123456789-:TZ+.,; \\c$!\"s*";
    for (int i = 0; i < 50000; ++i) {
        std::string s;
        const int n = len(rng);
        for (int k = 0; k < n; ++k)
            s.push_back(i % 2 ? static_cast<char>(byte(rng)) : alphabet[static_cast<std::size_t>(byte(rng)) % alphabet.size()]);
        const TimestampedLine l = split_timestamp(s);
        if (!l.sentence.empty()) {
            EXPECT_GE(l.sentence.data(), s.data());
            EXPECT_LE(l.sentence.data() + l.sentence.size(), s.data() + s.size());
        }
        if (l.time_s) {
            EXPECT_TRUE(std::isfinite(*l.time_s));
        }
    }
}

class NmeaFiles : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("binnacle-nmea-io-" + std::to_string(::getpid()) + "-" +
                                            ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path dir_;
};

std::string sample_log(int lines) {
    std::string s;
    for (int i = 0; i < lines; ++i) s.append(i % 2 ? "$HEHDT,271.1,T*2A\r\n" : "$HCHDG,98.3,0.0,E,12.6,W*57\n");
    return s;
}

std::vector<std::string> read_all(const std::string& source, SourceStats& stats, SourceOptions o = {}) {
    std::vector<std::string> lines;
    read_source(parse_source(source), o, stats, [&](const RawLine& l) {
        lines.emplace_back(l.text);
        return true;
    });
    return lines;
}

TEST_F(NmeaFiles, PlainAndGzipGiveTheSameLines) {
    const std::string text = sample_log(10001) + "$HEHDT,1.0,T*2E";  // the last line without an end
    {
        std::ofstream(dir_ / "plain.nmea", std::ios::binary) << text;
        gzFile gz = gzopen((dir_ / "log.nmea.gz").c_str(), "wb");
        ASSERT_NE(gz, nullptr);
        ASSERT_EQ(gzwrite(gz, text.data(), static_cast<unsigned>(text.size())), static_cast<int>(text.size()));
        ASSERT_EQ(gzclose(gz), Z_OK);
    }
    SourceStats a, b;
    const auto plain = read_all((dir_ / "plain.nmea").string(), a);
    const auto gz = read_all((dir_ / "log.nmea.gz").string(), b);
    ASSERT_EQ(plain.size(), 10002u);
    EXPECT_EQ(plain, gz);
    EXPECT_FALSE(a.gzip);
    EXPECT_TRUE(b.gzip);
    EXPECT_EQ(plain[1], "$HEHDT,271.1,T*2A") << "CR LF taken off";
    EXPECT_EQ(plain.back(), "$HEHDT,1.0,T*2E");
    for (const auto& l : plain) EXPECT_TRUE(parse_sentence(l).ok()) << l;
}

TEST_F(NmeaFiles, LongLinesAreCountedAndSkipped) {
    std::string text = "$HEHDT,271.1,T*2A\n" + std::string(5000, 'X') + "\n$HEHDT,271.1,T*2A\n" + std::string(3000, '\0');
    std::ofstream(dir_ / "long.nmea", std::ios::binary) << text;
    SourceStats s;
    const auto lines = read_all((dir_ / "long.nmea").string(), s);
    ASSERT_EQ(lines.size(), 2u);
    EXPECT_EQ(s.too_long, 2u);
    EXPECT_EQ(s.bytes, text.size());
}

TEST_F(NmeaFiles, TruncatedGzipAndMissingFilesAreInputErrors) {
    const std::string text = sample_log(20000);
    gzFile gz = gzopen((dir_ / "full.gz").c_str(), "wb");
    gzwrite(gz, text.data(), static_cast<unsigned>(text.size()));
    gzclose(gz);
    std::string bytes;
    {
        std::ifstream in(dir_ / "full.gz", std::ios::binary);
        bytes.assign(std::istreambuf_iterator<char>(in), {});
    }
    std::ofstream(dir_ / "cut.gz", std::ios::binary) << bytes.substr(0, bytes.size() / 2);
    SourceStats s;
    EXPECT_THROW(read_all((dir_ / "cut.gz").string(), s), InputError);
    EXPECT_THROW(read_all((dir_ / "missing.nmea").string(), s), InputError);
    EXPECT_THROW(read_all(dir_.string(), s), InputError) << "a directory";
}

TEST_F(NmeaFiles, TheCallbackStopsTheFile) {
    std::ofstream(dir_ / "plain.nmea", std::ios::binary) << sample_log(1000);
    SourceStats s;
    int n = 0;
    read_source(parse_source((dir_ / "plain.nmea").string()), {}, s, [&](const RawLine&) { return ++n < 10; });
    EXPECT_EQ(n, 10);
}

// --- live streams: a FIFO is read as standard input from a pipe is (the same reader) ----------------------

double now_s() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

/// A writer on a FIFO: opens it (which waits for the reader), writes each piece after its pause, then keeps
/// the FIFO open for `hold_s` more before closing it. The time each piece was written is kept.
class FifoWriter {
public:
    struct Piece {
        std::string bytes;
        double pause_before_s;
    };
    FifoWriter(const fs::path& fifo, std::vector<Piece> pieces, double hold_s)
        : pieces_(std::move(pieces)), written_at_(pieces_.size(), 0.0) {
        thread_ = std::thread([this, fifo, hold_s] {
            const int fd = ::open(fifo.c_str(), O_WRONLY | O_CLOEXEC);
            if (fd < 0) return;
            for (std::size_t i = 0; i < pieces_.size(); ++i) {
                std::this_thread::sleep_for(std::chrono::duration<double>(pieces_[i].pause_before_s));
                written_at_[i] = now_s();
                const std::string& b = pieces_[i].bytes;
                if (::write(fd, b.data(), b.size()) != static_cast<ssize_t>(b.size())) break;
            }
            const double until = now_s() + hold_s;
            while (now_s() < until && !quit_) std::this_thread::sleep_for(std::chrono::milliseconds(10));
            closed_at_ = now_s();
            ::close(fd);
        });
    }
    ~FifoWriter() { join(); }
    void join() {
        quit_ = true;
        if (thread_.joinable()) thread_.join();
    }
    double written_at(std::size_t i) const { return written_at_[i]; }
    double closed_at() const { return closed_at_; }

private:
    std::vector<Piece> pieces_;
    std::vector<double> written_at_;
    double closed_at_ = 0;
    std::atomic<bool> quit_{false};
    std::thread thread_;
};

fs::path make_fifo(const fs::path& dir) {
    const fs::path p = dir / "feed.fifo";
    if (::mkfifo(p.c_str(), 0600) != 0) ADD_FAILURE() << "mkfifo: " << std::strerror(errno);
    return p;
}

TEST_F(NmeaFiles, ALiveStreamHandsOverEachLineAsItArrives) {
    // Six lines, 0.25 s apart, then the writer holds the FIFO open for 2 s. Read in 128 KiB blocks (as
    // standard input was), nothing would come before the writer closes: each line 2 s late or more.
    const fs::path fifo = make_fifo(dir_);
    std::vector<FifoWriter::Piece> pieces;
    for (int i = 0; i < 6; ++i) pieces.push_back({i % 2 ? "$HEHDT,271.1,T*2A\r\n" : "$HCHDG,98.3,0.0,E,12.6,W*57\n", 0.25});
    FifoWriter writer(fifo, pieces, 2.0);
    std::vector<double> got_at;
    int waits = 0;
    SourceOptions o;
    o.on_wait = [&] { ++waits; };
    SourceStats stats;
    read_source(parse_source(fifo.string()), o, stats, [&](const RawLine& l) {
        got_at.push_back(now_s());
        EXPECT_FALSE(l.received_s.has_value()) << "a pipe's lines are timed by their own stamps or the GNSS clock";
        return true;
    });
    writer.join();
    ASSERT_EQ(got_at.size(), 6u);
    int prompt = 0;
    double worst = 0;
    for (std::size_t i = 0; i < got_at.size(); ++i) {
        const double delay = got_at[i] - writer.written_at(i);
        worst = std::max(worst, delay);
        if (delay <= 0.050) ++prompt;
    }
    // Within 50 ms each; a loaded machine may delay one or two, never by a block's worth of waiting.
    EXPECT_GE(prompt, 4) << "lines handed over within 50 ms of their arrival; worst " << worst << " s";
    EXPECT_LT(worst, 1.0);
    EXPECT_GE(waits, 6) << "the caller hears of every wait after a line (to flush its output)";
    EXPECT_EQ(stats.lines, 6u);
}

TEST_F(NmeaFiles, TheIdleTimeoutEndsAQuietStream) {
    // One line, then silence with the FIFO held open for 6 s: the idle timeout of 0.4 s ends the reading
    // about 0.4 s after the line, long before the writer closes.
    const fs::path fifo = make_fifo(dir_);
    FifoWriter writer(fifo, {{"$HEHDT,271.1,T*2A\n", 0.1}}, 6.0);
    SourceOptions o;
    o.idle_timeout_s = 0.4;
    SourceStats stats;
    std::vector<std::string> lines;
    read_source(parse_source(fifo.string()), o, stats, [&](const RawLine& l) {
        lines.emplace_back(l.text);
        return true;
    });
    const double ended = now_s();
    const double since_line = ended - writer.written_at(0);
    writer.join();
    ASSERT_EQ(lines.size(), 1u);
    EXPECT_GE(since_line, 0.4);
    EXPECT_LT(since_line, 2.5) << "ended by the idle timeout, not by the writer closing after 6 s";
    EXPECT_LT(ended, writer.closed_at());
}

TEST_F(NmeaFiles, AGzipStreamIsInflatedAsItArrives) {
    // gzip written by zlib (the referee), as two members one after the other, sent in 7-byte pieces;
    // then the same cut short, which is an input error.
    const std::string text = sample_log(301);
    auto gzip_of = [&](const std::string& t, const char* name) {
        gzFile gz = gzopen((dir_ / name).c_str(), "wb");
        gzwrite(gz, t.data(), static_cast<unsigned>(t.size()));
        gzclose(gz);
        std::ifstream in(dir_ / name, std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(in), {});
    };
    const std::string bytes = gzip_of(text.substr(0, 1000), "a.gz") + gzip_of(text.substr(1000), "b.gz");
    std::vector<FifoWriter::Piece> pieces;
    for (std::size_t i = 0; i < bytes.size(); i += 7) pieces.push_back({bytes.substr(i, 7), 0.0});
    SourceStats stats;
    std::vector<std::string> lines;
    {
        const fs::path fifo = make_fifo(dir_);
        FifoWriter writer(fifo, pieces, 0.0);
        lines = read_all(fifo.string(), stats);
    }
    ASSERT_EQ(lines.size(), 301u);
    EXPECT_TRUE(stats.gzip);
    EXPECT_EQ(stats.bytes, text.size()) << "the bytes decompressed, as for a gzip file";
    EXPECT_EQ(lines[0], "$HCHDG,98.3,0.0,E,12.6,W*57");
    EXPECT_EQ(lines[1], "$HEHDT,271.1,T*2A");
    for (const auto& l : lines) EXPECT_TRUE(parse_sentence(l).ok()) << l;

    fs::remove(dir_ / "feed.fifo");
    const fs::path fifo = make_fifo(dir_);
    FifoWriter cut(fifo, {{bytes.substr(0, bytes.size() / 3), 0.0}}, 0.0);
    SourceStats s2;
    EXPECT_THROW(read_all(fifo.string(), s2), InputError);
}

TEST_F(NmeaFiles, ARegularFileIsNeverWaitedFor) {
    std::ofstream(dir_ / "plain.nmea", std::ios::binary) << sample_log(1000);
    SourceOptions o;
    int waits = 0;
    o.on_wait = [&] { ++waits; };
    o.idle_timeout_s = 1e-9;  // streams only: a file is read to its end whatever the idle timeout
    SourceStats s;
    EXPECT_EQ(read_all((dir_ / "plain.nmea").string(), s, o).size(), 1000u);
    EXPECT_EQ(waits, 0);
}

/// A free UDP/TCP port on 127.0.0.1 (bind to 0 and ask).
std::uint16_t free_port(int type) {
    const int fd = ::socket(AF_INET, type, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
    socklen_t len = sizeof a;
    ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
    ::close(fd);
    return ntohs(a.sin_port);
}

TEST(NmeaNetwork, UdpSurvivesFloodsAndHugeDatagrams) {
    const std::uint16_t port = free_port(SOCK_DGRAM);
    std::atomic<bool> stop{false};
    SourceStats stats;
    std::atomic<int> good{0};
    std::thread reader([&] {
        SourceOptions o;
        o.stop = &stop;
        o.duration_s = 20;
        read_source(parse_source("udp://127.0.0.1:" + std::to_string(port)), o, stats, [&](const RawLine& l) {
            if (parse_sentence(l.text).ok()) ++good;
            EXPECT_TRUE(l.received_s.has_value());
            return true;
        });
    });
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    const int tx = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in to{};
    to.sin_family = AF_INET;
    to.sin_port = htons(port);
    to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    auto send = [&](const std::string& d) {
        ::sendto(tx, d.data(), d.size(), 0, reinterpret_cast<sockaddr*>(&to), sizeof to);
    };
    send("$HEHDT,271.1,T*2A\r\n$HCHDG,98.3,0.0,E,12.6,W*57");  // two lines, the last without CR LF
    send(std::string(65000, 'A'));                             // a 64 KB datagram of noise
    std::string binary(60000, '\0');
    std::mt19937 rng(1);
    for (char& c : binary) c = static_cast<char>(rng());
    send(binary);
    for (int i = 0; i < 2000; ++i) send("$HEHDT,271.1,T*2A\r\n");  // a flood
    send("$HEHDT,271.1,T*2A\r\n");
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (good < 500 && std::chrono::steady_clock::now() < until) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    stop = true;
    reader.join();
    ::close(tx);
    EXPECT_GE(good.load(), 500) << "most of a loopback flood arrives (the kernel may drop some)";
    EXPECT_GE(stats.datagrams, 3u);
    EXPECT_GE(stats.too_long, 1u) << "the 64 KB line of noise";
}

TEST(NmeaNetwork, TcpReconnectsAfterThePeerDisconnects) {
    const int server = ::socket(AF_INET, SOCK_STREAM, 0);
    const int yes = 1;
    ::setsockopt(server, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ASSERT_EQ(::bind(server, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
    socklen_t len = sizeof a;
    ::getsockname(server, reinterpret_cast<sockaddr*>(&a), &len);
    ASSERT_EQ(::listen(server, 4), 0);
    const std::uint16_t port = ntohs(a.sin_port);
    std::thread peer([&] {
        for (int round = 0; round < 2; ++round) {
            const int c = ::accept(server, nullptr, nullptr);
            if (c < 0) return;
            const std::string burst = round == 0 ? sample_log(100) + "$HEHDT,27" : sample_log(50);
            ::send(c, burst.data(), burst.size(), MSG_NOSIGNAL);
            ::close(c);  // a disconnect mid-line the first time
        }
    });
    std::atomic<bool> stop{false};
    SourceStats stats;
    int good = 0, lines = 0;
    SourceOptions o;
    o.stop = &stop;
    o.reconnect_delay_s = 0.1;
    o.duration_s = 20;
    read_source(parse_source("tcp://127.0.0.1:" + std::to_string(port)), o, stats, [&](const RawLine& l) {
        ++lines;
        if (parse_sentence(l.text).ok()) ++good;
        return good < 150;
    });
    peer.join();
    ::close(server);
    EXPECT_EQ(good, 150);
    EXPECT_EQ(stats.connections, 2u);
    EXPECT_GE(stats.disconnects, 1u);
    EXPECT_EQ(lines, 151) << "the line cut by the disconnect is delivered (and refused by the parser)";
}

TEST(NmeaNetwork, NoServerWithoutReconnectIsAnInputError) {
    const std::uint16_t port = free_port(SOCK_STREAM);
    SourceStats stats;
    SourceOptions o;
    o.reconnect = false;
    EXPECT_THROW(read_source(parse_source("tcp://127.0.0.1:" + std::to_string(port)), o, stats,
                             [](const RawLine&) { return true; }),
                 InputError);
}

}  // namespace
}  // namespace binnacle::nmea
