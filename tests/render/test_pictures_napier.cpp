// The Napier diagram: the 60° construction computed here, independently of the code, for observations
// and for the curve's samples (whose deviations come from the Poisson simulator).
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "binnacle/core/error.hpp"
#include "binnacle/render/pictures.hpp"
#include "binnacle/ship/simulator.hpp"
#include "svg_test_util.hpp"

namespace binnacle::pictest {
// This file's helpers in a namespace of its own: the unity build compiles it with the suite's others.
namespace napier {

constexpr double rad = 180.0 / 3.14159265358979323846;

struct Column {
    double start, end, xc, y0, s;
    std::size_t pos, end_pos;
};

/// The columns as the document describes them; each column's scale and origin are then checked against
/// its own centre-line graduation below (so the attributes cannot disagree with the drawing).
std::vector<Column> columns(const std::string& svg) {
    std::vector<Column> out;
    for (const auto& g : with_class(elements(svg, "g"), "napier-column"))
        out.push_back({g.num("data-course-start"), g.num("data-course-end"), g.num("data-centre-x"), g.num("data-y0"),
                       g.num("data-scale"), g.pos, std::string::npos});
    for (std::size_t i = 0; i + 1 < out.size(); ++i) out[i].end_pos = out[i + 1].pos;
    return out;
}

const Column* column_of(const std::vector<Column>& cols, std::size_t pos) {
    for (const auto& c : cols)
        if (pos > c.pos && pos < c.end_pos) return &c;
    return nullptr;
}

/// Where the construction puts (KK, δ) in column c, or nullopt when the column does not show it: from the
/// centre line's KK (continued by ±360° into the column) a distance s·|δ| along the line at 60° to the
/// centre line, down and to the right for easterly δ, up and to the left for westerly.
struct Pt {
    double x, y;
};
std::vector<Pt> construction(const Column& c, double kk, double dev) {
    std::vector<Pt> out;
    const double a = 60.0 / rad;
    for (double shift : {-360.0, 0.0, 360.0}) {
        const double x = c.xc + c.s * dev * std::sin(a);
        const double y = c.y0 + c.s * (kk + shift) + c.s * dev * std::cos(a);
        if (y >= c.y0 + c.s * c.start - 60 * c.s && y <= c.y0 + c.s * c.end + 60 * c.s) out.push_back({x, y});
    }
    return out;
}

PoissonShip test_ship() {
    PoissonShip s;
    s.a = -0.05, s.b = 0.01, s.d = -0.02, s.e = -0.12;
    s.P = 900, s.Q = -700;  // several degrees of semicircular deviation
    return s;
}
const EarthField field{17500, 46000};

TEST(NapierDiagram, ObservationsFollowTheSixtyDegreeConstruction) {
    const PoissonShip ship = test_ship();
    const Coefficients c = ship.coefficients(field);
    struct Case {
        double kk, dev;
    };
    const std::vector<Case> cases{{30, 5.0}, {100, -4.0}, {200, 7.5}, {300, -2.0}, {88, 3.0}, {359, -1.5}, {0, 2.25}};
    std::vector<Observation> obs;
    for (const auto& k : cases) {
        Observation o;
        o.compass_course_deg = k.kk;
        o.deviation_deg = k.dev;
        obs.push_back(o);
    }
    const std::string svg = napier_diagram_svg(c, obs);
    expect_well_formed_svg(svg, "napier");
    EXPECT_TRUE(has_text(svg, "Napier diagram"));
    EXPECT_TRUE(has_text(svg, "E \u2192"));
    EXPECT_TRUE(has_text(svg, "\u2190 W"));
    EXPECT_TRUE(has_text(svg, "5\u00b0E"));  // the deviation scale along the dotted line
    EXPECT_TRUE(has_text(svg, "5\u00b0W"));

    const auto cols = columns(svg);
    ASSERT_EQ(cols.size(), 4u);
    // The scale and origin of each column, read from its own graduation: ticks 10° apart are 10·s apart.
    const auto ticks = with_class(elements(svg, "line"), "centre-tick");
    for (const auto& col : cols) {
        int seen = 0;
        for (const auto& t : ticks) {
            if (column_of(cols, t.pos) != &col) continue;
            const double v = t.num("data-course");
            EXPECT_NEAR(t.num("y1"), col.y0 + col.s * v, 0.006);
            EXPECT_NEAR(t.num("x1") + t.num("x2"), 2 * col.xc, 0.012);  // centred on the centre line
            ++seen;
        }
        EXPECT_GE(seen, 91) << col.start;
        EXPECT_NEAR(col.end - col.start, 90, 1e-12);
    }
    // Every observation in the columns that show it, nowhere else; easterly to the right of the centre line.
    const auto markers = with_class(elements(svg, "circle"), "observation");
    std::vector<int> found(cases.size(), 0);
    for (const auto& m : markers) {
        const Column* col = column_of(cols, m.pos);
        ASSERT_NE(col, nullptr);
        const double kk = m.num("data-compass-course"), dev = m.num("data-deviation");
        std::size_t i = 0;
        while (i < cases.size() && !(cases[i].kk == kk && cases[i].dev == dev)) ++i;
        ASSERT_LT(i, cases.size()) << kk << " " << dev;
        ++found[i];
        const double x = m.num("cx"), y = m.num("cy");
        bool matched = false;
        for (const Pt& p : construction(*col, kk, dev))
            if (std::fabs(p.x - x) < 0.006 && std::fabs(p.y - y) < 0.006) matched = true;
        EXPECT_TRUE(matched) << "KK " << kk << " dev " << dev << " at " << x << "," << y;
        if (dev > 0) {
            EXPECT_GT(x, col->xc);
        } else {
            EXPECT_LT(x, col->xc);
        }
        // Back along the plain line (direction (−sin 60°, cos 60°)) to the centre line: the magnetic course.
        const double t = (x - col->xc) / std::sin(60.0 / rad);
        const double y_back = y + t * std::cos(60.0 / rad);
        const double mk = (y_back - col->y0) / col->s;
        EXPECT_NEAR(std::remainder(mk - (kk + dev), 360.0), 0.0, 1e-3) << kk;
        // The distance from the centre line's KK is s·|δ|.
        const double kk_col = (y - col->s * dev / 2 - col->y0) / col->s;
        EXPECT_NEAR(std::hypot(x - col->xc, y - (col->y0 + col->s * kk_col)), col->s * std::fabs(dev), 0.01);
    }
    for (std::size_t i = 0; i < cases.size(); ++i) EXPECT_GE(found[i], 1) << "observation on " << cases[i].kk << " not drawn";
    EXPECT_GE(found[4], 2) << "088° with 3°E is near the 090° end of the first column: in two columns";
}

TEST(NapierDiagram, CurveSamplesAreTheSimulatorsDeviationsPlottedAt60Degrees) {
    const PoissonShip ship = test_ship();
    const std::string svg = napier_diagram_svg(ship.coefficients(field), {});
    expect_well_formed_svg(svg, "napier curve");
    const auto cols = columns(svg);
    const auto samples = with_class(elements(svg, "circle"), "curve-sample");
    ASSERT_GE(samples.size(), 72u);
    std::vector<bool> course_seen(72, false);
    for (const auto& s : samples) {
        const Column* col = column_of(cols, s.pos);
        ASSERT_NE(col, nullptr);
        const double kk = s.num("data-compass-course"), dev = s.num("data-deviation");
        EXPECT_NEAR(dev, on_compass_course(ship, field, kk / rad).deviation_rad * rad, 1e-8) << kk;
        bool matched = false;
        for (const Pt& p : construction(*col, kk, dev))
            if (std::fabs(p.x - s.num("cx")) < 0.006 && std::fabs(p.y - s.num("cy")) < 0.006) matched = true;
        EXPECT_TRUE(matched) << kk;
        const long k = std::lround(kk / 5);
        if (k >= 0 && k < 72 && std::fabs(kk - 5.0 * static_cast<double>(k)) < 1e-9) course_seen[static_cast<std::size_t>(k)] = true;
    }
    for (std::size_t k = 0; k < 72; ++k) EXPECT_TRUE(course_seen[k]) << 5 * k;
    // The dotted lines run down to the right at 60° to the centre line, the plain lines up to the right.
    const auto dotted = with_class(elements(svg, "line"), "dotted-line");
    const auto plain = with_class(elements(svg, "line"), "plain-line");
    ASSERT_FALSE(dotted.empty());
    ASSERT_EQ(dotted.size(), plain.size());
    for (const auto& l : dotted) {
        const double dx = l.num("x2") - l.num("x1"), dy = l.num("y2") - l.num("y1");
        EXPECT_NEAR(std::atan2(dx, dy) * rad, 60.0, 0.05);
        const Column* col = column_of(cols, l.pos);
        ASSERT_NE(col, nullptr);
        // It crosses the centre line at its course.
        const double y_at_centre = l.num("y1") + (col->xc - l.num("x1")) * dy / dx;
        EXPECT_NEAR(y_at_centre, col->y0 + col->s * l.num("data-course"), 0.01);
    }
    for (const auto& l : plain) {
        const double dx = l.num("x2") - l.num("x1"), dy = l.num("y2") - l.num("y1");
        EXPECT_NEAR(std::atan2(dx, -dy) * rad, 60.0, 0.05);
    }
}

TEST(NapierDiagram, LargeDeviationsShrinkTheScaleButKeepTheGeometry) {
    // B 20° (exact 0.35): the scale drops below 8 px/° and the construction still holds.
    const Coefficients c{0.0, 0.35, -0.1, 0.02, 0.0};
    Observation o;
    o.compass_course_deg = 90;
    o.deviation_deg = 19;
    const std::string svg = napier_diagram_svg(c, std::vector<Observation>{o});
    expect_well_formed_svg(svg, "napier large");
    const auto cols = columns(svg);
    ASSERT_EQ(cols.size(), 4u);
    EXPECT_LT(cols[0].s, 8.0);
    for (const auto& m : with_class(elements(svg, "circle"), "observation")) {
        const Column* col = column_of(cols, m.pos);
        ASSERT_NE(col, nullptr);
        bool matched = false;
        for (const Pt& p : construction(*col, 90, 19))
            if (std::fabs(p.x - m.num("cx")) < 0.006 && std::fabs(p.y - m.num("cy")) < 0.006) matched = true;
        EXPECT_TRUE(matched);
        EXPECT_GT(m.num("cx"), col->xc);
    }
    EXPECT_THROW((void)napier_diagram_svg(Coefficients{0, 1.3, 0, 0, 0}, {}), DomainError);
}

}  // namespace napier
}  // namespace binnacle::pictest
