// The accuracy picture (the seed's Fig. 1): the plotted m_ΔB, m_ΔC at 000° and 090° against the seed's
// eqs. (16)/(17) written out here, with H_k/H of a non-ideal ship from the Poisson simulator.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "binnacle/core/error.hpp"
#include "binnacle/render/pictures.hpp"
#include "binnacle/ship/simulator.hpp"
#include "svg_test_util.hpp"

namespace binnacle::pictest {
// This file's helpers in a namespace of its own: the unity build compiles it with the suite's others.
namespace accuracy {

constexpr double rad = 180.0 / 3.14159265358979323846;

/// The plotted value of `series` at compass course kk (from the samples), checking its pixel position.
double plotted(const std::string& svg, const std::string& series, double kk) {
    const Frame f = frame(svg, "accuracy");
    for (const auto& s : with_class(elements(svg, "circle"), "accuracy-sample"))
        if (s.at("data-series") == series && s.num("data-compass-course") == kk) {
            const double v = s.num("data-value");
            EXPECT_NEAR(s.num("cx"), f.px(kk), 0.006);
            EXPECT_NEAR(s.num("cy"), f.py(v), 0.006);
            return v;
        }
    ADD_FAILURE() << "no sample of " << series << " at " << kk;
    return std::nan("");
}

TEST(AccuracyPicture, IdealCompassIsTheSeedsFigure1) {
    ActualizeErrors e;  // m_δ 0.5°, 1 % each: the seed's Fig. 1
    const std::string svg = accuracy_svg(CompassTable{}, e);
    expect_well_formed_svg(svg, "accuracy ideal");
    EXPECT_TRUE(has_text_containing(svg, "Fig. 1"));
    EXPECT_TRUE(has_text(svg, "compass course KK, degrees"));
    EXPECT_TRUE(has_text(svg, "standard error, degrees"));
    EXPECT_TRUE(has_text_containing(svg, "m\u03b4 0.5\u00b0, mHk 1 %, mH 1 %, m\u03bb 1 %"));
    // Eq. (17) = eq. (16) here (H_k = H, λ = 1): at 000° m_ΔB = √(m_Hk² + m_H² + m_λ²), m_ΔC = m_δ; at 090° swapped.
    const double bracket = std::sqrt(3.0) * 0.01 * rad;  // 0.992°
    for (const char* s : {"m_dB", "m_dB_eq16"}) {
        EXPECT_NEAR(plotted(svg, s, 0), bracket, 1e-9) << s;
        EXPECT_NEAR(plotted(svg, s, 90), 0.5, 1e-9) << s;
        EXPECT_NEAR(plotted(svg, s, 180), bracket, 1e-9) << s;
    }
    for (const char* s : {"m_dC", "m_dC_eq16"}) {
        EXPECT_NEAR(plotted(svg, s, 0), 0.5, 1e-9) << s;
        EXPECT_NEAR(plotted(svg, s, 90), bracket, 1e-9) << s;
    }
    // At 045° both are √((0.5² + 0.992²)/2) (sin² = cos² = ½).
    EXPECT_NEAR(plotted(svg, "m_dB", 45), std::sqrt((0.25 + bracket * bracket) / 2), 1e-9);
    // The best courses are marked; for B alone the best is where sin KK = ±1 (m_δ < bracket).
    const auto best = with_class(elements(svg, "g"), "best-course");
    ASSERT_EQ(best.size(), 3u);
    for (const auto& b : best)
        if (b.at("data-kind") == "B") {
            const double kk = b.num("data-compass-course");
            EXPECT_NEAR(std::fabs(std::sin(kk / rad)), 1.0, 1e-6) << kk;
            EXPECT_NEAR(b.num("data-value"), 0.5, 1e-6);
        }
    EXPECT_TRUE(has_text_containing(svg, "B alone: "));
    EXPECT_TRUE(with_class(elements(svg, "g"), "observed-course").empty());
}

TEST(AccuracyPicture, ShipTableAgainstEquation16) {
    PoissonShip ship;
    ship.a = -0.08, ship.e = -0.12, ship.d = 0.01, ship.P = 500, ship.Q = -300;
    const EarthField field{17500, 46000};
    const CompassTable t{ship.coefficients(field), ship.lambda()};
    ActualizeErrors e;
    e.m_delta_deg = 0.3, e.m_hk = 0.02, e.m_h = 0.005, e.m_lambda = 0.01;
    AccuracyPictureOptions opt;
    opt.observed_course_deg = 45;
    const std::string svg = accuracy_svg(t, e, opt);
    expect_well_formed_svg(svg, "accuracy ship");
    const double eps2 = 0.02 * 0.02 + 0.005 * 0.005 + 0.01 * 0.01;
    for (double kk : {0.0, 90.0}) {
        // Eq. (16): bracket = m_Hk²/(λ²H²) + H_k² m_H²/(λ²H⁴) + H_k² m_λ²/(λ⁴H²) = (H_k/λH)²(ε_k² + ε_H² + ε_λ²)
        // with relative errors ε; H_k/H on this course from the simulator.
        const double h = on_compass_course(ship, field, kk / rad).hk_ratio / ship.lambda();
        const double s2 = std::pow(std::sin(kk / rad), 2), c2 = std::pow(std::cos(kk / rad), 2);
        const double md = 0.3 / rad;
        const double mB = std::sqrt(md * md * s2 + h * h * eps2 * c2) * rad;
        const double mC = std::sqrt(md * md * c2 + h * h * eps2 * s2) * rad;
        EXPECT_NEAR(plotted(svg, "m_dB_eq16", kk), mB, 1e-9) << kk;
        EXPECT_NEAR(plotted(svg, "m_dC_eq16", kk), mC, 1e-9) << kk;
    }
    EXPECT_NEAR(plotted(svg, "m_dB_eq16", 90), 0.3, 1e-9);  // m_ΔB on east = m_δ
    EXPECT_NEAR(plotted(svg, "m_dC_eq16", 0), 0.3, 1e-9);   // m_ΔC on north = m_δ
    // The general form differs from eq. (16) only through δ ≠ 0 and H_k ≠ λH: a few per cent here.
    for (double kk : {0.0, 90.0, 225.0})
        EXPECT_NEAR(plotted(svg, "m_dB", kk), plotted(svg, "m_dB_eq16", kk), 0.1 * plotted(svg, "m_dB_eq16", kk));
    const auto obs = with_class(elements(svg, "g"), "observed-course");
    ASSERT_EQ(obs.size(), 1u);
    EXPECT_DOUBLE_EQ(obs[0].num("data-compass-course"), 45);
    EXPECT_NEAR(obs[0].num("data-m-db"), plotted(svg, "m_dB", 45), 1e-12);
    EXPECT_TRUE(has_text_containing(svg, "observed 045.0\u00b0"));
    EXPECT_TRUE(has_text_containing(svg, "m\u03b4 0.3\u00b0, mHk 2 %, mH 0.5 %, m\u03bb 1 %"));
}

TEST(AccuracyPicture, RefusesBadInput) {
    ActualizeErrors e;
    e.m_delta_deg = std::nan("");
    EXPECT_THROW((void)accuracy_svg(CompassTable{}, e), InputError);
    AccuracyPictureOptions opt;
    opt.observed_course_deg = 361;
    EXPECT_THROW((void)accuracy_svg(CompassTable{}, ActualizeErrors{}, opt), InputError);
}

}  // namespace accuracy
}  // namespace binnacle::pictest
