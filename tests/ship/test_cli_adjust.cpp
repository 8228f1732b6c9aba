// `binnacle adjust` end to end (docs/adjustment.md §6): a session file created, resumed and refused when its
// settings change; readings from --step, from a file and from standard input; --json lines; the report; the
// teaching mode on a simulated ship; hostile readings and session files → exit 2 and nothing appended.
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_harness.hpp"

namespace binnacle::clitest {
namespace {

using nlohmann::json;

/// Each line of `text` as one JSON object (JSON Lines).
std::vector<json> json_lines(const std::string& text) {
    std::vector<json> out;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line))
        if (!line.empty()) out.push_back(parse_json(line, "a JSON line"));
    return out;
}

class AdjustCli : public CliTest {};

TEST_F(AdjustCli, ASessionIsCreatedResumedAndKeepsItsSettings) {
    const RunResult first = bn({"adjust", "--session", "s.adj", "--lambda", "0.9", "--step", "N 008.9"});
    ASSERT_EQ(first.exit_code, 0) << first.describe();
    EXPECT_NE(first.out.find("C magnets: remove all (8.9°W): bring the compass to 000.0°"), std::string::npos)
        << first.out;
    std::string file = read_file("s.adj");
    EXPECT_EQ(file.rfind("# binnacle adjust session 1\n", 0), 0u) << file;
    EXPECT_NE(file.find("# option lambda 0.9\n"), std::string::npos) << file;
    EXPECT_NE(file.find("\nN 008.9\n"), std::string::npos) << file;

    // Resumed: step 2, on E, all of B; the JSON keys of the contract.
    const RunResult second = bn({"adjust", "--session", "s.adj", "--step", "E 16.2E", "--json"});
    ASSERT_EQ(second.exit_code, 0) << second.describe();
    const auto lines = json_lines(second.out);
    ASSERT_EQ(lines.size(), 1u) << second.out;
    const json& j = lines[0];
    EXPECT_EQ(j.at("type"), "step");
    EXPECT_EQ(j.at("step"), 2);
    EXPECT_EQ(j.at("heading"), "E");
    EXPECT_DOUBLE_EQ(j.at("magnetic_heading").get<double>(), 90.0);
    EXPECT_NEAR(j.at("deviation").get<double>(), 16.2, 1e-9);
    EXPECT_EQ(j.at("corrector"), "B magnets");
    EXPECT_EQ(j.at("removal"), "all");
    EXPECT_NEAR(j.at("bring_compass_to").get<double>(), 90.0, 1e-9);
    EXPECT_NEAR(j.at("target_deviation").get<double>(), 0.0, 1e-9);
    for (const char* k : {"input", "compass_reading", "remove", "coefficient_change", "direction", "estimate", "next",
                          "warnings"})
        EXPECT_TRUE(j.contains(k)) << k;
    for (const char* k : {"coefficients", "std_error", "determined", "lambda", "on_headings", "largest", "readings",
                          "chi2", "dof"})
        EXPECT_TRUE(j.at("estimate").contains(k)) << k;
    EXPECT_EQ(j.at("next"), "S");
    EXPECT_EQ(second.err, "") << "--json keeps stderr quiet";
    const RunResult third = bn({"adjust", "--session", "s.adj", "--finish"});
    ASSERT_EQ(third.exit_code, 0) << third.describe();
    EXPECT_NE(third.err.find("resumed s.adj with 2 steps"), std::string::npos) << third.err;

    // A different λ on the command line is refused; the file is untouched.
    file = read_file("s.adj");
    const RunResult clash = bn({"adjust", "--session", "s.adj", "--lambda", "0.8", "--step", "S 180"});
    EXPECT_EQ(clash.exit_code, 2) << clash.describe();
    EXPECT_NE(clash.err.find("--lambda 0.9"), std::string::npos) << clash.err;
    EXPECT_EQ(read_file("s.adj"), file);
    const RunResult plan = bn({"adjust", "--session", "s.adj", "--plan", "E,N,W,S,NE,SE", "--step", "S 180"});
    EXPECT_EQ(plan.exit_code, 2) << plan.describe();
    EXPECT_EQ(read_file("s.adj"), file);
}

// An empty session file (touch s.adj) was read as a session already started, so its header was never
// written: the readings appended made a file the next run refused ("not a binnacle adjust session").
TEST_F(AdjustCli, AnEmptySessionFileGetsItsHeaderAndResumes) {
    write_file("empty.adj", "");
    const RunResult first = bn({"adjust", "--session", "empty.adj", "--lambda", "0.9", "--step", "N 008.9"});
    ASSERT_EQ(first.exit_code, 0) << first.describe();
    const std::string file = read_file("empty.adj");
    EXPECT_EQ(file.rfind("# binnacle adjust session 1\n", 0), 0u) << file;
    EXPECT_NE(file.find("\nN 008.9\n"), std::string::npos) << file;
    const RunResult second = bn({"adjust", "--session", "empty.adj", "--finish"});
    ASSERT_EQ(second.exit_code, 0) << second.describe();
    EXPECT_NE(second.err.find("resumed empty.adj with 1 step"), std::string::npos) << second.err;
}

TEST_F(AdjustCli, StandardInputTheReportAndDone) {
    // A whole round typed in, then the end-of-adjustment report (the end of the input ends the session).
    const std::string readings = "N 008.9\nE 073.8\n# a comment\n\nS 179.7\nW 269.2\nNE 040.2\nSE 134.6\ndone\n";
    const RunResult r = bn({"adjust", "--lambda", "0.9", "--json"}, readings);
    ASSERT_EQ(r.exit_code, 0) << r.describe();
    const auto lines = json_lines(r.out);
    ASSERT_EQ(lines.size(), 7u) << r.out;
    for (int i = 0; i < 6; ++i) EXPECT_EQ(lines[static_cast<std::size_t>(i)].at("step"), i + 1);
    const json& rep = lines.back();
    EXPECT_EQ(rep.at("type"), "report");
    for (const char* k : {"estimate", "check_swing_needed", "reasons", "advice", "done", "table"})
        EXPECT_TRUE(rep.contains(k)) << k;
    EXPECT_EQ(rep.at("done").at("B"), true);
    EXPECT_EQ(rep.at("done").at("C"), true);
    EXPECT_EQ(rep.at("done").at("D"), true);
    EXPECT_EQ(rep.at("done").at("heeling_magnet"), false);
    EXPECT_EQ(rep.at("check_swing_needed"), false) << rep.at("reasons").dump();
    EXPECT_EQ(rep.at("table").size(), 24u);  // every 15° of compass course
    // The residual on every course is within the Register's 3°.
    for (const json& row : rep.at("table")) EXPECT_LT(std::fabs(row.at("deviation").get<double>()), 3.0);
    EXPECT_EQ(listing(), std::vector<std::string>{}) << "no session file asked for, none written";
}

TEST_F(AdjustCli, AnInputFileAndFinish) {
    write_file("round.txt", "N 8.9W\nE 16.2E\nS 0.3E\nW 0.8E\nNE 4.8E\nSE 0.4E\n");
    const RunResult r = bn({"adjust", "--session", "s.adj", "--input", "round.txt"});
    ASSERT_EQ(r.exit_code, 0) << r.describe();
    EXPECT_NE(r.out.find("end of the adjustment"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("check swing needed: no"), std::string::npos) << r.out;
    // --finish alone on the resumed session prints the same report.
    const RunResult f = bn({"adjust", "--session", "s.adj", "--finish"});
    ASSERT_EQ(f.exit_code, 0) << f.describe();
    EXPECT_NE(f.out.find("check swing needed: no"), std::string::npos) << f.out;
    EXPECT_NE(f.out.find("binnacle swing record"), std::string::npos) << "the end says how to keep the adjustment";
}

TEST_F(AdjustCli, AnInputFileIsReadWithFinishToo) {
    // --input names the readings: they are taken with --finish as without it, then the report.
    write_file("round.txt", "N 8.9W\nE 16.2E\nS 0.3E\nW 0.8E\nNE 4.8E\nSE 0.4E\n");
    const RunResult r = bn({"adjust", "--input", "round.txt", "--lambda", "0.9", "--finish", "--json"});
    ASSERT_EQ(r.exit_code, 0) << r.describe();
    const std::vector<json> lines = json_lines(r.out);
    ASSERT_EQ(lines.size(), 7u) << r.out;  // six steps, one report
    EXPECT_EQ(lines[5].at("type"), "step");
    EXPECT_EQ(lines[6].at("type"), "report");
    EXPECT_EQ(lines[6].at("estimate").at("readings"), 6);
    // --step and --input are two sources of readings: one of them.
    const RunResult both = bn({"adjust", "--input", "round.txt", "--step", "N 8.9W"});
    EXPECT_EQ(both.exit_code, 2) << both.describe();
    EXPECT_EQ(both.err, "binnacle: --input: --step and --input both give the readings: give one of them\n");
}

TEST_F(AdjustCli, HostileReadingsAreRefusedAndNothingIsAppended) {
    ASSERT_EQ(bn({"adjust", "--session", "s.adj", "--step", "N 008.9"}).exit_code, 0);
    const std::string before = read_file("s.adj");
    for (const std::string& bad : std::vector<std::string>{"N 400", "Q 12", "N", "N 12 13", "E 3.5X", "vfi", "vfi -1", "vfi nan", "N nan", "N inf", "W 2",
          "NE 1e400", std::string("N \x01\xff", 4), std::string(5000, 'N'), "S 181 after", "E 90 check extra"}) {
        const RunResult r = bn({"adjust", "--session", "s.adj", "--step", bad});
        EXPECT_EQ(r.exit_code, 2) << r.describe();
        EXPECT_NE(r.err.find("binnacle:"), std::string::npos) << r.describe();
        EXPECT_EQ(read_file("s.adj"), before) << "after " << r.describe();
    }
    // Standard input (not a terminal): the good lines before the bad one are kept, the bad one is not.
    const RunResult r = bn({"adjust", "--session", "s.adj"}, std::string("E 073.8\nS 999\nW 269.2\n"));
    EXPECT_EQ(r.exit_code, 2) << r.describe();
    EXPECT_NE(r.err.find("stdin:2"), std::string::npos) << r.err;
    EXPECT_EQ(read_file("s.adj"), before + "E 073.8\n");
}

TEST_F(AdjustCli, HostileSessionFilesAreRefused) {
    write_file("not.adj", "N 008.9\n");
    write_file("bad-option.adj", "# binnacle adjust session 1\n# option lambda banana\n");
    write_file("unknown-option.adj", "# binnacle adjust session 1\n# option colour red\n");
    write_file("bad-line.adj", "# binnacle adjust session 1\nN 008.9\nX 12\n");
    write_file("binary.adj", std::string("# binnacle adjust session 1\n\0\0\xff\xfe", 32));
    for (const char* f : {"not.adj", "bad-option.adj", "unknown-option.adj", "bad-line.adj", "binary.adj"}) {
        const std::string before = read_file(f);
        const RunResult r = bn({"adjust", "--session", f, "--step", "E 073.8"});
        EXPECT_EQ(r.exit_code, 2) << r.describe();
        EXPECT_NE(r.err.find(f), std::string::npos) << "the message names the file: " << r.err;
        EXPECT_EQ(read_file(f), before) << f;
    }
    const RunResult dir = bn({"adjust", "--session", ".", "--step", "E 073.8"});
    EXPECT_NE(dir.exit_code, 0) << dir.describe();
    const RunResult opts = bn({"adjust", "--sigma", "nan", "--step", "N 1"});
    EXPECT_EQ(opts.exit_code, 2) << opts.describe();
    const RunResult vfi = bn({"adjust", "--step", "vfi 1.1"});
    EXPECT_EQ(vfi.exit_code, 2) << "a vfi line needs λ: " << vfi.describe();
}

TEST_F(AdjustCli, TheTeachingModeLeavesTheSimulatedShipWithinTheLimit) {
    const std::string ship = (examples_dir() / "ship_unadjusted.json").string();
    const RunResult r = bn({"adjust", "--simulate", ship, "--vfi", "--seed", "3"});
    ASSERT_EQ(r.exit_code, 0) << r.describe();
    EXPECT_NE(r.out.find("> N "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("the simulator's truth"), std::string::npos) << r.out;
    const RunResult j = bn({"adjust", "--simulate", ship, "--vfi", "--seed", "3", "--json"});
    ASSERT_EQ(j.exit_code, 0) << j.describe();
    const auto lines = json_lines(j.out);
    ASSERT_EQ(lines.size(), 8u) << j.out;  // six headings, the instrument, the report
    EXPECT_EQ(lines[6].at("corrector"), "heeling magnet");
    const json& rep = lines.back();
    ASSERT_TRUE(rep.contains("simulated")) << rep.dump();
    const json& truth = rep.at("simulated");
    ASSERT_TRUE(truth.contains("after")) << truth.dump();
    for (const char* k : {"B", "C", "D"})
        EXPECT_LT(std::fabs(truth.at("after").at(k).get<double>()), 1.0) << k << " " << truth.dump();
    const RunResult bad = bn({"adjust", "--simulate", "missing.json"});
    EXPECT_EQ(bad.exit_code, 2) << bad.describe();
}

}  // namespace
}  // namespace binnacle::clitest
