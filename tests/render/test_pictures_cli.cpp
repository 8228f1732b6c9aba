// `binnacle plot` end to end: the four pictures from files, standard input and the compass record built
// with the CLI, and hostile input (exit 2, one line on stderr, nothing on stdout, no file written).
#include <cmath>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cli_harness.hpp"
#include "svg_test_util.hpp"

namespace binnacle::pictest {
namespace {

using clitest::CliTest;
using clitest::RunResult;

/// examples/swing.csv, as written there (compass course, deviation east +).
const std::vector<std::pair<double, double>> example_swing{{0, -0.4}, {45, 1.5},  {90, 0.8},   {135, 0.7},
                                                           {180, 1.7}, {225, 1.6}, {270, -0.9}, {315, -2.7}};

class PlotCli : public CliTest {
protected:
    std::string swing() const { return (clitest::examples_dir() / "swing.csv").string(); }
    std::string db() const { return (dir() / "record.db").string(); }

    std::string ok(const std::vector<std::string>& args, const std::optional<std::string>& input = std::nullopt) const {
        const RunResult r = bn(args, input);
        EXPECT_EQ(r.exit_code, 0) << r.describe();
        EXPECT_EQ(r.err, "") << r.describe();
        return r.out;
    }
    /// dir()'s entries but SQLite's -wal and -shm companions (a read-only open of a WAL record makes them).
    std::vector<std::string> files() const {
        std::vector<std::string> out;
        for (const auto& n : listing()) {
            const bool companion = n.size() > 4 && (n.ends_with("-wal") || n.ends_with("-shm"));
            if (!companion) out.push_back(n);
        }
        return out;
    }
    /// Refused as bad input: exit 2, one line on stderr, nothing on stdout, no file left in dir().
    void refused(const std::vector<std::string>& args, const std::optional<std::string>& input = std::nullopt,
                 const std::string& mention = {}) const {
        const auto before = files();
        const RunResult r = bn(args, input);
        EXPECT_EQ(r.exit_code, 2) << r.describe();
        EXPECT_EQ(r.out, "") << r.describe();
        EXPECT_EQ(clitest::count_lines(r.err), 1u) << r.describe();
        EXPECT_EQ(r.err.rfind("binnacle: ", 0), 0u) << r.describe();
        if (!mention.empty()) {
            EXPECT_NE(r.err.find(mention), std::string::npos) << r.describe();
        }
        EXPECT_EQ(files(), before) << r.describe();
    }
};

TEST_F(PlotCli, CurveFromASwingFileAndFromStandardInput) {
    const std::string svg = ok({"plot", "curve", "--swing", swing()});
    expect_well_formed_svg(svg, "plot curve --swing file");
    EXPECT_TRUE(has_text_containing(svg, "Deviation curve: table fitted to "));
    const auto obs = with_class(elements(svg, "circle"), "observation");
    ASSERT_EQ(obs.size(), example_swing.size());
    for (std::size_t i = 0; i < obs.size(); ++i) {
        EXPECT_DOUBLE_EQ(obs[i].num("data-compass-course"), example_swing[i].first);
        EXPECT_NEAR(obs[i].num("data-deviation"), example_swing[i].second, 1e-12);
        // A five-coefficient fit of eight headings: residuals of a few tenths at most.
        EXPECT_LT(std::fabs(obs[i].num("data-residual")), 0.3);
    }
    EXPECT_TRUE(has_text_containing(svg, "\u03bb 0.92"));  // λ of the fit (0.922) in the note

    const std::string text = clitest::slurp(swing());
    const std::string from_stdin = ok({"plot", "curve", "--swing", "-"}, text);
    expect_well_formed_svg(from_stdin, "plot curve --swing -");
    EXPECT_EQ(with_class(elements(from_stdin, "circle"), "observation").size(), example_swing.size());
    EXPECT_TRUE(has_text_containing(from_stdin, "table fitted to the swing"));
    // The same picture but for the name of the input.
    EXPECT_EQ(with_class(elements(from_stdin, "circle"), "curve-sample").size(),
              with_class(elements(svg, "circle"), "curve-sample").size());

    // -o: nothing on stdout, the file complete.
    EXPECT_EQ(ok({"plot", "curve", "--swing", swing(), "--limit", "2", "--title", "Curve & co", "-o", "c.svg"}), "");
    const std::string file = read_file("c.svg");
    expect_well_formed_svg(file, "plot curve -o");
    EXPECT_TRUE(has_text(file, "Curve & co"));
    EXPECT_TRUE(has_text_containing(file, "limit \u00b12\u00b0"));
}

TEST_F(PlotCli, CurveAndNapierOfCoefficientsWithEastAndWest) {
    const std::string svg = ok({"plot", "curve", "--coefficients", "0.29,1.02,1.13W,1.28,0.35E", "--lambda", "0.922",
                                "--limit", "0"});
    expect_well_formed_svg(svg, "plot curve --coefficients");
    EXPECT_TRUE(has_text_containing(svg, "A +0.29\u00b0  B +1.02\u00b0  C -1.13\u00b0  D +1.28\u00b0  E +0.35\u00b0  \u03bb 0.922"));
    EXPECT_TRUE(with_class(elements(svg, "rect"), "limit-band").empty());
    EXPECT_TRUE(with_class(elements(svg, "circle"), "observation").empty());

    const std::string nap = ok({"plot", "napier", "--coefficients", "0.29,1.02,-1.13,1.28,0.35", "--swing", "-"},
                               clitest::slurp(swing()));
    expect_well_formed_svg(nap, "plot napier");
    EXPECT_TRUE(has_text_containing(nap, "Napier diagram: table of --coefficients, observations of stdin"));
    // Easterly observations right of their column's centre line, westerly left.
    const auto cols = with_class(elements(nap, "g"), "napier-column");
    ASSERT_EQ(cols.size(), 4u);
    const auto obs = with_class(elements(nap, "circle"), "observation");
    ASSERT_GE(obs.size(), example_swing.size());
    for (const auto& o : obs) {
        double xc = std::nan("");
        for (const auto& c : cols)
            if (c.pos < o.pos) xc = c.num("data-centre-x");
        if (o.num("data-deviation") > 0) {
            EXPECT_GT(o.num("cx"), xc);
        } else {
            EXPECT_LT(o.num("cx"), xc);
        }
    }
}

TEST_F(PlotCli, AccuracyDefaultsAreTheSeedsFigure1) {
    const std::string svg = ok({"plot", "accuracy", "--course", "045"});
    expect_well_formed_svg(svg, "plot accuracy");
    const double bracket = std::sqrt(3.0) * 0.01 * 180.0 / 3.14159265358979323846;  // eq. (17): 1 % each
    int checked = 0;
    for (const auto& s : with_class(elements(svg, "circle"), "accuracy-sample")) {
        const double kk = s.num("data-compass-course");
        const std::string series = s.at("data-series");
        double want = std::nan("");
        if (series == "m_dB" || series == "m_dB_eq16") want = kk == 0 ? bracket : kk == 90 ? 0.5 : want;
        if (series == "m_dC") want = kk == 0 ? 0.5 : kk == 90 ? bracket : want;
        if (std::isfinite(want)) {
            EXPECT_NEAR(s.num("data-value"), want, 1e-9) << series << " " << kk;
            ++checked;
        }
    }
    EXPECT_EQ(checked, 6);
    EXPECT_EQ(with_class(elements(svg, "g"), "observed-course").size(), 1u);
    EXPECT_TRUE(has_text_containing(svg, "m\u03b4 0.5\u00b0, mHk 1 %, mH 1 %, m\u03bb 1 %"));

    const std::string other = ok({"plot", "accuracy", "--m-delta", "0.2", "--m-hk", "0.005", "--m-h", "0.005",
                                  "--m-lambda", "0.002", "--coefficients", "0.29,1.02,-1.13,1.28,0.35", "--lambda", "0.922"});
    expect_well_formed_svg(other, "plot accuracy errors");
    EXPECT_TRUE(has_text_containing(other, "m\u03b4 0.2\u00b0, mHk 0.5 %, mH 0.5 %, m\u03bb 0.2 %"));
    for (const auto& s : with_class(elements(other, "circle"), "accuracy-sample"))
        if (s.num("data-compass-course") == 90 && s.at("data-series") == "m_dB_eq16") {
            EXPECT_NEAR(s.num("data-value"), 0.2, 1e-9);
        }
}

TEST_F(PlotCli, RecordTablesAndHistory) {
    ok({"vessel", "add", "--name", "Example", "--imo", "9074729", "--db", db()});
    ok({"compass", "add", "--vessel", "9074729", "--role", "standard", "--db", db()});
    ok({"vessel", "add", "--name", "Tug", "--db", db()});
    ok({"compass", "add", "--vessel", "Tug", "--db", db()});
    // The tug's compass was never swung: no table, an empty history picture.
    refused({"plot", "curve", "--vessel", "Tug", "--db", db()}, std::nullopt, "no full adjustment");
    const std::string empty = ok({"plot", "history", "--vessel", "Tug", "--db", db()});
    expect_well_formed_svg(empty, "empty history");
    EXPECT_TRUE(has_text_containing(empty, "No full adjustment or actualization"));

    ok({"swing", "record", swing(), "--vessel", "9074729", "--date", "2026-11-28", "--db", db()});
    ok({"actualize", "--vessel", "9074729", "--course", "045", "--deviation", "2.9E", "--hk-ratio", "0.951",
        "--m-delta", "0.5", "--date", "2027-05-01", "--db", db()});
    ok({"actualize", "--vessel", "9074729", "--course", "135", "--deviation", "1.5E", "--hk-ratio", "0.94",
        "--m-delta", "0.3", "--date", "2027-03-10", "--db", db()});  // entered late: before the one of 2027-05-01
    ok({"swing", "record", swing(), "--vessel", "9074729", "--date", "2027-06-01", "--db", db()});
    ok({"actualize", "--vessel", "9074729", "--course", "090", "--deviation", "0.5E", "--hk-ratio", "0.93",
        "--date", "2027-06-01", "--db", db()});

    // The table of the latest full adjustment (2027-06-01), against the swing from standard input.
    const std::string curve = ok({"plot", "curve", "--vessel", "Example", "--db", db(), "--swing", "-"},
                                 clitest::slurp(swing()));
    expect_well_formed_svg(curve, "record curve");
    EXPECT_TRUE(has_text_containing(curve, "Example, standard compass, table of 2027-06-01"));
    const std::string acc = ok({"plot", "accuracy", "--vessel", "9074729", "--db", db(), "--course", "045"});
    expect_well_formed_svg(acc, "record accuracy");

    // The history against the record's own export (another reader of the same file).
    nlohmann::json ex = bn_json({"export", "--db", db()});
    nlohmann::json compass = ex["vessels"][0]["compasses"][0];  // non-const: a missing key reads as null
    ASSERT_TRUE(compass.is_object()) << ex.dump().substr(0, 400);
    const std::string svg = ok({"plot", "history", "--vessel", "9074729", "--db", db(), "-o", "h.svg"});
    EXPECT_EQ(svg, "");
    const std::string h = read_file("h.svg");
    expect_well_formed_svg(h, "history");
    EXPECT_TRUE(has_text_containing(h, "History of B and C: Example, standard compass"));
    std::vector<Element> b;
    for (const auto& g : with_class(elements(h, "g"), "history-point"))
        if (g.at("data-coefficient") == "B") b.push_back(g);
    const std::vector<std::pair<std::string, std::string>> want{{"2026-11-28", "adjustment"},
                                                                {"2027-03-10", "actualization"},
                                                                {"2027-05-01", "actualization"},
                                                                {"2027-06-01", "adjustment"},
                                                                {"2027-06-01", "actualization"}};
    ASSERT_EQ(b.size(), want.size());
    for (std::size_t i = 0; i < want.size(); ++i) {
        EXPECT_EQ(b[i].at("data-date"), want[i].first) << i;
        EXPECT_EQ(b[i].at("data-kind"), want[i].second) << i;
    }
    // Values and standard errors as the export has them.
    for (auto& a : compass["adjustments"]) {
        bool found = false;
        for (const auto& g : b)
            if (g.at("data-kind") == "adjustment" && g.at("data-date") == a["date"].get<std::string>()) {
                found = true;
                EXPECT_DOUBLE_EQ(g.num("data-value"), a["coefficients"]["B"].get<double>());
                ASSERT_TRUE(a["std_errors"]["B"].is_number()) << a.dump().substr(0, 300);
                EXPECT_DOUBLE_EQ(g.num("data-se"), a["std_errors"]["B"].get<double>());
            }
        EXPECT_TRUE(found) << a.dump().substr(0, 200);
    }
    int with_se = 0;
    for (auto& a : compass["actualizations"])
        for (const auto& g : b)
            if (g.at("data-kind") == "actualization" && g.at("data-date") == a["date"].get<std::string>()) {
                EXPECT_DOUBLE_EQ(g.num("data-value"), a["B"].get<double>());
                EXPECT_EQ(g.has("data-se"), a["m_dB"].is_number());
                if (g.has("data-se")) {
                    EXPECT_DOUBLE_EQ(g.num("data-se"), a["m_dB"].get<double>());
                    ++with_se;
                }
            }
    EXPECT_GE(with_se, 2);  // at least the two with --m-delta
    // Error bars: the two adjustments with standard errors and the actualizations with m_dB, in each panel.
    EXPECT_EQ(with_class(elements(h, "line"), "error-bar").size(), 2u * static_cast<std::size_t>(2 + with_se));

    refused({"plot", "history", "--vessel", "Nobody", "--db", db()});
    refused({"plot", "history", "--vessel", "9074729", "--compass", "steering", "--db", db()});
    refused({"plot", "napier", "--vessel", "Nobody", "--db", db(), "-o", "n.svg"});
}

TEST_F(PlotCli, HostileInput) {
    write_file("bad.csv", "compass_course,deviation\n000,0.4W\n045,abc\n");
    write_file("nan.csv", "compass_course,deviation\n000,nan\n");
    write_file("few.csv", "compass_course,deviation\n000,1\n090,2\n");
    refused({"plot", "curve", "--swing", "bad.csv"}, std::nullopt, "bad.csv");
    refused({"plot", "curve", "--swing", "bad.csv", "-o", "out.svg"});
    refused({"plot", "curve", "--swing", "nan.csv"});
    refused({"plot", "curve", "--swing", "few.csv"});  // five coefficients need five headings
    refused({"plot", "curve", "--swing", "-"}, std::string("garbage\n\x01\x02\n"));
    refused({"plot", "curve", "--swing", "-"}, std::string());
    refused({"plot", "curve", "--swing", "missing.csv"}, std::nullopt, "missing.csv");
    refused({"plot", "napier", "--swing", "missing.csv", "-o", "out.svg"});
    refused({"plot", "curve"}, std::nullopt, "no table");
    refused({"plot", "napier"});
    refused({"plot", "curve", "--coefficients", "1,2,x,4,5"});
    refused({"plot", "curve", "--coefficients", "1,2,3,4"});
    refused({"plot", "curve", "--coefficients", "0,80,0,0,0"});           // unphysical: the ship overpowers the Earth
    refused({"plot", "napier", "--coefficients", "0,80,0,0,0", "-o", "out.svg"});
    refused({"plot", "curve", "--swing", swing(), "--limit", "nan"});
    refused({"plot", "curve", "--swing", swing(), "--limit", "-1"});
    refused({"plot", "curve", "--coefficients", "0,1,1,0,0", "--lambda", "nan"});
    refused({"plot", "curve", "--coefficients", "0,1,1,0,0", "--vessel", "x"});  // two tables
    refused({"plot", "accuracy", "--m-delta", "nan"});
    refused({"plot", "accuracy", "--m-hk", "inf", "-o", "out.svg"});
    refused({"plot", "accuracy", "--m-lambda", "-0.1"});
    refused({"plot", "accuracy", "--course", "400"});
    refused({"plot", "accuracy", "--course", "NNNE"});
    refused({"plot", "accuracy", "--coefficients", "0,80,0,0,0", "--lambda", "0.9"});
    refused({"plot", "history"});  // --vessel is required
    refused({"plot", "history", "--vessel", "Nobody", "--db", (dir() / "none.db").string()});
    refused({"plot"});
    refused({"plot", "pie"});
    EXPECT_FALSE(std::filesystem::exists(dir() / "none.db"));  // read-only: nothing created
}

TEST_F(PlotCli, GnssVelocityCircleFromTheLegsFileAndStandardInput) {
    const std::string legs = (clitest::examples_dir() / "gnss_legs.csv").string();
    const std::string svg = ok({"plot", "gnss", legs, "--variation", "4.5E"});
    expect_well_formed_svg(svg, "plot gnss");
    // examples/gnss_legs.csv (binnacle simulate gnss): 6 kn through the water, a current of 0.8 kn setting
    // 070° (east 0.752, north 0.274 kn), 0.08 kn of noise in each 1-s sample, 120 a leg.
    const auto c = with_class(elements(svg, "circle"), "velocity-circle");
    ASSERT_EQ(c.size(), 1u);
    EXPECT_NEAR(c[0].num("data-east-kn"), 0.752, 0.05);
    EXPECT_NEAR(c[0].num("data-north-kn"), 0.274, 0.05);
    EXPECT_NEAR(c[0].num("data-radius-kn"), 6.0, 0.05);
    EXPECT_EQ(with_class(elements(svg, "circle"), "leg-velocity").size(), 8u);
    EXPECT_TRUE(has_text_containing(svg, "variation 4.5°E"));
    EXPECT_TRUE(has_text(svg, "GNSS swing: the velocity circle of " + legs));
    // The same from standard input, a stated exaggeration and a reference, into a file.
    std::ifstream in(legs, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_FALSE(text.empty());
    const RunResult r = bn({"plot", "gnss", "-", "--variation", "4.5E", "--exaggeration", "20", "--reference",
                            "090,3.6E,0.3", "-o", "circle.svg"},
                           text);
    ASSERT_EQ(r.exit_code, 0) << r.describe();
    EXPECT_EQ(r.out, "");
    const std::string file = read_file("circle.svg");
    expect_well_formed_svg(file, "plot gnss -o");
    EXPECT_TRUE(has_text(file, "residual from the fitted point, \u00d720"));
    EXPECT_TRUE(has_text_containing(file, "reference 3.6\u00b0E on 090\u00b0"));
}

TEST_F(PlotCli, GnssHostileInput) {
    const std::string legs = (clitest::examples_dir() / "gnss_legs.csv").string();
    write_file("few.csv", "compass_course,cog,sog\n000,5,6\n090,95,6\n180,185,6\n");
    write_file("bad.csv", "compass_course,cog,sog\n000,5,6\n045,5x,6\n");
    refused({"plot", "gnss", legs}, std::nullopt, "--variation");  // required
    refused({"plot", "gnss", legs, "--variation", "4.5Q", "-o", "out.svg"}, std::nullopt, "--variation");
    refused({"plot", "gnss", "few.csv", "--variation", "0", "-o", "out.svg"}, std::nullopt, "few.csv");
    refused({"plot", "gnss", "bad.csv", "--variation", "0"}, std::nullopt, "bad.csv:3");
    refused({"plot", "gnss", "missing.csv", "--variation", "0"}, std::nullopt, "missing.csv");
    refused({"plot", "gnss", "-", "--variation", "0"}, std::string("garbage\n\x01\n"));
    refused({"plot", "gnss", legs, "--variation", "0", "--reference", "090"}, std::nullopt, "--reference");
    refused({"plot", "gnss", legs, "--variation", "0", "--reference", "090,1E,0"}, std::nullopt, "--reference");
    refused({"plot", "gnss", legs, "--variation", "0", "--reference", "400,1E"}, std::nullopt, "--reference");
    refused({"plot", "gnss", legs, "--variation", "0", "--exaggeration", "0"});
    refused({"plot", "gnss", legs, "--variation", "0", "--exaggeration", "nan", "-o", "out.svg"});
}

TEST_F(PlotCli, HelpHasExamples) {
    for (const char* sub : {"curve", "napier", "accuracy", "history", "gnss"}) {
        const RunResult r = bn({"plot", sub, "--help"});
        EXPECT_EQ(r.exit_code, 0) << r.describe();
        EXPECT_NE(r.out.find("Examples:"), std::string::npos) << sub;
        EXPECT_NE(r.out.find(std::string("binnacle plot ") + sub), std::string::npos) << sub;
    }
}

}  // namespace
}  // namespace binnacle::pictest
