// The velocity circle of a GNSS swing: the circle, the current and every leg drawn where the frame's own
// ranges put them (the map written here in svg_test_util), against a ship and current simulated with the
// Poisson simulator; the residual arrows at their stated exaggeration; the legs' notes escaped.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "binnacle/core/error.hpp"
#include "binnacle/core/gnss_swing.hpp"
#include "binnacle/render/pictures.hpp"
#include "binnacle/simulation/gnss_legs.hpp"
#include "svg_test_util.hpp"

namespace binnacle::pictest {
namespace gnss {

constexpr double pi = 3.14159265358979323846;

/// 0.8 kn setting 070° true on a ship making 6 kn through the water, variation 4.5°E.
GnssSwingScenario scenario(bool noise) {
    GnssSwingScenario s;
    s.ship = PoissonShip{0.05, -0.01, 0.02, 0.03, -0.04, 0.01, 2500, -1800};
    s.variation_deg = 4.5;
    s.speed_kn = 6.0;
    s.current_set_deg = 70;
    s.current_drift_kn = 0.8;
    if (!noise) s.velocity_noise_kn = 0, s.yaw_amplitude_deg = 0, s.speed_sd_kn = 0, s.compass_sd_deg = 0;
    return s;
}

std::vector<GnssLeg> legs_of(const GnssSwingScenario& s) {
    std::vector<GnssLeg> out;
    long line = 2;
    for (const auto& l : simulate_gnss_legs(s)) {
        out.push_back(l.leg);
        out.back().line = line++;
    }
    return out;
}

GnssSwing fit(const std::vector<GnssLeg>& legs, const GnssSwingScenario& s) {
    GnssSwingOptions o;
    o.variation_deg = s.variation_deg;
    return gnss_swing(legs, o);
}

double px_per_knot(const Frame& f) { return f.w / (f.x_max - f.x_min); }

TEST(VelocityCirclePicture, TheCircleIsTheCurrentAndTheSpeedInTheFramesCoordinates) {
    const GnssSwingScenario s = scenario(false);
    const std::vector<GnssLeg> legs = legs_of(s);
    const std::string svg = velocity_circle_svg(fit(legs, s), legs);
    expect_well_formed_svg(svg, "velocity circle");

    const Frame f = frame(svg, "velocity");
    // One scale in both directions: a square frame over equal ranges.
    EXPECT_NEAR(f.w, f.h, 1e-9);
    EXPECT_NEAR(f.x_max - f.x_min, f.y_max - f.y_min, 1e-9);
    const auto circles = with_class(elements(svg, "circle"), "velocity-circle");
    ASSERT_EQ(circles.size(), 1u);
    const Element& c = circles[0];
    // The current of the scenario: 0.8 kn towards 070°: east 0.8 sin 70° = 0.751754, north 0.8 cos 70° = 0.273616.
    EXPECT_NEAR(c.num("data-east-kn"), 0.751754, 1e-5);
    EXPECT_NEAR(c.num("data-north-kn"), 0.273616, 1e-5);
    EXPECT_NEAR(c.num("data-radius-kn"), 6.0, 1e-6);
    EXPECT_NEAR(c.num("cx"), f.px(0.751754), 0.01);
    EXPECT_NEAR(c.num("cy"), f.py(0.273616), 0.01);
    EXPECT_NEAR(c.num("r"), 6.0 * px_per_knot(f), 0.01);
    // The origin and the whole circle are inside the frame.
    EXPECT_LE(f.x_min, 0.751754 - 6);
    EXPECT_GE(f.x_max, 0.751754 + 6);
    EXPECT_LE(f.y_min, 0.273616 - 6);
    EXPECT_GE(f.y_max, 0.273616 + 6);

    // The current vector from the origin to the centre, labelled with set and drift.
    const auto cur = with_class(elements(svg, "line"), "current-vector");
    ASSERT_EQ(cur.size(), 1u);
    EXPECT_NEAR(cur[0].num("x1"), f.px(0), 0.01);
    EXPECT_NEAR(cur[0].num("y1"), f.py(0), 0.01);
    EXPECT_NEAR(cur[0].num("x2"), f.px(0.751754), 0.01);
    EXPECT_NEAR(cur[0].num("y2"), f.py(0.273616), 0.01);
    EXPECT_NEAR(cur[0].num("data-set"), 70.0, 1e-5);
    EXPECT_NEAR(cur[0].num("data-drift-kn"), 0.8, 1e-6);
    EXPECT_TRUE(has_text_containing(svg, "current 070")) << "the current's label";
    EXPECT_TRUE(has_text_containing(svg, "0.80 kn"));
    EXPECT_TRUE(has_text_containing(svg, "speed through the water 6.00 kn"));
    EXPECT_TRUE(has_text(svg, "east, knots (ground velocity)"));
    EXPECT_TRUE(has_text(svg, "north, knots"));
}

TEST(VelocityCirclePicture, OneMarkerPerLegWhereItsCogAndSogPutIt) {
    const GnssSwingScenario s = scenario(true);
    const std::vector<GnssLeg> legs = legs_of(s);
    const GnssSwing sw = fit(legs, s);
    const std::string svg = velocity_circle_svg(sw, legs);
    expect_well_formed_svg(svg, "velocity circle, noisy legs");
    const Frame f = frame(svg, "velocity");
    const auto dots = with_class(elements(svg, "circle"), "leg-velocity");
    const auto groups = with_class(elements(svg, "g"), "leg");
    ASSERT_EQ(dots.size(), 8u);
    ASSERT_EQ(groups.size(), 8u);
    for (std::size_t i = 0; i < legs.size(); ++i) {
        // East and north of the leg's mean ground velocity, from COG and SOG as an adjuster would: SOG·sin COG, SOG·cos COG.
        const double e = legs[i].sog_kn * std::sin(legs[i].cog_deg * pi / 180), n = legs[i].sog_kn * std::cos(legs[i].cog_deg * pi / 180);
        EXPECT_NEAR(dots[i].num("data-east-kn"), e, 1e-9) << i;
        EXPECT_NEAR(dots[i].num("data-north-kn"), n, 1e-9) << i;
        EXPECT_NEAR(dots[i].num("cx"), f.px(e), 0.01) << i;
        EXPECT_NEAR(dots[i].num("cy"), f.py(n), 0.01) << i;
        EXPECT_NEAR(groups[i].num("data-compass-course"), 45.0 * static_cast<double>(i), 1e-9) << i;
        EXPECT_NEAR(groups[i].num("data-line"), static_cast<double>(i + 2), 0) << i;
        EXPECT_NEAR(groups[i].num("data-true-heading"), sw.legs[i].true_heading_deg, 1e-9) << i;
        // The compass course labelled beyond the circle.
        char label[8];
        std::snprintf(label, sizeof label, "%03d\u00b0", 45 * static_cast<int>(i));
        EXPECT_TRUE(has_text(svg, label)) << label;
    }
    // The lower panel: one deviation per leg on its compass course, at the leg's δ.
    const Frame d = frame(svg, "deviations");
    EXPECT_DOUBLE_EQ(d.x_min, 0);
    EXPECT_DOUBLE_EQ(d.x_max, 360);
    const auto devs = with_class(elements(svg, "circle"), "leg-deviation");
    ASSERT_EQ(devs.size(), 8u);
    for (std::size_t i = 0; i < devs.size(); ++i) {
        EXPECT_NEAR(devs[i].num("data-deviation"), sw.legs[i].deviation_deg, 1e-9);
        EXPECT_NEAR(devs[i].num("cx"), d.px(45.0 * static_cast<double>(i)), 0.01);
        EXPECT_NEAR(devs[i].num("cy"), d.py(sw.legs[i].deviation_deg), 0.01);
    }
    // What COG as the heading gives: δ plus the drift angle COG − ψ.
    const auto cogs = with_class(elements(svg, "circle"), "cog-deviation");
    ASSERT_EQ(cogs.size(), 8u);
    for (std::size_t i = 0; i < cogs.size(); ++i)
        EXPECT_NEAR(cogs[i].num("data-deviation"),
                    legs[i].cog_deg - s.variation_deg - legs[i].compass_course_deg -
                        360.0 * std::round((legs[i].cog_deg - s.variation_deg - legs[i].compass_course_deg) / 360.0),
                    1e-6)
            << i;
    EXPECT_EQ(with_class(elements(svg, "circle"), "curve-sample").size(), 73u);
}

TEST(VelocityCirclePicture, ResidualArrowsAtTheStatedExaggeration) {
    const GnssSwingScenario s = scenario(true);
    const std::vector<GnssLeg> legs = legs_of(s);
    const GnssSwing sw = fit(legs, s);
    VelocityCirclePictureOptions o;
    o.residual_exaggeration = 20;
    const std::string svg = velocity_circle_svg(sw, legs, o);
    EXPECT_TRUE(has_text(svg, "residual from the fitted point, \u00d720"));
    const Frame f = frame(svg, "velocity");
    const double k = px_per_knot(f);
    const auto arrows = with_class(elements(svg, "line"), "residual-arrow");
    ASSERT_EQ(arrows.size(), 8u);
    const double ce = sw.current.east_kn, cn = sw.current.north_kn, V = sw.speed_kn;
    for (std::size_t i = 0; i < arrows.size(); ++i) {
        // ĝ = c + V·(sin ψ̂, cos ψ̂), ψ̂ = ψ − residual; e = g − ĝ.
        const double psi_fit = (sw.legs[i].true_heading_deg - sw.legs[i].residual_deg) * pi / 180;
        const double fe = ce + V * std::sin(psi_fit), fn = cn + V * std::cos(psi_fit);
        const double ge = legs[i].sog_kn * std::sin(legs[i].cog_deg * pi / 180);
        const double gn = legs[i].sog_kn * std::cos(legs[i].cog_deg * pi / 180);
        const double ee = ge - fe, en = gn - fn;
        // The same misfit as the fit's own along/across components (along ψ̂, and to starboard of it).
        EXPECT_NEAR(ee * std::sin(psi_fit) + en * std::cos(psi_fit), sw.legs[i].along_residual_kn, 1e-9) << i;
        EXPECT_NEAR(ee * std::cos(psi_fit) - en * std::sin(psi_fit), sw.legs[i].across_residual_kn, 1e-9) << i;
        EXPECT_NEAR(arrows[i].num("x1"), f.px(fe), 0.01) << i;
        EXPECT_NEAR(arrows[i].num("y1"), f.py(fn), 0.01) << i;
        EXPECT_NEAR(arrows[i].num("x2") - arrows[i].num("x1"), 20 * ee * k, 0.02) << i;
        EXPECT_NEAR(arrows[i].num("y2") - arrows[i].num("y1"), -20 * en * k, 0.02) << i;
    }
    const auto g = with_class(elements(svg, "g"), "residuals");
    ASSERT_EQ(g.size(), 1u);
    EXPECT_EQ(g[0].num("data-exaggeration"), 20);

    // Without a stated factor: one of 1, 2, 5 × 10ⁿ, the largest arrow near a tenth of the radius.
    const std::string a = velocity_circle_svg(sw, legs);
    const auto ga = with_class(elements(a, "g"), "residuals");
    ASSERT_EQ(ga.size(), 1u);
    const double x = ga[0].num("data-exaggeration");
    const double mant = x / std::pow(10.0, std::floor(std::log10(x)));
    EXPECT_TRUE(std::fabs(mant - 1) < 1e-9 || std::fabs(mant - 2) < 1e-9 || std::fabs(mant - 5) < 1e-9) << x;
    double largest = 0;
    for (const auto& l : sw.legs) largest = std::max(largest, std::hypot(l.along_residual_kn, l.across_residual_kn));
    EXPECT_LE(x * largest, 0.1 * V + 1e-9);
    EXPECT_GT(x * largest, 0.02 * V);
}

TEST(VelocityCirclePicture, ErrorEllipsesAndEscapedNotes) {
    const GnssSwingScenario s = scenario(false);
    std::vector<GnssLeg> legs = legs_of(s);
    legs[0].n = 100, legs[0].cog_sd_deg = 2.0, legs[0].sog_sd_kn = 0.1;
    legs[3].note = "buoy <B&Q> \"west\"";
    VelocityCirclePictureOptions o;
    o.title = "Swing of m/v <Test> & co";
    const std::string svg = velocity_circle_svg(fit(legs, s), legs, o);
    expect_well_formed_svg(svg, "velocity circle with notes");
    EXPECT_TRUE(has_text(svg, "Swing of m/v <Test> & co"));
    const auto titles = elements(svg, "title");
    bool found = false;
    for (const auto& t : titles) found = found || t.body.find("buoy <B&Q> \"west\"") != std::string::npos;
    EXPECT_TRUE(found) << "the leg's note in its <title>";
    EXPECT_EQ(svg.find("<B&Q>"), std::string::npos) << "written unescaped";

    const Frame f = frame(svg, "velocity");
    const auto ell = with_class(elements(svg, "ellipse"), "leg-ellipse");
    ASSERT_EQ(ell.size(), 8u);
    // Leg 0: n 100, cog_sd 2°, sog_sd 0.1 kn: along 0.1/10 = 0.01 kn; across SOG·(2°/10 in radians).
    const double across = legs[0].sog_kn * (0.2 * pi / 180);
    EXPECT_NEAR(ell[0].num("data-along-kn"), 0.01, 1e-12);
    EXPECT_NEAR(ell[0].num("data-across-kn"), across, 1e-12);
    EXPECT_NEAR(ell[0].num("rx"), across * px_per_knot(f), 0.006);
    EXPECT_NEAR(ell[0].num("ry"), 0.01 * px_per_knot(f), 0.006);
    // Leg 1, the defaults (0.5°, 0.05 kn as standard errors, n 1... unless the simulator gave its own).
    const GnssSwingOptions d;
    const double n1 = std::sqrt(static_cast<double>(legs[1].n));
    const double along1 = legs[1].sog_sd_kn.value_or(d.sog_sd_kn) / n1;
    const double across1 = std::max(legs[1].sog_kn * legs[1].cog_sd_deg.value_or(d.cog_sd_deg) * pi / 180 / n1, along1);
    EXPECT_NEAR(ell[1].num("data-along-kn"), along1, 1e-12);
    EXPECT_NEAR(ell[1].num("data-across-kn"), across1, 1e-12);
}

TEST(VelocityCirclePicture, RefusesLegsThatAreNotTheSwings) {
    const GnssSwingScenario s = scenario(false);
    std::vector<GnssLeg> legs = legs_of(s);
    const GnssSwing sw = fit(legs, s);
    legs.pop_back();
    EXPECT_THROW(velocity_circle_svg(sw, legs), InputError);
    legs = legs_of(s);
    VelocityCirclePictureOptions o;
    o.residual_exaggeration = 0;
    EXPECT_THROW(velocity_circle_svg(sw, legs, o), InputError);
}

}  // namespace gnss
}  // namespace binnacle::pictest
