// Alarms, forgetting, the report (text and JSON) and the actualization candidate.
#include <gtest/gtest.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include "test_scale.hpp"
#include "binnacle/core/error.hpp"
#include "binnacle/core/model.hpp"
#include "binnacle/monitor/monitor.hpp"
#include "voyage.hpp"

namespace binnacle {
// This file's helpers in a namespace of its own: the unity build compiles it with the suite's others.
namespace alarms {

using testing::Voyage;
using testing::VoyageSetup;

const EarthField field{17500, 46000};
constexpr double lambda = 0.92;
const Coefficients truth = from_degrees({0.3, 1.5, -1.0, 1.2, 0.4});

VoyageSetup setup(std::uint64_t seed) {
    VoyageSetup s;
    s.ship = testing::ship_with(truth, lambda, field);
    s.field = field;
    s.variation_deg = 2.0;
    s.seed = seed;
    return s;
}

MonitorOptions options(double half_life_h) {
    MonitorOptions o;
    o.variation_source = VariationSource::fixed;
    o.fixed_variation_deg = 2.0;
    o.half_life_s = half_life_h * 3600;
    return o;
}

const std::vector<double> four_courses = {45, 135, 225, 315};

const Alarm& alarm(const MonitorReport& r, AlarmKind k) { return r.alarms[static_cast<std::size_t>(k)]; }

TEST(MonitorAlarms, InjectedChangeOfPShowsWithinTheForgettingTimeAndTheAlarmFires) {
    VoyageSetup s = setup(21);
    Voyage v(s);
    constexpr double half_life_h = 6;
    DeviationMonitor m({truth, lambda}, options(half_life_h));
    auto feed = [&](double t, const nmea::Sentence& x) { m.feed(t, x); };
    // One day unchanged, on four courses an hour each.
    for (int day_hour = 0; day_hour < 24; day_hour += 4) v.sail(testing::legs_on(four_courses, 3600), feed);
    MonitorReport before = m.report();
    EXPECT_TRUE(before.events.empty());
    EXPECT_EQ(before.recommendation, Recommendation::table_holds) << before.recommendation_text;
    const double B_before = before.single_course.coefficients.B;

    // A knock at the quay: the permanent magnetism P grows by λH × 2°, B by 2° (B = (P + cZ)/λH).
    const double change_time = v.time();
    v.setup().ship.P += lambda * field.H * deg_to_rad(2.0);
    const double B_new = rad_to_deg(v.setup().ship.coefficients(field).B);
    ASSERT_NEAR(B_new - rad_to_deg(truth.B), 2.0, 1e-9);
    for (int h = 0; h < 24; h += 4) v.sail(testing::legs_on(four_courses, 3600), feed);
    const MonitorReport after = m.report();

    // With forgetting of half-life T½ and steady data, the estimate follows B(τ) ≈ B₀ + ΔB (1 − 2^(−τ/T½)):
    // it crosses 1° + 2 SE (SE ≈ 0.03°) at τ ≈ −T½ log₂(1 − 1.06/2) ≈ 1.1 T½ ≈ 6.6 h.
    const AlarmEvent* raised = nullptr;
    for (const auto& e : after.events)
        if (e.kind == AlarmKind::b_moved && e.raised) {
            raised = &e;
            break;
        }
    ASSERT_NE(raised, nullptr);
    const double delay_h = (raised->time_s - change_time) / 3600;
    std::printf("B alarm %.2f h after the change (expected about %.1f h)\n", delay_h, 1.1 * half_life_h);
    EXPECT_GT(delay_h, 0.5 * half_life_h);
    EXPECT_LT(delay_h, 2.0 * half_life_h);
    EXPECT_GE((raised->value_deg - 1.0) / raised->std_error_deg, 2.0);
    EXPECT_TRUE(alarm(after, AlarmKind::b_moved).active);
    EXPECT_TRUE(alarm(after, AlarmKind::deviation_drift).active);
    EXPECT_FALSE(alarm(after, AlarmKind::c_moved).active);
    // Raised once: one raise event per kind, no clear.
    int b_events = 0;
    for (const auto& e : after.events) b_events += e.kind == AlarmKind::b_moved;
    EXPECT_EQ(b_events, 1);
    // After 24 h (4 half-lives) the estimate is on the forgetting curve: B₀ + 2 (1 − 2⁻⁴) = B₀ + 1.875°.
    const double expected = B_before + 2.0 * (1 - std::exp2(-24.0 / half_life_h));
    EXPECT_NEAR(after.single_course.coefficients.B, expected, 0.15);
    EXPECT_EQ(after.recommendation, Recommendation::actualize_now);
    ASSERT_TRUE(after.recommended_course_deg);
    EXPECT_NEAR(*after.recommended_course_deg, after.last_observation->compass_course_deg, 1e-12);

    // The actualization candidate: B and C of the estimate, ΔB = B_T − B, on the course being steered.
    const Actualization a = actualization_candidate(after, "0123456789abcdef0123456789abcdef");
    EXPECT_NEAR(a.B, after.single_course.coefficients.B, 1e-9);
    EXPECT_NEAR(a.C, after.single_course.coefficients.C, 1e-9);
    EXPECT_NEAR(a.dB, rad_to_deg(truth.B) - a.B, 1e-9);
    EXPECT_NEAR(a.compass_course, after.last_observation->compass_course_deg, 1e-9);
    EXPECT_EQ(a.hk_method, "none");
    EXPECT_EQ(a.date, "2026-06-01");
    ASSERT_TRUE(a.m_dB);
    EXPECT_NEAR(*a.m_dB, after.single_course.std_errors.B, 1e-12);
    // The target reading restores the table's deviation on the held magnetic course: the simulator's ship
    // with its P put back shows that reading there.
    PoissonShip restored = v.setup().ship;
    restored.P -= lambda * field.H * deg_to_rad(a.B - rad_to_deg(truth.B));
    const double theta = wrap_360(a.compass_course + a.deviation);
    const SimulatedHeading h = on_magnetic_course(restored, field, deg_to_rad(theta));
    EXPECT_NEAR(wrap_180(rad_to_deg(h.compass_course_rad) - a.target_reading), 0.0, 0.1);
}

TEST(MonitorAlarms, NoAlarmOnAnUnchangedShip) {
    // 20 voyages of 24 h on four courses (default forgetting): not one alarm event.
    int events = 0, runs = 0;
    double worst_drift = 0;
    for (std::uint64_t seed = 300; seed < 300 + static_cast<std::uint64_t>(testing_scale::trials(20, 4)); ++seed) {
        VoyageSetup s = setup(seed);
        Voyage v(s);
        DeviationMonitor m({truth, lambda}, options(30 * 24));
        auto feed = [&](double t, const nmea::Sentence& x) { m.feed(t, x); };
        for (int h = 0; h < 24; h += 4) v.sail(testing::legs_on(four_courses, 3600), feed);
        const MonitorReport r = m.report();
        events += static_cast<int>(r.events.size());
        worst_drift = std::max(worst_drift, r.max_drift_deg);
        EXPECT_EQ(r.recommendation, Recommendation::table_holds);
        ++runs;
    }
    std::printf("unchanged ship: %d alarm events in %d days; largest drift estimate %.3f°\n", events, runs, worst_drift);
    EXPECT_EQ(events, 0);
    EXPECT_LT(worst_drift, 0.3);
}

TEST(MonitorAlarms, RegisterLimitAndHysteresis) {
    // A table whose own curve exceeds 3°: the limit alarm fires although nothing drifted.
    const Coefficients big = from_degrees({0.3, 3.5, 1.0, 1.2, 0.4});
    VoyageSetup s = setup(31);
    s.ship = testing::ship_with(big, lambda, field);
    Voyage v(s);
    DeviationMonitor m({big, lambda}, options(30 * 24));
    v.sail(testing::legs_on(four_courses, 3600), [&](double t, const nmea::Sentence& x) { m.feed(t, x); });
    const MonitorReport r = m.report();
    EXPECT_TRUE(alarm(r, AlarmKind::deviation_limit).active);
    EXPECT_GT(alarm(r, AlarmKind::deviation_limit).value_deg, 3.0);
    EXPECT_FALSE(alarm(r, AlarmKind::deviation_drift).active);
    EXPECT_EQ(r.recommendation, Recommendation::full_adjustment_due);
}

TEST(MonitorAlarms, AlarmClearsOnlyBelowTheLimitLessHysteresis) {
    // Exact observations through add_observation: B of the ship 2.2° from the table, then back to the table.
    const Coefficients table_c = truth;
    Coefficients shifted = truth;
    shifted.B += deg_to_rad(2.2);
    MonitorOptions o = options(2);  // half-life 2 h
    DeviationMonitor m({table_c, lambda}, o);
    const PoissonShip moved = testing::ship_with(shifted, lambda, field), back = testing::ship_with(table_c, lambda, field);
    double t = 1.78e9;
    std::mt19937_64 rng(5);
    std::normal_distribution<double> z(0.0, 0.2);
    auto observe = [&](const PoissonShip& ship, int n) {
        for (int i = 0; i < n; ++i) {
            const SimulatedHeading h = on_compass_course(ship, field, deg_to_rad(45.0 + 90.0 * (i % 4)));
            MonitorObservation ob;
            ob.time_s = t += 60;
            ob.compass_course_deg = rad_to_deg(h.compass_course_rad);
            ob.deviation_deg = rad_to_deg(h.deviation_rad) + z(rng);
            m.add_observation(ob);
        }
    };
    observe(moved, 240);
    MonitorReport r = m.report();
    ASSERT_TRUE(alarm(r, AlarmKind::b_moved).active);
    observe(back, 2000);
    r = m.report();
    EXPECT_FALSE(alarm(r, AlarmKind::b_moved).active);
    // One raise, one clear; the clear came when |ΔB| fell below 1° − 0.25°.
    std::vector<AlarmEvent> b;
    for (const auto& e : r.events)
        if (e.kind == AlarmKind::b_moved) b.push_back(e);
    ASSERT_EQ(b.size(), 2u);
    EXPECT_TRUE(b[0].raised);
    EXPECT_FALSE(b[1].raised);
    EXPECT_LT(b[1].value_deg, 0.75);
    EXPECT_GT(b[1].value_deg, 0.6);  // not long after crossing
}

TEST(MonitorAlarms, ReportAsTextAndJson) {
    VoyageSetup s = setup(41);
    Voyage v(s);
    CompassTable old{truth, lambda};
    old.coefficients.C = deg_to_rad(1.0);  // the table's C is 2° off
    DeviationMonitor m(old, options(30 * 24));
    v.sail(testing::legs_on({0, 60, 120, 180, 240, 300}, 3600), [&](double t, const nmea::Sentence& x) { m.feed(t, x); });
    const MonitorReport r = m.report();
    EXPECT_EQ(r.mode, EstimateMode::full);
    EXPECT_TRUE(alarm(r, AlarmKind::c_moved).active);
    EXPECT_EQ(r.recommendation, Recommendation::actualize_now);
    ASSERT_GE(r.worst_courses.size(), 2u);
    // The worst course of a C error is near north or south (δ changes by ΔC cos KK).
    EXPECT_LT(std::abs(std::sin(deg_to_rad(r.worst_courses[0].compass_course_deg))), 0.35);

    const std::string text = monitor_report_text(r);
    EXPECT_NE(text.find("Recommendation: actualize now"), std::string::npos) << text;
    EXPECT_NE(text.find("ALARM c_moved"), std::string::npos) << text;
    EXPECT_NE(text.find("full (A-E)"), std::string::npos);

    const auto j = nlohmann::json::parse(monitor_report_json(r));
    EXPECT_EQ(j["format"], "binnacle-monitor");
    EXPECT_EQ(j["mode"], "full");
    EXPECT_EQ(j["recommendation"]["action"], "actualize_now");
    EXPECT_EQ(j["coverage"]["bins"].size(), 36u);
    EXPECT_TRUE(j["coverage"]["bins"][9]["deviation"].is_null());  // 090°–100°: never steered
    EXPECT_NEAR(j["estimate"]["coefficients"]["C"].get<double>(), r.estimate.coefficients.C, 1e-12);
    EXPECT_EQ(j["counts"]["observations"].get<std::uint64_t>(), r.counts.observations);
    EXPECT_EQ(j["counts"]["rejected"].size(), reject_reason_count);
    EXPECT_EQ(j["alarms"].size(), 5u);
    EXPECT_TRUE(j["last_observation"]["latitude"].is_number());
    const auto o = nlohmann::json::parse(monitor_observation_json(*r.last_observation));
    EXPECT_NEAR(o["deviation"].get<double>(), r.last_observation->deviation_deg, 1e-12);

    // A fresh monitor: insufficient data, no candidate.
    DeviationMonitor fresh(old, options(30 * 24));
    const MonitorReport e = fresh.report();
    EXPECT_EQ(e.recommendation, Recommendation::insufficient_data);
    EXPECT_THROW(actualization_candidate(e, "x"), InputError);
    EXPECT_NO_THROW(nlohmann::json::parse(monitor_report_json(e)));
}

TEST(MonitorAlarms, MonitorIsAValue) {
    VoyageSetup s = setup(51);
    Voyage v(s);
    DeviationMonitor a({truth, lambda}, options(30 * 24));
    v.sail(testing::legs_on({45}, 1200), [&](double t, const nmea::Sentence& x) { a.feed(t, x); });
    DeviationMonitor b = a;  // a copy continues independently
    v.sail(testing::legs_on({135}, 1200), [&](double t, const nmea::Sentence& x) { b.feed(t, x); });
    EXPECT_LT(a.counts().observations, b.counts().observations);
    EXPECT_EQ(a.report().occupied_bins, 1);
    EXPECT_EQ(b.report().occupied_bins, 2);
}

}  // namespace alarms
}  // namespace binnacle
