#include "binnacle/single_course/directive_force.hpp"

#include <cmath>

#include <fmt/format.h>

#include "binnacle/core/error.hpp"

namespace binnacle {

double DirectiveForceRatio::m_ratio_rel() const { return std::hypot(m_hk_rel, m_h_rel); }

namespace {
struct Mean {
    double value = 0;
    double sem = 0;  ///< standard error of the mean
};

Mean mean_of(std::span<const double> v, double m_one, const char* what, const char* field) {
    if (v.empty()) throw InputError(fmt::format("no {} given", what), {}, 0, field);
    if (v.size() > 10000) throw InputError(fmt::format("more than 10000 {}", what), {}, 0, field);
    double sum = 0;
    for (double x : v) {
        if (!std::isfinite(x) || x <= 0.0)
            throw InputError(fmt::format("{} must be positive numbers (got {})", what, x), {}, 0, field);
        sum += x;
    }
    if (!std::isfinite(m_one) || m_one < 0.0)
        throw InputError("the stated reading error must be a number ≥ 0", {}, 0, field);
    const double n = static_cast<double>(v.size());
    Mean m;
    m.value = sum / n;
    double ss = 0;
    for (double x : v) ss += (x - m.value) * (x - m.value);
    const double scatter = v.size() >= 2 ? std::sqrt(ss / (n - 1.0) / n) : 0.0;
    m.sem = std::max(scatter, m_one / std::sqrt(n));
    return m;
}

std::string list(std::span<const double> v) {
    std::string s;
    for (std::size_t i = 0; i < v.size() && i < 12; ++i) s += (i ? ", " : "") + fmt::format("{:g}", v[i]);
    if (v.size() > 12) s += ", ...";
    return s;
}
}  // namespace

DirectiveForceRatio ratio_from_value(double ratio, double m_hk_rel, double m_h_rel) {
    if (!std::isfinite(ratio) || ratio <= 0.0)
        throw InputError(fmt::format("H_k/H must be a positive number (got {})", ratio), {}, 0, "hk_ratio");
    if (ratio > 10.0) throw InputError(fmt::format("H_k/H = {} is not plausible (more than 10)", ratio), {}, 0, "hk_ratio");
    if (!std::isfinite(m_hk_rel) || m_hk_rel < 0.0 || !std::isfinite(m_h_rel) || m_h_rel < 0.0)
        throw InputError("relative errors must be numbers ≥ 0", {}, 0, "m_hk");
    DirectiveForceRatio r;
    r.ratio = ratio;
    r.m_hk_rel = m_hk_rel;
    r.m_h_rel = m_h_rel;
    r.method = "ratio";
    r.detail = "given as a ratio";
    return r;
}

DirectiveForceRatio ratio_from_deflector(std::span<const double> ashore, std::span<const double> aboard,
                                         double m_reading) {
    const Mean a = mean_of(ashore, m_reading, "deflector readings ashore", "deflector_ashore");
    const Mean b = mean_of(aboard, m_reading, "deflector readings aboard", "deflector_aboard");
    DirectiveForceRatio r = ratio_from_value(b.value / a.value, b.sem / b.value, a.sem / a.value);
    r.method = "deflector";
    r.detail = fmt::format("deflector readings ashore {} (mean {:.4g}), aboard {} (mean {:.4g})", list(ashore),
                           a.value, list(aboard), b.value);
    return r;
}

DirectiveForceRatio ratio_from_periods(std::span<const double> ashore_s, std::span<const double> aboard_s,
                                       double m_period_s) {
    const Mean a = mean_of(ashore_s, m_period_s, "periods ashore (s)", "period_ashore");
    const Mean b = mean_of(aboard_s, m_period_s, "periods aboard (s)", "period_aboard");
    // H ∝ 1/T²: a relative error ε in T is 2ε in the force.
    DirectiveForceRatio r = ratio_from_value((a.value / b.value) * (a.value / b.value), 2.0 * b.sem / b.value,
                                             2.0 * a.sem / a.value);
    r.method = "periods";
    r.detail = fmt::format("periods ashore {} s (mean {:.4g} s), aboard {} s (mean {:.4g} s)", list(ashore_s), a.value,
                           list(aboard_s), b.value);
    return r;
}

DirectiveForceRatio ratio_from_intensities(double hk_nT, double h_nT, double m_hk_nT, double m_h_nT) {
    if (!std::isfinite(hk_nT) || hk_nT <= 0.0)
        throw InputError(fmt::format("H_k must be a positive intensity in nT (got {})", hk_nT), {}, 0, "hk_nT");
    if (!std::isfinite(h_nT) || h_nT <= 0.0)
        throw InputError(fmt::format("H must be a positive intensity in nT (got {})", h_nT), {}, 0, "h_nT");
    if (!std::isfinite(m_hk_nT) || m_hk_nT < 0.0 || !std::isfinite(m_h_nT) || m_h_nT < 0.0)
        throw InputError("intensity errors must be numbers ≥ 0 (nT)", {}, 0, "m_hk_nT");
    DirectiveForceRatio r = ratio_from_value(hk_nT / h_nT, m_hk_nT / hk_nT, m_h_nT / h_nT);
    r.method = "magnetometer";
    r.detail = fmt::format("H_k = {:.0f} nT aboard, H = {:.0f} nT ashore", hk_nT, h_nT);
    return r;
}

}  // namespace binnacle
