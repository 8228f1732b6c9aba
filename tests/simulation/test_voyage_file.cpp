// The voyage file (binnacle/simulation/voyage_file.hpp), in-process: a valid file gives the Spec it
// describes (the numbers written here by hand: the start's Unix time counted from the calendar, the
// units converted by hand), a ship file named by the voyage is found beside it, and every hostile file is
// an InputError naming the file, the key and the reason.
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>

#include "binnacle/core/angle.hpp"
#include "binnacle/core/error.hpp"
#include "binnacle/sea/geomagnetism.hpp"
#include "binnacle/simulation/voyage.hpp"
#include "binnacle/simulation/voyage_file.hpp"
#include "small_voyage.hpp"

namespace {

using namespace binnacle;
using namespace binnacle::voyage;
using nlohmann::json;

/// A reader that knows one ship file, "dir/ship.json", and refuses every other path as read_input would.
std::string read_one_ship(const std::string& path) {
    if (path == "dir/ship.json") return R"({"H": 1, "a": -0.04, "e": -0.06, "P": 250, "R": 30})";
    throw InputError("cannot open: No such file or directory", path);
}

VoyageFile parse(const std::string& text) { return parse_voyage_file(text, "v.json", "dir", read_one_ship); }

std::string error_of(const std::string& text) {
    try {
        (void)parse(text);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

using binnacle::testing::small_voyage;

TEST(VoyageFile, ASmallVoyageGivesTheSpecItDescribes) {
    const VoyageFile f = parse(small_voyage().dump());
    const Spec& s = f.spec;
    EXPECT_EQ(s.ship.horizontal.a, -0.05);
    EXPECT_EQ(s.ship.horizontal.e, -0.09);
    EXPECT_EQ(s.ship.horizontal.P, 300.0);
    EXPECT_EQ(s.ship.horizontal.Q, -200.0);
    // 2026-06-01 is day 20 605 since 1970-01-01 (56 years with 14 leap days, then 151 days of 2026).
    EXPECT_EQ(s.start_unix_ms, (20605LL * 86400 + 4 * 3600) * 1000);
    EXPECT_DOUBLE_EQ(s.start.lat_deg, 54.5);
    EXPECT_EQ(s.start.lon_deg, 18.9);
    ASSERT_EQ(s.route.legs.size(), 2u);
    EXPECT_TRUE(s.route.waypoints.empty());
    EXPECT_EQ(s.route.legs[0].course_deg, 90.0);
    EXPECT_EQ(s.route.legs[0].speed_kn, 12.0);
    EXPECT_EQ(s.route.legs[0].duration_s, 300.0);
    EXPECT_EQ(s.route.legs[0].turn, TurnDirection::shortest);
    EXPECT_EQ(s.route.legs[1].course_deg, 180.0);
    EXPECT_EQ(s.route.legs[1].duration_s, 300.0);  // 5 min
    EXPECT_EQ(s.route.legs[1].turn, TurnDirection::starboard);
    EXPECT_TRUE(s.sensors.compass.enabled);
    EXPECT_EQ(s.sensors.compass.rate_hz, 10.0);
    EXPECT_EQ(s.sensors.gyro.error_deg, 0.5);
    EXPECT_TRUE(s.sensors.rot.enabled);
    EXPECT_TRUE(s.sensors.gnss.enabled);
    EXPECT_FALSE(s.sensors.magnetometer.enabled);  // absent = off
    EXPECT_FALSE(f.seed_given);
    EXPECT_FALSE(f.timestamps_given);
    EXPECT_EQ(s.seed, 1u);
    EXPECT_EQ(s.timestamps, Timestamps::iso);
}

TEST(VoyageFile, WaypointsMotionSensorsDriftSeedAndTimestamps) {
    const VoyageFile f = parse(R"({
      "ship": "ship.json",
      "start": {"time": "2026-06-01T00:00:00Z", "lat": 54, "lon": "18°30'E"},
      "waypoints": [{"lat": 54.5, "lon": 19, "speed_kn": 10}, {"lat": 55, "lon": 19.5, "name": "B"}],
      "track": "rhumb",
      "motion": {"rate_of_turn_deg_per_min": 30, "turn_ramp_s": 5, "yaw_sd_deg": 0.3, "roll_amplitude_deg": 4, "trim_deg": -1},
      "sensors": {"compass": false, "gyro": {"sentences": ["THS"]}, "rot": null,
                  "gnss": {"sentences": ["GGA", "ZDA"], "satellites": 7, "talker": "GN"},
                  "magnetometer": {"noise_sd_nT": 5}},
      "drift": [{"after_h": 1, "dP_nT": 50}, {"after_min": 90, "dR_nT": -10}],
      "seed": 42, "timestamps": "unix", "allow_outside_model": true
    })");
    const Spec& s = f.spec;
    // The ship file beside the voyage file (dir/ship.json), its own field ignored for the voyage.
    EXPECT_EQ(s.ship.horizontal.a, -0.04);
    EXPECT_EQ(s.ship.horizontal.P, 250.0);
    EXPECT_EQ(s.ship.R, 30.0);
    EXPECT_EQ(s.start.lon_deg, 18.5);
    ASSERT_EQ(s.route.waypoints.size(), 2u);
    EXPECT_EQ(s.route.waypoints[1].position.lat_deg, 55.0);
    EXPECT_EQ(s.route.waypoints[1].speed_kn, 10.0);  // later waypoints keep the speed
    EXPECT_EQ(s.route.track, Track::rhumb);
    EXPECT_DOUBLE_EQ(s.motion.rate_of_turn_deg_per_s, 0.5);  // 30°/min
    EXPECT_EQ(s.motion.turn_ramp_s, 5.0);
    EXPECT_EQ(s.motion.roll_amplitude_deg, 4.0);
    EXPECT_EQ(s.motion.trim_deg, -1.0);
    EXPECT_FALSE(s.sensors.compass.enabled);
    EXPECT_TRUE(s.sensors.gyro.enabled);
    EXPECT_FALSE(s.sensors.gyro.hdt);
    EXPECT_TRUE(s.sensors.gyro.ths);
    EXPECT_FALSE(s.sensors.rot.enabled);
    EXPECT_FALSE(s.sensors.gnss.rmc);
    EXPECT_TRUE(s.sensors.gnss.gga);
    EXPECT_FALSE(s.sensors.gnss.vtg);
    EXPECT_TRUE(s.sensors.gnss.zda);
    EXPECT_EQ(s.sensors.gnss.satellites, 7);
    EXPECT_EQ(s.sensors.gnss.talker, "GN");
    EXPECT_TRUE(s.sensors.magnetometer.enabled);
    EXPECT_EQ(s.sensors.magnetometer.noise_sd_nT, 5.0);
    ASSERT_EQ(s.drifts.size(), 2u);
    EXPECT_EQ(s.drifts[0].after_s, 3600.0);
    EXPECT_EQ(s.drifts[0].dP_nT, 50.0);
    EXPECT_EQ(s.drifts[1].after_s, 5400.0);
    EXPECT_EQ(s.drifts[1].dR_nT, -10.0);
    EXPECT_TRUE(f.seed_given);
    EXPECT_EQ(s.seed, 42u);
    EXPECT_TRUE(f.timestamps_given);
    EXPECT_EQ(s.timestamps, Timestamps::unix_seconds);
    EXPECT_TRUE(s.allow_outside_model);
}

TEST(VoyageFile, TheTimestampNames) {
    EXPECT_EQ(parse_timestamps("iso", "x", "f"), Timestamps::iso);
    EXPECT_EQ(parse_timestamps("unix", "x", "f"), Timestamps::unix_seconds);
    EXPECT_EQ(parse_timestamps("none", "x", "f"), Timestamps::none);
    try {
        (void)parse_timestamps("local", "--timestamps", "");
        ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "--timestamps: \"local\": expected iso, unix or none");
    }
}

TEST(VoyageFile, HostileFilesNameTheFileTheKeyAndTheReason) {
    auto broken = [](auto change) {
        json j = small_voyage();
        change(j);
        return error_of(j.dump());
    };
    EXPECT_EQ(error_of("[1, 2]"), "v.json: expected a JSON object describing the voyage");
    for (const std::string& text : {std::string("{"), std::string(R"({"ship": NaN})"), std::string(),
                                    std::string("\x1f\x8b\x08\x00\xff", 5)}) {
        SCOPED_TRACE(text);
        EXPECT_EQ(error_of(text).rfind("v.json: not valid JSON (", 0), 0u) << error_of(text);
    }
    EXPECT_EQ(broken([](json& j) { j.erase("ship"); }),
              "v.json: field 'ship': missing: the ship's Poisson parameters (an object) or the path of a ship file");
    EXPECT_EQ(broken([](json& j) { j["ship"] = "no_such_ship.json"; }),
              "dir/no_such_ship.json: cannot open: No such file or directory");
    EXPECT_EQ(broken([](json& j) { j["ship"] = ""; }), "v.json: field 'ship': an empty file name");
    EXPECT_EQ(broken([](json& j) { j["ship"] = 5; }),
              "v.json: field 'ship': must be the path of a ship file or an object with the ship's Poisson parameters");
    EXPECT_EQ(broken([](json& j) { j["ship"]["P"] = "300"; }), "v.json: field 'ship.P': must be a number");
    EXPECT_EQ(broken([](json& j) { j["ship"]["X"] = 1; }).rfind("v.json: field 'ship.X': unknown key (known: name, ", 0), 0u);
    EXPECT_EQ(broken([](json& j) { j.erase("start"); }),
              "v.json: field 'start': missing: {\"time\": \"2026-06-01T04:00:00Z\", \"lat\": …, \"lon\": …}");
    EXPECT_EQ(broken([](json& j) { j.erase("legs"); }),
              "v.json: field 'legs': give either \"legs\" or \"waypoints\", exactly one of them");
    EXPECT_EQ(broken([](json& j) { j["legs"] = "east"; }),
              "v.json: field 'legs': must be a non-empty array of {course_deg, speed_kn, duration_s}");
    EXPECT_EQ(broken([](json& j) { j["legs"][0]["speed"] = 3; }),
              "v.json: field 'legs[0].speed': unknown key (known: course_deg, speed_kn, duration_s, duration_min, "
              "duration_h, turn, note)");
    EXPECT_EQ(broken([](json& j) { j["motion"] = json::parse(R"({"wobble": 1})"); }).rfind(
                  "v.json: field 'motion.wobble': unknown key (known: rate_of_turn_deg_per_s, ", 0),
              0u);
    EXPECT_EQ(broken([](json& j) { j["ship"]["a"] = -3; }),
              "v.json: field 'ship.a': these a and e give a shielding factor λ = 1 + (a+e)/2 ≤ 0");
    EXPECT_EQ(broken([](json& j) { j["ship"]["lambda"] = 0.9; }),
              "v.json: field 'ship.lambda': only with coefficients (Poisson parameters give λ = 1 + (a+e)/2)");
    EXPECT_EQ(broken([](json& j) { j["start"].erase("time"); }),
              "v.json: field 'start.time': missing: the UTC time of the start, e.g. \"2026-06-01T04:00:00Z\"");
    EXPECT_EQ(broken([](json& j) { j["start"]["time"] = 1780286400; }), "v.json: field 'start.time': must be a string");
    EXPECT_EQ(broken([](json& j) { j["start"]["time"] = "2026-13-01T00:00:00Z"; }).rfind("v.json: field 'start.time': ", 0), 0u);
    EXPECT_EQ(broken([](json& j) { j["start"]["lat"] = "north"; }).rfind("v.json: field 'start.lat': ", 0), 0u);
    EXPECT_EQ(broken([](json& j) { j["legs"][0]["course_deg"] = "sideways"; }).rfind("v.json: field 'legs[0].course_deg': ", 0),
              0u);
    EXPECT_EQ(broken([](json& j) { j["start"]["lat"] = nullptr; }),
              "v.json: field 'start.lat': must be degrees (54.4) or a position text (\"54°24.0'N\")");
    EXPECT_EQ(broken([](json& j) { j["start"].erase("lon"); }), "v.json: field 'start.lon': missing");
    EXPECT_EQ(broken([](json& j) { j["start"]["depth"] = 3; }),
              "v.json: field 'start.depth': unknown key (known: time, lat, lon)");
    EXPECT_EQ(broken([](json& j) { j["legs"] = json::array(); }),
              "v.json: field 'legs': must be a non-empty array of {course_deg, speed_kn, duration_s}");
    EXPECT_EQ(broken([](json& j) { j["waypoints"] = json::array(); }),
              "v.json: field 'legs': give either \"legs\" or \"waypoints\", exactly one of them");
    EXPECT_EQ(broken([](json& j) { j["legs"][0]["speed_kn"] = "12"; }), "v.json: field 'legs[0].speed_kn': must be a number");
    EXPECT_EQ(broken([](json& j) { j["legs"][0]["speed_kn"] = nullptr; }), "v.json: field 'legs[0].speed_kn': must be a number");
    EXPECT_EQ(broken([](json& j) { j["legs"][0].erase("speed_kn"); }), "v.json: field 'legs[0].speed_kn': missing");
    EXPECT_EQ(broken([](json& j) { j["legs"][1]["duration_h"] = 1; }),
              "v.json: field 'legs[1].duration_s': give one of duration_s, duration_min, duration_h");
    EXPECT_EQ(broken([](json& j) { j["legs"][0].erase("duration_s"); }),
              "v.json: field 'legs[0].duration_s': missing (or duration_min in minutes, duration_h in hours)");
    EXPECT_EQ(broken([](json& j) { j["legs"][0]["turn"] = "left"; }),
              "v.json: field 'legs[0].turn': \"left\": expected shortest, port or starboard");
    EXPECT_EQ(broken([](json& j) { j["legs"][0] = 7; }),
              "v.json: field 'legs[0]': must be an object {course_deg, speed_kn, duration_s}");
    EXPECT_EQ(broken([](json& j) { j["track"] = "rhumb"; }),
              "v.json: field 'track': only for a route of waypoints (legs are rhumb lines)");
    EXPECT_EQ(broken([](json& j) { j["motion"] = json::parse(R"({"rate_of_turn_deg_per_min": 1})"); }),
              "v.json: field 'motion.rate_of_turn_deg_per_min': 1 is out of range: expected 3 to 300 (degrees per minute)");
    EXPECT_EQ(broken([](json& j) { j["motion"] = 3; }), "v.json: field 'motion': must be a JSON object");
    EXPECT_EQ(broken([](json& j) { j["sensors"]["compass"] = 5; }),
              "v.json: field 'sensors.compass': must be an object (its settings), true (the defaults) or false");
    EXPECT_EQ(broken([](json& j) { j["sensors"]["gyro"]["sentences"] = json::parse(R"(["HDX"])"); }),
              "v.json: field 'sensors.gyro.sentences': \"HDX\" is not one of HDT, THS");
    EXPECT_EQ(broken([](json& j) { j["sensors"]["gyro"]["sentences"] = json::parse(R"(["HDT", "HDT"])"); }),
              "v.json: field 'sensors.gyro.sentences': \"HDT\" twice");
    EXPECT_EQ(broken([](json& j) { j["sensors"]["gnss"] = json::parse(R"({"satellites": 10.5})"); }),
              "v.json: field 'sensors.gnss.satellites': must be a whole number");
    EXPECT_EQ(broken([](json& j) { j["sensors"]["gnss"] = json::parse(R"({"satellites": 9000000000})"); }),
              "v.json: field 'sensors.gnss.satellites': 9000000000 is out of range");
    EXPECT_EQ(broken([](json& j) { j["sensors"]["radar"] = true; }),
              "v.json: field 'sensors.radar': unknown key (known: compass, gyro, rot, gnss, magnetometer)");
    EXPECT_EQ(broken([](json& j) { j["drift"] = json::parse(R"({"after_s": 100})"); }),
              "v.json: field 'drift[0]': no change: give dP_nT, dQ_nT or dR_nT");
    EXPECT_EQ(broken([](json& j) {
                  j["drift"] = json::parse(R"([{"after_s": 100, "dP_nT": 1}, {"after_s": 200, "dQ_nT": "x"}])");
              }),
              "v.json: field 'drift[1].dQ_nT': must be a number");
    EXPECT_EQ(broken([](json& j) { j["seed"] = -1; }), "v.json: field 'seed': must be a whole number ≥ 0");
    EXPECT_EQ(broken([](json& j) { j["timestamps"] = "local"; }),
              "v.json: field 'timestamps': \"local\": expected iso, unix or none");
    // A top-level key is named once (the reader named it twice over, 'timestamps.timestamps', until issue 14).
    EXPECT_EQ(broken([](json& j) { j["allow_outside_model"] = 1; }),
              "v.json: field 'allow_outside_model': must be true or false");
    EXPECT_EQ(broken([](json& j) { j["timestamps"] = 5; }), "v.json: field 'timestamps': must be a string");
    EXPECT_EQ(broken([](json& j) {
                  j.erase("legs");
                  j["waypoints"] = json::parse(R"([{"lat": 54.5, "lon": 18.9, "speed_kn": 12}, {"lat": 55, "lon": 18.9}])");
                  j["track"] = 5;
              }),
              "v.json: field 'track': must be a string");
    EXPECT_EQ(error_of(R"({"ship": {"P": 1e999}, "start": {"time": "2026-06-01T04:00:00Z", "lat": 54, "lon": 18},
                          "legs": [{"course_deg": 0, "speed_kn": 10, "duration_s": 60}]})"),
              "v.json: not valid JSON (number overflow parsing '1e999')");
    {
        std::string text = small_voyage().dump();  // a number beyond a double
        text.replace(text.find("\"duration_s\":300"), 16, "\"duration_s\":1e400");
        EXPECT_EQ(error_of(text),
                  "v.json: not valid JSON (number overflow parsing '1e400')");
    }
    EXPECT_EQ(broken([](json& j) { j["colour"] = "red"; }).rfind("v.json: field 'colour': unknown key (known: name, ", 0), 0u);
}


// A current (issue 16, the GNSS swing): read from the file; with it the legs are sailed through the water
// and the current is added over the ground. By hand for a leg on 000° at 6 kn in 0.8 kn setting 060°:
// east 0.8 sin 60° = 0.692820, north 6 + 0.8 cos 60° = 6.4, so SOG = √(0.692820² + 6.4²) = 6.437390 kn and
// COG = atan2(0.692820, 6.4) = 6.178391°; the heading stays 000° (no yaw); after 600 s the ship is
// 0.8 kn × 600 s = 246.93 m further towards 060° than the water track alone: 123.47 m north, 213.85 m east.
TEST(VoyageFile, ACurrentIsAddedOverTheGround) {
    json j = small_voyage();
    j["legs"] = json::parse(R"([{"course_deg": 0, "speed_kn": 6, "duration_s": 600}])");
    j["current"] = json::parse(R"({"set_deg": 60, "drift_kn": 0.8, "note": "flood"})");
    const VoyageFile f = parse(j.dump());
    EXPECT_DOUBLE_EQ(f.spec.current.set_deg, 60);
    EXPECT_DOUBLE_EQ(f.spec.current.drift_kn, 0.8);
    const Voyage with(f.spec, GeomagneticModel("wmm2025", BINNACLE_WMM_DATA_DIR));
    Spec still = f.spec;
    still.current = {};
    const Voyage without(still, GeomagneticModel("wmm2025", BINNACLE_WMM_DATA_DIR));
    const Kinematics k = with.kinematics_at(300), k0 = without.kinematics_at(300);
    EXPECT_NEAR(k.speed_kn, 6.437390, 1e-6);
    EXPECT_NEAR(k.course_over_ground_deg, 6.178391, 1e-6);
    EXPECT_NEAR(wrap_180(k.true_heading_deg), 0.0, 1e-9);
    EXPECT_NEAR(k0.speed_kn, 6.0, 1e-12);
    EXPECT_NEAR(k0.course_over_ground_deg, 0.0, 1e-12);
    const Kinematics e = with.kinematics_at(600), e0 = without.kinematics_at(600);
    const double north_m = (e.position.lat_deg - e0.position.lat_deg) * 111400.0;  // 1° of latitude at 54.5°N: 111.4 km
    const double east_m = (e.position.lon_deg - e0.position.lon_deg) * 111400.0 * std::cos(deg_to_rad(e0.position.lat_deg));
    EXPECT_NEAR(north_m, 123.47, 1.5);
    EXPECT_NEAR(east_m, 213.85, 1.5);
}

TEST(VoyageFile, ACurrentIsRefusedWithWaypointsAndOutOfRange) {
    json j = small_voyage();
    j["current"] = json::parse(R"({"set_deg": 60})");
    EXPECT_EQ(error_of(j.dump()),
              "v.json: field 'current': give set_deg (where the current flows to, degrees true) and drift_kn (knots)");
    j["current"] = json::parse(R"({"set_deg": 60, "drift_kn": 0.5, "speed": 1})");
    EXPECT_EQ(error_of(j.dump()).rfind("v.json: field 'current.speed': unknown key", 0), 0u) << error_of(j.dump());
    j["current"] = json::parse(R"({"set_deg": 60, "drift_kn": 12})");
    const VoyageFile f = parse(j.dump());
    try {
        const Voyage v(f.spec, GeomagneticModel("wmm2025", BINNACLE_WMM_DATA_DIR));
        ADD_FAILURE() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "current.drift_kn");
    }
    Spec w = f.spec;
    w.current.drift_kn = 0.5;
    w.route.legs.clear();
    w.route.waypoints = {{{54.6, 19.0}, 10}};
    try {
        const Voyage v(w, GeomagneticModel("wmm2025", BINNACLE_WMM_DATA_DIR));
        ADD_FAILURE() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "current");
    }
}

}  // namespace
