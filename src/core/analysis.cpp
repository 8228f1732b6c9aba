// Swing analysis: docs/model.md §6-§7.
#include "binnacle/core/analysis.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "binnacle/core/angle.hpp"
#include "binnacle/core/error.hpp"
#include "binnacle/core/model.hpp"
#include "least_squares.hpp"

namespace binnacle {
namespace {

void validate(std::span<const Observation> obs) {
    if (obs.empty()) throw InputError("the swing has no observations");
    for (std::size_t i = 0; i < obs.size(); ++i) {
        const Observation& o = obs[i];
        const long line = o.line > 0 ? o.line : 0;
        const std::string where = o.line > 0 ? std::string() : fmt::format("observation {}: ", i + 1);
        if (!std::isfinite(o.compass_course_deg) || o.compass_course_deg < 0.0 || o.compass_course_deg >= 360.0)
            throw InputError(where + "compass course must lie in [0, 360)", {}, line, "compass_course");
        if (!std::isfinite(o.deviation_deg) || std::fabs(o.deviation_deg) > 180.0)
            throw InputError(where + "deviation must be a finite angle of at most 180°", {}, line, "deviation");
        if (o.has_hk_ratio && !(std::isfinite(o.hk_ratio) && o.hk_ratio > 0.0))
            throw InputError(where + "H_k/H must be a positive number", {}, line, "hk_ratio");
        if (o.has_m_deviation && !(std::isfinite(o.m_deviation_deg) && o.m_deviation_deg > 0.0 &&
                                   o.m_deviation_deg <= 30.0))
            throw InputError(where + "the standard error of the deviation must be a positive number of at most 30°",
                             {}, line, "m_deviation");
    }
}

/// Distinct headings (clusters closer than tol, on the circle) and the largest gap between them.
struct Coverage {
    int distinct = 0;
    double largest_gap_deg = 360;
    double gap_from_deg = 0;
};

Coverage coverage(std::span<const Observation> obs, double tol) {
    std::vector<double> k;
    k.reserve(obs.size());
    for (const auto& o : obs) k.push_back(o.compass_course_deg);
    std::sort(k.begin(), k.end());
    std::vector<double> heads;
    for (double v : k)
        if (heads.empty() || v - heads.back() > tol) heads.push_back(v);
    if (heads.size() > 1 && heads.front() + 360.0 - heads.back() <= tol) heads.pop_back();  // 359.8 ≈ 0.1
    Coverage c;
    c.distinct = static_cast<int>(heads.size());
    if (heads.size() < 2) return c;
    c.largest_gap_deg = 0;
    for (std::size_t i = 0; i < heads.size(); ++i) {
        const double next = (i + 1 < heads.size()) ? heads[i + 1] : heads.front() + 360.0;
        if (next - heads[i] > c.largest_gap_deg) {
            c.largest_gap_deg = next - heads[i];
            c.gap_from_deg = heads[i];
        }
    }
    return c;
}

/// Mean δ on each of the 8 cardinal/intercardinal courses (index k ↔ 45k°), when every one is present.
std::optional<std::array<double, 8>> octant_means(std::span<const Observation> obs, double tol, bool cardinal_only) {
    std::array<double, 8> sum{};
    std::array<int, 8> count{};
    for (const auto& o : obs) {
        const double nearest = std::round(o.compass_course_deg / 45.0);
        if (std::fabs(o.compass_course_deg - 45.0 * nearest) > tol) continue;
        const int k = static_cast<int>(nearest) % 8;
        sum[static_cast<std::size_t>(k)] += o.deviation_deg;
        ++count[static_cast<std::size_t>(k)];
    }
    for (int k = 0; k < 8; k += cardinal_only ? 2 : 1)
        if (count[static_cast<std::size_t>(k)] == 0) return std::nullopt;
    std::array<double, 8> mean{};
    for (std::size_t k = 0; k < 8; ++k) mean[k] = count[k] ? sum[k] / count[k] : 0.0;
    return mean;
}

}  // namespace

SwingAnalysis analyze_swing(std::span<const Observation> obs, const AnalysisOptions& opt) {
    validate(obs);
    SwingAnalysis out;
    out.observations = static_cast<int>(obs.size());
    const Coverage cov = coverage(obs, opt.distinct_tolerance_deg);
    out.distinct_headings = cov.distinct;
    if (cov.distinct < 5)
        throw InputError(fmt::format("only {} distinct heading{} in the swing: at least 5 are needed to determine "
                                     "A, B, C, D and E (8 or more, spread round the circle, are recommended)",
                                     cov.distinct, cov.distinct == 1 ? "" : "s"));
    if (cov.largest_gap_deg >= 180.0)
        throw InputError(fmt::format("all headings lie within one half circle (no heading between {:.1f}° and "
                                     "{:.1f}°): the coefficients would be extrapolated; swing the ship round",
                                     cov.gap_from_deg, wrap_360(cov.gap_from_deg + cov.largest_gap_deg)));

    const std::size_t n = obs.size();
    std::vector<double> kk(n), dev(n);
    for (std::size_t i = 0; i < n; ++i) {
        kk[i] = deg_to_rad(obs[i].compass_course_deg);
        dev[i] = deg_to_rad(obs[i].deviation_deg);
    }
    // Stated standard errors (the m_deviation column): when every observation has one, each is weighted
    // by (m̄/mᵢ)², m̄ = √(n/Σmᵢ⁻²), so σ below is the scatter of an observation of standard error m̄.
    std::size_t with_m = 0;
    for (const auto& o : obs) with_m += o.has_m_deviation;
    std::vector<double> rel(with_m == n ? n : 0);
    if (with_m == n) {
        double inv2 = 0;
        for (const auto& o : obs) inv2 += 1.0 / (o.m_deviation_deg * o.m_deviation_deg);
        out.weighted_by_m_deviation = true;
        out.m_deviation_mean_deg = std::sqrt(static_cast<double>(n) / inv2);
        for (std::size_t i = 0; i < n; ++i) rel[i] = obs[i].m_deviation_deg / out.m_deviation_mean_deg;
    } else if (with_m > 0) {
        out.warnings.push_back(fmt::format("a standard error of the deviation (m_deviation) is given on only {} of "
                                           "the {} observations: the fit weights all of them equally",
                                           with_m, n));
    }
    const Coefficients c = detail::fit_equation1(kk, dev, rel);
    out.coefficients = c;
    out.seed = seed_constants(c);

    // Weighted design at the solution: its rows are ∂δ/∂(A..E), so σ²(WᵀW)⁻¹ is the covariance.
    std::vector<double> slope(n);
    for (std::size_t i = 0; i < n; ++i) slope[i] = equation1_slope(c, kk[i], dev[i]) * (rel.empty() ? 1.0 : rel[i]);
    const auto sys = detail::equation1_system(kk, dev, slope);
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(sys.design);
    const auto& sv = svd.singularValues();
    if (!(sv(4) > 1e-9 * sv(0)))
        throw InputError("the headings of this swing cannot separate the five coefficients (the system is singular)");
    const Eigen::Matrix<double, 5, 5> normal_inv =
        (sys.design.transpose() * sys.design).inverse();

    double ss = 0, ss_plain = 0;  // Σ(weighted residual)², Σ residual², degrees²
    std::vector<double> weighted(n);
    out.residuals.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        double fit = 0;
        try {
            fit = deviation_on_compass_course(c, kk[i]);
        } catch (const DomainError& e) {
            throw InputError(fmt::format("the fitted coefficients describe no physical compass: {}", e.what()), {},
                             obs[i].line);
        }
        Residual& r = out.residuals[i];
        r.compass_course_deg = obs[i].compass_course_deg;
        r.observed_deg = obs[i].deviation_deg;
        r.fitted_deg = rad_to_deg(fit);
        r.residual_deg = wrap_180(r.observed_deg - r.fitted_deg);
        const Eigen::Matrix<double, 5, 1> w = sys.design.row(static_cast<Eigen::Index>(i)).transpose();
        r.leverage = std::clamp(static_cast<double>(w.transpose() * normal_inv * w), 0.0, 1.0);
        r.line = obs[i].line;
        ss_plain += r.residual_deg * r.residual_deg;
        const double rw = rel.empty() ? r.residual_deg : r.residual_deg / rel[i];
        weighted[i] = rw;
        ss += rw * rw;
    }
    out.residual_rms_deg = std::sqrt(ss_plain / static_cast<double>(n));

    const int dof = static_cast<int>(n) - 5;
    if (dof > 0) {
        const double s2 = ss / dof;  // degrees²
        out.sigma_deg = std::sqrt(s2);
        const double s2_rad = deg_to_rad(deg_to_rad(s2));
        Coefficients se;
        se.A = std::sqrt(s2_rad * normal_inv(0, 0));
        se.B = std::sqrt(s2_rad * normal_inv(1, 1));
        se.C = std::sqrt(s2_rad * normal_inv(2, 2));
        se.D = std::sqrt(s2_rad * normal_inv(3, 3));
        se.E = std::sqrt(s2_rad * normal_inv(4, 4));
        out.std_errors = se;
        // Studentized residuals only mean something when there is scatter to compare with: a noise-free
        // (simulated) swing has residuals at rounding level and none are judged.
        if (dof >= 2 && out.sigma_deg > 1e-9) {
            int flagged = 0;
            for (std::size_t i = 0; i < n; ++i) {
                Residual& r = out.residuals[i];
                const double rw = weighted[i];
                const double one_minus_h = 1.0 - r.leverage;
                if (one_minus_h < 1e-9) continue;
                const double s2_without = (dof * s2 - rw * rw / one_minus_h) / (dof - 1);
                if (s2_without <= 0.0) {
                    // Every other observation fits exactly: this one alone carries all the scatter.
                    if (ss > 1e-18) {
                        r.studentized = rw > 0 ? 1e9 : -1e9;
                        r.flagged = true;
                        ++flagged;
                    }
                    continue;
                }
                r.studentized = rw / std::sqrt(s2_without * one_minus_h);
                r.flagged = std::fabs(*r.studentized) > opt.flag_sigma;
                flagged += r.flagged;
            }
            if (flagged > 0)
                out.warnings.push_back(fmt::format(
                    "{} observation{} beyond {:g}σ of the fit: check {} and re-observe if in doubt", flagged,
                    flagged == 1 ? "" : "s", opt.flag_sigma, flagged == 1 ? "it" : "them"));
        }
        // χ² check of the stated standard errors: σ̂²/m̄² ~ χ²(dof)/dof; beyond its 99.5 % point (≈ 1 +
        // 2.6·√(2/dof) for large dof, a coarse but safe bound here) the stated errors are too small.
        if (out.weighted_by_m_deviation && dof >= 3) {
            const double factor = s2 / (out.m_deviation_mean_deg * out.m_deviation_mean_deg);
            if (factor > 1.0 + 2.6 * std::sqrt(2.0 / dof) + 4.0 / dof)
                out.warnings.push_back(fmt::format(
                    "the scatter about the fit ({:.2f}°) is {:.1f} times the stated standard errors (m_deviation, "
                    "{:.2f}° typical): they are too optimistic, or an observation is wrong",
                    std::sqrt(s2), std::sqrt(factor), out.m_deviation_mean_deg));
        }
    } else {
        out.warnings.push_back("exactly 5 observations: the fit passes through every one of them, so there are "
                               "no residuals to judge it by and no standard errors");
    }
    if (cov.distinct < 8)
        out.warnings.push_back(fmt::format("only {} distinct headings: 8 or more, spread round the circle, are "
                                           "recommended",
                                           cov.distinct));

    // λ from H_k/H (docs/model.md §7).
    double rh = 0, hh = 0, rsum = 0;
    int m = 0;
    std::vector<double> hk_model;
    for (std::size_t i = 0; i < n; ++i) {
        if (!obs[i].has_hk_ratio) continue;
        const double h = directive_force_ratio(c, kk[i], deg_to_rad(out.residuals[i].fitted_deg));
        rh += obs[i].hk_ratio * h;
        hh += h * h;
        rsum += obs[i].hk_ratio;
        ++m;
    }
    if (m > 0) {
        LambdaEstimate le;
        le.count = m;
        le.lambda = rh / hh;
        le.lambda_mean = rsum / m;
        double s = 0;
        std::array<int, 8> on_octant{};
        bool all_on_octants = true;
        for (std::size_t i = 0; i < n; ++i) {
            if (!obs[i].has_hk_ratio) continue;
            const double h = directive_force_ratio(c, kk[i], deg_to_rad(out.residuals[i].fitted_deg));
            s += (obs[i].hk_ratio - le.lambda * h) * (obs[i].hk_ratio - le.lambda * h);
            const double q = obs[i].compass_course_deg / 45.0;
            if (std::fabs(q - std::round(q)) * 45.0 > opt.classical_tolerance_deg) all_on_octants = false;
            else ++on_octant[static_cast<std::size_t>(static_cast<int>(std::round(q)) % 8)];
        }
        le.mean_is_eight_course =
            all_on_octants && m == 8 && std::all_of(on_octant.begin(), on_octant.end(), [](int v) { return v == 1; });
        le.hk_rms = std::sqrt(s / m);
        if (m >= 2) le.std_error = std::sqrt(s / (m - 1) / hh);
        if (!le.mean_is_eight_course)
            out.warnings.push_back("the H_k/H ratios are not one on each of the 8 cardinal and intercardinal "
                                   "courses, so their plain mean (the seed's λ) carries a course bias; the "
                                   "least-squares λ does not");
        out.lambda = le;
    }

    // The classical formulas (approximate coefficients, degrees).
    if (auto mean = octant_means(obs, opt.classical_tolerance_deg, false)) {
        const auto& d = *mean;  // N NE E SE S SW W NW
        ClassicalCoefficients cl;
        cl.coefficients.A = (d[0] + d[1] + d[2] + d[3] + d[4] + d[5] + d[6] + d[7]) / 8.0;
        cl.coefficients.B = (d[2] - d[6]) / 2.0;
        cl.coefficients.C = (d[0] - d[4]) / 2.0;
        cl.coefficients.D = (d[1] + d[5] - d[3] - d[7]) / 4.0;
        cl.coefficients.E = (d[0] + d[4] - d[2] - d[6]) / 4.0;
        out.classical = cl;
    }
    if (auto mean = octant_means(obs, opt.classical_tolerance_deg, true)) {
        const auto& d = *mean;
        ClassicalCoefficients cl;
        cl.eight_course = false;
        cl.coefficients.A = (d[0] + d[2] + d[4] + d[6]) / 4.0;
        cl.coefficients.B = (d[2] - d[6]) / 2.0;
        cl.coefficients.C = (d[0] - d[4]) / 2.0;
        cl.coefficients.E = (d[0] + d[4] - d[2] - d[6]) / 4.0;
        out.classical_four = cl;
    }
    return out;
}

}  // namespace binnacle
