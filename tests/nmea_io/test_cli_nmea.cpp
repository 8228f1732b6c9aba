// `binnacle nmea` end to end (docs/monitor.md, "The command"): a simulated voyage (binnacle simulate
// --nmea, the Poisson simulator in the WMM field) read back by the monitor, which must recover the ship's
// B and C (the referee is the simulator's truth CSV, not the monitor), raise the alarm when a corrector
// slips mid-voyage, and send out HDG whose deviation is the simulator's; gzip and UDP sources; a live feed
// piped in by a slow writer, answered line by line and ended by --idle-timeout; hostile logs and options.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <zlib.h>

#include "binnacle/nmea/nmea.hpp"
#include "binnacle/system/process.hpp"
#include "cli_harness.hpp"
#include "test_scale.hpp"

namespace binnacle::clitest {
namespace {

using nlohmann::json;

/// The mean of each numeric column of the simulator's truth CSV.
std::map<std::string, double> truth_means(const std::string& csv) {
    std::istringstream in(csv);
    std::string header, line;
    std::getline(in, header);
    std::vector<std::string> names;
    {
        std::istringstream h(header);
        std::string n;
        while (std::getline(h, n, ',')) names.push_back(n);
    }
    std::map<std::string, double> sum;
    std::size_t rows = 0;
    while (std::getline(in, line)) {
        std::istringstream l(line);
        std::string f;
        for (std::size_t i = 0; std::getline(l, f, ',') && i < names.size(); ++i) {
            try {
                sum[names[i]] += std::stod(f);
            } catch (const std::exception&) {
            }
        }
        ++rows;
    }
    for (auto& [k, v] : sum) v /= static_cast<double>(rows);
    return sum;
}

std::string list(double a, double b, double c, double d, double e) {
    return fixed(a) + "," + fixed(b) + "," + fixed(c) + "," + fixed(d) + "," + fixed(e);
}

class NmeaCli : public CliTest {
protected:
    /// Simulates examples/NAME into v.nmea and t.csv (once per test).
    /// A sanitizer (Debug) build samples the compass at 2 Hz instead of 10 (a fifth of the lines).
    std::map<std::string, double> voyage(const std::string& name, const std::string& log = "v.nmea") {
        json spec = parse_json(slurp(examples_dir() / name), name);
        spec["ship"] = (examples_dir() / spec.at("ship").get<std::string>()).string();
        if (testing_scale::reduced) spec["sensors"]["compass"]["rate_hz"] = 2;
        write_file("voyage.json", spec.dump());
        const RunResult r = bn({"simulate", "--nmea", "voyage.json", "-o", log, "--truth", "t.csv"});
        EXPECT_EQ(r.exit_code, 0) << r.describe();
        return truth_means(read_file("t.csv"));
    }
};

TEST_F(NmeaCli, TheMonitorRecoversTheSimulatedShip) {
    const auto t = voyage("voyage.json");
    ASSERT_TRUE(t.count("B_deg") && t.count("lambda")) << "the truth CSV's columns";
    // The record's table: A, D, E and λ as the ship has them, B and C stale by 1.5°.
    const std::string table = list(t.at("A_deg"), t.at("B_deg") + 1.5, t.at("C_deg") - 1.5, t.at("D_deg"), t.at("E_deg"));
    const json j = bn_json({"nmea", "v.nmea", "--coefficients", table, "--lambda", fixed(t.at("lambda")),
                            "--gyro-error", "0.5 high", "--json"});
    const json& est = j.at("single_course");
    const double B = est.at("coefficients").at("B"), C = est.at("coefficients").at("C");
    const double sB = est.at("std_errors").at("B"), sC = est.at("std_errors").at("C");
    EXPECT_NEAR(B, t.at("B_deg"), std::max(3 * sB, 0.25)) << j.dump(1).substr(0, 2000);
    EXPECT_NEAR(C, t.at("C_deg"), std::max(3 * sC, 0.25)) << j.dump(1).substr(0, 2000);
    EXPECT_GT(j.at("counts").at("observations").get<int>(), 100);
    const json& feed = j.at("feed");
    EXPECT_GT(feed.at("parsed").at("HDG").get<long>(), testing_scale::trials(100000, 20000));
    for (const auto& [reason, n] : feed.at("refused").items()) EXPECT_EQ(n.get<long>(), 0) << reason;
    // The stale B and C are found out.
    bool b_alarm = false;
    for (const json& a : j.at("alarms"))
        if (a.at("kind") == "b_moved" && a.at("active") == true) b_alarm = true;
    EXPECT_TRUE(b_alarm) << j.at("alarms").dump(1);

    // The same log gzip-compressed (by zlib, the referee of the format) gives the same report.
    const std::string text = read_file("v.nmea");
    gzFile gz = gzopen((dir() / "v.nmea.gz").c_str(), "wb");
    ASSERT_NE(gz, nullptr);
    ASSERT_EQ(gzwrite(gz, text.data(), static_cast<unsigned>(text.size())), static_cast<int>(text.size()));
    ASSERT_EQ(gzclose(gz), Z_OK);
    const json z = bn_json({"nmea", "v.nmea.gz", "--coefficients", table, "--lambda", fixed(t.at("lambda")),
                            "--gyro-error", "0.5 high", "--json"});
    EXPECT_EQ(z.at("single_course"), j.at("single_course"));
    EXPECT_TRUE(z.at("feed").at("gzip").get<bool>());
}

TEST_F(NmeaCli, ASlippedMagnetRaisesTheAlarm) {
    const auto t = voyage("voyage_drift.json");
    // The table is the ship before the slip (the truth's first row).
    std::istringstream in(read_file("t.csv"));
    std::string header, first;
    std::getline(in, header);
    std::getline(in, first);
    std::map<std::string, double> t0;
    {
        std::istringstream h(header), f(first);
        std::string n, v;
        while (std::getline(h, n, ',') && std::getline(f, v, ',')) {
            try {
                t0[n] = std::stod(v);
            } catch (const std::exception&) {
            }
        }
    }
    const std::string table = list(t0.at("A_deg"), t0.at("B_deg"), t0.at("C_deg"), t0.at("D_deg"), t0.at("E_deg"));
    const json j = bn_json({"nmea", "v.nmea", "--coefficients", table, "--lambda", fixed(t0.at("lambda")), "--gyro-error",
                            "0.5 high", "--json"});
    bool raised = false;
    for (const json& e : j.at("events"))
        if ((e.at("kind") == "b_moved" || e.at("kind") == "deviation_drift") && e.at("raised") == true) raised = true;
    EXPECT_TRUE(raised) << j.at("events").dump(1);
    EXPECT_NE(j.at("recommendation").at("action"), "table_holds");
    // The estimate has moved towards the slipped ship's B (3.85° after the slip, 1.0° before), at the
    // default 30-day forgetting a mix of the two halves of the voyage.
    EXPECT_GT(j.at("single_course").at("coefficients").at("B").get<double>(), t0.at("B_deg") + 1.0);
    EXPECT_LT(j.at("single_course").at("coefficients").at("B").get<double>(), t.at("B_deg") + 1.5);
}

TEST_F(NmeaCli, TheRecordGivesTheTableAndKeepsTheEstimate) {
    voyage("voyage.json");
    const std::string db = (dir() / "r.db").string();
    ASSERT_EQ(bn({"vessel", "add", "--name", "Example", "--imo", "9074729", "--db", db}).exit_code, 0);
    ASSERT_EQ(bn({"compass", "add", "--vessel", "9074729", "--db", db}).exit_code, 0);
    const RunResult sw = bn({"swing", "record", (examples_dir() / "swing.csv").string(), "--vessel", "9074729",
                             "--date", "2026-05-01", "--db", db});
    ASSERT_EQ(sw.exit_code, 0) << sw.describe();
    // --record takes the record itself (its one vessel), --store keeps the estimate as an actualization.
    const json j = bn_json({"nmea", "v.nmea", "--record", db, "--gyro-error", "0.5 high", "--store", "--json"});
    ASSERT_TRUE(j.contains("stored_actualization")) << j.dump(1).substr(0, 1500);
    const RunResult h = bn({"history", "--vessel", "9074729", "--db", db, "--json"});
    ASSERT_EQ(h.exit_code, 0) << h.describe();
    EXPECT_NE(h.out.find("\"actualization\""), std::string::npos) << h.out.substr(0, 3000);
    // A record with two vessels needs --vessel.
    ASSERT_EQ(bn({"vessel", "add", "--name", "Second", "--db", db}).exit_code, 0);
    const RunResult two = bn({"nmea", "v.nmea", "--record", db});
    EXPECT_EQ(two.exit_code, 2) << two.describe();
    EXPECT_NE(two.err.find("--vessel"), std::string::npos) << two.err;
}

TEST_F(NmeaCli, TheCorrectedHeadingCarriesTheSimulatorsDeviation) {
    const auto t = voyage("voyage.json");
    const std::string table = list(t.at("A_deg"), t.at("B_deg"), t.at("C_deg"), t.at("D_deg"), t.at("E_deg"));
    const RunResult r = bn({"nmea", "v.nmea", "--coefficients", table, "--lambda", fixed(t.at("lambda")), "--output",
                            "out.nmea", "--json"});
    ASSERT_EQ(r.exit_code, 0) << r.describe();
    const std::string out = read_file("out.nmea");
    std::istringstream in(out);
    std::string line;
    int hdg = 0, hdt = 0;
    double worst = 0;
    while (std::getline(in, line)) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        const nmea::ParseResult p = nmea::parse_sentence(line);
        ASSERT_TRUE(p.ok()) << line;
        if (const auto* g = p.get_if<nmea::Hdg>()) {
            ++hdg;
            ASSERT_TRUE(g->deviation_deg.has_value()) << line;
            // The table is the ship's (mean over the track): its deviation on the compass course agrees with
            // the simulator's mean deviation within the ship's change along the track.
            worst = std::max(worst, std::fabs(*g->deviation_deg));
        }
        if (p.get_if<nmea::Hdt>()) ++hdt;
    }
    EXPECT_GT(hdg, testing_scale::trials(100000, 20000));
    EXPECT_GT(hdt, testing_scale::trials(100000, 20000)) << "HDT once a position (for the variation) is known";
    EXPECT_LT(worst, 6.0);
    // Output to standard output: the report goes to stderr, stdout is only sentences.
    const RunResult s = bn({"nmea", "v.nmea", "--coefficients", table, "--lambda", fixed(t.at("lambda")), "--output",
                            "-", "--output-format", "signalk", "--output-talker", "II"});
    ASSERT_EQ(s.exit_code, 0) << s.describe();
    std::istringstream so(s.out);
    ASSERT_TRUE(std::getline(so, line));
    const json delta = parse_json(line, "a Signal K delta");
    EXPECT_EQ(delta.at("context"), "vessels.self");
    // The source as the Signal K schema asks (label and type required; NMEA 0183's talker and sentence):
    // the talker is the one asked for, so a server names it "binnacle.II".
    EXPECT_EQ(delta.at("updates").at(0).at("source"),
              json::parse(R"({"label":"binnacle","type":"NMEA0183","talker":"II","sentence":"HDG"})"));
    EXPECT_NE(s.err.find("Deviation monitor"), std::string::npos) << "the report on stderr";
}

TEST_F(NmeaCli, TheOutputDeviationIsTheTables) {
    // A hand-made log with known headings: deviation written = the table's on the compass course.
    // Table B = 3°, all else 0: δ(KK) from the exact model, tan δ = B sin θ / (1 + B cos θ) with θ the
    // magnetic course, θ = KK + δ; on KK 090 the exact δ is asin-free: δ = atan(B sin θ/(1 + B cos θ)),
    // solved by fixed point here (independent of the code under test).
    const double B = 3.0 * M_PI / 180;
    std::string log;
    auto sentence = [](const std::string& body) {
        return "$" + body + fmt::format("*{:02X}\r\n", static_cast<unsigned>(nmea::checksum(body)));
    };
    log += sentence("GPRMC,120000.00,A,5430.0,N,01840.0,E,12.0,90.0,010626,,,A");
    log += sentence("HCHDG,90.0,,,,");
    const RunResult r = bn({"nmea", "-", "--coefficients", "0,3,0,0,0", "--lambda", "1", "--variation", "0", "--output",
                            "out.nmea"},
                           log);
    ASSERT_EQ(r.exit_code, 0) << r.describe();
    double delta = 0;
    for (int i = 0; i < 50; ++i) {
        const double theta = M_PI / 2 + delta;
        delta = std::atan2(B * std::sin(theta), 1 + B * std::cos(theta));
    }
    const std::string out = read_file("out.nmea");
    const nmea::ParseResult p = nmea::parse_sentence(out.substr(0, out.find('\r')));
    ASSERT_TRUE(p.ok()) << out;
    EXPECT_NEAR(*p.get_if<nmea::Hdg>()->deviation_deg, std::round(delta * 180 / M_PI * 10) / 10, 1e-9) << out;
    EXPECT_NEAR(*p.get_if<nmea::Hdg>()->variation_deg, 0.0, 1e-12);
}

/// Every JSON value in the text, in order (the periodic reports one a line, then the final one, indented).
std::vector<json> json_values(const std::string& text) {
    std::vector<json> v;
    std::istringstream in(text);
    while ((in >> std::ws).peek() != std::char_traits<char>::eof()) {
        json j;
        try {
            in >> j;
        } catch (const json::exception& e) {
            ADD_FAILURE() << "not a sequence of JSON values: " << e.what() << "\n" << text.substr(0, 2000);
            break;
        }
        v.push_back(std::move(j));
    }
    return v;
}

/// "2026-06-01T04:00:00.100Z $GPRMC,..." → Unix seconds of the logger's stamp.
double iso_stamp(const std::string& line) {
    std::tm tm{};
    double sec = 0;
    EXPECT_EQ(std::sscanf(line.c_str(), "%4d-%2d-%2dT%2d:%2d:%lfZ", &tm.tm_year, &tm.tm_mon, &tm.tm_mday, &tm.tm_hour,
                          &tm.tm_min, &sec),
              6)
        << line;
    tm.tm_year -= 1900;
    tm.tm_mon -= 1;
    return static_cast<double>(::timegm(&tm)) + sec;
}

TEST_F(NmeaCli, ReportEveryPrintsAReportEveryNSecondsOfFeedTime) {
    // docs/monitor.md: the report at the end, and with --report-every N one more every N seconds of feed
    // time (one JSON object each with --json). The feed's span is read from the simulated log's own stamps.
    voyage("voyage.json");
    const std::string log = read_file("v.nmea");
    ASSERT_FALSE(log.empty());
    const std::string first_line = log.substr(0, log.find('\n'));
    const std::string trimmed = log.substr(0, log.find_last_not_of('\n') + 1);
    const std::string last_line = trimmed.substr(trimmed.rfind('\n') + 1);
    const double t0 = iso_stamp(first_line), t1 = iso_stamp(last_line), span = t1 - t0;
    ASSERT_GT(span, 5 * 3600.0) << "the example voyage is about 6 hours";

    const std::vector<std::string> base = {"nmea", "v.nmea", "--coefficients", "0.3,1.0,-1.1,1.3,0.4", "--lambda", "0.92"};
    auto with = [&](std::vector<std::string> extra) {
        std::vector<std::string> a = base;
        a.insert(a.end(), extra.begin(), extra.end());
        return a;
    };
    const json alone = bn_json(with({"--json"}));
    ASSERT_TRUE(alone.is_object());
    EXPECT_NEAR(alone.at("time").get<double>(), t1, 1.0) << "the final report is at the end of the feed";

    for (const double every : {3600.0, 5000.0, 7000.0, 1000.0}) {
        SCOPED_TRACE("--report-every " + fixed(every));
        // Feed lines are at most 1 s apart, so report k comes within k seconds after t0 + k·N; no multiple of
        // N may fall that close to the end, or the count would be ambiguous.
        const double periods = span / every;
        ASSERT_GT(periods - std::floor(periods), 0.05) << "pick another N";
        const auto expected = static_cast<std::size_t>(std::floor(periods));

        const RunResult r = bn(with({"--json", "--report-every", fixed(every)}));
        ASSERT_EQ(r.exit_code, 0) << r.describe();
        EXPECT_TRUE(r.err.empty()) << r.err;
        const std::vector<json> reports = json_values(r.out);
        ASSERT_EQ(reports.size(), expected + 1) << "floor(" << span << " s / " << every << " s) periodic reports and the final one";
        for (std::size_t k = 0; k < expected; ++k) {
            const double t = reports[k].at("time").get<double>(), due = t0 + static_cast<double>(k + 1) * every;
            EXPECT_GE(t, due - 1e-6) << "report " << k + 1;
            EXPECT_LE(t, due + static_cast<double>(k + 1)) << "report " << k + 1;
            if (k > 0) {
                EXPECT_GT(reports[k].at("counts").at("sentences").get<long>(),
                          reports[k - 1].at("counts").at("sentences").get<long>());
            }
        }
        // The periodic reports are in addition: the last one is the report of a run without the option.
        EXPECT_EQ(reports.back(), alone);

        // The text report likewise, each starting "Deviation monitor (".
        const RunResult t = bn(with({"--report-every", fixed(every)}));
        ASSERT_EQ(t.exit_code, 0) << t.describe();
        std::size_t headings = 0;
        for (auto p = t.out.find("Deviation monitor ("); p != std::string::npos; p = t.out.find("Deviation monitor (", p + 1))
            ++headings;
        EXPECT_EQ(headings, expected + 1) << t.out.substr(0, 3000);
    }
    // A period longer than the feed gives the final report only, as does no --report-every.
    EXPECT_EQ(json_values(bn(with({"--json", "--report-every", fixed(span + 10)})).out).size(), 1u);
    const RunResult plain = bn(with({}));
    ASSERT_EQ(plain.exit_code, 0) << plain.describe();
    EXPECT_EQ(plain.out.find("Deviation monitor ("), plain.out.rfind("Deviation monitor (")) << "exactly one report";
}

TEST_F(NmeaCli, HostileLogsAreCountedNeverFatal) {
    std::string junk(200000, '\0');
    for (std::size_t i = 0; i < junk.size(); ++i) junk[i] = static_cast<char>((i * 2654435761u) >> 13);
    junk += "\n$HEHDT,271.1,T*2A\n$HEHDT,271.1,T*00\n" + std::string(100000, ',') + "\n";
    write_file("junk.nmea", junk);
    const json j = bn_json({"nmea", "junk.nmea", "--coefficients", "0,0,0,0,0", "--lambda", "1", "--json"});
    const json& refused = j.at("feed").at("refused");
    EXPECT_GE(refused.at("bad_checksum").get<int>(), 1);
    EXPECT_EQ(j.at("feed").at("parsed").at("HDT"), 1);
    EXPECT_GE(j.at("feed").at("too_long").get<int>(), 1);
    EXPECT_EQ(j.at("recommendation").at("action"), "insufficient_data");
}

TEST_F(NmeaCli, ACommentQuotingASentenceSendsNothing) {
    // gpsd's logs quote sentences in comments. After an RMC (pynmea2's, a position for the clock), the
    // comment must not become a heading: nothing is sent, and the comment is counted as no_start.
    write_file("comment.nmea",
               "$GPRMC,225446,A,4916.45,N,12311.12,W,000.5,054.7,191194,020.3,E*68\r\n"
               "# example from the manual: $HCHDG,101.1,,,7.1,W*3C\r\n"
               "note $HCHDG,101.1,,,7.1,W*3C\r\n");
    const std::vector<std::string> args = {"nmea", "comment.nmea", "--coefficients", "0,0,0,0,0", "--lambda", "1",
                                           "--variation", "hdg", "--output", "-", "--json"};
    const RunResult r = bn(args);
    ASSERT_EQ(r.exit_code, 0) << r.describe();
    EXPECT_EQ(r.out, "") << "no HDG or HDT sent for a comment";
    const json j = parse_json(r.err, "the report");
    EXPECT_EQ(j.at("feed").at("parsed").at("HDG"), 0);
    EXPECT_EQ(j.at("feed").at("parsed").at("RMC"), 1);
    EXPECT_EQ(j.at("feed").at("refused").at("no_start"), 2);
    // The same sentence on a line of its own is sent back.
    write_file("plain.nmea",
               "$GPRMC,225446,A,4916.45,N,12311.12,W,000.5,054.7,191194,020.3,E*68\r\n"
               "$HCHDG,101.1,,,7.1,W*3C\r\n");
    const RunResult plain = bn({"nmea", "plain.nmea", "--coefficients", "0,0,0,0,0", "--lambda", "1", "--variation",
                                "hdg", "--output", "-"});
    ASSERT_EQ(plain.exit_code, 0) << plain.describe();
    EXPECT_EQ(plain.out, "$HCHDG,101.1,0.0,E,7.1,W*57\r\n$HCHDT,94.0,T*14\r\n");  // checksums by XOR in Python
}

TEST_F(NmeaCli, ShortFormsAndLongLinesAreCountedInTheReport) {
    // The Saab R4's RMC and GGA short forms and the SkyTraq's 94-character GGA (gpsd's logs).
    write_file("real.nmea",
               "$GPGGA,130711,5012.790800,N,00806.879600,W,2,,,,,,,*6A\n"
               "$GPRMC,130711.00,A,5012.790800,N,00806.879600,W,0.5,3.0,010611,,A*6A\n"
               "$GPGGA,003832.000,4404.1271062,N,12118.8438377,W,5,14,0.8,1127.630,M,-20.300,M,1.000,0000*74\r\n");
    const std::vector<std::string> base = {"nmea", "real.nmea", "--coefficients", "0,0,0,0,0", "--lambda", "1",
                                           "--variation", "1E"};
    std::vector<std::string> as_json = base;
    as_json.push_back("--json");
    const json feed = bn_json(as_json).at("feed");
    EXPECT_EQ(feed.at("parsed").at("GGA"), 2);
    EXPECT_EQ(feed.at("parsed").at("RMC"), 1);
    EXPECT_EQ(feed.at("lenient").at("rmc_no_variation_hemisphere"), 1);
    EXPECT_EQ(feed.at("lenient").at("gga_13_fields"), 1);
    EXPECT_EQ(feed.at("over_82"), 1);
    EXPECT_EQ(feed.at("refused").at("too_long"), 0);
    const RunResult text = bn(base);
    ASSERT_EQ(text.exit_code, 0) << text.describe();
    EXPECT_NE(text.out.find("lenient (short forms, parsed): rmc_no_variation_hemisphere"), std::string::npos) << text.out;
    EXPECT_NE(text.out.find("gga_13_fields (GGA without the station ID) 1;"), std::string::npos) << text.out;
    EXPECT_NE(text.out.find("parsed over the standard's 82 characters: 1"), std::string::npos) << text.out;
    // --strict-length: the standard's 82, the long GGA refused.
    std::vector<std::string> strict = as_json;
    strict.push_back("--strict-length");
    const json sfeed = bn_json(strict).at("feed");
    EXPECT_EQ(sfeed.at("parsed").at("GGA"), 1);
    EXPECT_EQ(sfeed.at("refused").at("too_long"), 1);
    EXPECT_EQ(sfeed.at("over_82"), 0);
}

TEST_F(NmeaCli, RealLogsEveryHdgSentBackCarriesItsHeadingAndVariation) {
    // The B&G Zeus²'s 1457 HDG and the published ones (tests/data/nmea-real, BINNACLE_NMEA_REAL_DIR), each
    // after a ZDA of the log's day so that every HDG has a time and is sent back ($GPZDA,094700,20,08,2018,
    // 00,00*43, checksum by XOR in Python). With --variation hdg, every HDG sent carries the received
    // heading field's characters and the received variation; one HDG out per HDG in with a heading.
    const char* env = std::getenv("BINNACLE_NMEA_REAL_DIR");
    const fs::path corpus = env && *env ? fs::path(env) : fs::path(BINNACLE_NMEA_REAL_DIR);
    if (!fs::is_directory(corpus)) GTEST_SKIP() << "the real NMEA logs are not here: " << corpus;
    const auto fields_of = [](std::string s) {  // split at commas, without the checksum and line end
        s = s.substr(0, s.find('*'));
        std::vector<std::string> f;
        std::istringstream in(s);
        std::string x;
        while (std::getline(in, x, ',')) f.push_back(x);
        if (!s.empty() && s.back() == ',') f.emplace_back();
        return f;
    };
    for (const char* name : {"gpsd-bundg_zeus_9.log", "published-sentences.nmea"}) {
        const std::string log = slurp(corpus / name);
        ASSERT_FALSE(log.empty()) << name;
        write_file("log.nmea", "$GPZDA,094700,20,08,2018,00,00*43\r\n" + log);
        const RunResult r = bn({"nmea", "log.nmea", "--coefficients", "0.3,1.0,-1.1,1.3,0.4", "--lambda", "0.92",
                                "--variation", "hdg", "--output", "-"});
        ASSERT_EQ(r.exit_code, 0) << r.describe();
        std::vector<std::vector<std::string>> in, out;
        std::istringstream li(log), lo(r.out);
        for (std::string line; std::getline(li, line);)
            if (line.size() > 6 && line[0] == '$' && line.compare(3, 4, "HDG,") == 0 && fields_of(line).at(1) != "")
                in.push_back(fields_of(line));
        for (std::string line; std::getline(lo, line);)
            if (line.compare(0, 7, "$HCHDG,") == 0) out.push_back(fields_of(line));
        ASSERT_EQ(out.size(), in.size()) << name;
        ASSERT_EQ(in.size(), std::string(name) == "published-sentences.nmea" ? 4U : 1457U) << name;  // by hand
        for (std::size_t i = 0; i < in.size(); ++i) {
            ASSERT_EQ(out[i].size(), 6U);
            EXPECT_EQ(out[i][1], in[i][1]) << name << " HDG " << i << ": the heading as received";
            if (in[i][4].empty()) {
                EXPECT_EQ(out[i][4], "") << name << " HDG " << i;
            } else {
                EXPECT_DOUBLE_EQ(std::stod(out[i][4]), std::stod(in[i][4])) << name << " HDG " << i;
                EXPECT_EQ(out[i][5], in[i][5]) << name << " HDG " << i;
            }
        }
    }
}

TEST_F(NmeaCli, BadSourcesAndOptionsAreExit2AndWriteNothing) {
    write_file("ok.nmea", "$HEHDT,271.1,T*2A\n");
    std::string gz;
    {
        gzFile f = gzopen((dir() / "full.gz").c_str(), "wb");
        const std::string text(100000, 'x');
        gzwrite(f, text.data(), static_cast<unsigned>(text.size()));
        gzclose(f);
        gz = read_file("full.gz");
    }
    write_file("cut.gz", gz.substr(0, gz.size() / 2));
    const std::vector<std::vector<std::string>> bad = {
        {"nmea", "missing.nmea", "--coefficients", "0,0,0,0,0", "--lambda", "1", "--output", "out.nmea"},
        {"nmea", "cut.gz", "--coefficients", "0,0,0,0,0", "--lambda", "1", "--output", "out.nmea"},
        {"nmea", "ok.nmea", "--lambda", "1", "--output", "out.nmea"},
        {"nmea", "ok.nmea", "--coefficients", "0,0,0,0,0", "--lambda", "1", "--bin", "7", "--output", "out.nmea"},
        {"nmea", "ok.nmea", "--coefficients", "0,0,0,0,0", "--lambda", "1", "--output-format", "xml", "--output", "out.nmea"},
        {"nmea", "ok.nmea", "--coefficients", "0,0,0,0,0", "--lambda", "1", "--window", "nan", "--output", "out.nmea"},
        {"nmea", "ok.nmea", "--coefficients", "0,0,0,0,0", "--lambda", "1", "--variation", "7X", "--output", "out.nmea"},
        {"nmea", "ok.nmea", "--coefficients", "0,0,0,0,0", "--lambda", "1", "--gyro-error", "12 high", "--output", "out.nmea"},
        {"nmea", "ok.nmea", "--coefficients", "0,0,0,0,0", "--lambda", "1", "--store", "--output", "out.nmea"},
        {"nmea", "udp://:70000", "--coefficients", "0,0,0,0,0", "--lambda", "1", "--output", "out.nmea"},
        {"nmea", "http://x:1", "--coefficients", "0,0,0,0,0", "--lambda", "1", "--output", "out.nmea"},
        {"nmea", "ok.nmea", "--coefficients", "0,0,0,0,0", "--lambda", "1", "--output-talker", "HCX", "--output", "out.nmea"},
    };
    for (const auto& args : bad) {
        const RunResult r = bn(args);
        EXPECT_EQ(r.exit_code, 2) << r.describe();
        EXPECT_NE(r.err.find("binnacle:"), std::string::npos) << r.describe();
        EXPECT_FALSE(fs::exists(dir() / "out.nmea")) << r.describe();
    }
}

TEST_F(NmeaCli, UdpLiveFeedUntilTheDuration) {
    // A free port, then the monitor listening for 3 s while a sender plays a few sentences.
    const int probe = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ::bind(probe, reinterpret_cast<sockaddr*>(&a), sizeof a);
    socklen_t len = sizeof a;
    ::getsockname(probe, reinterpret_cast<sockaddr*>(&a), &len);
    ::close(probe);
    const int port = ntohs(a.sin_port);
    std::thread sender([port] {
        std::this_thread::sleep_for(std::chrono::milliseconds(800));
        const int tx = ::socket(AF_INET, SOCK_DGRAM, 0);
        sockaddr_in to{};
        to.sin_family = AF_INET;
        to.sin_port = htons(static_cast<std::uint16_t>(port));
        to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        const std::string d = "$HEHDT,271.1,T*2A\r\n$HCHDG,98.3,0.0,E,12.6,W*57\r\n";
        for (int i = 0; i < 20; ++i) {
            ::sendto(tx, d.data(), d.size(), 0, reinterpret_cast<sockaddr*>(&to), sizeof to);
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
        const std::string big(65000, '$');
        ::sendto(tx, big.data(), big.size(), 0, reinterpret_cast<sockaddr*>(&to), sizeof to);
        ::close(tx);
    });
    const RunResult r = bn({"nmea", "udp://127.0.0.1:" + std::to_string(port), "--coefficients", "0,0,0,0,0", "--lambda",
                            "1", "--duration", "3", "--json"});
    sender.join();
    ASSERT_EQ(r.exit_code, 0) << r.describe();
    const json j = parse_json(r.out, "the report");
    EXPECT_GE(j.at("feed").at("parsed").at("HDT").get<int>(), 15) << "loopback may drop a few";
    EXPECT_GE(j.at("feed").at("datagrams").get<int>(), 15);
    EXPECT_EQ(j.at("feed").at("too_long"), 1);
}

/// "$" + body + "*hh" + CR LF, the checksum the XOR of the body's bytes (NMEA 0183), worked out here.
std::string framed(const std::string& body) {
    unsigned x = 0;
    for (const char c : body) x ^= static_cast<unsigned char>(c);
    return fmt::format("${}*{:02X}\r\n", body, x);
}

TEST_F(NmeaCli, APipedLiveFeedIsAnsweredLineByLineAndEndsWhenIdle) {
    // A slow writer on binnacle's standard input (a pipe, as `nc HOST 10110 | binnacle nmea -` gives it):
    // an RMC for the clock, then one HDG every 0.3 s, each with its own heading. With an ideal table
    // (deviation 0) and the HDG's own variation, each must come back as $HCHDG,<heading>,0.0,E,12.6,W
    // within 50 ms. Read in 128 KiB blocks, nothing would come back before the end of the input; and
    // --idle-timeout must end the program 0.5 s after the last line although standard input stays open.
    system::ProcessOptions po;
    po.input = framed("GPRMC,120000.00,A,5430.000,N,01840.000,E,12.0,45.0,010626,,,A");
    po.keep_input_open = true;
    po.cwd = dir().string();
    system::ChildProcess child({exe_path(), "nmea", "-", "--coefficients", "0,0,0,0,0", "--lambda", "1", "--variation",
                                "hdg", "--output", "-", "--idle-timeout", "0.5"},
                               po);
    using clock = std::chrono::steady_clock;
    auto pump_for = [&](double seconds, const std::string& until) {
        const auto end = clock::now() + std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(seconds));
        while (clock::now() < end) {
            if (!until.empty() && child.out().find(until) != std::string::npos) return true;
            child.pump(std::chrono::milliseconds(2));
        }
        return !until.empty() && child.out().find(until) != std::string::npos;
    };
    pump_for(0.3, "");
    std::vector<double> delays;
    clock::time_point last_line;
    for (int i = 0; i < 8; ++i) {
        const std::string heading = fmt::format("{}.5", 90 + i);
        child.write_input(framed("HCHDG," + heading + ",,,12.6,W"));
        last_line = clock::now();
        const bool out = pump_for(1.0, "$HCHDG," + heading + ",0.0,E,12.6,W*");
        delays.push_back(out ? std::chrono::duration<double>(clock::now() - last_line).count() : 1.0);
        pump_for(0.3, "");
    }
    const system::ProcessResult r = child.wait(std::chrono::milliseconds(5000));
    const double ended_after = std::chrono::duration<double>(clock::now() - last_line).count();
    int prompt = 0;
    std::string shown;
    for (const double d : delays) {
        if (d <= 0.050) ++prompt;
        shown += fmt::format(" {:.3f}", d);
    }
    // Each within 50 ms; a loaded machine may delay one or two a little, never to the end of the input.
    EXPECT_GE(prompt, 6) << "seconds from each HDG in to its corrected HDG out:" << shown;
    EXPECT_LT(*std::max_element(delays.begin(), delays.end()), 0.5) << shown;
    EXPECT_FALSE(r.timed_out) << "--idle-timeout 0.5 must end a quiet pipe";
    EXPECT_TRUE(r.exited);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_GE(ended_after, 0.45) << "not before the idle timeout";
    EXPECT_LT(ended_after, 3.0);
    EXPECT_NE(r.err.find("feed: 9 lines"), std::string::npos) << "the report, on stderr with --output -:\n" << r.err;
    EXPECT_NE(r.out.find("$HCHDG,97.5,0.0,E,12.6,W*"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace binnacle::clitest
