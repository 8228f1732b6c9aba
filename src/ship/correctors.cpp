// The compass correctors as changes of Poisson's parameters (docs/correctors.md): dipole magnets in
// trays, induced soft-iron spheres with their mutual induction, the Flinders bar as a pair of induced
// poles, the heeling magnet through heel.hpp's with_heeling_magnet.
#include "binnacle/ship/correctors.hpp"

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "binnacle/core/error.hpp"
#include "ship_checks.hpp"

namespace binnacle {

namespace {

// μ0/4π in nT·m³/(A·m²): 1e−7 T·m/A = 100 nT·m/A.
constexpr double mu0_over_4pi_nT = 100.0;
using detail::bad;
using detail::check_finite;
using detail::max_magnets;
using detail::metres_per_inch;

void check_tray(const MagnetTray& t, double moment, const std::string& name, const std::string& moment_field) {
    if (t.count < 0 || t.count > max_magnets)
        throw bad(name + ".count", fmt::format("the number of magnets in a tray must be 0…{}, not {}", max_magnets,
                                               t.count));
    check_finite(t.depth_m, name + ".depth_m", "the tray's depth below the card");
    if (t.count == 0) return;
    if (!(t.depth_m > 0.0))
        throw bad(name + ".depth_m", fmt::format("a tray with magnets must be below the card (depth > 0 m), not {} m",
                                                 t.depth_m));
    check_finite(moment, moment_field, "the magnet moment");
    if (!(moment > 0.0))
        throw bad(moment_field, "magnets are fitted, so the moment of one magnet must be a positive number of A·m²");
}

void check_spheres(const Spheres& s, double kappa) {
    check_finite(s.radius_m, "spheres.radius_m", "the sphere radius");
    check_finite(s.distance_m, "spheres.distance_m", "the sphere distance");
    for (const auto& m : s.permanent_moment_Am2)
        for (double x : m) check_finite(x, "spheres.permanent_moment_Am2", "a sphere's permanent moment");
    if (s.radius_m < 0.0)
        throw bad("spheres.radius_m", fmt::format("the sphere radius must be ≥ 0 m, not {} m", s.radius_m));
    const bool permanent = s.permanent_moment_Am2 != std::array<std::array<double, 3>, 2>{};
    if (s.radius_m == 0.0 && !permanent) return;
    if (s.radius_m == 0.0)
        throw bad("spheres.radius_m", "a sphere with a permanent moment must have a radius > 0 m");
    if (!(s.distance_m > s.radius_m))
        throw bad("spheres.distance_m",
                  fmt::format("the sphere's centre ({} m) must be farther from the card's centre than its radius "
                              "({} m): the sphere would enclose the compass",
                              s.distance_m, s.radius_m));
    check_finite(kappa, "geometry.sphere_kappa", "the sphere iron's κ");
    if (!(kappa > 0.0 && kappa <= 1.0))
        throw bad("geometry.sphere_kappa", fmt::format("κ = (μr − 1)/(μr + 2) must be in (0, 1], not {}", kappa));
}

void check_bar(const FlindersBar& b, const CorrectorGeometry& g) {
    check_finite(b.length_m, "bar.length_m", "the bar length");
    check_finite(g.bar_distance_m, "geometry.bar_distance_m", "the bar's distance");
    check_finite(g.bar_constant_m2, "geometry.bar_constant_m2", "the bar constant K");
    if (b.length_m < 0.0) throw bad("bar.length_m", fmt::format("the bar length must be ≥ 0 m, not {} m", b.length_m));
    if (g.bar_constant_m2 < 0.0)
        throw bad("geometry.bar_constant_m2", fmt::format("the bar constant K must be ≥ 0 m², not {}", g.bar_constant_m2));
    if (b.side == BarSide::none) {
        if (b.length_m != 0.0) throw bad("bar.side", "a bar of non-zero length must be forward or aft");
        return;
    }
    if (!(g.bar_distance_m > 0.0))
        throw bad("geometry.bar_distance_m",
                  fmt::format("a fitted bar must stand at a distance > 0 m from the card's centre, not {} m",
                              g.bar_distance_m));
    if (b.length_m > 0.0 && !(g.bar_constant_m2 > 0.0))
        throw bad("geometry.bar_constant_m2", "a bar is fitted, so its constant K must be > 0 m² (bar_constant_from)");
}

int side_sign(BarSide s) { return s == BarSide::forward ? 1 : (s == BarSide::aft ? -1 : 0); }

void add(PoissonChange& x, const PoissonChange& y) {
    x.a += y.a; x.b += y.b; x.c += y.c; x.d += y.d; x.e += y.e; x.f += y.f;
    x.g += y.g; x.h += y.h; x.k += y.k;
    x.P += y.P; x.Q += y.Q; x.R += y.R;
}

PoissonChange difference(const PoissonChange& x, const PoissonChange& y) {
    return {x.a - y.a, x.b - y.b, x.c - y.c, x.d - y.d, x.e - y.e, x.f - y.f,
            x.g - y.g, x.h - y.h, x.k - y.k, x.P - y.P, x.Q - y.Q, x.R - y.R};
}

PoissonShip3D add_to_ship(const PoissonShip3D& ship, const PoissonChange& c) {
    PoissonShip3D s = ship;
    PoissonShip& p = s.horizontal;
    p.a += c.a; p.b += c.b; p.c += c.c; p.d += c.d; p.e += c.e; p.f += c.f;
    p.P += c.P; p.Q += c.Q;
    s.g += c.g; s.h += c.h; s.k += c.k;
    return with_heeling_magnet(s, c.R);
}

}  // namespace

std::array<double, 3> dipole_field_nT(const std::array<double, 3>& m, const std::array<double, 3>& src,
                                      const std::array<double, 3>& pt) {
    const std::array<double, 3> r{pt[0] - src[0], pt[1] - src[1], pt[2] - src[2]};
    const double r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
    if (!(r2 > 0.0) || !std::isfinite(r2)) throw InputError("a dipole's field is asked at the dipole itself");
    const double rn = std::sqrt(r2);
    const double mr = (m[0] * r[0] + m[1] * r[1] + m[2] * r[2]) / rn;
    const double k = mu0_over_4pi_nT / (r2 * rn);
    return {k * (3.0 * mr * r[0] / rn - m[0]), k * (3.0 * mr * r[1] / rn - m[1]), k * (3.0 * mr * r[2] / rn - m[2])};
}

double horizontal_tray_field(int count, double moment, double depth) {
    if (count == 0) return 0.0;
    return -mu0_over_4pi_nT * count * moment / (depth * depth * depth);
}

double field_change_for(double coefficient_change, double lambda, const EarthField& field) {
    check_finite(coefficient_change, "coefficient_change", "the coefficient change");
    check_finite(lambda, "lambda", "λ");
    if (!(lambda > 0.0)) throw bad("lambda", "λ must be > 0");
    if (!std::isfinite(field.H) || !(field.H > 0.0)) throw bad("H", "H must be a positive number of nT");
    return lambda * field.H * coefficient_change;
}

TraySetting tray_depth_for(double dF, int count, double moment) {
    check_finite(dF, "field_change_nT", "the field change");
    check_finite(moment, "magnet_moment_Am2", "the magnet moment");
    if (dF == 0.0) throw bad("field_change_nT", "no field change is wanted: no tray depth gives zero");
    if (count < 1 || count > max_magnets)
        throw bad("count", fmt::format("the number of magnets must be 1…{}, not {}", max_magnets, count));
    if (!(moment > 0.0)) throw bad("magnet_moment_Am2", "the magnet moment must be > 0 A·m²");
    TraySetting t;
    t.depth_m = std::cbrt(mu0_over_4pi_nT * count * moment / std::fabs(dF));
    t.red_end_sign = dF < 0.0 ? +1 : -1;
    return t;
}

double magnet_count_for(double dF, double depth, double moment) {
    check_finite(dF, "field_change_nT", "the field change");
    check_finite(depth, "depth_m", "the tray depth");
    check_finite(moment, "magnet_moment_Am2", "the magnet moment");
    if (!(depth > 0.0)) throw bad("depth_m", "the tray depth must be > 0 m");
    if (!(moment > 0.0)) throw bad("magnet_moment_Am2", "the magnet moment must be > 0 A·m²");
    return std::fabs(dF) * depth * depth * depth / (mu0_over_4pi_nT * moment);
}

PoissonChange sphere_change(const Spheres& s, double kappa) {
    check_spheres(s, kappa);
    PoissonChange out;
    if (s.radius_m == 0.0) return out;
    const double d = s.distance_m, rho = s.radius_m;
    const double u = kappa * (rho / d) * (rho / d) * (rho / d);
    const double w = u / 8.0;  // each sphere in the other's field, at 2d: κρ³/(2d)³
    // Induced: along the pair's line 4u/(1 − 2w), across it −2u/(1 + w) (docs/correctors.md §3).
    const double along = 4.0 * u / (1.0 - 2.0 * w), across = -2.0 * u / (1.0 + w);
    const bool athwart = s.placement == SpherePlacement::athwartship;
    out.a = athwart ? across : along;
    out.e = athwart ? along : across;
    out.k = across;
    // Permanent: the field at the card is 100/d³·G·(I − W)⁻¹·(p₁ + p₂), G = 3n̂n̂ − I, W = w·(2n̂n̂ − (I − n̂n̂)).
    const auto& p = s.permanent_moment_Am2;
    const std::array<double, 3> sum{p[0][0] + p[1][0], p[0][1] + p[1][1], p[0][2] + p[1][2]};
    const double scale = mu0_over_4pi_nT / (d * d * d);
    const int axis = athwart ? 1 : 0;
    std::array<double, 3> f{};
    for (int i = 0; i < 3; ++i) {
        const bool on_axis = i == axis;
        f[static_cast<std::size_t>(i)] =
            scale * (on_axis ? 2.0 / (1.0 - 2.0 * w) : -1.0 / (1.0 + w)) * sum[static_cast<std::size_t>(i)];
    }
    out.P = f[0];
    out.Q = f[1];
    out.R = f[2];
    return out;
}

double bar_shape(double L, double d) {
    const double s = d * d + L * L;
    return 1.0 / (d * d) - d / (s * std::sqrt(s));
}

PoissonChange bar_change(const FlindersBar& b, const CorrectorGeometry& g) {
    check_bar(b, g);
    PoissonChange out;
    if (b.side == BarSide::none || b.length_m == 0.0) return out;
    const double d = g.bar_distance_m, L = b.length_m, K = g.bar_constant_m2;
    const double s = d * d + L * L;
    out.c = side_sign(b.side) * K * bar_shape(L, d);
    out.k = -K * L / (s * std::sqrt(s));
    return out;
}

BarSetting bar_length_for(double c_change, const FlindersBar& now, const CorrectorGeometry& g) {
    check_finite(c_change, "c_change", "the wanted change of c");
    check_bar(now, g);
    if (!(g.bar_distance_m > 0.0))
        throw bad("geometry.bar_distance_m", "the bar's distance from the card must be > 0 m");
    if (!(g.bar_constant_m2 > 0.0))
        throw bad("geometry.bar_constant_m2", "the bar constant K must be > 0 m² (bar_constant_from)");
    const double d = g.bar_distance_m, K = g.bar_constant_m2;
    const double c_now = side_sign(now.side) * K * bar_shape(now.length_m, d);
    const double c_want = c_now + c_change;
    BarSetting out;
    if (c_want == 0.0) return out;
    const double t = std::fabs(c_want) / K;  // g(L) wanted, m⁻²
    const double g_max = 1.0 / (d * d);
    if (!(t < g_max))
        throw DomainError(fmt::format("a bar effect |c| = {:.4g} needs g(L) = {:.4g} m⁻², but at {} m no length gives "
                                      "more than 1/d² = {:.4g} m⁻²: move the bar closer or use a stronger bar",
                                      std::fabs(c_want), t, d, g_max));
    out.side = c_want > 0.0 ? BarSide::forward : BarSide::aft;
    const double q = d / (g_max - t);  // (d² + L²)^{3/2}
    const double s = std::cbrt(q * q);  // d² + L²
    out.length_m = std::sqrt(std::fmax(0.0, s - d * d));
    out.length_in = out.length_m / metres_per_inch;
    return out;
}

double bar_constant_from(double observed, double L, double d) {
    check_finite(observed, "observed_c_change", "the observed change of c");
    check_finite(L, "length_m", "the bar length");
    check_finite(d, "distance_m", "the bar's distance");
    if (!(L > 0.0)) throw bad("length_m", "the calibration bar's length must be > 0 m");
    if (!(d > 0.0)) throw bad("distance_m", "the bar's distance must be > 0 m");
    return std::fabs(observed) / bar_shape(L, d);
}

double heeling_magnet_field(const HeelingMagnet& m, double moment) {
    check_tray(m.tray, moment, "heeling_magnet", "geometry.heeling_magnet_moment_Am2");
    if (m.tray.count == 0) return 0.0;
    const double r = m.tray.depth_m;
    const double up = 2.0 * mu0_over_4pi_nT * m.tray.count * moment / (r * r * r);  // axial field, along m
    return m.red_ends == VerticalRedEnds::up ? -up : up;  // R is positive down
}

HeelingMagnetSetting heeling_magnet_depth_for(double dR, int count, double moment) {
    check_finite(dR, "delta_R_nT", "ΔR");
    check_finite(moment, "heeling_magnet_moment_Am2", "the heeling magnet's moment");
    if (dR == 0.0) throw bad("delta_R_nT", "no ΔR is wanted: no depth gives zero");
    if (count < 1 || count > max_magnets)
        throw bad("count", fmt::format("the number of magnets must be 1…{}, not {}", max_magnets, count));
    if (!(moment > 0.0)) throw bad("heeling_magnet_moment_Am2", "the magnet moment must be > 0 A·m²");
    HeelingMagnetSetting s;
    s.depth_m = std::cbrt(2.0 * mu0_over_4pi_nT * count * moment / std::fabs(dR));
    s.red_ends = dR < 0.0 ? VerticalRedEnds::up : VerticalRedEnds::down;
    return s;
}

PoissonChange corrector_change(const CorrectorSettings& st, const CorrectorGeometry& g) {
    check_tray(st.b_magnets.tray, g.magnet_moment_Am2, "b_magnets", "geometry.magnet_moment_Am2");
    check_tray(st.c_magnets.tray, g.magnet_moment_Am2, "c_magnets", "geometry.magnet_moment_Am2");
    PoissonChange out;
    // Red ends forward: moment +x, equatorial field −100·n·m/r³ along +x.
    const double fb = horizontal_tray_field(st.b_magnets.tray.count, g.magnet_moment_Am2, st.b_magnets.tray.depth_m);
    out.P = st.b_magnets.red_ends == ForeAftRedEnds::forward ? fb : -fb;
    const double fc = horizontal_tray_field(st.c_magnets.tray.count, g.magnet_moment_Am2, st.c_magnets.tray.depth_m);
    out.Q = st.c_magnets.red_ends == AthwartshipRedEnds::starboard ? fc : -fc;
    add(out, sphere_change(st.spheres, g.sphere_kappa));
    add(out, bar_change(st.bar, g));
    out.R += heeling_magnet_field(st.heeling_magnet, g.heeling_magnet_moment_Am2);
    return out;
}

PoissonShip3D apply(const PoissonShip3D& ship, const CorrectorSettings& state, const CorrectorGeometry& geometry) {
    return add_to_ship(ship, corrector_change(state, geometry));
}

CorrectorEffects effects(const PoissonShip3D& ship, const EarthField& field, const CorrectorSettings& from,
                         const CorrectorSettings& to, const CorrectorGeometry& geometry) {
    if (!std::isfinite(field.H) || !(field.H > 0.0)) throw bad("H", "H must be a positive number of nT");
    if (!std::isfinite(field.Z)) throw bad("Z", "Z must be a finite number of nT");
    const PoissonChange c_from = corrector_change(from, geometry), c_to = corrector_change(to, geometry);
    const PoissonShip3D s0 = add_to_ship(ship, c_from), s1 = add_to_ship(ship, c_to);
    CorrectorEffects e;
    e.before = s0.horizontal.coefficients(field);
    e.after = s1.horizontal.coefficients(field);
    e.change = {e.after.A - e.before.A, e.after.B - e.before.B, e.after.C - e.before.C, e.after.D - e.before.D,
                e.after.E - e.before.E};
    e.lambda_before = s0.horizontal.lambda();
    e.lambda_after = s1.horizontal.lambda();
    e.delta_lambda = e.lambda_after - e.lambda_before;
    const PoissonChange p = difference(c_to, c_from);
    e.parameters = p;
    const double lam = e.lambda_before, lh = lam * field.H;
    // Linear in the parameter changes: each coefficient is (numerator)/λ, so it also moves by −X·Δλ/λ.
    const double dl = 0.5 * (p.a + p.e), r = dl / lam;
    const Coefficients& b = e.before;
    e.first_order = {(p.d - p.b) / (2.0 * lam) - b.A * r, (p.P + p.c * field.Z) / lh - b.B * r,
                     (p.Q + p.f * field.Z) / lh - b.C * r, (p.a - p.e) / (2.0 * lam) - b.D * r,
                     (p.d + p.b) / (2.0 * lam) - b.E * r};
    e.delta_lambda_first_order = dl;
    e.delta_J = heeling_coefficients(s1, field).J - heeling_coefficients(s0, field).J;
    return e;
}

}  // namespace binnacle
