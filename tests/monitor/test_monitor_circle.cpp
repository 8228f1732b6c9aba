// The deviation monitor without a gyro (monitor.hpp, docs/monitor.md §Without a gyro): on the simulated
// swing of examples/voyage_gnss_swing.json (no gyro, a 0.8 kn current) the monitor's velocity circle
// recovers the ship's B and C and the current, and the current raises no drift alarm; a feed with a gyro
// has no circle; a straight passage gives no circle and says why; the window drops old legs; the leg
// finder's streaming gives the legs finish() gives.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "binnacle/core/angle.hpp"
#include "binnacle/core/error.hpp"
#include "binnacle/monitor/gnss_log.hpp"
#include "binnacle/monitor/monitor.hpp"
#include "binnacle/nmea/nmea.hpp"
#include "binnacle/nmea_io/nmea_source.hpp"
#include "binnacle/sea/geomagnetism.hpp"
#include "binnacle/simulation/voyage.hpp"
#include "binnacle/simulation/voyage_file.hpp"
#include "voyage.hpp"

namespace binnacle {
namespace monitor_circle_test {

namespace fs = std::filesystem;

std::string read_text(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    if (!in) throw InputError("cannot read", p.string());
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// The simulated swing's NMEA lines (examples/voyage_gnss_swing.json) and the ship's exact A…E there.
struct SimulatedSwing {
    std::vector<std::string> lines;
    CoefficientsDeg truth;
};

const SimulatedSwing& simulated_swing() {
    static const SimulatedSwing s = [] {
        SimulatedSwing out;
        const fs::path file = fs::path(BINNACLE_EXAMPLES_DIR) / "voyage_gnss_swing.json";
        const voyage::VoyageFile vf = voyage::parse_voyage_file(read_text(file), file.string(), file.parent_path(),
                                                                [](const std::string& p) { return read_text(p); });
        const voyage::Voyage v(vf.spec, GeomagneticModel("wmm2025", BINNACLE_WMM_DATA_DIR));
        v.run([&](std::string_view line) { out.lines.emplace_back(line); },
              [&](const voyage::Truth& t) { out.truth = t.coefficients; });
        return out;
    }();
    return s;
}

/// Feeds NMEA lines to the monitor as `binnacle nmea` does: the time stamp, else the GNSS clock.
void feed_lines(DeviationMonitor& m, const std::vector<std::string>& lines) {
    nmea::LogClock clock;
    for (const std::string& text : lines) {
        const nmea::TimedSentence ts = nmea::timed_sentence(text, std::nullopt, clock);
        if (ts.time_s) m.feed(*ts.time_s, ts.result.sentence());
    }
    m.flush();
}

MonitorOptions wmm_options() {
    MonitorOptions o;
    o.model = GeomagneticModel("wmm2025", BINNACLE_WMM_DATA_DIR);
    return o;
}

CompassTable table_of(const CoefficientsDeg& c, double lambda = 0.92) { return {from_degrees(c), lambda}; }

// The ship's exact B and C at the swing's place and time (examples/ship.json in WMM2025's field there, the
// voyage's truth record over the swing, as tests/monitor/test_gnss_log.cpp): B = 0.9844°, C = −1.3687°.
constexpr double ship_B = 0.9844, ship_C = -1.3687;
// The voyage file's current: 0.8 kn towards 060° True: east 0.8 sin 60°, north 0.8 cos 60°.
constexpr double current_east = 0.69282032, current_north = 0.4;

TEST(MonitorCircle, SimulatedSwingWithoutAGyroRecoversBCAndTheCurrent) {
    // A table that is not the ship's: the circle's estimate must come from the legs, not from the table.
    DeviationMonitor m(table_of({0.3, 1.5, -0.5, 1.3, 0.4}), wmm_options());
    feed_lines(m, simulated_swing().lines);
    const MonitorReport r = m.report();
    EXPECT_EQ(r.counts.pairs, 0U);
    EXPECT_EQ(r.counts.observations, 0U);
    ASSERT_TRUE(r.circle);
    ASSERT_TRUE(r.circle->fit) << r.circle->why_no_fit;
    const MonitorCircle& c = *r.circle->fit;
    EXPECT_EQ(c.legs, 8);
    EXPECT_EQ(c.distinct_courses, 8);
    EXPECT_EQ(r.circle->legs_found, 8);
    EXPECT_TRUE(r.circle->why_no_fit.empty()) << r.circle->why_no_fit;
    ASSERT_GT(c.std_errors.B, 0);
    ASSERT_GT(c.std_errors.C, 0);
    EXPECT_NEAR(c.coefficients.B, ship_B, 3 * c.std_errors.B + 0.1);
    EXPECT_NEAR(c.coefficients.C, ship_C, 3 * c.std_errors.C + 0.1);
    ASSERT_TRUE(c.current.east_sd_kn && c.current.north_sd_kn);
    EXPECT_NEAR(c.current.east_kn, current_east, 3 * *c.current.east_sd_kn);
    EXPECT_NEAR(c.current.north_kn, current_north, 3 * *c.current.north_sd_kn);
    EXPECT_NEAR(c.speed_kn, 6.0, 0.1);
    // The position: the voyage's start (54°35'N 018°50'E) and five miles around it.
    ASSERT_TRUE(c.latitude_deg && c.longitude_deg);
    EXPECT_NEAR(*c.latitude_deg, 54.6, 0.1);
    EXPECT_NEAR(*c.longitude_deg, 18.85, 0.15);
    // The estimate in force is the circle's.
    EXPECT_EQ(r.mode, EstimateMode::full);
    EXPECT_DOUBLE_EQ(r.estimate.coefficients.B, c.coefficients.B);
    EXPECT_TRUE(r.estimate.determined);
    // The table's B is 1.5° against the ship's 0.98°, its C −0.5° against −1.37°: C moved by 0.87° — under the
    // 1° limit — and B by 0.52°: no coefficient alarm; the text says what the estimate rests on.
    const std::string text = monitor_report_text(r);
    EXPECT_NE(text.find("heading reference: velocity circle (no gyro): 8 legs in the last "), std::string::npos) << text;
    EXPECT_NE(text.find("setting 06"), std::string::npos) << text;  // 060° ± a few degrees
    const std::string json = monitor_report_json(r);
    EXPECT_NE(json.find("\"heading_reference\": \"velocity_circle\""), std::string::npos);
    EXPECT_NE(json.find("\"velocity_circle\""), std::string::npos);
}

TEST(MonitorCircle, TheCurrentRaisesNoDriftAlarm) {
    const SimulatedSwing& sim = simulated_swing();
    // The table is the ship's own curve: the deviation has not drifted, whatever the current does to the COG.
    DeviationMonitor m(table_of(sim.truth), wmm_options());
    feed_lines(m, sim.lines);
    const MonitorReport r = m.report();
    ASSERT_TRUE(r.circle && r.circle->fit);
    // Taking the COG for the heading would have been wrong by the drift angle: up to asin(0.8/6) = 7.7° here,
    // far over the 1° drift limit.
    double worst = 0;
    for (const GnssLegResult& l : r.circle->fit->leg_results) worst = std::max(worst, std::abs(l.drift_angle_deg));
    EXPECT_GT(worst, 5.0);
    for (const Alarm& a : r.alarms) EXPECT_FALSE(a.active) << to_string(a.kind) << ": " << a.message;
    EXPECT_TRUE(r.events.empty());
    EXPECT_LT(r.max_drift_deg, 0.5);
    EXPECT_EQ(r.recommendation, Recommendation::table_holds) << r.recommendation_text;
    // The pair-based path alone has nothing to say on this feed: no true heading, no pair, no observation.
    EXPECT_EQ(r.counts.pairs, 0U);
    EXPECT_EQ(r.single_course.effective_observations, 0.0);
}

TEST(MonitorCircle, AFeedWithAGyroHasNoCircle) {
    testing::VoyageSetup s;
    s.variation_deg = 3;
    testing::Voyage v(s);
    MonitorOptions o;
    o.variation_source = VariationSource::fixed;
    o.fixed_variation_deg = 3;
    DeviationMonitor m(table_of({0, 0, 0, 0, 0}, 1.0), o);
    std::vector<testing::Leg> legs;
    for (int k = 0; k < 8; ++k) legs.push_back({45.0 * k, 600, 10});
    v.sail(legs, [&](double t, const nmea::Sentence& x) { m.feed(t, x); });
    m.flush();
    const MonitorReport r = m.report();
    EXPECT_GT(r.counts.observations, 0U);
    EXPECT_FALSE(r.circle);
    const std::string json = monitor_report_json(r);
    EXPECT_EQ(json.find("heading_reference"), std::string::npos);
    EXPECT_EQ(json.find("velocity_circle"), std::string::npos);
    EXPECT_EQ(monitor_report_text(r).find("heading reference"), std::string::npos);
}

// ---------------------------------------------------------------------------------------------------
// Hand-made feeds: a compass without deviation (KK = true heading, variation 0), 1-Hz HDG and RMC, the
// ground velocity V·u(ψ) + c with a little noise.

nmea::Talker talker(const char* t) { return {{t[0], t[1]}}; }

struct HandFeed {
    DeviationMonitor monitor;
    double t = 1.78e9;
    double current_east = 0, current_north = 0, speed = 6;
    std::mt19937_64 rng{7};

    explicit HandFeed(MonitorOptions o) : monitor(CompassTable{{0, 0, 0, 0, 0}, 1.0}, fixed(std::move(o))) {}
    static MonitorOptions fixed(MonitorOptions o) {
        o.variation_source = VariationSource::fixed;
        o.fixed_variation_deg = 0;
        return o;
    }
    /// `seconds` on true heading psi (a turn of 10 s at the start when the heading changes).
    void steer(double psi, double seconds) {
        std::normal_distribution<double> z(0.0, 1.0);
        for (double k = 0; k < seconds; ++k, t += 1) {
            const double h = wrap_360(psi + 0.3 * z(rng));
            nmea::Hdg hdg;
            hdg.talker = talker("HC");
            hdg.heading_deg = h;
            monitor.feed(t, hdg);
            const double e = speed * std::sin(deg_to_rad(psi)) + current_east + 0.03 * z(rng);
            const double n = speed * std::cos(deg_to_rad(psi)) + current_north + 0.03 * z(rng);
            nmea::Rmc rmc;
            rmc.talker = talker("GP");
            rmc.status = nmea::Status::valid;
            rmc.course_true_deg = wrap_360(rad_to_deg(std::atan2(e, n)));
            rmc.speed_knots = std::hypot(e, n);
            rmc.latitude_deg = 50;
            rmc.longitude_deg = -4;
            monitor.feed(t + 0.5, rmc);
        }
    }
};

TEST(MonitorCircle, AStraightPassageGivesNoCircleAndSaysWhy) {
    HandFeed f{MonitorOptions{}};
    f.current_east = 0.8;
    f.steer(75, 2 * 3600);
    f.monitor.flush();
    const MonitorReport r = f.monitor.report();
    ASSERT_TRUE(r.circle);
    EXPECT_FALSE(r.circle->fit);
    EXPECT_EQ(r.circle->legs_found, 1);
    EXPECT_EQ(r.circle->why_no_fit.rfind("1 leg in the last 2 h 00 min: ", 0), 0U) << r.circle->why_no_fit;
    EXPECT_EQ(r.recommendation, Recommendation::insufficient_data);
    EXPECT_NE(r.recommendation_text.find("no velocity circle yet"), std::string::npos) << r.recommendation_text;
    for (const Alarm& a : r.alarms) EXPECT_FALSE(a.active) << to_string(a.kind);
    const std::string text = monitor_report_text(r);
    EXPECT_NE(text.find("heading reference: velocity circle (no gyro): no circle yet: 1 leg in the last"),
              std::string::npos)
        << text;
}

TEST(MonitorCircle, NoLegYetSaysSo) {
    HandFeed f{MonitorOptions{}};
    f.steer(75, 30);  // shorter than a leg
    const MonitorReport r = f.monitor.report();
    ASSERT_TRUE(r.circle);
    EXPECT_FALSE(r.circle->fit);
    EXPECT_NE(monitor_report_text(r).find("no circle yet: no steady leg yet"), std::string::npos);
}

TEST(MonitorCircle, FourCoursesAreNotEnough) {
    HandFeed f{MonitorOptions{}};
    f.current_north = 0.5;
    for (const double psi : {0.0, 90.0, 180.0, 270.0, 0.0}) f.steer(psi, 300);
    const MonitorReport r = f.monitor.report();
    ASSERT_TRUE(r.circle);
    EXPECT_FALSE(r.circle->fit);
    EXPECT_EQ(r.circle->legs_found, 4);  // the last stretch is still open
    EXPECT_EQ(r.circle->why_no_fit.rfind("4 legs in the last ", 0), 0U) << r.circle->why_no_fit;
}

TEST(MonitorCircle, HandMadeSwingRecoversNoDeviationAndTheCurrent) {
    HandFeed f{MonitorOptions{}};
    f.current_east = 1.0;  // 1 kn setting 090°
    for (int k = 0; k < 8; ++k) f.steer(45.0 * k, 300);
    f.steer(0, 100);  // the turn that ends the eighth leg
    const MonitorReport r = f.monitor.report();
    ASSERT_TRUE(r.circle && r.circle->fit) << (r.circle ? r.circle->why_no_fit : "");
    const MonitorCircle& c = *r.circle->fit;
    EXPECT_EQ(c.legs, 8);
    EXPECT_NEAR(c.current.set_deg, 90.0, 1.0);
    EXPECT_NEAR(c.current.drift_kn, 1.0, 0.02);
    EXPECT_NEAR(c.speed_kn, 6.0, 0.02);
    for (const double v : as_array(c.coefficients)) EXPECT_NEAR(v, 0.0, 0.15);
    for (const Alarm& a : r.alarms) EXPECT_FALSE(a.active) << to_string(a.kind);
}

TEST(MonitorCircle, TheWindowDropsOldLegs) {
    MonitorOptions o;
    o.circle_window_s = 3600;
    HandFeed f{o};
    f.current_east = 1.0;
    for (int k = 0; k < 8; ++k) f.steer(45.0 * k, 300);  // the swing: 40 min
    const double swing_end = f.t;
    f.steer(200, 2 * 3600);  // a straight passage of 2 h
    f.steer(290, 120);       // the turn that ends it
    const MonitorReport r = f.monitor.report();
    ASSERT_TRUE(r.circle);
    EXPECT_EQ(r.circle->legs_found, 9);
    // The swing's legs ended more than an hour before the passage's: dropped, the passage alone is left.
    EXPECT_EQ(r.circle->legs_in_window, 1);
    EXPECT_EQ(r.circle->why_no_fit.rfind("1 leg in the last ", 0), 0U) << r.circle->why_no_fit;
    // The last fit, of the swing's eight legs, is kept with its time.
    ASSERT_TRUE(r.circle->fit);
    EXPECT_EQ(r.circle->fit->legs, 8);
    EXPECT_LE(r.circle->fit->time_s, swing_end);
    EXPECT_NE(monitor_report_text(r).find("since then no fit: 1 leg"), std::string::npos);
}

TEST(MonitorCircle, ACircleWindowMustBePositive) {
    MonitorOptions o;
    o.variation_source = VariationSource::fixed;
    o.circle_window_s = 0;
    EXPECT_THROW(DeviationMonitor(CompassTable{{0, 0, 0, 0, 0}, 1.0}, o), InputError);
}

// The leg finder's streaming (the monitor's) gives the legs its finish() gives on the same log.
TEST(MonitorCircle, StreamingLegsAreFinishsLegs) {
    const SimulatedSwing& sim = simulated_swing();
    GnssLegFinder batch{GnssLogOptions{}}, streamed{GnssLogOptions{}};
    streamed.stream();
    std::vector<GnssLeg> got;
    nmea::LogClock clock;
    long line = 0;
    for (const std::string& text : sim.lines) {
        ++line;
        const nmea::TimedSentence ts = nmea::timed_sentence(text, std::nullopt, clock);
        if (!ts.time_s) continue;
        const nmea::Sentence& s = ts.result.sentence();
        const std::optional<double> t = ts.time_s;
        batch.feed(*t, s, line);
        streamed.feed(*t, s, line);
        if (streamed.has_legs())
            for (GnssLeg& l : streamed.take_legs().legs) got.push_back(std::move(l));
    }
    streamed.close_stretch();
    for (GnssLeg& l : streamed.take_legs().legs) got.push_back(std::move(l));
    const GnssLogLegs all = batch.finish("the simulated swing");
    ASSERT_EQ(all.legs.size(), 8U);
    ASSERT_EQ(got.size(), all.legs.size());
    for (std::size_t i = 0; i < got.size(); ++i) {
        EXPECT_EQ(got[i].compass_course_deg, all.legs[i].compass_course_deg) << i;
        EXPECT_EQ(got[i].cog_deg, all.legs[i].cog_deg) << i;
        EXPECT_EQ(got[i].sog_kn, all.legs[i].sog_kn) << i;
        EXPECT_EQ(got[i].n, all.legs[i].n) << i;
        EXPECT_EQ(got[i].note, all.legs[i].note) << i;
    }
}

}  // namespace monitor_circle_test
}  // namespace binnacle
