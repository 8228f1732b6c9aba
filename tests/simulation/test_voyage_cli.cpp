// `binnacle simulate --nmea VOYAGE.json` end to end: the shipped examples, the truth CSV, seeds and
// timestamps, and hostile voyage files (exit 2, one line naming the field, nothing written; the format's
// errors one by one are in test_voyage_file.cpp).
#include <cmath>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "binnacle/core/angle.hpp"
#include "binnacle/nmea/nmea.hpp"
#include "binnacle/simulation/voyage.hpp"
#include "cli_harness.hpp"
#include "small_voyage.hpp"

namespace {

using namespace binnacle;
using namespace binnacle::clitest;
using nlohmann::json;

std::vector<std::string> split_lines(const std::string& text) {
    std::vector<std::string> out;
    std::size_t start = 0;
    while (start < text.size()) {
        const std::size_t nl = text.find('\n', start);
        if (nl == std::string::npos) {
            out.push_back(text.substr(start));
            break;
        }
        out.push_back(text.substr(start, nl + 1 - start));
        start = nl + 1;
    }
    return out;
}

std::vector<std::string> split_csv(const std::string& line) {
    std::vector<std::string> out;
    std::stringstream ss(line);
    std::string f;
    while (std::getline(ss, f, ',')) out.push_back(f);
    return out;
}

using binnacle::testing::small_voyage;

class VoyageCli : public CliTest {
  protected:
    /// Runs the voyage file `v` (written as v.json) with -o and --truth, expecting exit 2 with one line on
    /// stderr that mentions `expect`, and nothing written.
    void refused(const std::string& content, const std::string& expect) {
        write_file("v.json", content);
        write_file("out.nmea", "old log\n");
        const RunResult r = bn({"simulate", "--nmea", "v.json", "-o", "out.nmea", "--truth", "truth.csv"});
        EXPECT_EQ(r.exit_code, 2) << r.describe();
        EXPECT_EQ(r.err.rfind("binnacle: ", 0), 0u) << r.describe();
        EXPECT_EQ(count_lines(r.err), 1u) << r.describe();
        EXPECT_NE(r.err.find(expect), std::string::npos) << "expected \"" << expect << "\" in: " << r.err;
        EXPECT_EQ(read_file("out.nmea"), "old log\n");
        EXPECT_EQ(listing(), (std::vector<std::string>{"out.nmea", "v.json"}));
    }
    void refused(const json& j, const std::string& expect) { refused(j.dump(), expect); }
};

TEST_F(VoyageCli, ExampleVoyageWritesAParsableLogAndItsTruth) {
    const RunResult r = bn({"simulate", "--nmea", (examples_dir() / "voyage.json").string(), "-o",
                            "voyage.nmea", "--truth", "truth.csv"});
    ASSERT_EQ(r.exit_code, 0) << r.describe();
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(r.err, "");
    EXPECT_EQ(listing(), (std::vector<std::string>{"truth.csv", "voyage.nmea"}));
    const std::vector<std::string> lines = split_lines(read_file("voyage.nmea"));
    std::set<std::string> types;
    for (const std::string& line : lines) {
        ASSERT_GT(line.size(), 27u);
        ASSERT_EQ(line.substr(line.size() - 2), "\r\n");
        ASSERT_EQ(line.substr(0, 11), "2026-06-01T") << line;
        const nmea::ParseResult p = nmea::parse_sentence(line.substr(25));
        ASSERT_TRUE(p.ok()) << line << ": " << nmea::name(p.reason());
        types.insert(std::string(nmea::name(p.type())));
    }
    EXPECT_EQ(types, (std::set<std::string>{"GGA", "HDG", "HDT", "RMC", "ROT", "THS", "VTG", "ZDA"}));
    // The truth: a header and a row a second for about six hours.
    const std::vector<std::string> truth = split_lines(read_file("truth.csv"));
    ASSERT_GT(truth.size(), 2u);
    EXPECT_EQ(truth.front(), voyage::truth_csv_header());
    const std::size_t rows = truth.size() - 1;
    EXPECT_GT(rows, static_cast<std::size_t>(5.5 * 3600));
    EXPECT_LT(rows, static_cast<std::size_t>(6.6 * 3600));
    // 10 Hz compass, 1 Hz GNSS.
    std::size_t hdg = 0, rmc = 0;
    for (const std::string& line : lines) {
        hdg += line.find("$HCHDG,") != std::string::npos ? 1 : 0;
        rmc += line.find("$GPRMC,") != std::string::npos ? 1 : 0;
    }
    EXPECT_NEAR(static_cast<double>(hdg), 10.0 * static_cast<double>(rows), 10.0);
    EXPECT_EQ(rmc, rows);
    // Many headings: at least six of the eight 45° sectors are steered for more than ten minutes.
    const auto header = split_csv(truth.front());
    const auto col = [&](const std::string& name) {
        for (std::size_t i = 0; i < header.size(); ++i)
            if (header[i] == name || header[i] == name + "\n") return i;
        ADD_FAILURE() << "no column " << name;
        return std::size_t{0};
    };
    const std::size_t heading = col("true_heading_deg"), turning = col("turning");
    std::vector<int> sector(8, 0);
    for (std::size_t i = 1; i < truth.size(); ++i) {
        const auto f = split_csv(truth[i]);
        ASSERT_EQ(f.size(), header.size()) << truth[i];
        if (std::stoi(f[turning]) == 0) sector[static_cast<std::size_t>(std::stod(f[heading]) / 45.0) % 8]++;
    }
    int covered = 0;
    for (int s : sector) covered += s > 600 ? 1 : 0;
    EXPECT_GE(covered, 6);
}

TEST_F(VoyageCli, DriftExampleMovesPAfterThreeHours) {
    const RunResult r = bn({"simulate", "--nmea", (examples_dir() / "voyage_drift.json").string(), "-o",
                            "voyage.nmea", "--truth", "truth.csv", "--timestamps", "none"});
    ASSERT_EQ(r.exit_code, 0) << r.describe();
    const std::vector<std::string> truth = split_lines(read_file("truth.csv"));
    const auto header = split_csv(truth.front());
    std::size_t p_col = 0, t_col = 0;
    for (std::size_t i = 0; i < header.size(); ++i) {
        if (header[i] == "P_nT") p_col = i;
        if (header[i] == "t_s") t_col = i;
    }
    ASSERT_GT(p_col, 0u);
    for (std::size_t i = 1; i < truth.size(); i += 97) {
        const auto f = split_csv(truth[i]);
        const double t = std::stod(f[t_col]), P = std::stod(f[p_col]);
        EXPECT_DOUBLE_EQ(P, t >= 3 * 3600.0 ? -200.0 + 800.0 : -200.0)
            << truth[i];  // examples/ship.json has P = −200 nT
    }
    // --timestamps none: bare sentences.
    const std::string log = read_file("voyage.nmea");
    EXPECT_EQ(log.substr(0, 7), "$GPRMC,");
}

TEST_F(VoyageCli, SameSeedSameLogAndTheSeedOverridesTheFile) {
    write_file("v.json", small_voyage().dump());
    ASSERT_EQ(bn({"simulate", "--nmea", "v.json", "-o", "a.nmea", "--seed", "5"}).exit_code, 0);
    ASSERT_EQ(bn({"simulate", "--nmea", "v.json", "-o", "b.nmea", "--seed", "5"}).exit_code, 0);
    ASSERT_EQ(bn({"simulate", "--nmea", "v.json", "-o", "c.nmea", "--seed", "6"}).exit_code, 0);
    EXPECT_EQ(read_file("a.nmea"), read_file("b.nmea"));
    EXPECT_NE(read_file("a.nmea"), read_file("c.nmea"));
    json j = small_voyage();
    j["seed"] = 5;
    write_file("w.json", j.dump());
    ASSERT_EQ(bn({"simulate", "--nmea", "w.json", "-o", "d.nmea"}).exit_code, 0);
    EXPECT_EQ(read_file("a.nmea"), read_file("d.nmea"));
}

TEST_F(VoyageCli, StandardOutputAndTimestampFormats) {
    write_file("v.json", small_voyage().dump());
    const RunResult iso = bn({"simulate", "--nmea", "v.json"});
    ASSERT_EQ(iso.exit_code, 0) << iso.describe();
    EXPECT_EQ(iso.out.substr(0, 32), "2026-06-01T04:00:00.000Z $GPRMC,");
    const RunResult unix_ts = bn({"simulate", "--nmea", "v.json", "--timestamps", "unix"});
    ASSERT_EQ(unix_ts.exit_code, 0);
    EXPECT_EQ(unix_ts.out.substr(0, 22), "1780286400.000 $GPRMC,");
    // The same sentences whatever the prefix.
    const RunResult none = bn({"simulate", "--nmea", "-", "--timestamps", "none"}, small_voyage().dump());
    ASSERT_EQ(none.exit_code, 0) << none.describe();
    const auto a = split_lines(iso.out), b = split_lines(none.out);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i].substr(25), b[i]);
    // 600 s: HDG at 10 Hz, HDT, ROT, RMC, GGA, VTG, ZDA at 1 Hz.
    EXPECT_EQ(a.size(), 6001u + 6u * 601u);
}

TEST_F(VoyageCli, MagnetometerAndWaypoints) {
    json j = small_voyage();
    j.erase("legs");
    j["waypoints"] =
        json::parse(R"([{"lat": 54.55, "lon": 18.95, "speed_kn": 12}, {"lat": 54.55, "lon": 19.05}])");
    j["track"] = "rhumb";
    j["sensors"] = json::parse(
        R"({"compass": {}, "magnetometer": {"rate_hz": 2}, "gnss": {"talker": "GN", "sentences": ["RMC"]}})");
    write_file("v.json", j.dump());
    const RunResult r = bn({"simulate", "--nmea", "v.json", "--timestamps", "none"});
    ASSERT_EQ(r.exit_code, 0) << r.describe();
    std::size_t xdr = 0, rmc = 0;
    for (const std::string& line : split_lines(r.out)) {
        const nmea::ParseResult p = nmea::parse_sentence(line);
        ASSERT_TRUE(p.ok()) << line;
        if (const auto* x = p.get_if<nmea::Xdr>()) {
            EXPECT_TRUE(nmea::magnetometer(*x).any());
            ++xdr;
        }
        if (const auto* m = p.get_if<nmea::Rmc>()) {
            EXPECT_EQ(m->talker, "GN");
            ++rmc;
        }
    }
    EXPECT_GT(xdr, 0u);
    EXPECT_NEAR(static_cast<double>(xdr), 2.0 * static_cast<double>(rmc), 2.0);
}

TEST_F(VoyageCli, TheSwingModeIsUnchangedAndTheModesDoNotMix) {
    const RunResult swing =
        bn({"simulate", "--ship", (examples_dir() / "ship.json").string(), "--step", "45"});
    ASSERT_EQ(swing.exit_code, 0) << swing.describe();
    EXPECT_EQ(swing.out.rfind("compass_course,deviation", 0), 0u) << swing.out;
    write_file("v.json", small_voyage().dump());
    EXPECT_EQ(
        bn({"simulate", "--nmea", "v.json", "--ship", (examples_dir() / "ship.json").string()}).exit_code, 2);
    EXPECT_EQ(bn({"simulate", "--nmea", "v.json", "--json"}).exit_code, 2);
    EXPECT_EQ(
        bn({"simulate", "--ship", (examples_dir() / "ship.json").string(), "--truth", "t.csv"}).exit_code, 2);
    EXPECT_EQ(
        bn({"simulate", "--ship", (examples_dir() / "ship.json").string(), "--timestamps", "iso"}).exit_code,
        2);
    const RunResult bad_ts = bn({"simulate", "--nmea", "v.json", "--timestamps", "local"});
    EXPECT_EQ(bad_ts.exit_code, 2);
    EXPECT_NE(bad_ts.err.find("--timestamps"), std::string::npos) << bad_ts.err;
    const RunResult same = bn({"simulate", "--nmea", "v.json", "-o", "x.nmea", "--truth", "x.nmea"});
    EXPECT_EQ(same.exit_code, 2);
    const RunResult truth_stdout = bn({"simulate", "--nmea", "v.json", "--truth", "-"});
    EXPECT_EQ(truth_stdout.exit_code, 2);
    EXPECT_EQ(listing(), (std::vector<std::string>{"v.json"}));
}

// The format's own errors, one by one, are the unit suite's (test_voyage_file.cpp); here the command's
// contract on a sample of them and on the library's range checks (voyage::Voyage): exit 2, one line naming
// the field, nothing written.
TEST_F(VoyageCli, HostileVoyageFilesAreRefusedNamingTheField) {
    refused(std::string("{"), "not valid JSON");
    refused(std::string("[1, 2]"), "expected a JSON object");
    auto broken = [](auto change) {
        json j = small_voyage();
        change(j);
        return j;
    };
    refused(broken([](json& j) { j["ship"] = "no_such_ship.json"; }), "no_such_ship.json");
    refused(broken([](json& j) { j["ship"]["P"] = "300"; }), "field 'ship.P'");
    refused(broken([](json& j) { j["start"]["time"] = "2026-13-01T00:00:00Z"; }), "field 'start.time'");
    refused(broken([](json& j) { j["start"]["time"] = "2035-01-01T00:00:00Z"; }), "field 'start.time'");
    refused(broken([](json& j) { j["start"]["lat"] = 91; }), "field 'start.lat'");
    refused(broken([](json& j) { j["start"]["lat"] = "north"; }), "field 'start.lat'");
    refused(broken([](json& j) { j["legs"][0]["speed_kn"] = -5; }), "field 'legs[0].speed_kn'");
    refused(broken([](json& j) { j["legs"][0]["duration_s"] = 1e12; }), "field 'legs[0].duration_s'");
    refused(broken([](json& j) { j["legs"][0]["duration_s"] = -300; }), "field 'legs[0].duration_s'");
    refused(broken([](json& j) { j["legs"][1]["duration_min"] = 1; }),
            "field 'legs[1].duration_s'");  // shorter than its turn
    refused(broken([](json& j) { j["legs"][0]["course_deg"] = "sideways"; }), "field 'legs[0].course_deg'");
    refused(broken([](json& j) { j["motion"] = json::parse(R"({"rate_of_turn_deg_per_s": 0})"); }),
            "field 'motion.rate_of_turn_deg_per_s'");
    refused(broken([](json& j) { j["motion"] = json::parse(R"({"yaw_sd_deg": -1})"); }),
            "field 'motion.yaw_sd_deg'");
    refused(broken([](json& j) { j["sensors"]["compass"]["rate_hz"] = 3; }),
            "field 'sensors.compass.rate_hz'");
    refused(broken([](json& j) { j["sensors"]["compass"]["rate_hz"] = 1e9; }),
            "field 'sensors.compass.rate_hz'");
    refused(broken([](json& j) { j["sensors"]["compass"]["talker"] = "HCX"; }),
            "field 'sensors.compass.talker'");
    refused(broken([](json& j) { j["sensors"] = json::object(); }), "field 'sensors'");  // no sensor at all
    refused(broken([](json& j) { j["drift"] = json::parse(R"({"after_h": 100, "dP_nT": 300})"); }),
            "field 'drift[0].after_s'");
    refused(broken([](json& j) { j["timestamps"] = "local"; }), "field 'timestamps'");
    // A number beyond a double (not valid JSON to the parser), and an absurd voyage of 500 days.
    refused(
        std::string(R"({"ship": {"P": 1e999}, "start": {"time": "2026-06-01T04:00:00Z", "lat": 54, "lon": 18},
                          "legs": [{"course_deg": 0, "speed_kn": 10, "duration_s": 60}]})"),
        "binnacle: ");
    refused(broken([](json& j) {
                j["legs"][0]["duration_h"] = 12000;
                j["legs"][0].erase("duration_s");
            }),
            "field 'legs[0].duration_s'");
}

}  // namespace
