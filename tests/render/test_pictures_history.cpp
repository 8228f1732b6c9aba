// The history picture: date order, error bars where standard errors exist, adjustment and actualization
// markers, the table's B_T/C_T steps, positions on a time axis computed here from the dates.
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "binnacle/core/error.hpp"
#include "binnacle/render/pictures.hpp"
#include "svg_test_util.hpp"

namespace binnacle::pictest {
namespace {

/// Days since 1970-01-01, written here with <chrono> (not the record's parser).
double days(int y, unsigned m, unsigned d) {
    return static_cast<double>(
        std::chrono::sys_days{std::chrono::year{y} / std::chrono::month{m} / std::chrono::day{d}}.time_since_epoch().count());
}

Adjustment adj(const std::string& date, double B, double C, std::optional<double> se) {
    Adjustment a;
    a.date = date;
    a.B = B, a.C = C, a.se_B = se, a.se_C = se;
    return a;
}
Actualization act(const std::string& date, double B, double C, std::optional<double> m, double BT, double CT) {
    Actualization a;
    a.date = date;
    a.B = B, a.C = C, a.m_dB = m, a.m_dC = m, a.dB = BT - B, a.dC = CT - C;
    return a;
}

TEST(HistoryPicture, PointsInDateOrderWithErrorBarsAndSteps) {
    // Given out of order; one adjustment without standard errors; an actualization on an adjustment's date.
    const std::vector<Adjustment> adjs{adj("2026-11-28", 0.4, -0.6, std::nullopt), adj("2024-05-05", 1.0, -1.1, 0.1)};
    const std::vector<Actualization> acts{act("2026-11-28", 0.9, -0.2, 0.8, 0.4, -0.6),
                                          act("2025-06-15", 2.5, -0.7, 0.7, 1.0, -1.1),
                                          act("2027-09-01", 1.6, 0.3, std::nullopt, 0.4, -0.6)};
    HistoryPictureOptions opt;
    opt.note = "m/v Example, standard compass";
    const std::string svg = history_svg(adjs, acts, opt);
    expect_well_formed_svg(svg, "history");
    EXPECT_TRUE(has_text(svg, "History of B and C"));
    EXPECT_TRUE(has_text(svg, "B, degrees"));
    EXPECT_TRUE(has_text(svg, "C, degrees"));
    EXPECT_TRUE(has_text(svg, "date"));
    EXPECT_TRUE(has_text_containing(svg, "m/v Example, standard compass"));
    for (const char* year : {"2025", "2026", "2027"}) EXPECT_TRUE(has_text(svg, year)) << year;

    const struct {
        const char* date;
        const char* kind;
        double B, C;
        double se;  // 0: none
        double day;
    } want[] = {{"2024-05-05", "adjustment", 1.0, -1.1, 0.1, days(2024, 5, 5)},
                {"2025-06-15", "actualization", 2.5, -0.7, 0.7, days(2025, 6, 15)},
                {"2026-11-28", "adjustment", 0.4, -0.6, 0, days(2026, 11, 28)},
                {"2026-11-28", "actualization", 0.9, -0.2, 0.8, days(2026, 11, 28)},
                {"2027-09-01", "actualization", 1.6, 0.3, 0, days(2027, 9, 1)}};
    const auto groups = with_class(elements(svg, "g"), "history-point");
    ASSERT_EQ(groups.size(), 10u);  // five in each panel
    const auto bars = with_class(elements(svg, "line"), "error-bar");
    EXPECT_EQ(bars.size(), 6u);  // three points with a standard error, in each panel
    for (int panel = 0; panel < 2; ++panel) {
        const std::string coef = panel == 0 ? "B" : "C";
        const Frame f = frame(svg, coef);
        std::vector<Element> mine;
        for (const auto& g : groups)
            if (g.at("data-coefficient") == coef) mine.push_back(g);
        ASSERT_EQ(mine.size(), 5u);
        for (std::size_t i = 0; i < 5; ++i) {
            SCOPED_TRACE(coef + " " + want[i].date);
            const double v = panel == 0 ? want[i].B : want[i].C;
            EXPECT_EQ(mine[i].at("data-date"), want[i].date);
            EXPECT_EQ(mine[i].at("data-kind"), want[i].kind);
            EXPECT_DOUBLE_EQ(mine[i].num("data-value"), v);
            EXPECT_EQ(mine[i].has("data-se"), want[i].se > 0);
            // The marker: a square for an adjustment, a circle for an actualization, at (date, value).
            const std::size_t end = svg.find("</g>", mine[i].pos);  // the group holds no other group
            const std::string part = svg.substr(mine[i].pos, end - mine[i].pos);
            if (std::string(want[i].kind) == "adjustment") {
                const auto r = elements(part, "rect");
                ASSERT_FALSE(r.empty());
                EXPECT_NEAR(r[0].num("x") + r[0].num("width") / 2, f.px(want[i].day), 0.011);
                EXPECT_NEAR(r[0].num("y") + r[0].num("height") / 2, f.py(v), 0.011);
            } else {
                const auto c = elements(part, "circle");
                ASSERT_FALSE(c.empty());
                EXPECT_NEAR(c[0].num("cx"), f.px(want[i].day), 0.006);
                EXPECT_NEAR(c[0].num("cy"), f.py(v), 0.006);
            }
            const auto eb = with_class(elements(part, "line"), "error-bar");
            ASSERT_EQ(eb.size(), want[i].se > 0 ? 1u : 0u);
            if (!eb.empty()) {
                EXPECT_NEAR(eb[0].num("y1"), f.py(v - want[i].se), 0.006);
                EXPECT_NEAR(eb[0].num("y2"), f.py(v + want[i].se), 0.006);
                EXPECT_NEAR(eb[0].num("x1"), f.px(want[i].day), 0.006);
            }
        }
        // B_T / C_T: one step per adjustment period, the last to the end of the axis.
        std::vector<Element> refs;
        for (const auto& l : with_class(elements(svg, "line"), "table-reference"))
            if (l.at("data-coefficient") == coef) refs.push_back(l);
        ASSERT_EQ(refs.size(), 2u);
        EXPECT_EQ(refs[0].at("data-from"), "2024-05-05");
        EXPECT_EQ(refs[0].at("data-to"), "2026-11-28");
        EXPECT_DOUBLE_EQ(refs[0].num("data-value"), panel == 0 ? 1.0 : -1.1);
        EXPECT_NEAR(refs[0].num("x1"), f.px(days(2024, 5, 5)), 0.006);
        EXPECT_NEAR(refs[0].num("x2"), f.px(days(2026, 11, 28)), 0.006);
        EXPECT_NEAR(refs[0].num("y1"), f.py(panel == 0 ? 1.0 : -1.1), 0.006);
        EXPECT_EQ(refs[1].at("data-from"), "2026-11-28");
        EXPECT_NEAR(refs[1].num("x2"), f.px(f.x_max), 0.006);
        // The time axis covers every date.
        EXPECT_LT(f.x_min, days(2024, 5, 5));
        EXPECT_GT(f.x_max, days(2027, 9, 1));
    }
    // Tick labels at the first of January of their year.
    const Frame fc = frame(svg, "C");
    for (const auto& t : with_class(elements(svg, "text"), "x-tick")) {
        const int y = std::stoi(t.body);
        EXPECT_NEAR(t.num("x"), fc.px(days(y, 1, 1)), 0.006) << t.body;
    }
}

TEST(HistoryPicture, OnePointAndNoPoints) {
    const std::string one = history_svg({adj("2026-11-28", 1.02, -1.13, 0.1)}, {});
    expect_well_formed_svg(one, "one point");
    const auto g = with_class(elements(one, "g"), "history-point");
    ASSERT_EQ(g.size(), 2u);
    const Frame f = frame(one, "B");
    EXPECT_LT(f.x_min, days(2026, 11, 28) - 100);
    EXPECT_GT(f.x_max, days(2026, 11, 28) + 100);
    EXPECT_FALSE(with_class(elements(one, "text"), "x-tick").empty());  // date ticks even for one date

    const std::string none = history_svg({}, {});
    expect_well_formed_svg(none, "no points");
    EXPECT_TRUE(has_text_containing(none, "No full adjustment or actualization"));
    EXPECT_TRUE(with_class(elements(none, "g"), "history-point").empty());
}

TEST(HistoryPicture, RefusesBadDatesAndValues) {
    EXPECT_THROW((void)history_svg({adj("2026-13-01", 1, 1, 0.1)}, {}), InputError);
    EXPECT_THROW((void)history_svg({adj("yesterday", 1, 1, 0.1)}, {}), InputError);
    EXPECT_THROW((void)history_svg({adj("2026-01-01", std::nan(""), 1, 0.1)}, {}), InputError);
    EXPECT_THROW((void)history_svg({}, {act("2026-01-01", 1, 1, -0.5, 0, 0)}), InputError);
}

}  // namespace
}  // namespace binnacle::pictest
