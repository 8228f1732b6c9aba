// binnacle observe: deviation on the present course from a real source -- the sun (time-azimuth or
// amplitude), a leading line, a bearing of a charted object or an AIS target, a gyro, a GNSS heading,
// the course over ground -- printed as a swing-file line (the CSV that `analyze` reads and `actualize
// --observation` takes), appended to a swing file, or as JSON with its standard error.
// docs/observations.md.
#include <chrono>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>

#include <fmt/format.h>

#include "binnacle/core/angle.hpp"
#include "binnacle/core/calendar.hpp"
#include "binnacle/sea/known_current.hpp"
#include "binnacle/sea/bearing.hpp"
#include "binnacle/sea/field_uncertainty.hpp"
#include "binnacle/sea/geomagnetism.hpp"
#include "binnacle/sea/heading_reference.hpp"
#include "binnacle/sea/observation.hpp"
#include "binnacle/core/observation.hpp"
#include "binnacle/sea/sun.hpp"
#include "binnacle/core/swing_csv.hpp"
#include "commands.hpp"
#include "variation_input.hpp"

namespace binnacle::cli {

namespace {

using json = nlohmann::ordered_json;

/// Options every observation method shares.
struct Common {
    std::string compass_course, variation, date, data_dir;
    double m_variation = -1;  // < 0: not given
    double hk_ratio = 0;      // 0: not given
    std::string source, note, append, output;
    bool json = false;

    /// `note_default`: what the method writes in the note column when --note is not given, in words.
    void add_to(CLI::App& cmd, bool date_option, const char* note_default) {
        cmd.add_option("--compass-course", compass_course,
                       "the compass course KK steered (read at the lubber line) when observing, e.g. 045")
            ->required();
        cmd.add_option("--variation", variation,
                       "variation: 3W, 2.5E, -1.2, or WMM (WMM2025 at the position and date)")
            ->required();
        cmd.add_option("--m-variation", m_variation,
                       "standard error of the variation, degrees (default: WMM's own figure for WMM, else 0)")
            ->check(finite_range(0.0, 10.0));
        if (date_option)
            cmd.add_option("--date", date, "date for --variation WMM: YYYY-MM-DD or decimal year (default today)");
        cmd.add_option("--data-dir", data_dir, "directory of the WMM files (default: see binnacle field --help)")->check(names_file());
        cmd.add_option("--hk-ratio", hk_ratio, "H_k/H measured on the same course (kept in the line for actualize)")
            ->check(finite_range(0.01, 10.0));
        cmd.add_option("--source", source, "how δ was found, for the line's source column (default: the method)");
        cmd.add_option("--note", note, fmt::format("free text for the line's note column (default: {})", note_default));
        cmd.add_option("--append", append,
                       "append the observation to this swing file (created if absent; checked first, written "
                       "atomically)")->check(names_file());
        cmd.add_flag("--json", json, "print JSON with the standard error instead of the CSV line");
        cmd.add_option("-o,--output", output, "write to this file (atomically) instead of standard output")->check(names_file());
    }
};

double parse_latitude_option(const std::string& text) {
    return with_option("--lat", [&] { return parse_latitude(text); });
}

double parse_course_option(const std::string& text, const char* option) {
    return with_option(option, [&] { return Course::parse(text).degrees(); });
}

/// The variation: as given, or from WMM2025 at `where` and `year` (variation_input.hpp).
ObservationVariation resolve_variation(const Common& c, const std::optional<GeoPosition>& where, double year) {
    const std::optional<double> m = c.m_variation >= 0 ? std::optional<double>(c.m_variation) : std::nullopt;
    return cli::resolve_variation(c.variation, m, where, year, c.data_dir);
}

/// A library call whose errors name the request's time or latitude: named as the options.
template <class F>
auto with_time_and_lat(F&& f) -> decltype(f()) {
    try {
        return f();
    } catch (const InputError& e) {
        if (e.source() == "time") throw InputError(e.reason(), "--time", e.line(), e.field());
        if (e.source() == "latitude") throw InputError(e.reason(), "--lat", e.line(), e.field());
        throw;
    }
}

/// The date for the JSON's "date" key: the --date text when it is YYYY-MM-DD (a decimal year is used for
/// the WMM only), else empty.
std::string iso_date_or_empty(const std::string& date) {
    const bool iso = date.size() == 10 && date[4] == '-' && date[7] == '-' &&
                     std::all_of(date.begin(), date.end(), [](char ch) { return ch == '-' || std::isdigit(static_cast<unsigned char>(ch)); });
    return iso ? date : std::string();
}

double year_of(const Common& c) { return decimal_year_option(c.date); }

/// What every method produces: the library's result, the observation line, and what the command prints.
struct Result {
    ObservationResult r;               ///< the directions, δ, its standard error, the warnings
    Observation obs;                   ///< the swing line
    std::optional<GeoPosition> position;
    std::string when;                  ///< ISO time or date, for the JSON
    json details = json::object();     ///< method-specific
    std::vector<std::string> lines;    ///< method-specific text lines
};

void finish(Result& r, const Common& c) {
    const double kk = parse_course_option(c.compass_course, "--compass-course");
    r.obs = swing_observation(r.r, kk, c.source, c.note,
                              c.hk_ratio > 0 ? std::optional<double>(c.hk_ratio) : std::nullopt);
    for (const std::string* s : {&r.obs.source, &r.obs.note})
        for (unsigned char ch : *s)
            if (ch < 0x20 || ch == 0x7f) throw InputError("control characters are not allowed", "--source/--note");
}

/// A file the command will write: refused up front (exit 2, nothing written anywhere) when it is a
/// directory or its directory does not exist, so that --append and -o never leave one written and the
/// other not for a reason known in advance.
void check_writable(const std::string& path, const char* option) {
    if (path.empty() || path == "-") return;
    namespace fs = std::filesystem;
    std::error_code ec;
    if (fs::is_directory(path, ec)) throw InputError("is a directory, not a file", option);
    const fs::path parent = fs::path(path).has_parent_path() ? fs::path(path).parent_path() : fs::path(".");
    if (!fs::is_directory(parent, ec))
        throw InputError(fmt::format("the directory {} does not exist", parent.string()), option);
}

int emit(const Result& res, const Common& c) {
    const ObservationResult& r = res.r;
    const Observation& obs = res.obs;
    check_writable(c.append, "--append");
    check_writable(c.output, "--output");
    if (!c.append.empty() && c.append == c.output)
        throw InputError("--append and --output name the same file", "--output");
    if (!c.append.empty()) {
        std::string existing;
        std::error_code ec;
        if (std::filesystem::exists(c.append, ec)) existing = read_input(c.append, 16u << 20);
        write_output(c.append, append_to_swing_csv(existing, obs, c.append));
    }
    std::string text;
    if (c.json) {
        json j;
        j["method"] = r.method;
        j["compass_course"] = number_or_null(obs.compass_course_deg);
        j["deviation"] = number_or_null(obs.deviation_deg);
        j["m_deviation"] = number_or_null(obs.m_deviation_deg);
        j["source"] = obs.source;
        j["note"] = obs.note;
        if (obs.has_hk_ratio) j["hk_ratio"] = number_or_null(obs.hk_ratio);
        j[r.reference_name == "true heading" ? "true_heading" : r.reference_name == "true azimuth" ? "true_azimuth"
                                                                                                   : "true_bearing"] =
            number_or_null(r.reference_deg);
        j[r.compass_name == "compass heading" ? "compass_heading" : "compass_bearing"] = number_or_null(r.compass_deg);
        j["compass_error"] = number_or_null(r.compass_error_deg);
        j["variation"] = number_or_null(r.variation.deg);
        j["m_variation"] = number_or_null(r.variation.m_deg);
        j["variation_source"] = r.variation.how;
        if (res.position) {
            j["lat"] = number_or_null(res.position->lat_deg);
            j["lon"] = number_or_null(res.position->lon_deg);
        }
        if (!res.when.empty()) j[res.when.size() > 10 ? "time" : "date"] = res.when;
        j["details"] = res.details;
        j["warnings"] = r.warnings;
        j["csv"] = swing_csv_header(obs) + "\n" + swing_csv_row(obs) + "\n";
        if (!c.append.empty()) j["appended_to"] = c.append;
        text = j.dump(2) + "\n";
    } else {
        text += fmt::format("# {}: {} {}, {} {}, compass error {}\n", r.method, r.reference_name,
                            format_course(Course::from_degrees(r.reference_deg), 2), r.compass_name,
                            format_course(Course::from_degrees(r.compass_deg), 1),
                            format_correction(Correction::from_degrees(r.compass_error_deg), 2));
        for (const auto& l : res.lines) text += "# " + l + "\n";
        text += fmt::format("# variation {} ({}), standard error {}°\n",
                            format_correction(Correction::from_degrees(r.variation.deg), 2), r.variation.how,
                            format_number(r.variation.m_deg, 2));
        text += fmt::format("# deviation {} on compass course {}, standard error {}°\n",
                            format_correction(Correction::from_degrees(obs.deviation_deg), 2),
                            format_course(Course::from_degrees(obs.compass_course_deg), 1),
                            format_number(obs.m_deviation_deg, 2));
        if (!c.append.empty()) text += "# appended to " + c.append + "\n";
        text += swing_csv_header(obs) + "\n" + swing_csv_row(obs) + "\n";
    }
    write_output(c.output, text);
    // After everything is written: a refused command prints its one error line and nothing else.
    for (const auto& w : r.warnings) std::cerr << "binnacle: warning: " << w << '\n';
    return exit_ok;
}

// ---------------------------------------------------------------------------------------------------- sun

struct ObserveSunOptions {
    Common c;
    std::string lat, lon, time, compass_bearing;
    double m_bearing = 0.5, m_time = 1.0, m_tilt = 0.5;
};

Runner add_observe_sun(CLI::App& parent) {
    auto o = std::make_shared<ObserveSunOptions>();
    CLI::App* cmd = parent.add_subcommand(
        "sun", "deviation from a compass bearing of the sun at a known UTC time (time-azimuth method, ERFA)");
    cmd->add_option("--lat", o->lat, "latitude: 54.5, 54°30'N, \"33 52 S\"")->required();
    cmd->add_option("--lon", o->lon, "longitude: 18.67, 18°40'E, \"70 30 W\"")->required();
    cmd->add_option("--time", o->time, "UTC time of the bearing, e.g. 2026-06-21T10:00:00Z")->required();
    cmd->add_option("--compass-bearing", o->compass_bearing, "compass bearing of the sun's centre, e.g. 121.5")
        ->required();
    cmd->add_option("--m-bearing", o->m_bearing, "standard error of taking the bearing, degrees (default 0.5)")
        ->check(finite_range(0.0, 10.0));
    cmd->add_option("--m-time", o->m_time, "standard error of the time, seconds (default 1)")
        ->check(finite_range(0.0, 3600.0));
    cmd->add_option("--m-tilt", o->m_tilt,
                    "standard error of the azimuth circle's level, degrees: adds m·tan(altitude) (default 0.5)")
        ->check(finite_range(0.0, 10.0));
    o->c.add_to(*cmd, false, "the method, the time and the position");
    describe(*cmd,
             "  binnacle observe sun --lat 54°30'N --lon 18°40'E --time 2026-06-21T05:10:00Z \\\n"
             "      --compass-bearing 071.5 --compass-course 045 --variation WMM\n"
             "  binnacle observe sun --lat 50N --lon 5W --time 2026-03-20T09:12:30Z --compass-bearing 121 \\\n"
             "      --compass-course 300 --variation 2W --json\n"
             "  binnacle observe sun ... --append swing.csv      # one line of a swing at sea\n");
    return [o]() {
        Result r;
        SunObservationRequest q;
        q.position = GeoPosition{parse_latitude_option(o->lat), 0};
        q.position.lon_deg = wrap_180(with_option("--lon", [&] { return parse_longitude(o->lon); }));
        q.time = with_option("--time", [&] { return parse_utc_time(o->time); });
        q.compass_bearing_deg = parse_course_option(o->compass_bearing, "--compass-bearing");
        const UtcTime& t = q.time;
        const std::string date = fmt::format("{:04d}-{:02d}-{:02d}", t.year, t.month, t.day);
        const double year = with_option("--time", [&] { return decimal_year_from_date(date); }) +
                            (t.hour + t.minute / 60.0 + t.second / 3600.0) / 24.0 / 365.25;
        q.variation = resolve_variation(o->c, q.position, year);
        q.m_bearing_deg = o->m_bearing;
        q.m_time_s = o->m_time;
        q.m_tilt_deg = o->m_tilt;
        const SunObservationResult s = with_time_and_lat([&] { return observe_sun(q); });
        r.r = s.result;
        r.position = q.position;
        r.when = s.when;
        r.details = {{"altitude", s.sun.altitude},
                     {"altitude_refracted", s.sun.altitude_refracted},
                     {"declination", s.sun.declination},
                     {"azimuth_rate", s.sun.azimuth_rate},
                     {"timing_sensitivity", s.timing_sensitivity},
                     {"m_bearing", o->m_bearing},
                     {"m_timing", s.m_timing_deg},
                     {"m_tilt", s.m_tilt_deg}};
        r.lines.push_back(fmt::format("sun's altitude {}° (observed {}°), azimuth moving {}°/min: {}° per second of "
                                      "timing error",
                                      format_number(s.sun.altitude, 2), format_number(s.sun.altitude_refracted, 2),
                                      format_number(s.sun.azimuth_rate * 60, 3, true),
                                      format_number(s.timing_sensitivity, 4)));
        r.lines.push_back(fmt::format("standard error: bearing {}°, timing {}° ({} s), level {}°", format_number(o->m_bearing, 2),
                                      format_number(s.m_timing_deg, 3), format_number(o->m_time, 1),
                                      format_number(s.m_tilt_deg, 2)));
        finish(r, o->c);
        return emit(r, o->c);
    };
}

// ---------------------------------------------------------------------------------------------- amplitude

struct AmplitudeOptions {
    Common c;
    std::string lat, lon, time, compass_bearing;
    bool rising = false, setting = false;
    double m_bearing = 0.5, m_altitude = 0.15;
};

Runner add_observe_amplitude(CLI::App& parent) {
    auto o = std::make_shared<AmplitudeOptions>();
    CLI::App* cmd = parent.add_subcommand(
        "amplitude",
        "deviation from a compass bearing of the sun at its theoretical rising or setting (the amplitude)");
    cmd->add_option("--lat", o->lat, "latitude: 54.5, 54°30'N")->required();
    cmd->add_option("--lon", o->lon, "longitude (for the declination's date and WMM): 18.67, 18°40'E")->required();
    cmd->add_option("--time", o->time,
                    "UTC time of the bearing, to within an hour (the declination), e.g. 2026-06-21T02:30Z")
        ->required();
    cmd->add_option("--compass-bearing", o->compass_bearing,
                    "compass bearing of the sun when its centre is at true altitude 0 (lower limb about half a "
                    "diameter above the visible horizon)")
        ->required();
    auto* ri = cmd->add_flag("--rising", o->rising, "the sun is rising (default: from the time)");
    cmd->add_flag("--setting", o->setting, "the sun is setting")->excludes(ri);
    cmd->add_option("--m-bearing", o->m_bearing, "standard error of the bearing, degrees (default 0.5)")
        ->check(finite_range(0.0, 10.0));
    cmd->add_option("--m-altitude", o->m_altitude,
                    "standard error of judging the theoretical moment (refraction), degrees of altitude (default "
                    "0.15)")
        ->check(finite_range(0.0, 5.0));
    o->c.add_to(*cmd, false, "the method, the date and the position");
    describe(*cmd,
             "  binnacle observe amplitude --lat 54°30'N --lon 18°40'E --time 2026-06-21T02:30Z \\\n"
             "      --compass-bearing 047 --compass-course 045 --variation WMM\n");
    return [o]() {
        Result r;
        AmplitudeObservationRequest q;
        q.position = GeoPosition{parse_latitude_option(o->lat), 0};
        q.position.lon_deg = wrap_180(with_option("--lon", [&] { return parse_longitude(o->lon); }));
        q.time = with_option("--time", [&] { return parse_utc_time(o->time); });
        q.compass_bearing_deg = parse_course_option(o->compass_bearing, "--compass-bearing");
        if (o->rising || o->setting) q.rising = o->rising;
        const UtcTime& t = q.time;
        const std::string date = fmt::format("{:04d}-{:02d}-{:02d}", t.year, t.month, t.day);
        const double year = with_option("--time", [&] { return decimal_year_from_date(date); });
        q.variation = resolve_variation(o->c, q.position, year);
        q.m_bearing_deg = o->m_bearing;
        q.m_altitude_deg = o->m_altitude;
        const AmplitudeObservationResult a = with_time_and_lat([&] { return observe_amplitude(q); });
        r.r = a.result;
        r.position = q.position;
        r.when = a.when;
        const bool rising = a.amplitude.rising;
        r.details = {{"rising", rising},
                     {"amplitude", a.amplitude.amplitude},
                     {"declination", a.sun.declination},
                     {"m_amplitude", a.m_amplitude_deg}};
        r.lines.push_back(fmt::format("theoretical {}: amplitude {}{} {}°, declination {}°", rising ? "rising" : "setting",
                                      rising ? "E" : "W", a.amplitude.amplitude >= 0 ? "N" : "S",
                                      format_number(std::fabs(a.amplitude.amplitude), 2),
                                      format_number(a.sun.declination, 2, true)));
        r.lines.push_back(fmt::format("standard error: bearing {}°, moment (refraction) {}°", format_number(o->m_bearing, 2),
                                      format_number(a.m_amplitude_deg, 2)));
        finish(r, o->c);
        return emit(r, o->c);
    };
}

// ----------------------------------------------------------------------------------- leading line, bearing

struct BearingOptions {
    Common c;
    std::string front, rear, object, ais, lat, lon, compass_bearing, line_bearing;
    double m_line_bearing = 0.05;
    BearingErrors errors;
    bool object_position_given = false;
};

/// `object_default`: the method's own default for --m-object-position, in words.
void add_bearing_errors(CLI::App& cmd, BearingOptions& o, bool own_position, const char* object_default) {
    cmd.add_option("--m-bearing", o.errors.compass_bearing_deg, "standard error of taking the bearing, degrees (default 0.5)")
        ->check(finite_range(0.0, 10.0));
    if (own_position)
        cmd.add_option("--m-own-position", o.errors.own_position_m, "standard error of own position, m (default 10)")
            ->check(finite_range(0.0, 100000.0));
    cmd.add_option("--m-object-position", o.errors.object_position_m,
                   fmt::format("standard error of the charted position(s), m (default {})", object_default))
        ->check(finite_range(0.0, 100000.0))
        ->each([&o](const std::string&) { o.object_position_given = true; });
}

Runner add_observe_leading_line(CLI::App& parent) {
    auto o = std::make_shared<BearingOptions>();
    CLI::App* cmd = parent.add_subcommand(
        "leading-line", "deviation from a compass bearing of two charted marks in transit (no position needed)");
    auto* fr = cmd->add_option("--front", o->front, "the front (nearer) mark: LAT,LON, e.g. 54°24.30'N,18°40.10'E");
    auto* re = cmd->add_option("--rear", o->rear, "the rear mark: LAT,LON");
    auto* lb = cmd->add_option("--line-bearing", o->line_bearing,
                               "instead of the marks: the line's true bearing as the chart prints it (towards the "
                               "marks), e.g. 236.5");
    lb->excludes(fr)->excludes(re);
    cmd->add_option("--m-line-bearing", o->m_line_bearing,
                    "with --line-bearing: its standard error, degrees (default 0.05, a bearing printed to 0.1°)")
        ->check(finite_range(0.0, 5.0));
    cmd->add_option("--compass-bearing", o->compass_bearing, "compass bearing of the marks in line, e.g. 237.5")
        ->required();
    cmd->add_option("--lat", o->lat, "own latitude (optional: the line's direction at the ship, and a check)");
    cmd->add_option("--lon", o->lon, "own longitude (with --lat)");
    add_bearing_errors(*cmd, *o, true, "2, surveyed marks");
    o->c.add_to(*cmd, true, "the line's bearing, or its marks' positions");
    describe(*cmd,
             "  binnacle observe leading-line --front 54°24.30'N,18°40.10'E --rear 54°23.95'N,18°39.20'E \\\n"
             "      --compass-bearing 238.5 --compass-course 238 --variation 6.9E\n"
             "  binnacle observe leading-line --front 54.405,18.6683 --rear 54.3992,18.6533 --compass-bearing 238.5 \\\n"
             "      --compass-course 238 --variation WMM --date 2026-05-01 --append swing.csv\n"
             "  binnacle observe leading-line --line-bearing 236.5 --compass-bearing 238.5 --compass-course 238 \\\n"
             "      --variation 6.9E\n"
             "The marks' positions have a standard error of 2 m unless --m-object-position says otherwise.\n");
    return [o]() {
        Result r;
        LeadingLineObservationRequest q;
        if (o->lat.empty() != o->lon.empty())
            throw InputError("give both --lat and --lon, or neither", o->lat.empty() ? "--lon" : "--lat");
        if (!o->lat.empty()) {
            GeoPosition p{parse_latitude_option(o->lat), 0};
            p.lon_deg = wrap_180(with_option("--lon", [&] { return parse_longitude(o->lon); }));
            q.own = p;
        }
        q.m_bearing_deg = o->errors.compass_bearing_deg;
        q.m_own_position_m = o->errors.own_position_m;
        if (o->object_position_given) q.m_object_position_m = o->errors.object_position_m;
        q.compass_bearing_deg = parse_course_option(o->compass_bearing, "--compass-bearing");
        r.position = q.own;
        r.when = iso_date_or_empty(o->c.date);
        if (!o->line_bearing.empty()) {
            q.line_bearing_deg = parse_course_option(o->line_bearing, "--line-bearing");
            q.m_line_bearing_deg = o->m_line_bearing;
            q.variation = resolve_variation(o->c, q.own, year_of(o->c));
            const LeadingLineObservationResult l = observe_leading_line(q);
            r.r = l.result;
            r.details = {{"line_bearing", *q.line_bearing_deg},
                         {"m_true_bearing", l.m_true_bearing_deg},
                         {"m_bearing", l.errors.compass_bearing_deg}};
            r.lines.push_back(fmt::format("the chart's leading line {}, good to {}°",
                                          format_course(Course::from_degrees(*q.line_bearing_deg), 1),
                                          format_number(l.m_true_bearing_deg, 2)));
            finish(r, o->c);
            return emit(r, o->c);
        }
        if (o->front.empty() || o->rear.empty())
            throw InputError("give the marks (--front and --rear) or the chart's --line-bearing",
                             o->front.empty() ? "--front" : "--rear");
        q.front = parse_position(o->front, "--front");
        q.rear = parse_position(o->rear, "--rear");
        q.variation = resolve_variation(o->c, q.own ? q.own : q.front, year_of(o->c));
        const LeadingLineObservationResult l = observe_leading_line(q);
        r.r = l.result;
        r.details = {{"m_true_bearing", l.m_true_bearing_deg}, {"m_bearing", l.errors.compass_bearing_deg}};
        const double to_front_m = l.marks ? l.marks->distance_m : 0.0;
        if (to_front_m > 0) r.details["distance_to_front_m"] = to_front_m;
        r.details["mark_separation_m"] = l.mark_separation_m;
        r.lines.push_back(fmt::format("marks {} m apart; the line's direction good to {}°{}",
                                      format_number(l.mark_separation_m, 0), format_number(l.m_true_bearing_deg, 3),
                                      to_front_m > 0 ? fmt::format(", front mark {} m away", format_number(to_front_m, 0))
                                                     : std::string()));
        finish(r, o->c);
        return emit(r, o->c);
    };
}

Runner add_observe_bearing(CLI::App& parent) {
    auto o = std::make_shared<BearingOptions>();
    CLI::App* cmd = parent.add_subcommand(
        "bearing", "deviation from a compass bearing of a charted object or an AIS target, from own position");
    cmd->add_option("--lat", o->lat, "own latitude: 54.5, 54°30'N")->required();
    cmd->add_option("--lon", o->lon, "own longitude: 18.67, 18°40'E")->required();
    auto* obj = cmd->add_option("--object", o->object, "the charted object's position: LAT,LON");
    auto* ais = cmd->add_option("--ais", o->ais, "an AIS target's reported position at the moment of the bearing: LAT,LON");
    obj->excludes(ais);
    cmd->add_option("--compass-bearing", o->compass_bearing, "compass bearing of the object, e.g. 123.5")->required();
    add_bearing_errors(*cmd, *o, true, "5; 20 for an AIS target");
    o->c.add_to(*cmd, true, "the object's position and your own");
    describe(*cmd,
             "  binnacle observe bearing --lat 54°28.0'N --lon 18°42.0'E --object 54°24.3'N,18°40.1'E \\\n"
             "      --compass-bearing 198 --compass-course 270 --variation WMM\n"
             "  binnacle observe bearing --lat 54.5 --lon 18.7 --ais 54.52,18.78 --compass-bearing 064 \\\n"
             "      --compass-course 010 --variation 6.9E --json\n");
    return [o]() {
        Result r;
        if (o->object.empty() == o->ais.empty()) throw InputError("give --object or --ais (one of them)", "--object");
        BearingObservationRequest q;
        q.ais = !o->ais.empty();
        q.own = GeoPosition{parse_latitude_option(o->lat), 0};
        q.own.lon_deg = wrap_180(with_option("--lon", [&] { return parse_longitude(o->lon); }));
        q.target = q.ais ? parse_position(o->ais, "--ais") : parse_position(o->object, "--object");
        q.m_bearing_deg = o->errors.compass_bearing_deg;
        q.m_own_position_m = o->errors.own_position_m;
        if (o->object_position_given) q.m_object_position_m = o->errors.object_position_m;
        q.compass_bearing_deg = parse_course_option(o->compass_bearing, "--compass-bearing");
        q.variation = resolve_variation(o->c, q.own, year_of(o->c));
        const BearingObservationResult b = observe_bearing(q);
        r.r = b.result;
        r.position = q.own;
        r.when = iso_date_or_empty(o->c.date);
        r.details = {{"target", q.ais ? "AIS" : "charted object"},
                     {"distance_m", b.bearing.distance_m},
                     {"m_true_bearing", b.bearing.m_true_bearing_deg},
                     {"m_bearing", b.errors.compass_bearing_deg}};
        r.lines.push_back(fmt::format("{} {} m away; its true bearing good to {}° (positions ±{} m and ±{} m)",
                                      q.ais ? "AIS target" : "object", format_number(b.bearing.distance_m, 0),
                                      format_number(b.bearing.m_true_bearing_deg, 3),
                                      format_number(b.errors.own_position_m, 0),
                                      format_number(b.errors.object_position_m, 0)));
        finish(r, o->c);
        return emit(r, o->c);
    };
}

// ------------------------------------------------------------------------------------- heading references

struct HeadingOptions {
    Common c;
    std::string lat, lon, reference, gyro_error = "0";
    double m_compass = 0.5, m_reference = -1, sog = -1, min_speed = 4, drift = 1.0, sog_noise = 0.1;
    std::string current, current_from, time;
    double leeway = 0.5, max_current_age = 3.0, max_current_distance = 10.0;
};

std::optional<GeoPosition> optional_position(const HeadingOptions& o) { return cli::optional_position(o.lat, o.lon); }

enum class HeadingKind { gyro, gnss, cog };

Runner add_observe_heading(CLI::App& parent, HeadingKind kind) {
    auto o = std::make_shared<HeadingOptions>();
    const char* name = kind == HeadingKind::gyro ? "gyro" : kind == HeadingKind::gnss ? "gnss" : "cog";
    const char* help = kind == HeadingKind::gyro
                           ? "deviation from the gyro heading (with its known error) read with the compass heading"
                       : kind == HeadingKind::gnss
                           ? "deviation from a GNSS (dual-antenna) true heading read with the compass heading"
                           : "deviation from the course over ground (only at speed, without current or leeway: a "
                             "larger uncertainty)";
    CLI::App* cmd = parent.add_subcommand(name, help);
    if (kind == HeadingKind::gyro) {
        cmd->add_option("--gyro-heading", o->reference, "the gyro heading, e.g. 047.5")->required();
        cmd->add_option("--gyro-error", o->gyro_error, "the known gyro error: 0.5 high, 1L, 0.5E, -0.3 (default 0)");
    } else if (kind == HeadingKind::gnss) {
        cmd->add_option("--gnss-heading", o->reference, "the GNSS true heading, e.g. 047.5")->required();
    } else {
        cmd->add_option("--cog", o->reference, "the course over ground, e.g. 047.5")->required();
        cmd->add_option("--sog", o->sog, "the speed over ground, knots (at least --min-speed)")->required();
        cmd->add_option("--min-speed", o->min_speed, "refuse below this speed, knots (default 4)")
            ->check(finite_range(0.5, 50.0));
        cmd->add_option("--m-drift", o->drift, "standard error allowed for current and leeway, degrees (default 1)")
            ->check(finite_range(0.0, 30.0));
        cmd->add_option("--sog-noise", o->sog_noise, "GNSS velocity noise, knots (default 0.1)")
            ->check(finite_range(0.0, 10.0));
        auto* from = cmd->add_option("--current-from", o->current_from,
                                     "take the current out of the COG: the last velocity-circle fit, the JSON of "
                                     "binnacle swing gnss --json (refused when older than --max-current-age or further "
                                     "than --max-current-distance); - for stdin")
                         ->check(names_file());
        cmd->add_option("--current", o->current,
                        "take this current out of the COG: SET,DRIFT[,SD], where it sets (degrees true), its drift and "
                        "the drift's standard error in knots (default 0.2), e.g. 070,0.8,0.1")
            ->excludes(from);
        cmd->add_option("--time", o->time,
                        "when the COG was read, ISO 8601 UTC, e.g. 2026-12-22T10:00:00Z (default now): the fit's age "
                        "is reckoned from it");
        cmd->add_option("--max-current-age", o->max_current_age,
                        "hours a velocity-circle fit stays the present current (default 3)")
            ->check(finite_range(0.01, 1000.0));
        cmd->add_option("--max-current-distance", o->max_current_distance,
                        "nautical miles a velocity-circle fit stays the current here (default 10; checked when "
                        "--lat/--lon are given)")
            ->check(finite_range(0.01, 10000.0));
        cmd->add_option("--m-leeway", o->leeway,
                        "standard error allowed for the leeway once the current is taken out, degrees (default 0.5)")
            ->check(finite_range(0.0, 30.0));
    }
    cmd->add_option("--m-compass", o->m_compass, "standard error of reading the compass heading, degrees (default 0.5)")
        ->check(finite_range(0.0, 10.0));
    if (kind != HeadingKind::cog)
        cmd->add_option("--m-reference", o->m_reference,
                        kind == HeadingKind::gyro ? "standard error of the corrected gyro heading, degrees (default 0.3)"
                                                  : "standard error of the GNSS heading, degrees (default 0.2)")
            ->check(finite_range(0.0, 10.0));
    cmd->add_option("--lat", o->lat, "latitude (needed for --variation WMM)");
    cmd->add_option("--lon", o->lon, "longitude (needed for --variation WMM)");
    o->c.add_to(*cmd, true, "the method, and --date when given");
    describe(*cmd, kind == HeadingKind::gyro
                       ? "  binnacle observe gyro --gyro-heading 047.5 --gyro-error \"0.5 high\" --compass-course 045 \\\n"
                         "      --variation WMM --lat 54.5 --lon 18.7 --date 2026-05-01\n"
                   : kind == HeadingKind::gnss
                       ? "  binnacle observe gnss --gnss-heading 047.2 --compass-course 045 --variation 6.9E --json\n"
                       : "  binnacle observe cog --cog 048 --sog 12.5 --compass-course 045 --variation 6.9E\n"
                         "  binnacle swing gnss legs.csv --variation 6.9E --time 2026-12-22T09:30:00Z --json > circle.json\n"
                         "  binnacle observe cog --cog 052 --sog 6.1 --compass-course 045 --variation 6.9E \\\n"
                         "      --current-from circle.json --time 2026-12-22T10:15:00Z\n");
    return [o, kind]() {
        Result r;
        const char* ref_option = kind == HeadingKind::gyro ? "--gyro-heading" : kind == HeadingKind::gnss ? "--gnss-heading" : "--cog";
        HeadingObservationRequest q;
        q.kind = kind == HeadingKind::gyro ? HeadingReferenceKind::gyro
                 : kind == HeadingKind::gnss ? HeadingReferenceKind::gnss
                                             : HeadingReferenceKind::cog;
        q.reference_deg = parse_course_option(o->reference, ref_option);
        q.compass_heading_deg = parse_course_option(o->c.compass_course, "--compass-course");
        const std::optional<GeoPosition> pos = optional_position(*o);
        q.variation = resolve_variation(o->c, pos, year_of(o->c));
        q.m_compass_deg = o->m_compass;
        if (o->m_reference >= 0) q.m_reference_deg = o->m_reference;
        q.cog.speed_over_ground_kn = o->sog;
        q.cog.min_speed_kn = o->min_speed;
        q.cog.drift_deg = o->drift;
        q.cog.sog_noise_kn = o->sog_noise;
        q.cog.leeway_deg = o->leeway;
        if (!o->current.empty()) q.cog.current = with_option("--current", [&] { return parse_current(o->current); });
        if (!o->current_from.empty()) {
            q.cog.current = read_current_fit_json(read_input(o->current_from), display_name(o->current_from));
            q.current_is_fit = true;
        }
        q.at_unix_s = o->time.empty() ? calendar::now_unix_seconds()
                                      : with_option("--time", [&] { return unix_seconds(parse_utc_time(o->time)); });
        q.position = pos;
        q.current_limits = {o->max_current_age, o->max_current_distance};
        q.date = o->c.date;
        HeadingObservationResult h;
        if (kind == HeadingKind::gyro) {
            q.gyro_error_deg = with_option("--gyro-error", [&] { return parse_gyro_error(o->gyro_error); });
            h = with_option("--gyro-error", [&] { return observe_heading(q); });
        } else {
            h = observe_heading(q);
        }
        const double ref = q.reference_deg;
        if (kind == HeadingKind::gyro) {
            r.details = {{"gyro_heading", ref}, {"gyro_error", q.gyro_error_deg}};
            r.lines.push_back(fmt::format("gyro {} with gyro error {} (true = gyro + error): true heading {}",
                                          format_course(Course::from_degrees(ref), 1),
                                          format_correction(Correction::from_degrees(q.gyro_error_deg), 2),
                                          format_course(Course::from_degrees(h.heading.true_heading_deg), 2)));
        } else if (kind == HeadingKind::gnss) {
            r.details = {{"gnss_heading", ref}};
        } else {
            r.details = {{"cog", ref}, {"sog", o->sog}, {"m_drift", o->drift}, {"sog_noise", o->sog_noise}};
            if (q.cog.current) {
                const KnownCurrent& c = *q.cog.current;
                r.details["current"] = {{"east_kn", c.east_kn}, {"north_kn", c.north_kn}, {"east_sd_kn", c.east_sd_kn},
                                        {"north_sd_kn", c.north_sd_kn}, {"source", c.source}};
                r.details["m_leeway"] = o->leeway;
                r.details.erase("m_drift");
                r.lines.push_back(fmt::format("course over ground {} at {} kn less the current ({}): true heading {}; "
                                              "the leeway goes into the deviation",
                                              format_course(Course::from_degrees(ref), 1), format_number(o->sog, 1),
                                              c.source, format_course(Course::from_degrees(h.heading.true_heading_deg), 2)));
            } else {
                r.lines.push_back(fmt::format("course over ground {} at {} kn stands in for the true heading: current and "
                                              "leeway go straight into the deviation",
                                              format_course(Course::from_degrees(ref), 1), format_number(o->sog, 1)));
            }
        }
        r.r = h.result;
        r.position = pos;
        r.when = iso_date_or_empty(o->c.date);
        r.lines.push_back(fmt::format("standard error: compass {}°, reference {}°",
                                      format_number(h.errors.compass_heading_deg, 2),
                                      format_number(h.errors.reference_deg, 2)));
        finish(r, o->c);
        return emit(r, o->c);
    };
}

}  // namespace

Runner add_observe(CLI::App& app) {
    CLI::App* cmd = app.add_subcommand(
        "observe",
        "deviation on the present course from the sun, a leading line, a bearing, an AIS target, a gyro, GNSS "
        "or the COG: one swing-file line (or JSON with its standard error)");
    cmd->require_subcommand(1);
    std::vector<std::pair<CLI::App*, Runner>> subs;
    auto add = [&](Runner run) { subs.emplace_back(cmd->get_subcommands({}).back(), std::move(run)); };
    add(add_observe_sun(*cmd));
    add(add_observe_amplitude(*cmd));
    add(add_observe_leading_line(*cmd));
    add(add_observe_bearing(*cmd));
    add(add_observe_heading(*cmd, HeadingKind::gyro));
    add(add_observe_heading(*cmd, HeadingKind::gnss));
    add(add_observe_heading(*cmd, HeadingKind::cog));
    describe(*cmd,
             "  binnacle observe sun --lat 54°30'N --lon 18°40'E --time 2026-06-21T05:10:00Z \\\n"
             "      --compass-bearing 071.5 --compass-course 045 --variation WMM\n"
             "  binnacle observe leading-line --front 54.405,18.6683 --rear 54.3992,18.6533 \\\n"
             "      --compass-bearing 238.5 --compass-course 238 --variation 6.9E --json > obs.json\n"
             "  binnacle actualize --observation obs.json --record table.json --hk-ratio 0.951\n"
             "  binnacle observe gyro --gyro-heading 047.5 --gyro-error \"0.5 high\" --compass-course 045 \\\n"
             "      --variation 6.9E --append swing.csv\n"
             "Each method has its own --help. The line printed is a swing file: analyze reads it, actualize "
             "--observation takes it.");
    return [cmd, subs]() {
        for (const auto& [sub, run] : subs)
            if (sub->parsed()) return run();
        throw InputError("name a method: sun, amplitude, leading-line, bearing, gyro, gnss or cog", "observe");
    };
}

}  // namespace binnacle::cli
