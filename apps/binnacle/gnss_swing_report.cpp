// The report of `binnacle swing gnss` (gnss_swing_report.hpp).
#include "gnss_swing_report.hpp"

#include <algorithm>
#include <array>

#include <fmt/format.h>

#include "binnacle/core/angle.hpp"
#include "binnacle/core/calendar.hpp"
#include "binnacle/core/table.hpp"
#include "binnacle/core/text.hpp"
#include "binnacle/version.hpp"
#include "cli_common.hpp"
#include "report.hpp"

namespace binnacle::cli {

namespace {

using json = nlohmann::ordered_json;

json optnum(const std::optional<double>& v) { return v ? number_or_null(*v) : json(nullptr); }

std::string num(double v, int decimals, bool plus = false) { return format_number(v, decimals, plus); }

std::string pm(const std::optional<double>& sd, int decimals, const char* unit) {
    return sd ? fmt::format(" \u00b1 {}{}", num(*sd, decimals), unit) : std::string();
}

}  // namespace

json gnss_swing_json(const GnssSwing& g, const GnssSwingReport& r) {
    json j;
    j["software"] = {{"name", "binnacle"}, {"version", version_string}};
    j["input"] = r.input;
    j["method"] = "gnss-velocity-circle";
    // When and where: what observe cog --current-from checks the fit's age and distance by.
    j["time"] = r.unix_time_s ? json(calendar::format_iso_timestamp_ms(static_cast<std::int64_t>(std::llround(*r.unix_time_s * 1000.0))))
                              : json(nullptr);
    j["position"] = r.position ? json{{"lat", r.position->lat_deg}, {"lon", r.position->lon_deg}} : json(nullptr);
    j["coefficients"] = to_json(to_degrees(g.swing.coefficients));
    j["std_errors"] = g.swing.std_errors ? to_json(to_degrees(*g.swing.std_errors)) : json(nullptr);
    const Coefficients& c = g.swing.coefficients;
    j["exact_coefficients"] = {{"A", c.A}, {"B", c.B}, {"C", c.C}, {"D", c.D}, {"E", c.E}};
    const GnssCurrent& cur = g.current;
    j["current"] = {{"set", cur.set_deg},          {"drift_kn", cur.drift_kn},
                    {"east_kn", cur.east_kn},      {"north_kn", cur.north_kn},
                    {"set_sd", optnum(cur.set_sd_deg)}, {"drift_sd_kn", optnum(cur.drift_sd_kn)},
                    {"east_sd_kn", optnum(cur.east_sd_kn)}, {"north_sd_kn", optnum(cur.north_sd_kn)}};
    j["speed_through_water_kn"] = g.speed_kn;
    j["speed_through_water_sd_kn"] = optnum(g.speed_sd_kn);
    j["variation"] = r.variation.deg;
    j["m_variation"] = r.variation.m_deg;
    j["variation_source"] = r.variation.how;
    j["scatter_ratio"] = optnum(g.scatter_ratio);
    j["equations"] = g.equations;
    j["unknowns"] = g.unknowns;
    j["iterations"] = g.iterations;
    j["options"] = {{"cog_sd", r.options.cog_sd_deg},       {"sog_sd_kn", r.options.sog_sd_kn},
                    {"speed_sd_kn", r.options.speed_sd_kn}, {"compass_sd", r.options.compass_sd_deg},
                    {"flag_sigma", r.options.flag_sigma}};
    j["residual_rms"] = g.swing.residual_rms_deg;
    j["sigma"] = optnum(g.swing.sigma_deg);
    j["M"] = rad_to_deg(g.swing.seed.M);
    j["N"] = g.swing.seed.N;
    j["U"] = rad_to_deg(g.swing.seed.U);
    j["V"] = g.swing.seed.V;
    json legs = json::array();
    for (std::size_t i = 0; i < g.legs.size(); ++i) {
        const GnssLegResult& l = g.legs[i];
        const GnssLeg& in = r.legs.at(i);  // the leg as read: COG, SOG, note
        legs.push_back({{"line", l.line},
                        {"compass_course", l.compass_course_deg},
                        {"cog", in.cog_deg},
                        {"sog", in.sog_kn},
                        {"true_heading", l.true_heading_deg},
                        {"deviation", l.deviation_deg},
                        {"m_deviation", l.m_deviation_deg},
                        {"fitted", l.fitted_deg},
                        {"residual", l.residual_deg},
                        {"along_residual_kn", l.along_residual_kn},
                        {"across_residual_kn", l.across_residual_kn},
                        {"drift_angle", l.drift_angle_deg},
                        {"whitened", l.whitened},
                        {"flagged", l.flagged},
                        {"note", in.note}});
    }
    j["legs"] = legs;
    if (g.reference_check) {
        const GnssReferenceCheck& k = *g.reference_check;
        j["reference"] = {{"compass_course", k.reference.compass_course_deg},
                          {"deviation", k.reference.deviation_deg},
                          {"sd", k.reference.sd_deg},
                          {"circle", k.circle_deg},
                          {"circle_sd", k.circle_sd_deg},
                          {"difference", k.difference_deg},
                          {"z", k.z}};
    }
    if (r.monte_carlo) {
        const GnssSwingMonteCarlo& m = *r.monte_carlo;
        j["monte_carlo"] = {{"runs", m.runs},
                            {"failed", m.failed},
                            {"seed", r.monte_carlo_seed},
                            {"std_errors", to_json(m.coefficients_sd)},
                            {"east_sd_kn", m.east_sd_kn},
                            {"north_sd_kn", m.north_sd_kn},
                            {"drift_sd_kn", m.drift_sd_kn},
                            {"set_sd", m.set_sd_deg},
                            {"speed_sd_kn", m.speed_sd_kn}};
    }
    j["table"] = table_json(deviation_table(g.swing.coefficients, r.step_deg));
    std::vector<std::string> warnings = r.variation.warnings;
    warnings.insert(warnings.end(), g.warnings.begin(), g.warnings.end());
    j["warnings"] = warnings;
    if (r.log) {
        const GnssLogSummary& m = r.log->summary;
        json spans = json::array();
        for (const GnssLogLegSpan& sp : r.log->spans)
            spans.push_back({{"first_line", sp.first_line}, {"last_line", sp.last_line},
                             {"duration_s", sp.end_s - sp.start_s}, {"compass_samples", sp.compass_samples},
                             {"heading_sd", sp.heading_sd_deg}});
        json rejected = json::array();
        for (const GnssLogRejection& x : m.rejected)
            rejected.push_back({{"reason", to_string(x.reason)}, {"first_line", x.first_line},
                                {"last_line", x.last_line}, {"compass_course", x.compass_course_deg}});
        j["log"] = {{"lines", m.lines},
                    {"compass_source", m.compass_source},
                    {"gnss_source", m.gnss_source},
                    {"gyro_present", m.gyro_present},
                    {"stretches", m.stretches},
                    {"legs", spans},
                    {"rejected", rejected}};
    }
    return j;
}

std::string gnss_swing_text(const GnssSwing& g, const GnssSwingReport& r) {
    const int d = r.decimals;
    std::string s;
    s += fmt::format("GNSS swing of {}: {} legs; the current and the speed through the water from the velocity circle\n",
                     r.input, g.legs.size());
    s += fmt::format("Variation {} ({})\n", format_correction(Correction::from_degrees(r.variation.deg), d),
                     r.variation.how);
    if (r.log) {
        const GnssLogSummary& m = r.log->summary;
        s += fmt::format("Legs found in the log: {} of {} steady stretches of {} with {}{} ({} rejected: {} too short, "
                         "{} too slow, {} without GNSS)\n",
                         r.log->legs.size(), m.stretches, m.compass_source, m.gnss_source,
                         m.gyro_present ? fmt::format("; the log has a gyro ({}), not used", m.gyro_source) : "",
                         m.rejected.size(), m.rejected_count(GnssLogRejection::Reason::too_short),
                         m.rejected_count(GnssLogRejection::Reason::slow),
                         m.rejected_count(GnssLogRejection::Reason::no_gnss));
    }
    s += "\n";
    const GnssCurrent& cur = g.current;
    s += fmt::format("Current: set {}{} true (towards), drift {}{} kn (east {} kn, north {} kn)\n",
                     format_course(Course::from_degrees(cur.set_deg), d), pm(cur.set_sd_deg, d, "\u00b0"),
                     num(cur.drift_kn, d), pm(cur.drift_sd_kn, d, ""), num(cur.east_kn, d, true),
                     num(cur.north_kn, d, true));
    s += fmt::format("Speed through the water {}{} kn\n", num(g.speed_kn, d), pm(g.speed_sd_kn, d, ""));
    s += fmt::format("{} equations, {} unknowns", g.equations, g.unknowns);
    if (g.scatter_ratio)
        s += fmt::format(", scatter {} times what the legs' stated errors expect", num(*g.scatter_ratio, 2));
    s += "\n\n";
    s += "Coefficients (exact model; degrees = exact coefficient x 180/pi)\n";
    s += fmt::format("  {:<3}{:>10}{:>13}\n", "", "value", "std. error");
    const auto v = as_array(to_degrees(g.swing.coefficients));
    const std::optional<std::array<double, 5>> se =
        g.swing.std_errors ? std::optional(as_array(to_degrees(*g.swing.std_errors))) : std::nullopt;
    const char* names[] = {"A", "B", "C", "D", "E"};
    for (std::size_t i = 0; i < 5; ++i)
        s += fmt::format("  {:<3}{:>9}\u00b0{:>12}\n", names[i], num(v[i], d, true),
                         se ? "\u00b1" + num((*se)[i], d) + "\u00b0" : std::string("-"));
    s += fmt::format("Kept for the single-course method: M = A - E = {:+.3f}\u00b0, N = 1 + D = {:.5f}, "
                     "U = A + E = {:+.3f}\u00b0, V = 1 - D = {:.5f}\n",
                     rad_to_deg(g.swing.seed.M), g.swing.seed.N, rad_to_deg(g.swing.seed.U), g.swing.seed.V);
    s += "\nLegs (true heading from the circle; drift angle = COG - true heading, what COG taken for the heading "
         "would be off by)\n";
    s += fmt::format("  {:>6}  {:>8}  {:>6}  {:>9}  {:>9}  {:>7}  {:>9}  {:>9}  {:>8}\n", "course", "COG", "SOG",
                     "true hdg", "deviation", "m", "fitted", "residual", "drift");
    for (std::size_t i = 0; i < g.legs.size(); ++i) {
        const GnssLegResult& l = g.legs[i];
        const GnssLeg& in = r.legs.at(i);
        s += fmt::format("  {:>6}  {:>8}  {:>6}  {:>9}  {:>9}  {:>6}\u00b0  {:>9}  {:>8}\u00b0  {:>7}\u00b0{}{}\n",
                         format_course(Course::from_degrees(l.compass_course_deg)),
                         format_course(Course::from_degrees(in.cog_deg), d), num(in.sog_kn, d),
                         format_course(Course::from_degrees(l.true_heading_deg), d),
                         format_correction(Correction::from_degrees(l.deviation_deg), d), num(l.m_deviation_deg, d),
                         format_correction(Correction::from_degrees(l.fitted_deg), d), num(l.residual_deg, d, true),
                         num(l.drift_angle_deg, d, true),
                         l.flagged ? fmt::format("  <-- beyond {:g} sigma (line {})", r.options.flag_sigma, l.line)
                                   : std::string(),
                         in.note.empty() ? std::string() : "  " + quote_input(in.note));
    }
    if (g.reference_check) {
        const GnssReferenceCheck& k = *g.reference_check;
        s += fmt::format("\nReference on compass course {}: deviation {} \u00b1 {}\u00b0 observed, {} \u00b1 {}\u00b0 from "
                         "the legs alone: difference {}\u00b0 ({} standard errors); then used as one more equation\n",
                         format_course(Course::from_degrees(k.reference.compass_course_deg)),
                         format_correction(Correction::from_degrees(k.reference.deviation_deg), d),
                         num(k.reference.sd_deg, d), format_correction(Correction::from_degrees(k.circle_deg), d),
                         num(k.circle_sd_deg, d), num(k.difference_deg, d, true), num(k.z, 1, true));
    }
    if (r.monte_carlo) {
        const GnssSwingMonteCarlo& m = *r.monte_carlo;
        const auto sd = as_array(m.coefficients_sd);
        s += fmt::format("\nMonte Carlo: {} runs ({} refused): std. errors A {}\u00b0, B {}\u00b0, C {}\u00b0, D {}\u00b0, "
                         "E {}\u00b0; current east {} kn, north {} kn, drift {} kn, set {}\u00b0; speed {} kn\n",
                         m.runs, m.failed, num(sd[0], d), num(sd[1], d), num(sd[2], d), num(sd[3], d), num(sd[4], d),
                         num(m.east_sd_kn, d), num(m.north_sd_kn, d), num(m.drift_sd_kn, d), num(m.set_sd_deg, d),
                         num(m.speed_sd_kn, d));
    }
    s += fmt::format("\nDeviation table (every {:g}\u00b0 of compass course)\n", r.step_deg);
    s += format_table_text(deviation_table(g.swing.coefficients, r.step_deg), TableEntry::compass);
    s += "\n" + largest_text(largest_deviation(g.swing.coefficients)) + "\n";
    for (const auto& w : r.variation.warnings) s += "warning: " + w + "\n";
    for (const auto& w : g.warnings) s += "warning: " + w + "\n";
    return s;
}

}  // namespace binnacle::cli
