// Monte Carlo: with noise on B and C (seeded), the recovered P, Q, c, f and the predicted B scatter as the
// stated standard errors say -- propagated a priori (two places with given errors) and from the scatter
// (five places without).
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "binnacle/core/angle.hpp"
#include "latitude_fixture.hpp"

namespace {

using namespace binnacle;
using namespace binnacle::lattest;

struct Moments {
    double sum = 0, sum2 = 0;
    int n = 0;
    void add(double x) {
        sum += x;
        sum2 += x * x;
        ++n;
    }
    double mean() const { return sum / n; }
    double sd() const { return std::sqrt((sum2 - sum * sum / n) / (n - 1)); }
};

TEST(LatitudeMonteCarlo, APrioriErrorsFromTwoPorts) {
    const PoissonShip ship = typical_ship();
    const EarthField g = field_at(gdansk), c = field_at(cape_town), s = field_at(singapore);
    const double sigma = deg_to_rad(0.25);
    std::mt19937_64 rng(424242);
    std::normal_distribution<double> z(0.0, 1.0);
    Moments mP, mc, mQ, mf, mB;
    int covered = 0;
    const int trials = 400;
    std::optional<SplitStdErrors> stated;
    std::optional<double> stated_B;
    for (int t = 0; t < trials; ++t) {
        std::vector<SemicircularAtPlace> places{observed(ship, g), observed(ship, c)};
        for (auto& p : places) {
            p.B += sigma * z(rng);
            p.C += sigma * z(rng);
            p.B_se = sigma;
            p.C_se = sigma;
        }
        const auto sp = split_permanent_induced(places, ship.lambda());
        ASSERT_EQ(sp.error_source, SplitErrorSource::a_priori);
        ASSERT_TRUE(sp.std_errors.has_value());
        stated = sp.std_errors;  // a priori: the same every trial
        mP.add(sp.P);
        mc.add(sp.c);
        mQ.add(sp.Q);
        mf.add(sp.f);
        const auto pr = predict_semicircular(sp, s);
        mB.add(pr.B);
        stated_B = pr.B_se;
        if (std::fabs(sp.c - ship.c) < 1.96 * sp.std_errors->c) ++covered;
    }
    // The sd of a sample sd of 400 is 3.5 %: 15 % is beyond four of them.
    EXPECT_NEAR(mP.sd() / stated->P, 1.0, 0.15);
    EXPECT_NEAR(mc.sd() / stated->c, 1.0, 0.15);
    EXPECT_NEAR(mQ.sd() / stated->Q, 1.0, 0.15);
    EXPECT_NEAR(mf.sd() / stated->f, 1.0, 0.15);
    ASSERT_TRUE(stated_B.has_value());
    EXPECT_NEAR(mB.sd() / *stated_B, 1.0, 0.15);
    // Unbiased: the mean within 4 standard errors of the mean.
    EXPECT_NEAR(mc.mean(), ship.c, 4.0 * stated->c / std::sqrt(trials));
    EXPECT_NEAR(mP.mean(), ship.P, 4.0 * stated->P / std::sqrt(trials));
    EXPECT_NEAR(mB.mean(), ship.coefficients(s).B, 4.0 * *stated_B / std::sqrt(trials));
    // 95 % intervals cover at their rate (binomial sd 1.1 %).
    EXPECT_NEAR(covered / double(trials), 0.95, 0.045);
}

TEST(LatitudeMonteCarlo, ScatterErrorsFromFivePorts) {
    const PoissonShip ship = typical_ship();
    const std::vector<EarthField> fields{field_at(gdansk), field_at(cape_town), field_at(singapore),
                                         field_at(rio), field_at(halifax)};
    const double sigma = deg_to_rad(0.2);
    std::mt19937_64 rng(99);
    std::normal_distribution<double> z(0.0, 1.0);
    Moments mc, mP, mf;
    double var_c = 0, var_P = 0, var_f = 0;
    int covered = 0;
    const int trials = 400;
    const double t3 = 3.182446;  // Student's t, 3 degrees of freedom, 97.5 %
    for (int t = 0; t < trials; ++t) {
        std::vector<SemicircularAtPlace> places;
        for (const auto& f : fields) {
            auto p = observed(ship, f);
            p.B += sigma * z(rng);
            p.C += sigma * z(rng);
            places.push_back(p);
        }
        const auto sp = split_permanent_induced(places, ship.lambda());
        ASSERT_EQ(sp.error_source, SplitErrorSource::scatter);
        mc.add(sp.c);
        mP.add(sp.P);
        mf.add(sp.f);
        var_c += sp.std_errors->c * sp.std_errors->c / trials;
        var_P += sp.std_errors->P * sp.std_errors->P / trials;
        var_f += sp.std_errors->f * sp.std_errors->f / trials;
        if (std::fabs(sp.c - ship.c) < t3 * sp.std_errors->c) ++covered;
    }
    // E[s²] = σ²: the mean stated variance against the variance of the estimates (each within ~10 %).
    EXPECT_NEAR(mc.sd() * mc.sd() / var_c, 1.0, 0.3);
    EXPECT_NEAR(mP.sd() * mP.sd() / var_P, 1.0, 0.3);
    EXPECT_NEAR(mf.sd() * mf.sd() / var_f, 1.0, 0.3);
    EXPECT_NEAR(covered / double(trials), 0.95, 0.045);
}

}  // namespace
