// The monitor's steady windows closed into observations, and each observation into the recursive
// estimates (eqs. (1), (3), (6)) with the forgetting of old ones (monitor.hpp).
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "binnacle/core/angle.hpp"
#include "binnacle/core/calendar.hpp"
#include "binnacle/core/error.hpp"
#include "binnacle/core/model.hpp"
#include "binnacle/monitor/monitor.hpp"
#include "binnacle/monitor/variation.hpp"
#include "binnacle/single_course/single_course.hpp"
#include "monitor_detail.hpp"

namespace binnacle {

using namespace monitor_detail;

void DeviationMonitor::close_window() {
    const MonitorOptions& o = options_;
    const auto& w = window_.samples;
    const std::size_t n = w.size();
    if (static_cast<int>(n) < o.min_samples) return reject(RejectReason::too_few_samples);
    const double t_first = w.front().t, t_last = w.back().t;

    // Unwrapped true and compass headings (continuous across 0/360).
    std::vector<double> ut(n), uc(n);
    ut[0] = w[0].true_deg;
    uc[0] = w[0].compass_deg;
    for (std::size_t i = 1; i < n; ++i) {
        ut[i] = ut[i - 1] + wrap_180(w[i].true_deg - w[i - 1].true_deg);
        uc[i] = uc[i - 1] + wrap_180(w[i].compass_deg - w[i - 1].compass_deg);
    }
    double mt = 0, mu = 0, mc = 0;
    for (std::size_t i = 0; i < n; ++i) {
        mt += w[i].t;
        mu += ut[i];
        mc += uc[i];
    }
    mt /= static_cast<double>(n);
    mu /= static_cast<double>(n);
    mc /= static_cast<double>(n);
    double stt = 0, stu = 0, suu = 0;
    for (std::size_t i = 0; i < n; ++i) {
        stt += (w[i].t - mt) * (w[i].t - mt);
        stu += (w[i].t - mt) * (ut[i] - mu);
        suu += (ut[i] - mu) * (ut[i] - mu);
    }
    double rate = 0;  // degrees per minute
    if (!window_.rot.empty()) {
        for (const auto& r : window_.rot) rate += r.value;
        rate /= static_cast<double>(window_.rot.size());
    } else if (stt > 0) {
        rate = 60.0 * stu / stt;
    }
    if (std::abs(rate) > o.max_rate_of_turn_deg_per_min) return reject(RejectReason::turning);
    const double heading_sd = std::sqrt(suu / static_cast<double>(n - 1));
    if (heading_sd > o.max_heading_sd_deg) return reject(RejectReason::spread);

    std::optional<double> speed;
    if (!window_.speed.empty()) {
        speed = window_.speed.front().value;
        for (const auto& v : window_.speed) speed = std::min(*speed, v.value);
    }
    if (o.min_speed_knots > 0) {
        if (!speed || !last_speed_ || t_last - last_speed_->t > o.max_fix_age_s) return reject(RejectReason::no_speed);
        if (*speed < o.min_speed_knots) return reject(RejectReason::slow);
    }

    std::optional<double> lat, lon;
    if (last_position_ && t_last - last_position_->t <= o.max_fix_age_s) {
        lat = last_position_->lat;
        lon = last_position_->lon;
    }
    double variation = 0;
    std::string variation_label;
    // H_k/H: the magnetometer's mean horizontal field over the model's H at the position and date.
    std::optional<double> hk_ratio;
    if (o.use_magnetometer && static_cast<int>(window_.hk.size()) >= std::max(1, o.min_magnetometer_samples) && lat &&
        last_date_ && o.model && !o.variation_function) {
        double sum = 0;
        for (const auto& h : window_.hk) sum += h.value;
        try {
            const double H = o.model->field(*lat, *lon, 0.0, decimal_year(*last_date_)).H;
            if (H > 0) hk_ratio = sum / static_cast<double>(window_.hk.size()) / H;
        } catch (const std::exception&) {
            hk_ratio.reset();
        }
        if (hk_ratio && !(*hk_ratio >= 0.2 && *hk_ratio <= 3.0)) {
            ++counts_.hk_implausible;
            hk_ratio.reset();
        }
    }
    switch (o.variation_source) {
        case VariationSource::model: {
            if (!lat) return reject(RejectReason::no_position);
            if (!last_date_) return reject(RejectReason::no_variation);
            const double year = decimal_year(*last_date_);
            const std::optional<double> v = model_variation_deg(o, *lat, *lon, year);
            if (!v) return reject(RejectReason::no_variation);
            variation = *v;
            variation_label = o.variation_function ? "variation from the caller's model" : "variation " + o.model->name();
            break;
        }
        case VariationSource::hdg_field: {
            double sum = 0;
            int k = 0;
            for (const auto& s : w)
                if (s.hdg_variation_deg) {
                    sum += *s.hdg_variation_deg;
                    ++k;
                }
            if (k == 0) return reject(RejectReason::no_variation);
            variation = sum / k;
            variation_label = "variation from HDG";
            break;
        }
        case VariationSource::fixed:
            variation = o.fixed_variation_deg;
            variation_label = "variation fixed";
            break;
    }

    // δ per sample, continuous about the first one; batch means for the standard error.
    std::vector<double> d(n);
    const double d0 = wrap_180(w[0].true_deg - variation - w[0].compass_deg);
    double md = 0;
    for (std::size_t i = 0; i < n; ++i) {
        d[i] = d0 + wrap_180(wrap_180(w[i].true_deg - variation - w[i].compass_deg) - d0);
        md += d[i];
    }
    md /= static_cast<double>(n);
    double sdd = 0;
    for (const double v : d) sdd += (v - md) * (v - md);
    const double sd = std::sqrt(sdd / static_cast<double>(n - 1));
    const int k = o.batches;
    std::vector<double> bsum(static_cast<std::size_t>(k), 0.0);
    std::vector<int> bn(static_cast<std::size_t>(k), 0);
    const double span = t_last - t_first;
    for (std::size_t i = 0; i < n; ++i) {
        int b = span > 0 ? static_cast<int>((w[i].t - t_first) / span * k) : 0;
        b = std::clamp(b, 0, k - 1);
        bsum[static_cast<std::size_t>(b)] += d[i];
        ++bn[static_cast<std::size_t>(b)];
    }
    std::vector<double> bm;
    for (int b = 0; b < k; ++b)
        if (bn[static_cast<std::size_t>(b)] > 0) bm.push_back(bsum[static_cast<std::size_t>(b)] / bn[static_cast<std::size_t>(b)]);
    double se = sd / std::sqrt(static_cast<double>(n));
    if (bm.size() >= 3) {
        double mb = 0;
        for (const double v : bm) mb += v;
        mb /= static_cast<double>(bm.size());
        double sb = 0;
        for (const double v : bm) sb += (v - mb) * (v - mb);
        se = std::sqrt(sb / static_cast<double>(bm.size() - 1) / static_cast<double>(bm.size()));
    }

    MonitorObservation obs;
    obs.time_s = mt;
    obs.duration_s = span;
    obs.samples = static_cast<int>(n);
    obs.compass_course_deg = wrap_360(mc);
    obs.true_heading_deg = wrap_360(mu);
    obs.deviation_deg = wrap_180(md);
    obs.std_error_deg = se;
    obs.sd_deg = sd;
    obs.rate_of_turn_deg_per_min = rate;
    obs.heading_sd_deg = heading_sd;
    obs.speed_knots = speed;
    obs.latitude_deg = lat;
    obs.longitude_deg = lon;
    obs.variation_deg = variation;
    obs.variation_source = o.variation_source;
    obs.hk_ratio = hk_ratio;
    std::string src = compass_label_;
    src.append("/").append(true_label_).append(", ").append(variation_label);
    obs.source = std::move(src);
    ++counts_.windows;
    window_.active = false;
    add_observation(obs);
}

void DeviationMonitor::flush() {
    resolve_pending(std::nullopt, 0);
    if (window_.active) reject(RejectReason::incomplete);
    if (circle_finder_ && !true_heading_used_) {
        circle_finder_->close_stretch();
        if (circle_finder_->has_legs()) take_circle_legs();
    }
}

void DeviationMonitor::decay_to(double t) {
    if (!est_started_) {
        est_started_ = true;
        est_time_ = t;
        return;
    }
    if (!(t > est_time_)) return;
    if (options_.half_life_s > 0) {
        const double f = std::exp2(-(t - est_time_) / options_.half_life_s);
        bc_.decay(f);
        full_.decay(f);
        for (auto& b : bins_) b.decay(f);
    }
    est_time_ = t;
}

void DeviationMonitor::add_observation(const MonitorObservation& observation) {
    if (!std::isfinite(observation.time_s) || !std::isfinite(observation.compass_course_deg) ||
        !std::isfinite(observation.deviation_deg) || std::abs(observation.deviation_deg) >= 90)
        throw InputError("an observation needs a finite time, compass course and a deviation within 90 degrees",
                         "monitor observation");
    MonitorObservation o = observation;
    o.compass_course_deg = wrap_360(o.compass_course_deg);
    decay_to(o.time_s);
    const double kk = deg_to_rad(o.compass_course_deg);
    const double d = deg_to_rad(o.deviation_deg);

    // Bins.
    auto bi = static_cast<std::size_t>(std::floor(o.compass_course_deg / options_.bin_width_deg));
    bi = std::min(bi, bins_.size() - 1);
    BinState& b = bins_[bi];
    ++b.count;
    b.w += 1;
    b.w2 += 1;
    b.wd += o.deviation_deg;
    b.wdd += o.deviation_deg * o.deviation_deg;
    const double sin_kk = std::sin(kk), cos_kk = std::cos(kk);  // once for the bin and both estimates
    b.ws += sin_kk;
    b.wc += cos_kk;

    update_estimates(o, sin_kk, cos_kk);
    ++counts_.observations;
    if (o.hk_ratio) ++counts_.hk_observations;
    observations_.push_back(o);
    while (observations_.size() > options_.kept_observations) observations_.pop_front();
    last_observation_ = o;
    (void)d;
    evaluate_alarms(o.time_s);
}

void DeviationMonitor::restore(const std::vector<MonitorObservation>& observations) {
    if (counts_.sentences != 0 || counts_.observations != 0 || est_started_)
        throw std::logic_error("DeviationMonitor::restore: the monitor has been fed already");
    if (observations.empty()) return;
    for (const MonitorObservation& o : observations) add_observation(o);
    // What on_true() does at the first true heading: the pairs are the reference, no velocity circle.
    true_heading_used_ = true;
    circle_finder_.reset();
    circle_legs_.clear();
    circle_ = MonitorCircleStatus{};
    last_time_ = observations.back().time_s;
    have_time_ = true;
}

void DeviationMonitor::update_estimates(const MonitorObservation& o, double sin_kk, double cos_kk) {
    const double kk = deg_to_rad(o.compass_course_deg);
    const double d = deg_to_rad(o.deviation_deg);
    // Full: eq. (1) linear in A…E, each row divided by ∂(1)/∂δ at the current estimate.
    {
        const double g = std::max(equation1_slope(full_estimate_, kk, d), 0.1);
        const Equation1Row row = equation1_row(kk, d);
        full_.add({row.a[0] / g, row.a[1] / g, row.a[2] / g, row.a[3] / g, row.a[4] / g}, row.rhs / g);
        full_estimate_ = solve_full(full_, table_, options_.prior_observations, deg_to_rad(options_.sigma0_deg)).c;
    }
    // B and C with the table's A, D, E: B sin KK + C cos KK = Δ₁ (eq. (3)).
    {
        const Coefficients& t = table_.coefficients;
        const double g = std::max(equation1_slope(bc_estimate_, kk, d), 0.1);
        const double delta1 = equation3_delta1(t, kk, d);
        bc_.add({sin_kk / g, cos_kk / g}, delta1 / g);
        if (o.hk_ratio) {
            // The seed's eq. (6): B cos KK − C sin KK = Δ₂ = H_k/(λH) − cos δ − A sin δ − D cos(2KK+δ)
            // + E sin(2KK+δ), exact; its noise is about hk_ratio_sd (relative), so the row is weighted
            // σ₀/hk_ratio_sd to stand beside the eq. (3) rows (noise ≈ σ₀ in radians of δ).
            const double f = deg_to_rad(options_.sigma0_deg) / options_.hk_ratio_sd;
            const double delta2 = equation6_delta2(t, table_.lambda, kk, d, *o.hk_ratio);
            bc_.add({f * cos_kk, -f * sin_kk}, f * delta2);
        }
        bc_estimate_ = solve_bc(bc_, table_, options_.prior_observations, deg_to_rad(options_.sigma0_deg)).c;
    }
}

}  // namespace binnacle
