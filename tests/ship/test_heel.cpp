// heel.hpp against the exact simulation (docs/heel.md): the heeled simulator reduces to the upright one,
// pure rotations give no deviation, the closed-form derivatives and the classical coefficient J match the
// exact heeling error, the heeling magnet and the vertical force instrument, latitude, rolling, refusals.
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "binnacle/core/angle.hpp"
#include "binnacle/core/error.hpp"
#include "binnacle/ship/heel.hpp"
#include "binnacle/ship/simulator.hpp"
#include "random_ship.hpp"

namespace {

using binnacle::AttitudeDerivatives;
using binnacle::deg_to_rad;
using binnacle::DomainError;
using binnacle::EarthField;
using binnacle::InputError;
using binnacle::pi;
using binnacle::PoissonShip;
using binnacle::PoissonShip3D;
using binnacle::rad_to_deg;
using binnacle::ShipAttitude;

struct Scenario3D {
    PoissonShip3D ship;
    EarthField field;
};

// A random ship with all three equations: the horizontal part from the project's generator, g, h, k
// uniform in ±soft, R uniform in ±r_max nT.
Scenario3D random_3d(std::mt19937_64& rng, double soft = 0.15, double bc_deg = 20.0, double r_max = 20000.0) {
    const auto s = binnacle::testing::random_scenario(rng, soft, bc_deg);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Scenario3D out;
    out.ship.horizontal = s.ship;
    out.field = s.field;
    out.ship.g = soft * u(rng);
    out.ship.h = soft * u(rng);
    out.ship.k = soft * u(rng);
    out.ship.R = r_max * u(rng);
    return out;
}

// A ship symmetric about the centreline (b = d = f = h = 0, Q = 0) with g = 0: the classical case in which
// the heeling error on N and S is J alone.
Scenario3D symmetric_ship(std::mt19937_64& rng, double soft = 0.1, double p_max = 2000.0) {
    std::uniform_real_distribution<double> u(-1.0, 1.0), uh(12000.0, 30000.0), uz(10000.0, 55000.0);
    Scenario3D s;
    auto& p = s.ship.horizontal;
    p.a = soft * u(rng);
    p.c = soft * u(rng);
    p.e = soft * u(rng);
    p.P = p_max * u(rng);
    s.ship.k = soft * u(rng);
    s.ship.R = 15000.0 * u(rng);
    s.field = {uh(rng), uz(rng)};
    return s;
}

double adiff(double a, double b) { return binnacle::wrap_pi(a - b); }

TEST(Heel, ZeroAttitudeIsTheUprightSimulator) {
    std::mt19937_64 rng(6001);
    for (int n = 0; n < 200; ++n) {
        const auto s = random_3d(rng);
        for (int deg = 0; deg < 360; deg += 10) {
            const double th = deg_to_rad(deg);
            const auto up = binnacle::on_magnetic_course(s.ship.horizontal, s.field, th);
            const auto h = binnacle::on_magnetic_course(s.ship, s.field, th, ShipAttitude{});
            EXPECT_NEAR(adiff(h.deviation_rad, up.deviation_rad), 0.0, 1e-12);
            EXPECT_NEAR(adiff(h.compass_course_rad, up.compass_course_rad), 0.0, 1e-12);
            EXPECT_NEAR(h.hk_ratio, up.hk_ratio, 1e-12);
            EXPECT_NEAR(h.vertical_force, binnacle::vertical_force_upright(s.ship, s.field, th),
                        1e-12 * s.field.H);
            EXPECT_DOUBLE_EQ(binnacle::heeling_error(s.ship, s.field, th, ShipAttitude{}), 0.0);
        }
    }
}

TEST(Heel, NoIronIsAPureRotation) {
    // A level card in a ship with no iron reads the magnetic course at any heel and trim.
    const PoissonShip3D ship;
    const EarthField field{18000, 45000};
    for (double heel : {-60.0, -35.0, -7.5, 0.0, 3.0, 20.0, 60.0})
        for (double trim : {-30.0, -4.0, 0.0, 2.5, 30.0})
            for (int deg = 0; deg < 360; deg += 15) {
                const auto h = binnacle::on_magnetic_course(ship, field, deg_to_rad(deg), ShipAttitude{heel, trim});
                EXPECT_NEAR(h.deviation_rad, 0.0, 1e-14) << heel << " " << trim << " " << deg;
                EXPECT_NEAR(h.hk_ratio, 1.0, 1e-14);
                EXPECT_NEAR(h.vertical_force, field.Z, 1e-10);
            }
}

TEST(Heel, IsotropicSoftIronIsAlsoAPureRotation) {
    // a = e = k = κ, nothing else: the induced field is κ times the Earth's, parallel to it, in every
    // attitude — no deviation, H_k = (1 + κ)H, the vertical force (1 + κ)Z.
    PoissonShip3D ship;
    ship.horizontal.a = ship.horizontal.e = ship.k = -0.12;
    const EarthField field{15000, -38000};
    for (double heel : {-45.0, -10.0, 15.0, 60.0})
        for (double trim : {-12.0, 0.0, 25.0})
            for (int deg = 0; deg < 360; deg += 30) {
                const auto h = binnacle::on_magnetic_course(ship, field, deg_to_rad(deg), ShipAttitude{heel, trim});
                EXPECT_NEAR(h.deviation_rad, 0.0, 1e-14);
                EXPECT_NEAR(h.hk_ratio, 0.88, 1e-14);
                EXPECT_NEAR(h.vertical_force, 0.88 * field.Z, 1e-9);
            }
}

TEST(Heel, VerticalPermanentMagnetismByHand) {
    // R alone. Heeled by i the ship's z axis is (0, −sin i, cos i) in the level frame, so the horizontal
    // field is (H cos θ, −H sin θ − R sin i): tan(δ − θ)... δ = θ + atan2(−H sin θ − R sin i, H cos θ).
    // Trimmed by t the ship's z is (−sin t, 0, cos t): (H cos θ − R sin t, −H sin θ).
    PoissonShip3D ship;
    ship.R = 7000;
    const EarthField field{20000, 40000};
    for (int deg = 0; deg < 360; deg += 20) {
        const double th = deg_to_rad(deg);
        for (double heel : {-30.0, -5.0, 8.0, 45.0}) {
            const double i = deg_to_rad(heel);
            const double expect = binnacle::wrap_pi(
                th + std::atan2(-field.H * std::sin(th) - ship.R * std::sin(i), field.H * std::cos(th)));
            const auto h = binnacle::on_magnetic_course(ship, field, th, ShipAttitude{heel, 0});
            EXPECT_NEAR(adiff(h.deviation_rad, expect), 0.0, 1e-14);
            EXPECT_NEAR(h.vertical_force, field.Z + ship.R * std::cos(i), 1e-9);
        }
        for (double trim : {-20.0, 6.0}) {
            const double t = deg_to_rad(trim);
            const double expect =
                binnacle::wrap_pi(th + std::atan2(-field.H * std::sin(th), field.H * std::cos(th) - ship.R * std::sin(t)));
            const auto h = binnacle::on_magnetic_course(ship, field, th, ShipAttitude{0, trim});
            EXPECT_NEAR(adiff(h.deviation_rad, expect), 0.0, 1e-14);
        }
    }
    // Starboard down, heading north, R > 0 (downward): the north end is drawn to the high (port) side, west.
    EXPECT_LT(binnacle::heeling_error(ship, field, 0.0, ShipAttitude{10, 0}), 0.0);
}

TEST(Heel, ClosedFormDerivativesMatchTheSimulator) {
    std::mt19937_64 rng(6002);
    const double hd = 1e-3;  // degrees
    const double hr = deg_to_rad(hd);
    for (int n = 0; n < 100; ++n) {
        const auto s = random_3d(rng);
        for (int deg = 5; deg < 360; deg += 25) {
            const double th = deg_to_rad(deg);
            const AttitudeDerivatives d = binnacle::attitude_derivatives(s.ship, s.field, th);
            auto err = [&](double heel, double trim) {
                return binnacle::heeling_error(s.ship, s.field, th, ShipAttitude{heel, trim});
            };
            const double ep = err(hd, 0), em = err(-hd, 0);
            EXPECT_NEAR((ep - em) / (2 * hr), d.heel, 1e-6 * (1 + std::fabs(d.heel)));
            EXPECT_NEAR((ep + em) / (hr * hr), d.heel_second, 2e-4 * (1 + std::fabs(d.heel_second)));
            EXPECT_NEAR((err(0, hd) - err(0, -hd)) / (2 * hr), d.trim, 1e-6 * (1 + std::fabs(d.trim)));
        }
    }
}

TEST(Heel, HeelingErrorIsLinearInSmallHeel) {
    // exact heeling error / (∂δ/∂i · i) → 1 as i → 0, the departure ∂²δ/∂i² · i/(2 ∂δ/∂i) + O(i²); and the
    // exact error is the second-order Taylor polynomial to O(i³), over random ships.
    std::mt19937_64 rng(6003);
    int checked = 0;
    for (int n = 0; n < 100; ++n) {
        const auto s = random_3d(rng);
        for (int deg = 0; deg < 360; deg += 30) {
            const double th = deg_to_rad(deg);
            const auto d = binnacle::attitude_derivatives(s.ship, s.field, th);
            for (double heel : {8.0, 4.0, 2.0, 1.0}) {
                const double i = deg_to_rad(heel);
                const double exact = binnacle::heeling_error(s.ship, s.field, th, ShipAttitude{heel, 0});
                const double scale = 1 + std::fabs(d.heel) + std::fabs(d.heel_second);
                EXPECT_NEAR(exact, d.heel * i + 0.5 * d.heel_second * i * i, 2.0 * scale * scale * i * i * i)
                    << n << " " << deg << " " << heel;
            }
            if (std::fabs(d.heel) < 1e-2) continue;
            const double i = deg_to_rad(0.01);
            const double ratio = binnacle::heeling_error(s.ship, s.field, th, ShipAttitude{0.01, 0}) / (d.heel * i);
            EXPECT_NEAR(ratio, 1.0 + 0.5 * d.heel_second * i / d.heel, 1e-4) << n << " " << deg;
            EXPECT_NEAR(ratio, 1.0, 0.05) << n << " " << deg;
            ++checked;
        }
    }
    EXPECT_GT(checked, 1000);
}

// The Fourier coefficients of the exact heeling-error rate ∂δ/∂i over 360 compass courses.
struct RateFourier {
    double c0 = 0, c1 = 0, s1 = 0, c2 = 0, s2 = 0;
};
RateFourier rate_fourier(const Scenario3D& s) {
    RateFourier f;
    const int n = 360;
    for (int j = 0; j < n; ++j) {
        const double kk = 2 * pi * j / n;
        const auto up = binnacle::on_compass_course(s.ship.horizontal, s.field, kk);
        const double r = binnacle::attitude_derivatives(s.ship, s.field, up.magnetic_course_rad).heel;
        f.c0 += r / n;
        f.c1 += 2 * r * std::cos(kk) / n;
        f.s1 += 2 * r * std::sin(kk) / n;
        f.c2 += 2 * r * std::cos(2 * kk) / n;
        f.s2 += 2 * r * std::sin(2 * kk) / n;
    }
    return f;
}

TEST(Heel, ClassicalCoefficientsAreFirstOrderInTheIron) {
    // The classical J, J_sin, J0, J_cos2, J_sin2 are the exact rate's Fourier coefficients to first order in
    // the ship's parameters: scaling all the iron and magnetism by s, the misfit falls like s².
    std::mt19937_64 rng(6004);
    for (int n = 0; n < 30; ++n) {
        const auto base = random_3d(rng, 1.0, 0.0, 0.0);  // shape only; scaled below
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        const double pq_r[3] = {u(rng), u(rng), u(rng)};
        double prev = 0;
        for (double scale : {0.04, 0.02, 0.01}) {
            Scenario3D s = base;
            auto& p = s.ship.horizontal;
            for (double* x : {&p.a, &p.b, &p.c, &p.d, &p.e, &p.f, &s.ship.g, &s.ship.h, &s.ship.k}) *x *= scale;
            p.P = scale * pq_r[0] * s.field.H;
            p.Q = scale * pq_r[1] * s.field.H;
            s.ship.R = scale * pq_r[2] * s.field.H;
            const auto j = binnacle::heeling_coefficients(s.ship, s.field);
            const auto f = rate_fourier(s);
            const double misfit = std::fabs(f.c1 - j.J) + std::fabs(f.s1 - j.J_sin) + std::fabs(f.c0 - j.J0) +
                                  std::fabs(f.c2 - j.J_cos2) + std::fabs(f.s2 - j.J_sin2);
            const double zh = 1.0 + std::fabs(s.field.Z) / s.field.H;
            EXPECT_LT(misfit, 40.0 * scale * scale * zh * zh) << n << " " << scale;
            if (prev > 0) {
                EXPECT_LT(misfit, 0.4 * prev) << n << " " << scale;  // ≈ 1/4 each halving
            }
            prev = misfit;
        }
    }
}

TEST(Heel, JTimesHeelTimesCosKKOnASymmetricShip) {
    // The classical statement: heeling error ≈ J·i·cos KK, largest on N and S, nil on E and W.
    std::mt19937_64 rng(6005);
    for (int n = 0; n < 50; ++n) {
        const auto s = symmetric_ship(rng, 0.03, 300.0);
        const auto j = binnacle::heeling_coefficients(s.ship, s.field);
        if (std::fabs(j.J) < 0.05) continue;
        // Refined on N and S (g = 0 here): the exact rate is ±J·λH/|F_x| — the directive force there, not λH.
        const auto& p = s.ship.horizontal;
        for (const double th : {0.0, pi}) {
            const double Fx = (1 + p.a) * s.field.H * std::cos(th) + p.c * s.field.Z + p.P;
            EXPECT_NEAR(binnacle::attitude_derivatives(s.ship, s.field, th).heel,
                        j.J * std::cos(th) * p.lambda() * s.field.H / std::fabs(Fx), 1e-12);
        }
        for (int kk : {0, 30, 60, 120, 150, 180, 210, 240, 300, 330}) {
            const auto up = binnacle::on_compass_course(s.ship.horizontal, s.field, deg_to_rad(kk));
            const double exact = binnacle::heeling_error(s.ship, s.field, up.magnetic_course_rad, ShipAttitude{1, 0});
            const double classical = binnacle::heeling_error_classical(j, deg_to_rad(kk), 1.0);
            EXPECT_NEAR(exact, classical, 0.12 * std::fabs(deg_to_rad(j.J)) + 1e-5) << n << " " << kk;
        }
    }
}

TEST(Heel, MagnetForJRemovesTheHeelingErrorOnNorthAndSouth) {
    std::mt19937_64 rng(6006);
    for (int n = 0; n < 100; ++n) {
        const auto s = symmetric_ship(rng);
        const double dR = binnacle::heeling_magnet_for_J(s.ship, s.field);
        const auto fixed = binnacle::with_heeling_magnet(s.ship, dR);
        EXPECT_NEAR(binnacle::heeling_coefficients(fixed, s.field).J, 0.0, 1e-15);
        // μ = 1 + e after the magnet; the vertical force instrument reads (1 + e)Z on N and on S (g = 0).
        EXPECT_NEAR(binnacle::mean_vertical_force_ratio(fixed, s.field),
                    binnacle::target_vertical_force_ratio(s.ship.horizontal), 1e-13);
        for (double th : {0.0, pi}) {
            EXPECT_NEAR(binnacle::attitude_derivatives(fixed, s.field, th).heel, 0.0, 1e-14);
            EXPECT_NEAR(binnacle::vertical_force_ratio(fixed, s.field, th), 1.0 + s.ship.horizontal.e, 1e-13);
            // What is left is third order: on N and S a centreline-symmetric ship heeled to port is the
            // mirror image of the ship heeled to starboard, δ(−i) = −δ(i), so ∂²δ/∂i² = 0 there too.
            EXPECT_NEAR(binnacle::attitude_derivatives(fixed, s.field, th).heel_second, 0.0, 1e-14);
            const double left1 = binnacle::heeling_error(fixed, s.field, th, ShipAttitude{1, 0});
            const double left5 = binnacle::heeling_error(fixed, s.field, th, ShipAttitude{5, 0});
            const double i5 = deg_to_rad(5);
            EXPECT_LT(std::fabs(left5), 0.3 * i5 * i5 * i5);
            EXPECT_NEAR(left1, left5 / 125.0, 0.01 * std::fabs(left5) / 125.0 + 1e-16);
        }
        // Before the magnet the heeling error on N was J·i to first order (the exact N rate is
        // [(e − k)Z − R]/F_x with F_x the fore-and-aft field on north).
        const double Fx_N = (1 + s.ship.horizontal.a) * s.field.H + s.ship.horizontal.c * s.field.Z + s.ship.horizontal.P;
        EXPECT_NEAR(binnacle::attitude_derivatives(s.ship, s.field, 0.0).heel, dR / Fx_N, 1e-12 * (1 + std::fabs(dR / Fx_N)));
    }
}

TEST(Heel, WithGTheMagnetLeavesAnEqualErrorOnNorthAndSouth) {
    // Fore-and-aft vertical iron g gives a heeling error −gH/F_x on north and gH/F_x,S on south — the same
    // sign of deviation on both (the J0 part), which no vertical magnet removes.
    std::mt19937_64 rng(6007);
    for (int n = 0; n < 50; ++n) {
        auto s = symmetric_ship(rng);
        s.ship.g = 0.05;
        const auto fixed = binnacle::with_heeling_magnet(s.ship, binnacle::heeling_magnet_for_J(s.ship, s.field));
        const auto& p = s.ship.horizontal;
        const double H = s.field.H, Z = s.field.Z;
        const double FxN = (1 + p.a) * H + p.c * Z + p.P, FxS = -(1 + p.a) * H + p.c * Z + p.P;
        EXPECT_NEAR(binnacle::attitude_derivatives(fixed, s.field, 0.0).heel, -s.ship.g * H / FxN, 1e-14);
        EXPECT_NEAR(binnacle::attitude_derivatives(fixed, s.field, pi).heel, s.ship.g * H / FxS, 1e-14);
    }
}

TEST(Heel, MagnetForACourseZeroesTheRateThereForAnyShip) {
    std::mt19937_64 rng(6008);
    for (int n = 0; n < 200; ++n) {
        const auto s = random_3d(rng);
        for (double th : {0.0, pi, deg_to_rad(30), deg_to_rad(200)}) {
            double dR = 0;
            try {
                dR = binnacle::heeling_magnet_for_course(s.ship, s.field, th);
            } catch (const DomainError&) {
                continue;
            }
            const auto fixed = binnacle::with_heeling_magnet(s.ship, dR);
            EXPECT_NEAR(binnacle::attitude_derivatives(fixed, s.field, th).heel, 0.0, 1e-13);
            // The magnet adds nothing horizontal upright: the upright deviation is unchanged.
            EXPECT_NEAR(adiff(binnacle::on_magnetic_course(fixed, s.field, th, ShipAttitude{}).deviation_rad,
                              binnacle::on_magnetic_course(s.ship, s.field, th, ShipAttitude{}).deviation_rad),
                        0.0, 1e-15);
        }
    }
    // East and west: refused for a symmetric ship (F_x = P + cZ only).
    PoissonShip3D sym;
    sym.horizontal.e = 0.05;
    EXPECT_THROW((void)binnacle::heeling_magnet_for_course(sym, EarthField{18000, 45000}, pi / 2), DomainError);
}

TEST(Heel, VerticalForceInstrumentSetting) {
    std::mt19937_64 rng(6009);
    for (int n = 0; n < 100; ++n) {
        const auto s = random_3d(rng);
        if (std::fabs(s.field.Z) < 5000) continue;
        // The instrument reads the simulator's earth-vertical force, upright.
        for (int deg = 0; deg < 360; deg += 45) {
            const double th = deg_to_rad(deg);
            EXPECT_NEAR(binnacle::vertical_force_ratio(s.ship, s.field, th),
                        binnacle::on_magnetic_course(s.ship, s.field, th, ShipAttitude{}).vertical_force / s.field.Z,
                        1e-12);
        }
        // μ = 1 + k + R/Z is the mean of the readings on opposite headings.
        for (double th : {0.0, 0.7, 1.9}) {
            const double mean = 0.5 * (binnacle::vertical_force_ratio(s.ship, s.field, th) +
                                       binnacle::vertical_force_ratio(s.ship, s.field, th + pi));
            EXPECT_NEAR(mean, binnacle::mean_vertical_force_ratio(s.ship, s.field), 1e-12);
        }
        // The identity 1 + e = λ(1 − D).
        const auto& p = s.ship.horizontal;
        EXPECT_NEAR(binnacle::target_vertical_force_ratio(p),
                    binnacle::target_vertical_force_ratio(p.lambda(), p.coefficients(s.field).D), 1e-14);
    }
    // On a symmetric ship, setting the instrument on north to (1 + e)Z is exactly the north magnet.
    std::mt19937_64 rng2(6010);
    for (int n = 0; n < 50; ++n) {
        auto s = symmetric_ship(rng2);
        s.ship.g = 0.03;  // g is allowed: on north the reading and the error both carry gH
        const double target = binnacle::target_vertical_force_ratio(s.ship.horizontal);
        EXPECT_NEAR(binnacle::heeling_magnet_for_vfi(s.ship, s.field, 0.0, target),
                    binnacle::heeling_magnet_for_course(s.ship, s.field, 0.0), 1e-9);
    }
}

TEST(Heel, TheLambdaRuleLeavesMinusDTanDip) {
    // Setting the instrument to λ × shore (the classical rule) instead of λ(1 − D) leaves J = −D·Z/H; after
    // a D corrector (a = e) the λ rule removes heeling and pitching error together.
    std::mt19937_64 rng(6011);
    for (int n = 0; n < 50; ++n) {
        auto s = symmetric_ship(rng, 0.05);
        const auto& p = s.ship.horizontal;
        const double lambda = p.lambda(), D = p.coefficients(s.field).D;
        const double dR = (lambda - binnacle::mean_vertical_force_ratio(s.ship, s.field)) * s.field.Z;
        const auto set = binnacle::with_heeling_magnet(s.ship, dR);
        const auto j = binnacle::heeling_coefficients(set, s.field);
        EXPECT_NEAR(j.J, -D * s.field.Z / s.field.H, 1e-13);
        EXPECT_NEAR(j.J_trim, D * s.field.Z / s.field.H, 1e-13);
        const auto f = rate_fourier(Scenario3D{set, s.field});
        EXPECT_NEAR(f.c1, j.J, 0.15 * std::fabs(j.J) + 2e-3);
    }
    // a = e, b = c = d = f = g = h = 0, P = Q = 0: the λ rule zeroes the first-order heel error on N, S and
    // the trim error on E, W exactly.
    PoissonShip3D ship;
    ship.horizontal.a = ship.horizontal.e = -0.08;
    ship.k = 0.1;
    ship.R = 3000;
    const EarthField field{17000, 48000};
    const double lambda = ship.horizontal.lambda();
    const auto set = binnacle::with_heeling_magnet(
        ship, binnacle::heeling_magnet_for_vfi(ship, field, 0.0, lambda));
    for (double th : {0.0, pi}) EXPECT_NEAR(binnacle::attitude_derivatives(set, field, th).heel, 0.0, 1e-15);
    for (double th : {pi / 2, 3 * pi / 2}) EXPECT_NEAR(binnacle::attitude_derivatives(set, field, th).trim, 0.0, 1e-15);
}

TEST(Heel, TrimErrorCoefficientOnEastAndWest) {
    // Pitching: ≈ t·J_trim·sin KK on a symmetric ship, J_trim = [(a − k)Z − R]/λH.
    std::mt19937_64 rng(6012);
    for (int n = 0; n < 50; ++n) {
        auto s = symmetric_ship(rng, 0.03);
        s.ship.horizontal.P = 0;
        s.ship.horizontal.c = 0;
        const auto j = binnacle::heeling_coefficients(s.ship, s.field);
        for (double th : {pi / 2, 3 * pi / 2}) {
            const double exact = binnacle::heeling_error(s.ship, s.field, th, ShipAttitude{0, 1});
            EXPECT_NEAR(exact, deg_to_rad(1.0) * j.J_trim * std::sin(th), 0.1 * deg_to_rad(std::fabs(j.J_trim)) + 1e-6);
        }
    }
}

TEST(Heel, AMagnetSetAtOneLatitudeIsWrongAtAnother) {
    // Set at (H₁, Z₁): R + ΔR = (e − k)Z₁. At (H₂, Z₂) the exact rate on north is (e − k)(Z₂ − Z₁)/F_x,N and
    // the classical J = (e − k)(Z₂ − Z₁)/(λH₂): the induced part follows Z, the magnet does not.
    std::mt19937_64 rng(6013);
    for (int n = 0; n < 50; ++n) {
        const auto s = symmetric_ship(rng);
        const auto fixed = binnacle::with_heeling_magnet(s.ship, binnacle::heeling_magnet_for_J(s.ship, s.field));
        const auto& p = s.ship.horizontal;
        for (const EarthField f2 : {EarthField{30000, 10000}, EarthField{25000, -30000}, EarthField{12000, 58000}}) {
            const double ek = p.e - s.ship.k;
            const double J2 = binnacle::heeling_coefficients(fixed, f2).J;
            EXPECT_NEAR(J2, ek * (f2.Z - s.field.Z) / (p.lambda() * f2.H), 1e-13);
            const double FxN = (1 + p.a) * f2.H + p.c * f2.Z + p.P;
            EXPECT_NEAR(binnacle::attitude_derivatives(fixed, f2, 0.0).heel, ek * (f2.Z - s.field.Z) / FxN, 1e-13);
            // Had the magnet removed only R (ΔR = −R), J would be (e − k)Z/λH everywhere — zero only at the
            // magnetic equator, of the other sign south of it.
            const auto only_R = binnacle::with_heeling_magnet(s.ship, -s.ship.R);
            EXPECT_NEAR(binnacle::heeling_coefficients(only_R, f2).J, ek * f2.Z / (p.lambda() * f2.H), 1e-13);
        }
    }
}

TEST(Heel, RollingAverage) {
    // i(t) = i₀ sin(2πt/T): the linear term averages out; the exact mean is ¼ ∂²δ/∂i² i₀² + O(i₀⁴), the
    // amplitude |∂δ/∂i| i₀ + O(i₀³)... and the direction of the averaged field differs from the averaged
    // card angle by the rectification term.
    std::mt19937_64 rng(6014);
    int nonzero = 0;
    for (int n = 0; n < 60; ++n) {
        const auto s = random_3d(rng);
        for (double th : {0.3, 2.0, 4.4}) {
            const auto d = binnacle::attitude_derivatives(s.ship, s.field, th);
            double prev_mean = 0;
            for (double i0 : {12.0, 6.0, 3.0}) {
                const auto r = binnacle::rolling_heeling_error(s.ship, s.field, th, i0);
                const double i = deg_to_rad(i0);
                const double mean_dev = std::fabs(r.mean_error_rad - r.predicted_mean_rad);
                const double amp_dev = std::fabs(r.amplitude_rad - r.predicted_amplitude_rad);
                EXPECT_LT(mean_dev, 2.0 * i * i * i * i * (1 + std::fabs(d.heel_second)) + 1e-13) << n << " " << i0;
                EXPECT_LT(amp_dev, 3.0 * i * i * i * (1 + std::fabs(d.heel)) + 1e-13) << n << " " << i0;
                EXPECT_NEAR(r.mean_field_error_rad, r.predicted_mean_field_rad,
                            2.0 * i * i * i * i * (1 + std::fabs(d.heel_field_second)) + 1e-13);
                if (prev_mean > 1e-12) {
                    EXPECT_LT(mean_dev, 0.35 * prev_mean);  // ≈ 1/16 per halving
                }
                prev_mean = mean_dev;
                if (i0 == 6.0 && std::fabs(r.mean_error_rad) > 1e-5) ++nonzero;
            }
        }
    }
    EXPECT_GT(nonzero, 50);  // the mean is not zero in general
    // No iron: the roll changes nothing.
    const auto r0 = binnacle::rolling_heeling_error(PoissonShip3D{}, EarthField{18000, 45000}, 1.0, 20.0);
    EXPECT_NEAR(r0.mean_error_rad, 0.0, 1e-15);
    EXPECT_NEAR(r0.amplitude_rad, 0.0, 1e-15);
}

TEST(Heel, RollingExampleShip) {
    // A ship with a heeling error of about 1° per degree of heel, rolling ±15° on north.
    PoissonShip3D ship;
    ship.horizontal.a = -0.05;
    ship.horizontal.e = -0.10;
    ship.k = 0.15;
    ship.R = 4000;
    const EarthField field{18000, 45000};
    const auto j = binnacle::heeling_coefficients(ship, field);
    EXPECT_NEAR(j.J, ((-0.10 - 0.15) * 45000 - 4000) / (0.925 * 18000), 1e-12);
    EXPECT_LT(j.J, -0.9);  // ≈ −0.92°/°
    // On north a centreline-symmetric ship heeled to port is the mirror image of the ship heeled to
    // starboard: δ(−i) = −δ(i), so the roll's mean is zero exactly, however large the roll.
    const auto rn = binnacle::rolling_heeling_error(ship, field, 0.0, 15.0);
    EXPECT_GT(rad_to_deg(rn.amplitude_rad), 10.0);  // the card swings ±13° or so
    EXPECT_NEAR(rn.mean_error_rad, 0.0, 1e-15);
    EXPECT_NEAR(rn.predicted_mean_rad, 0.0, 1e-15);
    // On 045° the mirror image is another heading (315°): the mean is not zero.
    const auto r = binnacle::rolling_heeling_error(ship, field, deg_to_rad(45), 15.0);
    EXPECT_GT(rad_to_deg(r.amplitude_rad), 7.0);
    EXPECT_GT(std::fabs(rad_to_deg(r.mean_error_rad)), 0.1);
    EXPECT_NEAR(r.mean_error_rad, r.predicted_mean_rad, 0.35 * std::fabs(r.predicted_mean_rad));
    std::printf("rolling ±15° on 045°: amplitude %.3f° (predicted %.3f°), mean %.4f° (predicted %.4f°), "
                "mean-field direction %.4f° (predicted %.4f°)\n",
                rad_to_deg(r.amplitude_rad), rad_to_deg(r.predicted_amplitude_rad), rad_to_deg(r.mean_error_rad),
                rad_to_deg(r.predicted_mean_rad), rad_to_deg(r.mean_field_error_rad),
                rad_to_deg(r.predicted_mean_field_rad));
}

TEST(Heel, DegenerateInputsAreRefused) {
    const PoissonShip3D ship;
    const EarthField field{18000, 45000};
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    EXPECT_NO_THROW((void)binnacle::on_magnetic_course(ship, field, 0.0, ShipAttitude{60, 0}));
    EXPECT_NO_THROW((void)binnacle::on_magnetic_course(ship, field, 0.0, ShipAttitude{-60, 30}));
    for (const ShipAttitude a : {ShipAttitude{60.0001, 0}, ShipAttitude{-61, 0}, ShipAttitude{90, 0},
                                 ShipAttitude{0, 30.5}, ShipAttitude{0, -45}, ShipAttitude{nan, 0},
                                 ShipAttitude{0, nan}, ShipAttitude{inf, 0}}) {
        EXPECT_THROW((void)binnacle::on_magnetic_course(ship, field, 0.0, a), InputError);
        EXPECT_THROW((void)binnacle::heeling_error(ship, field, 0.0, a), InputError);
    }
    EXPECT_THROW((void)binnacle::on_magnetic_course(ship, field, nan, ShipAttitude{}), InputError);
    EXPECT_THROW((void)binnacle::on_magnetic_course(ship, EarthField{0, 45000}, 0.0, ShipAttitude{}), InputError);
    EXPECT_THROW((void)binnacle::on_magnetic_course(ship, EarthField{18000, nan}, 0.0, ShipAttitude{}), InputError);
    PoissonShip3D bad;
    bad.R = nan;
    EXPECT_THROW((void)binnacle::on_magnetic_course(bad, field, 0.0, ShipAttitude{}), InputError);
    EXPECT_THROW((void)binnacle::heeling_coefficients(bad, field), InputError);
    EXPECT_THROW((void)binnacle::vertical_force_ratio(ship, EarthField{30000, 0}, 0.0), DomainError);
    EXPECT_THROW((void)binnacle::mean_vertical_force_ratio(ship, EarthField{30000, 0}), DomainError);
    EXPECT_THROW((void)binnacle::rolling_heeling_error(ship, field, 0.0, 61.0), InputError);
    EXPECT_THROW((void)binnacle::rolling_heeling_error(ship, field, 0.0, nan), InputError);
    EXPECT_THROW((void)binnacle::rolling_heeling_error(ship, field, 0.0, 10.0, 4), InputError);
    EXPECT_THROW((void)binnacle::with_heeling_magnet(ship, nan), InputError);
    EXPECT_THROW((void)binnacle::heeling_magnet_for_vfi(ship, field, 0.0, nan), InputError);
    EXPECT_THROW((void)binnacle::heeling_magnet_for_vfi(ship, field, 0.0, -1.0), InputError);
    EXPECT_THROW((void)binnacle::heeling_error_classical(binnacle::HeelingCoefficients{}, 0.0, nan), InputError);
    // A ship whose own field cancels the Earth's horizontal field at the compass on north.
    PoissonShip3D cancel;
    cancel.horizontal.P = -18000;
    EXPECT_THROW((void)binnacle::on_magnetic_course(cancel, field, 0.0, ShipAttitude{}), DomainError);
}

}  // namespace
