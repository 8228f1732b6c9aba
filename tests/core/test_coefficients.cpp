// coefficients.hpp: units, the Fourier (approximate-model) coefficients of the exact curve and their
// inverse, and the seed's constants M, N, U, V.
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "binnacle/core/angle.hpp"
#include "binnacle/core/coefficients.hpp"
#include "binnacle/core/error.hpp"
#include "binnacle/ship/simulator.hpp"

namespace {

using binnacle::Coefficients;
using binnacle::CoefficientsDeg;
using binnacle::deg_to_rad;
using binnacle::pi;
using binnacle::rad_to_deg;

double sum_abs(const Coefficients& c) {
    double s = 0;
    for (double v : binnacle::as_array(c)) s += std::fabs(v);
    return s;
}

TEST(Coefficients, DegreesAreExactTimesOneEightyOverPi) {
    const Coefficients c{0.01, -0.2, 0.3, 1e-9, -0.05};
    const CoefficientsDeg d = binnacle::to_degrees(c);
    EXPECT_DOUBLE_EQ(d.A, 0.01 * 180 / pi);
    EXPECT_DOUBLE_EQ(d.B, -0.2 * 180 / pi);
    EXPECT_DOUBLE_EQ(d.C, 0.3 * 180 / pi);
    EXPECT_DOUBLE_EQ(d.D, 1e-9 * 180 / pi);
    EXPECT_DOUBLE_EQ(d.E, -0.05 * 180 / pi);
    const Coefficients back = binnacle::from_degrees(d);
    const auto x = binnacle::as_array(back), y = binnacle::as_array(c);
    for (std::size_t i = 0; i < 5; ++i) EXPECT_DOUBLE_EQ(x[i], y[i]);
    const CoefficientsDeg hand{1, 2, 3, 4, 5};
    EXPECT_DOUBLE_EQ(binnacle::from_degrees(hand).E, 5 * pi / 180);
    // The order of as_array is A, B, C, D, E.
    const auto arr = binnacle::as_array(hand);
    for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(arr[i], static_cast<double>(i + 1));
}

TEST(Coefficients, FromDegreesRefusesNonFinite) {
    EXPECT_THROW((void)binnacle::from_degrees({0, std::numeric_limits<double>::quiet_NaN(), 0, 0, 0}),
                 binnacle::InputError);
    EXPECT_THROW((void)binnacle::from_degrees({0, 0, 0, 0, std::numeric_limits<double>::infinity()}),
                 binnacle::InputError);
}

TEST(Coefficients, SeedConstants) {
    // M = A − E, N = 1 + D, U = A + E, V = 1 − D (the seed's eqs. (12)).
    const auto s = binnacle::seed_constants({0.01, 0.3, -0.2, 0.02, 0.005});
    EXPECT_DOUBLE_EQ(s.M, 0.005);
    EXPECT_DOUBLE_EQ(s.N, 1.02);
    EXPECT_DOUBLE_EQ(s.U, 0.015);
    EXPECT_DOUBLE_EQ(s.V, 0.98);
    const auto z = binnacle::seed_constants({});
    EXPECT_EQ(z.M, 0.0);
    EXPECT_EQ(z.N, 1.0);
    EXPECT_EQ(z.U, 0.0);
    EXPECT_EQ(z.V, 1.0);
}

TEST(Fourier, MatchesTheFourierSeriesOfTheSimulatedCurve) {
    // Independent: δ from the Poisson physics on 720 compass courses, Fourier sums typed here.
    std::mt19937_64 rng(0x5eed0801);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const binnacle::EarthField field{17000, 42000};
    for (int t = 0; t < 2; ++t) {
        binnacle::PoissonShip ship{0.1 * u(rng), 0.1 * u(rng), 0.1 * u(rng), 0.1 * u(rng), 0.1 * u(rng), 0.1 * u(rng),
                                   3000 * u(rng), 3000 * u(rng)};
        double A = 0, B = 0, C = 0, D = 0, E = 0;
        constexpr int n = 720;
        for (int i = 0; i < n; ++i) {
            const double k = 2 * pi * i / n;
            const double d = rad_to_deg(binnacle::on_compass_course(ship, field, k).deviation_rad);
            A += d;
            B += 2 * d * std::sin(k);
            C += 2 * d * std::cos(k);
            D += 2 * d * std::sin(2 * k);
            E += 2 * d * std::cos(2 * k);
        }
        const CoefficientsDeg f = binnacle::fourier_coefficients(ship.coefficients(field));
        EXPECT_NEAR(f.A, A / n, 1e-11);
        EXPECT_NEAR(f.B, B / n, 1e-11);
        EXPECT_NEAR(f.C, C / n, 1e-11);
        EXPECT_NEAR(f.D, D / n, 1e-11);
        EXPECT_NEAR(f.E, E / n, 1e-11);
    }
}

TEST(Fourier, ClosedFormsOfTheSimplestCurves) {
    // A only: δ = atan A on every course.
    const CoefficientsDeg a = binnacle::fourier_coefficients({0.1, 0, 0, 0, 0});
    EXPECT_NEAR(a.A, rad_to_deg(std::atan(0.1)), 1e-12);
    for (double v : {a.B, a.C, a.D, a.E}) EXPECT_NEAR(v, 0.0, 1e-12);
    // B only: δ = asin(B sin KK), whose first sine coefficient is 2⟨asin(B sin x) sin x⟩ =
    // 4[E(B) − (1 − B²)K(B)]/(πB) with the complete elliptic integrals (integrate by parts); = B + B³/8 + …
    for (double B : {0.05, 0.3, 0.6}) {
        const CoefficientsDeg b = binnacle::fourier_coefficients({0, B, 0, 0, 0});
        const double exact = 4 * (std::comp_ellint_2(B) - (1 - B * B) * std::comp_ellint_1(B)) / (pi * B);
        EXPECT_NEAR(b.B, rad_to_deg(exact), 1e-10) << B;
        EXPECT_NEAR(exact, B + B * B * B / 8, B * B * B * B * B) << B;
        for (double v : {b.A, b.C, b.D, b.E}) EXPECT_NEAR(v, 0.0, 1e-12) << B;
    }
}

TEST(Fourier, TinyShipsAgreeWithExactTimesOneEightyOverPiToSecondOrder) {
    // δ = A + B sin KK + … + O(c²): the difference is second order, |F − c·180/π| ≤ 0.25 S² rad
    // (S = Σ|c|; 0.17 S² seen), and halving the coefficients quarters it.
    std::mt19937_64 rng(0x5eed0802);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    double ratio_sum = 0, largest_relative = 0;
    int ratios = 0;
    for (int t = 0; t < 50; ++t) {
        const double scale = 1e-3;
        const Coefficients c{scale * u(rng), scale * u(rng), scale * u(rng), scale * u(rng), scale * u(rng)};
        const Coefficients half{c.A / 2, c.B / 2, c.C / 2, c.D / 2, c.E / 2};
        const auto f = binnacle::as_array(binnacle::fourier_coefficients(c));
        const auto fh = binnacle::as_array(binnacle::fourier_coefficients(half));
        const auto x = binnacle::as_array(c);
        const double S = sum_abs(c);
        double err = 0, err_half = 0;
        for (std::size_t i = 0; i < 5; ++i) {
            err = std::max(err, std::fabs(deg_to_rad(f[i]) - x[i]));
            err_half = std::max(err_half, std::fabs(deg_to_rad(fh[i]) - x[i] / 2));
        }
        EXPECT_LE(err, 0.25 * S * S);
        largest_relative = std::max(largest_relative, err / (S * S));
        ratio_sum += err_half / err;
        ++ratios;
    }
    EXPECT_NEAR(ratio_sum / ratios, 0.25, 0.03);
    EXPECT_GT(largest_relative, 0.05);  // the second-order difference is really there
}

TEST(Fourier, UnphysicalShipIsADomainError) {
    EXPECT_THROW((void)binnacle::fourier_coefficients({0, 1.5, 0, 0, 0}), binnacle::DomainError);
}

TEST(ExactFromApproximate, ExactWhereTheApproximateCurveIsAnExactCurve) {
    // A constant deviation α is the exact curve of A = tan α alone.
    const CoefficientsDeg approx{4.0, 0, 0, 0, 0};
    const Coefficients c = binnacle::exact_from_approximate(approx);
    EXPECT_NEAR(c.A, std::tan(deg_to_rad(4.0)), 1e-14);
    for (double v : {c.B, c.C, c.D, c.E}) EXPECT_NEAR(v, 0.0, 1e-14);
    EXPECT_EQ(binnacle::exact_from_approximate({}), Coefficients{});
}

TEST(ExactFromApproximate, RoundTripWithFourierIsABestFitNotAnInverse) {
    // exact_from_approximate(fourier_coefficients(c)) drops the harmonics 3KK, 4KK, … of the exact curve,
    // so it returns c only up to third order: max error ≈ 0.1–0.16·S³ (S = Σ|c|, measured). The 1e-6 the
    // round trip is quoted to therefore holds for moderate ships, every coefficient within 0.5°
    // (S ≤ 2.5°: ≤ 7.4e-7 seen); with coefficients of 3° it is ~2e-4.
    std::mt19937_64 rng(0x5eed0803);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int t = 0; t < 50; ++t) {
        const double half_degree = deg_to_rad(0.5);
        const Coefficients c{half_degree * u(rng), half_degree * u(rng), half_degree * u(rng), half_degree * u(rng),
                             half_degree * u(rng)};
        const auto back = binnacle::as_array(binnacle::exact_from_approximate(binnacle::fourier_coefficients(c)));
        const auto x = binnacle::as_array(c);
        for (std::size_t i = 0; i < 5; ++i) EXPECT_NEAR(back[i], x[i], 1e-6) << t << " " << i;
    }
    for (int t = 0; t < 30; ++t) {
        const double three = deg_to_rad(3.0);
        const Coefficients c{three * u(rng), three * u(rng), three * u(rng), three * u(rng), three * u(rng)};
        const double S = sum_abs(c);
        const auto back = binnacle::as_array(binnacle::exact_from_approximate(binnacle::fourier_coefficients(c)));
        const auto x = binnacle::as_array(c);
        for (std::size_t i = 0; i < 5; ++i) EXPECT_NEAR(back[i], x[i], 0.25 * S * S * S) << t << " " << i;
    }
}

}  // namespace
