// The fuzz targets replayed without libFuzzer (docs/fuzzing.md): for each target of fuzz/targets.txt, every
// input of fuzz/regressions/<target>/ (the crashes the fuzzers found, and hostile inputs made by hand) and
// every seed the file lists, through the target's own function (fuzz/fuzz_<target>.cpp). A target lets an
// exception escape for a reader that throws anything but InputError, and InvariantBroken for an answer that
// breaks what the target checks: either fails the test, naming the input. The seeds include the real NMEA
// logs of tests/data/nmea-real/.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <gtest/gtest.h>

#include "fuzz_target.hpp"

namespace {

namespace fs = std::filesystem;
using binnacle::fuzz::InvariantBroken;

struct Target {
    const char* name;
    void (*run)(std::string_view);
};

// Every target of fuzz/targets.txt, by name.
const Target targets[] = {
    {"nmea", binnacle::fuzz::fuzz_nmea},
    {"timestamps", binnacle::fuzz::fuzz_timestamps},
    {"swing_csv", binnacle::fuzz::fuzz_swing_csv},
    {"ship_file", binnacle::fuzz::fuzz_ship_file},
    {"voyage_file", binnacle::fuzz::fuzz_voyage_file},
    {"corrector_file", binnacle::fuzz::fuzz_corrector_file},
    {"adjust_session", binnacle::fuzz::fuzz_adjust_session},
    {"observation_file", binnacle::fuzz::fuzz_observation_file},
    {"analysis_file", binnacle::fuzz::fuzz_analysis_file},
    {"record_import", binnacle::fuzz::fuzz_record_import},
    {"workbench", binnacle::fuzz::fuzz_workbench},
    {"gnss_legs", binnacle::fuzz::fuzz_gnss_legs},
    {"current_fit", binnacle::fuzz::fuzz_current_fit},
};

const fs::path source_dir = BINNACLE_SOURCE_DIR;

/// fuzz/targets.txt: NAME DICT SEED…, '#' comments.
std::map<std::string, std::vector<std::string>> seed_table() {
    std::ifstream in(source_dir / "fuzz" / "targets.txt");
    EXPECT_TRUE(in) << "cannot read fuzz/targets.txt";
    std::map<std::string, std::vector<std::string>> table;
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream words(line);
        std::string name, dict, seed;
        words >> name >> dict;
        std::vector<std::string>& seeds = table[name];
        while (words >> seed) seeds.push_back(seed);
    }
    return table;
}

/// The files of `p` (a file, or a directory's files, sorted, without README.md).
std::vector<fs::path> files_of(const fs::path& p) {
    std::vector<fs::path> out;
    if (fs::is_regular_file(p)) return {p};
    if (!fs::is_directory(p)) return out;
    for (const auto& e : fs::directory_iterator(p))
        if (e.is_regular_file() && e.path().filename() != "README.md") out.push_back(e.path());
    std::sort(out.begin(), out.end());
    return out;
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

/// Runs the target on every file; returns how many.
std::size_t replay(const Target& t, const std::vector<fs::path>& files) {
    for (const fs::path& f : files) {
        const std::string input = slurp(f);
        try {
            t.run(input);
        } catch (const InvariantBroken& e) {
            ADD_FAILURE() << t.name << " on " << f.string() << ": " << e.what();
        } catch (const std::exception& e) {
            ADD_FAILURE() << t.name << " on " << f.string()
                          << ": an exception that is not an InputError: " << e.what();
        }
    }
    return files.size();
}

class FuzzReplay : public ::testing::TestWithParam<Target> {};

TEST_P(FuzzReplay, RegressionsAndSeeds) {
    const Target& t = GetParam();
    const auto table = seed_table();
    const auto it = table.find(t.name);
    ASSERT_NE(it, table.end()) << "fuzz/targets.txt has no line for " << t.name;
    std::size_t n = replay(t, files_of(source_dir / "fuzz" / "regressions" / t.name));
    for (const std::string& seed : it->second) {
        const std::vector<fs::path> files = files_of(source_dir / seed);
        EXPECT_FALSE(files.empty()) << "fuzz/targets.txt: seed " << seed << " of " << t.name
                                    << " has no file";
        n += replay(t, files);
    }
    EXPECT_GT(n, 0u);
}

INSTANTIATE_TEST_SUITE_P(Targets, FuzzReplay, ::testing::ValuesIn(targets),
                         [](const ::testing::TestParamInfo<Target>& param) {
                             return std::string(param.param.name);
                         });

TEST(FuzzReplay, EveryTargetOfTheTableIsReplayed) {
    std::set<std::string> known;
    for (const Target& t : targets) known.insert(t.name);
    for (const auto& [name, seeds] : seed_table())
        EXPECT_TRUE(known.count(name)) << "fuzz/targets.txt names " << name;
    EXPECT_EQ(seed_table().size(), std::size(targets));
}

// The replay can fail: a target's InvariantBroken and a reader's stray exception are both reported.
TEST(FuzzReplay, ReportsABrokenInvariantAndAStrayException) {
    const Target broken{"broken", [](std::string_view) { BINNACLE_FUZZ_REQUIRE(1 + 1 == 3); }};
    EXPECT_THROW(broken.run(""), InvariantBroken);
    bool stray = false;
    try {
        (void)binnacle::fuzz::accepted([] { throw std::out_of_range("not an InputError"); });
    } catch (const std::out_of_range&) {
        stray = true;
    }
    EXPECT_TRUE(stray);
    EXPECT_FALSE(binnacle::fuzz::accepted([] { throw binnacle::InputError("refused", "x"); }));
}

}  // namespace
