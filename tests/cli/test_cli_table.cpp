// binnacle table and binnacle convert: the JSON contracts, refereed by binnacle simulate.
#include <cmath>
#include <string>
#include <vector>

#include "cli_harness.hpp"

namespace binnacle::clitest {
namespace {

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
        const double kk = field(row, "compass_course").get<double>();
        const double dev = field(row, "deviation").get<double>();
        const double mk = field(row, "magnetic_course").get<double>();
        const double entry = static_cast<double>(i) * 360.0 / static_cast<double>(n);
        EXPECT_NEAR(by_magnetic ? mk : kk, entry, 1e-9);
        EXPECT_GE(kk, 0.0);
        EXPECT_LT(kk, 360.0);
        EXPECT_GE(mk, 0.0);
        EXPECT_LT(mk, 360.0);
        EXPECT_NEAR(angle_diff(kk + dev, mk), 0.0, 1e-9) << "magnetic = compass + deviation";
    }
}

std::vector<double> column(const json& rows, const char* key) {
    std::vector<double> v;
    if (!rows.is_array()) return v;
    for (const auto& r : rows) v.push_back(field(r, key).is_number() ? field(r, key).get<double>() : 1e300);
    return v;
}

class Table : public CliTest {
protected:
    /// Deviations of the simulated swing (the Poisson ship, solved iteratively) on the given courses.
    std::vector<double> simulated_deviations(const std::vector<std::string>& courses) {
        std::vector<std::string> args = {"simulate", "--coefficients=" + kCoef, "--lambda", "0.92", "--json"};
        args.insert(args.end(), courses.begin(), courses.end());
        return column(field(bn_json(args), "observations"), "deviation");
    }
};
using Convert = Table;

TEST_F(Table, JsonArrayOfRows) {
    expect_table(bn_json({"table", "--coefficients", kCoef, "--step", "15", "--json"}), 24, false);
    expect_table(bn_json({"table", "--coefficients", kCoef, "--step", "10", "--json"}), 36, false);
    expect_table(bn_json({"table", "--coefficients", kCoef, "--json"}), 24, false);  // default step 15
}

TEST_F(Table, OtherStepsThatDivide360) {
    for (const auto& [step, n] : std::vector<std::pair<std::string, std::size_t>>{
             {"5", 72}, {"22.5", 16}, {"30", 12}, {"90", 4}, {"180", 2}}) {
        SCOPED_TRACE("step " + step);
        expect_table(bn_json({"table", "--coefficients", kCoef, "--step", step, "--json"}), n, false);
    }
}

TEST_F(Table, DeviationsMatchTheSimulator) {
    const json t = bn_json({"table", "--coefficients", kCoef, "--step", "15", "--json"});
    expect_table(t, 24, false);
    const auto table_dev = column(t, "deviation");
    const auto sim_dev = simulated_deviations({"--step", "15"});
    ASSERT_EQ(sim_dev.size(), table_dev.size());
    for (std::size_t i = 0; i < sim_dev.size(); ++i)
        EXPECT_NEAR(table_dev[i], sim_dev[i], 1e-9) << "compass course " << 15 * i;
}

TEST_F(Table, ByMagneticCourse) {
    const json t = bn_json({"table", "--coefficients", kCoef, "--step", "15", "--by", "magnetic", "--json"});
    expect_table(t, 24, true);
    const auto table_dev = column(t, "deviation");
    const auto sim_dev = simulated_deviations({"--step", "15", "--magnetic"});
    ASSERT_EQ(sim_dev.size(), table_dev.size());
    for (std::size_t i = 0; i < sim_dev.size(); ++i)
        EXPECT_NEAR(table_dev[i], sim_dev[i], 1e-9) << "magnetic course " << 15 * i;
    expect_table(bn_json({"table", "--coefficients", kCoef, "--step", "10", "--by", "magnetic", "--json"}), 36, true);
}

TEST_F(Table, NegativeCoefficientsWithEqualsSign) {
    const json eq = bn_json({"table", "--coefficients=-1,2,3,4,5", "--step", "15", "--json"});
    expect_table(eq, 24, false);
    const json ew = bn_json({"table", "--coefficients", "1W,2,3,4,5", "--step", "15", "--json"});
    EXPECT_EQ(eq, ew) << "-1 and 1W are the same coefficient";
    const json all_negative = bn_json({"table", "--coefficients=-1,-2,-3,-4,-5", "--json"});
    expect_table(all_negative, 24, false);
}

TEST_F(Table, NegativeCoefficientsAsSeparateArgument) {
    const json eq = bn_json({"table", "--coefficients=-1,2,3,4,5", "--step", "15", "--json"});
    const RunResult r = bn({"table", "--coefficients", "-1,2,3,4,5", "--step", "15", "--json"});
    ASSERT_EQ(r.exit_code, 0) << "`--coefficients -1,2,3,4,5` (a negative first value as its own argument): "
                              << r.describe();
    EXPECT_EQ(parse_json(r.out, r.describe()), eq);
    const RunResult all_negative = bn({"table", "--coefficients", "-1,-2,-3,-4,-5", "--json"});
    EXPECT_EQ(all_negative.exit_code, 0) << all_negative.describe();
}

TEST_F(Table, EastWestNotationInCoefficients) {
    const json plain = bn_json({"table", "--coefficients", kCoef, "--json"});
    for (const std::string& spelled : {std::string("0.5E,6,4W,2,0.3"), std::string("0.5e,6E,4 W,2E,0.3E"),
                                       std::string("0°30'E,6,4°W,2,0°18'E")}) {
        SCOPED_TRACE(spelled);
        const json t = bn_json({"table", "--coefficients", spelled, "--json"});
        ASSERT_TRUE(t.is_array() && t.size() == plain.size());
        const auto a = column(t, "deviation"), b = column(plain, "deviation");
        for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-12) << i;
    }
}

TEST_F(Table, FromAnalysisJsonEqualsFromCoefficients) {
    const RunResult sim = bn({"simulate", "--coefficients", "0.8,-3,2,1.2,-0.6", "--lambda", "0.95",
                              "--noise-deviation", "0.2", "--seed", "3", "--step", "15", "-o", "swing.csv"});
    ASSERT_EQ(sim.exit_code, 0) << sim.describe();
    const RunResult an = bn({"analyze", "swing.csv", "--json", "-o", "a.json"});
    ASSERT_EQ(an.exit_code, 0) << an.describe();
    const json a = parse_json(read_file("a.json"), "a.json");
    const auto c = abcde(field(a, "coefficients"), "a.json coefficients");
    const std::string list = fixed(c[0]) + "," + fixed(c[1]) + "," + fixed(c[2]) + "," + fixed(c[3]) + "," + fixed(c[4]);

    for (const std::vector<std::string>& extra : std::vector<std::vector<std::string>>{
             {}, {"--step", "10"}, {"--by", "magnetic"}}) {
        SCOPED_TRACE(extra.empty() ? std::string("default") : extra.back());
        std::vector<std::string> from_file = {"table", "a.json", "--json"}, from_list = {"table", "--coefficients=" + list, "--json"};
        from_file.insert(from_file.end(), extra.begin(), extra.end());
        from_list.insert(from_list.end(), extra.begin(), extra.end());
        const json t1 = bn_json(from_file), t2 = bn_json(from_list);
        ASSERT_TRUE(t1.is_array() && t2.is_array());
        ASSERT_EQ(t1.size(), t2.size());
        for (const char* k : {"compass_course", "deviation", "magnetic_course"}) {
            const auto x = column(t1, k), y = column(t2, k);
            for (std::size_t i = 0; i < x.size(); ++i) EXPECT_DOUBLE_EQ(x[i], y[i]) << k << " row " << i;
        }
    }
    // The table that analyze prints inside its JSON is the same table.
    const json t = bn_json({"table", "a.json", "--json"});
    EXPECT_EQ(column(field(a, "table"), "deviation"), column(t, "deviation"));
}

TEST_F(Table, CsvAndTextForms) {
    const RunResult csv = bn({"table", "--coefficients", kCoef, "--csv"});
    EXPECT_EQ(csv.exit_code, 0) << csv.describe();
    EXPECT_EQ(csv.out.rfind("compass_course,deviation,magnetic_course\n", 0), 0u) << csv.describe();
    EXPECT_EQ(count_lines(csv.out), 25u) << csv.describe();
    const RunResult text = bn({"table", "--coefficients", kCoef, "--step", "10"});
    EXPECT_EQ(text.exit_code, 0) << text.describe();
    EXPECT_GE(count_lines(text.out), 37u) << text.describe();
    const RunResult both = bn({"table", "--coefficients", kCoef, "--csv", "--json"});
    EXPECT_EQ(both.exit_code, 2) << "--csv and --json exclude each other\n" << both.describe();
}

// ---- convert ----------------------------------------------------------------------------------

TEST_F(Convert, CompassCourseContract) {
    const json j = bn_json({"convert", "--coefficients", kCoef, "--compass", "045", "--variation", "3W", "--json"});
    ASSERT_TRUE(j.is_object()) << j.dump();
    EXPECT_EQ(j.size(), 6u) << j.dump();
    for (const char* k : {"compass_course", "deviation", "magnetic_course", "variation", "true_course", "compass_error"})
        ASSERT_TRUE(field(j, k).is_number()) << k << " in " << j.dump();
    auto v = [&](const char* k) { return field(j, k).get<double>(); };
    EXPECT_DOUBLE_EQ(v("compass_course"), 45.0);
    EXPECT_DOUBLE_EQ(v("variation"), -3.0);
    EXPECT_NEAR(angle_diff(v("compass_course") + v("deviation"), v("magnetic_course")), 0, 1e-9);
    EXPECT_NEAR(angle_diff(v("magnetic_course") + v("variation"), v("true_course")), 0, 1e-9);
    EXPECT_NEAR(v("compass_error"), v("deviation") + v("variation"), 1e-9);
    EXPECT_NEAR(angle_diff(v("compass_course") + v("compass_error"), v("true_course")), 0, 1e-9);
    // The deviation on compass course 045 is the Poisson ship's.
    const auto sim = simulated_deviations({"--courses", "45"});
    ASSERT_EQ(sim.size(), 1u);
    EXPECT_NEAR(v("deviation"), sim[0], 1e-9);
}

TEST_F(Convert, VariationSpellings) {
    const json west = bn_json({"convert", "--coefficients", kCoef, "--compass", "045", "--variation", "3W", "--json"});
    for (const std::string& spelled : {std::string("-3"), std::string("3°W"), std::string("3 0 W"), std::string("3w")}) {
        SCOPED_TRACE(spelled);
        EXPECT_EQ(bn_json({"convert", "--coefficients", kCoef, "--compass", "045", "--variation", spelled, "--json"}), west);
    }
    const json none = bn_json({"convert", "--coefficients", kCoef, "--compass", "NE", "--json"});
    EXPECT_DOUBLE_EQ(field(none, "variation").get<double>(), 0.0);
    EXPECT_DOUBLE_EQ(field(none, "compass_course").get<double>(), 45.0);
    EXPECT_DOUBLE_EQ(field(none, "deviation").get<double>(), field(west, "deviation").get<double>());
}

TEST_F(Convert, MagneticCourseGivesTheCompassCourseToSteer) {
    for (const std::string& var : {std::string("3W"), std::string("2.5E"), std::string("0")}) {
        for (const double mk : {0.0, 45.0, 90.0, 137.25, 200.0, 300.5, 359.5}) {
            SCOPED_TRACE("magnetic " + fixed(mk) + " variation " + var);
            const json m = bn_json({"convert", "--coefficients", kCoef, "--magnetic", fixed(mk), "--variation", var,
                                    "--json"});
            ASSERT_TRUE(m.is_object()) << m.dump();
            EXPECT_NEAR(angle_diff(field(m, "magnetic_course").get<double>(), mk), 0, 1e-12);
            const double kk = field(m, "compass_course").get<double>();
            EXPECT_NEAR(angle_diff(kk + field(m, "deviation").get<double>(), mk), 0, 1e-9);
            // Steering that compass course shows this magnetic course.
            const json back = bn_json({"convert", "--coefficients", kCoef, "--compass", fixed(kk), "--variation", var,
                                       "--json"});
            EXPECT_NEAR(angle_diff(field(back, "magnetic_course").get<double>(), mk), 0, 1e-9) << back.dump();
            EXPECT_NEAR(field(back, "deviation").get<double>(), field(m, "deviation").get<double>(), 1e-9);
            EXPECT_NEAR(angle_diff(field(back, "true_course").get<double>(), field(m, "true_course").get<double>()), 0,
                        1e-9);
        }
    }
    // The Poisson ship on the same magnetic courses.
    const auto sim = simulated_deviations({"--courses", "0,137.25,300.5", "--magnetic"});
    ASSERT_EQ(sim.size(), 3u);
    const double mks[3] = {0.0, 137.25, 300.5};
    for (std::size_t i = 0; i < 3; ++i) {
        const json m = bn_json({"convert", "--coefficients", kCoef, "--magnetic", fixed(mks[i]), "--json"});
        EXPECT_NEAR(field(m, "deviation").get<double>(), sim[i], 1e-9) << "magnetic " << mks[i];
    }
}

TEST_F(Convert, TrueCourseGivesTheCompassCourseToSteer) {
    for (const std::string& var : {std::string("3W"), std::string("2.5E"), std::string("17.25W")}) {
        for (const double tc : {0.0, 1.0, 90.0, 181.5, 270.0, 358.0}) {
            SCOPED_TRACE("true " + fixed(tc) + " variation " + var);
            const json t = bn_json({"convert", "--coefficients", kCoef, "--true", fixed(tc), "--variation", var, "--json"});
            ASSERT_TRUE(t.is_object()) << t.dump();
            auto v = [&](const char* k) { return field(t, k).get<double>(); };
            EXPECT_NEAR(angle_diff(v("true_course"), tc), 0, 1e-12);
            EXPECT_NEAR(angle_diff(v("magnetic_course") + v("variation"), tc), 0, 1e-9);
            EXPECT_NEAR(angle_diff(v("compass_course") + v("compass_error"), tc), 0, 1e-9);
            const json back = bn_json({"convert", "--coefficients", kCoef, "--compass", fixed(v("compass_course")),
                                       "--variation", var, "--json"});
            EXPECT_NEAR(angle_diff(field(back, "true_course").get<double>(), tc), 0, 1e-9) << back.dump();
            EXPECT_NEAR(angle_diff(field(back, "magnetic_course").get<double>(), v("magnetic_course")), 0, 1e-9);
        }
    }
}

TEST_F(Convert, FromAnalysisJsonAndSwing) {
    write_file("swing.csv", slurp(examples_dir() / "swing.csv"));
    ASSERT_EQ(bn({"analyze", "swing.csv", "--json", "-o", "a.json"}).exit_code, 0);
    const json by_json = bn_json({"convert", "a.json", "--compass", "100", "--json"});
    const json by_csv = bn_json({"convert", "swing.csv", "--compass", "100", "--json"});
    ASSERT_TRUE(by_json.is_object() && by_csv.is_object());
    EXPECT_NEAR(field(by_json, "deviation").get<double>(), field(by_csv, "deviation").get<double>(), 1e-12);
}

}  // namespace
}  // namespace binnacle::clitest
