// Airy's method, guided: docs/adjustment.md. Radians inside, degrees at the edge.
#include "binnacle/ship/adjustment.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "binnacle/core/angle.hpp"
#include "binnacle/core/error.hpp"
#include "binnacle/core/model.hpp"
#include "binnacle/core/table.hpp"

namespace binnacle {

namespace {

constexpr std::array<CardinalPoint, 8> all_points{CardinalPoint::N, CardinalPoint::NE, CardinalPoint::E,
                                                  CardinalPoint::SE, CardinalPoint::S, CardinalPoint::SW,
                                                  CardinalPoint::W, CardinalPoint::NW};

AdjustCorrector corrector_of(CardinalPoint p) noexcept {
    switch (p) {
        case CardinalPoint::N:
        case CardinalPoint::S: return AdjustCorrector::c_magnets;
        case CardinalPoint::E:
        case CardinalPoint::W: return AdjustCorrector::b_magnets;
        default: return AdjustCorrector::spheres;
    }
}

/// The sign with which the pair's coefficient shows on this heading (first order): cos θ for C, sin θ for B,
/// sin 2θ for D.
double pair_sign(CardinalPoint p) noexcept {
    const double t = deg_to_rad(heading_deg(p));
    switch (corrector_of(p)) {
        case AdjustCorrector::c_magnets: return std::cos(t) > 0 ? 1.0 : -1.0;
        case AdjustCorrector::b_magnets: return std::sin(t) > 0 ? 1.0 : -1.0;
        default: return std::sin(2.0 * t) > 0 ? 1.0 : -1.0;
    }
}

int line_sign(SphereLine line) noexcept {
    return line == SphereLine::athwartship ? -1 : line == SphereLine::fore_and_aft ? +1 : 0;
}

SphereLine line_of(int sign) noexcept {
    return sign < 0 ? SphereLine::athwartship : sign > 0 ? SphereLine::fore_and_aft : SphereLine::automatic;
}

/// The ship's state in the session's model: y = λ·(A, B, C, D, E) and λ (adjustment.hpp).
struct State {
    std::array<double, 5> y{};
    double lambda = 1;
    /// The spheres' line: −1 athwartship, +1 fore-and-aft, 0 not known yet (the first sphere move decides:
    /// a move that lowers λD is athwartship, one that raises it fore-and-aft).
    int sphere_line = 0;
    Coefficients coefficients() const noexcept {
        return {y[0] / lambda, y[1] / lambda, y[2] / lambda, y[3] / lambda, y[4] / lambda};
    }
    /// A corrector move of size t (dimensionless, in units of λ·coefficient).
    State moved(AdjustCorrector c, double t) const noexcept {
        State s = *this;
        switch (c) {
            case AdjustCorrector::b_magnets: s.y[1] += t; break;
            case AdjustCorrector::c_magnets: s.y[2] += t; break;
            case AdjustCorrector::spheres: {
                // Soft-iron spheres always add to a + e: on the athwartship line Δa = −κ(ρ/d)³, Δe = +2κ(ρ/d)³
                // per sphere, on the fore-and-aft line the reverse, so Δ(λD) = ∓(3/2)·κ(ρ/d)³ and
                // Δλ = +(1/2)·κ(ρ/d)³ per sphere (docs/correctors.md §3): Δλ = −t/3 athwartship, +t/3
                // fore-and-aft (moving spheres out is a negative κ(ρ/d)³ on the same line).
                const int line = s.sphere_line != 0 ? s.sphere_line : (t <= 0 ? -1 : +1);
                s.y[3] += t;
                s.lambda += line * t / 3.0;
                s.sphere_line = line;
                break;
            }
            default: break;
        }
        return s;
    }
};

/// δ on magnetic course θ (exact, closed form; docs/model.md §5), without throwing: a ship whose field
/// cancels the Earth's has no deviation to speak of and the fit steps away from it.
double deviation_on(const State& s, double theta) noexcept {
    const Coefficients c = s.coefficients();
    const double s1 = std::sin(theta), c1 = std::cos(theta);
    const double s2 = std::sin(2.0 * theta), c2 = std::cos(2.0 * theta);
    const double im = c.A + c.B * s1 + c.C * c1 + c.D * s2 + c.E * c2;
    const double re = 1.0 + c.B * c1 - c.C * s1 + c.D * c2 - c.E * s2;
    return std::atan2(im, re);
}

/// The move t that leaves δ(θ) = target: Newton's method on the smooth closed form, from the first-order
/// guess. The pair's corrector always has a slope ≈ ±1/λ on its own headings.
double solve_move_on_line(const State& s, AdjustCorrector c, double theta, double target) {
    double t = 0;
    for (int it = 0; it < 40; ++it) {
        const double g = wrap_pi(deviation_on(s.moved(c, t), theta) - target);
        if (std::fabs(g) < 1e-15) break;
        const double h = 1e-7;
        const double slope = (deviation_on(s.moved(c, t + h), theta) - deviation_on(s.moved(c, t - h), theta)) / (2 * h);
        if (!(std::fabs(slope) > 1e-6)) break;
        double step = g / slope;
        step = std::clamp(step, -0.5, 0.5);
        t -= step;
        if (std::fabs(step) < 1e-15) break;
    }
    return t;
}

/// As solve_move_on_line; for the first sphere move (line not known) the line is the one the move's sign
/// calls for: athwartship when the spheres must lower λD, fore-and-aft when they must raise it.
double solve_move(const State& s, AdjustCorrector c, double theta, double target) {
    if (c != AdjustCorrector::spheres || s.sphere_line != 0) return solve_move_on_line(s, c, theta, target);
    State athwart = s;
    athwart.sphere_line = -1;
    const double t = solve_move_on_line(athwart, c, theta, target);
    if (t <= 0) return t;
    State fore_aft = s;
    fore_aft.sphere_line = +1;
    const double t2 = solve_move_on_line(fore_aft, c, theta, target);
    return t2 > 0 ? t2 : t;
}

std::string upper(std::string_view s) {
    std::string r(s);
    for (char& ch : r) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    return r;
}

std::vector<std::string_view> tokens(std::string_view s) {
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < s.size()) {
        while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
        std::size_t j = i;
        while (j < s.size() && !std::isspace(static_cast<unsigned char>(s[j]))) ++j;
        if (j > i) out.push_back(s.substr(i, j - i));
        i = j;
    }
    return out;
}

/// A reading: a compass course (no letter) or a deviation (E/W). Returns δ = θ − KK for a course.
double reading_to_deviation(std::string_view tok, double heading, const std::string& source, long line,
                            const std::string& field) {
    const char last = tok.empty() ? '\0' : static_cast<char>(std::toupper(static_cast<unsigned char>(tok.back())));
    try {
        if (last == 'E' || last == 'W') return Correction::parse(tok).degrees();
        const Course kk = Course::parse(tok);
        return (Course::from_degrees(heading) - kk).degrees();
    } catch (const InputError& e) {
        throw InputError(fmt::format("\"{}\" is neither a compass reading (e.g. 356.5) nor a deviation (e.g. "
                                     "3.5E, 2W): {}",
                                     std::string(tok.substr(0, 24)), e.reason()),
                         source, line, field);
    }
}

/// The 99 % point of χ² with `dof` degrees of freedom (Wilson–Hilferty; within 1 % for dof ≥ 2, a little
/// high for dof = 1: 6.7 against 6.63).
double chi2_99(int dof) {
    const double k = dof, z = 2.3263;
    const double a = 2.0 / (9.0 * k);
    return k * std::pow(1.0 - a + z * std::sqrt(a), 3.0);
}

}  // namespace

double heading_deg(CardinalPoint p) noexcept { return 45.0 * static_cast<int>(p); }

std::string to_string(CardinalPoint p) {
    static const char* names[] = {"N", "NE", "E", "SE", "S", "SW", "W", "NW"};
    return names[static_cast<int>(p)];
}

CardinalPoint cardinal_point_from(std::string_view text, const std::string& field) {
    const std::string u = upper(text);
    for (CardinalPoint p : all_points)
        if (u == to_string(p)) return p;
    double deg = std::numeric_limits<double>::quiet_NaN();
    try {
        deg = Course::parse(text).degrees();
    } catch (const InputError&) {
    }
    if (std::isfinite(deg))
        for (CardinalPoint p : all_points)
            if (std::fabs(wrap_180(deg - heading_deg(p))) < 1e-9) return p;
    throw InputError(fmt::format("\"{}\" is not one of N, NE, E, SE, S, SW, W, NW (or 000, 045, … 315): "
                                 "Airy's method uses the cardinal and intercardinal magnetic headings",
                                 std::string(text.substr(0, 24))),
                     "", 0, field);
}

std::string to_string(AdjustCorrector c) {
    switch (c) {
        case AdjustCorrector::c_magnets: return "C magnets";
        case AdjustCorrector::b_magnets: return "B magnets";
        case AdjustCorrector::spheres: return "spheres";
        case AdjustCorrector::heeling_magnet: return "heeling magnet";
        case AdjustCorrector::none: return "none";
    }
    return "none";
}

std::string to_string(Removal r) {
    switch (r) {
        case Removal::all: return "all";
        case Removal::half: return "half";
        case Removal::estimate: return "estimate";
        case Removal::check: return "check";
    }
    return "check";
}

std::string to_string(SphereLine line) {
    switch (line) {
        case SphereLine::automatic: return "automatic";
        case SphereLine::athwartship: return "athwartship";
        case SphereLine::fore_and_aft: return "fore-and-aft";
    }
    return "automatic";
}

AdjustReading parse_adjust_line(std::string_view text, const std::string& source, long line) {
    const auto t = tokens(text);
    AdjustReading r;
    std::string joined;
    for (std::size_t i = 0; i < t.size(); ++i) {
        if (i) joined += ' ';
        joined.append(t[i]);
    }
    r.text = joined;
    if (t.empty()) throw InputError("an empty line is not a reading (e.g. \"N 356.5\")", source, line, "heading");
    if (upper(t[0]) == "VFI") {
        r.kind = AdjustReading::Kind::vfi;
        if (t.size() != 2)
            throw InputError("expected \"vfi RATIO\", the vertical force instrument's reading aboard over ashore "
                             "(e.g. vfi 1.18)",
                             source, line, "vfi");
        double v = std::numeric_limits<double>::quiet_NaN();
        try {
            std::size_t used = 0;
            const std::string s(t[1]);
            v = std::stod(s, &used);
            if (used != s.size()) v = std::numeric_limits<double>::quiet_NaN();
        } catch (const std::exception&) {
        }
        if (!std::isfinite(v) || v <= 0.05 || v > 20)
            throw InputError(fmt::format("\"{}\" is not a vertical-force ratio (a number between 0.05 and 20, e.g. "
                                         "1.18)",
                                         std::string(t[1].substr(0, 24))),
                             source, line, "vfi");
        r.vfi_ratio = v;
        return r;
    }
    try {
        r.point = cardinal_point_from(t[0], "heading");
    } catch (const InputError& e) {
        throw InputError(e.reason(), source, line, "heading");
    }
    if (t.size() < 2)
        throw InputError(fmt::format("the compass reading (e.g. {} 356.5) or the deviation seen (e.g. {} 3.5E) is "
                                     "missing",
                                     to_string(r.point), to_string(r.point)),
                         source, line, "reading");
    const double theta = heading_deg(r.point);
    r.deviation_deg = reading_to_deviation(t[1], theta, source, line, "reading");
    for (std::size_t i = 2; i < t.size(); ++i) {
        const std::string w = upper(t[i]);
        if (w == "CHECK") {
            r.check_only = true;
        } else if (w == "AFTER") {
            if (i + 1 >= t.size())
                throw InputError("\"after\" needs the reading after the move (e.g. after 000.5)", source, line, "after");
            r.after_deviation_deg = reading_to_deviation(t[i + 1], theta, source, line, "after");
            ++i;
        } else {
            throw InputError(fmt::format("unexpected \"{}\" (expected \"after READING\" or \"check\")",
                                         std::string(t[i].substr(0, 24))),
                             source, line, "reading");
        }
    }
    if (r.check_only && r.after_deviation_deg)
        throw InputError("a check moves nothing: give either \"check\" or \"after READING\"", source, line, "after");
    if (std::fabs(r.deviation_deg) > 60)
        throw InputError(fmt::format("a deviation of {:.1f}° on {} is beyond what Airy's method can work with "
                                     "(|δ| ≤ 60°): check the heading and the reading",
                                     r.deviation_deg, to_string(r.point)),
                         source, line, "reading");
    return r;
}

AirySession::AirySession(AdjustOptions options, std::vector<CardinalPoint> plan)
    : options_(options), plan_(std::move(plan)) {
    if (plan_.empty())
        plan_ = {CardinalPoint::N, CardinalPoint::E, CardinalPoint::S, CardinalPoint::W, CardinalPoint::NE,
                 CardinalPoint::SE};
    if (!(std::isfinite(options_.sigma_deg) && options_.sigma_deg > 0 && options_.sigma_deg <= 10))
        throw InputError("the reading's standard error must be in (0, 10] degrees", "", 0, "sigma");
    if (options_.lambda && !(std::isfinite(*options_.lambda) && *options_.lambda >= 0.3 && *options_.lambda <= 1.5))
        throw InputError("λ must lie between 0.3 and 1.5", "", 0, "lambda");
    for (double v : as_array(options_.prior))
        if (!(std::isfinite(v) && std::fabs(v) <= 60)) throw InputError("prior coefficients must be finite and ≤ 60°", "", 0, "prior");
    for (double v : as_array(options_.prior_sd))
        if (!(std::isfinite(v) && v > 0 && v <= 90)) throw InputError("prior standard errors must be in (0, 90]°", "", 0, "prior_sd");
    if (!(std::isfinite(options_.limit_deg) && options_.limit_deg > 0))
        throw InputError("the limit must be a positive number of degrees", "", 0, "limit");
    if (!(std::isfinite(options_.tolerance_deg) && options_.tolerance_deg > 0))
        throw InputError("the tolerance must be a positive number of degrees", "", 0, "tolerance");
    if (options_.z_sign != 1 && options_.z_sign != -1) throw InputError("z_sign must be +1 or -1", "", 0, "z_sign");
}

AdjustEstimate AirySession::fit() const {
    const double sigma = deg_to_rad(options_.sigma_deg);
    const double lambda0 = options_.lambda.value_or(1.0);
    const auto prior = as_array(options_.prior), prior_sd = as_array(options_.prior_sd);

    // Unknowns: the five coefficients at the start, then each move's δ left on its heading (τ).
    std::vector<int> move_index;  // moves_ index of each τ
    for (std::size_t j = 0; j < moves_.size(); ++j)
        if (moves_[j].corrector != AdjustCorrector::none) move_index.push_back(static_cast<int>(j));
    const int n = 5 + static_cast<int>(move_index.size());
    const int n_obs = static_cast<int>(moves_.size());
    const int m = n_obs + 5 + static_cast<int>(move_index.size());

    auto replay = [&](const Eigen::VectorXd& p, Eigen::VectorXd* predicted) {
        State s;
        s.lambda = lambda0;
        s.sphere_line = line_sign(options_.spheres);
        for (int i = 0; i < 5; ++i) s.y[static_cast<std::size_t>(i)] = lambda0 * p(i);
        int k = 5;
        for (std::size_t j = 0; j < moves_.size(); ++j) {
            const Move& mv = moves_[j];
            const double theta = deg_to_rad(heading_deg(mv.point));
            if (predicted) (*predicted)(static_cast<Eigen::Index>(j)) = deviation_on(s, theta);
            if (mv.corrector != AdjustCorrector::none) {
                const double tau = p(k++);
                s = s.moved(mv.corrector, solve_move(s, mv.corrector, theta, tau));
            }
        }
        return s;
    };
    auto residuals = [&](const Eigen::VectorXd& p) {
        Eigen::VectorXd pred(n_obs), r(m);
        replay(p, &pred);
        int row = 0;
        for (int j = 0; j < n_obs; ++j)
            r(row++) = wrap_pi(moves_[static_cast<std::size_t>(j)].observed_rad - pred(j)) / sigma;
        for (int i = 0; i < 5; ++i)
            r(row++) = (p(i) - deg_to_rad(prior[static_cast<std::size_t>(i)])) / deg_to_rad(prior_sd[static_cast<std::size_t>(i)]);
        for (std::size_t q = 0; q < move_index.size(); ++q)
            r(row++) = (p(5 + static_cast<Eigen::Index>(q)) - moves_[static_cast<std::size_t>(move_index[q])].target_rad) / sigma;
        return r;
    };
    auto jacobian = [&](const Eigen::VectorXd& p, auto&& f, int rows) {
        Eigen::MatrixXd J(rows, n);
        for (int i = 0; i < n; ++i) {
            const double h = 1e-7;
            Eigen::VectorXd a = p, b = p;
            a(i) += h;
            b(i) -= h;
            J.col(i) = (f(a) - f(b)) / (2 * h);
        }
        return J;
    };

    Eigen::VectorXd p(n);
    for (int i = 0; i < 5; ++i) p(i) = deg_to_rad(prior[static_cast<std::size_t>(i)]);
    for (std::size_t q = 0; q < move_index.size(); ++q)
        p(5 + static_cast<Eigen::Index>(q)) = moves_[static_cast<std::size_t>(move_index[q])].target_rad;
    // Gauss–Newton: the problem is nearly linear (the exact model is smooth and the moves are small), so a
    // few iterations reach the MAP estimate to rounding.
    Eigen::MatrixXd J;
    for (int it = 0; it < 30; ++it) {
        const Eigen::VectorXd r = residuals(p);
        J = jacobian(p, residuals, m);
        const Eigen::VectorXd step = J.colPivHouseholderQr().solve(-r);
        p += step;
        if (step.lpNorm<Eigen::Infinity>() < 1e-13) break;
    }
    J = jacobian(p, residuals, m);
    const Eigen::MatrixXd cov = (J.transpose() * J).inverse();

    AdjustEstimate est;
    const Eigen::VectorXd r = residuals(p);
    est.readings = n_obs;
    est.chi2 = r.head(n_obs).squaredNorm() + r.tail(static_cast<Eigen::Index>(move_index.size())).squaredNorm();
    auto final_coefficients = [&](const Eigen::VectorXd& q) {
        const State s = replay(q, nullptr);
        const Coefficients c = s.coefficients();
        Eigen::VectorXd v(6);
        v << c.A, c.B, c.C, c.D, c.E, s.lambda;
        return v;
    };
    const Eigen::VectorXd cf = final_coefficients(p);
    est.spheres = line_of(replay(p, nullptr).sphere_line);
    const Eigen::MatrixXd G = jacobian(p, final_coefficients, 6);
    const Eigen::MatrixXd cov_c = G * cov * G.transpose();
    const Coefficients c{cf(0), cf(1), cf(2), cf(3), cf(4)};
    est.coefficients = to_degrees(c);
    est.lambda = cf(5);
    std::array<double, 5> se{};
    for (int i = 0; i < 5; ++i) se[static_cast<std::size_t>(i)] = rad_to_deg(std::sqrt(std::max(0.0, cov_c(i, i))));
    est.std_error = {se[0], se[1], se[2], se[3], se[4]};
    // "Determined" looks at the coefficients at the start: what the readings, not the prior, have fixed.
    int determined = 0;
    for (int i = 0; i < 5; ++i) {
        const double sd0 = rad_to_deg(std::sqrt(std::max(0.0, cov(i, i))));
        est.determined[static_cast<std::size_t>(i)] = sd0 < 0.5 * prior_sd[static_cast<std::size_t>(i)];
        determined += est.determined[static_cast<std::size_t>(i)] ? 1 : 0;
    }
    est.dof = std::max(0, n_obs - determined);

    State now;
    now.lambda = est.lambda;
    now.sphere_line = line_sign(est.spheres);
    for (int i = 0; i < 5; ++i) now.y[static_cast<std::size_t>(i)] = cf(i) * est.lambda;
    const Eigen::Matrix<double, 5, 5> cc = cov_c.topLeftCorner(5, 5);
    auto se_of = [&](auto&& f) {
        // First-order propagation of the coefficients' covariance into a scalar f(c).
        Eigen::Matrix<double, 5, 1> g;
        for (int i = 0; i < 5; ++i) {
            const double h = 1e-7;
            Eigen::Matrix<double, 5, 1> a = cf.head(5), b = cf.head(5);
            a(i) += h;
            b(i) -= h;
            g(i) = (f(Coefficients{a(0), a(1), a(2), a(3), a(4)}) - f(Coefficients{b(0), b(1), b(2), b(3), b(4)})) / (2 * h);
        }
        return rad_to_deg(std::sqrt(std::max(0.0, (g.transpose() * cc * g)(0, 0))));
    };
    for (std::size_t k = 0; k < 8; ++k) {
        const double theta = deg_to_rad(heading_deg(all_points[k]));
        auto f = [theta](const Coefficients& q) {
            State s;
            s.y = {q.A, q.B, q.C, q.D, q.E};
            return deviation_on(s, theta);
        };
        est.on_point_deg[k] = rad_to_deg(f(c));
        est.on_point_se_deg[k] = se_of(f);
    }
    try {
        const LargestDeviation big = largest_deviation(c, options_.limit_deg);
        est.largest_deg = big.deviation_deg;
        est.largest_at_compass_course_deg = big.compass_course_deg;
        const double kk = deg_to_rad(big.compass_course_deg);
        est.largest_se_deg = se_of([kk](const Coefficients& q) { return deviation_on_compass_course(q, kk); });
    } catch (const DomainError&) {
        // A ship whose compass cannot show every course (the prior's worst case before any reading): the
        // eight headings above still say what the adjuster will see.
        est.largest_deg = std::numeric_limits<double>::quiet_NaN();
    }
    return est;
}

AdjustEstimate AirySession::estimate() const { return fit(); }

std::optional<CardinalPoint> AirySession::next_heading() const {
    for (CardinalPoint p : plan_) {
        const bool done = std::any_of(moves_.begin(), moves_.end(), [p](const Move& m) { return m.point == p; });
        if (!done) return p;
    }
    return std::nullopt;
}

AdjustInstruction AirySession::add(const AdjustReading& reading) {
    AdjustInstruction ins;
    ins.step = static_cast<int>(steps_.size()) + 1;
    ins.reading = reading;

    if (reading.kind == AdjustReading::Kind::vfi) {
        if (!options_.lambda)
            throw InputError("the heeling magnet's target is λ(1 − D): give λ (--lambda, from the last adjustment "
                             "or from H_k on eight headings) to use the vertical force instrument",
                             "", 0, "vfi");
        ins.corrector = AdjustCorrector::heeling_magnet;
        ins.removal = Removal::all;
        const AdjustEstimate now = fit();
        const double D = deg_to_rad(now.coefficients.D);
        ins.vfi_target_ratio = now.lambda * (1.0 - D);
        const double excess = reading.vfi_ratio - ins.vfi_target_ratio;  // too much field along Z (×Z)
        // Z' too strong along Z (ratio above the target) wants a field against Z: north of the magnetic
        // equator (Z down) an upward field, the red ends up.
        const bool want_up = (excess > 0) == (options_.z_sign > 0);
        ins.direction = std::fabs(excess) < 5e-4
                            ? "leave the heeling magnet where it is"
                            : want_up ? "heeling magnet red end up: raise it (nearer the compass) or add magnets; red "
                                        "end down: lower it or take magnets out"
                                      : "heeling magnet red end down: raise it or add magnets; red end up: lower it "
                                        "or take magnets out";
        const bool spheres_set = std::any_of(steps_.begin(), steps_.end(), [](const AdjustInstruction& s) {
            return s.corrector == AdjustCorrector::spheres && s.removal != Removal::check;
        });
        if (!spheres_set)
            ins.warnings.push_back("the spheres are not set yet: they change the vertical force and the target "
                                   "(D, λ); read the instrument again after the spheres");
        if (!now.determined[3]) ins.warnings.push_back("D is not yet observed: the target uses the prior's D");
        ins.after = now;
        ins.next = next_heading();
        steps_.push_back(ins);
        return ins;
    }

    const double theta_deg = heading_deg(reading.point);
    ins.heading_deg = theta_deg;
    ins.compass_reading_deg = wrap_360(theta_deg - reading.deviation_deg);
    const AdjustCorrector pair = corrector_of(reading.point);

    // The pair's history: the first correction is "all"; the next one on a heading where the coefficient
    // shows with the other sign is "half"; anything later works from the estimate.
    int corrections = 0;
    double first_sign = 0;
    for (const Move& m : moves_)
        if (m.corrector == pair) {
            if (corrections == 0) first_sign = pair_sign(m.point);
            ++corrections;
        }
    if (reading.check_only) ins.removal = Removal::check;
    else if (corrections == 0) ins.removal = Removal::all;
    else if (corrections == 1 && pair_sign(reading.point) != first_sign) ins.removal = Removal::half;
    else ins.removal = Removal::estimate;
    ins.corrector = ins.removal == Removal::check ? AdjustCorrector::none : pair;

    const double obs = deg_to_rad(reading.deviation_deg);
    double target = obs;
    if (ins.removal == Removal::all) target = 0;
    else if (ins.removal == Removal::half) target = obs / 2;
    else if (ins.removal == Removal::estimate) {
        // Take this reading in first, then remove what the estimate puts on the pair's coefficient.
        AirySession probe = *this;
        probe.moves_.push_back({reading.point, obs, AdjustCorrector::none, 0, false});
        const AdjustEstimate e = probe.fit();
        State s;
        s.lambda = e.lambda;
        s.sphere_line = line_sign(e.spheres);
        const auto cd = as_array(e.coefficients);
        for (std::size_t i = 0; i < 5; ++i) s.y[i] = deg_to_rad(cd[i]) * e.lambda;
        const std::size_t k = pair == AdjustCorrector::b_magnets ? 1 : pair == AdjustCorrector::c_magnets ? 2 : 3;
        // The move that brings the coefficient to zero, in the session's model.
        double t = -s.y[k];
        if (pair == AdjustCorrector::spheres) t = -s.y[3];  // λD → 0 (λ moves too, D = 0 all the same)
        const double theta = deg_to_rad(theta_deg);
        target = obs - (deviation_on(s, theta) - deviation_on(s.moved(pair, t), theta));
    }
    ins.target_deviation_deg = rad_to_deg(target);
    ins.remove_deg = reading.deviation_deg - ins.target_deviation_deg;
    ins.bring_compass_to_deg = wrap_360(theta_deg - ins.target_deviation_deg);

    const AdjustEstimate before = fit();
    Move mv{reading.point, obs, ins.corrector,
            reading.after_deviation_deg ? deg_to_rad(*reading.after_deviation_deg) : target,
            reading.after_deviation_deg.has_value()};
    moves_.push_back(mv);
    ins.after = fit();

    if (ins.corrector != AdjustCorrector::none) {
        const std::size_t k = pair == AdjustCorrector::b_magnets ? 1 : pair == AdjustCorrector::c_magnets ? 2 : 3;
        // The coefficient's change: the estimate after minus the estimate before with this reading as a check.
        AirySession probe = *this;
        probe.moves_.back().corrector = AdjustCorrector::none;
        const AdjustEstimate seen = probe.fit();
        ins.coefficient_change_deg = as_array(ins.after.coefficients)[k] - as_array(seen.coefficients)[k];
        const double d = ins.coefficient_change_deg;
        if (std::fabs(ins.remove_deg) < 0.05) {
            ins.direction = fmt::format("nothing to move: the {} are right", to_string(pair));
        } else if (pair == AdjustCorrector::c_magnets) {
            ins.direction = d < 0 ? "athwartship magnets red ends to starboard: add magnets or raise the tray; if "
                                    "their red ends are to port: take magnets out or lower the tray"
                                  : "athwartship magnets red ends to port: add magnets or raise the tray; if their "
                                    "red ends are to starboard: take magnets out or lower the tray";
        } else if (pair == AdjustCorrector::b_magnets) {
            ins.direction = d < 0 ? "fore-and-aft magnets red ends forward: add magnets or raise the tray; if their "
                                    "red ends are aft: take magnets out or lower the tray"
                                  : "fore-and-aft magnets red ends aft: add magnets or raise the tray; if their red "
                                    "ends are forward: take magnets out or lower the tray";
        } else if (ins.after.spheres == SphereLine::fore_and_aft) {
            ins.direction = d > 0 ? "spheres on the fore-and-aft line: move them in (or fit larger ones)"
                                  : "spheres on the fore-and-aft line: move them out (or fit smaller ones)";
        } else {
            ins.direction = d < 0 ? "spheres on the athwartship line: move them in (or fit larger ones)"
                                  : "spheres on the athwartship line: move them out (or fit smaller ones, or none)";
        }
        if (reading.after_deviation_deg && std::fabs(*reading.after_deviation_deg - ins.target_deviation_deg) >
                                               3 * options_.sigma_deg)
            ins.warnings.push_back(fmt::format("the reading after the move ({}) is {:.1f}° from the target ({}): "
                                               "the session uses what was read",
                                               format_correction(Correction::from_degrees(*reading.after_deviation_deg)),
                                               std::fabs(*reading.after_deviation_deg - ins.target_deviation_deg),
                                               format_correction(Correction::from_degrees(ins.target_deviation_deg))));
    }
    // A reading far from what the session expected on this heading: a slipped corrector, a wrong heading.
    {
        const std::size_t k = static_cast<std::size_t>(reading.point);
        const double expected = before.on_point_deg[k], se = before.on_point_se_deg[k];
        const double z = std::fabs(reading.deviation_deg - expected) / std::hypot(se, options_.sigma_deg);
        if (z > 4 && se < 0.5 * as_array(options_.prior_sd)[1])
            ins.warnings.push_back(fmt::format("the session expected {} ± {:.1f}° on {} and saw {}: was the ship "
                                               "steady on the heading, and has a corrector moved?",
                                               format_correction(Correction::from_degrees(expected)), se,
                                               to_string(reading.point),
                                               format_correction(Correction::from_degrees(reading.deviation_deg))));
    }
    ins.next = next_heading();
    steps_.push_back(ins);
    return ins;
}

AdjustReport AirySession::report() const {
    AdjustReport rep;
    rep.estimate = fit();
    const AdjustEstimate& e = rep.estimate;
    auto count = [&](AdjustCorrector c, int sign) {
        int n = 0;
        for (const Move& m : moves_)
            if (m.corrector == c && (sign == 0 || pair_sign(m.point) == sign)) ++n;
        return n;
    };
    rep.c_done = count(AdjustCorrector::c_magnets, 1) > 0 && count(AdjustCorrector::c_magnets, -1) > 0;
    rep.b_done = count(AdjustCorrector::b_magnets, 1) > 0 && count(AdjustCorrector::b_magnets, -1) > 0;
    rep.d_done = count(AdjustCorrector::spheres, 0) > 0;
    rep.heeling_done = std::any_of(steps_.begin(), steps_.end(),
                                   [](const AdjustInstruction& s) { return s.corrector == AdjustCorrector::heeling_magnet; });
    std::vector<std::string> needed;
    if (!rep.c_done) needed.push_back("the C magnets were not set on both N and S");
    if (!rep.b_done) needed.push_back("the B magnets were not set on both E and W");
    if (!rep.d_done) needed.push_back("the spheres were not set on an intercardinal heading");
    static const char* names = "ABCDE";
    std::string undetermined;
    for (std::size_t i = 0; i < 5; ++i)
        if (!e.determined[i]) {
            if (!undetermined.empty()) undetermined += ", ";
            undetermined += names[i];
        }
    if (!undetermined.empty())
        needed.push_back(fmt::format("the readings do not determine {} (at least five different headings are "
                                     "needed)",
                                     undetermined));
    if (std::isfinite(e.largest_deg) && std::fabs(e.largest_deg) + 2 * e.largest_se_deg > options_.limit_deg)
        needed.push_back(fmt::format("the largest residual, {} ± {:.1f}° near compass course {:03.0f}°, may exceed "
                                     "the limit of {:.0f}°",
                                     format_correction(Correction::from_degrees(e.largest_deg)), e.largest_se_deg,
                                     e.largest_at_compass_course_deg, options_.limit_deg));
    if (e.dof > 0 && e.chi2 > chi2_99(e.dof))
        needed.push_back(fmt::format("the readings disagree with each other (χ² = {:.1f} on {} degrees of freedom, "
                                     "above its 99 % point {:.1f}): a corrector may have slipped, or the ship was "
                                     "not steady",
                                     e.chi2, e.dof, chi2_99(e.dof)));
    rep.check_swing_needed = !needed.empty();
    if (rep.check_swing_needed) rep.reasons = needed;
    else
        rep.reasons.push_back(fmt::format("the readings determine A–E and the largest residual, {} ± {:.1f}°, is "
                                          "within {:.0f}°; swing on eight headings for the deviation card",
                                          format_correction(Correction::from_degrees(e.largest_deg)),
                                          e.largest_se_deg, options_.limit_deg));
    if (e.determined[0] && std::fabs(e.coefficients.A) > 0.5)
        rep.advice.push_back(fmt::format("A = {}: no corrector removes it; check that the lubber line is in the "
                                         "fore-and-aft line (turn the bowl by {:.1f}° the other way) or leave it in "
                                         "the table",
                                         format_correction(Correction::from_degrees(e.coefficients.A)),
                                         std::fabs(e.coefficients.A)));
    if (e.determined[4] && std::fabs(e.coefficients.E) > 0.5)
        rep.advice.push_back(fmt::format("E = {}: the spheres on the axes do not remove it (slewed spheres do); "
                                         "leave it in the table",
                                         format_correction(Correction::from_degrees(e.coefficients.E))));
    if (std::isfinite(e.largest_deg) && std::fabs(e.largest_deg) > options_.tolerance_deg && rep.b_done && rep.c_done)
        rep.advice.push_back(fmt::format("a residual of {} is above {:.1f}°: a second round (any heading again) "
                                         "removes what the estimate puts on B, C and D",
                                         format_correction(Correction::from_degrees(e.largest_deg)),
                                         options_.tolerance_deg));
    if (!rep.heeling_done)
        rep.advice.push_back("the heeling magnet was not set in this session: set it with the vertical force "
                             "instrument (a vfi line) or on N/S while rolling");
    // The end of the adjustment (issue 6, item 6): what the single-course method will keep.
    rep.advice.push_back("to end the adjustment, swing on eight headings with the deflector's H_k/H on each and keep "
                         "it in the record (binnacle swing record SWING.csv --vessel … --compass …): its λ, A, D, E "
                         "and M, N, U, V are what a single-course actualization restores B and C from");
    return rep;
}

}  // namespace binnacle
