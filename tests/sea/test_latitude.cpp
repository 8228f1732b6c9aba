// The permanent/induced split, the predictions, the Flinders bar and the one-place bracket, refereed by the
// Poisson simulator in the WMM2025 field at real ports.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "binnacle/core/angle.hpp"
#include "binnacle/core/error.hpp"
#include "binnacle/core/model.hpp"
#include "binnacle/core/table.hpp"
#include "latitude_fixture.hpp"
#include "random_ship.hpp"

namespace {

using namespace binnacle;
using namespace binnacle::lattest;

TEST(LatitudeFields, PortsHaveTheExpectedMagneticLatitude) {
    const EarthField g = field_at(gdansk), c = field_at(cape_town), s = field_at(singapore);
    EXPECT_GT(g.Z, 40000);                 // north magnetic latitude, steep dip
    EXPECT_LT(c.Z, -15000);                // south magnetic latitude
    EXPECT_LT(c.H, 12000);                 // the South Atlantic anomaly
    EXPECT_LT(std::fabs(s.Z) / s.H, 0.5);  // near the magnetic equator
}

TEST(LatitudeSplit, RecoversPoissonShipFromTwoPorts) {
    const PoissonShip ship = typical_ship();
    const auto s = split_permanent_induced(
        {observed(ship, field_at(gdansk)), observed(ship, field_at(cape_town))}, ship.lambda());
    EXPECT_NEAR(s.P, ship.P, 1e-9);
    EXPECT_NEAR(s.Q, ship.Q, 1e-9);
    EXPECT_NEAR(s.c, ship.c, 1e-9);
    EXPECT_NEAR(s.f, ship.f, 1e-9);
    EXPECT_EQ(s.method, SplitMethod::least_squares);
    EXPECT_EQ(s.places, 2u);
    EXPECT_EQ(s.error_source, SplitErrorSource::none);
    EXPECT_FALSE(s.std_errors.has_value());
    EXPECT_GT(s.z_separation, 3.0);
    EXPECT_TRUE(s.warnings.empty());
    ASSERT_EQ(s.residual_B.size(), 2u);
    EXPECT_NEAR(s.residual_B[0], 0.0, 1e-15);
}

TEST(LatitudeSplit, ThreeExactPortsGiveZeroScatter) {
    const PoissonShip ship = typical_ship();
    const auto s =
        split_permanent_induced({observed(ship, field_at(gdansk)), observed(ship, field_at(cape_town)),
                                 observed(ship, field_at(halifax))},
                                ship.lambda());
    EXPECT_NEAR(s.P, ship.P, 1e-9);
    EXPECT_NEAR(s.c, ship.c, 1e-9);
    EXPECT_NEAR(s.Q, ship.Q, 1e-9);
    EXPECT_NEAR(s.f, ship.f, 1e-9);
    EXPECT_EQ(s.error_source, SplitErrorSource::scatter);
    ASSERT_TRUE(s.std_errors.has_value());
    EXPECT_LT(s.std_errors->c, 1e-12);
    EXPECT_LT(s.std_errors->P, 1e-8);
}

TEST(LatitudeSplit, RandomShipsAndFields) {
    std::mt19937_64 rng(20260301);
    std::uniform_real_distribution<double> uh(8000.0, 40000.0), uz(-60000.0, 60000.0);
    for (int trial = 0; trial < 300; ++trial) {
        const auto sc = binnacle::testing::random_scenario(rng, 0.12, 15.0);
        EarthField f1 = sc.field;
        EarthField f2{uh(rng), uz(rng)};
        if (std::fabs(f1.Z - f2.Z) < 0.5 * (f1.H + f2.H))
            f2.Z = f1.Z + (f1.Z > 0 ? -1.0 : 1.0) * (f1.H + f2.H);
        const auto s =
            split_permanent_induced({observed(sc.ship, f1), observed(sc.ship, f2)}, sc.ship.lambda());
        const double scale = std::fabs(sc.ship.lambda()) * (f1.H + f2.H);
        EXPECT_NEAR(s.P, sc.ship.P, 1e-12 * scale + 1e-9) << trial;
        EXPECT_NEAR(s.Q, sc.ship.Q, 1e-12 * scale + 1e-9) << trial;
        EXPECT_NEAR(s.c, sc.ship.c, 1e-12) << trial;
        EXPECT_NEAR(s.f, sc.ship.f, 1e-12) << trial;
    }
}

TEST(LatitudePredict, TableAtAThirdPortIsTheSimulatorsOwn) {
    const PoissonShip ship = typical_ship();
    const EarthField g = field_at(gdansk), c = field_at(cape_town);
    const auto s = split_permanent_induced({observed(ship, g), observed(ship, c)}, ship.lambda());
    const CompassTable present = table_at(ship, g);
    for (const GeoPosition& where : {singapore, rio, halifax}) {
        const EarthField f = field_at(where);
        const Coefficients predicted = predict_coefficients(present, s, f);
        const Coefficients truth = ship.coefficients(f);
        EXPECT_NEAR(predicted.A, truth.A, 1e-15);
        EXPECT_NEAR(predicted.B, truth.B, 1e-12);
        EXPECT_NEAR(predicted.C, truth.C, 1e-12);
        EXPECT_NEAR(predicted.D, truth.D, 1e-15);
        EXPECT_NEAR(predicted.E, truth.E, 1e-15);
        // The table there against the simulator's physics (the referee): δ on each compass course.
        const auto rows = deviation_table(predicted, 15.0);
        ASSERT_EQ(rows.size(), 24u);
        for (const auto& r : rows) {
            const auto h = on_compass_course(ship, f, deg_to_rad(r.compass_course_deg));
            EXPECT_NEAR(r.deviation_deg, rad_to_deg(h.deviation_rad), 1e-8) << r.compass_course_deg;
        }
        const auto big = largest_deviation(predicted);
        EXPECT_NEAR(big.deviation_deg, largest_deviation(truth).deviation_deg, 1e-9);
    }
}

TEST(LatitudePredict, StandardErrorFormula) {
    PermanentInducedSplit s;
    s.lambda = 0.9;
    s.P = 300;
    s.c = -0.02;
    s.Q = 10;
    s.f = 0.001;
    s.std_errors = SplitStdErrors{40.0, 0.002, -0.05, 30.0, 0.001, 0.01};
    const EarthField f{20000, 30000};
    const auto p = predict_semicircular(s, f);
    EXPECT_NEAR(p.B, (300 - 0.02 * 30000) / (0.9 * 20000), 1e-15);
    EXPECT_NEAR(p.induced_B, -0.02 * 30000 / (0.9 * 20000), 1e-15);
    ASSERT_TRUE(p.B_se && p.C_se);
    EXPECT_NEAR(*p.B_se, std::sqrt(1600 + 9e8 * 4e-6 + 2 * 30000 * -0.05) / 18000, 1e-15);
    EXPECT_NEAR(*p.C_se, std::sqrt(900 + 9e8 * 1e-6 + 2 * 30000 * 0.01) / 18000, 1e-15);
}

TEST(LatitudePredict, RefusesAnotherLambda) {
    const PoissonShip ship = typical_ship();
    const EarthField g = field_at(gdansk);
    const auto s =
        split_permanent_induced({observed(ship, g), observed(ship, field_at(cape_town))}, ship.lambda());
    CompassTable t = table_at(ship, g);
    t.lambda += 0.01;
    EXPECT_THROW(predict_coefficients(t, s, g), InputError);
    EXPECT_THROW(predict_semicircular(s, EarthField{0.0, 1000.0}), InputError);
    EXPECT_THROW(predict_semicircular(s, EarthField{20000.0, NAN}), InputError);
}

// A vertical soft-iron rod, poles at its ends (Gilbert's model): in the Earth's Z (down positive) the rod is
// magnetised downward, so its lower end is a north-seeking (+) pole and its top a south-seeking (−) pole.
// The field of a pole m at r0 is m (r − r0)/|r − r0|³. The compass is at the origin, the rod's top level with
// it a little below (z down), at x = ±d (forward positive).
double rod_x_field_per_Z(double x_rod) {
    const double Z = 1.0, m = Z;  // pole strength proportional to the inducing Z
    const double top[3] = {x_rod, 0.0, 0.05}, bottom[3] = {x_rod, 0.0, 1.5};
    auto bx = [](double strength, const double r0[3]) {
        const double rx = -r0[0], ry = -r0[1], rz = -r0[2];
        const double r = std::sqrt(rx * rx + ry * ry + rz * rz);
        return strength * rx / (r * r * r);
    };
    return bx(-m, top) + bx(+m, bottom);
}

TEST(FlindersBar, SignConventionFromThePhysicsOfARod) {
    // A rod forward of the compass pulls the north-seeking end forward: X' grows with Z, c > 0.
    EXPECT_GT(rod_x_field_per_Z(+1.0), 0.0);
    EXPECT_LT(rod_x_field_per_Z(-1.0), 0.0);
    // So c > 0 (effective iron forward) asks for bar aft, c < 0 for bar forward.
    const EarthField g = field_at(gdansk), c = field_at(cape_town);
    for (double cc : {+0.03, -0.03}) {
        PoissonShip ship = typical_ship();
        ship.c = cc;
        const auto s = split_permanent_induced({observed(ship, g), observed(ship, c)}, ship.lambda());
        const auto a = flinders_bar_advice(s, g, c, "Cape Town");
        EXPECT_EQ(a.side, cc > 0 ? BarSide::aft : BarSide::forward);
        EXPECT_NEAR(a.c_change, -cc, 1e-12);
        EXPECT_NEAR(a.B_change_here, -cc * g.Z / (ship.lambda() * g.H), 1e-12);
        ASSERT_TRUE(a.B_change_there.has_value());
        EXPECT_NEAR(*a.B_change_there, -cc * c.Z / (ship.lambda() * c.H), 1e-12);
        EXPECT_NE(a.advice.find(cc > 0 ? "aft of the compass" : "forward of the compass"), std::string::npos)
            << a.advice;
        EXPECT_NE(a.advice.find("Cape Town"), std::string::npos) << a.advice;
        // A rod placed where the advice says has the sign of the wanted change.
        EXPECT_GT(rod_x_field_per_Z(a.side == BarSide::forward ? 1.0 : -1.0) * a.c_change, 0.0);
        // Applying the change (and re-correcting B here with magnets) leaves B the same at every latitude.
        PoissonShip corrected = ship;
        corrected.c += a.c_change;
        corrected.P -= a.B_change_here * ship.lambda() * g.H;  // the B magnets restore B here
        EXPECT_NEAR(corrected.coefficients(g).B, ship.coefficients(g).B, 1e-12);
        const double b_here = corrected.coefficients(g).B * g.H, b_there = corrected.coefficients(c).B * c.H;
        EXPECT_NEAR(b_here, b_there, 1e-9);  // now λH·B = P: all permanent
    }
}

TEST(FlindersBar, NegligibleAndInsignificant) {
    PoissonShip ship = typical_ship();
    ship.c = 1e-5;
    const EarthField g = field_at(gdansk), c = field_at(cape_town);
    auto s = split_permanent_induced({observed(ship, g), observed(ship, c)}, ship.lambda());
    EXPECT_EQ(flinders_bar_advice(s, g, c).side, BarSide::none);
    // A real c with a standard error larger than half of it: not significant, leave the bar.
    ship.c = -0.01;
    s = split_permanent_induced({observed(ship, g), observed(ship, c)}, ship.lambda());
    s.std_errors = SplitStdErrors{100, 0.008, 0, 100, 0.008, 0};
    const auto a = flinders_bar_advice(s, g, c);
    ASSERT_TRUE(a.significant.has_value());
    EXPECT_FALSE(*a.significant);
    EXPECT_EQ(a.side, BarSide::none);
    s.std_errors->c = 0.001;
    EXPECT_EQ(flinders_bar_advice(s, g, c).side, BarSide::forward);
}

TEST(OnePlace, BracketContainsTheTruth) {
    const EarthField g = field_at(gdansk);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int trial = 0; trial < 100; ++trial) {
        PoissonShip ship = typical_ship();
        // P and cZ of the same sign here: a share φ induced, 0 ≤ φ ≤ 1.
        const double phi = u(rng), b_here = deg_to_rad(1.0 + 4.0 * u(rng)),
                     c_here = deg_to_rad(-3.0 * u(rng));
        const double lh = ship.lambda() * g.H;
        ship.c = phi * lh * b_here / g.Z;
        ship.P = (1 - phi) * lh * b_here;
        ship.f = phi * lh * c_here / g.Z;
        ship.Q = (1 - phi) * lh * c_here;
        const auto br = bracket_one_place(observed(ship, g), ship.lambda());
        EXPECT_EQ(br.all_permanent.method, SplitMethod::induced_fraction);
        EXPECT_DOUBLE_EQ(br.all_permanent.c, 0.0);
        EXPECT_DOUBLE_EQ(br.all_induced.P, 0.0);
        for (const GeoPosition& where : {cape_town, singapore, rio, halifax}) {
            const EarthField f = field_at(where);
            const Coefficients truth = ship.coefficients(f);
            const auto lo = predict_semicircular(br.all_permanent, f),
                       hi = predict_semicircular(br.all_induced, f);
            EXPECT_LE(std::min(lo.B, hi.B) - 1e-12, truth.B) << trial;
            EXPECT_GE(std::max(lo.B, hi.B) + 1e-12, truth.B) << trial;
            EXPECT_LE(std::min(lo.C, hi.C) - 1e-12, truth.C) << trial;
            EXPECT_GE(std::max(lo.C, hi.C) + 1e-12, truth.C) << trial;
            // All-permanent: B ∝ 1/H; all-induced: B ∝ Z/H.
            EXPECT_NEAR(lo.B, b_here * g.H / f.H, 1e-12);
            EXPECT_NEAR(hi.B, b_here * (f.Z / f.H) / (g.Z / g.H), 1e-12);
            // With the true fraction the prediction is exact.
            const auto exact = split_by_induced_fraction(observed(ship, g), ship.lambda(), phi, phi);
            EXPECT_NEAR(predict_semicircular(exact, f).B, truth.B, 1e-12);
            EXPECT_NEAR(predict_semicircular(exact, f).C, truth.C, 1e-12);
        }
    }
}

TEST(OnePlace, SmallBAndCWarnAndTheEquatorRefuses) {
    const EarthField g = field_at(gdansk);
    SemicircularAtPlace p{g, deg_to_rad(0.1), deg_to_rad(-0.2), {}, {}};
    const auto br = bracket_one_place(p, 0.95);
    EXPECT_FALSE(br.all_induced.warnings.empty());
    SemicircularAtPlace eq{{30000, 500}, 0.02, 0.01, {}, {}};
    EXPECT_THROW(bracket_one_place(eq, 0.95), InputError);
    EXPECT_NO_THROW(split_by_induced_fraction(eq, 0.95, 0.0, 0.0));
    EXPECT_THROW(split_by_induced_fraction(p, 0.95, NAN, 0.0), InputError);
}

TEST(LatitudeSplit, Refusals) {
    const PoissonShip ship = typical_ship();
    const EarthField g = field_at(gdansk), c = field_at(cape_town);
    const auto pg = observed(ship, g), pc = observed(ship, c);
    auto expect_refused = [](const std::vector<SemicircularAtPlace>& places, double lambda,
                             const char* what) {
        try {
            (void)split_permanent_induced(places, lambda);
            ADD_FAILURE() << what << ": not refused";
        } catch (const InputError& e) {
            EXPECT_FALSE(std::string(e.what()).empty()) << what;
        }
    };
    expect_refused({pg}, ship.lambda(), "one place");
    expect_refused({}, ship.lambda(), "no place");
    // The same Z at both places (different H): P and cZ cannot be told apart.
    SemicircularAtPlace same = pc;
    same.field.Z = g.Z;
    expect_refused({pg, same}, ship.lambda(), "same Z");
    same.field.Z = g.Z + 0.1 * g.H;
    expect_refused({pg, same}, ship.lambda(), "Z differing by 0.1 H");
    same.field.Z = g.Z - 0.5 * g.H;
    const auto ill = split_permanent_induced({pg, same}, ship.lambda());
    EXPECT_FALSE(ill.warnings.empty());
    for (double bad : {0.0, -0.9, 3.5, double(NAN), double(INFINITY)})
        expect_refused({pg, pc}, bad, "bad lambda");
    SemicircularAtPlace bad = pc;
    bad.field.H = 0;
    expect_refused({pg, bad}, ship.lambda(), "H = 0");
    bad = pc;
    bad.field.H = -100;
    expect_refused({pg, bad}, ship.lambda(), "H < 0");
    bad = pc;
    bad.B = NAN;
    expect_refused({pg, bad}, ship.lambda(), "B NaN");
    bad = pc;
    bad.field.Z = INFINITY;
    expect_refused({pg, bad}, ship.lambda(), "Z inf");
    bad = pc;
    bad.B_se = 0.01;
    expect_refused({pg, bad}, ship.lambda(), "B_se without C_se");
    bad.C_se = 0.01;
    expect_refused({pg, bad}, ship.lambda(), "errors at one place only");
    SemicircularAtPlace neg = pg;
    neg.B_se = -0.01;
    neg.C_se = 0.01;
    expect_refused({neg, bad}, ship.lambda(), "negative se");
    neg.B_se = 0.0;
    expect_refused({neg, bad}, ship.lambda(), "zero se");
}

TEST(LatitudeSplit, CautionZoneAndChiSquareWarnings) {
    const PoissonShip ship = typical_ship();
    SemicircularAtPlace a = observed(ship, {5000, 55000}), b = observed(ship, {30000, -10000}),
                        c = observed(ship, {20000, 40000});
    EXPECT_FALSE(split_permanent_induced({a, b}, ship.lambda()).warnings.empty());  // H < 6000 nT
    // Three places with a priori errors of 0.05° but one B wrong by 2°: the χ² test fires.
    for (auto* p : {&a, &b, &c}) {
        p->B_se = deg_to_rad(0.05);
        p->C_se = deg_to_rad(0.05);
    }
    a.field.H = 15000;
    a = observed(ship, a.field);
    a.B_se = a.C_se = deg_to_rad(0.05);
    c.B += deg_to_rad(2.0);
    const auto s = split_permanent_induced({a, b, c}, ship.lambda());
    ASSERT_TRUE(s.chi_square_B.has_value());
    EXPECT_GT(*s.chi_square_B, 100.0);
    bool found = false;
    for (const auto& w : s.warnings) found = found || w.find("χ²") != std::string::npos;
    EXPECT_TRUE(found);
}

TEST(TableChange, IsTheLargestDifferenceOfTheExactCurves) {
    const Coefficients from{deg_to_rad(0.3), deg_to_rad(1.0), deg_to_rad(-0.5), deg_to_rad(1.1), 0};
    Coefficients to = from;
    EXPECT_NEAR(table_change(from, to).change_deg, 0.0, 1e-14);
    to.B += deg_to_rad(2.0);
    const auto t = table_change(from, to);
    double best = 0;
    for (int i = 0; i < 36000; ++i) {
        const double k = deg_to_rad(i * 0.01);
        best = std::max(best, std::fabs(rad_to_deg(deviation_on_compass_course(to, k) -
                                                   deviation_on_compass_course(from, k))));
    }
    EXPECT_NEAR(std::fabs(t.change_deg), best, 1e-6);
    EXPECT_GT(t.change_deg, 1.9);
    EXPECT_NEAR(t.compass_course_deg, 90.0, 5.0);  // 2° of B acts most on east
}

}  // namespace
