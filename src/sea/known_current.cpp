// A current known from elsewhere (binnacle/sea/known_current.hpp).
#include "binnacle/sea/known_current.hpp"

#include <charconv>
#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "binnacle/core/angle.hpp"
#include "binnacle/core/calendar.hpp"
#include "binnacle/core/error.hpp"
#include "binnacle/core/json_input.hpp"
#include "binnacle/core/text.hpp"
#include "binnacle/sea/bearing.hpp"
#include "binnacle/sea/sun.hpp"

namespace binnacle {
namespace {

double plain_number(std::string_view part, const char* what, std::string_view whole) {
    double v = 0;
    const char* end = part.data() + part.size();
    const auto [p, ec] = std::from_chars(part.data(), end, v, std::chars_format::fixed);
    if (part.empty() || ec != std::errc() || p != end || !std::isfinite(v))
        throw InputError(fmt::format("\"{}\": {} \"{}\" is not a number (expected SET,DRIFT[,SD], e.g. 070,0.8,0.1)",
                                     quote_input(whole.substr(0, 60)), what, quote_input(part.substr(0, 30))));
    return v;
}

}  // namespace

KnownCurrent parse_current(std::string_view text) {
    std::string_view parts[3];
    int n = 0;
    std::size_t start = 0;
    for (;;) {
        const std::size_t comma = text.find(',', start);
        if (n == 3)
            throw InputError(fmt::format("\"{}\" has more than three parts (expected SET,DRIFT[,SD], e.g. 070,0.8,0.1)",
                                         quote_input(text.substr(0, 60))));
        parts[n++] = text.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
        if (comma == std::string_view::npos) break;
        start = comma + 1;
    }
    if (n < 2)
        throw InputError(fmt::format("\"{}\" is not a current (expected SET,DRIFT[,SD]: where it sets, degrees true, "
                                     "its drift and the drift's standard error in knots, e.g. 070,0.8,0.1)",
                                     quote_input(text.substr(0, 60))));
    const double set = Course::parse(parts[0]).degrees();
    const double drift = plain_number(parts[1], "the drift", text);
    if (drift < 0.0 || drift > 10.0)
        throw InputError(fmt::format("\"{}\": a drift of {} kn is not a current (0 to 10 kn)", quote_input(text.substr(0, 60)), drift));
    double sd = 0.2;
    if (n == 3) {
        sd = plain_number(parts[2], "the standard error", text);
        if (!(sd > 0.0 && sd <= 10.0))
            throw InputError(fmt::format("\"{}\": the drift's standard error must be more than 0 and at most 10 kn",
                                         quote_input(text.substr(0, 60))));
    }
    KnownCurrent c;
    c.east_kn = drift * std::sin(deg_to_rad(set));
    c.north_kn = drift * std::cos(deg_to_rad(set));
    c.east_sd_kn = c.north_sd_kn = sd;
    c.source = "--current";
    return c;
}

KnownCurrent read_current_fit_json(const std::string& text, const std::string& source) {
    const nlohmann::json j = parse_json(text, source, JsonStrictness{true, 64, "GNSS swing result"});
    auto bad = [&](const std::string& key, const std::string& why) -> InputError {
        return InputError(why, source, 0, key);
    };
    if (!j.is_object()) throw bad("", "not a JSON object: expected what binnacle swing gnss --json prints");
    if (!j.contains("method") || j["method"] != "gnss-velocity-circle")
        throw bad("method", "not a GNSS swing (its \"method\" must be \"gnss-velocity-circle\": what binnacle swing "
                            "gnss --json prints)");
    if (!j.contains("current") || !j["current"].is_object()) throw bad("current", "missing, or not an object");
    const nlohmann::json& c = j["current"];
    auto number = [&](const char* key, bool sd) {
        if (!c.contains(key) || !c[key].is_number())
            throw bad(std::string("current.") + key,
                      sd ? "missing or null: the fit states no error of its current, so it cannot be taken out of a COG"
                         : "missing, or not a number");
        const double v = c[key].get<double>();
        if (!std::isfinite(v) || std::fabs(v) > 10.0 || (sd && v < 0.0))
            throw bad(std::string("current.") + key, fmt::format("{} is not a current's {} in knots", v, sd ? "standard error" : "component"));
        return v;
    };
    KnownCurrent k;
    k.east_kn = number("east_kn", false);
    k.north_kn = number("north_kn", false);
    k.east_sd_kn = number("east_sd_kn", true);
    k.north_sd_kn = number("north_sd_kn", true);
    if (j.contains("time") && !j["time"].is_null()) {
        if (!j["time"].is_string()) throw bad("time", "not a string (ISO 8601 UTC, e.g. 2026-12-22T10:00:00Z)");
        try {
            k.unix_time_s = unix_seconds(parse_utc_time(j["time"].get<std::string>()));
        } catch (const InputError& e) {
            throw bad("time", e.reason());
        }
    }
    if (j.contains("position") && !j["position"].is_null()) {
        const nlohmann::json& p = j["position"];
        if (!p.is_object() || !p.contains("lat") || !p.contains("lon") || !p["lat"].is_number() || !p["lon"].is_number())
            throw bad("position", "not an object with the numbers \"lat\" and \"lon\" (degrees)");
        const double lat = p["lat"].get<double>(), lon = p["lon"].get<double>();
        if (!(std::isfinite(lat) && std::fabs(lat) <= 90.0 && std::isfinite(lon) && std::fabs(lon) <= 180.0))
            throw bad("position", "its latitude or longitude is out of range");
        k.position = GeoPosition{lat, lon};
    }
    k.source = fmt::format("the velocity circle of {}", source);
    return k;
}

std::string require_recent_current(const KnownCurrent& c, double at_unix_s, const std::optional<GeoPosition>& at,
                                   const CurrentLimits& limits) {
    if (!c.unix_time_s)
        throw InputError(fmt::format("{} has no time, so it cannot be known to be the present current: run binnacle "
                                     "swing gnss with --time (or from --log), or give the current with --current "
                                     "SET,DRIFT,SD",
                                     c.source));
    const double age_h = (at_unix_s - *c.unix_time_s) / 3600.0;
    if (std::fabs(age_h) > limits.max_age_h)
        throw InputError(fmt::format("{} is {:.1f} hours {} this observation, more than --max-current-age {:.1f} h: "
                                     "currents change (a tidal stream turns in 6 hours); swing again on the velocity "
                                     "circle, or give the present current with --current SET,DRIFT,SD",
                                     c.source, std::fabs(age_h), age_h >= 0 ? "older than" : "later than",
                                     limits.max_age_h));
    std::string note = fmt::format("{} found {:.1f} h {}", c.source, std::fabs(age_h), age_h >= 0 ? "before" : "after");
    if (c.position && at) {
        const double nm = geodesic_inverse(*c.position, *at).distance_m / 1852.0;
        if (nm > limits.max_distance_nm)
            throw InputError(fmt::format("{} was found {:.1f} nautical miles from here, more than "
                                         "--max-current-distance {:.1f} nm: the current there is not the current "
                                         "here; give the present current with --current SET,DRIFT,SD",
                                         c.source, nm, limits.max_distance_nm));
        note += fmt::format(", {:.1f} nm away", nm);
    } else {
        note += c.position ? " (this observation's position not given: the distance was not checked)"
                           : " (the fit gives no position: the distance was not checked)";
    }
    return note;
}

}  // namespace binnacle
