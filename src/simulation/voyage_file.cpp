// The voyage file: voyage_file.hpp, docs/voyage.md ("The voyage file").
#include "binnacle/simulation/voyage_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "binnacle/core/angle.hpp"
#include "binnacle/core/error.hpp"
#include "binnacle/core/json_input.hpp"
#include "binnacle/sea/geomagnetism.hpp"
#include "binnacle/sea/sun.hpp"
#include "binnacle/ship/ship_file.hpp"

namespace binnacle::voyage {

namespace {

using Json = nlohmann::ordered_json;

/// Reads VOYAGE.json into a Spec: every key known, every value of the right type and finite;
/// the ranges are the library's (Voyage), which names the same fields.
class VoyageReader {
public:
    VoyageReader(std::string source, std::filesystem::path base_dir, const FileReader& read_file)
        : src_(std::move(source)), base_(std::move(base_dir)), read_file_(read_file) {}

    Spec read(const Json& j, bool& seed_in_file, bool& timestamps_in_file) const {
        if (!j.is_object()) throw InputError("expected a JSON object describing the voyage", src_);
        only(j, "", {"name", "note", "ship", "start", "legs", "waypoints", "track", "motion", "sensors", "drift", "current",
                     "seed", "timestamps", "allow_outside_model"});
        Spec spec;
        if (!j.contains("ship")) fail("ship", "missing: the ship's Poisson parameters (an object) or the path of a ship file");
        spec.ship = ship(j["ship"]);
        if (!j.contains("start")) fail("start", "missing: {\"time\": \"2026-06-01T04:00:00Z\", \"lat\": …, \"lon\": …}");
        start(object(j, "start", "start"), spec);
        const bool has_legs = j.contains("legs"), has_waypoints = j.contains("waypoints");
        if (has_legs == has_waypoints) fail("legs", "give either \"legs\" or \"waypoints\", exactly one of them");
        if (has_legs) legs(j["legs"], spec.route);
        if (has_waypoints) waypoints(j["waypoints"], spec.route);
        if (j.contains("track")) {
            if (!has_waypoints) fail("track", "only for a route of waypoints (legs are rhumb lines)");
            const std::string t = text(j, "track", "");
            if (t == "geodesic") spec.route.track = Track::geodesic;
            else if (t == "rhumb") spec.route.track = Track::rhumb;
            else fail("track", fmt::format("\"{}\": expected \"geodesic\" or \"rhumb\"", t));
        }
        if (j.contains("motion")) motion(object(j, "motion", "motion"), spec.motion);
        if (j.contains("sensors")) sensors(object(j, "sensors", "sensors"), spec.sensors);
        if (j.contains("drift")) drifts(j["drift"], spec.drifts);
        if (j.contains("current")) {
            const Json& c = object(j, "current", "current");
            only(c, "current", {"set_deg", "drift_kn", "note"});
            if (!c.contains("set_deg") || !c.contains("drift_kn"))
                fail("current", "give set_deg (where the current flows to, degrees true) and drift_kn (knots)");
            spec.current.set_deg = number(c, "set_deg", "current", 0);
            spec.current.drift_kn = number(c, "drift_kn", "current", 0);
        }
        seed_in_file = j.contains("seed");
        if (seed_in_file) {
            if (!j["seed"].is_number_unsigned()) fail("seed", "must be a whole number ≥ 0");
            spec.seed = j["seed"].get<std::uint64_t>();
        }
        timestamps_in_file = j.contains("timestamps");
        if (timestamps_in_file) spec.timestamps = parse_timestamps(text(j, "timestamps", ""), src_, "timestamps");
        if (j.contains("allow_outside_model")) spec.allow_outside_model = boolean(j, "allow_outside_model", "");
        return spec;
    }

private:
    std::string src_;
    std::filesystem::path base_;
    const FileReader& read_file_;

    [[noreturn]] void fail(const std::string& field, const std::string& why) const { throw InputError(why, src_, 0, field); }

    static std::string join(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

    void only(const Json& obj, const std::string& path, std::initializer_list<const char*> known) const {
        if (const auto u = find_unknown_key(obj, known)) fail(join(path, u->key), u->reason);
    }
    const Json& object(const Json& parent, const char* key, const std::string& field) const {
        const Json& v = parent[key];
        if (!v.is_object()) fail(field, "must be a JSON object");
        return v;
    }
    double number(const Json& obj, const char* key, const std::string& path, double fallback) const {
        if (!obj.contains(key)) return fallback;
        const Json& v = obj[key];
        if (!v.is_number()) fail(join(path, key), "must be a number");
        const double x = v.get<double>();
        if (!std::isfinite(x)) fail(join(path, key), "must be a finite number");
        return x;
    }
    double required_number(const Json& obj, const char* key, const std::string& path) const {
        if (!obj.contains(key)) fail(join(path, key), "missing");
        return number(obj, key, path, 0.0);
    }
    int integer(const Json& obj, const char* key, const std::string& path, int fallback) const {
        if (!obj.contains(key)) return fallback;
        const Json& v = obj[key];
        if (!v.is_number_integer()) fail(join(path, key), "must be a whole number");
        const auto x = v.get<std::int64_t>();
        if (x < -1000000 || x > 1000000) fail(join(path, key), fmt::format("{} is out of range", x));
        return static_cast<int>(x);
    }
    bool boolean(const Json& obj, const char* key, const std::string& path) const {
        const Json& v = obj[key];
        if (!v.is_boolean()) fail(join(path, key), "must be true or false");
        return v.get<bool>();
    }
    std::string text(const Json& obj, const char* key, const std::string& path) const {
        const Json& v = obj[key];
        if (!v.is_string()) fail(join(path, key), "must be a string");
        return v.get<std::string>();
    }
    /// A time in one of key_s, key_min, key_h (exactly one), seconds.
    double duration(const Json& obj, const std::string& key, const std::string& path, bool required) const {
        const std::string ks = key + "_s", km = key + "_min", kh = key + "_h";
        const int given = (obj.contains(ks) ? 1 : 0) + (obj.contains(km) ? 1 : 0) + (obj.contains(kh) ? 1 : 0);
        if (given > 1) fail(join(path, ks), fmt::format("give one of {}, {}, {}", ks, km, kh));
        if (given == 0) {
            if (required) fail(join(path, ks), fmt::format("missing (or {} in minutes, {} in hours)", km, kh));
            return 0.0;
        }
        if (obj.contains(ks)) return number(obj, ks.c_str(), path, 0);
        if (obj.contains(km)) return 60.0 * number(obj, km.c_str(), path, 0);
        return 3600.0 * number(obj, kh.c_str(), path, 0);
    }
    GeoPosition position(const Json& obj, const std::string& path) const {
        GeoPosition p;
        for (const char* key : {"lat", "lon"}) {
            if (!obj.contains(key)) fail(join(path, key), "missing");
            const Json& v = obj[key];
            double x = 0;
            if (v.is_number()) {
                x = v.get<double>();
                if (!std::isfinite(x)) fail(join(path, key), "must be a finite number of degrees");
            } else if (v.is_string()) {
                try {
                    x = key[1] == 'a' ? parse_latitude(v.get<std::string>()) : parse_longitude(v.get<std::string>());
                } catch (const InputError& e) {
                    fail(join(path, key), e.reason());
                }
            } else {
                fail(join(path, key), "must be degrees (54.4) or a position text (\"54°24.0'N\")");
            }
            (key[1] == 'a' ? p.lat_deg : p.lon_deg) = x;
        }
        return p;
    }

    /// The "ship": the path of a ship file (relative to the voyage file's folder) or the same keys inline
    /// (ship_file.hpp).
    PoissonShip3D ship(const Json& v) const {
        if (v.is_string()) {
            std::filesystem::path path(v.get<std::string>());
            if (path.empty()) fail("ship", "an empty file name");
            if (path.is_relative()) path = base_ / path;
            return parse_ship_file(read_file_(path.string()), path.string()).ship;
        }
        if (!v.is_object()) fail("ship", "must be the path of a ship file or an object with the ship's Poisson parameters");
        return ship_from_json(v, src_, "ship", ShipJsonForm::voyage_inline).ship;
    }

    void start(const Json& j, Spec& spec) const {
        only(j, "start", {"time", "lat", "lon"});
        if (!j.contains("time")) fail("start.time", "missing: the UTC time of the start, e.g. \"2026-06-01T04:00:00Z\"");
        const std::string t = text(j, "time", "start");
        try {
            const UtcTime u = parse_utc_time(t);
            spec.start_unix_ms = unix_ms_from_utc(u.year, u.month, u.day, u.hour, u.minute, u.second);
        } catch (const InputError& e) {
            fail("start.time", e.reason());
        }
        spec.start = position(j, "start");
    }

    void legs(const Json& v, Route& route) const {
        if (!v.is_array() || v.empty()) fail("legs", "must be a non-empty array of {course_deg, speed_kn, duration_s}");
        for (std::size_t i = 0; i < v.size(); ++i) {
            const std::string path = fmt::format("legs[{}]", i);
            const Json& l = v[i];
            if (!l.is_object()) fail(path, "must be an object {course_deg, speed_kn, duration_s}");
            only(l, path, {"course_deg", "speed_kn", "duration_s", "duration_min", "duration_h", "turn", "note"});
            Leg leg;
            if (!l.contains("course_deg")) fail(path + ".course_deg", "missing");
            if (l["course_deg"].is_string()) {
                try {
                    leg.course_deg = Course::parse(l["course_deg"].get<std::string>()).degrees();
                } catch (const InputError& e) {
                    fail(path + ".course_deg", e.reason());
                }
            } else {
                leg.course_deg = number(l, "course_deg", path, 0);
            }
            leg.speed_kn = required_number(l, "speed_kn", path);
            leg.duration_s = duration(l, "duration", path, true);
            if (l.contains("turn")) {
                const std::string t = text(l, "turn", path);
                if (t == "shortest") leg.turn = TurnDirection::shortest;
                else if (t == "port") leg.turn = TurnDirection::port;
                else if (t == "starboard") leg.turn = TurnDirection::starboard;
                else fail(path + ".turn", fmt::format("\"{}\": expected shortest, port or starboard", t));
            }
            route.legs.push_back(leg);
        }
    }

    void waypoints(const Json& v, Route& route) const {
        if (!v.is_array() || v.empty()) fail("waypoints", "must be a non-empty array of {lat, lon, speed_kn}");
        double speed = 0;
        for (std::size_t i = 0; i < v.size(); ++i) {
            const std::string path = fmt::format("waypoints[{}]", i);
            const Json& w = v[i];
            if (!w.is_object()) fail(path, "must be an object {lat, lon, speed_kn}");
            only(w, path, {"lat", "lon", "speed_kn", "name", "note"});
            Waypoint wp;
            wp.position = position(w, path);
            if (i == 0 && !w.contains("speed_kn")) fail(path + ".speed_kn", "missing (later waypoints keep the speed)");
            speed = number(w, "speed_kn", path, speed);
            wp.speed_kn = speed;
            route.waypoints.push_back(wp);
        }
    }

    void motion(const Json& j, Motion& m) const {
        only(j, "motion", {"rate_of_turn_deg_per_s", "rate_of_turn_deg_per_min", "turn_ramp_s", "yaw_sd_deg", "yaw_period_s",
                           "roll_amplitude_deg", "roll_period_s", "trim_deg"});
        if (j.contains("rate_of_turn_deg_per_s") && j.contains("rate_of_turn_deg_per_min"))
            fail("motion.rate_of_turn_deg_per_min", "give one of rate_of_turn_deg_per_s, rate_of_turn_deg_per_min");
        m.rate_of_turn_deg_per_s = number(j, "rate_of_turn_deg_per_s", "motion", m.rate_of_turn_deg_per_s);
        if (j.contains("rate_of_turn_deg_per_min")) {
            const double per_min = number(j, "rate_of_turn_deg_per_min", "motion", 0);
            if (!(per_min >= 3.0 && per_min <= 300.0))
                fail("motion.rate_of_turn_deg_per_min", fmt::format("{:g} is out of range: expected 3 to 300 (degrees per minute)", per_min));
            m.rate_of_turn_deg_per_s = per_min / 60.0;
        }
        m.turn_ramp_s = number(j, "turn_ramp_s", "motion", m.turn_ramp_s);
        m.yaw_sd_deg = number(j, "yaw_sd_deg", "motion", m.yaw_sd_deg);
        m.yaw_period_s = number(j, "yaw_period_s", "motion", m.yaw_period_s);
        m.roll_amplitude_deg = number(j, "roll_amplitude_deg", "motion", m.roll_amplitude_deg);
        m.roll_period_s = number(j, "roll_period_s", "motion", m.roll_period_s);
        m.trim_deg = number(j, "trim_deg", "motion", m.trim_deg);
    }

    /// A sensor's entry: absent, false or null = off; true = on with the defaults; an object = on.
    const Json* sensor(const Json& j, const char* key, bool& enabled) const {
        enabled = false;
        if (!j.contains(key)) return nullptr;
        const Json& v = j[key];
        if (v.is_null() || (v.is_boolean() && !v.get<bool>())) return nullptr;
        enabled = true;
        if (v.is_boolean()) return nullptr;
        if (!v.is_object()) fail(join("sensors", key), "must be an object (its settings), true (the defaults) or false");
        return &v;
    }
    std::vector<std::string> sentences(const Json& j, const std::string& path, std::initializer_list<const char*> allowed) const {
        const Json& v = j["sentences"];
        const std::string field = path + ".sentences";
        if (!v.is_array() || v.empty()) fail(field, "must be a non-empty array of sentence names");
        std::vector<std::string> out;
        for (const Json& x : v) {
            if (!x.is_string()) fail(field, "must hold sentence names (strings)");
            const std::string n = x.get<std::string>();
            bool ok = false;
            for (const char* a : allowed) ok = ok || n == a;
            if (!ok) {
                std::string list;
                for (const char* a : allowed) {
                    if (!list.empty()) list.append(", ");
                    list.append(a);
                }
                fail(field, fmt::format("\"{}\" is not one of {}", n, list));
            }
            if (std::find(out.begin(), out.end(), n) != out.end()) fail(field, fmt::format("\"{}\" twice", n));
            out.push_back(n);
        }
        return out;
    }
    std::string talker(const Json& j, const std::string& path, const std::string& fallback) const {
        return j.contains("talker") ? text(j, "talker", path) : fallback;
    }

    void sensors(const Json& j, Sensors& s) const {
        only(j, "sensors", {"compass", "gyro", "rot", "gnss", "magnetometer"});
        if (const Json* c = sensor(j, "compass", s.compass.enabled)) {
            const std::string p = "sensors.compass";
            only(*c, p, {"talker", "rate_hz", "noise_sd_deg", "resolution_deg", "variation_field"});
            s.compass.talker = talker(*c, p, s.compass.talker);
            s.compass.rate_hz = number(*c, "rate_hz", p, s.compass.rate_hz);
            s.compass.noise_sd_deg = number(*c, "noise_sd_deg", p, s.compass.noise_sd_deg);
            s.compass.resolution_deg = number(*c, "resolution_deg", p, s.compass.resolution_deg);
            if (c->contains("variation_field")) s.compass.variation_field = boolean(*c, "variation_field", p);
        }
        if (const Json* g = sensor(j, "gyro", s.gyro.enabled)) {
            const std::string p = "sensors.gyro";
            only(*g, p, {"talker", "rate_hz", "error_deg", "noise_sd_deg", "resolution_deg", "sentences"});
            s.gyro.talker = talker(*g, p, s.gyro.talker);
            s.gyro.rate_hz = number(*g, "rate_hz", p, s.gyro.rate_hz);
            s.gyro.error_deg = number(*g, "error_deg", p, s.gyro.error_deg);
            s.gyro.noise_sd_deg = number(*g, "noise_sd_deg", p, s.gyro.noise_sd_deg);
            s.gyro.resolution_deg = number(*g, "resolution_deg", p, s.gyro.resolution_deg);
            if (g->contains("sentences")) {
                const auto list = sentences(*g, p, {"HDT", "THS"});
                s.gyro.hdt = std::find(list.begin(), list.end(), "HDT") != list.end();
                s.gyro.ths = std::find(list.begin(), list.end(), "THS") != list.end();
            }
        }
        if (const Json* r = sensor(j, "rot", s.rot.enabled)) {
            const std::string p = "sensors.rot";
            only(*r, p, {"talker", "rate_hz", "noise_sd_deg_per_min"});
            s.rot.talker = talker(*r, p, s.rot.talker);
            s.rot.rate_hz = number(*r, "rate_hz", p, s.rot.rate_hz);
            s.rot.noise_sd_deg_per_min = number(*r, "noise_sd_deg_per_min", p, s.rot.noise_sd_deg_per_min);
        }
        if (const Json* g = sensor(j, "gnss", s.gnss.enabled)) {
            const std::string p = "sensors.gnss";
            only(*g, p, {"talker", "rate_hz", "position_sd_m", "position_correlation_s", "velocity_sd_mps", "sentences",
                         "variation_field", "antenna_height_m", "satellites", "hdop"});
            s.gnss.talker = talker(*g, p, s.gnss.talker);
            s.gnss.rate_hz = number(*g, "rate_hz", p, s.gnss.rate_hz);
            s.gnss.position_sd_m = number(*g, "position_sd_m", p, s.gnss.position_sd_m);
            s.gnss.position_correlation_s = number(*g, "position_correlation_s", p, s.gnss.position_correlation_s);
            s.gnss.velocity_sd_mps = number(*g, "velocity_sd_mps", p, s.gnss.velocity_sd_mps);
            if (g->contains("sentences")) {
                const auto list = sentences(*g, p, {"RMC", "GGA", "VTG", "ZDA"});
                auto has = [&](const char* n) { return std::find(list.begin(), list.end(), n) != list.end(); };
                s.gnss.rmc = has("RMC");
                s.gnss.gga = has("GGA");
                s.gnss.vtg = has("VTG");
                s.gnss.zda = has("ZDA");
            }
            if (g->contains("variation_field")) s.gnss.variation_field = boolean(*g, "variation_field", p);
            s.gnss.antenna_height_m = number(*g, "antenna_height_m", p, s.gnss.antenna_height_m);
            s.gnss.satellites = integer(*g, "satellites", p, s.gnss.satellites);
            s.gnss.hdop = number(*g, "hdop", p, s.gnss.hdop);
        }
        if (const Json* m = sensor(j, "magnetometer", s.magnetometer.enabled)) {
            const std::string p = "sensors.magnetometer";
            only(*m, p, {"talker", "rate_hz", "noise_sd_nT"});
            s.magnetometer.talker = talker(*m, p, s.magnetometer.talker);
            s.magnetometer.rate_hz = number(*m, "rate_hz", p, s.magnetometer.rate_hz);
            s.magnetometer.noise_sd_nT = number(*m, "noise_sd_nT", p, s.magnetometer.noise_sd_nT);
        }
    }

    void drifts(const Json& v, std::vector<Drift>& out) const {
        auto one = [&](const Json& d, const std::string& path) {
            if (!d.is_object()) fail(path, "must be an object {after_s, dP_nT, dQ_nT, dR_nT}");
            only(d, path, {"after_s", "after_min", "after_h", "dP_nT", "dQ_nT", "dR_nT", "note"});
            Drift x;
            x.after_s = duration(d, "after", path, true);
            x.dP_nT = number(d, "dP_nT", path, 0);
            x.dQ_nT = number(d, "dQ_nT", path, 0);
            x.dR_nT = number(d, "dR_nT", path, 0);
            if (!d.contains("dP_nT") && !d.contains("dQ_nT") && !d.contains("dR_nT"))
                fail(path, "no change: give dP_nT, dQ_nT or dR_nT");
            out.push_back(x);
        };
        if (v.is_array()) {
            if (v.size() > 1000) fail("drift", "more than 1000 drifts");
            for (std::size_t i = 0; i < v.size(); ++i) one(v[i], fmt::format("drift[{}]", i));
        } else {
            one(v, "drift[0]");
        }
    }
};

}  // namespace

Timestamps parse_timestamps(const std::string& t, const std::string& source, const std::string& field) {
    if (t == "iso") return Timestamps::iso;
    if (t == "unix") return Timestamps::unix_seconds;
    if (t == "none") return Timestamps::none;
    throw InputError(fmt::format("\"{}\": expected iso, unix or none", t), source, 0, field);
}

VoyageFile parse_voyage_file(const std::string& text, const std::string& source, const std::filesystem::path& base_dir,
                             const FileReader& read_file) {
    const Json j = parse_ordered_json(text, source);
    const VoyageReader reader(source, base_dir.empty() ? std::filesystem::path(".") : base_dir, read_file);
    VoyageFile out;
    out.spec = reader.read(j, out.seed_given, out.timestamps_given);
    return out;
}

}  // namespace binnacle::voyage
