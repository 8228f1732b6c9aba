// The monitor's input: each NMEA sentence, the compass and true headings paired in time, the steady
// window they fill (monitor.hpp).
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

namespace {

bool talker_ok(const std::string& wanted, const nmea::Talker& t) { return wanted.empty() || t.view() == wanted; }

}  // namespace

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
    if (!true_heading_used_) feed_circle(t, sentence);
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
    if (!true_heading_used_) {
        // A gyro: the pairs are the reference from now on, the velocity circle is not needed.
        true_heading_used_ = true;
        circle_finder_.reset();
        circle_legs_.clear();
        circle_ = MonitorCircleStatus{};
    }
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

}  // namespace binnacle
