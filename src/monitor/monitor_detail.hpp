// The monitor's shared internals (private to src/monitor/): the solved estimators and the scan of their
// curve (solver.cpp), the coverage of the course bins, the NMEA date in the calendar's terms.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "binnacle/core/calendar.hpp"
#include "binnacle/core/coefficients.hpp"
#include "binnacle/monitor/monitor.hpp"

namespace binnacle::monitor_detail {

/// A solved estimator: coefficients (exact), covariance (of the estimated ones), σ̂ (radians).
struct Solved {
    Coefficients c;
    Eigen::MatrixXd cov;
    double sigma = 0;
    double weight = 0;
    double eigen_ratio = 0;
};

/// B and C (the table's A, D, E kept) from the eq. (3)/(6) information, κ the prior's weight in
/// observations, σ₀ in radians.
Solved solve_bc(const DeviationMonitor::Information<2>& info, const CompassTable& table, double kappa,
                double sigma0_rad);
/// A…E from the eq. (1) information.
Solved solve_full(const DeviationMonitor::Information<5>& info, const CompassTable& table, double kappa,
                  double sigma0_rad);

/// δ on compass course KK (radians) by eq. (1), or nullopt where it has no solution.
std::optional<double> deviation_at(const Coefficients& c, double kk_rad);

/// Standard error (radians) of δ(KK) of the solved estimate: dδ/dc = a/g from eq. (1).
double deviation_se(const Solved& s, bool full, double kk, double dev);

/// The curve of the solved estimate against the table, on a 1° scan. For each of the drift and the
/// deviation: `value` is the largest over the courses whose SE is at most `max_se`, except that when some
/// course shows a significant excess (value − limit ≥ z·SE) the course with the largest (value − limit)/SE
/// is reported instead; `raise` says whether one did. Radians.
struct ScanItem {
    double value = 0, se = 0, course = 0;
    bool raise = false;
};
struct Scan {
    ScanItem drift, dev;
    double max_drift = 0, max_drift_course = 0, max_drift_se = 0;  // over all courses
    double max_dev = 0, max_dev_course = 0;
};

Scan scan_curve(const Solved& s, bool full, const CompassTable& table, const MonitorOptions& o);

/// The alarms held against the solved estimate `s` (A…E when `full`, else B and C with the table's A, D,
/// E) at feed time t: each alarm's reading updated, raised or cleared (events appended). alarms.cpp.
void update_alarms(std::vector<Alarm>& alarms, std::vector<AlarmEvent>& events, const Solved& s, bool full,
                   const CompassTable& table, const MonitorOptions& o, double t);

/// The report's line on the velocity circle (circle.cpp): its legs, span, current and speed, or why there is
/// no circle yet. `now_s`: the report's time.
std::string circle_reference_text(const MonitorCircleStatus& status, double now_s);

/// The course bins with weight (at least half an observation): how many, and the largest empty arc, degrees.
struct Coverage {
    int occupied = 0;
    double largest_gap_deg = 360;
};

template <class Bins>
Coverage coverage_of(const Bins& bins, double width) {
    std::vector<double> centres;
    for (std::size_t i = 0; i < bins.size(); ++i)
        if (bins[i].w >= 0.5) centres.push_back((static_cast<double>(i) + 0.5) * width);
    Coverage c;
    c.occupied = static_cast<int>(centres.size());
    if (centres.size() >= 2) {
        double gap = 360.0 - (centres.back() - centres.front());
        for (std::size_t i = 1; i < centres.size(); ++i) gap = std::max(gap, centres[i] - centres[i - 1]);
        c.largest_gap_deg = gap;
    }
    return c;
}

/// A GNSS (RMC, VTG) or THS mode whose value may be used: absent (before NMEA 2.3), autonomous,
/// differential, precise, RTK or float RTK; not estimated (dead reckoning), manual, simulator or not valid.
inline bool usable_mode(const std::optional<nmea::Mode>& m) {
    if (!m) return true;
    switch (*m) {
        case nmea::Mode::autonomous:
        case nmea::Mode::differential:
        case nmea::Mode::precise:
        case nmea::Mode::rtk:
        case nmea::Mode::float_rtk:
            return true;
        default:
            return false;
    }
}

inline calendar::CivilDate civil(const nmea::Date& d) { return {d.year, d.month, d.day}; }

inline double decimal_year(const nmea::Date& d) { return calendar::decimal_year(civil(d)); }

inline std::string iso_date(const nmea::Date& d) { return calendar::format_iso_date(civil(d)); }

}  // namespace binnacle::monitor_detail
