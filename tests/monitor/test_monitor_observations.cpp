// The monitor's observations: pairing, δ, steadiness tests, rejections counted, 0/360, out-of-order
// times, absent fields, gyro error, variation sources, and NMEA text parsed by nmea.hpp.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "binnacle/core/error.hpp"
#include "binnacle/sea/geomagnetism.hpp"
#include "binnacle/core/model.hpp"
#include "binnacle/monitor/monitor.hpp"
#include "voyage.hpp"

namespace binnacle {
// This file's helpers in a namespace of its own: the unity build compiles it with the suite's others.
namespace observations {

using testing::Leg;
using testing::Voyage;
using testing::VoyageSetup;

const EarthField field{17500, 46000};
const Coefficients truth = from_degrees({0.3, 3.0, -2.0, 1.2, 0.4});
constexpr double lambda = 0.92;

VoyageSetup setup(std::uint64_t seed = 1) {
    VoyageSetup s;
    s.ship = testing::ship_with(truth, lambda, field);
    s.field = field;
    s.variation_deg = 6.9;
    s.seed = seed;
    return s;
}

MonitorOptions fixed_variation(double v = 6.9) {
    MonitorOptions o;
    o.variation_source = VariationSource::fixed;
    o.fixed_variation_deg = v;
    return o;
}

CompassTable true_table() { return {truth, lambda}; }

/// The simulator's deviation (degrees) on the magnetic course of true heading T.
double simulated_deviation_deg(const VoyageSetup& s, double true_deg) {
    return rad_to_deg(on_magnetic_course(s.ship, s.field, deg_to_rad(wrap_360(true_deg - s.variation_deg))).deviation_rad);
}

TEST(MonitorObservations, SteadyLegGivesOneObservationPerMinuteWithTheSimulatorsDeviation) {
    VoyageSetup s = setup();
    Voyage v(s);
    DeviationMonitor m(true_table(), fixed_variation());
    v.sail(testing::legs_on({70}, 1800), [&](double t, const nmea::Sentence& x) { m.feed(t, x); });
    m.flush();
    // 1800 s at one pair a second: 29 full windows of 60 s (the 30th is incomplete).
    EXPECT_GE(m.counts().observations, 28u);
    EXPECT_LE(m.counts().observations, 30u);
    EXPECT_EQ(m.counts().rejected_count(RejectReason::turning), 0u);
    const double expected = simulated_deviation_deg(s, 70);
    double sum = 0;
    for (const auto& o : m.observations()) {
        EXPECT_NEAR(o.compass_course_deg, 70 - 6.9 - expected, 1.5);
        EXPECT_NEAR(o.deviation_deg, expected, 1.2) << "one window";
        EXPECT_GT(o.std_error_deg, 0.0);
        EXPECT_LT(o.std_error_deg, 0.6);
        EXPECT_DOUBLE_EQ(o.variation_deg, 6.9);
        sum += o.deviation_deg;
    }
    EXPECT_NEAR(sum / static_cast<double>(m.observations().size()), expected, 0.2);
    EXPECT_EQ(m.observations().front().source, "HCHDG/HEHDT, variation fixed");
}

TEST(MonitorObservations, TurningSlowGappyAndSpeedlessSegmentsAreRejectedAndCounted) {
    VoyageSetup s = setup(2);
    Voyage v(s);
    DeviationMonitor m(true_table(), fixed_variation());
    auto feed = [&](double t, const nmea::Sentence& x) { m.feed(t, x); };
    std::vector<Leg> legs(5);
    legs[0] = testing::leg(100, 600);                     // steady: 9–10 observations
    legs[1] = testing::leg(100, 600, 12, 30);             // turning 30°/min
    legs[2] = testing::leg(90, 600, 2.0);                 // 2 kn
    legs[3] = testing::leg(90, 600, 12, 0, 10);           // a pair every 10 s: every window broken by gaps
    legs[4] = testing::leg(90, 600, 12, 0, 1, true);      // RMC without speed
    const double t0 = v.time();
    v.sail(legs, feed);
    m.flush();
    const auto& c = m.counts();
    EXPECT_GE(c.rejected_count(RejectReason::turning), 8u);
    EXPECT_GE(c.rejected_count(RejectReason::slow), 8u);
    EXPECT_GE(c.rejected_count(RejectReason::gap), 50u);
    EXPECT_GE(c.rejected_count(RejectReason::no_speed), 8u);
    EXPECT_EQ(c.rejected_count(RejectReason::no_speed) + c.rejected_count(RejectReason::slow) +
                  c.rejected_count(RejectReason::turning) + c.rejected_count(RejectReason::gap) +
                  c.rejected_count(RejectReason::spread) + c.rejected_count(RejectReason::too_few_samples) +
                  c.rejected_count(RejectReason::incomplete) + c.observations,
              c.windows);
    // Every observation comes from the steady leg (plus at most one straddling into the turn's start).
    for (const auto& o : m.observations()) EXPECT_LT(o.time_s, t0 + 660) << o.time_s - t0;
    EXPECT_GE(c.observations, 9u);
    EXPECT_LE(c.observations, 10u);
}

TEST(MonitorObservations, NorthCourseWrapsThrough360) {
    VoyageSetup s = setup(3);
    s.variation_deg = 0;
    s.yaw_amplitude_deg = 2.0;
    // A ship with small coefficients so that the compass course swings through 000°.
    s.ship = testing::ship_with(from_degrees({0.1, 0.3, 0.2, 0.2, 0.1}), lambda, field);
    Voyage v(s);
    DeviationMonitor m({from_degrees({0.1, 0.3, 0.2, 0.2, 0.1}), lambda}, fixed_variation(0));
    v.sail(testing::legs_on({0}, 1200), [&](double t, const nmea::Sentence& x) { m.feed(t, x); });
    const double expected = simulated_deviation_deg(s, 0);
    ASSERT_GE(m.observations().size(), 15u);
    for (const auto& o : m.observations()) {
        EXPECT_LT(std::abs(wrap_180(o.compass_course_deg)), 3.0) << o.compass_course_deg;
        EXPECT_LT(std::abs(wrap_180(o.true_heading_deg)), 3.0) << o.true_heading_deg;
        EXPECT_NEAR(o.deviation_deg, expected, 1.2);
    }
    // The bins on either side of north hold them, none near 180°.
    const MonitorReport r = m.report();
    EXPECT_EQ(r.bins[0].count + r.bins[35].count, m.counts().observations);
}

TEST(MonitorObservations, OutOfOrderTimesAreCountedAndDropped) {
    VoyageSetup s = setup(4);
    Voyage v(s);
    DeviationMonitor m(true_table(), fixed_variation());
    std::uint64_t sent_back = 0, k = 0;
    v.sail(testing::legs_on({200}, 1200), [&](double t, const nmea::Sentence& x) {
        m.feed(t, x);
        if (++k % 50 == 0) {  // a stale sentence from a second source, 30 s late
            m.feed(t - 30, x);
            ++sent_back;
        }
    });
    EXPECT_EQ(m.counts().out_of_order, sent_back);
    EXPECT_GE(m.counts().observations, 18u);
    const double expected = simulated_deviation_deg(s, 200);
    double sum = 0;
    for (const auto& o : m.observations()) sum += o.deviation_deg;
    EXPECT_NEAR(sum / static_cast<double>(m.observations().size()), expected, 0.25);
    // A non-finite time is counted, not fatal.
    m.feed(std::nan(""), nmea::Sentence(nmea::Hdt{}));
    EXPECT_EQ(m.counts().bad_time, 1u);
}

TEST(MonitorObservations, AbsentFieldsAreNeverZero) {
    const double t0 = 1.78e9;
    // HDG with a null heading, HDT with a null heading, THS with mode V: no pair, counted invalid.
    {
        DeviationMonitor m(true_table(), fixed_variation());
        for (int i = 0; i < 200; ++i) {
            nmea::Hdt hdt;
            hdt.heading_deg = 100.0;
            m.feed(t0 + i, hdt);
            nmea::Hdg hdg;  // heading absent
            hdg.variation_deg = 3.0;
            m.feed(t0 + i + 0.1, hdg);
        }
        m.flush();
        EXPECT_EQ(m.counts().pairs, 0u);
        EXPECT_EQ(m.counts().invalid, 200u);
        EXPECT_EQ(m.counts().observations, 0u);
    }
    {
        DeviationMonitor m(true_table(), fixed_variation());
        for (int i = 0; i < 200; ++i) {
            nmea::Ths ths;
            ths.heading_deg = 100.0;
            ths.mode = nmea::Mode::invalid;
            m.feed(t0 + i, ths);
            nmea::Hdt hdt;  // heading absent
            m.feed(t0 + i + 0.01, hdt);
            nmea::Hdg hdg;
            hdg.heading_deg = 95.0;
            m.feed(t0 + i + 0.1, hdg);
        }
        m.flush();
        EXPECT_EQ(m.counts().pairs, 0u);
        EXPECT_EQ(m.counts().unpaired, 200u);
        EXPECT_EQ(m.counts().invalid, 400u);
    }
    // RMC without speed: the window is rejected for no speed, never as slow (0 kn).
    {
        VoyageSetup s = setup(5);
        Voyage v(s);
        DeviationMonitor m(true_table(), fixed_variation());
        const Leg l = testing::leg(45, 900, 12, 0, 1, true);
        v.sail({l}, [&](double t, const nmea::Sentence& x) { m.feed(t, x); });
        EXPECT_EQ(m.counts().rejected_count(RejectReason::slow), 0u);
        EXPECT_GE(m.counts().rejected_count(RejectReason::no_speed), 13u);
    }
    // HDG variation requested but the field is null: no_variation, never 0°.
    {
        VoyageSetup s = setup(6);
        s.hdg_variation = false;
        Voyage v(s);
        MonitorOptions o;
        o.variation_source = VariationSource::hdg_field;
        DeviationMonitor m(true_table(), o);
        v.sail(testing::legs_on({45}, 900), [&](double t, const nmea::Sentence& x) { m.feed(t, x); });
        EXPECT_EQ(m.counts().observations, 0u);
        EXPECT_GE(m.counts().rejected_count(RejectReason::no_variation), 13u);
    }
    // With the field present it is used.
    {
        VoyageSetup s = setup(7);
        s.hdg_variation = true;
        Voyage v(s);
        MonitorOptions o;
        o.variation_source = VariationSource::hdg_field;
        DeviationMonitor m(true_table(), o);
        v.sail(testing::legs_on({45}, 900), [&](double t, const nmea::Sentence& x) { m.feed(t, x); });
        ASSERT_GE(m.counts().observations, 13u);
        EXPECT_NEAR(m.observations().back().variation_deg, 6.9, 1e-9);
        EXPECT_NEAR(m.observations().back().deviation_deg, simulated_deviation_deg(s, 45), 1.2);
    }
}

TEST(MonitorObservations, KnownGyroErrorIsApplied) {
    VoyageSetup s = setup(8);
    s.gyro_error_deg = 1.0;  // the gyro reads 1° low
    auto run = [&](double option) {
        Voyage v(s);
        MonitorOptions o = fixed_variation();
        o.gyro_error_deg = option;
        DeviationMonitor m(true_table(), o);
        v.sail(testing::legs_on({300}, 1800), [&](double t, const nmea::Sentence& x) { m.feed(t, x); });
        double sum = 0;
        for (const auto& ob : m.observations()) sum += ob.deviation_deg;
        return sum / static_cast<double>(m.observations().size());
    };
    const double expected = simulated_deviation_deg(s, 300);
    EXPECT_NEAR(run(1.0), expected, 0.2);
    EXPECT_NEAR(run(0.0), expected - 1.0, 0.2);
}

TEST(MonitorObservations, HdmIsUsedOnlyWhenDeclaredUncorrected) {
    const double t0 = 1.78e9;
    for (const bool declared : {false, true}) {
        MonitorOptions o = fixed_variation(0);
        o.hdm_is_uncorrected = declared;
        o.min_speed_knots = 0;
        DeviationMonitor m(true_table(), o);
        for (int i = 0; i < 300; ++i) {
            nmea::Hdt hdt;
            hdt.heading_deg = 120.0;
            m.feed(t0 + i, hdt);
            nmea::Hdm hdm;
            hdm.heading_deg = 118.0;
            m.feed(t0 + i + 0.1, hdm);
        }
        if (declared) {
            ASSERT_GE(m.counts().observations, 4u);
            EXPECT_NEAR(m.observations().back().deviation_deg, 2.0, 1e-9);
        } else {
            EXPECT_EQ(m.counts().observations, 0u);
            EXPECT_EQ(m.counts().ignored, 300u);
        }
    }
}

std::string sentence(const std::string& body) { return fmt::format("${}*{:02X}\r\n", body, nmea::checksum(body)); }


TEST(MonitorObservations, NmeaTextParsedAndWmmVariationAtTheGnssPosition) {
    const GeomagneticModel wmm = GeomagneticModel::wmm2025();
    VoyageSetup s = setup(9);
    s.lat_deg = 54.4;
    s.lon_deg = 18.7;
    s.variation_at = [&](double lat, double lon) { return wmm.field(lat, lon, 0, 2026.5).declination; };
    s.date = {2026, 7, 2};  // 2026.5
    Voyage v(s);
    MonitorOptions o;  // variation from WMM (the monitor's own copy) at the RMC position and date
    o.model = wmm;
    DeviationMonitor m(true_table(), o);
    nmea::ParseStats stats;
    v.sail(testing::legs_on({135}, 1800), [&](double t, const nmea::Sentence& x) {
        std::string line;
        if (const auto* h = std::get_if<nmea::Hdt>(&x))
            line = sentence(fmt::format("HEHDT,{:.1f},T", *h->heading_deg));
        else if (const auto* g = std::get_if<nmea::Hdg>(&x))
            line = sentence(fmt::format("HCHDG,{:.1f},,,,", *g->heading_deg));
        else if (const auto* r = std::get_if<nmea::Rot>(&x))
            line = sentence(fmt::format("HEROT,{:.1f},A", *r->rate_deg_per_min));
        else if (const auto* c = std::get_if<nmea::Rmc>(&x)) {
            const double lat = *c->latitude_deg, lon = *c->longitude_deg;
            const int la = static_cast<int>(lat), lo = static_cast<int>(lon);
            line = sentence(fmt::format("GPRMC,120000.00,A,{:02d}{:07.4f},N,{:03d}{:07.4f},E,{:.1f},{:.1f},020726,,,A", la,
                                        (lat - la) * 60, lo, (lon - lo) * 60, *c->speed_knots, *c->course_true_deg));
        }
        ASSERT_FALSE(line.empty());
        const nmea::ParseResult p = nmea::parse_sentence(line);
        stats.count(p);
        ASSERT_TRUE(p.ok()) << line << ": " << nmea::describe(p.reason());
        m.feed(t, p.sentence());
    });
    EXPECT_EQ(stats.refused_total(), 0u);
    ASSERT_GE(m.counts().observations, 28u);
    const double var = wmm.field(54.4, 18.7, 0, 2026.5).declination;
    EXPECT_NEAR(m.observations().back().variation_deg, var, 1e-3);
    EXPECT_NEAR(*m.observations().back().latitude_deg, 54.4, 1e-4);
    s.variation_deg = var;
    double sum = 0;
    for (const auto& ob : m.observations()) sum += ob.deviation_deg;
    EXPECT_NEAR(sum / static_cast<double>(m.observations().size()), simulated_deviation_deg(s, 135), 0.25);
    EXPECT_EQ(m.report().date, "2026-07-02");
}

TEST(MonitorObservations, NoPositionOrDateMeansNoWmmVariation) {
    const double t0 = 1.78e9;
    MonitorOptions o;  // WMM
    o.min_speed_knots = 0;
    DeviationMonitor m(true_table(), o);
    for (int i = 0; i < 400; ++i) {
        nmea::Hdt hdt;
        hdt.heading_deg = 10.0;
        m.feed(t0 + i, hdt);
        nmea::Hdg hdg;
        hdg.heading_deg = 5.0;
        m.feed(t0 + i + 0.1, hdg);
    }
    EXPECT_EQ(m.counts().observations, 0u);
    EXPECT_GE(m.counts().rejected_count(RejectReason::no_position), 5u);
}

TEST(MonitorObservations, BadOptionsAreRefused) {
    MonitorOptions o = fixed_variation();
    o.bin_width_deg = 7;
    EXPECT_THROW((void)DeviationMonitor(true_table(), o), InputError);
    o = fixed_variation();
    o.window_s = 0;
    EXPECT_THROW((void)DeviationMonitor(true_table(), o), InputError);
    EXPECT_THROW((void)DeviationMonitor({truth, 0.0}, fixed_variation()), InputError);
}

}  // namespace observations
}  // namespace binnacle
