// The simulated adjuster: simulated_adjuster.hpp, docs/adjustment.md §6.
#include "binnacle/simulation/simulated_adjuster.hpp"

#include <cmath>

#include <fmt/format.h>

#include "binnacle/core/angle.hpp"
#include "binnacle/core/error.hpp"
#include "binnacle/ship/simulator.hpp"

namespace binnacle {

namespace {

/// Bisection of a continuous f on [lo, hi] with a sign change, to rounding.
template <class F>
double bisect(F&& f, double lo, double hi) {
    double flo = f(lo);
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        const double fm = f(mid);
        if ((fm > 0) == (flo > 0)) {
            lo = mid;
            flo = fm;
        } else {
            hi = mid;
        }
        if (hi - lo <= 1e-15 * std::max(1.0, std::fabs(mid))) break;
    }
    return 0.5 * (lo + hi);
}

}  // namespace

SimulatedAdjuster::SimulatedAdjuster(PoissonShip3D bare_ship, EarthField field, SimulatedAdjusterOptions options)
    : bare_(bare_ship), field_(field), opt_(options), rng_(options.seed) {
    auto bad = [](const char* f, const char* why) { return InputError(why, "", 0, f); };
    if (!(std::isfinite(field.H) && field.H > 0)) throw bad("H", "H must be a positive number of nT");
    if (!std::isfinite(field.Z)) throw bad("Z", "Z must be a finite number of nT");
    for (double v : {opt_.reading_sd_deg, opt_.setting_sd_deg, opt_.vfi_sd})
        if (!(std::isfinite(v) && v >= 0)) throw bad("noise", "noise levels must be finite and ≥ 0");
    if (!(std::isfinite(opt_.sphere_radius_m) && opt_.sphere_radius_m > 0))
        throw bad("sphere_radius", "the spheres' radius must be > 0 m");
    if (!(opt_.sphere_kappa > 0 && opt_.sphere_kappa <= 1)) throw bad("sphere_kappa", "κ must be in (0, 1]");
    if (!(std::isfinite(opt_.sphere_min_distance_m) && opt_.sphere_min_distance_m > opt_.sphere_radius_m))
        throw bad("sphere_min_distance", "the spheres' closest distance must exceed their radius");
}

void SimulatedAdjuster::set_errors(double reading_sd_deg, double setting_sd_deg) {
    for (double v : {reading_sd_deg, setting_sd_deg})
        if (!(std::isfinite(v) && v >= 0)) throw InputError("noise levels must be finite and ≥ 0", "", 0, "noise");
    opt_.reading_sd_deg = reading_sd_deg;
    opt_.setting_sd_deg = setting_sd_deg;
}

PoissonShip3D SimulatedAdjuster::ship() const {
    PoissonShip3D s = bare_;
    s.horizontal.P += dP_;
    s.horizontal.Q += dQ_;
    s.R += dR_;
    const PoissonChange c = sphere_change(spheres_, opt_.sphere_kappa);
    s.horizontal.a += c.a;
    s.horizontal.e += c.e;
    s.k += c.k;
    return s;
}

Coefficients SimulatedAdjuster::coefficients() const { return ship().horizontal.coefficients(field_); }

double SimulatedAdjuster::true_deviation_deg(CardinalPoint p) const {
    return rad_to_deg(on_magnetic_course(ship().horizontal, field_, deg_to_rad(heading_deg(p))).deviation_rad);
}

AdjustReading SimulatedAdjuster::read(CardinalPoint p) {
    std::normal_distribution<double> noise(0.0, 1.0);
    const double seen = true_deviation_deg(p) + opt_.reading_sd_deg * noise(rng_);
    const double reading = wrap_360(heading_deg(p) - seen);
    return parse_adjust_line(fmt::format("{} {:05.1f}", to_string(p), reading), "simulated adjuster");
}

AdjustReading SimulatedAdjuster::read_vfi(CardinalPoint p) {
    std::normal_distribution<double> noise(0.0, 1.0);
    const double mu = vertical_force_ratio(ship(), field_, deg_to_rad(heading_deg(p)));
    return parse_adjust_line(fmt::format("vfi {:.3f}", mu * (1.0 + opt_.vfi_sd * noise(rng_))), "simulated adjuster");
}

void SimulatedAdjuster::carry_out(const AdjustInstruction& ins) {
    std::normal_distribution<double> noise(0.0, 1.0);
    if (ins.corrector == AdjustCorrector::heeling_magnet) {
        // The instrument stays on the heading it was read on (N); its ratio is linear in R.
        const double theta = 0.0;
        const double target = ins.vfi_target_ratio * (1.0 + opt_.vfi_sd * noise(rng_));
        dR_ += heeling_magnet_for_vfi(ship(), field_, theta, target);
        return;
    }
    if (ins.corrector == AdjustCorrector::none) return;
    const CardinalPoint p = ins.reading.point;
    // He brings the card to what he was told, within his setting error: the true δ left is the target's.
    const double want = ins.target_deviation_deg - opt_.setting_sd_deg * noise(rng_);
    auto miss = [&](double) { return wrap_180(true_deviation_deg(p) - want); };
    if (ins.corrector == AdjustCorrector::b_magnets || ins.corrector == AdjustCorrector::c_magnets) {
        double& field = ins.corrector == AdjustCorrector::b_magnets ? dP_ : dQ_;
        const double start = field;
        auto f = [&](double x) {
            field = x;
            return miss(x);
        };
        const double span = 3.0 * field_.H;
        if ((f(start - span) > 0) == (f(start + span) > 0)) {
            field = start;
            throw DomainError(fmt::format("the {} cannot bring the compass to {:05.1f}° on {}", to_string(ins.corrector),
                                          ins.bring_compass_to_deg, to_string(p)));
        }
        field = bisect(f, start - span, start + span);
        return;
    }
    // Spheres: a signed strength u (> 0 athwartship, < 0 fore-and-aft) up to the stops; the distance follows
    // from u = κρ³/d³.
    const double rho = opt_.sphere_radius_m;
    const double u_max = opt_.sphere_kappa * std::pow(rho / opt_.sphere_min_distance_m, 3.0);
    auto set_u = [&](double u) {
        sphere_u_ = u;
        if (u == 0.0) {
            spheres_ = Spheres{};
            return;
        }
        spheres_.placement = u > 0 ? SpherePlacement::athwartship : SpherePlacement::fore_and_aft;
        spheres_.radius_m = rho;
        spheres_.distance_m = rho * std::cbrt(opt_.sphere_kappa / std::fabs(u));
    };
    const double start = sphere_u_;
    auto f = [&](double u) {
        set_u(u);
        return miss(u);
    };
    if ((f(-u_max) > 0) == (f(u_max) > 0)) {
        set_u(start);
        throw DomainError(fmt::format("the spheres at their stops cannot bring the compass to {:05.1f}° on {}",
                                      ins.bring_compass_to_deg, to_string(p)));
    }
    set_u(bisect(f, -u_max, u_max));
}

SimulatedAdjustment simulate_adjustment(const PoissonShip3D& bare_ship, const EarthField& field,
                                        const AdjustOptions& session_options, const std::vector<CardinalPoint>& plan,
                                        const SimulatedAdjusterOptions& adjuster_options, bool with_vfi) {
    SimulatedAdjuster adjuster(bare_ship, field, adjuster_options);
    AirySession session(session_options, plan);
    SimulatedAdjustment out;
    out.true_before = adjuster.coefficients();
    out.true_J_before = heeling_coefficients(adjuster.ship(), field).J;
    for (CardinalPoint p : session.plan()) {
        const AdjustInstruction ins = session.add(adjuster.read(p));
        adjuster.carry_out(ins);
        out.steps.push_back(ins);
    }
    if (with_vfi) {
        const AdjustInstruction ins = session.add(adjuster.read_vfi());
        adjuster.carry_out(ins);
        out.steps.push_back(ins);
    }
    out.report = session.report();
    out.true_after = adjuster.coefficients();
    out.true_J_after = heeling_coefficients(adjuster.ship(), field).J;
    out.corrected = adjuster.ship();
    return out;
}

}  // namespace binnacle
