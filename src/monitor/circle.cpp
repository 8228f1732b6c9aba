// The monitor without a gyro (monitor.hpp, docs/monitor.md §Without a gyro): the feed's steady legs
// (gnss_log.hpp, streaming), each with the monitor's variation, kept over a rolling window and fitted by
// the velocity circle (core/gnss_swing.hpp) each time a leg ends; the alarms held against that fit.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "binnacle/core/angle.hpp"
#include "binnacle/core/error.hpp"
#include "binnacle/monitor/monitor.hpp"
#include "binnacle/monitor/variation.hpp"
#include "monitor_detail.hpp"

namespace binnacle {

using namespace monitor_detail;

namespace {

/// "47 min", "2 h 05 min": a span of feed time for the report.
std::string span_text(double s) {
    const long m = std::lround(std::max(0.0, s) / 60.0);
    if (m < 60) return fmt::format("{} min", m);
    return fmt::format("{} h {:02} min", m / 60, m % 60);
}

}  // namespace

void DeviationMonitor::feed_circle(double t, const nmea::Sentence& sentence) {
    if (!circle_finder_) return;
    circle_finder_->feed(t, sentence, static_cast<long>(counts_.sentences));
    if (circle_finder_->has_legs()) take_circle_legs();
}

void DeviationMonitor::take_circle_legs() {
    const MonitorOptions& o = options_;
    GnssLogLegs got = circle_finder_->take_legs();
    for (const GnssLogRejection& x : got.summary.rejected) {
        const auto i = static_cast<std::size_t>(x.reason);
        if (i < circle_.rejected.size()) ++circle_.rejected[i];
    }
    if (got.legs.empty()) return;
    double newest = 0;
    for (std::size_t i = 0; i < got.legs.size(); ++i) {
        GnssLeg leg = got.legs[i];
        const GnssLogLegSpan& span = got.spans[i];
        ++circle_.legs_found;
        // The leg's variation from the monitor's source, as the windows take theirs: the model at the leg's
        // mean position and the feed's date, the fixed value, or the sender's (HDG's, else RMC's) field.
        std::optional<double> v;
        switch (o.variation_source) {
            case VariationSource::model:
                if (span.latitude_deg && span.longitude_deg && last_date_)
                    v = model_variation_deg(o, *span.latitude_deg, *span.longitude_deg, decimal_year(*last_date_));
                break;
            case VariationSource::hdg_field: v = span.sender_variation_deg; break;
            case VariationSource::fixed: v = o.fixed_variation_deg; break;
        }
        if (!v) {
            ++circle_.legs_without_variation;
            continue;
        }
        leg.variation_deg = *v;
        circle_legs_.push_back({std::move(leg), span});
        newest = std::max(newest, span.end_s);
    }
    if (circle_legs_.empty() || newest == 0) return;
    while (!circle_legs_.empty() && circle_legs_.front().span.end_s < newest - o.circle_window_s) circle_legs_.pop_front();
    fit_circle(newest);
}

void DeviationMonitor::fit_circle(double t) {
    const MonitorOptions& o = options_;
    std::vector<GnssLeg> legs;
    legs.reserve(circle_legs_.size());
    for (const CircleLeg& l : circle_legs_) legs.push_back(l.leg);
    const double span = t - circle_legs_.front().span.start_s;
    GnssSwing sw;
    try {
        sw = gnss_swing(legs, o.circle_swing);
    } catch (const InputError& e) {
        circle_.why_no_fit = fmt::format("{} leg{} in the last {}: {}", legs.size(), legs.size() == 1 ? "" : "s",
                                         span_text(span), e.reason());
        return;
    }
    circle_.why_no_fit.clear();
    MonitorCircle c;
    c.time_s = t;
    c.window_s = o.circle_window_s;
    c.first_leg_start_s = circle_legs_.front().span.start_s;
    c.legs = static_cast<int>(legs.size());
    c.distinct_courses = sw.swing.distinct_headings;
    c.current = sw.current;
    c.speed_kn = sw.speed_kn;
    c.speed_sd_kn = sw.speed_sd_kn;
    c.coefficients = to_degrees(sw.swing.coefficients);
    if (sw.swing.std_errors) c.std_errors = to_degrees(*sw.swing.std_errors);
    c.covariance = sw.coefficient_covariance;
    c.scatter_ratio = sw.scatter_ratio;
    c.warnings = sw.warnings;
    c.leg_results = sw.legs;
    double lat = 0, lon_s = 0, lon_c = 0, var = 0;
    int np = 0;
    for (const CircleLeg& l : circle_legs_) {
        c.spans.push_back(l.span);
        var += l.leg.variation_deg.value_or(0);
        if (l.span.latitude_deg && l.span.longitude_deg) {
            lat += *l.span.latitude_deg;
            lon_s += std::sin(deg_to_rad(*l.span.longitude_deg));
            lon_c += std::cos(deg_to_rad(*l.span.longitude_deg));
            ++np;
        }
    }
    c.variation_deg = var / static_cast<double>(circle_legs_.size());
    if (np > 0) {
        c.latitude_deg = lat / np;
        c.longitude_deg = rad_to_deg(std::atan2(lon_s, lon_c));
    }
    circle_.fit = std::move(c);

    // The alarms against the circle's A…E with their joint covariance.
    Solved s;
    s.c = sw.swing.coefficients;
    s.cov = Eigen::MatrixXd(5, 5);
    for (int r = 0; r < 5; ++r)
        for (int k = 0; k < 5; ++k) s.cov(r, k) = sw.coefficient_covariance[static_cast<std::size_t>(r * 5 + k)];
    s.sigma = deg_to_rad(sw.swing.sigma_deg.value_or(0));
    s.weight = static_cast<double>(legs.size());
    s.eigen_ratio = 1;
    update_alarms(alarms_, events_, s, true, table_, o, t);
}

std::string monitor_detail::circle_reference_text(const MonitorCircleStatus& st, double now_s) {
    if (!st.fit) {
        return fmt::format("heading reference: velocity circle (no gyro): no circle yet: {}",
                           st.why_no_fit.empty() ? std::string("no steady leg yet") : st.why_no_fit);
    }
    const MonitorCircle& c = *st.fit;
    std::string out = fmt::format(
        "heading reference: velocity circle (no gyro): {} legs in the last {}, current {:.2f}{} kn setting {:03.0f}°{}",
        c.legs, span_text(c.time_s - c.first_leg_start_s), c.current.drift_kn,
        c.current.drift_sd_kn ? fmt::format(" ± {:.2f}", *c.current.drift_sd_kn) : std::string(), c.current.set_deg,
        c.current.set_sd_deg ? fmt::format(" ± {:.0f}°", *c.current.set_sd_deg) : std::string());
    out.append(fmt::format(", speed through the water {:.2f} kn", c.speed_kn));
    if (now_s - c.time_s >= 60) out.append(fmt::format(" (fitted {} ago)", span_text(now_s - c.time_s)));
    if (!st.why_no_fit.empty()) out.append(fmt::format("; since then no fit: {}", st.why_no_fit));
    return out;
}

}  // namespace binnacle
