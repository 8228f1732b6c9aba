// actualize(): the exact single-course solution, refereed by the Poisson simulator.
//
// The table is the ORIGINAL ship's exact coefficients (PoissonShip::coefficients, the definitions of
// docs/model.md §2) and λ = 1 + (a + e)/2. The permanent magnetism then drifts (P, Q change); the DRIFTED
// ship is steadied on a compass course by the simulator (on_compass_course: Poisson's equations, bisection),
// which gives δ and H_k/H. actualize() must return the drifted ship's exact B and C; moving the correctors by
// ΔB·λH, ΔC·λH must give back a ship whose deviation, swung again by the simulator, is the original's; and
// the readings it predicts for the heading held (target, after_B) must be what the simulator shows for the
// corrected ships on that magnetic course. Nothing here re-types eqs. (3), (6) or (8).
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "binnacle/core/angle.hpp"
#include "binnacle/core/error.hpp"
#include "binnacle/ship/simulator.hpp"
#include "binnacle/single_course/single_course.hpp"

namespace {

using binnacle::CompassTable;
using binnacle::deg_to_rad;
using binnacle::EarthField;
using binnacle::PoissonShip;
using binnacle::rad_to_deg;
using binnacle::SingleCourseObservation;
using binnacle::SingleCourseSolution;

constexpr double kInf = std::numeric_limits<double>::infinity();

/// a − b in degrees, reduced to (−180, 180].
double deg_diff(double a, double b) { return binnacle::wrap_180(a - b); }

/// One random case: a ship, its field, a drift of its permanent magnetism, a compass course.
struct Case {
    PoissonShip ship;     ///< the original ship: its coefficients are the table
    PoissonShip drifted;  ///< P and Q changed
    EarthField field;
    double kk_deg = 0;
};

/// P (or Q) that gives the semicircular coefficient `coef_deg` for this ship: B = (P + cZ)/(λH).
double permanent_for(double coef_deg, double soft_vertical, const PoissonShip& s, const EarthField& f) {
    return deg_to_rad(coef_deg) * s.lambda() * f.H - soft_vertical * f.Z;
}

Case random_case(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> soft(-0.1, 0.1), semi(-20.0, 20.0), drift(-10.0, 10.0),
        H(10000.0, 35000.0), Z(-60000.0, 60000.0), course(0.0, 360.0);
    Case k;
    PoissonShip& s = k.ship;
    s.a = soft(rng), s.b = soft(rng), s.c = soft(rng), s.d = soft(rng), s.e = soft(rng), s.f = soft(rng);
    k.field = {H(rng), Z(rng)};
    s.P = permanent_for(semi(rng), s.c, s, k.field);
    s.Q = permanent_for(semi(rng), s.f, s, k.field);
    k.drifted = s;
    k.drifted.P += deg_to_rad(drift(rng)) * s.lambda() * k.field.H;  // B moves by up to ±10°
    k.drifted.Q += deg_to_rad(drift(rng)) * s.lambda() * k.field.H;  // C likewise
    k.kk_deg = course(rng);
    return k;
}

/// The checks of one case; `where` names it in failure messages. Returns false when the simulator cannot
/// steady one of the ships on a needed compass course (a compass that is not one-to-one): the case is
/// then not usable and the caller draws another.
bool check_case(const Case& k, const std::string& where) {
    const CompassTable table{k.ship.coefficients(k.field), k.ship.lambda()};
    const binnacle::Coefficients now = k.drifted.coefficients(k.field);  // the drifted ship's exact B, C

    binnacle::SimulatedHeading obs_sim;
    std::vector<double> original_dev;
    try {
        obs_sim = binnacle::on_compass_course(k.drifted, k.field, deg_to_rad(k.kk_deg));
        for (int i = 0; i < 36; ++i)
            original_dev.push_back(binnacle::on_compass_course(k.ship, k.field, deg_to_rad(10.0 * i)).deviation_rad);
    } catch (const binnacle::DomainError&) {
        return false;
    }
    const SingleCourseObservation obs{k.kk_deg, rad_to_deg(obs_sim.deviation_rad), obs_sim.hk_ratio};
    SCOPED_TRACE(where + ": KK " + std::to_string(k.kk_deg) + ", δ " + std::to_string(obs.deviation_deg) +
                 ", H_k/H " + std::to_string(obs.hk_ratio));

    const SingleCourseSolution s = binnacle::actualize(table, obs);

    // B and C are the drifted ship's, ΔB and ΔC bring them back to the original's.
    EXPECT_NEAR(s.B, now.B, 1e-9);
    EXPECT_NEAR(s.C, now.C, 1e-9);
    EXPECT_NEAR(s.dB, table.coefficients.B - now.B, 1e-9);
    EXPECT_NEAR(s.dC, table.coefficients.C - now.C, 1e-9);
    // A, D, E kept from the table; B, C the restored ones.
    EXPECT_EQ(s.present.A, table.coefficients.A);
    EXPECT_EQ(s.present.D, table.coefficients.D);
    EXPECT_EQ(s.present.E, table.coefficients.E);
    EXPECT_EQ(s.present.B, s.B);
    EXPECT_EQ(s.present.C, s.C);
    // Eqs. (2) and (5) with the ship's exact B, C: Δ₁ = B sin KK + C cos KK, Δ₂ = B cos KK − C sin KK.
    const double K = deg_to_rad(k.kk_deg);
    EXPECT_NEAR(s.delta1, now.B * std::sin(K) + now.C * std::cos(K), 1e-9);
    EXPECT_NEAR(s.delta2, now.B * std::cos(K) - now.C * std::sin(K), 1e-9);
    // The bare solution in radians, without checks: the same.
    const binnacle::RestoredBC bare =
        binnacle::restore_b_c(table.coefficients, table.lambda, K, obs_sim.deviation_rad, obs_sim.hk_ratio);
    EXPECT_NEAR(bare.B, now.B, 1e-9);
    EXPECT_NEAR(bare.C, now.C, 1e-9);
    EXPECT_NEAR(bare.delta1, s.delta1, 1e-12);
    EXPECT_NEAR(bare.delta2, s.delta2, 1e-12);
    // The heading held and the observation as given.
    const double theta_deg = rad_to_deg(obs_sim.magnetic_course_rad);
    EXPECT_NEAR(deg_diff(s.magnetic_course_deg, theta_deg), 0.0, 1e-9);
    EXPECT_GE(s.magnetic_course_deg, 0.0);
    EXPECT_LT(s.magnetic_course_deg, 360.0);
    EXPECT_EQ(s.now.compass_reading_deg, obs.compass_course_deg);
    EXPECT_EQ(s.now.deviation_deg, obs.deviation_deg);
    EXPECT_EQ(s.now.hk_ratio, obs.hk_ratio);

    // Move the correctors on the drifted ship: the corrector field at the compass is ΔP = ΔB·λH, ΔQ = ΔC·λH.
    PoissonShip corrected = k.drifted;
    corrected.P += s.dB * k.drifted.lambda() * k.field.H;
    corrected.Q += s.dC * k.drifted.lambda() * k.field.H;
    PoissonShip b_only = k.drifted;
    b_only.P = corrected.P;

    double worst = 0;
    try {
        for (int i = 0; i < 36; ++i) {
            const double dev = binnacle::on_compass_course(corrected, k.field, deg_to_rad(10.0 * i)).deviation_rad;
            worst = std::max(worst, std::fabs(rad_to_deg(binnacle::wrap_pi(dev - original_dev[i]))));
        }
    } catch (const binnacle::DomainError& e) {
        ADD_FAILURE() << "the corrected ship cannot be swung: " << e.what();
        return true;
    }
    EXPECT_LE(worst, 1e-9) << "corrected ship's deviation differs from the original's by " << worst << "°";

    // On the heading held (magnetic course θ = KK + δ) the corrected ship shows the target reading.
    const auto tgt = binnacle::on_magnetic_course(corrected, k.field, obs_sim.magnetic_course_rad);
    EXPECT_NEAR(deg_diff(s.target.compass_reading_deg, rad_to_deg(tgt.compass_course_rad)), 0.0, 1e-9);
    EXPECT_NEAR(s.target.deviation_deg, rad_to_deg(tgt.deviation_rad), 1e-9);
    EXPECT_NEAR(s.target.hk_ratio, tgt.hk_ratio, 1e-9);
    EXPECT_GE(s.target.compass_reading_deg, 0.0);
    EXPECT_LT(s.target.compass_reading_deg, 360.0);
    // After the B magnets alone: the ship corrected in P only.
    const auto aft = binnacle::on_magnetic_course(b_only, k.field, obs_sim.magnetic_course_rad);
    EXPECT_NEAR(deg_diff(s.after_B.compass_reading_deg, rad_to_deg(aft.compass_course_rad)), 0.0, 1e-9);
    EXPECT_NEAR(s.after_B.deviation_deg, rad_to_deg(aft.deviation_rad), 1e-9);
    EXPECT_NEAR(s.after_B.hk_ratio, aft.hk_ratio, 1e-9);
    return true;
}

TEST(ActualizeExact, RandomShipsAndDriftsRestoreTheTable) {
    std::mt19937_64 rng(20240917);
    int used = 0, refused = 0;
    while (used < 500) {
        const Case k = random_case(rng);
        if (check_case(k, "case " + std::to_string(used))) ++used;
        else ++refused;
        ASSERT_LT(refused, 250) << "the simulator refuses too many random ships: the generator is wrong";
        if (::testing::Test::HasFailure()) break;  // one failing case is enough to read
    }
    EXPECT_EQ(used, 500);
    RecordProperty("refused_cases", refused);
}

TEST(ActualizeExact, EdgeCourses) {
    Case k;
    k.ship = {-0.055, 0.004, 0.010, 0.012, -0.095, -0.006, -200, -100};  // examples/ship.json
    k.field = {17500, 46000};
    k.drifted = k.ship;
    k.drifted.P += 1130;  // B about +4°
    k.drifted.Q -= 848;   // C about −3°
    for (double kk : {0.0, 90.0, 180.0, 270.0, 359.999, 1e-9, 45.0, 135.0, 225.0, 315.0}) {
        k.kk_deg = kk;
        EXPECT_TRUE(check_case(k, "edge course " + std::to_string(kk)));
    }
}

TEST(ActualizeExact, LargeShipsWithLargeDriftOnEveryTenDegrees) {
    // A ship at the edge of the generator's range (B 20°, C −20°, D, E from soft iron ±0.1) and a drift of
    // +10°, −10°, in a weak H and a strong Z: still exact.
    Case k;
    k.field = {10000, -60000};
    k.ship = {0.1, -0.1, 0.1, 0.1, -0.1, -0.1, 0, 0};
    k.ship.P = permanent_for(20, k.ship.c, k.ship, k.field);
    k.ship.Q = permanent_for(-20, k.ship.f, k.ship, k.field);
    k.drifted = k.ship;
    k.drifted.P += deg_to_rad(10) * k.ship.lambda() * k.field.H;
    k.drifted.Q -= deg_to_rad(10) * k.ship.lambda() * k.field.H;
    for (int i = 0; i < 36; ++i) {
        k.kk_deg = 10.0 * i + 5.0;
        EXPECT_TRUE(check_case(k, "large ship"));
    }
}

TEST(ActualizeExact, NoDriftGivesNoCorrectionAndTheObservedHeading) {
    // The original ship observed: ΔB = ΔC = 0, the target is the heading as observed, and after_B too.
    const PoissonShip ship{-0.055, 0.004, 0.010, 0.012, -0.095, -0.006, -200, -100};
    const EarthField field{17500, 46000};
    const CompassTable table{ship.coefficients(field), ship.lambda()};
    for (int kk = 0; kk < 360; kk += 15) {
        const auto h = binnacle::on_compass_course(ship, field, deg_to_rad(kk));
        const auto s = binnacle::actualize(table, {double(kk), rad_to_deg(h.deviation_rad), h.hk_ratio});
        EXPECT_NEAR(s.dB, 0.0, 1e-12) << kk;
        EXPECT_NEAR(s.dC, 0.0, 1e-12) << kk;
        EXPECT_NEAR(deg_diff(s.target.compass_reading_deg, kk), 0.0, 1e-9) << kk;
        EXPECT_NEAR(s.target.deviation_deg, rad_to_deg(h.deviation_rad), 1e-9) << kk;
        EXPECT_NEAR(s.target.hk_ratio, h.hk_ratio, 1e-12) << kk;
        EXPECT_NEAR(deg_diff(s.after_B.compass_reading_deg, kk), 0.0, 1e-9) << kk;
    }
}

TEST(ActualizeExact, HandComputedIdealCompass) {
    // Ideal compass (A..E = 0, λ = 1) and a ship with B only: sin δ = B sin KK, H_k/H = cos δ + B cos KK
    // (eqs. (1), (4) with A = C = D = E = 0). By hand for B = 0.05, KK = 090°: δ = asin(0.05) =
    // 2.8659839825988622°, H_k/H = cos δ = 0.99874921777190895. Then actualize must find B = 0.05, C = 0,
    // ΔB = −0.05, and the target (B back to 0) is compass reading 092.8659839825988°, δ 0, H_k/H 1.
    const CompassTable ideal{{}, 1.0};
    const auto s = binnacle::actualize(ideal, {90.0, 2.8659839825988622, 0.99874921777190895});
    EXPECT_NEAR(s.B, 0.05, 1e-13);
    EXPECT_NEAR(s.C, 0.0, 1e-13);
    EXPECT_NEAR(s.dB, -0.05, 1e-13);
    EXPECT_NEAR(s.magnetic_course_deg, 92.8659839825988622, 1e-12);
    EXPECT_NEAR(s.target.compass_reading_deg, 92.8659839825988622, 1e-12);
    EXPECT_NEAR(s.target.deviation_deg, 0.0, 1e-12);
    EXPECT_NEAR(s.target.hk_ratio, 1.0, 1e-13);
    // after_B: B back to 0 and C as found (0): the same.
    EXPECT_NEAR(s.after_B.compass_reading_deg, 92.8659839825988622, 1e-12);
}

// ---------------------------------------------------------------------------------------------------------
// Hostile input: InputError, never a silent NaN.

class ActualizeHostile : public ::testing::Test {
protected:
    CompassTable table{{0.004, 0.016, -0.02, 0.02, 0.006}, 0.925};
    SingleCourseObservation obs{45.0, 2.9, 0.951};
};

TEST_F(ActualizeHostile, ValidInputIsAccepted) { EXPECT_NO_THROW((void)binnacle::actualize(table, obs)); }

TEST_F(ActualizeHostile, BadLambda) {
    for (double l : {0.0, -1.0, -1e-300, std::nan(""), kInf, -kInf}) {
        CompassTable t = table;
        t.lambda = l;
        EXPECT_THROW((void)binnacle::actualize(t, obs), binnacle::InputError) << "λ = " << l;
    }
}

TEST_F(ActualizeHostile, BadHkRatio) {
    for (double r : {0.0, -0.951, std::nan(""), kInf}) {
        SingleCourseObservation o = obs;
        o.hk_ratio = r;
        EXPECT_THROW((void)binnacle::actualize(table, o), binnacle::InputError) << "H_k/H = " << r;
    }
}

TEST_F(ActualizeHostile, BadDeviation) {
    for (double d : {std::nan(""), kInf, -kInf}) {
        SingleCourseObservation o = obs;
        o.deviation_deg = d;
        EXPECT_THROW((void)binnacle::actualize(table, o), binnacle::InputError) << "δ = " << d;
    }
}

TEST_F(ActualizeHostile, BadCourse) {
    for (double k : {-1.0, -1e-12, 360.0, 360.5, 720.0, std::nan(""), kInf}) {
        SingleCourseObservation o = obs;
        o.compass_course_deg = k;
        EXPECT_THROW((void)binnacle::actualize(table, o), binnacle::InputError) << "KK = " << k;
    }
}

TEST_F(ActualizeHostile, NonFiniteTableCoefficients) {
    for (int i = 0; i < 5; ++i) {
        CompassTable t = table;
        double* c[] = {&t.coefficients.A, &t.coefficients.B, &t.coefficients.C, &t.coefficients.D, &t.coefficients.E};
        *c[i] = std::nan("");
        EXPECT_THROW((void)binnacle::actualize(t, obs), binnacle::InputError) << "coefficient " << i;
    }
}

}  // namespace
