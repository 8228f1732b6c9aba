// The workbench's JSON API over real HTTP on loopback: `binnacle serve --port 0` as a child process and
// cpp-httplib's client. The numbers are refereed by the simulator (`binnacle simulate --coefficients`
// writes a noise-free swing of a ship whose coefficients are known) and by the CLI itself (the API must
// answer exactly what the command prints); hostile requests get a JSON error and change nothing.
#include <signal.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <algorithm>
#include <thread>

#include <gtest/gtest.h>
#include <httplib.h>
#include <nlohmann/json.hpp>

#include "cli_harness.hpp"
#include "server_process.hpp"

namespace {

using binnacle::clitest::CliTest;
using binnacle::wbtest::ServerProcess;
using json = nlohmann::json;

// The ship of these tests, degrees: A, B, C, D, E (exact × 180/π), and λ.
constexpr double kA = 0.5, kB = 6.0, kC = -4.0, kD = 2.0, kE = 0.3, kLambda = 0.9;

class WorkbenchApi : public CliTest {
protected:
    void SetUp() override {
        CliTest::SetUp();
        db_ = (dir() / "record.db").string();
        server_ = std::make_unique<ServerProcess>(binnacle::clitest::exe_path(), db_, std::vector<std::string>{"--quiet"});
        ASSERT_TRUE(server_->started()) << server_->log();
        client_ = std::make_unique<httplib::Client>("127.0.0.1", server_->port());
        client_->set_read_timeout(60, 0);
    }
    void TearDown() override {
        client_.reset();
        if (server_) {
            const auto status = server_->stop(SIGTERM, 10);
            EXPECT_EQ(status, std::optional<int>(0)) << server_->log();
            EXPECT_EQ(server_->log().find("runtime error"), std::string::npos) << server_->log();
            EXPECT_EQ(server_->log().find("Sanitizer"), std::string::npos) << server_->log();
        }
        CliTest::TearDown();
    }

    /// POSTs `body` as JSON; the status and the parsed answer (null when it is not JSON).
    std::pair<int, json> post(const std::string& path, const json& body) {
        auto r = client_->Post(path.c_str(), body.dump(), "application/json");
        if (!r) return {0, json()};
        return {r->status, json::parse(r->body, nullptr, false)};
    }
    std::pair<int, json> get(const std::string& path) {
        auto r = client_->Get(path.c_str());
        if (!r) return {0, json()};
        return {r->status, json::parse(r->body, nullptr, false)};
    }
    /// A noise-free swing of the test ship on every `step` degrees of compass course, with H_k/H.
    std::string swing_csv(int step) const {
        const auto r = bn({"simulate", "--coefficients", "0.5,6,-4,2,0.3", "--lambda", "0.9", "--step",
                           std::to_string(step)});
        EXPECT_EQ(r.exit_code, 0) << r.describe();
        return r.out;
    }
    /// A vessel with a standard compass and the test ship's swing recorded as its full adjustment.
    void make_vessel_with_table() {
        auto [s1, v] = post("/api/vessel/add", {{"name", "Example"}, {"imo", "9074729"}});
        ASSERT_EQ(s1, 200) << v.dump();
        auto [s2, c] = post("/api/compass/add", {{"vessel", "9074729"}, {"name", "standard"}});
        ASSERT_EQ(s2, 200) << c.dump();
        auto [s3, a] = post("/api/swing/record", {{"vessel", "9074729"}, {"date", "2026-11-28"},
                                                  {"place", "Gdańsk roads"}, {"adjuster", "J. Smith"},
                                                  {"stdin", swing_csv(45)}});
        ASSERT_EQ(s3, 200) << a.dump();
    }
    std::string export_record() const {
        const auto r = bn({"export", "--db", db_});
        return r.out;
    }

    std::string db_;
    std::unique_ptr<ServerProcess> server_;
    std::unique_ptr<httplib::Client> client_;
};

TEST_F(WorkbenchApi, ServesThePagesFromTheBinary) {
    auto r = client_->Get("/");
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 200);
    EXPECT_NE(r->get_header_value("Content-Type").find("text/html"), std::string::npos);
    EXPECT_NE(r->body.find("<html"), std::string::npos);
    EXPECT_FALSE(r->get_header_value("Content-Security-Policy").empty());
    auto js = client_->Get("/app.js");
    ASSERT_TRUE(js);
    EXPECT_EQ(js->status, 200);
    EXPECT_NE(js->get_header_value("Content-Type").find("javascript"), std::string::npos);
    // Nothing on the page comes from elsewhere: no http(s):// sources.
    EXPECT_EQ(r->body.find("src=\"http"), std::string::npos);
    EXPECT_EQ(r->body.find("href=\"http"), std::string::npos);
}

TEST_F(WorkbenchApi, InfoNamesTheRecordAndTheCommands) {
    auto [status, j] = get("/api/info");
    ASSERT_EQ(status, 200);
    EXPECT_EQ(j["name"], "binnacle");
    EXPECT_EQ(j["db"], db_);
    bool has_actualize = false;
    for (const auto& c : j["commands"]) has_actualize |= c["path"] == "actualize";
    EXPECT_TRUE(has_actualize);
}

// The API offers a command's options from the CLI's own option table (`binnacle options --json`): all of
// them but the positionals, those that name a file on the server (refused, with that reason, and nothing
// written), those the server sets (--json, --db, --csv) and the stdin-only ones.
TEST_F(WorkbenchApi, OffersTheCliOptionsButFilesAndRefusesFileOptions) {
    const auto r = bn({"options", "--json"});
    ASSERT_EQ(r.exit_code, 0) << r.describe();
    const json table = json::parse(r.out);
    auto [status, info] = get("/api/info");
    ASSERT_EQ(status, 200);
    std::size_t file_options = 0;
    for (const json& c : info["commands"]) {
        std::string words = c["path"].get<std::string>();
        std::replace(words.begin(), words.end(), '/', ' ');
        const auto cli = std::find_if(table.begin(), table.end(), [&](const json& t) { return t["command"] == words; });
        ASSERT_NE(cli, table.end()) << words;
        std::vector<std::string> expected, files;
        for (const json& o : (*cli)["options"]) {
            if (o["positional"].get<bool>() || o["long"].empty()) continue;
            const std::string name = o["long"][0];
            if (o["names_file"].get<bool>()) files.push_back(name);
            else if (name != "json" && name != "db" && name != "csv" &&
                     std::find(c["stdin_options"].begin(), c["stdin_options"].end(), name) == c["stdin_options"].end() &&
                     !(words == "vessel show" && name == "vessel"))
                expected.push_back(name);
        }
        EXPECT_EQ(c["options"].get<std::vector<std::string>>(), expected) << words;
        for (const std::string& f : files) {
            if (std::find(c["stdin_options"].begin(), c["stdin_options"].end(), f) != c["stdin_options"].end()) continue;
            const auto target = dir() / ("written-by-" + f);
            auto [s, e] = post("/api/" + c["path"].get<std::string>(), {{f, target.string()}});
            EXPECT_EQ(s, 400) << words << " --" << f;
            // --db has its own reason: the record is the one the server was started with.
            EXPECT_NE(e.value("error", "").find(f == "db" ? "not offered over the API" : "names a file on the server"),
                      std::string::npos)
                << e.dump();
            EXPECT_FALSE(std::filesystem::exists(target)) << target;
            ++file_options;
        }
    }
    EXPECT_GE(file_options, 20u);  // --output, --data-dir, --append, --plot, --record, --session … of the API's commands
    // An option of another observation method is not one of this one's.
    auto [s, e] = post("/api/observe/sun", {{"gyro-heading", "10"}});
    EXPECT_EQ(s, 400);
    EXPECT_NE(e.value("error", "").find("not an option of binnacle observe/sun"), std::string::npos) << e.dump();
}

TEST_F(WorkbenchApi, AnalyzeRecoversTheSimulatedShipAndMatchesTheCli) {
    const std::string csv = swing_csv(15);
    auto [status, j] = post("/api/analyze", {{"stdin", csv}, {"step", 15}});
    ASSERT_EQ(status, 200) << j.dump();
    ASSERT_TRUE(j["ok"].get<bool>());
    const json& c = j["result"]["coefficients"];
    EXPECT_NEAR(c["A"].get<double>(), kA, 1e-6);
    EXPECT_NEAR(c["B"].get<double>(), kB, 1e-6);
    EXPECT_NEAR(c["C"].get<double>(), kC, 1e-6);
    EXPECT_NEAR(c["D"].get<double>(), kD, 1e-6);
    EXPECT_NEAR(c["E"].get<double>(), kE, 1e-6);
    EXPECT_NEAR(j["result"]["lambda"].get<double>(), kLambda, 1e-6);
    EXPECT_EQ(j["result"]["table"].size(), 24u);
    // Exactly what the command prints.
    write_file("swing.csv", csv);
    const json cli = bn_json({"analyze", "swing.csv", "--step", "15", "--json"});
    json api = j["result"];
    api.erase("input");  // the input's name: "stdin" over the API
    json expected = cli;
    expected.erase("input");
    EXPECT_EQ(api, expected);
}

TEST_F(WorkbenchApi, BadSwingGetsTheCliMessageAndExit2) {
    const std::string csv = "compass_course,deviation\n000,1E\n045,3.5X\n090,1W\n";
    auto [status, j] = post("/api/analyze", {{"stdin", csv}});
    EXPECT_EQ(status, 400);
    EXPECT_FALSE(j["ok"].get<bool>());
    EXPECT_EQ(j["exit"], 2);
    const auto r = bn({"analyze", "-"}, csv);
    EXPECT_EQ(r.exit_code, 2);
    std::string cli = r.err.substr(0, r.err.find('\n'));
    cli.erase(0, std::string("binnacle: ").size());
    EXPECT_EQ(j["error"].get<std::string>(), cli);
    EXPECT_NE(cli.find("deviation"), std::string::npos);
}

TEST_F(WorkbenchApi, RecordSwingActualizeAndHistory) {
    make_vessel_with_table();
    auto [s0, list] = get("/api/vessel/list");
    ASSERT_EQ(s0, 200) << list.dump();
    ASSERT_EQ(list["result"].size(), 1u);
    // The ship's B and C have drifted to 4.5°, -2.5°: on compass course 045 the simulator gives δ and H_k/H.
    const auto sim = bn({"simulate", "--coefficients", "0.5,4.5,-2.5,2,0.3", "--lambda", "0.9", "--step", "45"});
    ASSERT_EQ(sim.exit_code, 0) << sim.describe();
    std::string line;
    for (std::size_t at = 0; at < sim.out.size();) {
        const std::size_t end = sim.out.find('\n', at);
        const std::string l = sim.out.substr(at, end - at);
        if (l.rfind("45", 0) == 0 || l.rfind("045", 0) == 0) line = l;
        at = end == std::string::npos ? sim.out.size() : end + 1;
    }
    ASSERT_FALSE(line.empty()) << sim.out;
    const std::size_t c1 = line.find(','), c2 = line.find(',', c1 + 1), c3 = line.find(',', c2 + 1);
    const std::string deviation = line.substr(c1 + 1, c2 - c1 - 1);
    const std::string hk = line.substr(c2 + 1, c3 == std::string::npos ? std::string::npos : c3 - c2 - 1);
    const json request = {{"vessel", "9074729"}, {"course", "045"}, {"deviation", deviation}, {"hk-ratio", hk},
                          {"m-delta", 0.5}, {"m-hk", 0.01}, {"m-h", 0.01}, {"m-lambda", 0.01},
                          {"date", "2027-03-01"}, {"dry-run", true}};
    auto [s1, dry] = post("/api/actualize", request);
    ASSERT_EQ(s1, 200) << dry.dump();
    EXPECT_NEAR(dry["result"]["B"].get<double>(), 4.5, 1e-6);
    EXPECT_NEAR(dry["result"]["C"].get<double>(), -2.5, 1e-6);
    EXPECT_NEAR(dry["result"]["dB"].get<double>(), 1.5, 1e-6);
    EXPECT_NEAR(dry["result"]["dC"].get<double>(), -1.5, 1e-6);
    EXPECT_FALSE(dry["result"].contains("actualization_id"));
    json save = request;
    save.erase("dry-run");
    save["observer"] = "2/O";
    auto [s2, saved] = post("/api/actualize", save);
    ASSERT_EQ(s2, 200) << saved.dump();
    EXPECT_TRUE(saved["result"].contains("actualization_id"));
    auto [s3, hist] = get("/api/history?vessel=9074729");
    ASSERT_EQ(s3, 200) << hist.dump();
    EXPECT_NE(hist.dump().find("2027-03-01"), std::string::npos);
    auto [s4, status] = get("/api/status?vessel=9074729&date=2027-03-02");
    ASSERT_EQ(s4, 200) << status.dump();
}

TEST_F(WorkbenchApi, TableAndAccuracyByGet) {
    auto [s1, t] = get("/api/table?coefficients=0.5,6,-4,2,0.3&step=10");
    ASSERT_EQ(s1, 200) << t.dump();
    EXPECT_EQ(t["result"].size(), 36u);
    // The seed's eq. (16) at KK = 090: m_ΔB = m_δ (the H terms drop with cos KK = 0).
    auto [s2, a] = get("/api/accuracy?coefficients=0,0,0,0,0&lambda=1&course=090&m-delta=0.5&m-hk=0.01&m-h=0.01&m-lambda=0.01");
    ASSERT_EQ(s2, 200) << a.dump();
    EXPECT_NEAR(a["result"]["m_dB_eq16"].get<double>(), 0.5, 1e-9);
}

TEST_F(WorkbenchApi, GuidedAdjustmentIsReplayedFromTheLines) {
    auto [status, j] = post("/api/adjust", {{"stdin", "N 356.5\nE 3.5W\n"}, {"lambda", 0.9}});
    ASSERT_EQ(status, 200) << j.dump();
    ASSERT_TRUE(j["result"].is_array());
    EXPECT_EQ(j["result"].size(), 3u) << j.dump();  // two instructions and the report
}

TEST_F(WorkbenchApi, PicturesAndCardAreServedWithTheirTypes) {
    make_vessel_with_table();
    auto curve = client_->Get("/api/plot/curve?coefficients=0.5,6,-4,2,0.3");
    ASSERT_TRUE(curve);
    EXPECT_EQ(curve->status, 200) << curve->body;
    EXPECT_NE(curve->get_header_value("Content-Type").find("image/svg+xml"), std::string::npos);
    EXPECT_NE(curve->body.find("<svg"), std::string::npos);
    EXPECT_NE(curve->body.find("<text"), std::string::npos);
    auto napier = client_->Post("/api/plot/napier", json{{"swing", "-"}, {"stdin", swing_csv(45)}}.dump(),
                                "application/json");
    ASSERT_TRUE(napier);
    EXPECT_EQ(napier->status, 200) << napier->body;
    auto card = client_->Get("/api/card?vessel=9074729&format=pdf");
    ASSERT_TRUE(card);
    ASSERT_EQ(card->status, 200) << card->body;
    EXPECT_EQ(card->get_header_value("Content-Type"), "application/pdf");
    EXPECT_EQ(card->body.substr(0, 5), "%PDF-");
    auto svg = client_->Get("/api/card?vessel=9074729&format=svg&paper=letter&step=10");
    ASSERT_TRUE(svg);
    EXPECT_EQ(svg->status, 200) << svg->body;
    EXPECT_NE(svg->body.find("<svg"), std::string::npos);
}

TEST_F(WorkbenchApi, HostileRequestsGetJsonErrorsAndChangeNothing) {
    make_vessel_with_table();
    const std::string before = export_record();
    ASSERT_FALSE(before.empty());
    auto expect_error = [&](const httplib::Result& r, int status, const std::string& needle) {
        ASSERT_TRUE(r);
        EXPECT_EQ(r->status, status) << r->body;
        const json j = json::parse(r->body, nullptr, false);
        ASSERT_TRUE(j.is_object()) << r->body;
        EXPECT_FALSE(j["ok"].get<bool>());
        EXPECT_NE(j["error"].get<std::string>().find(needle), std::string::npos) << r->body;
    };
    expect_error(client_->Post("/api/analyze", "{not json", "application/json"), 400, "not valid JSON");
    expect_error(client_->Post("/api/analyze", "[1,2]", "application/json"), 400, "JSON object");
    expect_error(client_->Post("/api/analyze", "compass_course,deviation\n", "text/csv"), 415, "JSON");
    expect_error(client_->Get("/api/analyze"), 405, "POST");
    expect_error(client_->Get("/api/nothing"), 404, "no API endpoint");
    // Input quoted in an error is shown escaped (issue 15, item 7): a key, an option's value, a CSV header.
    expect_error(client_->Post("/api/table", "{\"b\xE2\x80\xAEogus\":1}", "application/json"), 400, "b\\u202eogus");
    expect_error(client_->Post("/api/analyze", json{{"stdin", "compass_course,deviation,\x1b[31mx\n0,1,2\n"}}.dump(),
                               "application/json"),
                 400, "\\x1b[31mx");
    {
        const auto r = client_->Post("/api/analyze", json{{"stdin", "compass_course,deviation,a\xE2\x81\xA7" "b\n0,1,2\n"}}.dump(),
                                     "application/json");
        ASSERT_TRUE(r);
        EXPECT_EQ(r->status, 400) << r->body;
        EXPECT_NE(r->body.find("a\\\\u2067b"), std::string::npos) << r->body;  // JSON text of the escape
        EXPECT_EQ(r->body.find("\xE2\x81\xA7"), std::string::npos) << r->body;
    }
    expect_error(client_->Get("/api/../../etc/passwd"), 404, "");
    expect_error(client_->Get("/../../etc/passwd"), 404, "");
    expect_error(client_->Get("/%2e%2e/%2e%2e/etc/passwd"), 404, "");
    expect_error(client_->Put("/api/analyze", "{}", "application/json"), 405, "GET and POST");
    expect_error(client_->Delete("/api/vessel/list"), 405, "GET and POST");
    // Options that name files on the server, or the server's own record.
    expect_error(client_->Post("/api/table", R"({"coefficients":"0,1,0,0,0","output":"/tmp/x"})", "application/json"),
                 400, "names a file");
    expect_error(client_->Post("/api/actualize", R"({"record":"/etc/passwd","course":"045"})", "application/json"),
                 400, "names a file");
    expect_error(client_->Post("/api/vessel/list", R"({"db":"/tmp/other.db"})", "application/json"), 400, "record");
    expect_error(client_->Post("/api/plot/curve", R"({"swing":"/etc/passwd"})", "application/json"), 400, "stdin");
    expect_error(client_->Post("/api/table", R"({"bogus":1})", "application/json"), 400, "not an option");
    expect_error(client_->Post("/api/table", R"({"coefficients":"0,1,0,0,0\n--output=/tmp/x"})", "application/json"),
                 400, "control characters");
    expect_error(client_->Post("/api/table", R"({"coefficients":{"a":1}})", "application/json"), 400, "string or a number");
    expect_error(client_->Post("/api/table", R"({"step":1e999})", "application/json"), 400, "");
    expect_error(client_->Post("/api/table", json{{"coefficients", std::string(5000, '1')}}.dump(), "application/json"),
                 400, "longer than");
    expect_error(client_->Post("/api/table", R"({"stdin":"x","coefficients":"0,1,0,0,0"})", "application/json"), 400,
                 "standard input");
    expect_error(client_->Post("/api/analyze", R"({"step":15})", "application/json"), 400, "stdin");
    // A value that looks like an option stays a value (--key=value).
    expect_error(client_->Post("/api/table", R"({"coefficients":"--help"})", "application/json"), 400, "");
    // The CLI's own refusals.
    expect_error(client_->Post("/api/table", R"({"coefficients":"0,1,0,0,0","step":7})", "application/json"), 400, "step");
    expect_error(client_->Post("/api/vessel/add", R"({"name":"X","imo":"1234568"})", "application/json"), 400, "IMO");
    expect_error(client_->Post("/api/actualize", R"({"vessel":"nobody","course":"045","deviation":"1E","hk-ratio":0.9})",
                               "application/json"),
                 400, "nobody");
    expect_error(client_->Get("/api/card?vessel=9074729&format=bmp"), 400, "");
    // Too large a body.
    expect_error(client_->Post("/api/analyze", json{{"stdin", std::string(3u << 20, 'x')}}.dump(), "application/json"),
                 413, "too large");
    EXPECT_EQ(export_record(), before);
}

TEST_F(WorkbenchApi, RefusesForeignHostsAndOrigins) {
    httplib::Headers evil_host = {{"Host", "evil.example:80"}};
    auto r1 = client_->Get("/api/vessel/list", evil_host);
    ASSERT_TRUE(r1);
    EXPECT_EQ(r1->status, 403);
    httplib::Headers evil_origin = {{"Origin", "http://evil.example"}};
    auto r2 = client_->Post("/api/vessel/add", evil_origin, R"({"name":"Evil"})", "application/json");
    ASSERT_TRUE(r2);
    EXPECT_EQ(r2->status, 403);
    auto [s, list] = get("/api/vessel/list");
    ASSERT_EQ(s, 200);
    EXPECT_EQ(list["result"].size(), 0u);
}

TEST_F(WorkbenchApi, ManyRequestsAtOnce) {
    const std::string csv = swing_csv(45);
    std::atomic<int> good{0};
    std::vector<std::thread> threads;
    for (int i = 0; i < 8; ++i)
        threads.emplace_back([&, i] {
            httplib::Client c("127.0.0.1", server_->port());
            c.set_read_timeout(60, 0);
            auto r = c.Post("/api/analyze", json{{"stdin", csv}, {"step", i % 2 ? 10 : 15}}.dump(), "application/json");
            if (r && r->status == 200) ++good;
        });
    for (auto& t : threads) t.join();
    EXPECT_EQ(good.load(), 8);
}

// ---- the server's life ---------------------------------------------------------------------------

class WorkbenchServer : public CliTest {};

TEST_F(WorkbenchServer, StopsCleanlyOnSigintWithAKeepAliveConnectionOpen) {
    for (int sig : {SIGINT, SIGTERM}) {
        ServerProcess s(binnacle::clitest::exe_path(), (dir() / "r.db").string());
        ASSERT_TRUE(s.started()) << s.log();
        httplib::Client c("127.0.0.1", s.port());
        c.set_keep_alive(true);
        auto r = c.Get("/api/info");
        ASSERT_TRUE(r);
        EXPECT_EQ(r->status, 200);
        const auto t0 = std::chrono::steady_clock::now();
        EXPECT_EQ(s.stop(sig, 10), std::optional<int>(0)) << s.log();
        const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        EXPECT_LT(took, 5.0) << "the keep-alive connection held the stop";
        EXPECT_NE(s.log().find("stopped"), std::string::npos) << s.log();
        EXPECT_NE(s.log().find("GET /api/info 200"), std::string::npos) << s.log();
    }
}

TEST_F(WorkbenchServer, WarnsLoudlyWhenNotOnLoopback) {
    ServerProcess s(binnacle::clitest::exe_path(), (dir() / "r.db").string(), {"--bind", "0.0.0.0"});
    ASSERT_TRUE(s.started()) << s.log();
    EXPECT_NE(s.log().find("WARNING: listening on 0.0.0.0, not on loopback"), std::string::npos) << s.log();
    EXPECT_EQ(s.stop(SIGTERM, 10), std::optional<int>(0));
}

TEST_F(WorkbenchServer, PortInUseAndBadRecordAreRefused) {
    ServerProcess first(binnacle::clitest::exe_path(), (dir() / "r.db").string());
    ASSERT_TRUE(first.started()) << first.log();
    const auto busy = bn({"serve", "--port", std::to_string(first.port()), "--db", (dir() / "r2.db").string()});
    EXPECT_EQ(busy.exit_code, 1) << busy.describe();
    EXPECT_NE(busy.err.find("cannot listen"), std::string::npos) << busy.describe();
    write_file("junk.db", "this is not a record, just text that is long enough to be looked at by SQLite......");
    const auto junk = bn({"serve", "--port", "0", "--db", (dir() / "junk.db").string()});
    EXPECT_EQ(junk.exit_code, 2) << junk.describe();
    EXPECT_EQ(read_file("junk.db").substr(0, 12), "this is not ");
    const auto port = bn({"serve", "--port", "70000"});
    EXPECT_EQ(port.exit_code, 2);
}

}  // namespace
