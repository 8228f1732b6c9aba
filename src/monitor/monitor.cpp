// Live deviation monitoring from NMEA 0183 (monitor.hpp, docs/monitor.md): the names, and the monitor's
// construction. The rest of DeviationMonitor by idea: the pairing of compass and true headings
// (pairing.cpp), the steady windows and the estimates (windows.cpp), the alarms (alarms.cpp), the report
// (report.cpp) and its text and JSON (report_format.cpp); the solver (solver.cpp); the record's
// actualization candidate (actualization.cpp).
#include "binnacle/monitor/monitor.hpp"

#include <array>
#include <cmath>

#include "binnacle/core/error.hpp"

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

namespace {

constexpr std::size_t kinds = 5;
constexpr std::array<AlarmKind, kinds> all_kinds = {AlarmKind::deviation_drift, AlarmKind::deviation_limit,
                                                    AlarmKind::b_moved, AlarmKind::c_moved, AlarmKind::ade_moved};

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
    need(std::isfinite(o.circle_window_s) && o.circle_window_s > 0, "circle_window_s must be positive");
    {
        GnssLogOptions legs = o.circle_legs;
        if (!o.compass_talker.empty()) legs.compass_talker = o.compass_talker;
        legs.hdm_is_uncorrected = o.hdm_is_uncorrected;
        legs.sender_variation = false;  // each leg's variation is the monitor's (circle.cpp)
        circle_finder_.emplace(legs);
        circle_finder_->stream();
    }
    circle_.window_s = o.circle_window_s;
    bc_estimate_ = table_.coefficients;
    full_estimate_ = table_.coefficients;
    bins_.resize(static_cast<std::size_t>(std::lround(360.0 / o.bin_width_deg)));
    for (const AlarmKind k : all_kinds) {
        Alarm a;
        a.kind = k;
        alarms_.push_back(a);
    }
}

}  // namespace binnacle
