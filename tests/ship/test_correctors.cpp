// correctors.hpp against the simulator (docs/correctors.md): each corrector's effect on the coefficients
// and λ, seen in simulated swings of the corrected ship; the B/C magnet sign rule; the spheres' factors and
// the Flinders bar's poles checked by an independent vector-form sum of dipole and pole fields (SI units,
// a fixed-point iteration for the spheres' mutual induction — not the code's closed form); the inverses
// (tray depth, magnet count, bar length, heeling magnet) round trip; the zero state; refusals.
#include <array>
#include <cmath>
#include <functional>
#include <numbers>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "binnacle/core/angle.hpp"
#include "binnacle/ship/correctors.hpp"
#include "binnacle/core/error.hpp"
#include "binnacle/ship/heel.hpp"
#include "binnacle/sea/latitude.hpp"
#include "binnacle/core/model.hpp"
#include "binnacle/ship/simulator.hpp"
#include "random_ship.hpp"

namespace {

using namespace binnacle;
using Vec = std::array<double, 3>;

const std::vector<double> eight{0, 45, 90, 135, 180, 225, 270, 315};
const std::vector<double> many = [] {
    std::vector<double> v;
    for (int i = 0; i < 24; ++i) v.push_back(15.0 * i);
    return v;
}();

CorrectorGeometry test_geometry() {
    CorrectorGeometry g;
    g.magnet_moment_Am2 = 1.5;
    g.heeling_magnet_moment_Am2 = 2.0;
    g.sphere_kappa = 0.97;
    g.bar_distance_m = 0.30;
    g.bar_constant_m2 = 2.0e-3;
    return g;
}

PoissonShip3D random_ship3d(std::mt19937_64& rng) {
    const auto s = binnacle::testing::random_scenario(rng, 0.1, 15.0);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    PoissonShip3D p;
    p.horizontal = s.ship;
    p.g = 0.05 * u(rng);
    p.h = 0.05 * u(rng);
    p.k = 0.1 * u(rng);
    p.R = 5000.0 * u(rng);
    return p;
}

// The simulated swing of `ship` on compass courses against the exact model with coefficients `c`.
double max_swing_misfit(const PoissonShip& ship, const EarthField& field, const Coefficients& c,
                        const std::vector<double>& courses = many) {
    const auto obs = simulate_swing(ship, field, courses, SimulationNoise{});
    double worst = 0;
    for (const auto& o : obs) {
        const double kk = deg_to_rad(o.compass_course_deg);
        worst = std::fmax(worst, std::fabs(deg_to_rad(o.deviation_deg) - deviation_on_compass_course(c, kk)));
    }
    return worst;
}

Coefficients plus(const Coefficients& a, const Coefficients& b) {
    return {a.A + b.A, a.B + b.B, a.C + b.C, a.D + b.D, a.E + b.E};
}

// --- the independent vector-form references (SI: tesla, metres, A·m²) ------------------------------------

constexpr double mu0 = 4.0e-7 * std::numbers::pi;

Vec dipole_T(const Vec& m, const Vec& src, const Vec& pt) {
    const Vec r{pt[0] - src[0], pt[1] - src[1], pt[2] - src[2]};
    const double rn = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
    const Vec n{r[0] / rn, r[1] / rn, r[2] / rn};
    const double mn = m[0] * n[0] + m[1] * n[1] + m[2] * n[2];
    Vec b;
    for (std::size_t i = 0; i < 3; ++i) b[i] = mu0 / (4.0 * std::numbers::pi) * (3.0 * mn * n[i] - m[i]) / (rn * rn * rn);
    return b;
}

// Two spheres at ±d along axis `ax`, in a uniform field B0 (T), with permanent moments p0, p1: the moments
// found by iterating m_i = p_i + (4πρ³κ/μ0)·(B0 + B_other(m_j)) to a fixed point; returns the field at the
// origin (T).
Vec two_spheres_field(int ax, double rho, double d, double kappa, const Vec& B0, const Vec& p0, const Vec& p1) {
    Vec pos0{0, 0, 0}, pos1{0, 0, 0};
    pos0[static_cast<std::size_t>(ax)] = d;
    pos1[static_cast<std::size_t>(ax)] = -d;
    const double alpha = 4.0 * std::numbers::pi * rho * rho * rho * kappa / mu0;
    Vec m0 = p0, m1 = p1;
    for (int it = 0; it < 200; ++it) {
        const Vec b01 = dipole_T(m1, pos1, pos0), b10 = dipole_T(m0, pos0, pos1);
        Vec n0, n1;
        for (std::size_t i = 0; i < 3; ++i) {
            n0[i] = p0[i] + alpha * (B0[i] + b01[i]);
            n1[i] = p1[i] + alpha * (B0[i] + b10[i]);
        }
        m0 = n0;
        m1 = n1;
    }
    const Vec f0 = dipole_T(m0, pos0, {0, 0, 0}), f1 = dipole_T(m1, pos1, {0, 0, 0});
    return {f0[0] + f1[0], f0[1] + f1[1], f0[2] + f1[2]};
}

// A magnetic pole of strength q (A·m) at src: B = μ0 q r/(4π r³).
Vec pole_T(double q, const Vec& src, const Vec& pt) {
    const Vec r{pt[0] - src[0], pt[1] - src[1], pt[2] - src[2]};
    const double rn = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
    Vec b;
    for (std::size_t i = 0; i < 3; ++i) b[i] = mu0 / (4.0 * std::numbers::pi) * q * r[i] / (rn * rn * rn);
    return b;
}

void expect_field_error(const std::function<void()>& f, const std::string& field) {
    try {
        f();
        ADD_FAILURE() << "no InputError for " << field;
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), field) << e.what();
    }
}

// --- tests -------------------------------------------------------------------------------------------------

TEST(Correctors, ZeroStateChangesNothing) {
    std::mt19937_64 rng(11);
    const auto g = test_geometry();
    for (int i = 0; i < 50; ++i) {
        const auto ship = random_ship3d(rng);
        const auto out = apply(ship, CorrectorSettings{}, g);
        const PoissonShip& p = ship.horizontal;
        const PoissonShip& q = out.horizontal;
        EXPECT_EQ(q.a, p.a); EXPECT_EQ(q.b, p.b); EXPECT_EQ(q.c, p.c); EXPECT_EQ(q.d, p.d);
        EXPECT_EQ(q.e, p.e); EXPECT_EQ(q.f, p.f); EXPECT_EQ(q.P, p.P); EXPECT_EQ(q.Q, p.Q);
        EXPECT_EQ(out.g, ship.g); EXPECT_EQ(out.h, ship.h); EXPECT_EQ(out.k, ship.k); EXPECT_EQ(out.R, ship.R);
        const auto e = effects(ship, EarthField{18000, 45000}, CorrectorSettings{}, CorrectorSettings{}, g);
        EXPECT_EQ(e.change, Coefficients{});
        EXPECT_EQ(e.delta_lambda, 0.0);
        EXPECT_EQ(e.delta_J, 0.0);
    }
    // An empty state with geometry constants left at zero is fine too: nothing is fitted.
    EXPECT_NO_THROW(apply(PoissonShip3D{}, CorrectorSettings{}, CorrectorGeometry{}));
}

TEST(Correctors, TrayFieldIsTheEquatorialDipoleField) {
    // Against the vector dipole field of each magnet at (0, 0, r) below the card (z down), moment along ±x.
    const auto g = test_geometry();
    CorrectorSettings s;
    s.b_magnets = {{3, 0.22}, ForeAftRedEnds::forward};
    s.c_magnets = {{2, 0.31}, AthwartshipRedEnds::port};
    const auto c = corrector_change(s, g);
    const Vec fb = dipole_T({g.magnet_moment_Am2, 0, 0}, {0, 0, 0.22}, {0, 0, 0});
    const Vec fc = dipole_T({0, -g.magnet_moment_Am2, 0}, {0, 0, 0.31}, {0, 0, 0});
    EXPECT_NEAR(c.P, 3 * fb[0] * 1e9, 1e-9 * std::fabs(c.P));
    EXPECT_NEAR(c.Q, 2 * fc[1] * 1e9, 1e-9 * std::fabs(c.Q));
    EXPECT_LT(c.P, 0.0);  // red ends forward: the field at the card points aft
    EXPECT_GT(c.Q, 0.0);  // red ends to port: the field points to starboard
    EXPECT_EQ(c.R, 0.0);  // no vertical field on the axis
    EXPECT_NEAR(fb[2], 0.0, 1e-20);
    EXPECT_EQ(c.a, 0.0); EXPECT_EQ(c.e, 0.0); EXPECT_EQ(c.c, 0.0); EXPECT_EQ(c.k, 0.0);
}

TEST(Correctors, RedEndsForwardRemoveAPositiveB) {
    // A ship with only permanent P: B = +10° (easterly deviation on east). The rule derived in
    // docs/correctors.md §2: red ends forward. The simulated swing after the correction shows no deviation.
    const EarthField field{18000, 45000};
    PoissonShip3D ship;
    ship.horizontal.P = field.H * deg_to_rad(10.0);
    ASSERT_GT(ship.horizontal.coefficients(field).B, 0.0);
    const auto g = test_geometry();
    const double want = field_change_for(-ship.horizontal.coefficients(field).B, ship.horizontal.lambda(), field);
    const auto t = tray_depth_for(want, 4, g.magnet_moment_Am2);
    EXPECT_EQ(t.red_end_sign, +1);
    CorrectorSettings s;
    s.b_magnets = {{4, t.depth_m}, ForeAftRedEnds::forward};
    const auto corrected = apply(ship, s, g);
    EXPECT_NEAR(corrected.horizontal.coefficients(field).B, 0.0, 1e-14);
    const auto obs = simulate_swing(corrected.horizontal, field, many, SimulationNoise{});
    for (const auto& o : obs) EXPECT_NEAR(o.deviation_deg, 0.0, 1e-9) << o.compass_course_deg;
    // Red ends aft instead doubles B.
    s.b_magnets.red_ends = ForeAftRedEnds::aft;
    EXPECT_NEAR(apply(ship, s, g).horizontal.coefficients(field).B, 2.0 * deg_to_rad(10.0), 1e-12);
    // And the east-heading deviation of the uncorrected ship is easterly: the sign convention of +B.
    const auto east = on_compass_course(ship.horizontal, field, deg_to_rad(90.0));
    EXPECT_GT(east.deviation_rad, 0.0);
}

TEST(Correctors, RedEndsStarboardRemoveAPositiveC) {
    const EarthField field{22000, -30000};
    PoissonShip3D ship;
    ship.horizontal.Q = field.H * deg_to_rad(8.0);
    const auto g = test_geometry();
    const double want = field_change_for(-deg_to_rad(8.0), 1.0, field);
    const auto t = tray_depth_for(want, 2, g.magnet_moment_Am2);
    EXPECT_EQ(t.red_end_sign, +1);
    CorrectorSettings s;
    s.c_magnets = {{2, t.depth_m}, AthwartshipRedEnds::starboard};
    const auto corrected = apply(ship, s, g);
    const auto obs = simulate_swing(corrected.horizontal, field, many, SimulationNoise{});
    for (const auto& o : obs) EXPECT_NEAR(o.deviation_deg, 0.0, 1e-9) << o.compass_course_deg;
    // +C: easterly deviation on north, before the correction.
    EXPECT_GT(on_compass_course(ship.horizontal, field, 0.0).deviation_rad, 0.0);
}

TEST(Correctors, MagnetEffectsOnRandomShipsMatchTheSimulator) {
    std::mt19937_64 rng(5);
    const auto g = test_geometry();
    for (int i = 0; i < 30; ++i) {
        const auto ship = random_ship3d(rng);
        const EarthField field{20000, 40000};
        CorrectorSettings s;
        s.b_magnets = {{1 + i % 4, 0.2 + 0.01 * i}, i % 2 ? ForeAftRedEnds::aft : ForeAftRedEnds::forward};
        s.c_magnets = {{1 + i % 3, 0.25 + 0.01 * i}, i % 3 ? AthwartshipRedEnds::port : AthwartshipRedEnds::starboard};
        const auto e = effects(ship, field, CorrectorSettings{}, s, g);
        // Magnets leave λ alone, so the first order is exact for B and C and nothing else moves.
        EXPECT_EQ(e.delta_lambda, 0.0);
        EXPECT_NEAR(e.change.B, e.first_order.B, 1e-14);
        EXPECT_NEAR(e.change.C, e.first_order.C, 1e-14);
        EXPECT_NEAR(e.change.A, 0.0, 1e-15);
        EXPECT_NEAR(e.change.D, 0.0, 1e-15);
        EXPECT_NEAR(e.change.E, 0.0, 1e-15);
        EXPECT_NEAR(e.change.B, e.parameters.P / (ship.horizontal.lambda() * field.H), 1e-14);
        const auto corrected = apply(ship, s, g);
        try {
            EXPECT_LT(max_swing_misfit(corrected.horizontal, field, plus(e.before, e.first_order)), 1e-9);
        } catch (const DomainError&) {
            // a random ship that cannot show every compass course: not this test's business
        }
    }
}

TEST(Correctors, MagnetCountAndDepthInversesRoundTrip) {
    const double m = 1.5;
    for (double dF : {-12000.0, -850.0, 300.0, 7000.0}) {
        for (int n : {1, 2, 5}) {
            const auto t = tray_depth_for(dF, n, m);
            const double f = t.red_end_sign * horizontal_tray_field(n, m, t.depth_m);
            EXPECT_NEAR(f, dF, 1e-9 * std::fabs(dF));
            EXPECT_NEAR(magnet_count_for(dF, t.depth_m, m), n, 1e-12);
        }
    }
}

TEST(Correctors, SphereFactorsAgreeWithTheVectorSumOfDipoleFields) {
    for (int ax : {1, 0}) {
        for (const auto& [rho, d] : std::vector<std::pair<double, double>>{{0.05, 0.30}, {0.0889, 0.25}, {0.1, 0.11}}) {
            const double kappa = 0.97;
            Spheres s;
            s.placement = ax == 1 ? SpherePlacement::athwartship : SpherePlacement::fore_and_aft;
            s.radius_m = rho;
            s.distance_m = d;
            const auto c = sphere_change(s, kappa);
            const double B = 5e-5;
            const Vec fx = two_spheres_field(ax, rho, d, kappa, {B, 0, 0}, {}, {});
            const Vec fy = two_spheres_field(ax, rho, d, kappa, {0, B, 0}, {}, {});
            const Vec fz = two_spheres_field(ax, rho, d, kappa, {0, 0, B}, {}, {});
            const double tol = 1e-12;
            EXPECT_NEAR(c.a, fx[0] / B, tol);
            EXPECT_NEAR(c.e, fy[1] / B, tol);
            EXPECT_NEAR(c.k, fz[2] / B, tol);
            // no cross terms for a symmetric pair on an axis
            EXPECT_NEAR(fx[1] / B, 0.0, tol); EXPECT_NEAR(fx[2] / B, 0.0, tol);
            EXPECT_NEAR(fy[0] / B, 0.0, tol); EXPECT_NEAR(fz[0] / B, 0.0, tol);
            EXPECT_EQ(c.b, 0.0); EXPECT_EQ(c.c, 0.0); EXPECT_EQ(c.d, 0.0); EXPECT_EQ(c.f, 0.0);
            EXPECT_EQ(c.g, 0.0); EXPECT_EQ(c.h, 0.0);
            // and the first-order factors −2, +4 (−2 for k) on the athwartship line
            const double u = kappa * std::pow(rho / d, 3);
            const double rel = u;  // the mutual induction is O(u) relative
            EXPECT_NEAR(ax == 1 ? c.a : c.e, -2.0 * u, 2.0 * u * rel);
            EXPECT_NEAR(ax == 1 ? c.e : c.a, 4.0 * u, 4.0 * u * rel);
            EXPECT_NEAR(c.k, -2.0 * u, 2.0 * u * rel);
            // permanent moments (a badly annealed sphere), with the other sphere induced by them
            s.permanent_moment_Am2 = {{{0.3, -0.1, 0.2}, {0.05, 0.4, -0.25}}};
            const auto cp = sphere_change(s, kappa);
            const Vec fp = two_spheres_field(ax, rho, d, kappa, {0, 0, 0}, {0.3, -0.1, 0.2}, {0.05, 0.4, -0.25});
            EXPECT_NEAR(cp.P, fp[0] * 1e9, 1e-6);
            EXPECT_NEAR(cp.Q, fp[1] * 1e9, 1e-6);
            EXPECT_NEAR(cp.R, fp[2] * 1e9, 1e-6);
        }
    }
}

TEST(Correctors, AthwartshipSpheresReducePositiveDAndRaiseLambdaTogether) {
    const EarthField field{18000, 45000};
    PoissonShip3D ship;
    ship.horizontal.a = 0.06;
    ship.horizontal.e = -0.10;  // D = 0.08/λ ≈ +4.7°, λ = 0.98
    const auto g = test_geometry();
    CorrectorSettings s;
    s.spheres.radius_m = 0.0635;  // any size: the tests do not depend on published sphere sizes
    s.spheres.distance_m = 0.30;
    const auto e = effects(ship, field, CorrectorSettings{}, s, g);
    EXPECT_LT(e.change.D, 0.0);
    EXPECT_GT(e.delta_lambda, 0.0);
    const auto c = e.parameters;
    // exact: D' = (a − e + Δa − Δe)/2λ', λ' = λ + (Δa + Δe)/2
    const double lam1 = ship.horizontal.lambda() + 0.5 * (c.a + c.e);
    EXPECT_NEAR(e.lambda_after, lam1, 1e-15);
    EXPECT_NEAR(e.after.D, (0.16 + c.a - c.e) / (2.0 * lam1), 1e-15);
    // first order close to exact (second order in u)
    EXPECT_NEAR(e.first_order.D, e.change.D, 0.02 * std::fabs(e.change.D));
    EXPECT_NEAR(e.delta_lambda_first_order, e.delta_lambda, 1e-15);
    // The simulator sees Δa and Δe directly: H_k/H on magnetic north is 1 + a, on east 1 + e.
    const auto corrected = apply(ship, s, g);
    EXPECT_NEAR(on_magnetic_course(corrected.horizontal, field, 0.0).hk_ratio, 1.06 + c.a, 1e-14);
    EXPECT_NEAR(on_magnetic_course(corrected.horizontal, field, deg_to_rad(90.0)).hk_ratio, 0.90 + c.e, 1e-14);
    EXPECT_LT(max_swing_misfit(corrected.horizontal, field, e.after), 1e-9);
    // And the vertical force changes with k: Z' upright = (1 + k)Z.
    EXPECT_NEAR(vertical_force_upright(corrected, field, 0.3), (1.0 + c.k) * field.Z, 1e-9);
    // The fore-and-aft pair raises D (it corrects a negative D), and also raises λ.
    s.spheres.placement = SpherePlacement::fore_and_aft;
    const auto f = effects(ship, field, CorrectorSettings{}, s, g);
    EXPECT_GT(f.change.D, 0.0);
    EXPECT_GT(f.delta_lambda, 0.0);
    // Moving the spheres in corrects more D.
    CorrectorSettings in = s, out = s;
    in.spheres.placement = out.spheres.placement = SpherePlacement::athwartship;
    in.spheres.distance_m = 0.25;
    out.spheres.distance_m = 0.35;
    EXPECT_LT(effects(ship, field, CorrectorSettings{}, in, g).change.D, effects(ship, field, CorrectorSettings{}, out, g).change.D);
}

TEST(Correctors, SpheresRescaleBAndCThroughLambda) {
    // B and C are (P + cZ)/λH: a sphere change multiplies them by λ/λ' (and removed B stays removed).
    std::mt19937_64 rng(9);
    const auto g = test_geometry();
    for (int i = 0; i < 20; ++i) {
        const auto ship = random_ship3d(rng);
        const EarthField field{25000, 30000};
        CorrectorSettings s;
        s.spheres.radius_m = 0.05 + 0.002 * i;
        s.spheres.distance_m = 0.22 + 0.01 * i;
        const auto e = effects(ship, field, CorrectorSettings{}, s, g);
        const double r = e.lambda_before / e.lambda_after;
        EXPECT_NEAR(e.after.B, e.before.B * r, 1e-14);
        EXPECT_NEAR(e.after.C, e.before.C * r, 1e-14);
        EXPECT_NEAR(e.after.A, e.before.A * r, 1e-14);
        EXPECT_NEAR(e.after.E, e.before.E * r, 1e-14);
        // the linearisation's error is second order: relative size ~ Δλ/λ
        const double rel = 2.0 * std::fabs(e.delta_lambda / e.lambda_before);
        EXPECT_NEAR(e.first_order.B, e.change.B, rel * std::fabs(e.change.B) + 1e-15);
        EXPECT_NEAR(e.first_order.D, e.change.D, rel * std::fabs(e.change.D) + 4.0 * rel * rel + 1e-15);
        try {
            EXPECT_LT(max_swing_misfit(apply(ship, s, g).horizontal, field, e.after, eight), 1e-9);
        } catch (const DomainError&) {
        }
    }
}

TEST(Correctors, FlindersBarAgreesWithThePoleSum) {
    const auto g = test_geometry();
    for (BarSide side : {BarSide::forward, BarSide::aft}) {
        for (double L : {0.05, 0.15, 0.3, 0.6}) {
            FlindersBar b{side, L};
            const auto c = bar_change(b, g);
            // Poles ±q for a unit vertical field (1 T down): the top a blue (−) pole, the bottom red (+).
            const double sgn = side == BarSide::forward ? 1.0 : -1.0;
            const double q = 4.0 * std::numbers::pi * g.bar_constant_m2 / mu0;  // K = μ0 q/(4π) per tesla
            const Vec top = pole_T(-q, {sgn * g.bar_distance_m, 0, 0}, {0, 0, 0});
            const Vec bottom = pole_T(q, {sgn * g.bar_distance_m, 0, L}, {0, 0, 0});
            EXPECT_NEAR(c.c, top[0] + bottom[0], 1e-14);
            EXPECT_NEAR(c.k, top[2] + bottom[2], 1e-14);
            EXPECT_NEAR(top[1] + bottom[1], 0.0, 1e-14);
            EXPECT_EQ(c.a, 0.0); EXPECT_EQ(c.e, 0.0); EXPECT_EQ(c.P, 0.0);
            if (side == BarSide::forward) EXPECT_GT(c.c, 0.0); else EXPECT_LT(c.c, 0.0);
            EXPECT_LT(c.k, 0.0);
        }
    }
    // Longer bar, more effect; at L → ∞ the effect tends to K/d².
    EXPECT_LT(bar_shape(0.1, 0.3), bar_shape(0.2, 0.3));
    EXPECT_NEAR(bar_shape(1e4, 0.3), 1.0 / 0.09, 1e-6);
    EXPECT_EQ(bar_shape(0.0, 0.3), 0.0);
}

TEST(Correctors, FlindersBarForwardRaisesBInTheNorthAndLowersItInTheSouth) {
    const auto g = test_geometry();
    CorrectorSettings s;
    s.bar = {BarSide::forward, 0.25};
    PoissonShip3D ship;
    for (double Z : {45000.0, -30000.0}) {
        const EarthField field{18000, Z};
        const auto e = effects(ship, field, CorrectorSettings{}, s, g);
        if (Z > 0) EXPECT_GT(e.change.B, 0.0); else EXPECT_LT(e.change.B, 0.0);
        EXPECT_NEAR(e.change.B, e.parameters.c * Z / field.H, 1e-15);
        EXPECT_NEAR(e.first_order.B, e.change.B, 1e-15);
        const auto corrected = apply(ship, s, g);
        EXPECT_LT(max_swing_misfit(corrected.horizontal, field, e.after), 1e-9);
        // east heading: easterly in the north (the card's red end drawn forward toward the bar's blue top)
        const auto east = on_compass_course(corrected.horizontal, field, deg_to_rad(90.0));
        if (Z > 0) EXPECT_GT(east.deviation_rad, 0.0); else EXPECT_LT(east.deviation_rad, 0.0);
    }
}

TEST(Correctors, BarLengthInverseRoundTrips) {
    auto g = test_geometry();
    const double cmax = g.bar_constant_m2 / (g.bar_distance_m * g.bar_distance_m);
    for (double frac : {-0.9, -0.5, -0.1, 0.01, 0.3, 0.7, 0.95}) {
        const double want = frac * cmax;
        const auto b = bar_length_for(want, FlindersBar{}, g);
        EXPECT_EQ(b.side, want > 0 ? BarSide::forward : BarSide::aft);
        EXPECT_NEAR(b.length_in * 0.0254, b.length_m, 1e-15);
        const auto c = bar_change(FlindersBar{b.side, b.length_m}, g);
        EXPECT_NEAR(c.c, want, 1e-12 * cmax);
    }
    // From a bar already fitted: aft 0.2 m, then ask for more forward effect than it gives aft → forward.
    const FlindersBar now{BarSide::aft, 0.2};
    const double c_now = bar_change(now, g).c;
    const auto b = bar_length_for(-c_now + 0.2 * cmax, now, g);
    EXPECT_EQ(b.side, BarSide::forward);
    EXPECT_NEAR(bar_change(FlindersBar{b.side, b.length_m}, g).c, 0.2 * cmax, 1e-12 * cmax);
    // A shorter aft bar for a small change toward forward.
    const auto shorter = bar_length_for(-0.5 * c_now, now, g);
    EXPECT_EQ(shorter.side, BarSide::aft);
    EXPECT_LT(shorter.length_m, 0.2);
    // Removing the bar's whole effect: no bar.
    const auto none = bar_length_for(-c_now, now, g);
    EXPECT_NEAR(none.length_m, 0.0, 1e-6);
    // Beyond K/d²: no length does it.
    EXPECT_THROW(bar_length_for(1.01 * cmax, FlindersBar{}, g), DomainError);
    // The calibration: K from an observed Δc.
    EXPECT_NEAR(bar_constant_from(bar_change(FlindersBar{BarSide::forward, 0.3}, g).c, 0.3, g.bar_distance_m),
                g.bar_constant_m2, 1e-15);
}

TEST(Correctors, LatitudeAdviceTurnedIntoABarRemovesTheInducedB) {
    // The ship's c found by the two-latitude split; the advice's c_change made into a bar; the corrected
    // ship's B then scales as 1/H (all permanent) between the two places.
    PoissonShip3D ship;
    ship.horizontal.c = -0.03;
    ship.horizontal.P = 400.0;
    const EarthField here{18000, 45000}, there{30000, -15000};
    std::vector<SemicircularAtPlace> places;
    for (const auto& f : {here, there}) {
        const auto k = ship.horizontal.coefficients(f);
        places.push_back({f, k.B, k.C, std::nullopt, std::nullopt});
    }
    const auto split = split_permanent_induced(places, 1.0);
    ASSERT_NEAR(split.c, -0.03, 1e-12);
    const auto advice = flinders_bar_advice(split, here, there);
    EXPECT_EQ(advice.side, BarSide::forward);
    auto g = test_geometry();
    g.bar_constant_m2 = 6.0e-3;  // strong enough at 0.3 m: K/d² = 0.067 > 0.03
    const auto b = bar_length_for(advice.c_change, FlindersBar{}, g);
    EXPECT_EQ(b.side, BarSide::forward);
    CorrectorSettings s;
    s.bar = {b.side, b.length_m};
    const auto corrected = apply(ship, s, g);
    EXPECT_NEAR(corrected.horizontal.c, 0.0, 1e-14);
    const double bh = corrected.horizontal.coefficients(here).B * here.H;
    const double bt = corrected.horizontal.coefficients(there).B * there.H;
    EXPECT_NEAR(bh, bt, 1e-9);
}

TEST(Correctors, HeelingMagnetGoesThroughWithHeelingMagnet) {
    std::mt19937_64 rng(3);
    const auto g = test_geometry();
    const EarthField field{18000, 45000};
    for (int i = 0; i < 20; ++i) {
        const auto ship = random_ship3d(rng);
        const double dR = heeling_magnet_for_J(ship, field);
        const auto set = heeling_magnet_depth_for(dR, 2, g.heeling_magnet_moment_Am2);
        EXPECT_EQ(set.red_ends, dR < 0 ? VerticalRedEnds::up : VerticalRedEnds::down);
        CorrectorSettings s;
        s.heeling_magnet = {{2, set.depth_m}, set.red_ends};
        const double got = heeling_magnet_field(s.heeling_magnet, g.heeling_magnet_moment_Am2);
        EXPECT_NEAR(got, dR, 1e-9 * std::fabs(dR));
        const auto corrected = apply(ship, s, g);
        const auto reference = with_heeling_magnet(ship, got);
        EXPECT_EQ(corrected.R, reference.R);
        EXPECT_EQ(corrected.horizontal.P, ship.horizontal.P);  // no horizontal field when upright
        EXPECT_NEAR(heeling_coefficients(corrected, field).J, 0.0, 1e-12);
        const auto e = effects(ship, field, CorrectorSettings{}, s, g);
        EXPECT_EQ(e.change, Coefficients{});
        EXPECT_NEAR(e.delta_J, -dR / (ship.horizontal.lambda() * field.H), 1e-12);
    }
    // The axial field, by the vector dipole: red ends up, the field at the card points up (R < 0).
    HeelingMagnet m{{1, 0.4}, VerticalRedEnds::up};
    const Vec f = dipole_T({0, 0, -2.0}, {0, 0, 0.4}, {0, 0, 0});
    EXPECT_NEAR(heeling_magnet_field(m, 2.0), f[2] * 1e9, 1e-9);
    EXPECT_LT(heeling_magnet_field(m, 2.0), 0.0);
}

TEST(Correctors, MagnetsThenSpheresLeaveBAndCRemoved) {
    // A simulated partial adjustment: B and C removed by the trays, then the spheres for D: B and C stay
    // zero (they are rescaled by λ/λ'), D falls, and the residual swing is the spheres' D and E alone.
    const EarthField field{18000, 45000};
    PoissonShip3D ship;
    ship.horizontal = {0.07, 0.01, 0.02, 0.015, -0.10, -0.01, 0, 0};
    ship.horizontal.P = ship.horizontal.lambda() * field.H * deg_to_rad(15.0) - ship.horizontal.c * field.Z;
    ship.horizontal.Q = ship.horizontal.lambda() * field.H * deg_to_rad(-12.0) - ship.horizontal.f * field.Z;
    const auto g = test_geometry();
    const auto k0 = ship.horizontal.coefficients(field);
    const double lam = ship.horizontal.lambda();
    const auto tb = tray_depth_for(field_change_for(-k0.B, lam, field), 4, g.magnet_moment_Am2);
    const auto tc = tray_depth_for(field_change_for(-k0.C, lam, field), 4, g.magnet_moment_Am2);
    CorrectorSettings s;
    s.b_magnets = {{4, tb.depth_m}, tb.red_end_sign > 0 ? ForeAftRedEnds::forward : ForeAftRedEnds::aft};
    s.c_magnets = {{4, tc.depth_m}, tc.red_end_sign > 0 ? AthwartshipRedEnds::starboard : AthwartshipRedEnds::port};
    EXPECT_EQ(s.b_magnets.red_ends, ForeAftRedEnds::forward);  // +B: red forward
    EXPECT_EQ(s.c_magnets.red_ends, AthwartshipRedEnds::port);  // −C: red to port
    CorrectorSettings with_spheres = s;
    with_spheres.spheres.radius_m = 0.07;
    with_spheres.spheres.distance_m = 0.28;
    const auto e = effects(ship, field, s, with_spheres, g);
    EXPECT_NEAR(e.before.B, 0.0, 1e-14);
    EXPECT_NEAR(e.after.B, 0.0, 1e-14);
    EXPECT_NEAR(e.after.C, 0.0, 1e-14);
    EXPECT_LT(std::fabs(e.after.D), std::fabs(e.before.D));
    const auto corrected = apply(ship, with_spheres, g);
    EXPECT_LT(max_swing_misfit(corrected.horizontal, field, e.after), 1e-9);
}

TEST(Correctors, HostileInputIsRefusedNamingTheField) {
    const auto g = test_geometry();
    const PoissonShip3D ship;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    auto with = [&](auto edit) {
        CorrectorSettings s;
        edit(s);
        return [s, &g, &ship] { (void)apply(ship, s, g); };
    };
    expect_field_error(with([](CorrectorSettings& s) { s.spheres = {SpherePlacement::athwartship, 0.1, 0.1, {}}; }),
                       "spheres.distance_m");
    expect_field_error(with([](CorrectorSettings& s) { s.spheres = {SpherePlacement::athwartship, 0.1, 0.05, {}}; }),
                       "spheres.distance_m");
    expect_field_error(with([&](CorrectorSettings& s) { s.spheres = {SpherePlacement::athwartship, nan, 0.3, {}}; }),
                       "spheres.radius_m");
    expect_field_error(with([](CorrectorSettings& s) { s.spheres = {SpherePlacement::athwartship, -0.1, 0.3, {}}; }),
                       "spheres.radius_m");
    expect_field_error(with([&](CorrectorSettings& s) { s.spheres = {SpherePlacement::athwartship, 0.05, inf, {}}; }),
                       "spheres.distance_m");
    expect_field_error(with([](CorrectorSettings& s) { s.bar = {BarSide::forward, -0.1}; }), "bar.length_m");
    expect_field_error(with([&](CorrectorSettings& s) { s.bar = {BarSide::aft, nan}; }), "bar.length_m");
    expect_field_error(with([](CorrectorSettings& s) { s.bar = {BarSide::none, 0.2}; }), "bar.side");
    expect_field_error(with([](CorrectorSettings& s) { s.b_magnets.tray = {-1, 0.2}; }), "b_magnets.count");
    expect_field_error(with([](CorrectorSettings& s) { s.b_magnets.tray = {101, 0.2}; }), "b_magnets.count");
    expect_field_error(with([&](CorrectorSettings& s) { s.c_magnets.tray = {2, nan}; }), "c_magnets.depth_m");
    expect_field_error(with([](CorrectorSettings& s) { s.c_magnets.tray = {2, 0.0}; }), "c_magnets.depth_m");
    expect_field_error(with([](CorrectorSettings& s) { s.heeling_magnet.tray = {1, -0.3}; }), "heeling_magnet.depth_m");
    // geometry
    CorrectorSettings trays;
    trays.b_magnets.tray = {2, 0.2};
    expect_field_error([&] { (void)apply(ship, trays, CorrectorGeometry{}); }, "geometry.magnet_moment_Am2");
    CorrectorSettings sph;
    sph.spheres = {SpherePlacement::athwartship, 0.05, 0.3, {}};
    auto g2 = g;
    g2.sphere_kappa = 1.5;
    expect_field_error([&] { (void)apply(ship, sph, g2); }, "geometry.sphere_kappa");
    g2.sphere_kappa = nan;
    expect_field_error([&] { (void)apply(ship, sph, g2); }, "geometry.sphere_kappa");
    CorrectorSettings bar;
    bar.bar = {BarSide::forward, 0.2};
    auto g3 = g;
    g3.bar_distance_m = 0.0;
    expect_field_error([&] { (void)apply(ship, bar, g3); }, "geometry.bar_distance_m");
    g3 = g;
    g3.bar_constant_m2 = -1.0;
    expect_field_error([&] { (void)apply(ship, bar, g3); }, "geometry.bar_constant_m2");
    // the inverses
    expect_field_error([&] { (void)bar_length_for(nan, FlindersBar{}, g); }, "c_change");
    expect_field_error([&] { (void)tray_depth_for(0.0, 2, 1.0); }, "field_change_nT");
    expect_field_error([&] { (void)tray_depth_for(nan, 2, 1.0); }, "field_change_nT");
    expect_field_error([&] { (void)tray_depth_for(100.0, 0, 1.0); }, "count");
    expect_field_error([&] { (void)magnet_count_for(100.0, -0.2, 1.0); }, "depth_m");
    expect_field_error([&] { (void)heeling_magnet_depth_for(100.0, 1, 0.0); }, "heeling_magnet_moment_Am2");
    expect_field_error([&] { (void)bar_constant_from(0.01, 0.0, 0.3); }, "length_m");
    expect_field_error([&] { (void)field_change_for(0.1, -1.0, EarthField{}); }, "lambda");
    expect_field_error([&] { (void)effects(ship, EarthField{nan, 0}, CorrectorSettings{}, CorrectorSettings{}, g); }, "H");
    EXPECT_THROW((void)dipole_field_nT({1, 0, 0}, {0, 0, 0}, {0, 0, 0}), InputError);
}

}  // namespace
