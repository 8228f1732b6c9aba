// The velocity-circle swing: docs/gnss-swing.md (the derivation, its assumptions and how they fail).
#include "binnacle/core/gnss_swing.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "binnacle/core/angle.hpp"
#include "binnacle/core/error.hpp"
#include "binnacle/core/model.hpp"
#include "binnacle/core/text.hpp"
#include "least_squares.hpp"

namespace binnacle {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr int kUnknowns = 8;  // c_E, c_N, V, A, B, C, D, E
using Vec2 = Eigen::Vector2d;
using Mat2 = Eigen::Matrix2d;
using Theta = Eigen::Matrix<double, kUnknowns, 1>;

/// u(ψ): the unit vector of a direction ψ (radians from north, clockwise), (east, north).
Vec2 unit(double psi) { return {std::sin(psi), std::cos(psi)}; }
/// du/dψ: the unit vector 90° to starboard of ψ.
Vec2 starboard(double psi) { return {std::cos(psi), -std::sin(psi)}; }
/// Direction of (east, north) in [0, 2π).
double direction(const Vec2& v) {
    double a = std::atan2(v.x(), v.y());
    if (a < 0) a += 2 * kPi;
    return a;
}

/// One leg, prepared: its measured ground velocity and the parts of its covariance.
struct Prepared {
    double kk = 0;        ///< rad
    double variation = 0; ///< rad
    Vec2 g;               ///< measured mean ground velocity, kn (east, north)
    Mat2 gnss_cov;        ///< the COG/SOG part of its covariance, kn²
};

Prepared prepare(const GnssLeg& l, const GnssSwingOptions& o) {
    Prepared p;
    p.kk = deg_to_rad(l.compass_course_deg);
    p.variation = deg_to_rad(l.variation_deg.value_or(o.variation_deg));
    const double cog = deg_to_rad(l.cog_deg);
    p.g = l.sog_kn * unit(cog);
    const GnssLegVelocityError e = leg_velocity_error(l, o);
    const Vec2 a = unit(cog), x = starboard(cog);
    p.gnss_cov = e.along_kn * e.along_kn * a * a.transpose() + e.across_kn * e.across_kn * x * x.transpose();
    return p;
}

/// The leg's whole covariance at the heading ψ and speed V of the model: the GNSS part, the speed through
/// the water along the heading, the compass course across it (V·σ_KK).
Mat2 leg_cov(const Prepared& p, double psi, double speed, const GnssSwingOptions& o) {
    const Vec2 a = unit(psi), x = starboard(psi);
    const double across = speed * deg_to_rad(o.compass_sd_deg);
    return p.gnss_cov + o.speed_sd_kn * o.speed_sd_kn * a * a.transpose() + across * across * x * x.transpose();
}

Coefficients coefficients_of(const Theta& t) { return {t(3), t(4), t(5), t(6), t(7)}; }

/// δ on KK and ∂δ/∂(A…E) (implicit differentiation of eq. (1): ∂δ/∂cₖ = rowₖ/slope).
struct DeviationAndGradient {
    double deviation = 0;
    Eigen::Matrix<double, 5, 1> gradient;
};
DeviationAndGradient deviation_with_gradient(const Coefficients& c, double kk) {
    DeviationAndGradient d;
    d.deviation = deviation_on_compass_course(c, kk);
    const Equation1Row row = equation1_row(kk, d.deviation);
    const double slope = equation1_slope(c, kk, d.deviation);
    for (int k = 0; k < 5; ++k) d.gradient(k) = row.a[static_cast<std::size_t>(k)] / slope;
    return d;
}

/// The whitened system at θ: residuals and Jacobian, 2 rows a leg (+1 for the reference).
struct System {
    Eigen::VectorXd r;
    Eigen::MatrixXd J;
    std::vector<double> leg_chi2;
};

System whitened_system(const std::vector<Prepared>& legs, const Theta& t, const GnssSwingOptions& o) {
    const Coefficients c = coefficients_of(t);
    const auto m = static_cast<Eigen::Index>(legs.size());
    const Eigen::Index rows = 2 * m + (o.reference ? 1 : 0);
    System s;
    s.r.resize(rows);
    s.J.setZero(rows, kUnknowns);
    s.leg_chi2.resize(legs.size());
    for (Eigen::Index i = 0; i < m; ++i) {
        const Prepared& p = legs[static_cast<std::size_t>(i)];
        const DeviationAndGradient d = deviation_with_gradient(c, p.kk);
        const double psi = p.kk + d.deviation + p.variation;
        const double V = t(2);
        const Vec2 model = V * unit(psi) + Vec2(t(0), t(1));
        Eigen::Matrix<double, 2, kUnknowns> jac;
        jac.setZero();
        jac(0, 0) = 1.0;
        jac(1, 1) = 1.0;
        jac.col(2) = unit(psi);
        const Vec2 dpsi = V * starboard(psi);
        for (int k = 0; k < 5; ++k) jac.col(3 + k) = dpsi * d.gradient(k);
        const Eigen::LLT<Mat2> llt(leg_cov(p, psi, V, o));
        const Vec2 e = llt.matrixL().solve(p.g - model);
        s.r.segment<2>(2 * i) = e;
        s.J.block<2, kUnknowns>(2 * i, 0) = llt.matrixL().solve(jac);
        s.leg_chi2[static_cast<std::size_t>(i)] = e.squaredNorm();
    }
    if (o.reference) {
        const DeviationAndGradient d = deviation_with_gradient(c, deg_to_rad(o.reference->compass_course_deg));
        const double sd = deg_to_rad(o.reference->sd_deg);
        s.r(rows - 1) = wrap_pi(deg_to_rad(o.reference->deviation_deg) - d.deviation) / sd;
        for (int k = 0; k < 5; ++k) s.J(rows - 1, 3 + k) = d.gradient(k) / sd;
    }
    return s;
}

void validate(std::span<const GnssLeg> legs, const GnssSwingOptions& o) {
    for (std::size_t i = 0; i < legs.size(); ++i) {
        const GnssLeg& l = legs[i];
        const long line = l.line > 0 ? l.line : 0;
        const std::string where = l.line > 0 ? std::string() : fmt::format("leg {}: ", i + 1);
        auto bad = [&](const char* field, const std::string& why) { throw InputError(where + why, {}, line, field); };
        if (!std::isfinite(l.compass_course_deg) || l.compass_course_deg < 0.0 || l.compass_course_deg >= 360.0)
            bad("compass_course", "the compass course must lie in [0, 360)");
        if (!std::isfinite(l.cog_deg) || l.cog_deg < 0.0 || l.cog_deg >= 360.0)
            bad("cog", "the course over ground must lie in [0, 360)");
        if (!std::isfinite(l.sog_kn) || l.sog_kn <= 0.0 || l.sog_kn > 60.0)
            bad("sog", "the speed over ground must be positive and at most 60 kn (a leg under way)");
        if (l.n < 1) bad("n", "the number of samples must be at least 1");
        if (l.cog_sd_deg && !(std::isfinite(*l.cog_sd_deg) && *l.cog_sd_deg > 0.0 && *l.cog_sd_deg <= 90.0))
            bad("cog_sd", "the COG's standard deviation must be positive and at most 90°");
        if (l.sog_sd_kn && !(std::isfinite(*l.sog_sd_kn) && *l.sog_sd_kn > 0.0 && *l.sog_sd_kn <= 10.0))
            bad("sog_sd", "the SOG's standard deviation must be positive and at most 10 kn");
        if (l.variation_deg && !(std::isfinite(*l.variation_deg) && std::fabs(*l.variation_deg) <= 180.0))
            bad("variation", "the variation must be a finite angle of at most 180°");
    }
    auto positive = [](double v, double most, const char* what) {
        if (!(std::isfinite(v) && v > 0.0 && v <= most))
            throw InputError(fmt::format("{} must be positive and at most {}", what, most));
    };
    positive(o.cog_sd_deg, 90.0, "the default COG standard deviation (degrees)");
    positive(o.sog_sd_kn, 10.0, "the default SOG standard deviation (knots)");
    positive(o.speed_sd_kn, 10.0, "the speed-through-the-water scatter (knots)");
    positive(o.compass_sd_deg, 30.0, "the compass course's standard error (degrees)");
    if (!(std::isfinite(o.variation_deg) && std::fabs(o.variation_deg) <= 180.0))
        throw InputError("the variation must be a finite angle of at most 180°");
    if (o.reference) {
        const GnssReference& r = *o.reference;
        if (!(std::isfinite(r.compass_course_deg) && r.compass_course_deg >= 0.0 && r.compass_course_deg < 360.0))
            throw InputError("the reference's compass course must lie in [0, 360)");
        if (!(std::isfinite(r.deviation_deg) && std::fabs(r.deviation_deg) <= 180.0))
            throw InputError("the reference's deviation must be a finite angle of at most 180°");
        positive(r.sd_deg, 30.0, "the reference's standard error (degrees)");
    }
}

/// χ² with 2 degrees of freedom at the two-sided probability of `sigma` normal standard deviations.
double chi2_2dof(double sigma) { return -2.0 * std::log(std::erfc(sigma / std::sqrt(2.0))); }

struct Fit {
    Theta theta;
    Eigen::Matrix<double, kUnknowns, kUnknowns> normal_inverse;  ///< (JᵀJ)⁻¹ at the solution
    System system;
    int iterations = 0;
};

Fit solve(const std::vector<Prepared>& legs, Theta t, const GnssSwingOptions& o) {
    auto cost = [&](const Theta& th) {
        try {
            return whitened_system(legs, th, o).r.squaredNorm();
        } catch (const DomainError&) {
            return std::numeric_limits<double>::infinity();
        }
    };
    Fit f;
    double current = cost(t);
    for (f.iterations = 1; f.iterations <= 50; ++f.iterations) {
        const System s = whitened_system(legs, t, o);
        const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(s.J);
        if (qr.rank() < kUnknowns)
            throw InputError("the legs do not determine the current, the speed and A…E together (spread the compass "
                             "courses round the circle)");
        const Theta step = qr.solve(s.r);
        // Step halving: the model is close to linear near the solution, but a poor start may overshoot.
        double scale = 1.0, next = cost(t + step);
        while (!(next <= current) && scale > 1e-6) {
            scale *= 0.5;
            next = cost(t + scale * step);
        }
        if (!(next <= current)) break;  // no descent left: at the minimum to rounding
        t += scale * step;
        const bool small = (scale * step).cwiseAbs().maxCoeff() < 1e-12 * std::max(1.0, t.cwiseAbs().maxCoeff());
        current = next;
        if (small) break;
    }
    if (f.iterations > 50) throw InputError("the velocity-circle fit did not converge in 50 iterations");
    f.theta = t;
    f.system = whitened_system(legs, t, o);
    const Eigen::MatrixXd N = f.system.J.transpose() * f.system.J;
    f.normal_inverse = N.inverse();
    if (!f.normal_inverse.allFinite())
        throw InputError("the legs do not determine the current, the speed and A…E together");
    return f;
}

}  // namespace

GnssReference parse_gnss_reference(const std::string& text, const std::string& source) {
    std::vector<std::string> parts;
    std::size_t start = 0;
    for (;;) {
        const std::size_t comma = text.find(',', start);
        parts.push_back(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    if (parts.size() < 2 || parts.size() > 3)
        throw InputError(fmt::format("expected KK,DEV[,SD] (e.g. 045,1.5E,0.3), got {} part{}", parts.size(),
                                     parts.size() == 1 ? "" : "s"),
                         source);
    GnssReference r;
    const auto part = [&](const char* what, auto&& f) {
        try {
            return f();
        } catch (const InputError& e) {
            throw InputError(fmt::format("{} of KK,DEV,SD: {}", what, e.reason()), source);
        }
    };
    r.compass_course_deg = part("the compass course KK", [&] { return Course::parse(parts[0]).degrees(); });
    r.deviation_deg = part("the deviation DEV", [&] { return Correction::parse(parts[1]).degrees(); });
    if (std::fabs(r.deviation_deg) > 90.0)
        throw InputError("the deviation DEV of KK,DEV,SD must be within ±90°", source);
    if (parts.size() == 3) {
        r.sd_deg = part("the standard error SD", [&] {
            double v = 0;
            const std::string& t = parts[2];
            const auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v, std::chars_format::fixed);
            if (t.empty() || ec != std::errc() || p != t.data() + t.size())
                throw InputError(fmt::format("\"{}\" is not a number of degrees", quote_input(t.substr(0, 30))));
            return v;
        });
        if (!(std::isfinite(r.sd_deg) && r.sd_deg > 0.0 && r.sd_deg <= 10.0))
            throw InputError("the standard error SD of KK,DEV,SD must be more than 0° and at most 10°", source);
    }
    return r;
}

GnssLegVelocityError leg_velocity_error(const GnssLeg& l, const GnssSwingOptions& o) {
    const double root_n = std::sqrt(static_cast<double>(std::max(l.n, 1)));
    const double se_sog = l.sog_sd_kn.value_or(o.sog_sd_kn) / root_n;
    const double se_cog = deg_to_rad(l.cog_sd_deg.value_or(o.cog_sd_deg)) / root_n;
    // Across the track the COG's error times the SOG, but never less than the SOG's: a GNSS velocity's
    // noise is about the same in every direction (Doppler), and a slow leg's COG is poorer than its sd says.
    return {se_sog, std::max(l.sog_kn * se_cog, se_sog)};
}

VelocityCircle fit_velocity_circle(std::span<const GnssLeg> legs) {
    if (legs.size() < 3)
        throw InputError(fmt::format("{} leg{}: a circle needs at least 3 legs on different courses", legs.size(),
                                     legs.size() == 1 ? "" : "s"));
    std::vector<Vec2> g;
    for (const GnssLeg& l : legs) g.push_back(l.sog_kn * unit(deg_to_rad(l.cog_deg)));
    // Kåsa's algebraic fit, x² + y² = 2ax + 2by + k (linear), centred on the mean for conditioning ...
    Vec2 mean = Vec2::Zero();
    for (const Vec2& p : g) mean += p;
    mean /= static_cast<double>(g.size());
    Eigen::MatrixXd M(static_cast<Eigen::Index>(g.size()), 3);
    Eigen::VectorXd rhs(static_cast<Eigen::Index>(g.size()));
    for (std::size_t i = 0; i < g.size(); ++i) {
        const Vec2 p = g[i] - mean;
        M.row(static_cast<Eigen::Index>(i)) << 2 * p.x(), 2 * p.y(), 1.0;
        rhs(static_cast<Eigen::Index>(i)) = p.squaredNorm();
    }
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(M);
    const double spread = std::sqrt(rhs.mean());
    qr.setThreshold(1e-9);
    if (qr.rank() < 3 || spread < 1e-6)
        throw InputError("the legs' ground velocities lie on a line, not round a circle: steer courses spread round "
                         "the compass");
    const Eigen::Vector3d s = qr.solve(rhs);
    Vec2 centre(s(0), s(1));
    double radius = std::sqrt(std::max(0.0, s(2) + centre.squaredNorm()));
    // ... then the geometric fit, Σ(|gᵢ − c| − r)² by Gauss-Newton from there.
    for (int it = 0; it < 30; ++it) {
        Eigen::MatrixXd J(static_cast<Eigen::Index>(g.size()), 3);
        Eigen::VectorXd r(static_cast<Eigen::Index>(g.size()));
        for (std::size_t i = 0; i < g.size(); ++i) {
            const Vec2 d = g[i] - mean - centre;
            const double len = std::max(d.norm(), 1e-12);
            r(static_cast<Eigen::Index>(i)) = len - radius;
            J.row(static_cast<Eigen::Index>(i)) << -d.x() / len, -d.y() / len, -1.0;
        }
        const Eigen::Vector3d step = J.colPivHouseholderQr().solve(-r);
        if (!step.allFinite()) break;
        centre += step.head<2>();
        radius += step(2);
        if (step.norm() < 1e-13) break;
    }
    centre += mean;
    if (!(std::isfinite(radius) && radius > 0.0 && centre.allFinite()))
        throw InputError("the legs' ground velocities do not determine a circle");
    VelocityCircle c;
    c.east_kn = centre.x();
    c.north_kn = centre.y();
    c.speed_kn = std::fabs(radius);
    double ss = 0;
    for (const Vec2& p : g) ss += std::pow((p - centre).norm() - c.speed_kn, 2);
    c.rms_kn = std::sqrt(ss / static_cast<double>(g.size()));
    return c;
}

GnssSwing gnss_swing(std::span<const GnssLeg> legs, const GnssSwingOptions& o) {
    validate(legs, o);
    if (legs.size() < 5)
        throw InputError(fmt::format("{} leg{}: A…E need at least 5 legs on distinct compass courses (3 give only the "
                                     "current and each leg's deviation: fit_velocity_circle)",
                                     legs.size(), legs.size() == 1 ? "" : "s"));
    std::vector<Prepared> prepared;
    for (const GnssLeg& l : legs) prepared.push_back(prepare(l, o));

    // The start: the circle's centre and radius, each leg's heading from it, A…E from those deviations
    // (an ordinary swing: analyze_swing also checks the courses' spread and says what is missing).
    const VelocityCircle circle = fit_velocity_circle(legs);
    std::vector<Observation> start_obs;
    for (std::size_t i = 0; i < legs.size(); ++i) {
        const Prepared& p = prepared[i];
        const double psi = direction(p.g - Vec2(circle.east_kn, circle.north_kn));
        Observation ob;
        ob.compass_course_deg = legs[i].compass_course_deg;
        ob.deviation_deg = rad_to_deg(wrap_pi(psi - p.variation - p.kk));
        ob.line = legs[i].line;
        start_obs.push_back(ob);
    }
    SwingAnalysis start;
    try {
        start = analyze_swing(start_obs);
    } catch (const InputError& e) {
        throw InputError(fmt::format("the legs as a swing: {}", e.reason()));
    }
    Theta t;
    t << circle.east_kn, circle.north_kn, circle.speed_kn, start.coefficients.A, start.coefficients.B,
        start.coefficients.C, start.coefficients.D, start.coefficients.E;
    const Fit fit = solve(prepared, t, o);

    GnssSwing out;
    const Coefficients c = coefficients_of(fit.theta);
    const Vec2 cur(fit.theta(0), fit.theta(1));
    const double V = fit.theta(2);
    if (!(V > 0.0)) throw InputError("the fit found no positive speed through the water");
    out.speed_kn = V;
    out.iterations = fit.iterations;
    out.equations = static_cast<int>(fit.system.r.size());
    out.unknowns = kUnknowns;
    const int dof = out.equations - out.unknowns;
    const double chi2 = fit.system.r.squaredNorm();
    // The standard errors: the stated errors', scaled up when the legs scatter more than those state, never
    // down. The legs' errors have two kinds of degrees of freedom (along the heading about m − 3, across it
    // about m − 5: 5 and 3 for an 8-leg swing), too few to scale one kind by the other's scatter, so a
    // scatter smaller than stated is taken as luck, not as better instruments (docs/gnss-swing.md §4).
    double scale = 1.0;
    if (dof > 0) {
        out.scatter_ratio = std::sqrt(chi2 / dof);
        scale = std::max(1.0, *out.scatter_ratio);
    }
    const Eigen::Matrix<double, kUnknowns, kUnknowns> cov = scale * scale * fit.normal_inverse;
    auto sd = [&](int k) { return std::sqrt(std::max(0.0, cov(k, k))); };

    // The current.
    out.current.east_kn = cur.x();
    out.current.north_kn = cur.y();
    out.current.drift_kn = cur.norm();
    out.current.set_deg = out.current.drift_kn > 0 ? wrap_360(rad_to_deg(direction(cur))) : 0.0;
    if (dof > 0) {
        out.current.east_sd_kn = sd(0);
        out.current.north_sd_kn = sd(1);
        const Mat2 cc = cov.block<2, 2>(0, 0);
        const double d = std::max(out.current.drift_kn, 1e-12);
        const Vec2 along = cur / d, across(along.y(), -along.x());
        out.current.drift_sd_kn = std::sqrt(along.dot(cc * along));
        out.current.set_sd_deg = rad_to_deg(std::sqrt(across.dot(cc * across)) / d);
        out.speed_sd_kn = sd(2);
    }

    // The coefficients, as a swing analysis of the legs' deviations with the joint fit's numbers.
    SwingAnalysis& sw = out.swing;
    sw.coefficients = c;
    if (dof > 0) sw.std_errors = Coefficients{sd(3), sd(4), sd(5), sd(6), sd(7)};
    if (dof > 0)
        for (int r = 0; r < 5; ++r)
            for (int k = 0; k < 5; ++k) out.coefficient_covariance[static_cast<std::size_t>(r * 5 + k)] = cov(3 + r, 3 + k);
    sw.observations = static_cast<int>(legs.size());
    sw.distinct_headings = start.distinct_headings;
    sw.seed = seed_constants(c);
    const double flag_chi2 = chi2_2dof(o.flag_sigma);
    double ss = 0;
    std::vector<Observation> leg_obs;
    for (std::size_t i = 0; i < legs.size(); ++i) {
        const Prepared& p = prepared[i];
        GnssLegResult r;
        r.line = legs[i].line;
        r.compass_course_deg = legs[i].compass_course_deg;
        const Vec2 through_water = p.g - cur;
        const double psi = direction(through_water);
        r.true_heading_deg = wrap_360(rad_to_deg(psi));
        r.deviation_deg = rad_to_deg(wrap_pi(psi - p.variation - p.kk));
        const double fitted = deviation_on_compass_course(c, p.kk);
        r.fitted_deg = rad_to_deg(fitted);
        r.residual_deg = rad_to_deg(wrap_pi(deg_to_rad(r.deviation_deg) - fitted));
        const double psi_model = p.kk + fitted + p.variation;
        const Vec2 e = p.g - (V * unit(psi_model) + cur);
        r.along_residual_kn = e.dot(unit(psi_model));
        r.across_residual_kn = e.dot(starboard(psi_model));
        const Mat2 leg = leg_cov(p, psi, V, o);
        r.m_deviation_deg = rad_to_deg(std::sqrt(starboard(psi).dot(leg * starboard(psi))) / V);
        r.drift_angle_deg = rad_to_deg(wrap_pi(deg_to_rad(legs[i].cog_deg) - psi));
        r.whitened = std::sqrt(fit.system.leg_chi2[i]);
        r.flagged = fit.system.leg_chi2[i] > flag_chi2 * scale * scale;
        ss += r.residual_deg * r.residual_deg;
        Residual res;
        res.compass_course_deg = r.compass_course_deg;
        res.observed_deg = r.deviation_deg;
        res.fitted_deg = r.fitted_deg;
        res.residual_deg = r.residual_deg;
        res.flagged = r.flagged;
        res.line = r.line;
        sw.residuals.push_back(res);
        Observation ob;
        ob.compass_course_deg = r.compass_course_deg;
        ob.deviation_deg = r.deviation_deg;
        ob.m_deviation_deg = std::min(30.0, std::max(r.m_deviation_deg, 1e-6));
        ob.has_m_deviation = true;
        ob.line = r.line;
        ob.source = "GNSS velocity circle";
        leg_obs.push_back(ob);
        out.legs.push_back(r);
    }
    sw.residual_rms_deg = std::sqrt(ss / static_cast<double>(legs.size()));
    if (dof > 0) sw.sigma_deg = sw.residual_rms_deg * std::sqrt(static_cast<double>(legs.size()) / std::max(1, dof));
    // The classical coefficients and the course-coverage warnings, from the legs' deviations as a swing.
    const SwingAnalysis as_swing = analyze_swing(leg_obs);
    sw.classical = as_swing.classical;
    sw.classical_four = as_swing.classical_four;
    for (const std::string& w : as_swing.warnings)
        if (w.find("distinct heading") != std::string::npos || w.find("gap") != std::string::npos)
            sw.warnings.push_back(w);

    // The reference: first checked against the legs alone, then its effect is in the fit above.
    if (o.reference) {
        GnssSwingOptions without = o;
        without.reference.reset();
        const Fit alone = solve(prepared, fit.theta, without);
        const double kk = deg_to_rad(o.reference->compass_course_deg);
        const DeviationAndGradient d = deviation_with_gradient(coefficients_of(alone.theta), kk);
        const int dof_alone = 2 * static_cast<int>(legs.size()) - kUnknowns;
        const double s2 = dof_alone > 0 ? std::max(1.0, alone.system.r.squaredNorm() / dof_alone) : 1.0;
        const Eigen::Matrix<double, 5, 5> cab = s2 * alone.normal_inverse.block<5, 5>(3, 3);
        GnssReferenceCheck chk;
        chk.reference = *o.reference;
        chk.circle_deg = rad_to_deg(d.deviation);
        chk.circle_sd_deg = rad_to_deg(std::sqrt(std::max(0.0, d.gradient.dot(cab * d.gradient))));
        chk.difference_deg = rad_to_deg(wrap_pi(deg_to_rad(o.reference->deviation_deg) - d.deviation));
        chk.z = chk.difference_deg / std::hypot(o.reference->sd_deg, chk.circle_sd_deg);
        if (std::fabs(chk.z) > 3.0)
            out.warnings.push_back(fmt::format(
                "the reference ({:.2f}° on compass course {:.1f}°) differs from the circle's {:.2f}° ± {:.2f}° by "
                "{:.2f}° ({:.1f} standard errors): the speed through the water changed with the heading, the ship "
                "made leeway, or the reference is wrong (docs/gnss-swing.md)",
                o.reference->deviation_deg, o.reference->compass_course_deg, chk.circle_deg, chk.circle_sd_deg,
                chk.difference_deg, chk.z));
        out.reference_check = chk;
    }

    // What the fit says about its own assumptions.
    if (dof > 0 && out.scatter_ratio && *out.scatter_ratio > 2.0)
        out.warnings.push_back(fmt::format(
            "the legs scatter {:.1f} times more than their errors state (χ² {:.1f} for {} degrees of freedom): "
            "the speed through the water or the current changed during the swing, or the errors given are too "
            "small; the standard errors are scaled up by it",
            *out.scatter_ratio, chi2, dof));
    if (dof <= 2)
        out.warnings.push_back(fmt::format(
            "{} equations for {} unknowns: {} the standard errors rest on little; 8 legs are the usual swing",
            out.equations, out.unknowns,
            dof <= 0 ? "nothing is left over to check the fit, and" : "few are left over to check the fit, and"));
    for (std::size_t i = 0; i < legs.size(); ++i) {
        if (out.legs[i].flagged)
            out.warnings.push_back(fmt::format(
                "leg {} (compass course {:.1f}°{}) is off the circle by {:.2f} kn along and {:.2f} kn across the "
                "heading, beyond its errors: a leg not steady, a turn in its means, or the current changed",
                i + 1, legs[i].compass_course_deg, legs[i].line > 0 ? fmt::format(", line {}", legs[i].line) : "",
                out.legs[i].along_residual_kn, out.legs[i].across_residual_kn));
        if (legs[i].sog_kn < o.slow_sog_kn)
            out.warnings.push_back(fmt::format(
                "leg {} is slow over the ground ({:.2f} kn): a receiver's COG is poor or frozen below about {:.1f} kn",
                i + 1, legs[i].sog_kn, o.slow_sog_kn));
    }
    if (out.current.drift_kn > 0.5 * V)
        out.warnings.push_back(fmt::format(
            "the current ({:.2f} kn) is more than half the speed through the water ({:.2f} kn): the legs against it "
            "are slow over the ground and COG as the heading would be off by up to {:.0f}°; the circle holds while "
            "every leg makes way and its COG errors are stated",
            out.current.drift_kn, V, rad_to_deg(std::asin(std::min(1.0, out.current.drift_kn / V)))));
    // Two legs on one compass course: their difference is the change of the current (or speed) between them.
    for (std::size_t i = 0; i < legs.size(); ++i)
        for (std::size_t j = i + 1; j < legs.size(); ++j) {
            if (std::fabs(rad_to_deg(wrap_pi(prepared[i].kk - prepared[j].kk))) > 2.0) continue;
            const Vec2 diff = prepared[i].g - prepared[j].g;
            const double psi = prepared[i].kk + deviation_on_compass_course(c, prepared[i].kk) + prepared[i].variation;
            const Mat2 both = leg_cov(prepared[i], psi, V, o) + leg_cov(prepared[j], psi, V, o);
            const double z2 = diff.dot(both.ldlt().solve(diff));
            if (z2 > flag_chi2)
                out.warnings.push_back(fmt::format(
                    "legs {} and {} steered the same compass course but their ground velocities differ by {:.2f} kn "
                    "(χ² {:.1f}): the current or the speed through the water changed between them",
                    i + 1, j + 1, diff.norm(), z2));
        }
    for (const std::string& w : sw.warnings) out.warnings.push_back(w);
    sw.warnings = out.warnings;
    return out;
}

GnssSwingMonteCarlo gnss_swing_monte_carlo(std::span<const GnssLeg> legs, const GnssSwingOptions& o,
                                           const GnssSwing& fitted, int runs, std::uint64_t seed) {
    if (runs < 2 || runs > 1000000) throw InputError("the Monte Carlo needs between 2 and 1 000 000 runs");
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> z;
    const double scale = std::max(1.0, fitted.scatter_ratio.value_or(1.0));
    const Coefficients c = fitted.swing.coefficients;
    const Vec2 cur(fitted.current.east_kn, fitted.current.north_kn);
    const double V = fitted.speed_kn;
    std::vector<Prepared> prepared;
    for (const GnssLeg& l : legs) prepared.push_back(prepare(l, o));
    GnssSwingMonteCarlo mc;
    mc.runs = runs;
    std::vector<std::array<double, 10>> draws;
    for (int k = 0; k < runs; ++k) {
        std::vector<GnssLeg> drawn(legs.begin(), legs.end());
        for (std::size_t i = 0; i < drawn.size(); ++i) {
            const Prepared& p = prepared[i];
            const double psi = p.kk + deviation_on_compass_course(c, p.kk) + p.variation;
            const Eigen::LLT<Mat2> llt(leg_cov(p, psi, V, o));
            const Mat2 L = llt.matrixL();
            const Vec2 g = V * unit(psi) + cur + scale * (L * Vec2(z(rng), z(rng)));
            drawn[i].cog_deg = wrap_360(rad_to_deg(direction(g)));
            drawn[i].sog_kn = std::max(g.norm(), 1e-3);
        }
        GnssSwingOptions oo = o;
        if (oo.reference) {
            const double kk = deg_to_rad(oo.reference->compass_course_deg);
            oo.reference->deviation_deg = rad_to_deg(deviation_on_compass_course(c, kk)) + scale * oo.reference->sd_deg * z(rng);
        }
        try {
            const GnssSwing s = gnss_swing(drawn, oo);
            const CoefficientsDeg d = to_degrees(s.swing.coefficients);
            draws.push_back({d.A, d.B, d.C, d.D, d.E, s.current.east_kn, s.current.north_kn, s.current.drift_kn,
                             s.current.set_deg, s.speed_kn});
        } catch (const InputError&) {
            ++mc.failed;
        }
    }
    if (draws.size() < 2) throw InputError("the Monte Carlo's fits were refused in nearly every run");
    const double n = static_cast<double>(draws.size());
    std::array<double, 10> mean{}, var{};
    for (const auto& d : draws)
        for (std::size_t k = 0; k < 10; ++k) mean[k] += d[k] / n;
    // The set's spread about the circular mean (a set near 0°/360° must not scatter by 360°).
    for (const auto& d : draws)
        for (std::size_t k = 0; k < 10; ++k) {
            double e = d[k] - mean[k];
            if (k == 8) e = rad_to_deg(wrap_pi(deg_to_rad(d[k] - fitted.current.set_deg)));
            var[k] += e * e / (n - 1);
        }
    mc.coefficients_sd = {std::sqrt(var[0]), std::sqrt(var[1]), std::sqrt(var[2]), std::sqrt(var[3]), std::sqrt(var[4])};
    mc.east_sd_kn = std::sqrt(var[5]);
    mc.north_sd_kn = std::sqrt(var[6]);
    mc.drift_sd_kn = std::sqrt(var[7]);
    mc.set_sd_deg = std::sqrt(var[8]);
    mc.speed_sd_kn = std::sqrt(var[9]);
    return mc;
}

}  // namespace binnacle
