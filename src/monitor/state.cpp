// The live monitor's state file: the header, one observation a line, exact numbers; the strict reader that
// forgives only a torn last line; the resume (faded observations dropped, the rest restored, the file
// compacted atomically, another identity's state moved aside) and the durable append (state.hpp).
#include "binnacle/monitor/state.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <sys/stat.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "binnacle/core/angle.hpp"
#include "binnacle/core/error.hpp"
#include "binnacle/core/json_input.hpp"
#include "binnacle/nmea/heading_output.hpp"
#include "binnacle/system/atomic_file.hpp"

namespace binnacle {

namespace {

using json = nlohmann::ordered_json;

/// exact_decimal, and -0 kept as "-0.0" (a JSON "-0" reads back as the integer 0).
std::string num(double v) { return v == 0 && std::signbit(v) ? std::string("-0.0") : exact_decimal(v); }
std::string opt_num(const std::optional<double>& v) { return v ? num(*v) : std::string("null"); }
std::string str(const std::string& s) { return json(s).dump(-1, ' ', false, json::error_handler_t::replace); }

std::optional<VariationSource> variation_source_from(const std::string& s) {
    for (const VariationSource v : {VariationSource::model, VariationSource::hdg_field, VariationSource::fixed})
        if (to_string(v) == s) return v;
    return std::nullopt;
}

/// The reader's field access: each error names the source, the line and the key.
struct Fields {
    const json& j;
    const std::string& source;
    long line;

    [[noreturn]] void fail(const std::string& key, const std::string& reason) const {
        throw InputError(reason, source, line, key);
    }
    const json& at(const char* key) const {
        const auto it = j.find(key);
        if (it == j.end()) fail(key, "missing");
        return *it;
    }
    double number(const char* key) const {
        const json& v = at(key);
        if (!v.is_number()) fail(key, "not a number");
        const double d = v.get<double>();
        if (!std::isfinite(d)) fail(key, "not a finite number");
        return d;
    }
    double number_in(const char* key, double lo, double hi, const char* range) const {
        const double d = number(key);
        if (!(d >= lo && d <= hi)) fail(key, fmt::format("{} is out of range ({})", exact_decimal(d), range));
        return d;
    }
    std::optional<double> optional_number(const char* key) const {
        if (at(key).is_null()) return std::nullopt;
        return number(key);
    }
    std::string text(const char* key) const {
        const json& v = at(key);
        if (!v.is_string()) fail(key, "not a string");
        return v.get<std::string>();
    }
    std::int64_t integer(const char* key) const {
        const json& v = at(key);
        if (!v.is_number_integer()) fail(key, "not an integer");
        return v.get<std::int64_t>();
    }
    void known(std::initializer_list<const char*> keys) const {
        if (const auto u = find_unknown_key(j, keys)) fail(u->key, u->reason);
    }
};

MonitorObservation read_observation(const json& j, const std::string& source, long line) {
    if (!j.is_object()) throw InputError("not a JSON object: not a monitor observation", source, line);
    const Fields f{j, source, line};
    if (const auto u = find_unknown_key(j, {"time", "duration", "samples", "compass_course", "true_heading", "deviation",
                                            "std_error", "sd", "rate_of_turn", "heading_sd", "speed_knots", "latitude",
                                            "longitude", "variation", "variation_source", "hk_ratio", "source"}))
        f.fail(u->key, u->reason);
    MonitorObservation o;
    o.time_s = f.number("time");
    o.duration_s = f.number_in("duration", 0, 1e6, "0 to 1000000 s");
    const std::int64_t samples = f.integer("samples");
    if (samples < 1 || samples > 100000000) f.fail("samples", "out of range (1 to 100000000)");
    o.samples = static_cast<int>(samples);
    o.compass_course_deg = f.number_in("compass_course", 0, 360, "0 to 360°");
    o.true_heading_deg = f.number_in("true_heading", 0, 360, "0 to 360°");
    o.deviation_deg = f.number("deviation");
    if (!(std::abs(o.deviation_deg) < 90)) f.fail("deviation", fmt::format("{} is out of range (within 90°)", exact_decimal(o.deviation_deg)));
    o.std_error_deg = f.number_in("std_error", 0, 180, "0 to 180°");
    o.sd_deg = f.number_in("sd", 0, 180, "0 to 180°");
    o.rate_of_turn_deg_per_min = f.number("rate_of_turn");
    o.heading_sd_deg = f.number_in("heading_sd", 0, 180, "0 to 180°");
    o.speed_knots = f.optional_number("speed_knots");
    o.latitude_deg = f.optional_number("latitude");
    if (o.latitude_deg && !(std::abs(*o.latitude_deg) <= 90)) f.fail("latitude", "out of range (within 90°)");
    o.longitude_deg = f.optional_number("longitude");
    if (o.longitude_deg && !(std::abs(*o.longitude_deg) <= 360)) f.fail("longitude", "out of range (within 360°)");
    o.variation_deg = f.number_in("variation", -180, 180, "within 180°");
    const auto vs = variation_source_from(f.text("variation_source"));
    if (!vs) f.fail("variation_source", "not one of model, hdg_field, fixed");
    o.variation_source = *vs;
    o.hk_ratio = f.optional_number("hk_ratio");
    if (o.hk_ratio && !(*o.hk_ratio > 0)) f.fail("hk_ratio", "not positive");
    o.source = f.text("source");
    return o;
}

MonitorStateIdentity read_header(const json& j, const std::string& source, std::string& created) {
    const long line = 1;
    if (!j.is_object() || !j.contains("format") || !j["format"].is_string() || j["format"].get<std::string>() != monitor_state_format)
        throw InputError(fmt::format("not a binnacle monitor state (the first line has no \"format\": \"{}\")", monitor_state_format),
                         source, line, "format");
    const Fields f{j, source, line};
    f.known({"format", "format_version", "vessel", "compass", "adjustment", "table", "gyro_error", "variation",
             "fixed_variation", "created"});
    const std::int64_t version = f.integer("format_version");
    if (version != monitor_state_format_version)
        f.fail("format_version", fmt::format("version {} is not the {} this binnacle reads", version, monitor_state_format_version));
    MonitorStateIdentity id;
    if (const json& v = f.at("vessel"); !v.is_null()) {
        if (!v.is_object()) f.fail("vessel", "not an object or null");
        const Fields fv{v, source, line};
        if (const auto u = find_unknown_key(v, {"id", "name", "imo"})) f.fail("vessel." + u->key, u->reason);
        try {
            id.vessel_id = fv.integer("id");
            id.vessel_name = fv.text("name");
            id.vessel_imo = fv.text("imo");
        } catch (const InputError& e) {
            f.fail("vessel." + e.field(), e.reason());
        }
    }
    if (const json& c = f.at("compass"); !c.is_null()) {
        if (!c.is_object()) f.fail("compass", "not an object or null");
        const Fields fc{c, source, line};
        if (const auto u = find_unknown_key(c, {"id", "name"})) f.fail("compass." + u->key, u->reason);
        try {
            id.compass_id = fc.integer("id");
            id.compass_name = fc.text("name");
        } catch (const InputError& e) {
            f.fail("compass." + e.field(), e.reason());
        }
    }
    if (const json& a = f.at("adjustment"); !a.is_null()) {
        if (!a.is_object()) f.fail("adjustment", "not an object or null");
        const Fields fa{a, source, line};
        if (const auto u = find_unknown_key(a, {"uid", "date"})) f.fail("adjustment." + u->key, u->reason);
        try {
            id.adjustment_uid = fa.text("uid");
            id.adjustment_date = fa.text("date");
        } catch (const InputError& e) {
            f.fail("adjustment." + e.field(), e.reason());
        }
        if (id.adjustment_uid.empty()) f.fail("adjustment.uid", "empty");
    }
    {
        const json& t = f.at("table");
        if (!t.is_object()) f.fail("table", "not an object");
        const Fields ft{t, source, line};
        if (const auto u = find_unknown_key(t, {"A", "B", "C", "D", "E", "lambda"})) f.fail("table." + u->key, u->reason);
        try {
            id.table.coefficients = {ft.number("A"), ft.number("B"), ft.number("C"), ft.number("D"), ft.number("E")};
            id.table.lambda = ft.number("lambda");
        } catch (const InputError& e) {
            f.fail("table." + e.field(), e.reason());
        }
        if (!(id.table.lambda > 0)) f.fail("table.lambda", "not positive");
    }
    id.gyro_error_deg = f.number_in("gyro_error", -10, 10, "within 10°");
    const auto vs = variation_source_from(f.text("variation"));
    if (!vs) f.fail("variation", "not one of model, hdg_field, fixed");
    id.variation_source = *vs;
    id.fixed_variation_deg = f.number_in("fixed_variation", -180, 180, "within 180°");
    created = f.text("created");
    return id;
}

std::string read_whole(const std::string& path, bool& exists) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        struct stat st{};
        if (::stat(path.c_str(), &st) != 0 && errno == ENOENT) {
            exists = false;
            return {};
        }
        throw std::runtime_error(fmt::format("{}: cannot read the monitor state: {}", path, std::strerror(errno)));
    }
    exists = true;
    std::ostringstream ss;
    ss << in.rdbuf();
    if (in.bad()) throw std::runtime_error(fmt::format("{}: cannot read the monitor state", path));
    return ss.str();
}

std::string stamp(double unix_s) {
    const auto t = static_cast<std::time_t>(std::floor(unix_s));
    std::tm tm{};
    ::gmtime_r(&t, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y%m%dT%H%M%SZ", &tm);
    return buf;
}

std::string why_different(const MonitorStateIdentity& file, const MonitorStateIdentity& now) {
    if (file.adjustment_uid != now.adjustment_uid)
        return fmt::format("it belongs to {}, the monitor now runs on {}", file.describe(), now.describe());
    if (!(file.table.coefficients.A == now.table.coefficients.A && file.table.coefficients.B == now.table.coefficients.B &&
          file.table.coefficients.C == now.table.coefficients.C && file.table.coefficients.D == now.table.coefficients.D &&
          file.table.coefficients.E == now.table.coefficients.E && file.table.lambda == now.table.lambda))
        return fmt::format("it was estimated against another table ({}; now {})", file.describe(), now.describe());
    if (file.gyro_error_deg != now.gyro_error_deg)
        return fmt::format("its observations were made with a gyro error of {}°, now {}°", exact_decimal(file.gyro_error_deg),
                           exact_decimal(now.gyro_error_deg));
    return fmt::format("its observations were made with the variation {} {}, now {} {}", to_string(file.variation_source),
                       exact_decimal(file.fixed_variation_deg), to_string(now.variation_source),
                       exact_decimal(now.fixed_variation_deg));
}

}  // namespace

bool MonitorStateIdentity::same_as(const MonitorStateIdentity& o) const noexcept {
    const Coefficients& a = table.coefficients;
    const Coefficients& b = o.table.coefficients;
    return adjustment_uid == o.adjustment_uid && a.A == b.A && a.B == b.B && a.C == b.C && a.D == b.D && a.E == b.E &&
           table.lambda == o.table.lambda && gyro_error_deg == o.gyro_error_deg && variation_source == o.variation_source &&
           fixed_variation_deg == o.fixed_variation_deg;
}

std::string MonitorStateIdentity::describe() const {
    if (!adjustment_uid.empty()) {
        std::string s = fmt::format("vessel {}", vessel_name.empty() ? "?" : vessel_name);
        if (!vessel_imo.empty()) s += fmt::format(" (IMO {})", vessel_imo);
        if (!compass_name.empty()) s += fmt::format(", compass {}", compass_name);
        s += fmt::format(", adjustment {}", adjustment_uid);
        if (!adjustment_date.empty()) s += fmt::format(" of {}", adjustment_date);
        return s;
    }
    const CoefficientsDeg c = to_degrees(table.coefficients);
    return fmt::format("the table A {:.4f}° B {:.4f}° C {:.4f}° D {:.4f}° E {:.4f}°, lambda {:.4f}", c.A, c.B, c.C, c.D, c.E,
                       table.lambda);
}

MonitorStateIdentity monitor_state_identity(const CompassTable& table, const MonitorOptions& options) {
    MonitorStateIdentity id;
    id.table = table;
    id.gyro_error_deg = options.gyro_error_deg;
    id.variation_source = options.variation_source;
    id.fixed_variation_deg = options.variation_source == VariationSource::fixed ? options.fixed_variation_deg : 0.0;
    return id;
}

MonitorStateIdentity monitor_state_identity(const CompassTable& table, const MonitorOptions& options, const Vessel& vessel,
                                            const Compass& compass, const Adjustment& adjustment) {
    MonitorStateIdentity id = monitor_state_identity(table, options);
    id.vessel_id = vessel.id;
    id.vessel_name = vessel.name;
    id.vessel_imo = vessel.imo;
    id.compass_id = compass.id;
    id.compass_name = compass.name;
    id.adjustment_uid = adjustment.uid;
    id.adjustment_date = adjustment.date;
    return id;
}

namespace {

std::string header_line(const MonitorStateIdentity& id, const std::string& created) {
    std::string s = fmt::format("{{\"format\":\"{}\",\"format_version\":{}", monitor_state_format, monitor_state_format_version);
    s += ",\"vessel\":";
    s += id.vessel_id ? fmt::format("{{\"id\":{},\"name\":{},\"imo\":{}}}", *id.vessel_id, str(id.vessel_name), str(id.vessel_imo))
                      : std::string("null");
    s += ",\"compass\":";
    s += id.compass_id ? fmt::format("{{\"id\":{},\"name\":{}}}", *id.compass_id, str(id.compass_name)) : std::string("null");
    s += ",\"adjustment\":";
    s += !id.adjustment_uid.empty()
             ? fmt::format("{{\"uid\":{},\"date\":{}}}", str(id.adjustment_uid), str(id.adjustment_date))
             : std::string("null");
    const Coefficients& c = id.table.coefficients;
    s += fmt::format(",\"table\":{{\"A\":{},\"B\":{},\"C\":{},\"D\":{},\"E\":{},\"lambda\":{}}}", num(c.A), num(c.B), num(c.C),
                     num(c.D), num(c.E), num(id.table.lambda));
    s += fmt::format(",\"gyro_error\":{},\"variation\":\"{}\",\"fixed_variation\":{},\"created\":{}}}", num(id.gyro_error_deg),
                     to_string(id.variation_source), num(id.fixed_variation_deg), str(created));
    return s;
}

}  // namespace

std::string monitor_state_header(const MonitorStateIdentity& identity, double created_unix_s) {
    return header_line(identity, nmea::iso8601_utc(created_unix_s));
}

std::string monitor_state_line(const MonitorObservation& o) {
    return fmt::format(
        "{{\"time\":{},\"duration\":{},\"samples\":{},\"compass_course\":{},\"true_heading\":{},\"deviation\":{},"
        "\"std_error\":{},\"sd\":{},\"rate_of_turn\":{},\"heading_sd\":{},\"speed_knots\":{},\"latitude\":{},"
        "\"longitude\":{},\"variation\":{},\"variation_source\":\"{}\",\"hk_ratio\":{},\"source\":{}}}",
        num(o.time_s), num(o.duration_s), o.samples, num(o.compass_course_deg), num(o.true_heading_deg), num(o.deviation_deg),
        num(o.std_error_deg), num(o.sd_deg), num(o.rate_of_turn_deg_per_min), num(o.heading_sd_deg), opt_num(o.speed_knots),
        opt_num(o.latitude_deg), opt_num(o.longitude_deg), num(o.variation_deg), to_string(o.variation_source),
        opt_num(o.hk_ratio), str(o.source));
}

namespace {

/// The file's text split: each line without its '\n' (and a '\r' before it), and whether the last ended
/// with a newline.
struct Lines {
    std::vector<std::string> lines;
    bool last_terminated = true;
};

Lines split_lines(const std::string& text) {
    Lines l;
    std::size_t start = 0;
    while (start < text.size()) {
        const std::size_t nl = text.find('\n', start);
        if (nl == std::string::npos) {
            l.lines.push_back(text.substr(start));
            l.last_terminated = false;
            break;
        }
        std::string line = text.substr(start, nl - start);
        if (!line.empty() && line.back() == '\r') line.pop_back();
        l.lines.push_back(std::move(line));
        start = nl + 1;
    }
    return l;
}

MonitorStateFile read_state(const std::string& text, const std::string& source, std::string& created) {
    const Lines l = split_lines(text);
    if (l.lines.empty()) throw InputError("empty: not a binnacle monitor state", source, 1);
    MonitorStateFile f;
    {
        json h;
        try {
            h = parse_ordered_json(l.lines[0], source, {true, 8, "monitor state"});
        } catch (const InputError& e) {
            throw InputError(e.reason(), source, 1);
        }
        f.identity = read_header(h, source, created);
    }
    for (std::size_t i = 1; i < l.lines.size(); ++i) {
        const long line = static_cast<long>(i) + 1;
        const bool torn_candidate = i + 1 == l.lines.size() && !l.last_terminated;
        try {
            if (l.lines[i].empty()) throw InputError("an empty line: not a monitor observation", source, line);
            json j;
            try {
                j = parse_ordered_json(l.lines[i], source, {true, 8, "monitor observation"});
            } catch (const InputError& e) {
                throw InputError(e.reason(), source, line);
            }
            f.observations.push_back(read_observation(j, source, line));
        } catch (const InputError&) {
            if (!torn_candidate) throw;
            f.torn_line = line;  // what a kill in the middle of a write leaves: dropped, reported
        }
    }
    return f;
}

}  // namespace

MonitorStateFile read_monitor_state(const std::string& text, const std::string& source) {
    std::string created;
    return read_state(text, source, created);
}

MonitorStateResume resume_monitor_state(const std::string& path, const MonitorStateIdentity& identity,
                                        DeviationMonitor& monitor, double now_unix_s) {
    MonitorStateResume r;
    r.path = path;
    bool exists = false;
    const std::string text = read_whole(path, exists);
    std::string created = nmea::iso8601_utc(now_unix_s);
    std::vector<MonitorObservation> keep;
    if (exists && !text.empty()) {
        r.existed = true;
        std::string file_created;
        MonitorStateFile f = read_state(text, path, file_created);
        if (!f.identity.same_as(identity)) {
            r.moved_aside_because = why_different(f.identity, identity);
            std::string aside = fmt::format("{}.superseded-{}", path, stamp(now_unix_s));
            struct stat st{};
            for (int k = 2; ::stat(aside.c_str(), &st) == 0; ++k) aside = fmt::format("{}.superseded-{}-{}", path, stamp(now_unix_s), k);
            if (std::rename(path.c_str(), aside.c_str()) != 0)
                throw std::runtime_error(fmt::format("{}: cannot move the state of {} aside to {}: {}", path, f.identity.describe(),
                                                     aside, std::strerror(errno)));
            r.moved_aside = aside;
        } else {
            created = file_created;
            r.torn_line = f.torn_line;
            const double h = monitor.options().half_life_s;
            double newest = -std::numeric_limits<double>::infinity();
            for (const auto& o : f.observations) newest = std::max(newest, o.time_s);
            for (auto& o : f.observations) {
                if (h > 0 && std::exp2(-(newest - o.time_s) / h) < monitor_state_min_weight) {
                    ++r.faded;
                    continue;
                }
                keep.push_back(std::move(o));
            }
        }
    }
    monitor.restore(keep);
    r.resumed = keep.size();
    if (!keep.empty()) {
        r.first_time_s = keep.front().time_s;
        r.last_time_s = keep.back().time_s;
    }
    std::string out = header_line(identity, created);
    out += '\n';
    for (const auto& o : keep) out.append(monitor_state_line(o)).append("\n");
    system::write_file_atomically(path, out);
    return r;
}

void append_monitor_state(const std::string& path, const MonitorObservation& observation) {
    system::append_durably(path, monitor_state_line(observation) + "\n");
}

std::string monitor_state_notice(const MonitorStateResume& r) {
    std::string s;
    if (!r.moved_aside.empty())
        s += fmt::format("binnacle nmea: the state in {} is not this monitor's: {}; moved aside to {}, starting fresh\n", r.path,
                         r.moved_aside_because, r.moved_aside);
    if (r.torn_line)
        s += fmt::format("binnacle nmea: {}:{}: the last line was torn (the monitor was stopped while writing it): dropped\n",
                         r.path, *r.torn_line);
    if (r.resumed > 0)
        s += fmt::format("binnacle nmea: resumed {} observations ({} to {}) from {}\n", r.resumed,
                         nmea::iso8601_utc(*r.first_time_s), nmea::iso8601_utc(*r.last_time_s), r.path);
    if (r.faded > 0)
        s += fmt::format("binnacle nmea: {} observations of {} had faded (weight below {}) and were dropped\n", r.faded, r.path,
                         monitor_state_min_weight);
    return s;
}

std::string monitor_state_text(const MonitorStateResume& r) {
    std::string s = fmt::format("state: {}: ", r.path);
    if (r.resumed > 0)
        s += fmt::format("{} observations resumed ({} to {})", r.resumed, nmea::iso8601_utc(*r.first_time_s),
                         nmea::iso8601_utc(*r.last_time_s));
    else
        s += "no observation resumed";
    if (r.faded > 0) s += fmt::format(", {} faded and dropped", r.faded);
    if (r.torn_line) s += fmt::format(", torn last line {} dropped", *r.torn_line);
    if (!r.moved_aside.empty()) s += fmt::format(", another monitor's state moved aside to {}", r.moved_aside);
    s += "\n";
    return s;
}

std::string monitor_state_json(const MonitorStateResume& r) {
    json j;
    j["file"] = r.path;
    j["resumed"] = r.resumed;
    j["faded"] = r.faded;
    j["from"] = r.first_time_s ? json(nmea::iso8601_utc(*r.first_time_s)) : json(nullptr);
    j["to"] = r.last_time_s ? json(nmea::iso8601_utc(*r.last_time_s)) : json(nullptr);
    j["from_time"] = r.first_time_s ? json(*r.first_time_s) : json(nullptr);
    j["to_time"] = r.last_time_s ? json(*r.last_time_s) : json(nullptr);
    j["torn_line"] = r.torn_line ? json(*r.torn_line) : json(nullptr);
    j["moved_aside"] = r.moved_aside.empty() ? json(nullptr) : json(r.moved_aside);
    return j.dump();
}

}  // namespace binnacle
