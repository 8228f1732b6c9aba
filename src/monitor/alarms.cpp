// The monitor's alarms: drift from the table, the deviation limit, B, C and A/D/E moved, with hysteresis
// (monitor.hpp).
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "binnacle/core/angle.hpp"
#include "binnacle/core/calendar.hpp"
#include "binnacle/core/error.hpp"
#include "binnacle/core/model.hpp"
#include "binnacle/monitor/monitor.hpp"
#include "monitor_detail.hpp"

namespace binnacle {

using namespace monitor_detail;

namespace {

/// What one alarm looks at (degrees): its limit, the value held against it with its standard error, and
/// for the curve's alarms the compass course where the value is largest.
struct AlarmReading {
    double limit_deg = 0, value_deg = 0, se_deg = 0;
    std::optional<double> course_deg;
};

/// A curve alarm's reading: the scan's largest value over the compass courses (radians in, degrees out).
AlarmReading on_curve(const ScanItem& i, double limit_deg) {
    return {limit_deg, rad_to_deg(i.value), rad_to_deg(i.se), rad_to_deg(i.course)};
}

/// A coefficient's move from the table's (radians in, degrees out), its standard error from the solution's
/// covariance element (i, i).
AlarmReading moved(const Solved& s, double estimate, double table, Eigen::Index i, double limit_deg) {
    return {limit_deg, rad_to_deg(std::abs(estimate - table)), rad_to_deg(std::sqrt(s.cov(i, i))), std::nullopt};
}

std::string alarm_message(AlarmKind kind, const AlarmReading& r) {
    const std::string against = fmt::format("(limit {:.2f}°, SE {:.2f}°)", r.limit_deg, r.se_deg);
    switch (kind) {
        case AlarmKind::deviation_drift:
            return fmt::format("the deviation differs from the table's by {:.2f}° on compass course {:05.1f}° {}",
                               r.value_deg, r.course_deg.value_or(0), against);
        case AlarmKind::deviation_limit:
            return fmt::format("the deviation reaches {:.2f}° on compass course {:05.1f}° {}", r.value_deg,
                               r.course_deg.value_or(0), against);
        case AlarmKind::b_moved: return fmt::format("B moved by {:.2f}° from the table's {}", r.value_deg, against);
        case AlarmKind::c_moved: return fmt::format("C moved by {:.2f}° from the table's {}", r.value_deg, against);
        case AlarmKind::ade_moved: return fmt::format("A, D or E moved by {:.2f}° from the table's {}", r.value_deg, against);
    }
    return {};
}

}  // namespace

void DeviationMonitor::evaluate_alarms(double t) {
    if (counts_.observations < static_cast<std::uint64_t>(std::max(options_.min_observations, 0))) return;
    const MonitorOptions& o = options_;
    const double kappa = o.prior_observations, s0 = deg_to_rad(o.sigma0_deg);
    const Solved bc = solve_bc(bc_, table_, kappa, s0);
    const Solved full = solve_full(full_, table_, kappa, s0);
    const Coverage cov = coverage_of(bins_, o.bin_width_deg);
    const bool full_mode = cov.occupied >= o.full_min_bins && cov.largest_gap_deg < 180.0 &&
                           full.eigen_ratio >= o.full_min_eigen_ratio;
    update_alarms(alarms_, events_, full_mode ? full : bc, full_mode, table_, o, t);
}

void monitor_detail::update_alarms(std::vector<Alarm>& alarms, std::vector<AlarmEvent>& events, const Solved& s,
                                   bool full_mode, const CompassTable& table, const MonitorOptions& o, double t) {
    const Scan scan = scan_curve(s, full_mode, table, o);
    const std::size_t iB = full_mode ? 1 : 0, iC = full_mode ? 2 : 1;

    for (Alarm& a : alarms) {
        AlarmReading r;
        switch (a.kind) {
            case AlarmKind::deviation_drift: r = on_curve(scan.drift, o.drift_limit_deg); break;
            case AlarmKind::deviation_limit: r = on_curve(scan.dev, o.deviation_limit_deg); break;
            case AlarmKind::b_moved:
                r = moved(s, s.c.B, table.coefficients.B, static_cast<Eigen::Index>(iB), o.coefficient_limit_deg);
                break;
            case AlarmKind::c_moved:
                r = moved(s, s.c.C, table.coefficients.C, static_cast<Eigen::Index>(iC), o.coefficient_limit_deg);
                break;
            case AlarmKind::ade_moved:
                // A, D, E are estimated only in full mode; the one nearest to (or furthest past) its limit
                // in standard errors speaks for the three.
                r.limit_deg = o.coefficient_limit_deg;
                if (full_mode) {
                    const AlarmReading each[] = {
                        moved(s, s.c.A, table.coefficients.A, 0, o.coefficient_limit_deg),
                        moved(s, s.c.D, table.coefficients.D, 3, o.coefficient_limit_deg),
                        moved(s, s.c.E, table.coefficients.E, 4, o.coefficient_limit_deg)};
                    double best = -std::numeric_limits<double>::infinity();
                    for (const AlarmReading& e : each) {
                        const double score = e.se_deg > 0 ? (e.value_deg - e.limit_deg) / e.se_deg : e.value_deg - e.limit_deg;
                        if (score > best) {
                            best = score;
                            r = e;
                        }
                    }
                }
                break;
        }
        const double value = r.value_deg, se = r.se_deg;
        const std::optional<double> course = r.course_deg;
        a.limit_deg = r.limit_deg;
        a.value_deg = value;
        a.std_error_deg = se;
        a.sigmas = se > 0 ? (value - a.limit_deg) / se : (value > a.limit_deg ? std::numeric_limits<double>::infinity() : 0.0);
        a.compass_course_deg = course;
        if (!a.active && value > a.limit_deg && value - a.limit_deg >= o.alarm_sigma * se && se <= o.max_alarm_se_deg) {
            a.active = true;
            a.raised_time_s = t;
            events.push_back({t, a.kind, true, value, se, course});
        } else if (a.active && value < a.limit_deg - o.hysteresis_deg) {
            a.active = false;
            events.push_back({t, a.kind, false, value, se, course});
        }
        a.message = alarm_message(a.kind, r);
    }
}

}  // namespace binnacle
