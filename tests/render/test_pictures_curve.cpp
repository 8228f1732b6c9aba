// The deviation curve picture: every sample against the Poisson simulator, every pixel against a map
// written here from the frame's ranges, the E/W labels where they belong, residuals, the limit band.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "binnacle/core/angle.hpp"
#include "binnacle/core/error.hpp"
#include "binnacle/render/pictures.hpp"
#include "binnacle/ship/simulator.hpp"
#include "svg_test_util.hpp"

namespace binnacle::pictest {
// This file's helpers in a namespace of its own: the unity build compiles it with the suite's others.
namespace curve {

constexpr double rad = 180.0 / 3.14159265358979323846;

/// A ship of some deviation (a few degrees, B and C of opposite signs, some D and E).
PoissonShip test_ship() {
    PoissonShip s;
    s.a = -0.06, s.b = 0.012, s.c = 0.004, s.d = -0.018, s.e = -0.11, s.f = -0.006;
    s.P = 420, s.Q = -350;
    return s;
}
const EarthField field{17500, 46000};

std::string lambda_text(double l) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "\u03bb %.3f", l);
    return buf;
}

/// The simulator's deviation (degrees) on compass course kk (degrees).
double referee(const PoissonShip& ship, double kk) {
    return on_compass_course(ship, field, kk / rad).deviation_rad * rad;
}

TEST(CurvePicture, SamplesAndObservationsAgainstTheSimulator) {
    const PoissonShip ship = test_ship();
    const Coefficients c = ship.coefficients(field);
    std::vector<Observation> obs;
    const double courses[] = {0, 45, 90, 135, 180, 225, 270, 315, 22.5};
    const double noise[] = {0.3, -0.2, 0.1, 0.4, -0.35, 0.05, -0.15, 0.25, -0.3};
    for (int i = 0; i < 9; ++i) {
        Observation o;
        o.compass_course_deg = courses[i];
        o.deviation_deg = referee(ship, courses[i]) + noise[i];
        obs.push_back(o);
    }
    CurvePictureOptions opt;
    opt.label.title = "Test curve <m/v \"Example\"> & co";
    opt.label.lambda = ship.lambda();
    const std::string svg = deviation_curve_svg(c, obs, opt);
    expect_well_formed_svg(svg, "curve");

    EXPECT_TRUE(has_text(svg, "Test curve <m/v \"Example\"> & co"));  // escaped in the file, read back here
    EXPECT_TRUE(has_text(svg, "compass course KK, degrees"));
    EXPECT_TRUE(has_text_containing(svg, "deviation \u03b4, degrees"));
    EXPECT_TRUE(has_text_containing(svg, lambda_text(ship.lambda())));
    EXPECT_TRUE(has_text(svg, "045\u00b0"));
    EXPECT_TRUE(has_text(svg, "360\u00b0"));

    const Frame f = frame(svg, "curve");
    EXPECT_DOUBLE_EQ(f.x_min, 0);
    EXPECT_DOUBLE_EQ(f.x_max, 360);
    const auto circles = elements(svg, "circle");
    const auto samples = with_class(circles, "curve-sample");
    ASSERT_EQ(samples.size(), 73u);  // every 5° from 000 to 360
    for (const auto& s : samples) {
        const double kk = s.num("data-compass-course"), dev = s.num("data-deviation");
        EXPECT_NEAR(dev, referee(ship, kk), 1e-8) << kk;
        EXPECT_NEAR(s.num("cx"), f.px(kk), 0.006) << kk;
        EXPECT_NEAR(s.num("cy"), f.py(dev), 0.006) << kk;
        EXPECT_GE(dev, f.y_min);
        EXPECT_LE(dev, f.y_max);
    }
    const auto markers = with_class(circles, "observation");
    ASSERT_EQ(markers.size(), obs.size());
    for (std::size_t i = 0; i < obs.size(); ++i) {
        const auto& m = markers[i];
        EXPECT_DOUBLE_EQ(m.num("data-compass-course"), obs[i].compass_course_deg);
        EXPECT_DOUBLE_EQ(m.num("data-deviation"), obs[i].deviation_deg);
        EXPECT_NEAR(m.num("data-curve"), referee(ship, obs[i].compass_course_deg), 1e-8);
        EXPECT_NEAR(m.num("data-residual"), noise[i], 1e-8);
        EXPECT_NEAR(m.num("cx"), f.px(obs[i].compass_course_deg), 0.006);
        EXPECT_NEAR(m.num("cy"), f.py(obs[i].deviation_deg), 0.006);
    }
    // The stems join each observation to the curve at its course.
    const auto stems = with_class(elements(svg, "line"), "residual-stem");
    ASSERT_EQ(stems.size(), obs.size());
    for (std::size_t i = 0; i < obs.size(); ++i) {
        EXPECT_NEAR(stems[i].num("x1"), f.px(obs[i].compass_course_deg), 0.006);
        EXPECT_NEAR(stems[i].num("y1"), f.py(referee(ship, obs[i].compass_course_deg)), 0.006);
        EXPECT_NEAR(stems[i].num("y2"), f.py(obs[i].deviation_deg), 0.006);
    }
    // The residual panel: one bar per observation, from zero to the residual.
    const Frame rf = frame(svg, "residuals");
    const auto bars = with_class(elements(svg, "line"), "residual-bar");
    ASSERT_EQ(bars.size(), obs.size());
    for (std::size_t i = 0; i < obs.size(); ++i) {
        EXPECT_NEAR(bars[i].num("data-residual"), noise[i], 1e-8);
        EXPECT_NEAR(bars[i].num("x1"), rf.px(obs[i].compass_course_deg), 0.006);
        EXPECT_NEAR(bars[i].num("y1"), rf.py(0), 0.006);
        EXPECT_NEAR(bars[i].num("y2"), rf.py(noise[i]), 0.006);
    }
    // The ±3° band (default).
    const auto band = with_class(elements(svg, "rect"), "limit-band");
    ASSERT_EQ(band.size(), 1u);
    EXPECT_NEAR(band[0].num("y"), f.py(3), 0.006);
    EXPECT_NEAR(band[0].num("height"), f.py(-3) - f.py(3), 0.01);
    EXPECT_LE(f.y_min, -3);
    EXPECT_GE(f.y_max, 3);
}

// The y tick labels read in E/W at the height of their value: easterly above the zero line.
TEST(CurvePicture, DeviationTicksInNavigatorsNotation) {
    const Coefficients c = test_ship().coefficients(field);
    const std::string svg = deviation_curve_svg(c, {});
    const Frame f = frame(svg, "curve");
    int east = 0, west = 0, zero = 0;
    for (const auto& t : with_class(elements(svg, "text"), "y-tick")) {
        const double v = label_value(t.body);
        ASSERT_TRUE(std::isfinite(v)) << "not a deviation label: " << t.body;
        EXPECT_NEAR(t.num("y") - 4, f.py(v), 0.006) << t.body;
        if (t.body.back() == 'E') {
            ++east;
            EXPECT_GT(v, 0);
        } else if (t.body.back() == 'W') {
            ++west;
            EXPECT_LT(v, 0);
        } else {
            ++zero;
            EXPECT_EQ(t.body, "0\u00b0");
        }
    }
    EXPECT_GE(east, 1);
    EXPECT_GE(west, 1);
    EXPECT_EQ(zero, 1);
    // No observations: no residual panel, no observation markers.
    EXPECT_EQ(svg.find("frame-residuals"), std::string::npos);
    EXPECT_TRUE(with_class(elements(svg, "circle"), "observation").empty());
}

TEST(CurvePicture, NoLimitBandWhenNoneAsked) {
    CurvePictureOptions opt;
    opt.limit_deg.reset();
    const std::string svg = deviation_curve_svg(Coefficients{0.001, 0.01, -0.01, 0.005, 0.0}, {}, opt);
    expect_well_formed_svg(svg, "no band");
    EXPECT_TRUE(with_class(elements(svg, "rect"), "limit-band").empty());
    EXPECT_TRUE(has_text(svg, "Deviation curve"));  // the default title
}

TEST(CurvePicture, RefusesAnUnphysicalShipAndBadObservations) {
    // B = 1.2 (exact, dimensionless): the ship's field exceeds the Earth's; no heading shows some courses.
    EXPECT_THROW((void)deviation_curve_svg(Coefficients{0, 1.2, 0, 0, 0}, {}), DomainError);
    Observation bad;
    bad.compass_course_deg = 45;
    bad.deviation_deg = std::nan("");
    EXPECT_THROW((void)deviation_curve_svg(Coefficients{}, std::vector<Observation>{bad}), InputError);
    bad.deviation_deg = 1;
    bad.compass_course_deg = 400;
    EXPECT_THROW((void)deviation_curve_svg(Coefficients{}, std::vector<Observation>{bad}), InputError);
    CurvePictureOptions opt;
    opt.limit_deg = -1;
    EXPECT_THROW((void)deviation_curve_svg(Coefficients{}, {}, opt), InputError);
}

}  // namespace curve
}  // namespace binnacle::pictest
