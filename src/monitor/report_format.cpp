// The monitor's report and observations as text and JSON (monitor.hpp, docs/monitor.md).
#include <algorithm>
#include <cmath>
#include <array>
#include <limits>

#include <fmt/format.h>

#include "binnacle/core/angle.hpp"
#include "binnacle/core/calendar.hpp"
#include "binnacle/core/error.hpp"
#include "binnacle/core/model.hpp"
#include "binnacle/monitor/monitor.hpp"
#include "monitor_detail.hpp"

#include <nlohmann/json.hpp>

namespace binnacle {

using namespace monitor_detail;

// ---------------------------------------------------------------------------------------------------
// Text and JSON

namespace {

using json = nlohmann::ordered_json;

constexpr std::array<char, 5> coefficient_names = {'A', 'B', 'C', 'D', 'E'};

json opt(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

json coefficients_json(const CoefficientsDeg& c) {
    return {{"A", c.A}, {"B", c.B}, {"C", c.C}, {"D", c.D}, {"E", c.E}};
}

json estimate_json(const MonitorEstimate& e) {
    return {{"coefficients", coefficients_json(e.coefficients)},
            {"std_errors", coefficients_json(e.std_errors)},
            {"sigma", e.sigma_deg},
            {"effective_observations", e.effective_observations},
            {"eigen_ratio", e.eigen_ratio},
            {"determined", e.determined}};
}

json observation_object(const MonitorObservation& o) {
    return {{"time", o.time_s},
            {"duration", o.duration_s},
            {"samples", o.samples},
            {"compass_course", o.compass_course_deg},
            {"true_heading", o.true_heading_deg},
            {"deviation", o.deviation_deg},
            {"std_error", o.std_error_deg},
            {"sd", o.sd_deg},
            {"rate_of_turn", o.rate_of_turn_deg_per_min},
            {"heading_sd", o.heading_sd_deg},
            {"speed_knots", opt(o.speed_knots)},
            {"latitude", opt(o.latitude_deg)},
            {"longitude", opt(o.longitude_deg)},
            {"variation", o.variation_deg},
            {"variation_source", to_string(o.variation_source)},
            {"hk_ratio", opt(o.hk_ratio)},
            {"source", o.source}};
}

std::string ew(double deg, int decimals = 2) { return format_correction(Correction::from_degrees(deg), decimals); }

}  // namespace

std::string monitor_observation_json(const MonitorObservation& observation) {
    return observation_object(observation).dump();
}

std::string monitor_report_json(const MonitorReport& r, int indent) {
    json j;
    j["format"] = "binnacle-monitor";
    j["format_version"] = 1;
    j["time"] = r.time_s;
    j["date"] = r.date.empty() ? json(nullptr) : json(r.date);
    j["table"] = {{"coefficients", coefficients_json(to_degrees(r.table.coefficients))}, {"lambda", r.table.lambda}};
    j["mode"] = to_string(r.mode);
    j["estimate"] = estimate_json(r.estimate);
    j["single_course"] = estimate_json(r.single_course);
    j["full"] = estimate_json(r.full);
    json bins = json::array();
    for (const auto& b : r.bins)
        bins.push_back({{"from", b.from_deg},
                        {"to", b.to_deg},
                        {"count", b.count},
                        {"weight", b.weight},
                        {"compass_course", b.compass_course_deg},
                        {"deviation", b.count > 0 ? json(b.deviation_deg) : json(nullptr)},
                        {"std_error", opt(b.std_error_deg)},
                        {"table", std::isfinite(b.table_deg) ? json(b.table_deg) : json(nullptr)},
                        {"estimate", std::isfinite(b.estimate_deg) ? json(b.estimate_deg) : json(nullptr)}});
    j["coverage"] = {{"bins", bins}, {"occupied_bins", r.occupied_bins}, {"largest_gap", r.largest_gap_deg}};
    json worst = json::array();
    for (const auto& w : r.worst_courses)
        worst.push_back({{"compass_course", w.compass_course_deg},
                         {"observed", w.observed_deg},
                         {"table", w.table_deg},
                         {"difference", w.difference_deg},
                         {"std_error", opt(w.std_error_deg)},
                         {"basis", w.basis}});
    j["worst_courses"] = worst;
    j["max_drift"] = {{"value", r.max_drift_deg}, {"compass_course", r.max_drift_course_deg}};
    j["max_deviation"] = {{"value", r.max_deviation_deg}, {"compass_course", r.max_deviation_course_deg}};
    json alarms = json::array();
    for (const auto& a : r.alarms)
        alarms.push_back({{"kind", to_string(a.kind)},
                          {"active", a.active},
                          {"value", a.value_deg},
                          {"limit", a.limit_deg},
                          {"std_error", a.std_error_deg},
                          {"sigmas", std::isfinite(a.sigmas) ? json(a.sigmas) : json(nullptr)},
                          {"compass_course", opt(a.compass_course_deg)},
                          {"raised_time", a.active ? json(a.raised_time_s) : json(nullptr)},
                          {"message", a.message}});
    j["alarms"] = alarms;
    json events = json::array();
    for (const auto& e : r.events)
        events.push_back({{"time", e.time_s},
                          {"kind", to_string(e.kind)},
                          {"raised", e.raised},
                          {"value", e.value_deg},
                          {"std_error", e.std_error_deg},
                          {"compass_course", opt(e.compass_course_deg)}});
    j["events"] = events;
    j["recommendation"] = {{"action", to_string(r.recommendation)},
                           {"compass_course", opt(r.recommended_course_deg)},
                           {"text", r.recommendation_text}};
    json rejected = json::object();
    for (std::size_t i = 0; i < reject_reason_count; ++i)
        rejected[to_string(static_cast<RejectReason>(i))] = r.counts.rejected[i];
    j["counts"] = {{"sentences", r.counts.sentences}, {"used", r.counts.used},       {"ignored", r.counts.ignored},
                   {"invalid", r.counts.invalid},     {"out_of_order", r.counts.out_of_order},
                   {"bad_time", r.counts.bad_time},   {"pairs", r.counts.pairs},     {"unpaired", r.counts.unpaired},
                   {"windows", r.counts.windows},     {"observations", r.counts.observations},
                   {"hk_observations", r.counts.hk_observations},
                   {"hk_implausible", r.counts.hk_implausible},
                   {"rejected", rejected}};
    j["last_observation"] = r.last_observation ? observation_object(*r.last_observation) : json(nullptr);
    if (r.circle) {
        // Without a gyro only: the reference the estimate rests on (docs/monitor.md §Without a gyro).
        const MonitorCircleStatus& st = *r.circle;
        j["heading_reference"] = "velocity_circle";
        json vc;
        vc["window"] = st.window_s;
        vc["legs_found"] = st.legs_found;
        vc["legs_in_window"] = st.legs_in_window;
        vc["legs_without_variation"] = st.legs_without_variation;
        vc["rejected_stretches"] = {{"too_short", st.rejected[0]}, {"slow", st.rejected[1]}, {"no_gnss", st.rejected[2]}};
        vc["why_no_fit"] = st.why_no_fit.empty() ? json(nullptr) : json(st.why_no_fit);
        if (st.fit) {
            const MonitorCircle& c = *st.fit;
            json legs = json::array();
            for (std::size_t i = 0; i < c.leg_results.size(); ++i) {
                const GnssLegResult& l = c.leg_results[i];
                json leg = {{"compass_course", l.compass_course_deg}, {"true_heading", l.true_heading_deg},
                            {"deviation", l.deviation_deg},          {"m_deviation", l.m_deviation_deg},
                            {"residual", l.residual_deg},            {"drift_angle", l.drift_angle_deg},
                            {"flagged", l.flagged}};
                if (i < c.spans.size()) {
                    leg["start"] = c.spans[i].start_s;
                    leg["end"] = c.spans[i].end_s;
                }
                legs.push_back(leg);
            }
            vc["fit"] = {{"time", c.time_s},
                         {"first_leg_start", c.first_leg_start_s},
                         {"legs", c.legs},
                         {"distinct_courses", c.distinct_courses},
                         {"current",
                          {{"set", c.current.set_deg},
                           {"drift_kn", c.current.drift_kn},
                           {"east_kn", c.current.east_kn},
                           {"north_kn", c.current.north_kn},
                           {"set_sd", opt(c.current.set_sd_deg)},
                           {"drift_sd_kn", opt(c.current.drift_sd_kn)},
                           {"east_sd_kn", opt(c.current.east_sd_kn)},
                           {"north_sd_kn", opt(c.current.north_sd_kn)}}},
                         {"speed_through_water_kn", c.speed_kn},
                         {"speed_sd_kn", opt(c.speed_sd_kn)},
                         {"coefficients", coefficients_json(c.coefficients)},
                         {"std_errors", coefficients_json(c.std_errors)},
                         {"scatter_ratio", opt(c.scatter_ratio)},
                         {"latitude", opt(c.latitude_deg)},
                         {"longitude", opt(c.longitude_deg)},
                         {"variation", c.variation_deg},
                         {"warnings", c.warnings},
                         {"legs_detail", legs}};
        } else {
            vc["fit"] = nullptr;
        }
        vc["text"] = circle_reference_text(st, r.time_s);
        j["velocity_circle"] = vc;
    }
    return j.dump(indent);
}

std::string monitor_report_text(const MonitorReport& r) {
    std::string out;
    out.append(fmt::format("Deviation monitor{}: {} estimate, {} steady observations\n\n",
                           r.date.empty() ? std::string() : fmt::format(" ({})", r.date),
                           r.mode == EstimateMode::full ? "full (A-E)" : "single-course (B, C; A, D, E from the table)",
                           r.counts.observations));
    if (r.circle) {
        out.append(circle_reference_text(*r.circle, r.time_s)).append("\n");
        if (r.circle->fit)
            for (const std::string& w : r.circle->fit->warnings) out.append("  circle: ").append(w).append("\n");
        out.append("\n");
    }
    const CoefficientsDeg tab = to_degrees(r.table.coefficients);
    const auto est = as_array(r.estimate.coefficients), se = as_array(r.estimate.std_errors), t = as_array(tab);
    out.append("Coefficients (degrees = exact x 180/pi)\n         estimate   std. error      table     change\n");
    for (std::size_t i = 0; i < 5; ++i) {
        const bool estimated = r.mode == EstimateMode::full || i == 1 || i == 2;
        out.append(fmt::format("  {}   {:>9}°   {:>9}   {:>8}°  {:>9}\n", coefficient_names[i], format_number(est[i], 2, true),
                               estimated ? "±" + format_number(se[i], 2) + "°" : std::string("(table)"),
                               format_number(t[i], 2, true),
                               estimated ? format_number(est[i] - t[i], 2, true) + "°" : std::string()));
    }
    if (r.circle && r.circle->fit) {
        const MonitorCircle& c = *r.circle->fit;
        out.append(fmt::format("From the velocity circle of {} legs on {} compass courses{}; the course bins below hold "
                               "observations with a gyro (none here)\n\n",
                               c.legs, c.distinct_courses,
                               c.scatter_ratio ? fmt::format(", scatter {:.2f} of the legs' stated errors", *c.scatter_ratio)
                                               : std::string()));
    } else {
        out.append(fmt::format("Scatter of one observation {:.2f}°, {:.1f} effective observations; B and C {}\n\n",
                               r.estimate.sigma_deg, r.estimate.effective_observations,
                               r.single_course.determined ? "both determined" : "not yet separable (too few courses)"));
    }
    out.append(fmt::format("Coverage: {} of {} bins, largest empty arc {:.0f}°\n", r.occupied_bins, r.bins.size(),
                           r.largest_gap_deg));
    out.append("   bin       count   course   observed     s.e.      table   estimate\n");
    for (const auto& b : r.bins) {
        if (b.count == 0) continue;
        out.append(fmt::format("  {:03.0f}-{:03.0f}  {:>6}   {:05.1f}°  {:>9}  {:>7}  {:>9}  {:>9}\n", b.from_deg, b.to_deg,
                               b.count, b.compass_course_deg, ew(b.deviation_deg),
                               b.std_error_deg ? format_number(*b.std_error_deg, 2) + "°" : std::string("-"),
                               std::isfinite(b.table_deg) ? ew(b.table_deg) : std::string("-"),
                               std::isfinite(b.estimate_deg) ? ew(b.estimate_deg) : std::string("-")));
    }
    out.append(fmt::format("\nLargest drift from the table {:.2f}° on compass course {:05.1f}°; largest deviation {:.2f}° on "
                           "{:05.1f}°\n",
                           r.max_drift_deg, r.max_drift_course_deg, r.max_deviation_deg, r.max_deviation_course_deg));
    if (!r.worst_courses.empty()) {
        out.append("Worst courses\n");
        for (const auto& w : r.worst_courses)
            out.append(fmt::format("  {:05.1f}°  {:<8}  observed {:>8}  table {:>8}  difference {:>6}°{}\n", w.compass_course_deg,
                                   w.basis, ew(w.observed_deg), ew(w.table_deg), format_number(w.difference_deg, 2, true),
                                   w.std_error_deg ? " ±" + format_number(*w.std_error_deg, 2) + "°" : std::string()));
    }
    out.append("Alarms\n");
    bool any = false;
    for (const auto& a : r.alarms) {
        if (!a.active) continue;
        any = true;
        out.append(fmt::format("  ALARM {}: {}; {:.1f} SE beyond the limit\n", to_string(a.kind), a.message, a.sigmas));
    }
    if (!any) out.append("  none active\n");
    out.append(fmt::format("Recommendation: {}\n", r.recommendation_text));
    const auto& c = r.counts;
    std::string rej;
    for (std::size_t i = 0; i < reject_reason_count; ++i) {
        if (c.rejected[i] == 0) continue;
        if (!rej.empty()) rej.append(", ");
        rej.append(fmt::format("{} {}", to_string(static_cast<RejectReason>(i)), c.rejected[i]));
    }
    out.append(fmt::format("Counts: {} sentences ({} used, {} ignored, {} invalid, {} out of order), {} heading pairs "
                           "({} unpaired), {} windows: {} observations, rejected: {}\n",
                           c.sentences, c.used, c.ignored, c.invalid, c.out_of_order, c.pairs, c.unpaired, c.windows,
                           c.observations, rej.empty() ? std::string("none") : rej));
    if (c.hk_implausible)
        out.append(fmt::format("The magnetometer's H_k/H was implausible (outside 0.2–3) in {} windows and was not "
                               "used: check its unit (--magnetometer-unit, 100 for milligauss) and that it sits at "
                               "the compass\n",
                               c.hk_implausible));
    if (c.hk_observations)
        out.append(fmt::format("H_k/H from the magnetometer on {} of the observations: B and C from the seed's eqs. "
                               "(3) and (6) with the table's λ {:.4f}\n",
                               c.hk_observations, r.table.lambda));
    return out;
}

}  // namespace binnacle
