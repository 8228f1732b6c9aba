// Help that agrees with the program (issue 15, point 9): every default an option's help text states
// ("default 15", "default: an ideal compass", "default $BINNACLE_DB, else …") is read from
// `binnacle options --json` (the very descriptions `--help` prints) and checked against what the program
// does: running a command without the option must give exactly what running it with the stated value
// gives. The record's default path is checked by where the record really lands. For the commands listed
// in kCovered, every option whose help states a default must have a check here, so a new stated default
// cannot go unchecked.
#include <algorithm>
#include <cstdlib>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "binnacle/system/process.hpp"
#include "cli_harness.hpp"

namespace binnacle::clitest {
namespace {

using nlohmann::json;

/// One stated default to check: `command` (its words) run with `base`, then with `option VALUE` added,
/// must print the same and exit 0 both times. VALUE empty: the number after "default" in the help text.
/// `other`, when given, must change the output (so that the base really exercises the option).
struct DefaultCheck {
    std::string command, option;
    std::vector<std::string> base;
    std::string value;
    std::string other;
    std::string stated;  ///< the words of the help that state it, when not VALUE itself
};

/// Stated defaults that are checked another way, or are not a value one can pass; each with the reason.
struct Exempt {
    std::string command, option, reason;
};

const char* const kCurve = "0.3,1.0,-1.1,1.3,0.4";

DefaultCheck chk(std::string command, std::string option, std::vector<std::string> base, std::string value,
                 std::string other, std::string stated = "") {
    DefaultCheck c;
    c.command = std::move(command), c.option = std::move(option), c.base = std::move(base);
    c.value = std::move(value), c.other = std::move(other), c.stated = std::move(stated);
    return c;
}

std::vector<DefaultCheck> checks() {
    const std::vector<std::string> table{"table", "--coefficients", kCurve};
    const std::vector<std::string> analyze{"analyze", "swing.csv"};
    const std::vector<std::string> sim_ship{"simulate", "--ship", "ship.json", "--noise-deviation", "0.5", "--noise-hk", "0.01"};
    const std::vector<std::string> sim_coef{"simulate", "--coefficients", kCurve, "--noise-deviation", "0.5"};
    const std::vector<std::string> accuracy{"accuracy"};
    const std::vector<std::string> nmea{"nmea", "feed.nmea", "--coefficients", kCurve, "--lambda", "0.92", "--json",
                                        "--output", "-", "--min-speed", "0"};
    return {
        chk("table", "--step", table, "", "10"),
        chk("table", "--by", table, "compass", "magnetic"),
        chk("table", "--limit", table, "", "1"),
        chk("table", "--decimals", table, "", "3"),
        chk("analyze", "--step", analyze, "", "10"),
        chk("analyze", "--limit", analyze, "", "0.2"),
        chk("analyze", "--flag-sigma", analyze, "", "0.5"),
        chk("simulate", "--lambda", sim_coef, "", "0.8"),
        chk("simulate", "--H", std::vector<std::string>{"simulate", "--ship", "poisson.json"}, "", "10000"),
        chk("simulate", "--Z", std::vector<std::string>{"simulate", "--ship", "poisson.json"}, "", "10000"),
        chk("simulate", "--step", sim_ship, "", "90"),
        chk("simulate", "--seed", sim_ship, "", "2"),
        chk("accuracy", "--m-delta", accuracy, "", "1"),
        chk("accuracy", "--m-hk", accuracy, "", "0.05"),
        chk("accuracy", "--m-h", accuracy, "", "0.05"),
        chk("accuracy", "--m-lambda", accuracy, "", "0.05"),
        chk("accuracy", "--coefficients", accuracy, "0,0,0,0,0", kCurve, "default: an ideal compass, all 0"),
        chk("accuracy", "--step", accuracy, "", "10"),
        chk("accuracy", "--seed", std::vector<std::string>{"accuracy", "--course", "045", "--monte-carlo", "2000", "--threads", "1"}, "", "2"),
        chk("convert", "--variation", std::vector<std::string>{"convert", "--coefficients", kCurve, "--compass", "090"}, "", "5E"),
        chk("nmea", "--variation", nmea, "WMM", "6.9E"),
    };
}

std::vector<Exempt> exempt() {
    return {
        {"simulate", "--magnetic", "a flag: its absence is the stated default"},
        {"simulate", "--timestamps", "the voyage file's own value first: tests/simulation check both forms"},
        {"simulate", "--data-dir", "the shipped data: no path to pass that is the same on every install"},
        {"accuracy", "--threads", "all cores: the results do not depend on it (tests/single_course check this)"},
        {"nmea", "source", "UDP port 10110 by default: NmeaSourceSpec.ParsesWhatUsersWrite"},
        {"nmea", "--compass", "the standard compass of the vessel: the record tests (find_compass)"},
        {"nmea", "--db", "checked below with every --db (TheRecordsDefaultPathIsTheOneEveryHelpNames)"},
    };
}

/// The commands whose every stated default must be checked or exempted here.
const std::set<std::string> kCovered{"table", "analyze", "simulate", "accuracy", "convert", "nmea"};

/// The options of every command, from `binnacle options --json`: command → option name → description.
std::map<std::string, std::map<std::string, std::string>> described(const json& all) {
    std::map<std::string, std::map<std::string, std::string>> out;
    for (const auto& c : all)
        for (const auto& o : c.at("options")) {
            std::string name = o.at("name").get<std::string>();
            if (const auto comma = name.find(','); comma != std::string::npos) name = name.substr(comma + 1);  // -o,--output
            out[c.at("command").get<std::string>()][name] = o.at("description").get<std::string>();
        }
    return out;
}

class HelpDefaults : public CliTest {
protected:
    void SetUp() override {
        CliTest::SetUp();
        write_file("swing.csv", slurp(examples_dir() / "swing.csv"));
        write_file("ship.json", slurp(examples_dir() / "ship.json"));
        // A Poisson ship without H and Z of its own, so that --H and --Z take their defaults.
        json ship = parse_json(slurp(examples_dir() / "ship.json"), "ship.json");
        ship.erase("H");
        ship.erase("Z");
        write_file("poisson.json", ship.dump());
        write_file("feed.nmea",
                   "$GPRMC,120000.00,A,5430.000,N,01840.000,E,12.0,45.0,010626,,,A*53\r\n"
                   "$HCHDG,98.3,,,12.6,W*3C\r\n"
                   "$GPRMC,120001.00,A,5430.003,N,01840.005,E,12.0,45.0,010626,,,A*51\r\n"
                   "$HCHDG,98.4,,,12.6,W*3B\r\n");
        all_ = bn_json({"options", "--json"});
    }
    json all_;
};

TEST_F(HelpDefaults, EveryStatedDefaultIsWhatTheProgramDoes) {
    const auto desc = described(all_);
    const std::regex number(R"(default:? (-?[0-9]+(\.[0-9]+)?)\b)");
    std::set<std::pair<std::string, std::string>> handled;
    auto check = [&](const DefaultCheck& c) {
        SCOPED_TRACE(c.command + " " + c.option);
        ASSERT_TRUE(desc.count(c.command) && desc.at(c.command).count(c.option)) << "no such option";
        const std::string& text = desc.at(c.command).at(c.option);
        ASSERT_NE(text.find("default"), std::string::npos) << "the help states no default: " << text;
        std::string value = c.value;
        if (value.empty()) {
            std::smatch m;
            ASSERT_TRUE(std::regex_search(text, m, number)) << "no number after \"default\": " << text;
            value = m[1].str();
        } else {
            const std::string named = c.stated.empty() ? value : c.stated;
            EXPECT_NE(text.find(named), std::string::npos) << "the help does not say " << named << ": " << text;
        }
        const RunResult without = bn(c.base);
        std::vector<std::string> with = c.base;
        with.insert(with.end(), {c.option, value});
        const RunResult stated = bn(with);
        ASSERT_EQ(without.exit_code, 0) << without.describe();
        ASSERT_EQ(stated.exit_code, 0) << stated.describe();
        EXPECT_EQ(without.out, stated.out) << "the help says \"" << text << "\", but " << c.option << " " << value
                                           << " is not what the program does without it";
        if (!c.other.empty()) {
            std::vector<std::string> changed = c.base;
            changed.insert(changed.end(), {c.option, c.other});
            const RunResult o = bn(changed);
            EXPECT_NE(o.out, without.out) << c.option << " " << c.other << " should change this command's output";
        }
    };
    for (const DefaultCheck& c : checks()) {
        handled.insert({c.command, c.option});
        check(c);
    }
    for (const Exempt& e : exempt()) handled.insert({e.command, e.option});
    // Every stated default of the covered commands is checked (or exempted with its reason) above.
    for (const auto& [command, options] : desc) {
        if (!kCovered.count(command)) continue;
        for (const auto& [option, text] : options) {
            if (text.find("default") == std::string::npos) continue;
            EXPECT_TRUE(handled.count({command, option}))
                << command << " " << option << " states a default no test checks: \"" << text << "\"";
        }
    }
}

TEST_F(HelpDefaults, AHelpThatPromisesAnIdealCompassRunsWithout) {
    // `binnacle nmea LOG` without a table fails ("no table"): its help must not promise an ideal compass.
    const auto desc = described(all_);
    const RunResult no_table = bn({"nmea", "feed.nmea"});
    EXPECT_EQ(no_table.exit_code, 2) << no_table.describe();
    EXPECT_NE(no_table.err.find("no table"), std::string::npos) << no_table.err;
    for (const auto& [command, options] : desc) {
        const auto it = options.find("--coefficients");
        if (it == options.end() || it->second.find("default: an ideal compass") == std::string::npos) continue;
        SCOPED_TRACE(command);
        EXPECT_NE(command, "nmea") << "nmea needs a table";
    }
}

TEST_F(HelpDefaults, TheRecordsDefaultPathIsTheOneEveryHelpNames) {
    // Where `vessel add` really puts the record: $BINNACLE_DB, else $XDG_DATA_HOME/binnacle/binnacle.db,
    // else ~/.local/share/binnacle/binnacle.db, each tried in a clean environment.
    const fs::path home = dir() / "home";
    fs::create_directories(home);
    auto add_vessel = [&](std::vector<std::string> env) {
        env.push_back("PATH=/usr/bin:/bin");
        system::ProcessOptions o;
        o.environment = env;
        o.cwd = dir().string();
        return system::run_process({exe_path(), "vessel", "add", "--name", "Test"}, o);
    };
    EXPECT_EQ(add_vessel({"HOME=" + home.string()}).exit_code, 0);
    EXPECT_TRUE(fs::exists(home / ".local/share/binnacle/binnacle.db"));
    EXPECT_EQ(add_vessel({"HOME=" + home.string(), "XDG_DATA_HOME=" + (dir() / "xdg").string()}).exit_code, 0);
    EXPECT_TRUE(fs::exists(dir() / "xdg/binnacle/binnacle.db"));
    EXPECT_EQ(add_vessel({"HOME=" + home.string(), "XDG_DATA_HOME=" + (dir() / "xdg2").string(),
                          "BINNACLE_DB=" + (dir() / "given.db").string()})
                  .exit_code,
              0);
    EXPECT_TRUE(fs::exists(dir() / "given.db"));
    EXPECT_FALSE(fs::exists(dir() / "xdg2"));
    // Every --db help names that order and those paths.
    int seen = 0;
    for (const auto& [command, options] : described(all_)) {
        const auto it = options.find("--db");
        if (it == options.end()) continue;
        ++seen;
        for (const char* part : {"$BINNACLE_DB", "$XDG_DATA_HOME/binnacle/binnacle.db", "~/.local/share/binnacle/binnacle.db"})
            EXPECT_NE(it->second.find(part), std::string::npos) << command << " --db: \"" << it->second << "\" lacks " << part;
    }
    EXPECT_GE(seen, 15) << "the record commands, nmea among them";
}

}  // namespace
}  // namespace binnacle::clitest
