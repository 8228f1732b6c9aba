// The monitor's report: the estimates, the coverage, the bins, the alarms and the recommendation
// (monitor.hpp).
#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "binnacle/core/angle.hpp"
#include "binnacle/core/calendar.hpp"
#include "binnacle/core/error.hpp"
#include "binnacle/core/model.hpp"
#include "binnacle/monitor/monitor.hpp"
#include "monitor_detail.hpp"

namespace binnacle {

using namespace monitor_detail;

MonitorReport DeviationMonitor::report() const {
    const MonitorOptions& o = options_;
    MonitorReport r;
    r.time_s = last_time_;
    if (last_date_) r.date = iso_date(*last_date_);
    r.table = table_;
    r.counts = counts_;
    r.last_observation = last_observation_;
    r.alarms = alarms_;
    r.events = events_;

    // The state decayed to the last feed time.
    Information<2> bc = bc_;
    Information<5> full = full_;
    std::vector<BinState> bins = bins_;
    if (est_started_ && o.half_life_s > 0 && last_time_ > est_time_) {
        const double f = std::exp2(-(last_time_ - est_time_) / o.half_life_s);
        bc.decay(f);
        full.decay(f);
        for (auto& b : bins) b.decay(f);
    }
    const double kappa = o.prior_observations, s0 = deg_to_rad(o.sigma0_deg);
    const Solved sbc = solve_bc(bc, table_, kappa, s0);
    const Solved sfull = solve_full(full, table_, kappa, s0);
    const Coverage cov = coverage_of(bins, o.bin_width_deg);
    r.occupied_bins = cov.occupied;
    r.largest_gap_deg = cov.largest_gap_deg;

    auto fill = [](const Solved& s, bool is_full) {
        MonitorEstimate e;
        e.coefficients = to_degrees(s.c);
        auto se = [&](Eigen::Index i) { return rad_to_deg(std::sqrt(std::max(0.0, s.cov(i, i)))); };
        if (is_full) {
            e.std_errors = {se(0), se(1), se(2), se(3), se(4)};
        } else {
            e.std_errors = {0, se(0), se(1), 0, 0};
        }
        e.sigma_deg = rad_to_deg(s.sigma);
        e.effective_observations = s.weight;
        e.eigen_ratio = s.eigen_ratio;
        return e;
    };
    r.single_course = fill(sbc, false);
    r.single_course.determined = sbc.eigen_ratio >= o.bc_min_eigen_ratio;
    r.full = fill(sfull, true);
    r.full.determined = cov.occupied >= o.full_min_bins && cov.largest_gap_deg < 180.0 &&
                        sfull.eigen_ratio >= o.full_min_eigen_ratio;
    r.mode = r.full.determined ? EstimateMode::full : EstimateMode::single_course;
    r.estimate = r.full.determined ? r.full : r.single_course;
    // Without a gyro: the velocity circle's fit is the estimate in force (circle.cpp).
    std::optional<Solved> circle;
    if (!true_heading_used_) {
        MonitorCircleStatus st = circle_;
        st.window_s = o.circle_window_s;
        st.legs_in_window = static_cast<int>(std::count_if(circle_legs_.begin(), circle_legs_.end(), [&](const CircleLeg& l) {
            return l.span.end_s >= last_time_ - o.circle_window_s;
        }));
        if (!st.fit && st.why_no_fit.empty())
            st.why_no_fit = st.legs_found > 0 ? "no leg with a variation yet" : "no steady leg yet";
        if (st.fit) {
            const MonitorCircle& f = *st.fit;
            Solved s;
            s.c = from_degrees(f.coefficients);
            s.cov = Eigen::MatrixXd(5, 5);
            for (Eigen::Index i = 0; i < 5; ++i)
                for (Eigen::Index k = 0; k < 5; ++k) s.cov(i, k) = f.covariance[static_cast<std::size_t>(i * 5 + k)];
            s.weight = f.legs;
            circle = s;
            r.mode = EstimateMode::full;
            r.estimate.coefficients = f.coefficients;
            r.estimate.std_errors = f.std_errors;
            r.estimate.sigma_deg = 0;
            r.estimate.effective_observations = f.legs;
            r.estimate.eigen_ratio = 0;
            r.estimate.determined = true;
        }
        r.circle = std::move(st);
    }
    const bool full_curve = circle || r.full.determined;
    const Solved& active = circle ? *circle : r.full.determined ? sfull : sbc;
    const Coefficients est = active.c;

    for (std::size_t i = 0; i < bins.size(); ++i) {
        const BinState& b = bins[i];
        CourseBin cb;
        cb.from_deg = static_cast<double>(i) * o.bin_width_deg;
        cb.to_deg = cb.from_deg + o.bin_width_deg;
        cb.count = b.count;
        cb.weight = b.w;
        cb.compass_course_deg = (b.ws != 0 || b.wc != 0) ? wrap_360(rad_to_deg(std::atan2(b.ws, b.wc)))
                                                          : cb.from_deg + 0.5 * o.bin_width_deg;
        if (b.w > 0) {
            cb.deviation_deg = b.wd / b.w;
            const double neff = b.w * b.w / b.w2;
            if (b.count >= 2 && neff > 1.000001) {
                const double var = std::max(0.0, b.wdd / b.w - cb.deviation_deg * cb.deviation_deg) * neff / (neff - 1);
                cb.std_error_deg = std::sqrt(var / neff);
            }
        }
        const double kk = deg_to_rad(cb.compass_course_deg);
        cb.table_deg = rad_to_deg(deviation_at(table_.coefficients, kk).value_or(std::nan("")));
        cb.estimate_deg = rad_to_deg(deviation_at(est, kk).value_or(std::nan("")));
        r.bins.push_back(cb);
    }

    const Scan scan = scan_curve(active, full_curve, table_, o);
    r.max_drift_deg = rad_to_deg(scan.max_drift);
    r.max_drift_course_deg = rad_to_deg(scan.max_drift_course);
    r.max_deviation_deg = rad_to_deg(scan.max_dev);
    r.max_deviation_course_deg = rad_to_deg(scan.max_dev_course);

    // Worst courses: the estimate's, then the three bins (with data) farthest from the table.
    if (counts_.observations > 0 || circle) {
        WorstCourse wc;
        wc.compass_course_deg = r.max_drift_course_deg;
        const double kk = deg_to_rad(wc.compass_course_deg);
        wc.table_deg = rad_to_deg(deviation_at(table_.coefficients, kk).value_or(0));
        wc.observed_deg = rad_to_deg(deviation_at(est, kk).value_or(0));
        wc.difference_deg = wc.observed_deg - wc.table_deg;
        wc.std_error_deg = rad_to_deg(scan.max_drift_se);
        wc.basis = "estimate";
        r.worst_courses.push_back(wc);
    }
    std::vector<const CourseBin*> with_data;
    for (const auto& b : r.bins)
        if (b.weight >= 0.5 && std::isfinite(b.table_deg)) with_data.push_back(&b);
    std::sort(with_data.begin(), with_data.end(), [](const CourseBin* a, const CourseBin* b) {
        return std::abs(a->deviation_deg - a->table_deg) > std::abs(b->deviation_deg - b->table_deg);
    });
    for (std::size_t i = 0; i < with_data.size() && i < 3; ++i) {
        WorstCourse wc;
        wc.compass_course_deg = with_data[i]->compass_course_deg;
        wc.observed_deg = with_data[i]->deviation_deg;
        wc.table_deg = with_data[i]->table_deg;
        wc.difference_deg = wc.observed_deg - wc.table_deg;
        wc.std_error_deg = with_data[i]->std_error_deg;
        wc.basis = "bin";
        r.worst_courses.push_back(wc);
    }

    // Recommendation.
    auto active_alarm = [&](AlarmKind k) { return alarms_[static_cast<std::size_t>(k)].active; };
    const bool drift = active_alarm(AlarmKind::deviation_drift), limit = active_alarm(AlarmKind::deviation_limit),
               bm = active_alarm(AlarmKind::b_moved), cm = active_alarm(AlarmKind::c_moved),
               ade = active_alarm(AlarmKind::ade_moved);
    if (r.circle && !circle) {
        r.recommendation = Recommendation::insufficient_data;
        r.recommendation_text = fmt::format("insufficient data: no gyro, and no velocity circle yet ({})",
                                            r.circle->why_no_fit.empty() ? std::string("no steady leg yet")
                                                                         : r.circle->why_no_fit);
    } else if (!circle && counts_.observations < static_cast<std::uint64_t>(std::max(o.min_observations, 0))) {
        r.recommendation = Recommendation::insufficient_data;
        r.recommendation_text = fmt::format("insufficient data: {} steady observations of the {} needed", counts_.observations,
                                            o.min_observations);
    } else if (ade || (limit && !drift && !bm && !cm)) {
        r.recommendation = Recommendation::full_adjustment_due;
        r.recommendation_text =
            ade ? "full adjustment due: A, D or E moved from the table, so the single-course method no longer holds"
                : "full adjustment due: the deviation exceeds the limit although B and C hold";
    } else if (drift || limit || bm || cm) {
        r.recommendation = Recommendation::actualize_now;
        r.recommended_course_deg = last_observation_ ? std::optional<double>(last_observation_->compass_course_deg)
                                                     : std::nullopt;
        if (circle && !r.circle->fit->leg_results.empty())
            r.recommended_course_deg = r.circle->fit->leg_results.back().compass_course_deg;
        r.recommendation_text = fmt::format(
            "actualize now on this course (compass course {:05.1f}°): restore B and C by the single-course method",
            r.recommended_course_deg.value_or(0));
    } else {
        r.recommendation = Recommendation::table_holds;
        r.recommendation_text =
            circle ? fmt::format("table holds: velocity circle of {} legs, largest drift from the table {:.2f}°",
                                 r.circle->fit->legs, r.max_drift_deg)
                   : fmt::format("table holds: {} bins observed, largest drift from the table {:.2f}°", r.occupied_bins,
                                 r.max_drift_deg);
    }
    return r;
}

}  // namespace binnacle
