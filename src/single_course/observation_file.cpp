#include "binnacle/single_course/observation_file.hpp"

#include <cmath>
#include <sstream>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "binnacle/core/error.hpp"
#include "binnacle/core/json_input.hpp"
#include "binnacle/core/swing_csv.hpp"

namespace binnacle {

ObservationFile read_observation_json(const std::string& text, const std::string& name) {
    ObservationFile in;
    nlohmann::json j;
    try {
        // Not core/json_input.hpp's parse_json: this reader's message has been "not valid JSON: …" since its
        // first version, and it stays so.
        j = nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& e) {
        throw InputError(fmt::format("not valid JSON: {}", json_parser_message(e.what())), name);
    }
    if (!j.is_object()) throw InputError("expected the JSON object of binnacle observe --json", name);
    auto number = [&](const char* key, bool required) -> std::optional<double> {
        if (!j.contains(key) || j[key].is_null()) {
            if (required) throw InputError("missing (expected the JSON of binnacle observe --json)", name, 0, key);
            return std::nullopt;
        }
        if (!j[key].is_number()) throw InputError("not a number", name, 0, key);
        const double v = j[key].get<double>();
        if (!std::isfinite(v)) throw InputError("not a finite number", name, 0, key);
        return v;
    };
    auto text_of = [&](const char* key) -> std::string {
        if (!j.contains(key) || j[key].is_null()) return {};
        if (!j[key].is_string()) throw InputError("not a string", name, 0, key);
        return j[key].get<std::string>();
    };
    in.compass_course_deg = *number("compass_course", true);
    if (in.compass_course_deg < 0 || in.compass_course_deg >= 360)
        throw InputError("a compass course lies in [0, 360)", name, 0, "compass_course");
    in.deviation_deg = *number("deviation", true);
    if (std::fabs(in.deviation_deg) > 180) throw InputError("a deviation is at most 180°", name, 0, "deviation");
    in.m_deviation_deg = number("m_deviation", false);
    if (in.m_deviation_deg && !(*in.m_deviation_deg >= 0 && *in.m_deviation_deg <= 30))
        throw InputError("a standard error of the deviation lies in [0, 30]°", name, 0, "m_deviation");
    in.hk_ratio = number("hk_ratio", false);
    if (in.hk_ratio && !(*in.hk_ratio > 0 && *in.hk_ratio <= 10))
        throw InputError("H_k/H lies in (0, 10]", name, 0, "hk_ratio");
    in.lat_deg = number("lat", false);
    if (in.lat_deg && std::fabs(*in.lat_deg) > 90) throw InputError("a latitude lies in [−90, 90]", name, 0, "lat");
    in.lon_deg = number("lon", false);
    if (in.lon_deg && std::fabs(*in.lon_deg) > 180) throw InputError("a longitude lies in [−180, 180]", name, 0, "lon");
    in.source = text_of("source");
    std::string when = text_of("time");
    if (when.empty()) when = text_of("date");
    if (!when.empty()) in.date = when.substr(0, 10);
    return in;
}

ObservationFile read_observation_csv(const std::string& text, const std::string& name) {
    std::istringstream stream(text);
    const std::vector<Observation> rows = read_swing_csv(stream, name);
    if (rows.size() != 1)
        throw InputError(fmt::format("{} observations: actualize takes the one on the present course (binnacle "
                                     "observe prints it)",
                                     rows.size()),
                         name);
    const Observation& r = rows.front();
    ObservationFile in;
    in.compass_course_deg = r.compass_course_deg;
    in.deviation_deg = r.deviation_deg;
    if (r.has_m_deviation) in.m_deviation_deg = r.m_deviation_deg;
    if (r.has_hk_ratio) in.hk_ratio = r.hk_ratio;
    in.source = r.source;
    return in;
}

}  // namespace binnacle
