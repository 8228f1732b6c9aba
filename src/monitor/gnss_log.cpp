// The legs of a GNSS swing found in an NMEA log (gnss_log.hpp, docs/gnss-swing.md, "Legs from a log").
#include "binnacle/monitor/gnss_log.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "binnacle/core/angle.hpp"
#include "binnacle/core/error.hpp"
#include "binnacle/nmea_io/nmea_source.hpp"
#include "monitor_detail.hpp"

namespace binnacle {

using monitor_detail::usable_mode;

std::string to_string(GnssLogRejection::Reason r) {
    switch (r) {
        case GnssLogRejection::Reason::too_short: return "too_short";
        case GnssLogRejection::Reason::slow: return "slow";
        case GnssLogRejection::Reason::no_gnss: return "no_gnss";
    }
    return "unknown";
}

int GnssLogSummary::rejected_count(GnssLogRejection::Reason r) const noexcept {
    return static_cast<int>(std::count_if(rejected.begin(), rejected.end(), [r](const auto& x) { return x.reason == r; }));
}

namespace {

std::uint16_t talker_code(const nmea::Talker& t) {
    return static_cast<std::uint16_t>((static_cast<unsigned char>(t.id[0]) << 8) | static_cast<unsigned char>(t.id[1]));
}

std::string talker_text(std::uint16_t code) {
    return {static_cast<char>(code >> 8), static_cast<char>(code & 0xFF)};
}

/// Sample standard deviation (n − 1); 0 for fewer than 2 values.
double sample_sd(const std::vector<double>& v, double mean) {
    if (v.size() < 2) return 0;
    double s = 0;
    for (const double x : v) s += (x - mean) * (x - mean);
    return std::sqrt(s / static_cast<double>(v.size() - 1));
}

}  // namespace

GnssLegFinder::GnssLegFinder(GnssLogOptions options) : options_(std::move(options)) {
    const GnssLogOptions& o = options_;
    auto need = [](bool ok, const char* field, const char* what) {
        if (!ok) throw InputError(what, "GNSS log options", 0, field);
    };
    need(std::isfinite(o.heading_tolerance_deg) && o.heading_tolerance_deg > 0 && o.heading_tolerance_deg <= 45,
         "heading_tolerance_deg", "must be in (0, 45] degrees");
    need(std::isfinite(o.min_duration_s) && o.min_duration_s > 0, "min_duration_s", "must be positive (seconds)");
    need(std::isfinite(o.settle_s) && o.settle_s >= 0, "settle_s", "must be 0 or more (seconds)");
    need(std::isfinite(o.before_turn_s) && o.before_turn_s >= 0, "before_turn_s", "must be 0 or more (seconds)");
    need(std::isfinite(o.min_sog_kn) && o.min_sog_kn >= 0, "min_sog_kn", "must be 0 or more (knots)");
    need(std::isfinite(o.max_gap_s) && o.max_gap_s > 0, "max_gap_s", "must be positive (seconds)");
    need(o.min_samples >= 2, "min_samples", "must be at least 2");
    need(o.compass_talker.empty() || o.compass_talker.size() == 2, "compass_talker", "a talker is two characters");
}

void GnssLegFinder::feed(double t, const nmea::Sentence& sentence, long line) {
    ++summary_.sentences;
    if (!std::isfinite(t)) {
        ++summary_.untimed;
        return;
    }
    if (have_t_ && t < last_t_) {
        ++summary_.out_of_order;
        return;
    }
    last_t_ = t;
    have_t_ = true;
    if (const auto* hdg = std::get_if<nmea::Hdg>(&sentence)) {
        if (!hdg->heading_deg) return void(++summary_.invalid);
        const Compass c{t, wrap_360(*hdg->heading_deg), line, hdg->variation_deg, talker_code(hdg->talker), false};
        if (streaming_) return stream_compass(c);
        compass_.push_back(c);
    } else if (const auto* hdm = std::get_if<nmea::Hdm>(&sentence)) {
        if (!hdm->heading_deg) return void(++summary_.invalid);
        const Compass c{t, wrap_360(*hdm->heading_deg), line, std::nullopt, talker_code(hdm->talker), true};
        if (streaming_) return stream_compass(c);
        compass_.push_back(c);
    } else if (const auto* hdt = std::get_if<nmea::Hdt>(&sentence)) {
        if (!summary_.gyro_present) summary_.gyro_source = fmt::format("{}HDT", hdt->talker.view());
        summary_.gyro_present = true;
    } else if (const auto* ths = std::get_if<nmea::Ths>(&sentence)) {
        if (!summary_.gyro_present) summary_.gyro_source = fmt::format("{}THS", ths->talker.view());
        summary_.gyro_present = true;
    } else if (const auto* rmc = std::get_if<nmea::Rmc>(&sentence)) {
        if ((rmc->status && *rmc->status == nmea::Status::invalid) || !usable_mode(rmc->mode))
            return void(++summary_.invalid);
        if (rmc->latitude_deg && rmc->longitude_deg) fixes_.push_back({t, *rmc->latitude_deg, *rmc->longitude_deg});
        if (rmc->speed_knots && rmc->course_true_deg) {
            rmc_.push_back({t, *rmc->course_true_deg, *rmc->speed_knots, line, rmc->variation_deg});
            if (rmc_label_.empty()) rmc_label_ = fmt::format("{}RMC", rmc->talker.view());
        } else if (rmc->speed_knots) {
            ++summary_.invalid;  // a speed without a course: no velocity
        }
    } else if (const auto* vtg = std::get_if<nmea::Vtg>(&sentence)) {
        if (!usable_mode(vtg->mode) || !vtg->speed_knots || !vtg->course_true_deg) return void(++summary_.invalid);
        if (!(streaming_ && !rmc_label_.empty())) vtg_.push_back({t, *vtg->course_true_deg, *vtg->speed_knots, line, std::nullopt});
        if (vtg_label_.empty()) vtg_label_ = fmt::format("{}VTG", vtg->talker.view());
    } else if (const auto* gga = std::get_if<nmea::Gga>(&sentence)) {
        if (!gga->fix_quality || *gga->fix_quality == 0) return void(++summary_.invalid);
        if (gga->latitude_deg && gga->longitude_deg) fixes_.push_back({t, *gga->latitude_deg, *gga->longitude_deg});
    }
}

std::optional<GnssLegFinder::Stretch> GnssLegFinder::StretchTracker::add(const GnssLogOptions& o, std::size_t i, double t,
                                                                        double deg) {
    if (!started_) {
        start(i, t, deg);
        return std::nullopt;
    }
    const double u = ref_ + wrap_180(deg - ref_);
    const double n = static_cast<double>(i - first_ + 1);
    const double mean = (su_ + u) / n;
    const double nlo = std::min(lo_, u), nhi = std::max(hi_, u);
    std::optional<Stretch> ended;
    if (t - last_t_ > o.max_gap_s) {
        ended = Stretch{first_, i - 1, false};
    } else if (nhi - mean > o.heading_tolerance_deg || mean - nlo > o.heading_tolerance_deg) {
        ended = Stretch{first_, i - 1, true};
    } else {
        su_ += u;
        lo_ = nlo;
        hi_ = nhi;
        last_t_ = t;
        return std::nullopt;
    }
    start(i, t, deg);
    return ended;
}

void GnssLegFinder::StretchTracker::start(std::size_t i, double t, double deg) {
    first_ = i;
    ref_ = su_ = lo_ = hi_ = deg;
    last_t_ = t;
    started_ = true;
}

void GnssLegFinder::stream_compass(const Compass& c) {
    if (!locked_) {
        const bool wanted = options_.compass_talker.empty() || talker_text(c.talker) == options_.compass_talker;
        if (!wanted || (c.hdm && !options_.hdm_is_uncorrected)) return;
        locked_ = true;
        locked_talker_ = c.talker;
        locked_hdm_ = c.hdm;
    }
    if (c.talker != locked_talker_ || c.hdm != locked_hdm_) return;
    ++summary_.compass_headings;
    compass_.push_back(c);
    const std::optional<Stretch> st = tracker_.add(options_, compass_.size() - 1, c.t, c.deg);
    if (!st) return;
    legs_of_stretch(compass_, *st, rmc_label_.empty() ? vtg_ : rmc_, streamed_);
    // Only the open stretch (from the heading just fed) is needed from now on.
    const std::size_t drop = tracker_.first();
    compass_.erase(compass_.begin(), compass_.begin() + static_cast<std::ptrdiff_t>(drop));
    tracker_.shift(drop);
    const double t0 = compass_.front().t;
    auto before = [t0](auto& v) {
        v.erase(v.begin(), std::lower_bound(v.begin(), v.end(), t0, [](const auto& x, double tt) { return x.t < tt; }));
    };
    before(rmc_);
    before(vtg_);
    before(fixes_);
}

void GnssLegFinder::close_stretch() {
    if (!streaming_ || compass_.empty() || !tracker_.started()) return;
    legs_of_stretch(compass_, Stretch{tracker_.first(), compass_.size() - 1, false}, rmc_label_.empty() ? vtg_ : rmc_, streamed_);
    compass_.clear();
    rmc_.clear();
    vtg_.clear();
    fixes_.clear();
    tracker_ = StretchTracker{};
}

GnssLogLegs GnssLegFinder::take_legs() {
    GnssLogLegs out;
    out.legs = std::move(streamed_.legs);
    out.spans = std::move(streamed_.spans);
    out.summary = summary_;
    out.summary.stretches = streamed_.summary.stretches;
    out.summary.turn_fragments = streamed_.summary.turn_fragments;
    out.summary.gnss_splits = streamed_.summary.gnss_splits;
    out.summary.rejected = std::move(streamed_.summary.rejected);
    streamed_.legs.clear();
    streamed_.spans.clear();
    streamed_.summary.rejected.clear();
    return out;
}

GnssLogLegs GnssLegFinder::finish(const std::string& source) const {
    const GnssLogOptions& o = options_;
    GnssLogLegs out;
    GnssLogSummary& sum = out.summary;
    sum = summary_;

    // The compass: HDG (HDM only when declared uncorrected and there is no HDG), one talker.
    const bool any_hdg = std::any_of(compass_.begin(), compass_.end(), [](const Compass& c) { return !c.hdm; });
    const bool any_hdm = std::any_of(compass_.begin(), compass_.end(), [](const Compass& c) { return c.hdm; });
    const bool use_hdm = !any_hdg && any_hdm && o.hdm_is_uncorrected;
    std::map<std::uint16_t, std::size_t> by_talker;
    for (const Compass& c : compass_)
        if (c.hdm == use_hdm && (o.compass_talker.empty() || talker_text(c.talker) == o.compass_talker)) ++by_talker[c.talker];
    if (by_talker.empty()) {
        if (!any_hdg && any_hdm && !o.hdm_is_uncorrected)
            throw InputError("the log's only compass heading is HDM, which senders correct for deviation: if it is "
                             "the compass's uncorrected heading, declare it so (GnssLogOptions::hdm_is_uncorrected; binnacle swing gnss --hdm-uncorrected)",
                             source);
        if (!o.compass_talker.empty() && !compass_.empty())
            throw InputError(fmt::format("no compass heading from talker {} in the log", o.compass_talker), source);
        throw InputError("no compass heading in the log: a GNSS swing needs the magnetic compass's heading (HDG, or HDM "
                         "declared uncorrected)",
                         source);
    }
    const std::uint16_t talker =
        std::max_element(by_talker.begin(), by_talker.end(), [](const auto& a, const auto& b) { return a.second < b.second; })
            ->first;
    std::vector<Compass> compass;
    for (const Compass& c : compass_)
        if (c.talker == talker && c.hdm == use_hdm) compass.push_back(c);
    sum.compass_headings = compass.size();
    sum.compass_source = talker_text(talker) + (use_hdm ? "HDM" : "HDG");

    // The ground velocity: RMC, else VTG.
    const std::vector<Velocity>& gnss = rmc_.empty() ? vtg_ : rmc_;
    if (gnss.empty())
        throw InputError("no GNSS course and speed over the ground in the log (RMC or VTG with a valid COG and SOG): "
                         "a GNSS swing needs them",
                         source);
    sum.gnss_samples = gnss.size();
    sum.gnss_source = rmc_.empty() ? vtg_label_ : rmc_label_;
    sum.positions = fixes_.size();

    // The steady stretches of the compass: each heading within the tolerance of the stretch's mean, no gap.
    std::vector<Stretch> stretches;
    {
        StretchTracker tracker;
        for (std::size_t i = 0; i < compass.size(); ++i)
            if (const std::optional<Stretch> st = tracker.add(o, i, compass[i].t, compass[i].deg)) stretches.push_back(*st);
        stretches.push_back({tracker.first(), compass.size() - 1, false});
    }

    for (const Stretch& st : stretches) legs_of_stretch(compass, st, gnss, out);
    if (out.legs.empty()) {
        using R = GnssLogRejection::Reason;
        throw InputError(
            fmt::format("no steady leg in the log: {} steady stretches of the compass ({} headings within {:g}° of "
                        "their mean, the first {:g} s dropped), {} too short (under {:g} s or {} GNSS samples), {} "
                        "too slow (mean SOG under {:g} kn), {} without GNSS ({})",
                        sum.stretches, sum.compass_source, o.heading_tolerance_deg, o.settle_s,
                        sum.rejected_count(R::too_short), o.min_duration_s, o.min_samples, sum.rejected_count(R::slow),
                        o.min_sog_kn, sum.rejected_count(R::no_gnss), sum.gnss_source),
            source);
    }
    return out;
}

void GnssLegFinder::legs_of_stretch(const std::vector<Compass>& compass, const Stretch& st,
                                    const std::vector<Velocity>& gnss, GnssLogLegs& out) const {
    const GnssLogOptions& o = options_;
    GnssLogSummary& sum = out.summary;
    auto lower = [](const auto& v, double t) {
        return std::lower_bound(v.begin(), v.end(), t, [](const auto& x, double tt) { return x.t < tt; });
    };
    auto upper = [](const auto& v, double t) {
        return std::upper_bound(v.begin(), v.end(), t, [](double tt, const auto& x) { return tt < x.t; });
    };
    const double t0 = compass[st.first].t + o.settle_s, t1 = compass[st.last].t - (st.turned ? o.before_turn_s : 0.0);
    if (!(t1 > t0)) {
        ++sum.turn_fragments;
        return;
    }
    ++sum.stretches;
    auto mean_course = [&](double a, double b) {
        double s = 0, c = 0;
        for (auto it = lower(compass, a); it != compass.end() && it->t <= b; ++it) {
            s += std::sin(deg_to_rad(it->deg));
            c += std::cos(deg_to_rad(it->deg));
        }
        return wrap_360(rad_to_deg(std::atan2(s, c)));
    };
    auto reject = [&](GnssLogRejection::Reason r, double a, double b, long la, long lb, std::optional<double> sog) {
        GnssLogRejection x;
        x.reason = r;
        x.start_s = a;
        x.end_s = b;
        x.first_line = la;
        x.last_line = lb;
        x.compass_course_deg = mean_course(a, b);
        x.sog_kn = sog;
        sum.rejected.push_back(x);
    };
    // The GNSS samples inside, in runs without a gap.
    auto g = lower(gnss, t0);
    const auto gend = upper(gnss, t1);
    if (g == gend) {
        reject(GnssLogRejection::Reason::no_gnss, t0, t1, compass[st.first].line, compass[st.last].line, std::nullopt);
        return;
    }
    bool first_run = true;
    while (g != gend) {
        auto run_end = g + 1;
        while (run_end != gend && run_end->t - (run_end - 1)->t <= o.max_gap_s) ++run_end;
        if (!first_run) ++sum.gnss_splits;
        first_run = false;
        const double a = g->t, b = (run_end - 1)->t;
        const long la = g->line, lb = (run_end - 1)->line;
        const auto count = static_cast<int>(run_end - g);
        double ve = 0, vn = 0;
        for (auto it = g; it != run_end; ++it) {
            ve += it->sog_kn * std::sin(deg_to_rad(it->cog_deg));
            vn += it->sog_kn * std::cos(deg_to_rad(it->cog_deg));
        }
        ve /= count;
        vn /= count;
        const double sog = std::hypot(ve, vn);
        if (b - a < o.min_duration_s || count < o.min_samples) {
            reject(GnssLogRejection::Reason::too_short, a, b, la, lb, sog);
        } else if (sog < o.min_sog_kn || sog <= 0) {
            reject(GnssLogRejection::Reason::slow, a, b, la, lb, sog);
        } else {
            const double cog = wrap_360(rad_to_deg(std::atan2(ve, vn)));
            std::vector<double> dc, sp;
            std::vector<double> hdg_var, rmc_var;
            for (auto it = g; it != run_end; ++it) {
                dc.push_back(wrap_180(it->cog_deg - cog));
                sp.push_back(it->sog_kn);
                if (it->variation_deg) rmc_var.push_back(*it->variation_deg);
            }
            double mdc = 0, msp = 0;
            for (const double x : dc) mdc += x;
            for (const double x : sp) msp += x;
            mdc /= count;
            msp /= count;

            GnssLogLegSpan span;
            span.start_s = a;
            span.end_s = b;
            // The compass over the same time: circular mean, the spread about it.
            std::vector<double> dk;
            const double kk = mean_course(a, b);
            long lfirst = la, llast = lb;
            for (auto it = lower(compass, a); it != compass.end() && it->t <= b; ++it) {
                dk.push_back(wrap_180(it->deg - kk));
                if (it->variation_deg) hdg_var.push_back(*it->variation_deg);
                lfirst = std::min(lfirst, it->line);
                llast = std::max(llast, it->line);
            }
            double mdk = 0;
            for (const double x : dk) mdk += x;
            if (!dk.empty()) mdk /= static_cast<double>(dk.size());
            span.first_line = lfirst;
            span.last_line = llast;
            span.compass_samples = static_cast<int>(dk.size());
            span.heading_sd_deg = sample_sd(dk, mdk);
            double lat = 0, lon_s = 0, lon_c = 0;
            int nf = 0;
            for (auto it = lower(fixes_, a); it != fixes_.end() && it->t <= b; ++it) {
                lat += it->lat;
                lon_s += std::sin(deg_to_rad(it->lon));
                lon_c += std::cos(deg_to_rad(it->lon));
                ++nf;
            }
            if (nf > 0) {
                span.latitude_deg = lat / nf;
                span.longitude_deg = rad_to_deg(std::atan2(lon_s, lon_c));
            }
            const std::vector<double>& var = hdg_var.empty() ? rmc_var : hdg_var;
            if (!var.empty()) {
                double s = 0;
                for (const double x : var) s += x;
                span.sender_variation_deg = s / static_cast<double>(var.size());
            }

            GnssLeg leg;
            leg.compass_course_deg = kk;
            leg.cog_deg = cog;
            leg.sog_kn = sog;
            leg.n = count;
            leg.cog_sd_deg = sample_sd(dc, mdc);
            leg.sog_sd_kn = sample_sd(sp, msp);
            if (o.sender_variation) leg.variation_deg = span.sender_variation_deg;
            leg.note = fmt::format("log lines {}\u2013{}", span.first_line, span.last_line);
            leg.line = span.first_line;
            out.legs.push_back(std::move(leg));
            out.spans.push_back(span);
        }
        g = run_end;
    }


}

GnssLogLegs find_gnss_legs(const std::string& path, const GnssLogOptions& options) {
    GnssLegFinder finder(options);
    const nmea::SourceSpec spec = path == "-" ? nmea::SourceSpec{nmea::SourceSpec::Kind::standard_input, {}, {}, 0}
                                              : nmea::SourceSpec{nmea::SourceSpec::Kind::file, path, {}, 0};
    nmea::SourceStats stats;
    nmea::LogClock clock;
    long line = 0;
    nmea::read_source(spec, {}, stats, [&](const nmea::RawLine& raw) {
        ++line;
        finder.count_line();
        const nmea::TimedSentence ts = nmea::timed_sentence(raw.text, raw.received_s, clock);
        if (!ts.result.ok()) return true;
        const nmea::Sentence& s = ts.result.sentence();
        const std::optional<double> t = ts.time_s;
        if (!t) {
            finder.count_untimed();
            return true;
        }
        finder.feed(*t, s, line);
        return true;
    });
    return finder.finish(to_string(spec));
}

}  // namespace binnacle
