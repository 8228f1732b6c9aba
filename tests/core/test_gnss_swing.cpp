// The velocity-circle swing (core/gnss_swing.hpp) against the Poisson simulator: ships steered on compass
// courses in a current, their GNSS velocity sampled with noise and yaw (simulation/gnss_legs.hpp).
#include <array>
#include <cmath>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "binnacle/core/analysis.hpp"
#include "binnacle/core/angle.hpp"
#include "binnacle/core/error.hpp"
#include "binnacle/core/gnss_swing.hpp"
#include "binnacle/simulation/gnss_legs.hpp"

namespace gnss_swing_test {

using namespace binnacle;

std::vector<GnssLeg> legs_of(const std::vector<SimulatedGnssLeg>& sim) {
    std::vector<GnssLeg> out;
    for (const auto& s : sim) out.push_back(s.leg);
    return out;
}

GnssSwingScenario example() {
    GnssSwingScenario s;
    s.ship = PoissonShip{0.05, -0.01, 0.02, 0.03, -0.04, 0.01, 2500, -1800};
    s.variation_deg = 4.5;
    s.speed_kn = 6.0;
    s.current_set_deg = 70;
    s.current_drift_kn = 0.8;
    return s;
}

double deg(double rad) { return rad_to_deg(rad); }

TEST(GnssSwing, WithoutNoiseItRecoversTheShipAndTheCurrentExactly) {
    GnssSwingScenario s = example();
    s.velocity_noise_kn = 0;
    s.yaw_amplitude_deg = 0;
    s.speed_sd_kn = 0;
    s.compass_sd_deg = 0;
    const auto sim = simulate_gnss_legs(s);
    GnssSwingOptions o;
    o.variation_deg = s.variation_deg;
    const GnssSwing r = gnss_swing(legs_of(sim), o);
    const Coefficients truth = s.ship.coefficients(s.field);
    EXPECT_NEAR(deg(r.swing.coefficients.A), deg(truth.A), 1e-7);
    EXPECT_NEAR(deg(r.swing.coefficients.B), deg(truth.B), 1e-7);
    EXPECT_NEAR(deg(r.swing.coefficients.C), deg(truth.C), 1e-7);
    EXPECT_NEAR(deg(r.swing.coefficients.D), deg(truth.D), 1e-7);
    EXPECT_NEAR(deg(r.swing.coefficients.E), deg(truth.E), 1e-7);
    EXPECT_NEAR(r.current.set_deg, 70.0, 1e-6);
    EXPECT_NEAR(r.current.drift_kn, 0.8, 1e-8);
    EXPECT_NEAR(r.speed_kn, 6.0, 1e-8);
    for (std::size_t i = 0; i < sim.size(); ++i) {
        EXPECT_NEAR(r.legs[i].deviation_deg, sim[i].deviation_deg, 1e-7);
        EXPECT_NEAR(r.legs[i].true_heading_deg, sim[i].true_heading_deg, 1e-7);
    }
}

}  // namespace gnss_swing_test

namespace gnss_swing_test {

/// |estimate − truth| ≤ 3 standard errors + 0.1° for each of A…E (degrees): the bound.
void expect_coefficients_within(const GnssSwing& r, const Coefficients& truth, const std::string& what) {
    ASSERT_TRUE(r.swing.std_errors.has_value()) << what;
    const auto est = as_array(r.swing.coefficients), tru = as_array(truth), se = as_array(*r.swing.std_errors);
    for (int k = 0; k < 5; ++k)
        EXPECT_LE(std::fabs(deg(est[k] - tru[k])), 3.0 * deg(se[k]) + 0.1)
            << what << ": " << "ABCDE"[k] << " " << deg(est[k]) << " against " << deg(tru[k]) << " ± " << deg(se[k]);
}

PoissonShip random_ship(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> soft(-0.06, 0.06), hard(-3500.0, 3500.0);
    return PoissonShip{soft(rng), soft(rng), soft(rng), soft(rng), soft(rng), soft(rng), hard(rng), hard(rng)};
}

TEST(GnssSwing, RandomShipsInCurrentsUpToFortyPercentOfTheSpeed) {
    std::mt19937_64 rng(20261222);
    std::uniform_real_distribution<double> speed(4.0, 12.0), share(0.0, 0.4), set(0.0, 360.0), var(-20.0, 20.0);
    for (int t = 0; t < 24; ++t) {
        GnssSwingScenario s;
        s.ship = random_ship(rng);
        s.variation_deg = var(rng);
        s.speed_kn = speed(rng);
        s.current_drift_kn = share(rng) * s.speed_kn;
        s.current_set_deg = set(rng);
        s.speed_sd_kn = 0.03;
        s.compass_sd_deg = 0.2;
        s.seed = 100 + static_cast<std::uint64_t>(t);
        if (t % 3 == 0) s.compass_courses_deg = {0, 30, 60, 90, 120, 150, 180, 210, 240, 270, 300, 330};
        const auto sim = simulate_gnss_legs(s);
        GnssSwingOptions o;
        o.variation_deg = s.variation_deg;
        const GnssSwing r = gnss_swing(legs_of(sim), o);
        const std::string what = fmt::format("trial {} (V {:.1f} kn, current {:.2f} kn to {:.0f}°)", t, s.speed_kn,
                                             s.current_drift_kn, s.current_set_deg);
        expect_coefficients_within(r, s.ship.coefficients(s.field), what);
        const double ce = s.current_drift_kn * std::sin(deg_to_rad(s.current_set_deg));
        const double cn = s.current_drift_kn * std::cos(deg_to_rad(s.current_set_deg));
        EXPECT_LE(std::fabs(r.current.east_kn - ce), 3.0 * *r.current.east_sd_kn) << what;
        EXPECT_LE(std::fabs(r.current.north_kn - cn), 3.0 * *r.current.north_sd_kn) << what;
        EXPECT_LE(std::fabs(r.speed_kn - s.speed_kn), 3.0 * *r.speed_sd_kn + 0.01) << what;  // yaw shortens V a little
    }
}

TEST(GnssSwing, StatedStandardErrorsCoverTheTruthAtTheRateTheyClaim) {
    // 8 legs: 16 equations, 8 unknowns. The standard errors are the stated errors' times max(1, s), s² the
    // χ² over its 8 degrees of freedom: with the errors stated right, (x̂ − x)/se is normal over max(1, s),
    // s² ~ χ²₈/8, so |z| ≤ 1 with probability 0.7172 and |z| ≤ 2 with 0.9650 (∫ erf(k·max(1, √(x/8))/√2)
    // against the χ²₈ density x³e^(−x/2)/96, integrated numerically; the plain normal's are 0.6827, 0.9545).
    GnssSwingScenario s = example();
    s.speed_sd_kn = 0.05;     // the errors the options state by default, so that the stated errors are right
    s.compass_sd_deg = 0.3;
    s.yaw_amplitude_deg = 0;  // a periodic yaw averages out better than its samples' sd/√n says
    s.samples_per_leg = 60;
    const Coefficients truth = s.ship.coefficients(s.field);
    const double ce = 0.8 * std::sin(deg_to_rad(70.0)), cn = 0.8 * std::cos(deg_to_rad(70.0));
    constexpr int trials = 400;
    std::array<int, 7> one{}, two{};
    for (int t = 0; t < trials; ++t) {
        s.seed = 5000 + static_cast<std::uint64_t>(t);
        GnssSwingOptions o;
        o.variation_deg = s.variation_deg;
        const GnssSwing r = gnss_swing(legs_of(simulate_gnss_legs(s)), o);
        const auto est = as_array(r.swing.coefficients), tru = as_array(truth), se = as_array(*r.swing.std_errors);
        std::array<double, 7> z{};
        for (int k = 0; k < 5; ++k) z[k] = (est[k] - tru[k]) / se[k];
        z[5] = (r.current.east_kn - ce) / *r.current.east_sd_kn;
        z[6] = (r.current.north_kn - cn) / *r.current.north_sd_kn;
        for (int k = 0; k < 7; ++k) {
            one[k] += std::fabs(z[k]) <= 1.0;
            two[k] += std::fabs(z[k]) <= 2.0;
        }
    }
    // Binomial sd of a rate near 0.72 in 400 trials: 0.022; near 0.965: 0.009. Bounds at about 3 of them.
    for (int k = 0; k < 7; ++k) {
        const char* name[] = {"A", "B", "C", "D", "E", "current east", "current north"};
        EXPECT_NEAR(one[k] / double(trials), 0.7172, 0.067) << name[k];
        EXPECT_NEAR(two[k] / double(trials), 0.9650, 0.028) << name[k];
    }
}

TEST(GnssSwing, MonteCarloSpreadsAgreeWithTheFirstOrderStandardErrors) {
    GnssSwingScenario s = example();
    s.speed_sd_kn = 0.05;
    s.compass_sd_deg = 0.3;
    GnssSwingOptions o;
    o.variation_deg = s.variation_deg;
    const auto legs = legs_of(simulate_gnss_legs(s));
    const GnssSwing r = gnss_swing(legs, o);
    const GnssSwingMonteCarlo mc = gnss_swing_monte_carlo(legs, o, r, 400, 7);
    EXPECT_EQ(mc.failed, 0);
    const auto first = as_array(to_degrees(*r.swing.std_errors));
    const auto spread = as_array(mc.coefficients_sd);
    for (int k = 0; k < 5; ++k) EXPECT_NEAR(spread[k] / first[k], 1.0, 0.15) << "ABCDE"[k];
    EXPECT_NEAR(mc.east_sd_kn / *r.current.east_sd_kn, 1.0, 0.15);
    EXPECT_NEAR(mc.north_sd_kn / *r.current.north_sd_kn, 1.0, 0.15);
    EXPECT_NEAR(mc.speed_sd_kn / *r.speed_sd_kn, 1.0, 0.15);
}

TEST(GnssSwing, CogTakenForTheHeadingIsFarOffWhereTheCircleIsRight) {
    // The trial: 8 compass courses at 6 kn in a 0.8 kn current. The drift angle is a first harmonic
    // of the heading: COG as the heading puts it into B and C.
    GnssSwingScenario s = example();
    const auto sim = simulate_gnss_legs(s);
    std::vector<Observation> cog_swing;
    for (const auto& l : sim) {
        Observation ob;
        ob.compass_course_deg = l.leg.compass_course_deg;
        ob.deviation_deg = wrap_180(l.leg.cog_deg - s.variation_deg - l.leg.compass_course_deg);
        cog_swing.push_back(ob);
    }
    const CoefficientsDeg truth = to_degrees(s.ship.coefficients(s.field));
    const CoefficientsDeg by_cog = to_degrees(analyze_swing(cog_swing).coefficients);
    GnssSwingOptions o;
    o.variation_deg = s.variation_deg;
    const CoefficientsDeg by_circle = to_degrees(gnss_swing(legs_of(sim), o).swing.coefficients);
    const double cog_error = std::hypot(by_cog.B - truth.B, by_cog.C - truth.C);
    const double circle_error = std::hypot(by_circle.B - truth.B, by_circle.C - truth.C);
    EXPECT_GT(cog_error, 5.0);  // a 0.8 kn current at 6 kn: asin(0.8/6) = 7.7° of drift at most
    EXPECT_LT(circle_error, 0.3);
}

TEST(GnssSwing, AReferenceThatAgreesIsAcceptedAndOneThatDoesNotIsFlagged) {
    GnssSwingScenario s = example();
    const auto sim = simulate_gnss_legs(s);
    GnssSwingOptions o;
    o.variation_deg = s.variation_deg;
    const GnssSwing plain = gnss_swing(legs_of(sim), o);
    o.reference = GnssReference{45.0, sim[1].deviation_deg, 0.2};  // the truth on 045, to 0.2°
    const GnssSwing with = gnss_swing(legs_of(sim), o);
    ASSERT_TRUE(with.reference_check.has_value());
    EXPECT_LT(std::fabs(with.reference_check->z), 3.0);
    EXPECT_EQ(with.equations, plain.equations + 1);
    for (const auto& w : with.warnings) EXPECT_EQ(w.find("reference"), std::string::npos) << w;
    o.reference = GnssReference{45.0, sim[1].deviation_deg + 3.0, 0.2};
    const GnssSwing wrong = gnss_swing(legs_of(sim), o);
    EXPECT_GT(std::fabs(wrong.reference_check->z), 3.0);
    EXPECT_NEAR(wrong.reference_check->difference_deg, 3.0, 0.5);
    bool warned = false;
    for (const auto& w : wrong.warnings) warned |= w.find("the reference") != std::string::npos;
    EXPECT_TRUE(warned);
}

TEST(GnssSwing, ASpeedThatChangesWithTheHeadingGoesIntoTheCurrentAndBUnseen) {
    // docs/gnss-swing.md: V(ψ) = V + a·cos(ψ − t) is, along the heading, the same as a current a·u(t) more,
    // and that current's part across the heading is a first harmonic the fit puts into B and C:
    // the heading wrong by (a/V)·sin(ψ − t): ΔB ≈ (a/V) cos t, ΔC ≈ −(a/V) sin t radians. With t = 0°: the
    // current 0.1 kn further north, B +0.95°.
    GnssSwingScenario s = example();
    s.velocity_noise_kn = 0;
    s.yaw_amplitude_deg = 0;
    s.speed_sd_kn = 0;
    s.compass_sd_deg = 0;
    s.speed_harmonic_kn = 0.1;
    s.speed_harmonic_toward_deg = 0.0;
    GnssSwingOptions o;
    o.variation_deg = s.variation_deg;
    const GnssSwing r = gnss_swing(legs_of(simulate_gnss_legs(s)), o);
    const CoefficientsDeg truth = to_degrees(s.ship.coefficients(s.field));
    const CoefficientsDeg got = to_degrees(r.swing.coefficients);
    EXPECT_NEAR(r.current.north_kn - 0.8 * std::cos(deg_to_rad(70.0)), 0.1, 0.01);
    // The harmonic is of the true heading ψ = KK + δ + var, not of KK: with var 4.5° and this ship's δ the
    // bias turns by about 6° from B towards C, its size a/V = 0.95° unchanged.
    EXPECT_NEAR(std::hypot(got.B - truth.B, got.C - truth.C), rad_to_deg(0.1 / 6.0), 0.05);
    EXPECT_NEAR(got.B - truth.B, rad_to_deg(0.1 / 6.0), 0.1);
    EXPECT_LT(std::fabs(got.C - truth.C), 0.15);
    // And the residuals do not show it (only its second-order part is left).
    ASSERT_TRUE(r.scatter_ratio.has_value());
    EXPECT_LT(*r.scatter_ratio, 0.05);  // of the 1 that the stated errors (0.05 kn, 0.3°) would give
}

TEST(GnssSwing, LeewayIsAFirstHarmonicOfTheHeadingAndGoesIntoBAndC) {
    // Leeway α(ψ) = α₀ sin(w − ψ) to port: the track is ψ − α(ψ). With the wind from 090°, α = α₀ cos ψ and the
    // swing's C comes out α₀ lower (B unchanged) to first order.
    GnssSwingScenario s = example();
    s.velocity_noise_kn = 0;
    s.yaw_amplitude_deg = 0;
    s.speed_sd_kn = 0;
    s.compass_sd_deg = 0;
    s.leeway_deg = 1.0;
    s.wind_from_deg = 90.0;
    GnssSwingOptions o;
    o.variation_deg = s.variation_deg;
    const CoefficientsDeg got = to_degrees(gnss_swing(legs_of(simulate_gnss_legs(s)), o).swing.coefficients);
    const CoefficientsDeg truth = to_degrees(s.ship.coefficients(s.field));
    EXPECT_NEAR(got.C - truth.C, -1.0, 0.1);
    EXPECT_NEAR(got.B - truth.B, 0.0, 0.1);
}

TEST(GnssSwing, ACourseSteeredAgainAtTheEndShowsACurrentThatChanged) {
    GnssSwingScenario s = example();
    s.compass_courses_deg = {0, 45, 90, 135, 180, 225, 270, 315, 0};
    s.current_change_east_kn = 0.3;
    GnssSwingOptions o;
    o.variation_deg = s.variation_deg;
    const GnssSwing r = gnss_swing(legs_of(simulate_gnss_legs(s)), o);
    bool warned = false;
    for (const auto& w : r.warnings) warned |= w.find("legs 1 and 9 steered the same compass course") != std::string::npos;
    EXPECT_TRUE(warned);
    s.current_change_east_kn = 0;
    const GnssSwing steady = gnss_swing(legs_of(simulate_gnss_legs(s)), o);
    for (const auto& w : steady.warnings) EXPECT_EQ(w.find("same compass course"), std::string::npos) << w;
}

TEST(GnssSwing, ACurrentOverHalfTheSpeedAndASlowLegAreSaid) {
    GnssSwingScenario s = example();
    s.speed_kn = 4.0;
    s.current_drift_kn = 3.3;  // against it the ship makes 0.7 kn over the ground
    s.current_set_deg = 180.0;
    GnssSwingOptions o;
    o.variation_deg = s.variation_deg;
    const GnssSwing r = gnss_swing(legs_of(simulate_gnss_legs(s)), o);
    bool half = false, slow = false;
    for (const auto& w : r.warnings) {
        half |= w.find("more than half the speed") != std::string::npos;
        slow |= w.find("slow over the ground") != std::string::npos;
    }
    EXPECT_TRUE(half);
    EXPECT_TRUE(slow);
    expect_coefficients_within(r, s.ship.coefficients(s.field), "a 3.3 kn current at 4 kn");
}

TEST(GnssSwing, ASetNearNorthIsNotSpreadRoundTheCompass) {
    GnssSwingScenario s = example();
    s.current_set_deg = 359.7;
    GnssSwingOptions o;
    o.variation_deg = s.variation_deg;
    const GnssSwing r = gnss_swing(legs_of(simulate_gnss_legs(s)), o);
    EXPECT_LT(std::fabs(wrap_180(r.current.set_deg - 359.7)), 3.0 * *r.current.set_sd_deg + 0.1);
    EXPECT_LT(*r.current.set_sd_deg, 5.0);
    EXPECT_GE(r.current.set_deg, 0.0);
    EXPECT_LT(r.current.set_deg, 360.0);
}

TEST(GnssSwing, TooFewOrBadlySpreadLegsAreRefusedWithTheReason) {
    GnssSwingScenario s = example();
    s.velocity_noise_kn = 0;
    s.yaw_amplitude_deg = 0;
    s.speed_sd_kn = 0;
    s.compass_sd_deg = 0;
    auto legs = legs_of(simulate_gnss_legs(s));
    auto message = [](const std::vector<GnssLeg>& l) {
        try {
            (void)gnss_swing(l);
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    EXPECT_NE(message({legs.begin(), legs.begin() + 4}).find("at least 5 legs"), std::string::npos);
    EXPECT_NE(message({legs.begin(), legs.begin() + 5}).find("half circle"), std::string::npos);  // 000–180
    std::vector<GnssLeg> same(6, legs[0]);
    EXPECT_NE(message(same).find("line"), std::string::npos);
    auto stopped = legs;
    stopped[2].sog_kn = 0.0;
    EXPECT_NE(message(stopped).find("speed over ground"), std::string::npos);
    auto nan = legs;
    nan[3].cog_deg = std::nan("");
    EXPECT_NE(message(nan).find("course over ground"), std::string::npos);
}

TEST(VelocityCircle, ThreeLegsDetermineTheCircle) {
    // Three ground velocities on the circle of radius 5 about (1, −2): (6, −2), (1, 3), (−4, −2).
    std::vector<GnssLeg> legs(3);
    const double pts[3][2] = {{6, -2}, {1, 3}, {-4, -2}};
    for (int i = 0; i < 3; ++i) {
        legs[i].cog_deg = wrap_360(rad_to_deg(std::atan2(pts[i][0], pts[i][1])));
        legs[i].sog_kn = std::hypot(pts[i][0], pts[i][1]);
    }
    const VelocityCircle c = fit_velocity_circle(legs);
    EXPECT_NEAR(c.east_kn, 1.0, 1e-9);
    EXPECT_NEAR(c.north_kn, -2.0, 1e-9);
    EXPECT_NEAR(c.speed_kn, 5.0, 1e-9);
    EXPECT_NEAR(c.rms_kn, 0.0, 1e-9);
    EXPECT_THROW((void)fit_velocity_circle(std::vector<GnssLeg>(legs.begin(), legs.begin() + 2)), InputError);
}

std::string read_error(const std::string& text) {
    std::istringstream in(text);
    try {
        (void)read_gnss_legs_csv(in, "legs.csv");
    } catch (const InputError& e) {
        return e.what();
    }
    return "accepted";
}

TEST(GnssLegsCsv, ReadsTheColumnsInTheNavigatorsNotation) {
    std::istringstream in(
        "\xEF\xBB\xBF" "# a swing off the breakwater\r\n"
        "compass_course,cog,sog,n,cog_sd,sog_sd,variation,note\r\n"
        "000,009.5,6.1,120,1.4,0.09,4.5E,first\r\n"
        "NE,52,6.4,,,,,\r\n"
        "090 , 098.0 , 6.6 , 60 , 2 , 0.1 , 2W , \"with, a comma\"\r\n");
    const auto legs = read_gnss_legs_csv(in, "legs.csv");
    ASSERT_EQ(legs.size(), 3u);
    EXPECT_DOUBLE_EQ(legs[0].compass_course_deg, 0.0);
    EXPECT_DOUBLE_EQ(legs[0].cog_deg, 9.5);
    EXPECT_DOUBLE_EQ(legs[0].sog_kn, 6.1);
    EXPECT_EQ(legs[0].n, 120);
    EXPECT_DOUBLE_EQ(*legs[0].cog_sd_deg, 1.4);
    EXPECT_DOUBLE_EQ(*legs[0].sog_sd_kn, 0.09);
    EXPECT_DOUBLE_EQ(*legs[0].variation_deg, 4.5);
    EXPECT_EQ(legs[0].line, 3);
    EXPECT_DOUBLE_EQ(legs[1].compass_course_deg, 45.0);
    EXPECT_EQ(legs[1].n, 1);
    EXPECT_FALSE(legs[1].cog_sd_deg.has_value());
    EXPECT_FALSE(legs[1].variation_deg.has_value());
    EXPECT_DOUBLE_EQ(*legs[2].variation_deg, -2.0);
    EXPECT_EQ(legs[2].note, "with, a comma");
}

TEST(GnssLegsCsv, RefusesWhatIsNotALegsFileNamingTheLineAndTheColumn) {
    EXPECT_NE(read_error("").find("empty input"), std::string::npos);
    EXPECT_NE(read_error("compass_course,cog\n0,1\n").find("missing: sog"), std::string::npos);
    EXPECT_NE(read_error("compass_course,cog,sog,heel\n").find("unknown column \"heel\""), std::string::npos);
    EXPECT_NE(read_error("compass_course,cog,sog\n").find("no legs"), std::string::npos);
    EXPECT_EQ(read_error("compass_course,cog,sog\n0,10,fast\n"),
              "legs.csv:2: field 'sog': \"fast\" is not a number (the speed over ground in knots, such as 6.2)");
    EXPECT_NE(read_error("compass_course,cog,sog\n0,10,1e400\n").find("not a number"), std::string::npos);
    EXPECT_NE(read_error("compass_course,cog,sog\n0,10,0\n").find("under way"), std::string::npos);
    EXPECT_NE(read_error("compass_course,cog,sog\n0,10,nan\n").find("not a number"), std::string::npos);
    EXPECT_NE(read_error("compass_course,cog,sog,n\n0,10,5,2.5\n").find("whole number"), std::string::npos);
    EXPECT_NE(read_error("compass_course,cog,sog,cog_sd\n0,10,5,0\n").find("standard deviation"), std::string::npos);
    EXPECT_NE(read_error("compass_course,cog,sog\n0,10\n").find("2 fields where the header has 3"), std::string::npos);
    EXPECT_NE(read_error("compass_course,cog,sog\n0,10,5\0\n").find("accepted"), std::string::npos);  // literal ends at \0
    EXPECT_NE(read_error(std::string("compass_course,cog,sog\n0,10,5") + '\0' + "\n").find("NUL"), std::string::npos);
    EXPECT_NE(read_error("compass_course,cog,sog\n" + std::string(5000, '1') + "\n").find("longer than 4096"),
              std::string::npos);
    EXPECT_NE(read_error("compass_course,cog,sog\n400,10,5\n").find("compass_course"), std::string::npos);
    const std::string escape = read_error("compass_course,cog,sog,\x1b[31m\n");
    EXPECT_EQ(escape.find('\x1b'), std::string::npos) << "a terminal escape echoed raw";
}

}  // namespace gnss_swing_test
