// Live deviation monitoring from NMEA 0183 (monitor.hpp, docs/monitor.md).
#include "binnacle/monitor/monitor.hpp"
#include "binnacle/single_course/single_course.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>

#include <Eigen/Dense>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "binnacle/core/angle.hpp"
#include "binnacle/core/calendar.hpp"
#include "binnacle/core/error.hpp"
#include "binnacle/core/model.hpp"

namespace binnacle {

// ---------------------------------------------------------------------------------------------------
// Names

std::string to_string(RejectReason r) {
    switch (r) {
        case RejectReason::gap: return "gap";
        case RejectReason::too_few_samples: return "too_few_samples";
        case RejectReason::turning: return "turning";
        case RejectReason::spread: return "spread";
        case RejectReason::slow: return "slow";
        case RejectReason::no_speed: return "no_speed";
        case RejectReason::no_position: return "no_position";
        case RejectReason::no_variation: return "no_variation";
        case RejectReason::incomplete: return "incomplete";
    }
    return "unknown";
}

std::string to_string(VariationSource s) {
    switch (s) {
        case VariationSource::model: return "model";
        case VariationSource::hdg_field: return "hdg_field";
        case VariationSource::fixed: return "fixed";
    }
    return "unknown";
}

std::string to_string(EstimateMode m) { return m == EstimateMode::full ? "full" : "single_course"; }

std::string to_string(AlarmKind k) {
    switch (k) {
        case AlarmKind::deviation_drift: return "deviation_drift";
        case AlarmKind::deviation_limit: return "deviation_limit";
        case AlarmKind::b_moved: return "b_moved";
        case AlarmKind::c_moved: return "c_moved";
        case AlarmKind::ade_moved: return "ade_moved";
    }
    return "unknown";
}

std::string to_string(Recommendation r) {
    switch (r) {
        case Recommendation::insufficient_data: return "insufficient_data";
        case Recommendation::table_holds: return "table_holds";
        case Recommendation::actualize_now: return "actualize_now";
        case Recommendation::full_adjustment_due: return "full_adjustment_due";
    }
    return "unknown";
}

// ---------------------------------------------------------------------------------------------------
// The information form

template <int N>
void DeviationMonitor::Information<N>::decay(double factor) noexcept {
    for (double& v : lambda) v *= factor;
    for (double& v : eta) v *= factor;
    yy *= factor;
    weight *= factor;
}

template <int N>
void DeviationMonitor::Information<N>::add(const std::array<double, N>& j, double y) noexcept {
    for (int r = 0; r < N; ++r) {
        for (int c = 0; c < N; ++c) lambda[static_cast<std::size_t>(r * N + c)] += j[r] * j[c];
        eta[static_cast<std::size_t>(r)] += j[r] * y;
    }
    yy += y * y;
    weight += 1.0;
}

template struct DeviationMonitor::Information<2>;
template struct DeviationMonitor::Information<5>;

namespace {

constexpr std::size_t kinds = 5;
constexpr std::array<AlarmKind, kinds> all_kinds = {AlarmKind::deviation_drift, AlarmKind::deviation_limit,
                                                    AlarmKind::b_moved, AlarmKind::c_moved, AlarmKind::ade_moved};

/// A solved estimator: coefficients (exact), covariance (of the estimated ones), σ̂ (radians).
struct Solved {
    Coefficients c;
    Eigen::MatrixXd cov;
    double sigma = 0;
    double weight = 0;
    double eigen_ratio = 0;
};

/// x = (Λ + κI)⁻¹(η + κ p); RSS = yy − 2xᵀη + xᵀΛx; σ̂² = (RSS + σ₀²)/(max(Σw − N, 0) + 1);
/// cov = σ̂² (Λ + κI)⁻¹.
template <int N>
void solve_information(const DeviationMonitor::Information<N>& info, const Eigen::Matrix<double, N, 1>& prior,
                       double kappa, double sigma0_rad, Eigen::Matrix<double, N, 1>& x, Eigen::MatrixXd& cov,
                       double& sigma, double& eigen_ratio) {
    Eigen::Matrix<double, N, N> L;
    Eigen::Matrix<double, N, 1> eta;
    for (int r = 0; r < N; ++r) {
        eta(r) = info.eta[static_cast<std::size_t>(r)];
        for (int c = 0; c < N; ++c) L(r, c) = info.lambda[static_cast<std::size_t>(r * N + c)];
    }
    const Eigen::Matrix<double, N, N> Lp = L + kappa * Eigen::Matrix<double, N, N>::Identity();
    const Eigen::LDLT<Eigen::Matrix<double, N, N>> ldlt(Lp);
    x = ldlt.solve(eta + kappa * prior);
    const double rss = std::max(0.0, info.yy - 2.0 * x.dot(eta) + x.dot(L * x));
    const double dof = std::max(info.weight - N, 0.0) + 1.0;
    sigma = std::sqrt((rss + sigma0_rad * sigma0_rad) / dof);
    const Eigen::Matrix<double, N, N> inv = ldlt.solve(Eigen::Matrix<double, N, N>::Identity());
    cov = sigma * sigma * inv;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, N, N>> eig(L);
    const double hi = eig.eigenvalues().maxCoeff();
    eigen_ratio = hi > 0 ? std::max(0.0, eig.eigenvalues().minCoeff()) / hi : 0.0;
}

Solved solve_bc(const DeviationMonitor::Information<2>& info, const CompassTable& table, double kappa,
                double sigma0_rad) {
    Eigen::Matrix<double, 2, 1> prior(table.coefficients.B, table.coefficients.C), x;
    Solved s;
    solve_information<2>(info, prior, kappa, sigma0_rad, x, s.cov, s.sigma, s.eigen_ratio);
    s.c = table.coefficients;
    s.c.B = x(0);
    s.c.C = x(1);
    s.weight = info.weight;
    return s;
}

Solved solve_full(const DeviationMonitor::Information<5>& info, const CompassTable& table, double kappa,
                  double sigma0_rad) {
    const Coefficients& t = table.coefficients;
    Eigen::Matrix<double, 5, 1> prior(t.A, t.B, t.C, t.D, t.E), x;
    Solved s;
    solve_information<5>(info, prior, kappa, sigma0_rad, x, s.cov, s.sigma, s.eigen_ratio);
    s.c = {x(0), x(1), x(2), x(3), x(4)};
    s.weight = info.weight;
    return s;
}

std::optional<double> deviation_at(const Coefficients& c, double kk_rad) {
    try {
        return deviation_on_compass_course(c, kk_rad);
    } catch (const DomainError&) {
        return std::nullopt;
    }
}

/// Standard error (radians) of δ(KK) of the solved estimate: dδ/dc = a/g from eq. (1).
double deviation_se(const Solved& s, bool full, double kk, double dev) {
    const double g = std::max(equation1_slope(s.c, kk, dev), 0.1);
    if (full) {
        const Equation1Row row = equation1_row(kk, dev);
        Eigen::Matrix<double, 5, 1> a(row.a[0], row.a[1], row.a[2], row.a[3], row.a[4]);
        a /= g;
        return std::sqrt(std::max(0.0, a.dot(s.cov * a)));
    }
    Eigen::Matrix<double, 2, 1> a(std::sin(kk), std::cos(kk));
    a /= g;
    return std::sqrt(std::max(0.0, a.dot(s.cov * a)));
}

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

void scan_item(ScanItem& item, double& best_score, double value, double se, double kk, double limit, double z,
               double max_se) {
    if (se > max_se) return;
    const double score = (value - limit) / std::max(se, 1e-12);
    const bool significant = value > limit && value - limit >= z * se;
    if (significant && (!item.raise || score > best_score)) {
        item = {value, se, kk, true};
        best_score = score;
    } else if (!item.raise && value > item.value) {
        item = {value, se, kk, false};
    }
}

Scan scan_curve(const Solved& s, bool full, const CompassTable& table, const MonitorOptions& o) {
    Scan out;
    const double z = o.alarm_sigma, max_se = deg_to_rad(o.max_alarm_se_deg);
    double best_drift = 0, best_dev = 0;
    for (int k = 0; k < 360; ++k) {
        const double kk = deg_to_rad(k);
        const auto de = deviation_at(s.c, kk);
        const auto dt = deviation_at(table.coefficients, kk);
        if (!de || !dt) continue;
        const double se = deviation_se(s, full, kk, *de);
        const double drift = std::abs(*de - *dt);
        if (drift > out.max_drift) {
            out.max_drift = drift;
            out.max_drift_course = kk;
            out.max_drift_se = se;
        }
        if (std::abs(*de) > out.max_dev) {
            out.max_dev = std::abs(*de);
            out.max_dev_course = kk;
        }
        scan_item(out.drift, best_drift, drift, se, kk, deg_to_rad(o.drift_limit_deg), z, max_se);
        scan_item(out.dev, best_dev, std::abs(*de), se, kk, deg_to_rad(o.deviation_limit_deg), z, max_se);
    }
    return out;
}

bool usable_mode(const std::optional<nmea::Mode>& m) {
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

bool talker_ok(const std::string& wanted, const nmea::Talker& t) { return wanted.empty() || t.view() == wanted; }

calendar::CivilDate civil(const nmea::Date& d) { return {d.year, d.month, d.day}; }

double decimal_year(const nmea::Date& d) { return calendar::decimal_year(civil(d)); }

std::string iso_date(const nmea::Date& d) { return calendar::format_iso_date(civil(d)); }

constexpr std::array<char, 5> coefficient_names = {'A', 'B', 'C', 'D', 'E'};

}  // namespace

// ---------------------------------------------------------------------------------------------------
// The monitor

DeviationMonitor::DeviationMonitor(const CompassTable& table, MonitorOptions options)
    : table_(table), options_(std::move(options)) {
    const MonitorOptions& o = options_;
    auto need = [](bool ok, const char* what) {
        if (!ok) throw InputError(what, "monitor options");
    };
    const auto& c = table_.coefficients;
    need(std::isfinite(c.A) && std::isfinite(c.B) && std::isfinite(c.C) && std::isfinite(c.D) && std::isfinite(c.E),
         "the table's coefficients must be finite");
    need(std::isfinite(table_.lambda) && table_.lambda > 0, "the table's lambda must be positive");
    need(std::isfinite(o.max_pair_gap_s) && o.max_pair_gap_s >= 0, "max_pair_gap_s must be >= 0");
    need(std::isfinite(o.window_s) && o.window_s > 0, "window_s must be positive");
    need(std::isfinite(o.max_sample_gap_s) && o.max_sample_gap_s > 0, "max_sample_gap_s must be positive");
    need(o.min_samples >= 2, "min_samples must be at least 2");
    need(o.batches >= 1, "batches must be at least 1");
    need(std::isfinite(o.bin_width_deg) && o.bin_width_deg > 0 && o.bin_width_deg <= 360 &&
             std::abs(360.0 / o.bin_width_deg - std::round(360.0 / o.bin_width_deg)) < 1e-9,
         "bin_width_deg must divide 360");
    need(std::isfinite(o.half_life_s), "half_life_s must be finite");
    need(std::isfinite(o.prior_observations) && o.prior_observations > 0, "prior_observations must be positive");
    need(std::isfinite(o.sigma0_deg) && o.sigma0_deg > 0, "sigma0_deg must be positive");
    need(std::isfinite(o.magnetometer_unit_nT) && o.magnetometer_unit_nT > 0, "magnetometer_unit_nT must be positive");
    need(std::isfinite(o.hk_ratio_sd) && o.hk_ratio_sd > 0 && o.hk_ratio_sd <= 1, "hk_ratio_sd must be in (0, 1]");
    need(o.min_magnetometer_samples >= 1, "min_magnetometer_samples must be at least 1");
    need(std::isfinite(o.gyro_error_deg) && std::abs(o.gyro_error_deg) <= 10, "gyro_error_deg must be within 10 degrees");
    need(std::isfinite(o.fixed_variation_deg) && std::abs(o.fixed_variation_deg) <= 180, "fixed_variation_deg must be within 180");
    need(std::isfinite(o.drift_limit_deg) && o.drift_limit_deg > 0 && std::isfinite(o.deviation_limit_deg) &&
             o.deviation_limit_deg > 0 && std::isfinite(o.coefficient_limit_deg) && o.coefficient_limit_deg > 0,
         "alarm limits must be positive");
    need(std::isfinite(o.alarm_sigma) && o.alarm_sigma >= 0 && std::isfinite(o.hysteresis_deg) && o.hysteresis_deg >= 0,
         "alarm_sigma and hysteresis_deg must be >= 0");
    need(std::isfinite(o.max_alarm_se_deg) && o.max_alarm_se_deg > 0, "max_alarm_se_deg must be positive");
    need(o.compass_talker.size() <= 2 && o.true_heading_talker.size() <= 2, "a talker is two characters");
    need(o.full_min_bins >= 5, "full_min_bins must be at least 5 (five coefficients)");
    if (o.variation_source == VariationSource::model && !o.variation_function && !o.model)
        options_.model = GeomagneticModel::wmm2025();
    bc_estimate_ = table_.coefficients;
    full_estimate_ = table_.coefficients;
    bins_.resize(static_cast<std::size_t>(std::lround(360.0 / o.bin_width_deg)));
    for (const AlarmKind k : all_kinds) {
        Alarm a;
        a.kind = k;
        alarms_.push_back(a);
    }
}

void DeviationMonitor::feed(double time_s, const nmea::Sentence& sentence) {
    ++counts_.sentences;
    if (!std::isfinite(time_s)) {
        ++counts_.bad_time;
        return;
    }
    if (have_time_ && time_s < last_time_) {
        ++counts_.out_of_order;
        return;
    }
    last_time_ = time_s;
    have_time_ = true;
    if (pending_ && time_s - pending_->t > options_.max_pair_gap_s) resolve_pending(std::nullopt, 0);

    const double t = time_s;
    bool used = false, invalid = false;
    if (const auto* hdg = std::get_if<nmea::Hdg>(&sentence)) {
        if (!talker_ok(options_.compass_talker, hdg->talker)) {
        } else if (!hdg->heading_deg) {
            invalid = true;
        } else {
            on_compass(t, *hdg->heading_deg, hdg->variation_deg, hdg->talker);
            compass_label_ = fmt::format("{}HDG", hdg->talker.view());
            used = true;
        }
    } else if (const auto* hdm = std::get_if<nmea::Hdm>(&sentence)) {
        if (!options_.hdm_is_uncorrected || !talker_ok(options_.compass_talker, hdm->talker)) {
        } else if (!hdm->heading_deg) {
            invalid = true;
        } else {
            on_compass(t, *hdm->heading_deg, std::nullopt, hdm->talker);
            compass_label_ = fmt::format("{}HDM", hdm->talker.view());
            used = true;
        }
    } else if (const auto* hdt = std::get_if<nmea::Hdt>(&sentence)) {
        if (!talker_ok(options_.true_heading_talker, hdt->talker)) {
        } else if (!hdt->heading_deg) {
            invalid = true;
        } else {
            on_true(t, *hdt->heading_deg, hdt->talker);
            true_label_ = fmt::format("{}HDT", hdt->talker.view());
            used = true;
        }
    } else if (const auto* ths = std::get_if<nmea::Ths>(&sentence)) {
        if (!talker_ok(options_.true_heading_talker, ths->talker)) {
        } else if (!ths->heading_deg || !usable_mode(ths->mode)) {
            invalid = true;
        } else {
            on_true(t, *ths->heading_deg, ths->talker);
            true_label_ = fmt::format("{}THS", ths->talker.view());
            used = true;
        }
    } else if (const auto* rot = std::get_if<nmea::Rot>(&sentence)) {
        if (!rot->rate_deg_per_min || (rot->status && *rot->status == nmea::Status::invalid)) {
            invalid = true;
        } else {
            if (window_.active) window_.rot.push_back({t, *rot->rate_deg_per_min});
            used = true;
        }
    } else if (const auto* rmc = std::get_if<nmea::Rmc>(&sentence)) {
        if ((rmc->status && *rmc->status == nmea::Status::invalid) || !usable_mode(rmc->mode)) {
            invalid = true;
        } else {
            if (rmc->latitude_deg && rmc->longitude_deg) {
                last_position_ = Position{t, *rmc->latitude_deg, *rmc->longitude_deg};
                used = true;
            }
            if (rmc->speed_knots) {
                last_speed_ = Timed{t, *rmc->speed_knots};
                if (window_.active) window_.speed.push_back(*last_speed_);
                used = true;
            }
            if (rmc->date) {
                last_date_ = *rmc->date;
                used = true;
            }
        }
    } else if (const auto* gga = std::get_if<nmea::Gga>(&sentence)) {
        if (!gga->fix_quality || *gga->fix_quality == 0) {
            invalid = true;
        } else if (gga->latitude_deg && gga->longitude_deg) {
            last_position_ = Position{t, *gga->latitude_deg, *gga->longitude_deg};
            used = true;
        }
    } else if (const auto* vtg = std::get_if<nmea::Vtg>(&sentence)) {
        if (!usable_mode(vtg->mode)) {
            invalid = true;
        } else if (vtg->speed_knots) {
            last_speed_ = Timed{t, *vtg->speed_knots};
            if (window_.active) window_.speed.push_back(*last_speed_);
            used = true;
        }
    } else if (const auto* zda = std::get_if<nmea::Zda>(&sentence)) {
        if (zda->date) {
            last_date_ = *zda->date;
            used = true;
        }
    } else if (const auto* xdr = std::get_if<nmea::Xdr>(&sentence)) {
        const nmea::XdrMagnetometer m = nmea::magnetometer(*xdr);
        if (options_.use_magnetometer && m.x && m.y) {
            const double h = std::hypot(*m.x, *m.y) * options_.magnetometer_unit_nT;
            if (std::isfinite(h) && h > 0) {
                if (window_.active) window_.hk.push_back({t, h});
                used = true;
            } else {
                invalid = true;
            }
        }
    }
    if (used)
        ++counts_.used;
    else if (invalid)
        ++counts_.invalid;
    else
        ++counts_.ignored;
}

void DeviationMonitor::on_compass(double t, double heading_deg, std::optional<double> variation_deg,
                                  const nmea::Talker&) {
    if (pending_) resolve_pending(std::nullopt, 0);
    Sample s;
    s.t = t;
    s.compass_deg = wrap_360(heading_deg);
    s.hdg_variation_deg = variation_deg;
    pending_ = s;
}

void DeviationMonitor::on_true(double t, double heading_deg, const nmea::Talker&) {
    const double h = wrap_360(heading_deg + options_.gyro_error_deg);
    if (pending_) resolve_pending(t, h);
    last_true_ = Timed{t, h};
}

void DeviationMonitor::resolve_pending(std::optional<double> next_true_t, double next_true_deg) {
    if (!pending_) return;
    Sample s = *pending_;
    pending_.reset();
    const double gap = options_.max_pair_gap_s;
    std::optional<double> best_d;
    if (last_true_ && s.t - last_true_->t >= 0 && s.t - last_true_->t <= gap) {
        best_d = s.t - last_true_->t;
        s.true_deg = last_true_->value;
    }
    if (next_true_t && *next_true_t - s.t >= 0 && *next_true_t - s.t <= gap && (!best_d || *next_true_t - s.t < *best_d)) {
        best_d = *next_true_t - s.t;
        s.true_deg = next_true_deg;
    }
    if (!best_d) {
        ++counts_.unpaired;
        return;
    }
    ++counts_.pairs;
    add_pair(s);
}

void DeviationMonitor::add_pair(const Sample& s) {
    auto start = [&] {
        window_.samples.clear();
        window_.rot.clear();
        window_.speed.clear();
        window_.hk.clear();
        if (last_speed_ && s.t - last_speed_->t <= options_.max_fix_age_s) window_.speed.push_back(*last_speed_);
        window_.samples.push_back(s);
        window_.active = true;
    };
    if (!window_.active) {
        start();
        return;
    }
    if (s.t - window_.samples.back().t > options_.max_sample_gap_s) {
        reject(RejectReason::gap);
        start();
        return;
    }
    if (s.t - window_.samples.front().t >= options_.window_s) {
        close_window();
        start();
        return;
    }
    window_.samples.push_back(s);
}

void DeviationMonitor::reject(RejectReason r) {
    ++counts_.rejected[static_cast<std::size_t>(r)];
    ++counts_.windows;
    window_.active = false;
}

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
            std::optional<double> v;
            try {
                if (o.variation_function)
                    v = o.variation_function(*lat, *lon, year);
                else
                    v = o.model->field(*lat, *lon, 0.0, year).declination;
            } catch (const std::exception&) {
                v.reset();
            }
            if (!v || !std::isfinite(*v)) return reject(RejectReason::no_variation);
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
        for (auto& b : bins_) {
            b.w *= f;
            b.w2 *= f * f;
            b.wd *= f;
            b.wdd *= f;
            b.ws *= f;
            b.wc *= f;
        }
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
    b.ws += std::sin(kk);
    b.wc += std::cos(kk);

    update_estimates(o);
    ++counts_.observations;
    if (o.hk_ratio) ++counts_.hk_observations;
    observations_.push_back(o);
    while (observations_.size() > options_.kept_observations) observations_.pop_front();
    last_observation_ = o;
    (void)d;
    evaluate_alarms(o.time_s);
}

void DeviationMonitor::update_estimates(const MonitorObservation& o) {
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
        bc_.add({std::sin(kk) / g, std::cos(kk) / g}, delta1 / g);
        if (o.hk_ratio) {
            // The seed's eq. (6): B cos KK − C sin KK = Δ₂ = H_k/(λH) − cos δ − A sin δ − D cos(2KK+δ)
            // + E sin(2KK+δ), exact; its noise is about hk_ratio_sd (relative), so the row is weighted
            // σ₀/hk_ratio_sd to stand beside the eq. (3) rows (noise ≈ σ₀ in radians of δ).
            const double f = deg_to_rad(options_.sigma0_deg) / options_.hk_ratio_sd;
            const double delta2 = equation6_delta2(t, table_.lambda, kk, d, *o.hk_ratio);
            bc_.add({f * std::cos(kk), -f * std::sin(kk)}, f * delta2);
        }
        bc_estimate_ = solve_bc(bc_, table_, options_.prior_observations, deg_to_rad(options_.sigma0_deg)).c;
    }
}

namespace {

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
    const Solved& s = full_mode ? full : bc;
    const Scan scan = scan_curve(s, full_mode, table_, o);
    const std::size_t iB = full_mode ? 1 : 0, iC = full_mode ? 2 : 1;

    for (Alarm& a : alarms_) {
        double value = 0, se = 0;
        std::optional<double> course;
        switch (a.kind) {
            case AlarmKind::deviation_drift:
                a.limit_deg = o.drift_limit_deg;
                value = rad_to_deg(scan.drift.value);
                se = rad_to_deg(scan.drift.se);
                course = rad_to_deg(scan.drift.course);
                break;
            case AlarmKind::deviation_limit:
                a.limit_deg = o.deviation_limit_deg;
                value = rad_to_deg(scan.dev.value);
                se = rad_to_deg(scan.dev.se);
                course = rad_to_deg(scan.dev.course);
                break;
            case AlarmKind::b_moved:
                a.limit_deg = o.coefficient_limit_deg;
                value = rad_to_deg(std::abs(s.c.B - table_.coefficients.B));
                se = rad_to_deg(std::sqrt(s.cov(static_cast<Eigen::Index>(iB), static_cast<Eigen::Index>(iB))));
                break;
            case AlarmKind::c_moved:
                a.limit_deg = o.coefficient_limit_deg;
                value = rad_to_deg(std::abs(s.c.C - table_.coefficients.C));
                se = rad_to_deg(std::sqrt(s.cov(static_cast<Eigen::Index>(iC), static_cast<Eigen::Index>(iC))));
                break;
            case AlarmKind::ade_moved:
                a.limit_deg = o.coefficient_limit_deg;
                if (full_mode) {
                    const std::array<double, 3> est = {full.c.A, full.c.D, full.c.E};
                    const std::array<double, 3> tab = {table_.coefficients.A, table_.coefficients.D, table_.coefficients.E};
                    const std::array<Eigen::Index, 3> idx = {0, 3, 4};
                    double best = -std::numeric_limits<double>::infinity();
                    for (std::size_t i = 0; i < 3; ++i) {
                        const double v = rad_to_deg(std::abs(est[i] - tab[i]));
                        const double e = rad_to_deg(std::sqrt(full.cov(idx[i], idx[i])));
                        const double score = e > 0 ? (v - a.limit_deg) / e : v - a.limit_deg;
                        if (score > best) {
                            best = score;
                            value = v;
                            se = e;
                        }
                    }
                }
                break;
        }
        a.value_deg = value;
        a.std_error_deg = se;
        a.sigmas = se > 0 ? (value - a.limit_deg) / se : (value > a.limit_deg ? std::numeric_limits<double>::infinity() : 0.0);
        a.compass_course_deg = course;
        if (!a.active && value > a.limit_deg && value - a.limit_deg >= o.alarm_sigma * se && se <= o.max_alarm_se_deg) {
            a.active = true;
            a.raised_time_s = t;
            events_.push_back({t, a.kind, true, value, se, course});
        } else if (a.active && value < a.limit_deg - o.hysteresis_deg) {
            a.active = false;
            events_.push_back({t, a.kind, false, value, se, course});
        }
        switch (a.kind) {
            case AlarmKind::deviation_drift:
                a.message = fmt::format("the deviation differs from the table's by {:.2f}° on compass course {:05.1f}° "
                                        "(limit {:.2f}°, SE {:.2f}°)",
                                        value, course.value_or(0), a.limit_deg, se);
                break;
            case AlarmKind::deviation_limit:
                a.message = fmt::format("the deviation reaches {:.2f}° on compass course {:05.1f}° (limit {:.2f}°, SE {:.2f}°)",
                                        value, course.value_or(0), a.limit_deg, se);
                break;
            case AlarmKind::b_moved:
                a.message = fmt::format("B moved by {:.2f}° from the table's (limit {:.2f}°, SE {:.2f}°)", value, a.limit_deg, se);
                break;
            case AlarmKind::c_moved:
                a.message = fmt::format("C moved by {:.2f}° from the table's (limit {:.2f}°, SE {:.2f}°)", value, a.limit_deg, se);
                break;
            case AlarmKind::ade_moved:
                a.message = fmt::format("A, D or E moved by {:.2f}° from the table's (limit {:.2f}°, SE {:.2f}°)", value,
                                        a.limit_deg, se);
                break;
        }
    }
}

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
        for (auto& b : bins) {
            b.w *= f;
            b.w2 *= f * f;
            b.wd *= f;
            b.wdd *= f;
            b.ws *= f;
            b.wc *= f;
        }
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
    const Solved& active = r.full.determined ? sfull : sbc;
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

    const Scan scan = scan_curve(active, r.full.determined, table_, o);
    r.max_drift_deg = rad_to_deg(scan.max_drift);
    r.max_drift_course_deg = rad_to_deg(scan.max_drift_course);
    r.max_deviation_deg = rad_to_deg(scan.max_dev);
    r.max_deviation_course_deg = rad_to_deg(scan.max_dev_course);

    // Worst courses: the estimate's, then the three bins (with data) farthest from the table.
    if (counts_.observations > 0) {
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
    if (counts_.observations < static_cast<std::uint64_t>(std::max(o.min_observations, 0))) {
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
        r.recommendation_text = fmt::format(
            "actualize now on this course (compass course {:05.1f}°): restore B and C by the single-course method",
            r.recommended_course_deg.value_or(0));
    } else {
        r.recommendation = Recommendation::table_holds;
        r.recommendation_text = fmt::format("table holds: {} bins observed, largest drift from the table {:.2f}°",
                                            r.occupied_bins, r.max_drift_deg);
    }
    return r;
}

// ---------------------------------------------------------------------------------------------------
// Text and JSON

namespace {

using json = nlohmann::ordered_json;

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
    return j.dump(indent);
}

std::string monitor_report_text(const MonitorReport& r) {
    std::string out;
    out.append(fmt::format("Deviation monitor{}: {} estimate, {} steady observations\n\n",
                           r.date.empty() ? std::string() : fmt::format(" ({})", r.date),
                           r.mode == EstimateMode::full ? "full (A-E)" : "single-course (B, C; A, D, E from the table)",
                           r.counts.observations));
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
    out.append(fmt::format("Scatter of one observation {:.2f}°, {:.1f} effective observations; B and C {}\n\n",
                           r.estimate.sigma_deg, r.estimate.effective_observations,
                           r.single_course.determined ? "both determined" : "not yet separable (too few courses)"));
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

// ---------------------------------------------------------------------------------------------------
// Actualization candidate

Actualization actualization_candidate(const MonitorReport& report, const std::string& adjustment_uid) {
    if (!report.last_observation) throw InputError("the monitor has no observation yet", "monitor report");
    const MonitorObservation& last = *report.last_observation;
    Coefficients c = report.table.coefficients;
    c.B = deg_to_rad(report.single_course.coefficients.B);
    c.C = deg_to_rad(report.single_course.coefficients.C);
    const double kk_deg = wrap_360(last.compass_course_deg);
    const double kk = deg_to_rad(kk_deg);
    const double dev = deviation_on_compass_course(c, kk);
    const double hk = report.table.lambda * directive_force_ratio(c, kk, dev);
    SingleCourseObservation obs;
    obs.compass_course_deg = kk_deg;
    obs.deviation_deg = rad_to_deg(dev);
    obs.hk_ratio = hk;
    const SingleCourseSolution s = actualize(report.table, obs);

    Actualization a;
    a.adjustment_uid = adjustment_uid;
    a.date = report.date;
    a.latitude = last.latitude_deg;
    a.longitude = last.longitude_deg;
    a.compass_course = kk_deg;
    a.deviation = obs.deviation_deg;
    std::string src = "NMEA monitor: ";
    src.append(last.source).append(fmt::format(", {} observations", report.counts.observations));
    a.deviation_source = std::move(src);
    a.hk_method = "none";
    a.hk_detail = "not measured: H_k/H predicted by eq. (4) from the estimated B, C and the record's lambda";
    a.hk_ratio = hk;
    a.m_hk = 0;
    a.m_h = 0;
    a.lambda = report.table.lambda;
    a.B = rad_to_deg(s.B);
    a.C = rad_to_deg(s.C);
    a.dB = rad_to_deg(s.dB);
    a.dC = rad_to_deg(s.dC);
    a.B_simplified = rad_to_deg(s.B_simplified);
    a.C_simplified = rad_to_deg(s.C_simplified);
    a.target_reading = s.target.compass_reading_deg;
    a.target_hk_ratio = s.target.hk_ratio;
    a.m_dB = report.single_course.std_errors.B;
    a.m_dC = report.single_course.std_errors.C;
    a.note = fmt::format("candidate from the deviation monitor ({} estimate, sigma {:.2f} deg, B and C {})", to_string(report.mode),
                         report.single_course.sigma_deg,
                         report.single_course.determined ? "both determined" : "not separable on the courses steered");
    return a;
}

}  // namespace binnacle
