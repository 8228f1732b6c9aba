// binnacle table and binnacle convert: the JSON contracts, refereed by binnacle simulate.
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "cli_harness.hpp"

namespace binnacle::clitest {
namespace {

using Table = CliTest;
using Convert = CliTest;
using nlohmann::json;

const std::string kCoef = "0.5,6,-4,2,0.3";

/// Checks the shape of `binnacle table --json`: `n` objects with exactly the three keys, entered with
/// the compass (or magnetic) course on every 360/n degrees, and magnetic = compass + deviation (mod 360).
void expect_table(const json& t, std::size_t n, bool by_magnetic) {
    ASSERT_TRUE(t.is_array()) << t.dump();
    ASSERT_EQ(t.size(), n);
    for (std::size_t i = 0; i < n; ++i) {
        SCOPED_TRACE("row " + std::to_string(i));
        const json& row = t[i];
        ASSERT_TRUE(row.is_object());
        EXPECT_EQ(row.size(), 3u) << row.dump();
        for (const char* k : {"compass_course", "deviation", "magnetic_course"})
            ASSERT_TRUE(field(row, k).is_number()) << k << " in " << row.dump();
        const double kk = row["compass_course"].get<double>();
        const double dev = row["deviation"].get<double>();
        const double mk = row["magnetic_course"].get<double>();
        const double entry = static_cast<double>(i) * 360.0 / static_cast<double>(n);
        EXPECT_NEAR(by_magnetic ? mk : kk, entry, 1e-9);
        EXPECT_GE(kk, 0.0);
        EXPECT_LT(kk, 360.0);
        EXPECT_GE(mk, 0.0);
        EXPECT_LT(mk, 360.0);
        EXPECT_NEAR(angle_diff(kk + dev, mk), 0.0, 1e-9) << "magnetic = compass + deviation";
    }
}

/// Deviations of the simulated swing (the Poisson ship, iterative) on the given courses.
std::vector<double> simulated_deviations(const CliTest& t, const std::vector<std::string>& extra) {
    std::vector<std::string> args = {"simulate", "--coefficients=" + kCoef, "--lambda", "0.92", "--json"};
    args.insert(args.end(), extra.begin(), extra.end());
    std::vector<double> out;
    for (const auto& o : field(t_json_helper(t, args), "observations")) out.push_back(field(o, "deviation").get<double>());
    return out;
}

}  // namespace
}  // namespace binnacle::clitest
