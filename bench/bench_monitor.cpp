// The whole monitoring pipeline (issue 7, item 8): a simulated voyage's log (voyage.hpp, the ship of
// examples/ship.json in the WMM2025 field) held in memory, then, per line, the logger's time stamp split
// off (nmea_source.hpp), the sentence parsed (nmea.hpp), timed (LogClock) and fed to the deviation
// monitor (monitor.hpp: alignment, steady windows, WMM variation, the recursive estimates, alarms) —
// what `binnacle nmea` does, without the file reading. items_per_second = lines.
//
//   build/release/bench/binnacle_bench --benchmark_filter=Pipeline
#include <cstdint>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "binnacle/core/coefficients.hpp"
#include "binnacle/sea/geomagnetism.hpp"
#include "binnacle/monitor/monitor.hpp"
#include "binnacle/nmea/nmea.hpp"
#include "binnacle/nmea_io/nmea_source.hpp"
#include "binnacle/simulation/voyage.hpp"

namespace {

using namespace binnacle;

/// Six legs of `hours_per_leg` around the compass off Gdańsk, 10 Hz compass, 1 Hz gyro (HDT and THS), ROT
/// and GNSS (RMC, GGA, VTG, ZDA), ISO time stamps: a bridge's log.
struct Log {
    std::string text;
    std::vector<std::string_view> lines;
};

Log make_log(double hours_per_leg) {
    voyage::Spec spec;
    PoissonShip& h = spec.ship.horizontal;  // examples/ship.json
    h.a = -0.055, h.b = 0.004, h.c = 0.010, h.d = 0.012, h.e = -0.095, h.f = -0.006, h.P = -200, h.Q = -100;
    spec.start = {54.4, 18.7};
    spec.start_unix_ms = 1780286400000;  // 2026-06-01T04:00:00Z
    for (double course : {36.0, 318.0, 119.0, 217.0, 80.0, 170.0})
        spec.route.legs.push_back({course, 12.0, hours_per_leg * 3600.0, voyage::TurnDirection::shortest});
    spec.motion.yaw_sd_deg = 0.5;
    spec.sensors.gyro.error_deg = 0.5;
    spec.sensors.gyro.ths = true;
    spec.timestamps = voyage::Timestamps::iso;
    const voyage::Voyage v(spec, GeomagneticModel::wmm2025());
    Log log;
    v.run([&](std::string_view line) { log.text.append(line); });
    nmea::for_each_line(log.text, [&](std::string_view l) { log.lines.push_back(l); });
    return log;
}

void BM_PipelineVoyage(benchmark::State& state, double hours_per_leg) {
    const Log log = make_log(hours_per_leg);
    const CompassTable table{from_degrees({0.29, 1.02, -1.13, 1.28, 0.35}), 0.922};
    MonitorOptions o;
    o.gyro_error_deg = -0.5;
    o.model = GeomagneticModel::wmm2025();
    std::uint64_t observations = 0;
    for (auto _ : state) {
        DeviationMonitor monitor(table, o);
        nmea::LogClock clock;
        for (std::string_view raw : log.lines) {
            const nmea::TimestampedLine tl = nmea::split_timestamp(raw);
            const nmea::ParseResult r = nmea::parse_sentence(tl.sentence);
            if (!r.ok()) continue;
            const nmea::Sentence& s = r.sentence();
            if (const auto* rmc = std::get_if<nmea::Rmc>(&s)) clock.observe(*rmc);
            if (const auto t = clock.time_of(tl, std::nullopt)) monitor.feed(*t, s);
        }
        monitor.flush();
        const MonitorReport rep = monitor.report();
        observations = rep.counts.observations;
        benchmark::DoNotOptimize(rep.estimate.coefficients);
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * log.lines.size()));
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * log.text.size()));
    state.counters["lines"] = static_cast<double>(log.lines.size());
    state.counters["observations"] = static_cast<double>(observations);
}
// Six one-hour legs (about 390 000 lines) and a day at 10 Hz (six 4-hour legs, about 1.5 million lines).
BENCHMARK_CAPTURE(BM_PipelineVoyage, six_hours, 1.0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PipelineVoyage, one_day, 4.0)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
