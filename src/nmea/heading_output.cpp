// The corrected heading out: NMEA HDG/HDT and Signal K deltas (binnacle/nmea/heading_output.hpp).
#include "binnacle/nmea/heading_output.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "binnacle/core/calendar.hpp"
#include "binnacle/core/error.hpp"
#include "binnacle/nmea/sentence_writer.hpp"

namespace binnacle::nmea {
namespace {

void check_talker(std::string_view talker) {
    const bool ok = talker.size() == 2 && std::all_of(talker.begin(), talker.end(), [](char c) {
                        return (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
                    });
    if (!ok) throw InputError("a talker is two upper-case letters or digits, e.g. HC", std::string(talker.substr(0, 8)), 0, "talker");
}

void check_angle(double v, const char* field) {
    if (!std::isfinite(v)) throw InputError("the angle must be a finite number of degrees", "", 0, field);
}

/// Reduced to [0, 360) after rounding to the 0.1° written, so 359.96 is written 0.0, not 360.0.
double heading_to_write(double deg) {
    double h = std::round(std::fmod(deg, 360.0) * 10.0) / 10.0;
    if (h < 0) h += 360.0;
    if (h >= 360.0) h -= 360.0;
    return h;
}

double wrap_2pi(double rad) {
    double r = std::fmod(rad, 2 * std::numbers::pi);
    if (r < 0) r += 2 * std::numbers::pi;
    return r;
}

/// The shortest decimal text that reads back as `v` (0 ≤ v ≤ 360), without an exponent: 274.07 → "274.07".
std::string shortest_fixed(double v) {
    std::string t = fmt::format("{}", v);
    if (t.find('e') == std::string::npos) return t;
    // Only below 1e-4, where {} writes "d.ddde-XX": the same digits, moved behind "0." and XX − 1 zeros.
    const std::size_t e = t.find('e');
    std::string digits = t.substr(0, e);
    digits.erase(std::remove(digits.begin(), digits.end(), '.'), digits.end());
    const int exponent = std::stoi(t.substr(e + 1));
    return "0." + std::string(static_cast<std::size_t>(-exponent - 1), '0') + digits;
}

/// "HCHDG,<heading>," then the deviation and variation fields (0.1°, E/W), the body of an HDG.
std::string hdg_body(std::string_view talker, std::string_view heading_field, std::optional<double> deviation_deg,
                     std::optional<double> variation_deg) {
    std::string body(talker);
    body.append("HDG,").append(heading_field).append(",");
    auto signed_field = [&](std::optional<double> v, const char* field) {
        if (!v) {
            body.append(",");
            return;
        }
        check_angle(*v, field);
        if (std::fabs(*v) > 180) throw InputError("a deviation or variation is at most 180°", "", 0, field);
        const double r = std::round(*v * 10.0) / 10.0;
        body.append(fmt::format("{:.1f},{}", std::fabs(r), r < 0 ? 'W' : 'E'));
    };
    signed_field(deviation_deg, "deviation");
    body.append(",");
    signed_field(variation_deg, "variation");
    return body;
}

}  // namespace

std::string format_hdg(std::string_view talker, double compass_heading_deg, std::optional<double> deviation_deg,
                       std::optional<double> variation_deg) {
    check_talker(talker);
    check_angle(compass_heading_deg, "heading");
    return with_checksum(
        hdg_body(talker, fmt::format("{:.1f}", heading_to_write(compass_heading_deg)), deviation_deg, variation_deg));
}

std::string format_hdg(std::string_view talker, const Hdg& received, std::optional<double> deviation_deg,
                       std::optional<double> variation_deg) {
    check_talker(talker);
    if (!received.heading_deg) throw InputError("the HDG received has no heading to send back", "", 0, "heading");
    check_angle(*received.heading_deg, "heading");
    const std::string_view text = received.heading_text.view();
    // The parser keeps only a field that read as a heading (digits and one '.'); a hand-made Hdg is checked.
    const bool number = !text.empty() && std::all_of(text.begin(), text.end(), [](char c) {
                            return (c >= '0' && c <= '9') || c == '.';
                        }) && std::count(text.begin(), text.end(), '.') <= 1 && text != ".";
    if (!text.empty() && !number)
        throw InputError("the heading as received is not a number", std::string(text), 0, "heading");
    const std::string heading = text.empty() ? shortest_fixed(*received.heading_deg) : std::string(text);
    return with_checksum(hdg_body(talker, heading, deviation_deg, variation_deg));
}

std::string format_hdt(std::string_view talker, double true_heading_deg) {
    check_talker(talker);
    check_angle(true_heading_deg, "heading");
    std::string body(talker);
    body.append(fmt::format("HDT,{:.1f},T", heading_to_write(true_heading_deg)));
    return with_checksum(body);
}

std::string signalk_delta(const SignalKHeading& v, std::string_view timestamp_iso, const SignalKSource& source) {
    check_talker(source.talker);
    constexpr double rad = std::numbers::pi / 180.0;
    nlohmann::json values = nlohmann::json::array();
    auto add = [&](const char* path, std::optional<double> deg, bool heading) {
        if (!deg) return;
        check_angle(*deg, path);
        const double r = heading ? wrap_2pi(*deg * rad) : *deg * rad;
        values.push_back({{"path", path}, {"value", r}});
    };
    add("navigation.headingMagnetic", v.heading_magnetic_deg, true);
    add("navigation.headingTrue", v.heading_true_deg, true);
    add("navigation.magneticDeviation", v.magnetic_deviation_deg, false);
    add("navigation.magneticVariation", v.magnetic_variation_deg, false);
    nlohmann::json src = {{"label", source.label}, {"type", source.type}, {"talker", source.talker},
                          {"sentence", source.sentence}};
    nlohmann::json update = {{"source", src}, {"values", values}};
    if (!timestamp_iso.empty()) update["timestamp"] = std::string(timestamp_iso);
    const nlohmann::json delta = {{"context", "vessels.self"}, {"updates", nlohmann::json::array({update})}};
    return delta.dump();
}

std::string iso8601_utc(double unix_seconds) {
    if (!std::isfinite(unix_seconds)) throw InputError("the time must be finite", "", 0, "time");
    return calendar::format_iso_timestamp_ms(static_cast<long long>(std::round(unix_seconds * 1000.0)));
}

}  // namespace binnacle::nmea
