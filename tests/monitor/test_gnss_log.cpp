// The legs of a GNSS swing found in an NMEA log (monitor/gnss_log.hpp): on the simulated swing of
// examples/voyage_gnss_swing.json (no gyro, a current) the legs found are the voyage's eight legs with the
// turns left out, and gnss_swing on them recovers the voyage's current and the ship's B and C; hand-made
// feeds for the rules (gaps, 0/360, one leg, HDM, a gyro present, too slow, no compass, no GNSS); the real
// device logs do not crash the finder and give a clear answer.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "binnacle/core/angle.hpp"
#include "binnacle/core/error.hpp"
#include "binnacle/core/gnss_swing.hpp"
#include "binnacle/monitor/gnss_log.hpp"
#include "binnacle/sea/geomagnetism.hpp"
#include "binnacle/simulation/voyage.hpp"
#include "binnacle/simulation/voyage_file.hpp"

namespace binnacle {
namespace gnss_log_test {

namespace fs = std::filesystem;

std::string read_text(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    if (!in) throw InputError("cannot read", p.string());
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// The simulated swing's log, written once to a temporary file, and the voyage's truth once a second.
struct SimulatedSwing {
    fs::path log;
    std::vector<voyage::Truth> truth;
};

const SimulatedSwing& simulated_swing() {
    static const SimulatedSwing s = [] {
        SimulatedSwing out;
        const fs::path file = fs::path(BINNACLE_EXAMPLES_DIR) / "voyage_gnss_swing.json";
        const voyage::VoyageFile vf = voyage::parse_voyage_file(read_text(file), file.string(), file.parent_path(),
                                                                [](const std::string& p) { return read_text(p); });
        const voyage::Voyage v(vf.spec, GeomagneticModel("wmm2025", BINNACLE_WMM_DATA_DIR));
        out.log = fs::temp_directory_path() / fmt::format("binnacle_gnss_log_test_{}.nmea", ::getpid());
        std::ofstream f(out.log, std::ios::binary);
        v.run([&](std::string_view line) { f << line; }, [&](const voyage::Truth& t) { out.truth.push_back(t); });
        return out;
    }();
    return s;
}

// The voyage file's legs: 300 s each from the start (2026-06-01T06:00:00Z), leg 0 on 000° True without a
// turn, each later one starting with a 45° turn to starboard at 60°/min with a 10-s ramp: 45 + 10 = 55 s.
constexpr double voyage_start_s = 1780293600.0;  // 2026-06-01T06:00:00Z
constexpr double leg_s = 300, turn_s = 55;

TEST(GnssLog, SimulatedSwingGivesTheEightLegsWithoutTheTurns) {
    const SimulatedSwing& sim = simulated_swing();
    GnssLogOptions o;
    o.sender_variation = true;
    const GnssLogLegs r = find_gnss_legs(sim.log.string(), o);
    ASSERT_EQ(r.legs.size(), 8U);
    ASSERT_EQ(r.spans.size(), 8U);
    EXPECT_EQ(r.summary.compass_source, "HCHDG");
    EXPECT_EQ(r.summary.gnss_source, "GPRMC");
    EXPECT_FALSE(r.summary.gyro_present);
    for (const GnssLogRejection& x : r.summary.rejected)
        ADD_FAILURE() << to_string(x.reason) << " " << x.start_s - voyage_start_s << "–" << x.end_s - voyage_start_s
                      << " s on " << x.compass_course_deg;
    for (std::size_t i = 0; i < 8; ++i) {
        const GnssLeg& leg = r.legs[i];
        const GnssLogLegSpan& sp = r.spans[i];
        const double leg_start = voyage_start_s + leg_s * static_cast<double>(i);
        const double steady_start = leg_start + (i == 0 ? 0.0 : turn_s);
        // The turns excluded: the stretch starts where the heading comes within 3° of the new course, in the
        // turn's last ramp (10 s: the rate taken off at 0.1°/s², 5° in all), so the leg starts at least
        // 20 − 10 s after the turn's end; it ends before the next turn (and no second of it is in a turn,
        // below).
        EXPECT_GE(sp.start_s - steady_start, 10.0) << "leg " << i;
        EXPECT_LE(sp.end_s, leg_start + leg_s) << "leg " << i;
        EXPECT_GE(sp.end_s - sp.start_s, 200.0) << "leg " << i;
        // The compass course: the truth's noise-free compass heading averaged over the leg's seconds.
        double s = 0, c = 0;
        for (const voyage::Truth& t : sim.truth) {
            const double ts = voyage_start_s + t.kinematics.t_s;
            if (ts < sp.start_s || ts > sp.end_s) continue;
            s += std::sin(deg_to_rad(t.compass_heading_deg));
            c += std::cos(deg_to_rad(t.compass_heading_deg));
            EXPECT_FALSE(t.kinematics.turning) << "leg " << i << " at " << t.kinematics.t_s;
        }
        const double truth_kk = wrap_360(rad_to_deg(std::atan2(s, c)));
        EXPECT_NEAR(wrap_180(leg.compass_course_deg - truth_kk), 0.0, 0.5) << "leg " << i;
        EXPECT_EQ(leg.n, static_cast<int>(std::lround(sp.end_s - sp.start_s)) + 1) << "leg " << i;  // 1 Hz RMC
        ASSERT_TRUE(leg.cog_sd_deg && leg.sog_sd_kn);
        ASSERT_TRUE(sp.latitude_deg && sp.longitude_deg && sp.sender_variation_deg);
        EXPECT_NEAR(*sp.latitude_deg, 54.6, 0.1);
        EXPECT_NEAR(*sp.longitude_deg, 18.85, 0.15);
        EXPECT_EQ(leg.note, fmt::format("log lines {}\u2013{}", sp.first_line, sp.last_line));
        EXPECT_EQ(leg.line, sp.first_line);
    }
}

TEST(GnssLog, SimulatedSwingRecoversTheCurrentAndBC) {
    const SimulatedSwing& sim = simulated_swing();
    GnssLogOptions o;
    o.sender_variation = true;
    const GnssLogLegs r = find_gnss_legs(sim.log.string(), o);
    ASSERT_EQ(r.legs.size(), 8U);
    const GnssSwing sw = gnss_swing(r.legs);
    // The voyage file's current: 0.8 kn towards 060° True, i.e. east 0.8 sin 60°, north 0.8 cos 60°.
    const double east = 0.69282032, north = 0.4;
    ASSERT_TRUE(sw.current.east_sd_kn && sw.current.north_sd_kn);
    EXPECT_NEAR(sw.current.east_kn, east, 3 * *sw.current.east_sd_kn);
    EXPECT_NEAR(sw.current.north_kn, north, 3 * *sw.current.north_sd_kn);
    EXPECT_NEAR(sw.speed_kn, 6.0, 3 * sw.speed_sd_kn.value_or(0.05) + 0.05);
    // The ship's exact B and C at the swing's place and time (examples/ship.json in WMM2025's field there,
    // the voyage's truth record, columns B_deg and C_deg, over the swing: they change by < 0.001°).
    const double B = 0.9844, C = -1.3687;  // 0.983944…0.984778 and −1.369174…−1.368280
    ASSERT_TRUE(sw.swing.std_errors);
    EXPECT_NEAR(rad_to_deg(sw.swing.coefficients.B), B, 3 * rad_to_deg(sw.swing.std_errors->B) + 0.1);
    EXPECT_NEAR(rad_to_deg(sw.swing.coefficients.C), C, 3 * rad_to_deg(sw.swing.std_errors->C) + 0.1);
}

// ---------------------------------------------------------------------------------------------------
// Hand-made feeds

nmea::Talker talker(const char* t) { return {{t[0], t[1]}}; }

nmea::Sentence hdg(double h, std::optional<double> var = std::nullopt) {
    nmea::Hdg s;
    s.talker = talker("HC");
    s.heading_deg = h;
    s.variation_deg = var;
    return s;
}

nmea::Sentence rmc(double cog, double sog, double lat = 50, double lon = -4) {
    nmea::Rmc s;
    s.talker = talker("GP");
    s.status = nmea::Status::valid;
    s.course_true_deg = cog;
    s.speed_knots = sog;
    s.latitude_deg = lat;
    s.longitude_deg = lon;
    return s;
}

/// A feed of 1-Hz compass and GNSS samples; heading(t), cog(t), sog(t); `skip(t)` leaves a second out.
struct Feed {
    GnssLegFinder finder;
    long line = 0;
    explicit Feed(GnssLogOptions o = {}) : finder(o) {}
    template <class H, class G, class S, class K>
    void run(double t0, double t1, H heading, G cog, S sog, K skip, bool gnss = true, bool compass = true) {
        for (double t = t0; t < t1; t += 1) {
            if (skip(t)) continue;
            if (compass) finder.feed(t, hdg(heading(t)), ++line);
            if (gnss) finder.feed(t, rmc(cog(t), sog(t)), ++line);
        }
    }
    template <class H>
    void steady(double t0, double t1, H heading, double cog, double sog, bool gnss = true, bool compass = true) {
        run(t0, t1, heading, [=](double) { return cog; }, [=](double) { return sog; }, [](double) { return false; }, gnss,
            compass);
    }
};

auto constant(double v) {
    return [v](double) { return v; };
}

TEST(GnssLog, NoCompassIsRefused) {
    Feed f;
    f.steady(0, 300, constant(90), 95, 6, true, false);
    try {
        (void)f.finder.finish("log.nmea");
        FAIL() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.source(), "log.nmea");
        EXPECT_NE(std::string(e.reason()).find("no compass heading"), std::string::npos) << e.reason();
    }
}

TEST(GnssLog, NoGnssIsRefused) {
    Feed f;
    f.steady(0, 300, constant(90), 95, 6, false, true);
    try {
        (void)f.finder.finish("log.nmea");
        FAIL() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.reason()).find("no GNSS course and speed"), std::string::npos) << e.reason();
    }
}

TEST(GnssLog, OneLegOnlyIsOneLegAndTheSwingRefusesIt) {
    Feed f;
    f.steady(0, 200, constant(90), 96, 6.5);
    const GnssLogLegs r = f.finder.finish("log");
    ASSERT_EQ(r.legs.size(), 1U);
    // Samples 20…199 s (the first 20 s dropped): 180 of each.
    EXPECT_EQ(r.legs[0].n, 180);
    EXPECT_NEAR(r.legs[0].compass_course_deg, 90, 1e-9);
    EXPECT_NEAR(r.legs[0].cog_deg, 96, 1e-9);
    EXPECT_NEAR(r.legs[0].sog_kn, 6.5, 1e-9);
    EXPECT_NEAR(*r.legs[0].cog_sd_deg, 0, 1e-9);
    EXPECT_DOUBLE_EQ(r.spans[0].start_s, 20);
    EXPECT_DOUBLE_EQ(r.spans[0].end_s, 199);
    // Lines: two a second from line 1; second 20's HDG is line 41, second 199's RMC line 400.
    EXPECT_EQ(r.spans[0].first_line, 41);
    EXPECT_EQ(r.spans[0].last_line, 400);
    EXPECT_EQ(r.legs[0].note, "log lines 41\u2013400");
    EXPECT_THROW((void)gnss_swing(r.legs), InputError);
}

TEST(GnssLog, TheGroundVelocityIsTheVectorMean) {
    // COG alternating 80° and 100° at SOG 6 and 4: the vector mean is not (90°, 5 kn). By hand: east
    // (6 sin 80° + 4 sin 100°)/2 = 4.92403877, north (6 cos 80° + 4 cos 100°)/2 = 0.17364818:
    // COG = atan2(4.92403877, 0.17364818) = 87.98029°, SOG = 4.92709970.
    Feed f;
    f.run(0, 201, constant(90), [](double t) { return std::fmod(t, 2.0) < 1 ? 80.0 : 100.0; },
          [](double t) { return std::fmod(t, 2.0) < 1 ? 6.0 : 4.0; }, [](double) { return false; });
    const GnssLogLegs r = f.finder.finish("log");
    ASSERT_EQ(r.legs.size(), 1U);
    EXPECT_EQ(r.legs[0].n, 181);  // 20…200 s: 91 at 80°, 90 at 100°
    // With 91 and 90: east = (91·6 sin 80° + 90·4 sin 100°)/181, north = (91·6 cos 80° + 90·4 cos 100°)/181.
    const double e = (91 * 6 * 0.98480775 + 90 * 4 * 0.98480775) / 181, n = (91 * 6 * 0.17364818 - 90 * 4 * 0.17364818) / 181;
    EXPECT_NEAR(r.legs[0].cog_deg, rad_to_deg(std::atan2(e, n)), 1e-6);
    EXPECT_NEAR(r.legs[0].sog_kn, std::hypot(e, n), 1e-6);
    EXPECT_LT(r.legs[0].cog_deg, 89.0);
}

TEST(GnssLog, ZeroThreeSixtyCrossingIsOneLegOnNorth) {
    // A leg on 000 whose heading wanders 358°–002° (a 4° sine of 60 s): one leg, course ≈ 0.
    Feed f;
    f.run(0, 300, [](double t) { return wrap_360(2.0 * std::sin(2 * pi * t / 60.0)); }, constant(5), constant(6),
          [](double) { return false; });
    const GnssLogLegs r = f.finder.finish("log");
    ASSERT_EQ(r.legs.size(), 1U);
    EXPECT_NEAR(wrap_180(r.legs[0].compass_course_deg), 0.0, 0.1);
    EXPECT_EQ(r.legs[0].n, 280);
    EXPECT_NEAR(r.spans[0].heading_sd_deg, std::sqrt(2.0), 0.05);  // a sine of amplitude 2: rms 2/√2
}

TEST(GnssLog, AGapSplitsALegOnTheSameCourse) {
    // 400 s on 090 with 30 s of nothing at 200–229 s: two legs, 20…199 and 250…399.
    Feed f;
    f.run(0, 400, constant(90), constant(93), constant(6), [](double t) { return t >= 200 && t < 230; });
    const GnssLogLegs r = f.finder.finish("log");
    ASSERT_EQ(r.legs.size(), 2U);
    EXPECT_DOUBLE_EQ(r.spans[0].start_s, 20);
    EXPECT_DOUBLE_EQ(r.spans[0].end_s, 199);
    EXPECT_DOUBLE_EQ(r.spans[1].start_s, 250);
    EXPECT_DOUBLE_EQ(r.spans[1].end_s, 399);
    EXPECT_NEAR(r.legs[0].compass_course_deg, 90, 1e-9);
    EXPECT_NEAR(r.legs[1].compass_course_deg, 90, 1e-9);
}

TEST(GnssLog, AGnssGapAloneSplitsTheLeg) {
    // The compass unbroken, the GNSS silent at 150–179 s: the stretch is one, its GNSS two runs.
    Feed f;
    f.steady(0, 150, constant(90), 93, 6);
    f.steady(150, 180, constant(90), 93, 6, false, true);
    f.steady(180, 350, constant(90), 93, 6);
    const GnssLogLegs r = f.finder.finish("log");
    ASSERT_EQ(r.legs.size(), 2U);
    EXPECT_EQ(r.summary.gnss_splits, 1);
    EXPECT_DOUBLE_EQ(r.spans[0].end_s, 149);
    EXPECT_DOUBLE_EQ(r.spans[1].start_s, 180);
}

TEST(GnssLog, ATurnIsLeftOutAndShortAndSlowStretchesAreCounted) {
    GnssLogOptions o;
    Feed f(o);
    f.steady(0, 150, constant(90), 95, 6);                                        // a leg: 20…149
    f.run(150, 240, [](double t) { return 90.0 + (t - 150); }, [](double t) { return 95.0 + (t - 150); }, constant(6),
          [](double) { return false; });                                          // turning 1°/s to 180
    f.steady(240, 300, constant(180), 185, 6);                                    // 60 s: 40 s after settling
    f.run(300, 390, [](double t) { return 180.0 + (t - 300); }, [](double t) { return 185.0 + (t - 300); }, constant(6),
          [](double) { return false; });                                          // turning to 270
    f.steady(390, 600, constant(270), 275, 0.4);                                  // steady but too slow
    const GnssLogLegs r = f.finder.finish("log");
    ASSERT_EQ(r.legs.size(), 1U);
    EXPECT_DOUBLE_EQ(r.spans[0].start_s, 20);
    EXPECT_LE(r.spans[0].end_s, 153);  // at most the turn's first 3°
    EXPECT_EQ(r.summary.rejected_count(GnssLogRejection::Reason::too_short), 1);
    EXPECT_EQ(r.summary.rejected_count(GnssLogRejection::Reason::slow), 1);
    EXPECT_GT(r.summary.turn_fragments, 10);
}

TEST(GnssLog, NoLegAtAllIsAClearError) {
    Feed f;
    f.steady(0, 300, constant(90), 95, 0.3);
    try {
        (void)f.finder.finish("slow.nmea");
        FAIL() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.reason()).find("no steady leg"), std::string::npos) << e.reason();
        EXPECT_NE(std::string(e.reason()).find("1 too slow"), std::string::npos) << e.reason();
    }
}

TEST(GnssLog, HdmNeedsToBeDeclaredUncorrected) {
    auto feed = [](GnssLegFinder& f) {
        long line = 0;
        for (double t = 0; t < 200; t += 1) {
            nmea::Hdm m;
            m.talker = talker("HC");
            m.heading_deg = 45;
            f.feed(t, m, ++line);
            f.feed(t, rmc(50, 6), ++line);
        }
    };
    GnssLegFinder plain;
    feed(plain);
    try {
        (void)plain.finish("hdm.nmea");
        FAIL() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.reason()).find("HDM"), std::string::npos) << e.reason();
    }
    GnssLogOptions o;
    o.hdm_is_uncorrected = true;
    GnssLegFinder declared(o);
    feed(declared);
    const GnssLogLegs r = declared.finish("hdm.nmea");
    ASSERT_EQ(r.legs.size(), 1U);
    EXPECT_EQ(r.summary.compass_source, "HCHDM");
}

TEST(GnssLog, AGyroIsNotUsedButSaid) {
    Feed f;
    for (double t = 0; t < 200; t += 1) {
        nmea::Hdt h;
        h.talker = talker("HE");
        h.heading_deg = 200;  // whatever it says, the legs are the compass's
        f.finder.feed(t, h, ++f.line);
        f.finder.feed(t, hdg(90, -2.5), ++f.line);
        f.finder.feed(t, rmc(95, 6), ++f.line);
    }
    const GnssLogLegs r = f.finder.finish("log");
    EXPECT_TRUE(r.summary.gyro_present);
    EXPECT_EQ(r.summary.gyro_source, "HEHDT");
    ASSERT_EQ(r.legs.size(), 1U);
    EXPECT_NEAR(r.legs[0].compass_course_deg, 90, 1e-9);
    ASSERT_TRUE(r.spans[0].sender_variation_deg);
    EXPECT_DOUBLE_EQ(*r.spans[0].sender_variation_deg, -2.5);
    EXPECT_FALSE(r.legs[0].variation_deg);  // sender_variation off by default
}

TEST(GnssLog, VtgWhenThereIsNoRmcVelocity) {
    GnssLegFinder f;
    long line = 0;
    for (double t = 0; t < 200; t += 1) {
        f.feed(t, hdg(300), ++line);
        nmea::Vtg v;
        v.talker = talker("GN");
        v.course_true_deg = 310;
        v.speed_knots = 7;
        f.feed(t, v, ++line);
    }
    const GnssLogLegs r = f.finish("log");
    ASSERT_EQ(r.legs.size(), 1U);
    EXPECT_EQ(r.summary.gnss_source, "GNVTG");
    EXPECT_NEAR(r.legs[0].cog_deg, 310, 1e-9);
    EXPECT_FALSE(r.spans[0].latitude_deg);
}

TEST(GnssLog, BadOptionsAreRefused) {
    GnssLogOptions o;
    o.heading_tolerance_deg = 0;
    EXPECT_THROW(GnssLegFinder{o}, InputError);
    o = {};
    o.max_gap_s = -1;
    EXPECT_THROW(GnssLegFinder{o}, InputError);
    o = {};
    o.min_samples = 1;
    EXPECT_THROW(GnssLegFinder{o}, InputError);
}

TEST(GnssLog, AMissingFileIsAnInputError) {
    EXPECT_THROW((void)find_gnss_legs("/nonexistent/binnacle/log.nmea"), InputError);
}

// ---------------------------------------------------------------------------------------------------
// Real device logs (tests/data/nmea-real): a clear answer, never a crash. Each is a short capture, none a
// swing: the B&G Zeus² log (SDHDG and RMC, 1457 headings) and the others (no compass HDG, or no GNSS
// velocity) end in an InputError that names the file and says what is missing.

TEST(GnssLog, RealLogsGiveAClearAnswer) {
    fs::path dir = BINNACLE_NMEA_REAL_DIR;
    if (const char* env = std::getenv("BINNACLE_NMEA_REAL_DIR"); env && *env) dir = env;
    if (!fs::is_directory(dir)) GTEST_SKIP() << "no real logs at " << dir;
    int files = 0;
    for (const auto& e : fs::directory_iterator(dir)) {
        const std::string name = e.path().filename().string();
        if (!e.is_regular_file() || name.ends_with(".md")) continue;
        ++files;
        try {
            const GnssLogLegs r = find_gnss_legs(e.path().string());
            EXPECT_FALSE(r.legs.empty()) << name;
            EXPECT_EQ(r.legs.size(), r.spans.size()) << name;
        } catch (const InputError& err) {
            EXPECT_EQ(err.source(), e.path().string()) << name;
            const std::string why = err.reason();
            EXPECT_TRUE(why.find("no compass heading") != std::string::npos ||
                        why.find("no GNSS course") != std::string::npos || why.find("no steady leg") != std::string::npos ||
                        why.find("HDM") != std::string::npos)
                << name << ": " << why;
        }
    }
    EXPECT_EQ(files, 8);
}

}  // namespace gnss_log_test
}  // namespace binnacle
