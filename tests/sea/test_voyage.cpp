// The voyage forecast: geodesic sampling, WMM along the way, and the warnings at the right leg for a ship
// whose B grows toward the magnetic equator (adjusted at Gdańsk, vertical iron aft of the compass).
#include <cmath>

#include <fmt/format.h>

#include <gtest/gtest.h>

#include "binnacle/core/angle.hpp"
#include "binnacle/core/error.hpp"
#include "latitude_fixture.hpp"

namespace {

using namespace binnacle;
using namespace binnacle::lattest;

// Gdańsk, down the Baltic and the North Sea, the Channel, off Finisterre, the Canaries, Dakar, the Gulf of
// Guinea, Cape Town.
const std::vector<GeoPosition> route{gdansk,        {57.9, 10.8},  {50.0, -2.0}, {43.0, -10.0},
                                     {28.0, -16.0}, {14.0, -18.5}, {0.0, -5.0},  cape_town};

/// Adjusted at Gdańsk (B = C = 0 there: the magnets cancel P + cZ), c < 0 (the usual bridge forward of
/// the iron): away from Gdańsk's dip the uncancelled induced part grows.
PoissonShip adjusted_ship() {
    PoissonShip s = typical_ship();
    s.c = -0.045;
    s.f = 0.0;
    const EarthField g = field_at(gdansk);
    s.P = -s.c * g.Z;
    s.Q = -s.f * g.Z;
    return s;
}

double great_circle_nm(const GeoPosition& a, const GeoPosition& b) {
    const double la1 = deg_to_rad(a.lat_deg), la2 = deg_to_rad(b.lat_deg),
                 dl = deg_to_rad(b.lon_deg - a.lon_deg);
    const double h = std::sin((la2 - la1) / 2) * std::sin((la2 - la1) / 2) +
                     std::cos(la1) * std::cos(la2) * std::sin(dl / 2) * std::sin(dl / 2);
    return 2 * std::asin(std::sqrt(h)) * 6371008.8 / 1852.0;
}

struct Voyage : ::testing::Test {
    PoissonShip ship = adjusted_ship();
    EarthField g = field_at(gdansk);
    CompassTable present = table_at(ship, g);
    PermanentInducedSplit split =
        split_permanent_induced({observed(ship, g), observed(ship, field_at(cape_town))}, ship.lambda());
    VoyageOptions opt() const {
        VoyageOptions o;
        o.decimal_year = year;
        return o;
    }
};

TEST_F(Voyage, BGrowsTowardTheMagneticEquator) {
    EXPECT_NEAR(present.coefficients.B, 0.0, 1e-15);
    // North of Gdańsk (the Skaw) the dip is steeper and B goes a little negative; from there on south it
    // grows.
    double last = ship.coefficients(field_at(route[1])).B;
    EXPECT_LT(last, 0.0);
    for (std::size_t k = 2; k <= 6; ++k) {  // to the Gulf of Guinea
        const double b = ship.coefficients(field_at(route[k])).B;
        EXPECT_GT(b, last) << k;
        last = b;
    }
}

TEST_F(Voyage, WarningFiresAtTheRightLeg) {
    const auto v = forecast_voyage(wmm(), present, split, route, opt());
    ASSERT_TRUE(v.first_over_limit.has_value());
    // The referee: the simulator's own table at each waypoint; the first waypoint beyond the limit ends the
    // leg on which the limit is crossed.
    std::size_t expected_leg = 0;
    for (std::size_t k = 1; k < route.size() && expected_leg == 0; ++k)
        if (!largest_deviation(ship.coefficients(field_at(route[k])), 3.0).within_limit) expected_leg = k;
    ASSERT_GT(expected_leg, 1u);
    ASSERT_TRUE(largest_deviation(ship.coefficients(field_at(route[expected_leg - 1])), 3.0).within_limit);
    const auto& p = v.points[*v.first_over_limit];
    EXPECT_EQ(p.leg, expected_leg);
    EXPECT_TRUE(p.over_limit);
    // The simulator agrees at the flagged point and at the one before.
    EXPECT_FALSE(largest_deviation(ship.coefficients(p.field), 3.0).within_limit);
    const auto& before = v.points[*v.first_over_limit - 1];
    EXPECT_TRUE(largest_deviation(ship.coefficients(before.field), 3.0).within_limit);
    for (std::size_t i = 0; i < *v.first_over_limit; ++i) EXPECT_FALSE(v.points[i].over_limit) << i;
    // The change limit (1°) is passed earlier than the 3° limit.
    ASSERT_TRUE(v.first_over_change.has_value());
    EXPECT_LT(*v.first_over_change, *v.first_over_limit);
    EXPECT_GT(std::fabs(v.points[*v.first_over_change].change.change_deg), 1.0);
    EXPECT_LE(std::fabs(v.points[*v.first_over_change - 1].change.change_deg), 1.0);
    // Two warnings, naming the leg.
    ASSERT_GE(v.warnings.size(), 2u);
    EXPECT_NE(v.warnings[0].find(fmt::format("leg {}", expected_leg)), std::string::npos) << v.warnings[0];
    EXPECT_NE(v.warnings[0].find("3.0° limit"), std::string::npos) << v.warnings[0];
    // Every point's prediction is the simulator's.
    for (const auto& q : v.points) {
        const Coefficients truth = ship.coefficients(q.field);
        EXPECT_NEAR(q.coefficients.B, truth.B, 1e-12);
        EXPECT_NEAR(q.coefficients.C, truth.C, 1e-12);
    }
    EXPECT_GT(v.max_abs_deviation_deg, 3.0);
}

TEST_F(Voyage, SamplingAlongTheGeodesics) {
    VoyageOptions o = opt();
    o.step_nm = 100;
    const auto v = forecast_voyage(wmm(), present, split, route, o);
    ASSERT_FALSE(v.points.empty());
    EXPECT_EQ(v.points.front().leg, 0u);
    EXPECT_TRUE(v.points.front().waypoint);
    EXPECT_DOUBLE_EQ(v.points.front().distance_nm, 0.0);
    std::size_t waypoints = 0;
    for (std::size_t i = 1; i < v.points.size(); ++i) {
        const double d = v.points[i].distance_nm - v.points[i - 1].distance_nm;
        EXPECT_GT(d, 0.0) << i;
        if (v.points[i].waypoint) {
            EXPECT_LE(d, 100.0 + 1e-9) << i;
        } else {
            EXPECT_NEAR(d, 100.0, 1e-6) << i;
        }
        waypoints += v.points[i].waypoint;
    }
    EXPECT_EQ(waypoints, route.size() - 1);
    EXPECT_DOUBLE_EQ(v.points.back().position.lat_deg, cape_town.lat_deg);
    double sphere = 0;
    for (std::size_t k = 1; k < route.size(); ++k) sphere += great_circle_nm(route[k - 1], route[k]);
    EXPECT_NEAR(v.total_nm, sphere, 0.005 * sphere);  // the ellipsoid within 0.5 % of the sphere
    EXPECT_DOUBLE_EQ(v.points.back().distance_nm, v.total_nm);
    // The sample points lie between the waypoints (latitudes monotone on the southbound legs 3..7).
    for (std::size_t i = 1; i < v.points.size(); ++i)
        if (v.points[i].leg >= 3 && v.points[i - 1].leg >= 3) {
            EXPECT_LT(v.points[i].position.lat_deg, v.points[i - 1].position.lat_deg + 1e-9);
        }
}

TEST_F(Voyage, StartWithinAndNoWarningsOnAShortHop) {
    const auto v = forecast_voyage(wmm(), present, split, {gdansk, {54.6, 18.8}}, opt());
    EXPECT_FALSE(v.first_over_limit.has_value());
    EXPECT_FALSE(v.first_over_change.has_value());
    EXPECT_TRUE(v.warnings.empty());
    EXPECT_EQ(v.points.size(), 2u);
    EXPECT_NEAR(v.points[0].change.change_deg, 0.0, 1e-12);
}

TEST_F(Voyage, AnUnusableCompassNearTheMagneticPole) {
    PoissonShip strong = ship;
    strong.P = 6000;  // hard iron comparable to the small H near the north magnetic pole
    const CompassTable t = table_at(strong, g);
    const auto s = split_permanent_induced({observed(strong, g), observed(strong, field_at(cape_town))},
                                           strong.lambda());
    VoyageOptions o = opt();
    o.step_nm = 200;
    const auto v = forecast_voyage(wmm(), t, s, {gdansk, {86.0, 140.0}}, o);
    bool unusable = false;
    for (const auto& p : v.points) unusable = unusable || !p.usable;
    EXPECT_TRUE(unusable);
    ASSERT_TRUE(v.first_over_limit.has_value());
    bool caution = false;
    for (const auto& w : v.warnings) caution = caution || w.find("6000 nT") != std::string::npos;
    EXPECT_TRUE(caution);
}

TEST_F(Voyage, Refusals) {
    VoyageOptions o = opt();
    EXPECT_THROW(forecast_voyage(wmm(), present, split, {gdansk}, o), InputError);
    EXPECT_THROW(forecast_voyage(wmm(), present, split, {gdansk, {91.0, 0.0}}, o), InputError);
    EXPECT_THROW(forecast_voyage(wmm(), present, split, {gdansk, {NAN, 0.0}}, o), InputError);
    for (double step : {0.5, 1001.0, double(NAN)}) {
        o = opt();
        o.step_nm = step;
        EXPECT_THROW(forecast_voyage(wmm(), present, split, route, o), InputError) << step;
    }
    o = opt();
    o.limit_deg = 0;
    EXPECT_THROW(forecast_voyage(wmm(), present, split, route, o), InputError);
    o = opt();
    o.change_limit_deg = -1;
    EXPECT_THROW(forecast_voyage(wmm(), present, split, route, o), InputError);
    o = opt();
    o.step_nm = 1;  // about 8000 points
    EXPECT_THROW(forecast_voyage(wmm(), present, split, route, o), InputError);
    o = opt();
    o.decimal_year = 2031.0;  // outside WMM2025
    EXPECT_THROW(forecast_voyage(wmm(), present, split, route, o), InputError);
    EXPECT_THROW(earth_field_at(wmm(), {95.0, 0.0}, year), InputError);
}

}  // namespace
