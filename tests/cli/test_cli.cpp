// binnacle CLI end to end: help, version, option errors, standard input, output files.
// (Analysis contracts: test_cli_analyze.cpp; table and convert: test_cli_table.cpp; hostile input:
// test_cli_hostile.cpp.)
#include <algorithm>
#include <regex>
#include <utility>
#include <string>
#include <vector>

#include "cli_harness.hpp"

namespace binnacle::clitest {
namespace {

using Cli = CliTest;

const std::vector<std::string> kSubcommands = {"simulate", "analyze", "table", "convert"};

TEST_F(Cli, ExecutableAndExamplesExist) {
    ASSERT_TRUE(fs::exists(exe_path())) << exe_path();
    ASSERT_TRUE(fs::exists(examples_dir() / "swing.csv"));
    ASSERT_TRUE(fs::exists(examples_dir() / "ship.json"));
}

/// The subcommands listed under "Subcommands:" in `binnacle --help` (CLI11's layout: two spaces, the name).
std::vector<std::string> listed_subcommands(const std::string& help) {
    std::vector<std::string> names;
    const auto at = help.find("Subcommands:\n");
    if (at == std::string::npos) return names;
    std::size_t p = at + std::string("Subcommands:\n").size();
    while (p < help.size() && help.compare(p, 2, "  ") == 0) {
        const std::size_t start = help.find_first_not_of(' ', p);
        const std::size_t end = help.find_first_of(" \n", start);
        names.push_back(help.substr(start, end - start));
        p = help.find('\n', p);
        if (p == std::string::npos) break;
        ++p;
    }
    return names;
}

TEST_F(Cli, EverySubcommandHasHelpWithExamples) {
    // The four of the contract, and whatever else the top-level help lists.
    std::vector<std::string> subs = kSubcommands;
    for (const auto& s : listed_subcommands(bn({"--help"}).out))
        if (std::find(subs.begin(), subs.end(), s) == subs.end()) subs.push_back(s);
    for (const auto& sub : subs) {
        SCOPED_TRACE(sub);
        const RunResult r = bn({sub, "--help"});
        EXPECT_EQ(r.exit_code, 0) << r.describe();
        EXPECT_NE(r.out.find("Examples"), std::string::npos) << r.describe();
        EXPECT_NE(r.out.find("binnacle " + sub), std::string::npos) << "examples should show the subcommand\n"
                                                                     << r.describe();
    }
}

/// Options whose description speaks of a file or directory without taking a path: each with the reason.
const std::vector<std::pair<std::string, std::string>> kNotPaths = {
    {"simulate --seed", "a number (the voyage file's \"seed\" is only its default)"},
    {"simulate --timestamps", "a time-stamp format for each line of the log written"},
};

TEST_F(Cli, EveryOptionThatTakesAPathSaysSoToTheOptionTable) {
    // The workbench refuses the options the table marks as naming a file (names_file), so a path option
    // without the mark would let a web request read or write a file. Every value option whose
    // description speaks of a file or directory must carry it, or be listed above with the reason.
    const RunResult r = bn({"options", "--json"});
    ASSERT_EQ(r.exit_code, 0) << r.describe();
    const nlohmann::json table = nlohmann::json::parse(r.out);
    const std::regex path_words(R"(\b(file|files|directory|folder|path)\b)", std::regex::icase);
    int marked = 0;
    for (const auto& c : table)
        for (const auto& o : c.at("options")) {
            if (o.at("flag").get<bool>() || o.at("positional").get<bool>()) continue;
            const std::string name = c.at("command").get<std::string>() + " " + o.at("name").get<std::string>();
            if (o.at("names_file").get<bool>()) {
                ++marked;
                continue;
            }
            if (!std::regex_search(o.at("description").get<std::string>(), path_words)) continue;
            const bool excused = std::any_of(kNotPaths.begin(), kNotPaths.end(), [&](const auto& e) { return e.first == name; });
            EXPECT_TRUE(excused) << name << " speaks of a file but is not marked ->check(names_file()): "
                                 << o.at("description").get<std::string>();
        }
    EXPECT_GE(marked, 40) << "the table should mark the many --output, --db, --data-dir, … options";
}

TEST_F(Cli, TopLevelHelpListsSubcommands) {
    const RunResult r = bn({"--help"});
    EXPECT_EQ(r.exit_code, 0) << r.describe();
    EXPECT_NE(r.out.find("Examples"), std::string::npos) << r.describe();
    const auto listed = listed_subcommands(r.out);
    for (const auto& sub : kSubcommands)
        EXPECT_NE(std::find(listed.begin(), listed.end(), sub), listed.end()) << sub << "\n" << r.describe();
}

TEST_F(Cli, Version) {
    const RunResult r = bn({"--version"});
    EXPECT_EQ(r.exit_code, 0) << r.describe();
    EXPECT_EQ(r.out.rfind("binnacle ", 0), 0u) << r.describe();
    EXPECT_EQ(count_lines(r.out), 1u) << r.describe();
    // The version of CMakeLists.txt's project(VERSION), and the commit it was built from.
    const std::regex form(R"(binnacle (\d+\.\d+\.\d+) \(commit ([0-9a-f]{12}(-dirty)?|unknown)\)\n)");
    std::smatch m;
    ASSERT_TRUE(std::regex_match(r.out, m, form)) << r.describe();
    EXPECT_EQ(m[1].str(), BINNACLE_PROJECT_VERSION) << r.describe();
    // The long form (through CLI11, with other arguments parsed) says the same.
    const RunResult full = bn({"--version", "--help"});
    EXPECT_EQ(full.out.find("binnacle " BINNACLE_PROJECT_VERSION " (commit "), 0u) << full.describe();
}

TEST_F(Cli, UnknownOptionIsExit2) {
    for (const std::vector<std::string>& args :
         std::vector<std::vector<std::string>>{{"--no-such-option"},
                                               {"simulate", "--coefficients", "0,1,2,0,0", "--bogus"},
                                               {"analyze", (examples_dir() / "swing.csv").string(), "--bogus"},
                                               {"table", "--coefficients", "0,1,2,0,0", "--bogus"},
                                               {"convert", "--coefficients", "0,1,2,0,0", "--compass", "10", "--bogus"}}) {
        const RunResult r = bn(args);
        EXPECT_EQ(r.exit_code, 2) << r.describe();
        EXPECT_EQ(r.out, "") << r.describe();
        EXPECT_NE(r.err, "") << r.describe();
    }
}

TEST_F(Cli, UnknownSubcommandAndNoSubcommandAreExit2) {
    for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{{"swing"}, {}}) {
        const RunResult r = bn(args);
        EXPECT_EQ(r.exit_code, 2) << r.describe();
        EXPECT_EQ(r.out, "") << r.describe();
    }
}

TEST_F(Cli, AnalyzeReadsStandardInput) {
    const std::string swing = slurp(examples_dir() / "swing.csv");
    write_file("swing.csv", swing);
    nlohmann::json from_file = bn_json({"analyze", "swing.csv", "--json"});
    nlohmann::json from_stdin = bn_json({"analyze", "-", "--json"}, swing);
    ASSERT_TRUE(from_file.is_object() && from_stdin.is_object());
    EXPECT_EQ(from_file["input"], "swing.csv");
    EXPECT_EQ(from_stdin["input"], "stdin");
    from_file.erase("input");
    from_stdin.erase("input");
    EXPECT_EQ(from_file, from_stdin);

    // The text report too.
    const RunResult text = bn({"analyze", "-"}, swing);
    EXPECT_EQ(text.exit_code, 0) << text.describe();
    EXPECT_NE(text.out.find("stdin"), std::string::npos) << text.describe();
}

TEST_F(Cli, TableReadsStandardInput) {
    const std::string swing = slurp(examples_dir() / "swing.csv");
    write_file("swing.csv", swing);
    const RunResult analysis = bn({"analyze", "swing.csv", "--json", "-o", "a.json"});
    ASSERT_EQ(analysis.exit_code, 0) << analysis.describe();
    const std::string a_json = read_file("a.json");

    const nlohmann::json by_file = bn_json({"table", "a.json", "--json"});
    const nlohmann::json by_stdin = bn_json({"table", "-", "--json"}, a_json);
    EXPECT_EQ(by_file, by_stdin);
    ASSERT_TRUE(by_file.is_array());
    EXPECT_EQ(by_file.size(), 24u);

    // A swing CSV on stdin is analysed on the spot: the same table.
    const nlohmann::json by_csv_stdin = bn_json({"table", "-", "--json"}, swing);
    ASSERT_TRUE(by_csv_stdin.is_array());
    ASSERT_EQ(by_csv_stdin.size(), by_file.size());
    for (std::size_t i = 0; i < by_file.size(); ++i)
        EXPECT_NEAR(field(by_csv_stdin[i], "deviation").get<double>(), field(by_file[i], "deviation").get<double>(), 1e-12) << i;
}

TEST_F(Cli, OutputFileInsteadOfStdout) {
    write_file("swing.csv", slurp(examples_dir() / "swing.csv"));
    write_file("out.json", "old contents\n");
    const RunResult r = bn({"analyze", "swing.csv", "--json", "-o", "out.json"});
    EXPECT_EQ(r.exit_code, 0) << r.describe();
    EXPECT_EQ(r.out, "") << r.describe();
    const nlohmann::json j = parse_json(read_file("out.json"), "out.json");
    EXPECT_TRUE(j.is_object() && j.contains("coefficients"));
    EXPECT_FALSE(contains_nan_or_inf(read_file("out.json")));
    // Atomic replacement leaves no temporary file behind.
    EXPECT_EQ(listing(), (std::vector<std::string>{"out.json", "swing.csv"}));

    for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
             {"simulate", "--coefficients", "0.5,6,-4,2,0.3", "-o", "sim.csv"},
             {"table", "--coefficients", "0.5,6,-4,2,0.3", "--json", "-o", "table.json"},
             {"convert", "--coefficients", "0.5,6,-4,2,0.3", "--compass", "045", "--json", "-o", "conv.json"}}) {
        const RunResult w = bn(args);
        EXPECT_EQ(w.exit_code, 0) << w.describe();
        EXPECT_EQ(w.out, "") << w.describe();
        const std::string written = read_file(args.back());
        EXPECT_NE(written, "") << args.back();
        EXPECT_FALSE(contains_nan_or_inf(written)) << written;
    }
}

TEST_F(Cli, TextReportsOfSuccessfulRunsHaveNoNanOrInf) {
    // bn() checks every successful stdout; these are the text (non-JSON) forms, including the
    // degenerate but valid cases: an exact 5-observation fit (no standard errors), a noise-free swing.
    write_file("swing.csv", slurp(examples_dir() / "swing.csv"));
    write_file("five.csv", "compass_course,deviation\n0,1\n72,2\n144,1\n216,3\n288,1.1\n");
    write_file("zero.csv", "compass_course,deviation\n0,0\n45,0\n90,0\n135,0\n180,0\n225,0\n270,0\n315,0\n");
    for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
             {"analyze", "swing.csv"},
             {"analyze", "five.csv"},
             {"analyze", "five.csv", "--json"},
             {"analyze", "zero.csv"},
             {"analyze", "zero.csv", "--json"},
             {"simulate", "--ship", (examples_dir() / "ship.json").string()},
             {"simulate", "--ship", (examples_dir() / "ship.json").string(), "--json", "--magnetic"},
             {"simulate", "--coefficients", "0.5,6,-4,2,0.3", "--noise-deviation", "0.3", "--noise-hk", "0.01"},
             {"table", "swing.csv"},
             {"table", "swing.csv", "--csv", "--by", "magnetic"},
             {"table", "--coefficients", "0,0,0,0,0", "--json"},
             {"convert", "--coefficients", "0.5,6,-4,2,0.3"},
             {"convert", "--coefficients", "0.5,6,-4,2,0.3", "--json"},
             {"convert", "--approximate", "0.5,6,-4,2,0.3", "--json"},
             {"convert", "swing.csv", "--true", "120", "--variation", "2.5E"}}) {
        const RunResult r = bn(args);
        EXPECT_EQ(r.exit_code, 0) << r.describe();
        EXPECT_NE(r.out, "") << r.describe();
    }
}

}  // namespace
}  // namespace binnacle::clitest
