// binnacle/ship/adjustment_session.hpp: the adjust session file. A simulated adjustment written through the
// header and its readings reads back to the same settings, plan and readings, and replays to the same
// estimate; a hand-written file gives the values written in it; hostile files are refused with the line and
// the field.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "binnacle/core/angle.hpp"
#include "binnacle/core/error.hpp"
#include "binnacle/ship/adjustment_session.hpp"
#include "binnacle/simulation/simulated_adjuster.hpp"

namespace binnacle {
namespace {

/// An unadjusted ship (docs/model.md §2): λ 0.9, D 5°, B ≈ 12°, C ≈ −15° in H 18000 nT, Z 45000 nT.
PoissonShip3D unadjusted_ship(const EarthField& f) {
    PoissonShip3D ship;
    const double lambda = 0.9, D = deg_to_rad(5.0), A = deg_to_rad(0.3), E = deg_to_rad(-0.4);
    PoissonShip& s = ship.horizontal;
    s.a = (lambda - 1) + lambda * D;
    s.e = (lambda - 1) - lambda * D;
    s.d = lambda * (A + E);
    s.b = lambda * (E - A);
    s.c = 0.01;
    s.f = -0.02;
    s.P = lambda * f.H * deg_to_rad(12.0) - s.c * f.Z;
    s.Q = lambda * f.H * deg_to_rad(-15.0) - s.f * f.Z;
    ship.k = -0.15;
    ship.R = (s.e - ship.k) * f.Z - 0.9 * lambda * f.H;
    return ship;
}

std::string caught(const std::string& text) {
    try {
        (void)read_adjust_session(text, "s.adj");
    } catch (const InputError& e) {
        return e.what();
    }
    return "(accepted)";
}

TEST(AdjustSession, ASimulatedSessionReadsBackAndReplaysToTheSameEstimate) {
    const EarthField field{18000, 45000};
    AdjustOptions o;
    o.lambda = 0.9;
    o.sigma_deg = 0.25;
    o.prior = {0.1, -0.7, 1.3, 2.25, -0.05};
    o.limit_deg = 2.5;
    o.tolerance_deg = 0.75;
    o.z_sign = -1;
    o.spheres = SphereLine::athwartship;
    const std::vector<CardinalPoint> plan{CardinalPoint::E, CardinalPoint::N, CardinalPoint::W, CardinalPoint::S,
                                          CardinalPoint::NE, CardinalPoint::SE};
    SimulatedAdjusterOptions so;
    so.seed = 7;
    const SimulatedAdjustment sim = simulate_adjustment(unadjusted_ship(field), field, o, plan, so, true);
    ASSERT_GE(sim.steps.size(), 7u);

    std::string text = adjust_session_header(o, plan);
    for (const auto& s : sim.steps) text += s.reading.text + "\n";
    const AdjustSessionFile f = read_adjust_session(text, "s.adj");
    EXPECT_EQ(f.options.lambda, o.lambda);
    EXPECT_EQ(f.options.sigma_deg, o.sigma_deg);
    EXPECT_EQ(f.options.prior, o.prior);
    EXPECT_EQ(f.options.limit_deg, o.limit_deg);
    EXPECT_EQ(f.options.tolerance_deg, o.tolerance_deg);
    EXPECT_EQ(f.options.z_sign, -1);
    EXPECT_EQ(f.options.spheres, SphereLine::athwartship);
    EXPECT_EQ(f.plan, plan);
    ASSERT_EQ(f.readings.size(), sim.steps.size());

    AirySession replay(f.options, f.plan);
    for (const auto& r : f.readings) (void)replay.add(r);
    const AdjustReport rep = replay.report();
    EXPECT_EQ(rep.estimate.coefficients, sim.report.estimate.coefficients);
    EXPECT_EQ(rep.estimate.std_error, sim.report.estimate.std_error);
    EXPECT_EQ(rep.check_swing_needed, sim.report.check_swing_needed);
}

TEST(AdjustSession, AHandWrittenFileGivesWhatIsWrittenInIt) {
    const std::string text =
        "# binnacle adjust session 1\r\n"
        "# option plan N,E,S,W\n"
        "# option sigma 0.5\n"
        "# option hemisphere north\n"
        "\n"
        "  # a comment\n"
        "N 356.5\n"
        "E 3.5W\r\n"
        "vfi 1.18\n";
    const AdjustSessionFile f = read_adjust_session(text, "s.adj");
    EXPECT_FALSE(f.options.lambda.has_value());
    EXPECT_EQ(f.options.sigma_deg, 0.5);
    EXPECT_EQ(f.options.prior, CoefficientsDeg{});  // left out: the default
    EXPECT_EQ(f.options.limit_deg, 3.0);
    EXPECT_EQ(f.options.z_sign, 1);
    EXPECT_EQ(f.options.spheres, SphereLine::automatic);
    ASSERT_EQ(f.plan.size(), 4u);
    EXPECT_EQ(f.plan[1], CardinalPoint::E);
    ASSERT_EQ(f.readings.size(), 3u);
    EXPECT_EQ(f.readings[0].point, CardinalPoint::N);
    EXPECT_DOUBLE_EQ(f.readings[0].deviation_deg, 3.5);  // N magnetic 000, compass 356.5: 3.5° E
    EXPECT_EQ(f.readings[1].point, CardinalPoint::E);
    EXPECT_DOUBLE_EQ(f.readings[1].deviation_deg, -3.5);
    EXPECT_EQ(f.readings[2].kind, AdjustReading::Kind::vfi);
    EXPECT_DOUBLE_EQ(f.readings[2].vfi_ratio, 1.18);
}

TEST(AdjustSession, TheHeaderIsTheDocumentedText) {
    AdjustOptions o;
    o.lambda = 0.9;
    EXPECT_EQ(adjust_session_header(o, {CardinalPoint::N, CardinalPoint::E}),
              "# binnacle adjust session 1\n"
              "# One reading per line: HEADING READING [after READING] [check], or vfi RATIO (docs/adjustment.md).\n"
              "# option plan N,E\n"
              "# option lambda 0.9\n"
              "# option sigma 0.3\n"
              "# option prior 0,0,0,0,0\n"
              "# option limit 3\n"
              "# option tolerance 1\n"
              "# option hemisphere north\n");
    EXPECT_EQ(adjust_coefficients_text({0.5, -1.25, 0, 2, 1e-3}), "0.5,-1.25,0,2,0.001");
}

// Found by fuzz/fuzz_adjust_session.cpp: the header of a session with the default plan (an empty plan, as
// the reader gives for a file without a plan line, an empty file among them) wrote "# option plan " with
// nothing after it, which the reader refuses.
TEST(AdjustSession, TheHeaderOfTheDefaultPlanReadsBack) {
    AdjustOptions o;
    o.sigma_deg = 0.5;
    const std::string header = adjust_session_header(o, {});
    EXPECT_EQ(header.find("# option plan"), std::string::npos) << header;
    const AdjustSessionFile back = read_adjust_session(header + "N 356.5\n", "s.adj");
    EXPECT_TRUE(back.plan.empty());
    EXPECT_EQ(back.options.sigma_deg, 0.5);
    ASSERT_EQ(back.readings.size(), 1u);
    EXPECT_EQ(read_adjust_session(adjust_session_header(AdjustOptions{}, read_adjust_session("", "s.adj").plan), "s.adj")
                  .plan.size(),
              0u);
}

TEST(AdjustSession, HostileFilesAreRefusedWithTheLineAndTheField) {
    const std::string head = "# binnacle adjust session 1\n";
    EXPECT_EQ(caught("N 356.5\n"),
              "s.adj:1: not a binnacle adjust session (its first line must be \"# binnacle adjust session 1\")");
    EXPECT_EQ(caught(head + "# option sigma abc\n"), "s.adj:2: field 'sigma': \"abc\" is not a number");
    EXPECT_EQ(caught(head + "# option lambda nan\n"), "s.adj:2: field 'lambda': \"nan\" is not a number");
    EXPECT_EQ(caught(head + "# option colour red\n"), "s.adj:2: field 'option': unknown session option \"colour\"");
    EXPECT_EQ(caught(head + "# option hemisphere east\n"), "s.adj:2: field 'option': unknown session option \"hemisphere\"");
    EXPECT_EQ(caught(head + "# option prior 1,2,3\n"),
              "s.adj: expected five coefficients A,B,C,D,E in degrees (e.g. 0.3,-4.2,2.9,1.1,-0.2), got 3");
    const std::string plan = caught(head + "# option plan N,X\n");
    EXPECT_EQ(plan.rfind("--plan: field 'plan': ", 0), 0u) << plan;
    const std::string reading = caught(head + "\nN 356.5\nQ 12\n");
    EXPECT_EQ(reading.rfind("s.adj:4: ", 0), 0u) << reading;
    EXPECT_EQ(caught(""), "(accepted)");  // an empty file is a session with nothing in it yet
}

TEST(AdjustSession, APlanIsTheEightHeadingsOnly) {
    EXPECT_EQ(parse_adjust_plan("e,000,w,180,NE", "--plan"),
              (std::vector<CardinalPoint>{CardinalPoint::E, CardinalPoint::N, CardinalPoint::W, CardinalPoint::S,
                                          CardinalPoint::NE}));
    EXPECT_EQ(adjust_plan_text({CardinalPoint::SE, CardinalPoint::NW}), "SE,NW");
    EXPECT_THROW((void)parse_adjust_plan("N,E,,S", "--plan"), InputError);
    EXPECT_THROW((void)parse_adjust_plan("N,10", "--plan"), InputError);
}

}  // namespace
}  // namespace binnacle
