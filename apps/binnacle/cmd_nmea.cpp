// `binnacle nmea SOURCE`: live deviation monitoring from the bridge's NMEA 0183 feed (docs/monitor.md,
// docs/nmea.md). Lines from a log (plain or gzip, with or without time stamps), standard input, UDP or
// TCP; each parsed (nmea.hpp), timed (LogClock), fed to the DeviationMonitor (monitor.hpp); the corrected
// heading out (heading_output.hpp) when asked; the report at the end (and every --report-every seconds of
// feed time), and the single-course estimate stored as an actualization when asked.
#include <arpa/inet.h>
#include <csignal>
#include <netdb.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "binnacle/core/angle.hpp"
#include "binnacle/core/error.hpp"
#include "binnacle/sea/geomagnetism.hpp"
#include "binnacle/nmea/heading_output.hpp"
#include "binnacle/sea/heading_reference.hpp"
#include "binnacle/core/calendar.hpp"
#include "binnacle/core/model.hpp"
#include "binnacle/monitor/monitor.hpp"
#include "binnacle/monitor/state.hpp"
#include "binnacle/monitor/variation.hpp"
#include "binnacle/nmea/nmea.hpp"
#include "binnacle/nmea_io/nmea_source.hpp"
#include "binnacle/record/record.hpp"
#include "commands.hpp"
#include "single_course_inputs.hpp"

namespace binnacle::cli {
namespace {

using nlohmann::ordered_json;

/// Set by SIGINT/SIGTERM: the feed stops cleanly and the report is printed. A signal handler can only
/// reach a variable with static storage; this is the one such variable of the command.
std::atomic<bool> stop_requested{false};
extern "C" void on_stop_signal(int) { stop_requested.store(true); }

struct NmeaCliOptions {
    std::string source;
    CompassTableOptions table;
    std::string db, vessel, compass;
    bool store = false;
    std::string variation = "WMM";
    std::string data_dir;
    std::string gyro_error;
    std::string compass_talker, true_talker;
    bool hdm_uncorrected = false;
    bool no_magnetometer = false;
    double magnetometer_unit_nT = 1, hk_ratio_sd = 0.01;
    double window_s = 60, max_rot = 5, max_heading_sd = 1.5, min_speed = 4, bin_deg = 10, half_life_days = 30;
    double drift_limit = 1, limit = 3, coefficient_limit = 1;
    int min_observations = 10;
    double circle_window_min = 180;
    std::string output, output_format = "nmea", output_talker = "HC";
    std::string observations;
    std::string state;
    double report_every_s = 0;
    double duration_s = 0, idle_timeout_s = 0;
    bool strict_length = false;
    bool json = false;
};

/// Where the corrected heading goes: standard output, a file (written at the end, atomically), or UDP.
class HeadingSink {
public:
    explicit HeadingSink(const std::string& dest) : dest_(dest) {
        if (dest.rfind("udp://", 0) == 0) {
            const nmea::SourceSpec spec = nmea::parse_source(dest);
            if (spec.host == "0.0.0.0") throw InputError("give the address to send to, e.g. udp://192.168.1.255:10110", dest, 0, "--output");
            addrinfo hints{};
            hints.ai_family = AF_INET;
            hints.ai_socktype = SOCK_DGRAM;
            addrinfo* found = nullptr;
            const std::string port = std::to_string(spec.port);
            if (::getaddrinfo(spec.host.c_str(), port.c_str(), &hints, &found) != 0 || !found)
                throw InputError(fmt::format("cannot resolve \"{}\"", spec.host), dest, 0, "--output");
            std::memcpy(&to_, found->ai_addr, sizeof to_);
            ::freeaddrinfo(found);
            fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
            if (fd_ < 0) throw std::runtime_error(fmt::format("{}: cannot open a UDP socket: {}", dest, std::strerror(errno)));
            const int yes = 1;
            ::setsockopt(fd_, SOL_SOCKET, SO_BROADCAST, &yes, sizeof yes);
            udp_ = true;
        }
    }
    HeadingSink(const HeadingSink&) = delete;
    HeadingSink& operator=(const HeadingSink&) = delete;
    ~HeadingSink() {
        if (fd_ >= 0) ::close(fd_);
    }
    bool to_stdout() const { return dest_ == "-"; }
    void put(const std::string& text) {
        if (udp_) {
            // A lost datagram is the nature of UDP; a failure to send is not fatal to the monitor.
            (void)::sendto(fd_, text.data(), text.size(), MSG_NOSIGNAL, reinterpret_cast<const sockaddr*>(&to_), sizeof to_);
            return;
        }
        if (to_stdout()) {
            std::cout << text;
            return;
        }
        buffer_.append(text);
    }
    void finish() {
        if (!udp_ && !to_stdout()) write_output(dest_, buffer_);
        if (to_stdout()) std::cout << std::flush;
    }

private:
    std::string dest_;
    bool udp_ = false;
    int fd_ = -1;
    sockaddr_in to_{};
    std::string buffer_;
};

/// True when the file starts with SQLite's header ("SQLite format 3\0").
bool is_sqlite_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    char head[16] = {};
    in.read(head, sizeof head);
    return in.gcount() == 16 && std::memcmp(head, "SQLite format 3", 16) == 0;
}

ordered_json feed_json(const nmea::ParseStats& p, const nmea::SourceStats& s, std::uint64_t untimed,
                       const nmea::SourceSpec& spec) {
    ordered_json j;
    j["source"] = to_string(spec);
    j["lines"] = s.lines;
    j["bytes"] = s.bytes;
    j["gzip"] = s.gzip;
    j["too_long"] = s.too_long;
    ordered_json parsed = ordered_json::object(), refused = ordered_json::object();
    for (std::size_t i = 0; i < nmea::sentence_type_count; ++i)
        parsed[std::string(nmea::name(static_cast<nmea::SentenceType>(i)))] = p.parsed[i];
    for (std::size_t i = 0; i < nmea::reason_count; ++i)
        refused[std::string(nmea::name(static_cast<nmea::Reason>(i)))] = p.refused[i];
    j["parsed"] = parsed;
    j["refused"] = refused;
    ordered_json lenient = ordered_json::object();
    for (std::size_t i = 0; i < nmea::short_form_count; ++i)
        lenient[std::string(nmea::name(static_cast<nmea::ShortForm>(i)))] = p.lenient[i];
    j["lenient"] = lenient;
    j["over_82"] = p.over_82;
    j["without_time"] = untimed;
    if (spec.kind == nmea::SourceSpec::Kind::udp) j["datagrams"] = s.datagrams;
    if (spec.kind == nmea::SourceSpec::Kind::tcp) {
        j["connections"] = s.connections;
        j["disconnects"] = s.disconnects;
    }
    return j;
}

std::string feed_text(const nmea::ParseStats& p, const nmea::SourceStats& s, std::uint64_t untimed) {
    std::string out = fmt::format("feed: {} lines ({} bytes{})", s.lines, s.bytes, s.gzip ? ", gzip" : "");
    std::string parsed, refused;
    for (std::size_t i = 0; i < nmea::sentence_type_count; ++i)
        if (p.parsed[i]) parsed.append(fmt::format(" {} {}", nmea::name(static_cast<nmea::SentenceType>(i)), p.parsed[i]));
    for (std::size_t i = 0; i < nmea::reason_count; ++i)
        if (p.refused[i])
            refused.append(fmt::format(" {} ({}) {};", nmea::name(static_cast<nmea::Reason>(i)),
                                       nmea::describe(static_cast<nmea::Reason>(i)), p.refused[i]));
    out.append("\n  parsed:").append(parsed.empty() ? " none" : parsed);
    if (p.lenient_total()) {
        out.append("\n  lenient (short forms, parsed):");
        for (std::size_t i = 0; i < nmea::short_form_count; ++i)
            if (p.lenient[i])
                out.append(fmt::format(" {} ({}) {};", nmea::name(static_cast<nmea::ShortForm>(i)),
                                       nmea::describe(static_cast<nmea::ShortForm>(i)), p.lenient[i]));
    }
    if (p.over_82) out.append(fmt::format("\n  parsed over the standard's 82 characters: {}", p.over_82));
    if (!refused.empty()) out.append("\n  refused:").append(refused);
    if (s.too_long) out.append(fmt::format("\n  lines over the length limit: {}", s.too_long));
    if (untimed) out.append(fmt::format("\n  lines before the feed had a time: {}", untimed));
    out.append("\n");
    return out;
}

MonitorOptions monitor_options(const NmeaCliOptions& o) {
    MonitorOptions m;
    m.window_s = o.window_s;
    m.max_rate_of_turn_deg_per_min = o.max_rot;
    m.max_heading_sd_deg = o.max_heading_sd;
    m.min_speed_knots = o.min_speed;
    m.bin_width_deg = o.bin_deg;
    m.half_life_s = o.half_life_days * 86400.0;
    m.drift_limit_deg = o.drift_limit;
    m.deviation_limit_deg = o.limit;
    m.coefficient_limit_deg = o.coefficient_limit;
    m.min_observations = o.min_observations;
    m.circle_window_s = o.circle_window_min * 60.0;
    m.compass_talker = o.compass_talker;
    m.true_heading_talker = o.true_talker;
    m.hdm_is_uncorrected = o.hdm_uncorrected;
    m.use_magnetometer = !o.no_magnetometer;
    m.magnetometer_unit_nT = o.magnetometer_unit_nT;
    m.hk_ratio_sd = o.hk_ratio_sd;
    if (!o.gyro_error.empty()) m.gyro_error_deg = with_option("--gyro-error", [&] { return parse_gyro_error(o.gyro_error); });
    if (names_wmm(o.variation)) {
        m.variation_source = VariationSource::model;
        const std::string dir = o.data_dir.empty() ? GeomagneticModel::default_data_dir() : o.data_dir;
        m.model = with_option("--data-dir", [&] { return GeomagneticModel("wmm2025", dir); });
    } else if (o.variation == "hdg" || o.variation == "HDG") {
        m.variation_source = VariationSource::hdg_field;
    } else {
        m.variation_source = VariationSource::fixed;
        m.fixed_variation_deg = with_option("--variation", [&] { return Correction::parse(o.variation).degrees(); });
    }
    return m;
}

int run_nmea(NmeaCliOptions& o) {
    const nmea::SourceSpec spec = nmea::parse_source(o.source);
    if (o.output_format != "nmea" && o.output_format != "signalk")
        throw InputError("the output format is nmea or signalk", o.output_format, 0, "--output-format");
    if (o.output_talker.size() != 2) throw InputError("a talker is two characters, e.g. HC", o.output_talker, 0, "--output-talker");

    // --record is either the compass record itself (an SQLite file) or the JSON of `binnacle analyze --json`.
    if (!o.table.record.empty() && o.table.record != "-" && is_sqlite_file(o.table.record)) {
        if (!o.db.empty() && o.db != o.table.record)
            throw InputError("give the compass record once (--record or --db)", o.table.record, 0, "--record");
        o.db = o.table.record;
        o.table.record.clear();
        if (o.vessel.empty()) {
            const Record r(o.db, Record::Mode::read_only);
            const std::vector<Vessel> vs = r.vessels();
            if (vs.size() != 1)
                throw InputError(fmt::format("the record holds {} vessels: say which with --vessel", vs.size()), o.db, 0,
                                 "--vessel");
            o.vessel = fmt::format("#{}", vs.front().id);
        }
    }
    // The table: the record's latest full adjustment, or the coefficients given.
    std::optional<RecordTable> rt;
    CompassTable table;
    if (!o.vessel.empty()) {
        if (!o.table.coefficients.empty() || !o.table.record.empty())
            throw InputError("give either --vessel (the compass record) or --coefficients/--record", "--vessel");
        rt = load_record_table(o.db, o.vessel, o.compass, o.table.lambda, !o.store);
        table = rt->table;
    } else {
        if (o.store) throw InputError("--store keeps the estimate in the compass record: give --vessel", "--store");
        table = o.table.load(true);
    }
    const MonitorOptions mo = monitor_options(o);
    DeviationMonitor monitor(table, mo);
    HeadingOutputVariation variation(monitor.options());
    // The state file: the observations of the last run resumed, each new one appended as it closes.
    std::optional<MonitorStateResume> resumed;
    if (!o.state.empty()) {
        const double now = binnacle::calendar::now_unix_seconds();
        resumed = resume_monitor_state(
            o.state, rt ? monitor_state_identity(table, mo, rt->vessel, rt->compass, rt->adjustment) : monitor_state_identity(table, mo),
            monitor, now);
        std::cerr << monitor_state_notice(*resumed) << std::flush;
    }
    std::uint64_t state_seen = monitor.counts().observations;
    auto append_state = [&] {
        if (o.state.empty()) return;
        const auto& kept = monitor.observations();
        const std::uint64_t n = monitor.counts().observations;
        for (std::uint64_t k = std::min<std::uint64_t>(n - state_seen, kept.size()); k > 0; --k)
            append_monitor_state(o.state, kept[kept.size() - k]);
        state_seen = n;
    };

    std::unique_ptr<HeadingSink> sink;
    if (!o.output.empty() && o.output != "none") sink = std::make_unique<HeadingSink>(o.output);
    const bool report_to_stderr = sink && sink->to_stdout();
    std::ostream& report_out = report_to_stderr ? std::cerr : std::cout;
    std::string observations_buffer;
    std::size_t observations_seen = monitor.counts().observations;  // the resumed ones are not this run's

    stop_requested.store(false);
    struct sigaction sa{};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    struct sigaction old_int{}, old_term{};
    ::sigaction(SIGINT, &sa, &old_int);
    ::sigaction(SIGTERM, &sa, &old_term);

    nmea::SourceOptions so;
    so.stop = &stop_requested;
    so.duration_s = o.duration_s;
    so.idle_timeout_s = o.idle_timeout_s;
    // A live feed's corrected heading goes out as soon as its line is in, not when a buffer fills.
    if (sink && sink->to_stdout()) so.on_wait = [] { std::cout << std::flush; };
    nmea::SourceStats sstats;
    nmea::ParseStats pstats;
    nmea::ParserOptions parser_options;
    if (o.strict_length) parser_options.max_length = nmea::ParserOptions::standard_max_length;
    nmea::LogClock clock;
    std::uint64_t untimed = 0;
    std::optional<double> next_report;
    const bool tty = ::isatty(STDERR_FILENO) && !report_to_stderr;

    auto periodic = [&](double t) {
        if (o.report_every_s <= 0) return;
        if (!next_report) next_report = t + o.report_every_s;
        if (t < *next_report) return;
        next_report = t + o.report_every_s;
        const MonitorReport r = monitor.report();
        if (o.json) report_out << nlohmann::json::parse(monitor_report_json(r)).dump() << "\n" << std::flush;
        else report_out << monitor_report_text(r) << "\n" << std::flush;
    };

    try {
        nmea::read_source(spec, so, sstats, [&](const nmea::RawLine& raw) {
            const nmea::TimedSentence ts = nmea::timed_sentence(raw.text, raw.received_s, clock, parser_options);
            if (ts.header) return true;
            pstats.count(ts.result);
            if (!ts.result.ok()) return true;
            const nmea::Sentence& s = ts.result.sentence();
            const std::optional<double> t = ts.time_s;
            if (!t) {
                ++untimed;
                return true;
            }
            monitor.feed(*t, s);
            if (sink) {
                if (const auto* rmc = std::get_if<nmea::Rmc>(&s); rmc && rmc->latitude_deg && rmc->longitude_deg)
                    variation.position(*rmc->latitude_deg, *rmc->longitude_deg);
                else if (const auto* gga = std::get_if<nmea::Gga>(&s); gga && gga->latitude_deg && gga->longitude_deg)
                    variation.position(*gga->latitude_deg, *gga->longitude_deg);
                if (const auto* hdg = std::get_if<nmea::Hdg>(&s); hdg && hdg->heading_deg &&
                                                                   (o.compass_talker.empty() || hdg->talker == o.compass_talker)) {
                    const double kk = *hdg->heading_deg;
                    const double dev = rad_to_deg(deviation_on_compass_course(table.coefficients, deg_to_rad(kk)));
                    const std::optional<double> last_variation = variation.at(*t, *hdg);
                    if (o.output_format == "nmea") {
                        sink->put(nmea::format_hdg(o.output_talker, *hdg, dev, last_variation));
                        if (last_variation) sink->put(nmea::format_hdt(o.output_talker, kk + dev + *last_variation));
                    } else {
                        nmea::SignalKHeading v;
                        v.heading_magnetic_deg = kk + dev;
                        v.magnetic_deviation_deg = dev;
                        v.magnetic_variation_deg = last_variation;
                        if (last_variation) v.heading_true_deg = kk + dev + *last_variation;
                        nmea::SignalKSource source;
                        source.talker = o.output_talker;
                        sink->put(nmea::signalk_delta(v, nmea::iso8601_utc(*t), source) + "\n");
                    }
                }
            }
            if (monitor.counts().observations > state_seen) append_state();
            if (!o.observations.empty() && monitor.counts().observations > observations_seen) {
                observations_seen = monitor.counts().observations;
                if (const auto& last = monitor.observations(); !last.empty())
                    observations_buffer.append(monitor_observation_json(last.back())).append("\n");
            }
            periodic(*t);
            if (tty && sstats.lines % 200000 == 0) std::fprintf(stderr, "\r%llu lines", static_cast<unsigned long long>(sstats.lines));
            return true;
        });
    } catch (...) {
        ::sigaction(SIGINT, &old_int, nullptr);
        ::sigaction(SIGTERM, &old_term, nullptr);
        throw;
    }
    ::sigaction(SIGINT, &old_int, nullptr);
    ::sigaction(SIGTERM, &old_term, nullptr);
    if (tty) std::fprintf(stderr, "\r%30s\r", "");
    monitor.flush();
    append_state();  // the pair pending at the end may have closed a window
    const MonitorReport report = monitor.report();

    std::optional<std::int64_t> stored;
    std::string store_note;
    if (o.store && rt) {
        if (!report.last_observation) {
            store_note = "nothing stored: the feed gave no steady observation";
        } else {
            Actualization a = actualization_candidate(report, rt->adjustment.uid);
            a.compass_id = rt->compass.id;
            if (a.date.empty()) a.date = iso_date_from_days(today_days());
            a.deviation_source = fmt::format("NMEA monitor ({})", to_string(spec));
            Record::Transaction tx(*rt->record);
            stored = rt->record->add_actualization(a);
            tx.commit();
        }
    }
    if (sink) sink->finish();
    if (!o.observations.empty()) write_output(o.observations, observations_buffer);

    if (o.json) {
        ordered_json j = ordered_json::parse(monitor_report_json(report));
        j["feed"] = feed_json(pstats, sstats, untimed, spec);
        if (stored) j["stored_actualization"] = *stored;
        if (resumed) j["state"] = ordered_json::parse(monitor_state_json(*resumed));
        report_out << j.dump(2) << "\n";
    } else {
        report_out << monitor_report_text(report) << feed_text(pstats, sstats, untimed);
        if (resumed) report_out << monitor_state_text(*resumed);
        if (stored) report_out << fmt::format("stored in the record as actualization {}\n", *stored);
        if (!store_note.empty()) report_out << store_note << "\n";
    }
    report_out << std::flush;
    return exit_ok;
}

}  // namespace

Runner add_nmea(CLI::App& app) {
    auto o = std::make_shared<NmeaCliOptions>();
    CLI::App* cmd = app.add_subcommand("nmea", "live deviation monitoring from the bridge's NMEA 0183 feed");
    cmd->add_option("source", o->source,
                    "a log file (plain or gzip, with or without time stamps), - (standard input), "
                    "udp://[ADDRESS]:PORT (listen; 10110 by default) or tcp://HOST:PORT")
        ->required();
    o->table.add_to(*cmd, true);  // a table is needed (or --vessel, --record): no ideal-compass default
    cmd->get_option("--record")
        ->description("the compass record (an SQLite file; the table from its vessel's latest full adjustment, "
                      "--vessel when it holds several), or instead of --coefficients/--lambda the JSON of "
                      "binnacle analyze --json");
    auto* vessel = cmd->add_option("--vessel", o->vessel, "the table from this vessel's latest full adjustment in the record");
    cmd->add_option("--compass", o->compass, "with --vessel: the compass (default: the standard one)")->needs(vessel);
    add_db_option(cmd, o->db);
    cmd->add_flag("--store", o->store, "with --vessel: keep the single-course estimate as an actualization in the record");
    cmd->add_option("--variation", o->variation,
                    "WMM (the World Magnetic Model at the GNSS position, the default), hdg (the HDG sentence's), or "
                    "a value such as 6.9E")
        ->capture_default_str();
    cmd->add_option("--data-dir", o->data_dir, "the directory of the WMM files")->check(names_file());
    cmd->add_option("--gyro-error", o->gyro_error, "the gyro's known error: 0.5 high, 1L, 0.3E, -0.5");
    cmd->add_option("--compass-talker", o->compass_talker, "use only this talker's HDG/HDM as the compass (e.g. HC)");
    cmd->add_option("--true-talker", o->true_talker, "use only this talker's HDT/THS as the true heading (e.g. HE)");
    cmd->add_flag("--hdm-uncorrected", o->hdm_uncorrected, "the compass sends its uncorrected heading as HDM");
    cmd->add_option("--magnetometer-unit", o->magnetometer_unit_nT,
                    "nT per unit of the XDR magnetometer's MAGX/MAGY (1 for nT, 100 for milligauss as the HMR3000 "
                    "sends): its H_k/H lets one course fix both B and C")
        ->check(finite_range(1e-6, 1e6))
        ->capture_default_str();
    cmd->add_option("--hk-ratio-sd", o->hk_ratio_sd, "relative standard error of one window's H_k/H from the magnetometer")
        ->check(finite_range(1e-4, 1.0))
        ->capture_default_str();
    cmd->add_flag("--no-magnetometer", o->no_magnetometer, "ignore XDR magnetometer readings (the λ-free estimate only)");
    cmd->add_option("--window", o->window_s, "seconds averaged into one observation")->check(finite_range(5, 3600))->capture_default_str();
    cmd->add_option("--max-rot", o->max_rot, "steady: |rate of turn| at most, °/min")->check(finite_range(0.1, 100))->capture_default_str();
    cmd->add_option("--max-heading-sd", o->max_heading_sd, "steady: standard deviation of the heading at most, °")
        ->check(finite_range(0.05, 20))
        ->capture_default_str();
    cmd->add_option("--min-speed", o->min_speed, "steady: speed over ground at least, kn (0: not tested)")
        ->check(finite_range(0, 50))
        ->capture_default_str();
    cmd->add_option("--bin", o->bin_deg, "compass-course bin width, ° (divides 360)")->check(finite_range(1, 90))->capture_default_str();
    cmd->add_option("--half-life-days", o->half_life_days, "old observations fade with this half-life, days of feed time (0: never)")
        ->check(finite_range(0, 3650))
        ->capture_default_str();
    cmd->add_option("--drift-limit", o->drift_limit, "alarm: the deviation drifts from the table by more, °")
        ->check(finite_range(0.1, 30))
        ->capture_default_str();
    cmd->add_option("--limit", o->limit, "alarm: the deviation exceeds the Register's limit, °")->check(finite_range(0.1, 30))->capture_default_str();
    cmd->add_option("--coefficient-limit", o->coefficient_limit, "alarm: B or C moved by more, °")
        ->check(finite_range(0.1, 30))
        ->capture_default_str();
    cmd->add_option("--min-observations", o->min_observations, "observations before any alarm or recommendation")
        ->check(CLI::Range(1, 100000))
        ->capture_default_str();
    cmd->add_option("--circle-window", o->circle_window_min,
                    "no gyro (no HDT/THS): the velocity circle fits the steady legs that ended within this many "
                    "minutes of the latest")
        ->check(finite_range(10, 10080))
        ->capture_default_str();
    cmd->add_option("--output", o->output,
                    "the corrected heading out: - (standard output; the report then goes to stderr), FILE, "
                    "udp://HOST:PORT, or none (default: not sent)")->check(names_file());
    cmd->add_option("--output-format", o->output_format, "nmea (HDG with deviation and variation, and HDT) or signalk (deltas)")
        ->capture_default_str();
    cmd->add_option("--output-talker", o->output_talker, "the talker of the sentences sent (and of the Signal K deltas' source)")->capture_default_str();
    cmd->add_option("--observations", o->observations, "write every steady observation to FILE as JSON Lines")->check(names_file());
    cmd->add_option("--state", o->state,
                    "keep the monitor's state in FILE (JSON Lines, each observation forced to disk as it closes) and "
                    "resume from it: a restart after a crash or kill -9 keeps the observations of the last run; a "
                    "state of another adjustment or table is moved aside to FILE.superseded-TIME")
        ->check(names_file());
    cmd->add_option("--report-every", o->report_every_s, "also print the report every N seconds of feed time")
        ->check(finite_range(0, 1e7));
    cmd->add_option("--duration", o->duration_s, "streams (UDP, TCP, a pipe on standard input): stop after N seconds")->check(finite_range(0, 1e9));
    cmd->add_option("--idle-timeout", o->idle_timeout_s, "streams (UDP, TCP, a pipe on standard input): stop after N seconds without input")->check(finite_range(0, 1e9));
    cmd->add_flag("--strict-length", o->strict_length,
                  "refuse sentences longer than the standard's 82 characters (default: up to 164, those over 82 "
                  "counted as over_82)");
    cmd->add_flag("--json", o->json, "the report as JSON");
    describe(*cmd,
             "  binnacle nmea voyage.nmea.gz --coefficients 0.3,1.0,-1.1,1.3,0.4 --lambda 0.92\n"
             "  binnacle nmea voyage.nmea --record ~/.local/share/binnacle/binnacle.db --json   # its one vessel\n"
             "  binnacle nmea bridge.nmea --coefficients 0.3,1.0,-1.1,1.3,0.4 --lambda 0.92 --strict-length   # 82 characters at most\n"
             "  binnacle nmea udp://:10110 --vessel 9074729 --output udp://192.168.1.255:10111 --report-every 600\n"
             "  binnacle nmea udp://:10110 --vessel 9074729 --store --state /var/lib/binnacle/monitor-state.jsonl   "
             "# resumes after a restart\n"
             "  binnacle simulate --nmea examples/voyage.json | binnacle nmea - --coefficients 0.3,1.0,-1.1,1.3,0.4 "
             "--lambda 0.92 --json\n"
             "  nc 192.168.1.10 10110 | binnacle nmea - --vessel 9074729 --output - --idle-timeout 30   # each line as it comes\n"
             "  binnacle simulate --nmea examples/voyage_gnss_swing.json | binnacle nmea - --coefficients "
             "0.3,1.0,-1.1,1.3,0.4 --lambda 0.92 --circle-window 90   # no gyro: the velocity circle\n"
             "Stop a stream with Ctrl-C: the report follows. Malformed lines are counted, never fatal.");
    return [o] { return run_nmea(*o); };
}

}  // namespace binnacle::cli
