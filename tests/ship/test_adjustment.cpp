// The session's parser, its rules (all / half / estimate) and its estimate, against ships of known
// coefficients (the exact closed form of the deviation on a magnetic course is the referee's: simulator.hpp).
#include <cmath>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "binnacle/ship/adjustment.hpp"
#include "binnacle/core/angle.hpp"
#include "binnacle/core/error.hpp"
#include "binnacle/ship/simulator.hpp"

namespace binnacle {
namespace {

TEST(AdjustLine, CompassReadingAndDeviation) {
    // On magnetic north the compass reads 356.5: the north end of the card is pulled east, δ = 3.5°E.
    const AdjustReading a = parse_adjust_line("N 356.5");
    EXPECT_EQ(a.point, CardinalPoint::N);
    EXPECT_NEAR(a.deviation_deg, 3.5, 1e-12);
    const AdjustReading b = parse_adjust_line("  e   3.5W ");
    EXPECT_EQ(b.point, CardinalPoint::E);
    EXPECT_NEAR(b.deviation_deg, -3.5, 1e-12);
    EXPECT_EQ(b.text, "e 3.5W");
    const AdjustReading c = parse_adjust_line("000 003.0");  // across 0/360: δ = 0 − 3 = 3°W
    EXPECT_NEAR(c.deviation_deg, -3.0, 1e-12);
    const AdjustReading d = parse_adjust_line("315 310.0 after 314.5");
    EXPECT_EQ(d.point, CardinalPoint::NW);
    EXPECT_NEAR(d.deviation_deg, 5.0, 1e-12);
    ASSERT_TRUE(d.after_deviation_deg.has_value());
    EXPECT_NEAR(*d.after_deviation_deg, 0.5, 1e-12);
    EXPECT_TRUE(parse_adjust_line("SW 1.5E check").check_only);
    const AdjustReading v = parse_adjust_line("VFI 1.18");
    EXPECT_EQ(v.kind, AdjustReading::Kind::vfi);
    EXPECT_DOUBLE_EQ(v.vfi_ratio, 1.18);
}

TEST(AdjustLine, RefusesWhatItCannotUse) {
    for (const char* bad : {"", "NNE 356", "010 356", "N", "N 3.5X", "N 356 after", "N 356 check after 0", "N 356 extra",
                            "vfi", "vfi 0", "vfi nan", "vfi 1.2.3", "vfi 1 2", "N 90.0", "N 1e400", "S -1"}) {
        try {
            (void)parse_adjust_line(bad, "session.txt", 7);
            ADD_FAILURE() << "accepted: " << bad;
        } catch (const InputError& e) {
            EXPECT_EQ(e.source(), "session.txt") << bad;
            EXPECT_EQ(e.line(), 7) << bad;
            EXPECT_FALSE(e.field().empty()) << bad;
        }
    }
}

TEST(AdjustLine, RandomBytesNeverCrash) {
    std::mt19937_64 rng(5);
    std::uniform_int_distribution<int> len(0, 40), byte(0, 255);
    const std::string alphabet = "NESW0123456789.EWafterchkvfi -+°'\t";
    std::uniform_int_distribution<std::size_t> pick(0, alphabet.size() - 1);
    int parsed = 0;
    for (int i = 0; i < 20000; ++i) {
        std::string s;
        const int n = len(rng);
        for (int k = 0; k < n; ++k) s += (i % 2) ? static_cast<char>(byte(rng)) : alphabet[pick(rng)];
        if (i % 100 == 0) {
            // Now and then a good line with random numbers, so that the test also sees lines parse.
            s = std::string(1, "NESW"[i / 100 % 4]);
            s.append(" ").append(std::to_string(byte(rng) + 0.5));
            if (i % 200 == 0) s.append(" after ").append(std::to_string(byte(rng)));
        }
        try {
            const AdjustReading r = parse_adjust_line(s);
            ++parsed;
            EXPECT_TRUE(std::isfinite(r.deviation_deg));
        } catch (const InputError&) {
        }
    }
    EXPECT_GT(parsed, 0);
}

/// The deviation on magnetic heading p of a ship with these exact coefficients (the simulator's physics
/// with c = f = 0: PoissonShip::from_coefficients).
double deviation_of(const Coefficients& c, CardinalPoint p) {
    const EarthField field{18000, 45000};
    const PoissonShip ship = PoissonShip::from_coefficients(c, 0.9, field);
    return rad_to_deg(on_magnetic_course(ship, field, deg_to_rad(heading_deg(p))).deviation_rad);
}

TEST(AirySession, FirstOfAPairAllOppositeHalf) {
    AirySession s(AdjustOptions{});
    // N: C magnets, all.
    AdjustInstruction n = s.add(parse_adjust_line("N 356.0"));
    EXPECT_EQ(n.corrector, AdjustCorrector::c_magnets);
    EXPECT_EQ(n.removal, Removal::all);
    EXPECT_NEAR(n.remove_deg, 4.0, 1e-12);
    EXPECT_NEAR(n.bring_compass_to_deg, 0.0, 1e-9);
    EXPECT_NE(n.direction.find("red ends to starboard"), std::string::npos) << n.direction;
    ASSERT_TRUE(n.next.has_value());
    EXPECT_EQ(*n.next, CardinalPoint::E);
    // E: B magnets, all; a westerly δ on E is a negative B: red ends aft remove it.
    AdjustInstruction e = s.add(parse_adjust_line("E 3W"));
    EXPECT_EQ(e.corrector, AdjustCorrector::b_magnets);
    EXPECT_EQ(e.removal, Removal::all);
    EXPECT_NEAR(e.bring_compass_to_deg, 90.0, 1e-9);
    EXPECT_NE(e.direction.find("red ends aft"), std::string::npos) << e.direction;
    // S: half of what is seen; the compass is brought half way.
    AdjustInstruction so = s.add(parse_adjust_line("S 181.0"));
    EXPECT_EQ(so.removal, Removal::half);
    EXPECT_NEAR(so.remove_deg, -0.5, 1e-12);
    EXPECT_NEAR(so.bring_compass_to_deg, 180.5, 1e-9);
    AdjustInstruction w = s.add(parse_adjust_line("W 270.4"));
    EXPECT_EQ(w.removal, Removal::half);
    // NE: spheres, all; SE (the other sign of sin 2θ): half; SW after NE: the estimate's move.
    AdjustInstruction ne = s.add(parse_adjust_line("NE 040.0"));
    EXPECT_EQ(ne.corrector, AdjustCorrector::spheres);
    EXPECT_EQ(ne.removal, Removal::all);
    EXPECT_NE(ne.direction.find("move them in"), std::string::npos) << ne.direction;
    AdjustInstruction se = s.add(parse_adjust_line("SE 134.0"));
    EXPECT_EQ(se.removal, Removal::half);
    EXPECT_FALSE(se.next.has_value());
    AdjustInstruction sw = s.add(parse_adjust_line("SW 225.2"));
    EXPECT_EQ(sw.removal, Removal::estimate);
    AdjustInstruction chk = s.add(parse_adjust_line("N 0.5 check"));
    EXPECT_EQ(chk.removal, Removal::check);
    EXPECT_EQ(chk.corrector, AdjustCorrector::none);
    EXPECT_EQ(s.steps().size(), 8u);
}

TEST(AirySession, ReadingsOfAKnownShipGiveItsCoefficients) {
    // Readings only (checks), on the eight headings of a ship whose coefficients are known: the estimate is
    // the ship's, to the rounding of the readings, and every coefficient is determined.
    const Coefficients truth = from_degrees({0.7, -12.0, 15.0, 5.0, -0.6});
    AdjustOptions o01;
    o01.sigma_deg = 0.01;
    AirySession s(o01);
    for (int k = 0; k < 8; ++k) {
        const auto p = static_cast<CardinalPoint>(k);
        AdjustReading r;
        r.point = p;
        r.deviation_deg = deviation_of(truth, p);
        r.check_only = true;
        s.add(r);
    }
    const AdjustEstimate e = s.estimate();
    const CoefficientsDeg t = to_degrees(truth);
    EXPECT_NEAR(e.coefficients.A, t.A, 1e-4);
    EXPECT_NEAR(e.coefficients.B, t.B, 1e-4);
    EXPECT_NEAR(e.coefficients.C, t.C, 1e-4);
    EXPECT_NEAR(e.coefficients.D, t.D, 1e-4);
    EXPECT_NEAR(e.coefficients.E, t.E, 1e-4);
    for (bool d : e.determined) EXPECT_TRUE(d);
    EXPECT_LT(e.chi2, 1e-3);
}

TEST(AirySession, BeforeAnyReadingTheEstimateIsThePrior) {
    AdjustOptions o;
    o.prior = {0.2, 3, -2, 4, 0.1};
    const AdjustEstimate e = AirySession(o).estimate();
    EXPECT_NEAR(e.coefficients.B, 3, 1e-9);
    EXPECT_NEAR(e.std_error.B, 20, 1e-6);
    for (bool d : e.determined) EXPECT_FALSE(d);
    const AdjustReport r = AirySession(o).report();
    EXPECT_TRUE(r.check_swing_needed);
    EXPECT_GE(r.reasons.size(), 4u);
}

TEST(AirySession, VfiNeedsLambdaAndSaysWhichWay) {
    AirySession no_lambda{AdjustOptions{}};
    EXPECT_THROW(no_lambda.add(parse_adjust_line("vfi 1.2")), InputError);
    EXPECT_TRUE(no_lambda.steps().empty());
    AdjustOptions o;
    o.lambda = 0.9;
    AirySession s(o);
    const AdjustInstruction i = s.add(parse_adjust_line("vfi 1.2"));
    EXPECT_EQ(i.corrector, AdjustCorrector::heeling_magnet);
    EXPECT_NEAR(i.vfi_target_ratio, 0.9, 1e-9);  // D = 0 in the prior: λ(1 − D) = λ
    // Too much downward force north of the magnetic equator: a field upward, the red end up.
    EXPECT_EQ(i.direction.rfind("heeling magnet red end up", 0), 0u) << i.direction;
    EXPECT_FALSE(i.warnings.empty());
    o.z_sign = -1;
    AirySession south(o);
    EXPECT_EQ(south.add(parse_adjust_line("vfi 1.2")).direction.rfind("heeling magnet red end down", 0), 0u);
}

TEST(AirySession, RefusesBadOptions) {
    AdjustOptions o;
    o.sigma_deg = 0;
    EXPECT_THROW(AirySession{o}, InputError);
    o.sigma_deg = NAN;
    EXPECT_THROW(AirySession{o}, InputError);
    o = AdjustOptions{};
    o.lambda = 3;
    EXPECT_THROW(AirySession{o}, InputError);
    o = {};
    o.prior_sd.B = 0;
    EXPECT_THROW(AirySession{o}, InputError);
}

}  // namespace
}  // namespace binnacle
