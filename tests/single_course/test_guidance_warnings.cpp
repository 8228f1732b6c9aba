// corrector_guidance() and actualize_warnings(): what the navigator is told.
//
// Sign conventions (docs/single-course.md): a corrector magnet's field at a compass abreast of its middle
// points from its red end to its blue end; B = (P + cZ)/λH with P forward, C = (Q + fZ)/λH with Q to
// starboard. So reducing B (ΔB < 0) needs a field aft: red ends forward; increasing B: red ends aft;
// reducing C: a field to port, red ends starboard; increasing C: red ends port. The drifts below are given
// in nT of permanent magnetism, so the corrector field wanted (ΔP = λH·ΔB) is known by hand: minus the drift.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "binnacle/core/angle.hpp"
#include "binnacle/core/calendar.hpp"
#include "binnacle/core/error.hpp"
#include "binnacle/ship/simulator.hpp"
#include "binnacle/single_course/single_course.hpp"
#include "example_ship.hpp"

namespace {

using binnacle::CompassTable;
using binnacle::deg_to_rad;
using binnacle::EarthField;
using binnacle::PoissonShip;
using binnacle::rad_to_deg;
using binnacle::SingleCourseObservation;
using binnacle::SingleCourseSolution;

using binnacle::testing::kField;
using binnacle::testing::kShip;  // examples/ship.json

bool contains(const std::string& s, const std::string& needle) { return s.find(needle) != std::string::npos; }

int count_containing(const std::vector<std::string>& w, const std::string& needle) {
    return static_cast<int>(std::count_if(w.begin(), w.end(), [&](const std::string& s) { return contains(s, needle); }));
}

struct Observed {
    CompassTable table;
    SingleCourseObservation obs;
    SingleCourseSolution s;
    PoissonShip drifted;
};

/// The example ship with its permanent magnetism drifted by dP, dQ (nT), observed on compass course kk.
Observed observe(double dP, double dQ, double kk = 60.0) {
    Observed o;
    o.table = {kShip.coefficients(kField), kShip.lambda()};
    o.drifted = kShip;
    o.drifted.P += dP;
    o.drifted.Q += dQ;
    const auto h = binnacle::on_compass_course(o.drifted, kField, deg_to_rad(kk));
    o.obs = {kk, rad_to_deg(h.deviation_rad), h.hk_ratio};
    o.s = binnacle::actualize(o.table, o.obs);
    return o;
}

TEST(CorrectorGuidance, SignConventionsAndFieldInNanotesla) {
    struct Row {
        double dP, dQ;
        const char* b_red;
        const char* c_red;
        const char* b_verb;
        const char* c_verb;
    };
    const Row rows[] = {
        {+600, -400, "forward", "port", "reduce B", "increase C"},   // B up → ΔB < 0; C down → ΔC > 0
        {-600, +400, "aft", "starboard", "increase B", "reduce C"},  // B down → ΔB > 0; C up → ΔC < 0
        {+300, +500, "forward", "starboard", "reduce B", "reduce C"},
        {-300, -500, "aft", "port", "increase B", "increase C"},
    };
    for (const Row& r : rows) {
        SCOPED_TRACE("dP " + std::to_string(r.dP) + " nT, dQ " + std::to_string(r.dQ) + " nT");
        const Observed o = observe(r.dP, r.dQ);
        const auto moves = binnacle::corrector_guidance(o.s, o.table, kField.H);
        ASSERT_EQ(moves.size(), 2u);
        const auto& b = moves[0];
        const auto& c = moves[1];
        EXPECT_EQ(b.coefficient, 'B');
        EXPECT_EQ(c.coefficient, 'C');
        EXPECT_EQ(b.corrector, "fore-and-aft (B) magnets");
        EXPECT_EQ(c.corrector, "athwartship (C) magnets");
        EXPECT_EQ(b.red_ends, r.b_red);
        EXPECT_EQ(c.red_ends, r.c_red);
        EXPECT_TRUE(contains(b.text, r.b_verb)) << b.text;
        EXPECT_TRUE(contains(c.text, r.c_verb)) << c.text;
        // ΔB in degrees: the change of the exact coefficient, i.e. −drift/(λH) in radians.
        EXPECT_NEAR(b.change_deg, rad_to_deg(-r.dP / (kShip.lambda() * kField.H)), 1e-9);
        EXPECT_NEAR(c.change_deg, rad_to_deg(-r.dQ / (kShip.lambda() * kField.H)), 1e-9);
        // The corrector field wanted at the compass is minus the drift, nT.
        ASSERT_TRUE(b.change_nT.has_value());
        ASSERT_TRUE(c.change_nT.has_value());
        EXPECT_NEAR(*b.change_nT, -r.dP, 1e-6);
        EXPECT_NEAR(*c.change_nT, -r.dQ, 1e-6);
        // The text: the cardinal courses on which the change shows, and the field's direction.
        EXPECT_TRUE(contains(b.text, "090\u00b0")) << b.text;
        EXPECT_TRUE(contains(b.text, "270\u00b0")) << b.text;
        EXPECT_TRUE(contains(c.text, "000\u00b0")) << c.text;
        EXPECT_TRUE(contains(c.text, "180\u00b0")) << c.text;
        EXPECT_TRUE(contains(b.text, "red ends " + std::string(r.b_red))) << b.text;
        EXPECT_TRUE(contains(c.text, "red ends " + std::string(r.c_red))) << c.text;
        const std::string b_field = r.dP > 0 ? " nT aft" : " nT forward";  // the field to add: against the drift
        const std::string c_field = r.dQ > 0 ? " nT to port" : " nT to starboard";
        EXPECT_TRUE(contains(b.text, std::to_string(static_cast<int>(std::fabs(r.dP))) + b_field)) << b.text;
        EXPECT_TRUE(contains(c.text, std::to_string(static_cast<int>(std::fabs(r.dQ))) + c_field)) << c.text;

        // Physics: laying that field at the compass (P += ΔP, Q += ΔQ) gives the original ship back.
        PoissonShip fixed = o.drifted;
        fixed.P += *b.change_nT;
        fixed.Q += *c.change_nT;
        for (int kk = 0; kk < 360; kk += 30) {
            const double now = binnacle::on_compass_course(fixed, kField, deg_to_rad(kk)).deviation_rad;
            const double was = binnacle::on_compass_course(kShip, kField, deg_to_rad(kk)).deviation_rad;
            EXPECT_NEAR(rad_to_deg(now - was), 0.0, 1e-9) << kk;
        }
    }
}

TEST(CorrectorGuidance, NoNanoteslaWithoutH) {
    const Observed o = observe(600, -400);
    const auto moves = binnacle::corrector_guidance(o.s, o.table);
    ASSERT_EQ(moves.size(), 2u);
    EXPECT_FALSE(moves[0].change_nT.has_value());
    EXPECT_FALSE(moves[1].change_nT.has_value());
    EXPECT_FALSE(contains(moves[0].text, "nT")) << moves[0].text;
}

TEST(CorrectorGuidance, NanoteslaUsesTheGivenH) {
    // change_nT = ΔB·λ·H with the H passed (here twice the field's): twice the drift.
    const Observed o = observe(600, -400);
    const auto moves = binnacle::corrector_guidance(o.s, o.table, 2 * kField.H);
    ASSERT_TRUE(moves[0].change_nT && moves[1].change_nT);
    EXPECT_NEAR(*moves[0].change_nT, -1200, 1e-6);
    EXPECT_NEAR(*moves[1].change_nT, 800, 1e-6);
}

TEST(CorrectorGuidance, NegligibleChangeIsLeftAsItIs) {
    // 0.05° of B is 0.05° × λH = 14.1 nT here; C does not move.
    const double dP = deg_to_rad(0.05) * kShip.lambda() * kField.H;
    const Observed o = observe(dP, 0);
    const auto moves = binnacle::corrector_guidance(o.s, o.table, kField.H);
    ASSERT_EQ(moves.size(), 2u);
    for (const auto& m : moves) {
        SCOPED_TRACE(m.text);
        EXPECT_TRUE(contains(m.text, "leave as they are"));
        EXPECT_EQ(m.red_ends, "");
    }
    EXPECT_NEAR(moves[0].change_deg, -0.05, 1e-9);
    EXPECT_NEAR(moves[1].change_deg, 0.0, 1e-9);
    // Just above the threshold: a move.
    const Observed p = observe(deg_to_rad(0.11) * kShip.lambda() * kField.H, 0);
    const auto m2 = binnacle::corrector_guidance(p.s, p.table);
    EXPECT_EQ(m2[0].red_ends, "forward") << m2[0].text;
    EXPECT_FALSE(contains(m2[0].text, "leave as they are")) << m2[0].text;
    // A user's threshold of 0.2° leaves that alone too.
    const auto m3 = binnacle::corrector_guidance(p.s, p.table, std::nullopt, 0.2);
    EXPECT_TRUE(contains(m3[0].text, "leave as they are")) << m3[0].text;
}

// ---------------------------------------------------------------------------------------------------------

TEST(ActualizeWarnings, NoneInAPlainCase) {
    const Observed o = observe(200, -100);  // B, C move by well under 5°, δ a few degrees
    ASSERT_LT(rad_to_deg(std::fabs(o.s.B - o.s.B_simplified)), 0.1);
    ASSERT_LT(rad_to_deg(std::fabs(o.s.C - o.s.C_simplified)), 0.1);
    EXPECT_TRUE(binnacle::actualize_warnings(o.s, o.obs, {}).empty());
}

TEST(ActualizeWarnings, EachConditionWarnsOnce) {
    const Observed o = observe(200, -100);
    {
        binnacle::ActualizeContext c;
        c.alongside = true;
        const auto w = binnacle::actualize_warnings(o.s, o.obs, c);
        ASSERT_EQ(w.size(), 1u);
        EXPECT_TRUE(contains(w[0], "alongside")) << w[0];
    }
    {
        binnacle::ActualizeContext c;
        c.ade_changed = true;
        const auto w = binnacle::actualize_warnings(o.s, o.obs, c);
        ASSERT_EQ(w.size(), 1u);
        EXPECT_TRUE(contains(w[0], "full adjustment")) << w[0];
    }
    {
        binnacle::ActualizeContext c;
        c.lambda_from_mean = true;
        const auto w = binnacle::actualize_warnings(o.s, o.obs, c);
        ASSERT_EQ(w.size(), 1u);
        EXPECT_TRUE(contains(w[0], "mean")) << w[0];
    }
    {
        binnacle::ActualizeContext c;
        c.alongside = c.ade_changed = c.lambda_from_mean = true;
        c.adjustment_age_years = 7.0;
        EXPECT_EQ(binnacle::actualize_warnings(o.s, o.obs, c).size(), 4u);
    }
}

TEST(ActualizeWarnings, AgeBeyondTheLimit) {
    const Observed o = observe(200, -100);
    auto warnings_at = [&](double age, double limit) {
        binnacle::ActualizeContext c;
        c.adjustment_age_years = age;
        c.max_age_years = limit;
        return binnacle::actualize_warnings(o.s, o.obs, c);
    };
    EXPECT_TRUE(warnings_at(4.9, 5).empty());
    EXPECT_TRUE(warnings_at(5.0, 5).empty());  // at the limit, not beyond it
    const auto w = warnings_at(6.0, 5);
    ASSERT_EQ(w.size(), 1u);
    EXPECT_TRUE(contains(w[0], "6.0 years")) << w[0];
    EXPECT_TRUE(contains(w[0], "5 years")) << w[0];
    const auto w2 = warnings_at(4.0, 3);  // the user's own limit
    ASSERT_EQ(w2.size(), 1u);
    EXPECT_TRUE(contains(w2[0], "4.0 years")) << w2[0];
    binnacle::ActualizeContext none;  // no age known: no age warning
    none.max_age_years = 0;
    EXPECT_TRUE(binnacle::actualize_warnings(o.s, o.obs, none).empty());
}

TEST(ActualizeWarnings, LargeChangeOfBOrC) {
    binnacle::ActualizeContext c;
    c.small_angle_limit_deg = 90;  // keep the small-angle warning out of the way
    const double per_deg = deg_to_rad(1) * kShip.lambda() * kField.H;
    // B moved by 6°: warned; by 4.9°: not; C moved by −5.5°: warned.
    {
        const Observed o = observe(6 * per_deg, 0);
        const auto w = binnacle::actualize_warnings(o.s, o.obs, c);
        EXPECT_EQ(count_containing(w, "6.0\u00b0"), 1) << (w.empty() ? "" : w[0]);
        EXPECT_EQ(w.size(), 1u);
    }
    {
        const Observed o = observe(4.9 * per_deg, 0);
        EXPECT_TRUE(binnacle::actualize_warnings(o.s, o.obs, c).empty());
    }
    {
        const Observed o = observe(0, -5.5 * per_deg);
        const auto w = binnacle::actualize_warnings(o.s, o.obs, c);
        EXPECT_EQ(count_containing(w, "5.5\u00b0"), 1) << (w.empty() ? "" : w[0]);
        EXPECT_EQ(w.size(), 1u);
    }
}

}  // namespace

namespace {

// The full adjustment's age for the seed's 4–5 year rule: days of the civil calendar over the mean
// Gregorian year; an adjustment after the observation is refused.
TEST(AdjustmentAge, DaysOverTheMeanYearAndNeverNegative) {
    // 2019-05-01 to 2026-06-01: 2588 days (7 years of 365 days, two leap days 2020-02-29 and 2024-02-29,
    // and May's 31), 2588 / 365.2425 = 7.0857… years.
    namespace cal = binnacle::calendar;
    const long adj = static_cast<long>(cal::days_from_civil(2019, 5, 1).time_since_epoch().count());
    const long now = static_cast<long>(cal::days_from_civil(2026, 6, 1).time_since_epoch().count());
    EXPECT_EQ(now - adj, 2588);
    EXPECT_NEAR(binnacle::adjustment_age_years(adj, now), 2588.0 / 365.2425, 1e-12);
    EXPECT_EQ(binnacle::adjustment_age_years(now, now), 0.0);
    EXPECT_THROW(binnacle::adjustment_age_years(now + 1, now), binnacle::DomainError);
}

}  // namespace
