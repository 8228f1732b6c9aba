// Issue 6, item 7: simulated adjustments end to end. A ship with large uncorrected coefficients (|B|, |C|
// 10–20°, D 4–6°, a heeling error of about 1° per degree of heel), Airy's method guided by the session,
// every instruction carried out by a simulated adjuster who moves physical correctors (magnet fields,
// spheres with their mutual induction and their effect on λ, k; the heeling magnet) and who reads and
// sets the card with random errors. The referee is the corrected ship's exact physics.
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "binnacle/ship/adjustment.hpp"
#include "binnacle/core/angle.hpp"
#include "binnacle/ship/heel.hpp"
#include "binnacle/simulation/simulated_adjuster.hpp"
#include "binnacle/core/table.hpp"
#include "test_scale.hpp"

namespace binnacle {
namespace {

struct Case {
    PoissonShip3D ship;
    EarthField field;
};

/// A merchant ship before adjustment: λ ≈ 0.85–0.95, D = 4–6° (or negative when asked), A and E within
/// ±0.8°, |B| and |C| 10–20° of either sign, c and f up to ±0.03, J ≈ ±1°/° of heel.
Case large_ship(std::mt19937_64& rng, bool negative_d = false) {
    std::uniform_real_distribution<double> u(-1, 1), u01(0, 1);
    Case c;
    c.field = {15000 + 8000 * u01(rng), 30000 + 25000 * u01(rng)};
    const double lambda = 0.9 + 0.05 * u(rng);
    const double D = deg_to_rad((negative_d ? -1 : 1) * (4 + 2 * u01(rng)));
    const double A = deg_to_rad(0.8 * u(rng)), E = deg_to_rad(0.8 * u(rng));
    PoissonShip& s = c.ship.horizontal;
    // a + e = 2(λ − 1), a − e = 2λD, d − b = 2λA, d + b = 2λE (docs/model.md §2).
    s.a = (lambda - 1) + lambda * D;
    s.e = (lambda - 1) - lambda * D;
    s.d = lambda * (A + E);
    s.b = lambda * (E - A);
    s.c = 0.03 * u(rng);
    s.f = 0.03 * u(rng);
    auto big = [&] { return deg_to_rad((10 + 10 * u01(rng)) * (u(rng) < 0 ? -1 : 1)); };
    s.P = lambda * c.field.H * big() - s.c * c.field.Z;
    s.Q = lambda * c.field.H * big() - s.f * c.field.Z;
    c.ship.g = 0.01 * u(rng);
    c.ship.h = 0.01 * u(rng);
    c.ship.k = -0.15 + 0.05 * u(rng);
    const double J = (u(rng) < 0 ? -1 : 1) * (0.8 + 0.4 * u01(rng));  // degrees per degree of heel
    c.ship.R = (s.e - c.ship.k) * c.field.Z - J * lambda * c.field.H;
    return c;
}

double largest_abs(const Coefficients& c) { return std::fabs(largest_deviation(c).deviation_deg); }

const std::vector<CardinalPoint> airy{CardinalPoint::N, CardinalPoint::E, CardinalPoint::S,
                                      CardinalPoint::W, CardinalPoint::NE, CardinalPoint::SE};

TEST(SimulatedAdjustment, TheShipsAreAsLargeAsTheIssueAsks) {
    std::mt19937_64 rng(1);
    for (int i = 0; i < 50; ++i) {
        const Case c = large_ship(rng);
        const CoefficientsDeg k = to_degrees(c.ship.horizontal.coefficients(c.field));
        EXPECT_GE(std::fabs(k.B), 9.9);
        EXPECT_LE(std::fabs(k.B), 20.1);
        EXPECT_GE(std::fabs(k.C), 9.9);
        EXPECT_LE(std::fabs(k.C), 20.1);
        EXPECT_NEAR(k.D, 5, 1.1);
        EXPECT_NEAR(std::fabs(heeling_coefficients(c.ship, c.field).J), 1.0, 0.21);
    }
}

TEST(SimulatedAdjustment, AnIdealAdjusterLeavesOnlyAAndE) {
    // No reading or setting error, λ known: after N E S W NE SE and the instrument, B, C and D are gone to
    // second order (the spheres' rescaling of B and C, the cross-talk of the exact model), and J with them.
    std::mt19937_64 rng(2);
    SimulatedAdjusterOptions ideal;
    ideal.reading_sd_deg = ideal.setting_sd_deg = ideal.vfi_sd = 0;
    for (int i = 0; i < testing_scale::trials(30, 6); ++i) {
        const Case c = large_ship(rng);
        AdjustOptions o;
        o.lambda = c.ship.horizontal.lambda();
        o.sigma_deg = 0.05;
        const SimulatedAdjustment r = simulate_adjustment(c.ship, c.field, o, airy, ideal, true);
        const CoefficientsDeg after = to_degrees(r.true_after), before = to_degrees(r.true_before);
        EXPECT_LT(std::fabs(after.B), 0.25) << i;
        EXPECT_LT(std::fabs(after.C), 0.25) << i;
        EXPECT_LT(std::fabs(after.D), 0.25) << i;
        // A and E stay (the spheres rescale them by λ/λ').
        EXPECT_NEAR(after.A, before.A, 0.1) << i;
        EXPECT_NEAR(after.E, before.E, 0.1) << i;
        EXPECT_LT(std::fabs(r.true_J_after), 0.05) << i;  // from ≈ 1°/° to < 0.05°/°
        // The session knows what it did: its estimate is the truth (the readings were exact) to the
        // session's model of the spheres (Δλ = ∓Δ(λD)/3, without the pair's mutual induction): a few
        // hundredths of a degree.
        const CoefficientsDeg est = r.report.estimate.coefficients;
        EXPECT_NEAR(est.B, after.B, 0.05) << i;
        EXPECT_NEAR(est.C, after.C, 0.05) << i;
        EXPECT_NEAR(est.D, after.D, 0.05) << i;
        EXPECT_NEAR(est.A, after.A, 0.05) << i;
        EXPECT_NEAR(est.E, after.E, 0.05) << i;
        EXPECT_FALSE(r.report.check_swing_needed) << r.report.reasons.front();
    }
}

TEST(SimulatedAdjustment, WithNoiseTheResidualsAreWithinTheRegistersLimit) {
    // Readings ±0.3°, settings ±0.15°, the instrument ±0.5 %, λ known to 3 %: every ship ends within 3°,
    // and within a degree or so of what the ideal adjuster leaves on the same ship.
    std::mt19937_64 rng(3);
    SimulatedAdjusterOptions noisy, ideal;
    noisy.reading_sd_deg = 0.3;
    noisy.setting_sd_deg = 0.15;
    noisy.vfi_sd = 0.005;
    ideal.reading_sd_deg = ideal.setting_sd_deg = ideal.vfi_sd = 0;
    double worst = 0, worst_excess = 0;
    for (int i = 0; i < testing_scale::trials(60, 10); ++i) {
        const Case c = large_ship(rng, i % 10 == 9);
        AdjustOptions o;
        o.lambda = c.ship.horizontal.lambda() * (1 + 0.03 * ((i % 3) - 1));
        o.sigma_deg = 0.35;
        noisy.seed = static_cast<std::uint64_t>(100 + i);
        const SimulatedAdjustment r = simulate_adjustment(c.ship, c.field, o, airy, noisy, true);
        const SimulatedAdjustment best = simulate_adjustment(c.ship, c.field, o, airy, ideal, true);
        const double left = largest_abs(r.true_after), ideal_left = largest_abs(best.true_after);
        worst = std::max(worst, left);
        worst_excess = std::max(worst_excess, left - ideal_left);
        EXPECT_LT(left, 3.0) << i;
        EXPECT_LT(left - ideal_left, 1.2) << i;
        EXPECT_GT(largest_abs(r.true_before), 14.0) << i;
        // The heeling magnet's target λ'(1 − D') carries λ's error: ΔJ ≈ (Δλ/λ)·Z/H (heel.hpp), here up to
        // 3 %·Z/H, plus the instrument's and D's errors.
        const double lambda_error = std::fabs(o.lambda.value() / c.ship.horizontal.lambda() - 1);
        EXPECT_LT(std::fabs(r.true_J_after), lambda_error * c.field.Z / c.field.H + 0.07) << i;
    }
    RecordProperty("worst_residual_deg", std::to_string(worst));
    RecordProperty("worst_excess_over_ideal_deg", std::to_string(worst_excess));
}

TEST(SimulatedAdjustment, ASecondRoundFromTheEstimateRepairsAHurriedFirst) {
    // A first round hurried while the ship yawed (the card brought to the reading within ±1°), then a
    // careful second N E S W NE from the session's estimate: the residual B, C, D shrink. (At the same
    // care a second round cannot do better than the first: each move adds its setting error again.)
    std::mt19937_64 rng(4);
    SimulatedAdjusterOptions rough;
    rough.reading_sd_deg = 0.3;
    rough.setting_sd_deg = 1.0;
    double sum1 = 0, sum2 = 0;
    const int n = testing_scale::trials(30, 8);
    auto bcd = [](const Coefficients& k) { return rad_to_deg(std::hypot(k.B, k.C, k.D)); };
    for (int i = 0; i < n; ++i) {
        const Case c = large_ship(rng);
        AdjustOptions o;
        o.lambda = c.ship.horizontal.lambda();
        o.sigma_deg = 0.35;
        o.prior_sd = {2, 20, 20, 8, 2};
        rough.seed = static_cast<std::uint64_t>(500 + i);
        std::vector<CardinalPoint> two = airy;
        for (CardinalPoint p : {CardinalPoint::N, CardinalPoint::E, CardinalPoint::S, CardinalPoint::W, CardinalPoint::NE})
            two.push_back(p);
        SimulatedAdjuster adjuster(c.ship, c.field, rough);
        AirySession session(o, two);
        std::vector<AdjustInstruction> steps;
        for (std::size_t k = 0; k < two.size(); ++k) {
            if (k == airy.size()) {
                sum1 += bcd(adjuster.coefficients());
                adjuster.set_errors(0.3, 0.15);
            }
            const AdjustInstruction ins = session.add(adjuster.read(two[k]));
            adjuster.carry_out(ins);
            steps.push_back(ins);
        }
        sum2 += bcd(adjuster.coefficients());
        EXPECT_EQ(steps[7].removal, Removal::estimate);
    }
    EXPECT_LT(sum2, 0.7 * sum1) << "mean |B,C,D| after the hurried round " << sum1 / n << "°, after the second "
                                << sum2 / n << "°";
}

TEST(SimulatedAdjustment, TheStatedStandardErrorsHold) {
    // Monte Carlo over ships and noise: the session's estimate of the final B, C, D and of the largest
    // residual, against the truth, in units of its own standard error. About 95 % within 2 SE.
    std::mt19937_64 rng(6);
    SimulatedAdjusterOptions noisy;
    noisy.reading_sd_deg = 0.3;
    noisy.setting_sd_deg = 0.0;  // the session's σ covers the reading; the setting error is its τ prior
    int within = 0, within1 = 0, total = 0;
    for (int i = 0; i < testing_scale::trials(150, 40); ++i) {
        const Case c = large_ship(rng);
        AdjustOptions o;
        o.lambda = c.ship.horizontal.lambda();
        o.sigma_deg = 0.3;
        noisy.setting_sd_deg = 0.3;
        noisy.seed = static_cast<std::uint64_t>(900 + i);
        const SimulatedAdjustment r = simulate_adjustment(c.ship, c.field, o, airy, noisy, false);
        const CoefficientsDeg t = to_degrees(r.true_after), e = r.report.estimate.coefficients,
                              se = r.report.estimate.std_error;
        for (auto [est, truth, s] : {std::tuple{e.B, t.B, se.B}, std::tuple{e.C, t.C, se.C}, std::tuple{e.D, t.D, se.D}}) {
            ++total;
            if (std::fabs(est - truth) <= 2 * s) ++within;
            if (std::fabs(est - truth) <= s) ++within1;
        }
    }
    const double rate = static_cast<double>(within) / total, rate1 = static_cast<double>(within1) / total;
    // Too small standard errors: 95 % expected within 2 SE, at least 90 % of 450 samples, 85 % of the 120
    // of a sanitizer build.
    EXPECT_GT(rate, testing_scale::reduced ? 0.85 : 0.90) << rate;
    // Too large standard errors. Within 2 SE at most 99 % of 450; of 120, 3 binomial SD above 95 % is past
    // 100 %, so a sanitizer build has no upper bound on the 2-SE rate.
    if (!testing_scale::reduced) {
        EXPECT_LT(rate, 0.99) << rate;
    }
    // Within 1 SE (68.3 % expected) at most 3 binomial SD above: 0.749 of 450, 0.810 of 120. Measured
    // with these ships: 0.724 of 450, 0.675 of 120. SEs 1.2 times too large give 0.791 of 450, 1.5 times
    // 0.825 of 120.
    const double upper_1se = 0.6827 + 3 * std::sqrt(0.6827 * 0.3173 / total);
    EXPECT_LE(rate1, upper_1se) << "within 1 SE: the standard errors are too large";
}

TEST(SimulatedAdjustment, ASlippedCorrectorIsCaught) {
    // The B magnets slip by 3° between W and NE: the readings no longer fit, and the end says so.
    std::mt19937_64 rng(7);
    const Case c = large_ship(rng);
    SimulatedAdjusterOptions exact;
    exact.reading_sd_deg = 0.05;
    exact.setting_sd_deg = 0.0;
    SimulatedAdjuster adjuster(c.ship, c.field, exact);
    AdjustOptions o;
    o.sigma_deg = 0.1;
    AirySession s(o);
    for (CardinalPoint p : airy) {
        if (p == CardinalPoint::NE) {
            AdjustInstruction slip;
            slip.corrector = AdjustCorrector::b_magnets;
            slip.reading.point = CardinalPoint::E;
            slip.target_deviation_deg = 3.0;
            adjuster.carry_out(slip);
        }
        adjuster.carry_out(s.add(adjuster.read(p)));
    }
    for (CardinalPoint p : {CardinalPoint::E, CardinalPoint::W}) s.add(parse_adjust_line(adjuster.read(p).text + " check"));
    const AdjustReport rep = s.report();
    EXPECT_TRUE(rep.check_swing_needed);
    bool disagree = false;
    for (const auto& why : rep.reasons) disagree = disagree || why.find("disagree") != std::string::npos;
    EXPECT_TRUE(disagree);
}

}  // namespace
}  // namespace binnacle
