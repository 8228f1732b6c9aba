// Google Benchmark programs for the NMEA 0183 parser (docs/performance.md, docs/nmea.md).
//
// The input is a realistic mixed bridge log, generated deterministically (a fixed seed) before the timed
// loops by mixed_log() below: an hour of a ship at 12 knots making slow course changes, as a compass
// deviation monitor hears it, 28 sentences per second:
//
//   $HCHDG  10 Hz  magnetic sensor (compass) heading, null deviation, variation   (transmitting compass)
//   $HEHDT  10 Hz  true heading                                                  (gyro)
//   $HETHS   1 Hz  true heading and mode A                                       (gyro, IEC 61162-1 ed. 4)
//   $HEROT   2 Hz  rate of turn                                                  (gyro)
//   $GPRMC   1 Hz  time, position, SOG, COG, date, variation, mode               (GNSS)
//   $GPGGA   1 Hz  time, position, fix, satellites, HDOP, altitude, geoid        (GNSS)
//   $GPVTG   1 Hz  COG true and magnetic, SOG in knots and km/h, mode            (GNSS)
//   $GPZDA   1 Hz  time, date, zone                                              (GNSS)
//   $HCXDR   1 Hz  pitch, roll and the magnetometer's MAGX, MAGY, MAGZ           (fluxgate, HMR3000 style)
//
// every line with its genuine checksum and CR LF. Every line of it parses (the benchmark checks).
//
// The same file also builds `binnacle_nmea_log` (with BINNACLE_NMEA_LOG_WRITER defined, see
// bench/CMakeLists.txt), which writes that log to a file for bench/pynmea2_parse.py, so both parsers read
// exactly the same bytes; with the environment variable BINNACLE_NMEA_LOG=FILE, `binnacle_bench` also
// registers BM_NmeaParseLogFile, which parses that file (read into memory before timing).
// bench/nmea_vs_pynmea2 runs the two side by side.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "binnacle/nmea/nmea.hpp"

namespace {

namespace nmea = binnacle::nmea;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;

/// Appends `$` + body + `*hh` + CR LF, with the body's genuine checksum.
void append_sentence(std::string& log, const char* body) {
    const std::string_view b(body);
    char tail[8];
    std::snprintf(tail, sizeof tail, "*%02X\r\n", static_cast<unsigned>(nmea::checksum(b)));
    log += '$';
    log += b;
    log += tail;
}

/// Degrees in [0, 360).
double wrap360(double deg) {
    const double r = std::fmod(deg, 360.0);
    return r < 0.0 ? r + 360.0 : r;
}

/// The mixed log of `seconds` seconds (see the top of this file), 28 lines per second.
///
/// The ship, at time t seconds from 2026-06-01 00:00:00 UTC:
///   true heading    ψ(t) = 045° + 30° sin(2π t / 900 s) + gyro noise N(0, 0.05°)
///   rate of turn    dψ/dt = 30° · (2π / 900 s) cos(2π t / 900 s), in degrees per minute (× 60)
///   variation       d = 3.2° W (−3.2°, east positive)
///   deviation       δ(θ) = A + B sin θ + C cos θ + D sin 2θ + E cos 2θ on the magnetic course θ = ψ − d,
///                   with A = 0.3°, B = 2.5°, C = −1.5°, D = 0.8°, E = 0.2° (the approximate model: a log
///                   generator, not a referee)
///   compass heading KK = θ − δ(θ) + compass noise N(0, 0.2°)
///   speed           12 kn over ground, course over ground = ψ + 1.5° (a steady set), 0.1 s steps:
///                   Δlat = v cos(COG) Δt / 60 (degrees; 1 nautical mile = 1′ of latitude),
///                   Δlon = v sin(COG) Δt / (60 cos lat), from 54°30′ N 018°40′ E
///   magnetometer    horizontal field 180 mG, vertical 450 mG (downward), in the sensor's axes:
///                   MAGX = 180 cos KK, MAGY = −180 sin KK, MAGZ = 450 (+ noise N(0, 2 mG)),
///                   pitch N(0, 1°), roll 3° sin(2π t / 8 s)
std::string mixed_log(int seconds) {
    std::mt19937_64 rng(20261213);
    std::normal_distribution<double> unit(0.0, 1.0);
    const double variation_deg = -3.2;
    const double A = 0.3, B = 2.5, C = -1.5, D = 0.8, E = 0.2;  // degrees
    const double speed_knots = 12.0;
    double lat_deg = 54.5, lon_deg = 18.0 + 40.0 / 60.0;

    std::string log;
    log.reserve(static_cast<std::size_t>(seconds) * 28 * 44);
    char body[96];
    for (int tick = 0; tick < seconds * 10; ++tick) {
        const double t = tick * 0.1;
        const double phase = 2.0 * kPi * t / 900.0;
        const double psi = wrap360(45.0 + 30.0 * std::sin(phase) + 0.05 * unit(rng));
        const double rot_deg_per_min = 30.0 * (2.0 * kPi / 900.0) * std::cos(phase) * 60.0;
        const double theta = wrap360(psi - variation_deg);
        const double th = theta * kDegToRad;
        const double delta = A + B * std::sin(th) + C * std::cos(th) + D * std::sin(2 * th) + E * std::cos(2 * th);
        const double compass = wrap360(theta - delta + 0.2 * unit(rng));
        const double cog = wrap360(psi + 1.5);
        const double step_nm = speed_knots * 0.1 / 3600.0;  // nautical miles run in 0.1 s
        lat_deg += step_nm * std::cos(cog * kDegToRad) / 60.0;
        lon_deg += step_nm * std::sin(cog * kDegToRad) / (60.0 * std::cos(lat_deg * kDegToRad));

        const int whole = tick / 10, tenth = tick % 10;
        const int hh = (whole / 3600) % 24, mm = (whole / 60) % 60, ss = whole % 60;
        const int day = 1 + whole / 86400;  // June 2026, for logs up to 30 days
        const double var_abs = std::fabs(variation_deg);
        const char var_ew = variation_deg < 0 ? 'W' : 'E';

        std::snprintf(body, sizeof body, "HCHDG,%.1f,,,%.1f,%c", compass, var_abs, var_ew);
        append_sentence(log, body);
        std::snprintf(body, sizeof body, "HEHDT,%.1f,T", psi);
        append_sentence(log, body);
        if (tenth % 5 == 0) {
            std::snprintf(body, sizeof body, "HEROT,%.1f,A", rot_deg_per_min);
            append_sentence(log, body);
        }
        if (tenth != 0) continue;

        // Once a second: THS, GNSS, ZDA, XDR.
        std::snprintf(body, sizeof body, "HETHS,%.2f,A", psi);
        append_sentence(log, body);
        const double lat_min = (lat_deg - std::floor(lat_deg)) * 60.0;
        const double lon_min = (lon_deg - std::floor(lon_deg)) * 60.0;
        const int lat_d = static_cast<int>(std::floor(lat_deg)), lon_d = static_cast<int>(std::floor(lon_deg));
        std::snprintf(body, sizeof body, "GPRMC,%02d%02d%02d.00,A,%02d%08.5f,N,%03d%08.5f,E,%.1f,%.1f,%02d0626,%.1f,%c,A",
                      hh, mm, ss, lat_d, lat_min, lon_d, lon_min, speed_knots, cog, day, var_abs, var_ew);
        append_sentence(log, body);
        std::snprintf(body, sizeof body, "GPGGA,%02d%02d%02d.00,%02d%08.5f,N,%03d%08.5f,E,1,%02d,%.1f,%.1f,M,%.1f,M,,",
                      hh, mm, ss, lat_d, lat_min, lon_d, lon_min, 9 + whole % 3, 0.9, 21.4, 32.1);
        append_sentence(log, body);
        std::snprintf(body, sizeof body, "GPVTG,%.1f,T,%.1f,M,%.1f,N,%.1f,K,A", cog, wrap360(cog - variation_deg),
                      speed_knots, speed_knots * 1.852);
        append_sentence(log, body);
        std::snprintf(body, sizeof body, "GPZDA,%02d%02d%02d.00,%02d,06,2026,00,00", hh, mm, ss, day);
        append_sentence(log, body);
        const double kk = compass * kDegToRad;
        std::snprintf(body, sizeof body, "HCXDR,A,%.1f,D,PITCH,A,%.1f,D,ROLL,G,%.0f,,MAGX,G,%.0f,,MAGY,G,%.0f,,MAGZ",
                      unit(rng), 3.0 * std::sin(2.0 * kPi * t / 8.0), 180.0 * std::cos(kk) + 2.0 * unit(rng),
                      -180.0 * std::sin(kk) + 2.0 * unit(rng), 450.0 + 2.0 * unit(rng));
        append_sentence(log, body);
    }
    return log;
}

constexpr int kLogSeconds = 3600;  // one hour: 100 800 lines, about 4 MB

}  // namespace

#ifdef BINNACLE_NMEA_LOG_WRITER

// binnacle_nmea_log FILE [SECONDS]: writes the mixed log of SECONDS seconds (default 3600) to FILE.
int main(int argc, char** argv) {
    if (argc < 2 || argc > 3) {
        std::fprintf(stderr, "usage: %s FILE [SECONDS]  (writes the benchmark's mixed NMEA log, default %d s)\n",
                     argv[0], kLogSeconds);
        return 2;
    }
    int seconds = kLogSeconds;
    if (argc == 3) {
        char* end = nullptr;
        const long s = std::strtol(argv[2], &end, 10);
        if (end == argv[2] || *end != '\0' || s < 1 || s > 30 * 86400) {
            std::fprintf(stderr, "%s: SECONDS '%s' is not a whole number of seconds from 1 to 2592000\n", argv[0],
                         argv[2]);
            return 2;
        }
        seconds = static_cast<int>(s);
    }
    const std::string log = mixed_log(seconds);
    std::ofstream out(argv[1], std::ios::binary);
    out.write(log.data(), static_cast<std::streamsize>(log.size()));
    out.close();
    if (!out) {
        std::fprintf(stderr, "%s: cannot write the log to '%s'\n", argv[0], argv[1]);
        return 1;
    }
    std::size_t lines = 0;
    for (const char c : log) lines += c == '\n';
    std::printf("%s: %zu lines, %zu bytes, %d s of log\n", argv[1], lines, log.size(), seconds);
    return 0;
}

#else

#include <benchmark/benchmark.h>

namespace {

const std::string& the_log() {
    static const std::string log = mixed_log(kLogSeconds);
    return log;
}

/// Parses the whole buffer once per iteration with for_each_sentence; one item = one line. Checks first
/// that every line parses (a benchmark of refusals would measure something else).
void parse_buffer(benchmark::State& state, const std::string& log) {
    nmea::ParseStats check;
    nmea::for_each_sentence(log, {}, check, [](const nmea::Sentence&) {});
    if (check.lines == 0 || check.refused_total() != 0) {
        state.SkipWithError("the log has lines that do not parse");
        return;
    }
    for (auto _ : state) {
        nmea::ParseStats stats;
        double sink = 0.0;
        nmea::for_each_sentence(log, {}, stats, [&sink](const nmea::Sentence& s) {
            if (const auto* h = std::get_if<nmea::Hdg>(&s)) sink += h->heading_deg.value_or(0.0);
            sink += static_cast<double>(s.index());
        });
        benchmark::DoNotOptimize(sink);
        benchmark::DoNotOptimize(stats);
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(check.lines));
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(log.size()));
    state.counters["lines"] = static_cast<double>(check.lines);
}

void BM_NmeaParseMixedLog(benchmark::State& state) { parse_buffer(state, the_log()); }
BENCHMARK(BM_NmeaParseMixedLog)->Unit(benchmark::kMillisecond);

/// Splitting into lines alone (memchr for LF, CR taken off): the floor under the parser.
void BM_NmeaSplitLines(benchmark::State& state) {
    const std::string& log = the_log();
    std::size_t lines = 0;
    for (auto _ : state) {
        std::size_t n = 0, sum = 0;
        nmea::for_each_line(log, [&](std::string_view l) {
            ++n;
            sum += l.size();
        });
        benchmark::DoNotOptimize(sum);
        lines = n;
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(lines));
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(log.size()));
}
BENCHMARK(BM_NmeaSplitLines)->Unit(benchmark::kMillisecond);

/// One sentence type alone: parse_sentence on that type's lines of the log (the first 1024, cycled).
void BM_NmeaParseOne(benchmark::State& state, const char* formatter) {
    std::vector<std::string_view> pool;
    nmea::for_each_line(the_log(), [&](std::string_view l) {
        if (pool.size() < 1024 && l.size() > 6 && l.substr(3, 3) == formatter) pool.push_back(l);
    });
    if (pool.empty()) {
        state.SkipWithError("no such sentence in the log");
        return;
    }
    std::size_t i = 0;
    for (auto _ : state) {
        const nmea::ParseResult r = nmea::parse_sentence(pool[i]);
        benchmark::DoNotOptimize(r);
        if (++i == pool.size()) i = 0;
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK_CAPTURE(BM_NmeaParseOne, HDG, "HDG");
BENCHMARK_CAPTURE(BM_NmeaParseOne, HDT, "HDT");
BENCHMARK_CAPTURE(BM_NmeaParseOne, THS, "THS");
BENCHMARK_CAPTURE(BM_NmeaParseOne, ROT, "ROT");
BENCHMARK_CAPTURE(BM_NmeaParseOne, RMC, "RMC");
BENCHMARK_CAPTURE(BM_NmeaParseOne, GGA, "GGA");
BENCHMARK_CAPTURE(BM_NmeaParseOne, VTG, "VTG");
BENCHMARK_CAPTURE(BM_NmeaParseOne, ZDA, "ZDA");
BENCHMARK_CAPTURE(BM_NmeaParseOne, XDR, "XDR");

/// BM_NmeaParseLogFile: the file named by BINNACLE_NMEA_LOG (written by binnacle_nmea_log), read into
/// memory before timing, parsed like BM_NmeaParseMixedLog. Registered only when the variable is set.
[[maybe_unused]] const bool kFileBenchmarkRegistered = [] {
    const char* path = std::getenv("BINNACLE_NMEA_LOG");
    if (path == nullptr || *path == '\0') return false;
    benchmark::RegisterBenchmark("BM_NmeaParseLogFile", [path](benchmark::State& state) {
        std::ifstream in(path, std::ios::binary);
        const std::string bytes(in ? std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()) : std::string());
        if (!in.is_open() || in.bad() || bytes.empty()) {
            std::string why = "cannot read the NMEA log BINNACLE_NMEA_LOG='";
            why.append(path).append("' (missing, unreadable or empty)");
            state.SkipWithError(why.c_str());
            return;
        }
        parse_buffer(state, bytes);
    })->Unit(benchmark::kMillisecond);
    return true;
}();

}  // namespace

#endif
