// Bearings and leading lines (binnacle/sea/bearing.hpp): independent geometry of the WGS84 geodesics, and
// observe_bearing / observe_leading_line on hand-constructed cases whose answers are worked out here
// from first principles (meridians, the equator, Clairaut's relation), not with the code under test.
// The published geodesic test data are in test_geodesic_published.cpp.
#include <gtest/gtest.h>

#include "expect_input_error.hpp"

#include <cmath>
#include <functional>
#include <numbers>
#include <optional>
#include <string>

#include "binnacle/sea/bearing.hpp"
#include "binnacle/core/error.hpp"
#include "reference_formulas.hpp"

namespace {

using binnacle::testing::kDeg;
using binnacle::testing::angdiff;

using binnacle::BearingErrors;
using binnacle::GeoPosition;
using binnacle::InputError;

constexpr double kA = 6378137.0;            // WGS84 semi-major axis, m
constexpr double kF = 1 / 298.257223563;    // WGS84 flattening
constexpr double kE2 = kF * (2 - kF);       // first eccentricity squared

double deg(double rad) { return rad / kDeg; }


/// Meridian arc length between two latitudes (degrees), by Simpson's rule on the meridional radius of
/// curvature M(φ) = a(1 − e²)/(1 − e² sin²φ)^{3/2}. With 2000 intervals the quadrature error is far below
/// a nanometre; the formula is the textbook one (e.g. Torge & Müller, Geodesy, §4.1), independent of
/// GeographicLib.
double meridian_arc(double lat1_deg, double lat2_deg) {
    const auto M = [](double phi) {
        const double s = std::sin(phi);
        return kA * (1 - kE2) / std::pow(1 - kE2 * s * s, 1.5);
    };
    const int n = 2000;
    const double p1 = lat1_deg * kDeg, p2 = lat2_deg * kDeg, h = (p2 - p1) / n;
    double sum = M(p1) + M(p2);
    for (int i = 1; i < n; ++i) sum += (i % 2 ? 4 : 2) * M(p1 + i * h);
    return std::abs(sum * h / 3);
}

using binnacle::testing::expect_field;
using binnacle::testing::input_error;

bool any_warning_contains(const binnacle::BearingObservation& ob, const std::string& text) {
    for (const auto& w : ob.warnings)
        if (w.find(text) != std::string::npos) return true;
    return false;
}

std::string all_warnings(const binnacle::BearingObservation& ob) {
    std::string s;
    for (const auto& w : ob.warnings) s += "[" + w + "] ";
    return s;
}

}  // namespace

// ---------------------------------------------------------------------------------------------------
// Independent geometry of geodesic_inverse / geodesic_direct.

TEST(GeodesicGeometry, MeridianGeodesicsPointExactlyNorthOrSouth) {
    for (double lon : {-179.0, -3.5, 0.0, 10.0, 120.25}) {
        const auto n = binnacle::geodesic_inverse({50.0, lon}, {51.0, lon});
        EXPECT_EQ(n.azimuth_deg, 0.0);
        EXPECT_EQ(n.end_azimuth_deg, 0.0);
        EXPECT_NEAR(n.distance_m, meridian_arc(50, 51), 1e-6);
        const auto s = binnacle::geodesic_inverse({51.0, lon}, {-20.0, lon});
        EXPECT_EQ(s.azimuth_deg, 180.0);
        EXPECT_EQ(s.end_azimuth_deg, 180.0);
        EXPECT_NEAR(s.distance_m, meridian_arc(-20, 51), 1e-6);
    }
}

TEST(GeodesicGeometry, OneDegreeOfLatitudeAtTheEquatorAndAtThePole) {
    // Published WGS84 lengths of one degree of latitude: 110 574.4 m at the equator (0°→1°) and
    // 111 693.9 m at the pole (89°→90°), to the 0.1 m printed; and the quarter meridian 10 001 965.729 m.
    const double eq = binnacle::geodesic_inverse({0.0, 0.0}, {1.0, 0.0}).distance_m;
    const double pole = binnacle::geodesic_inverse({89.0, 0.0}, {90.0, 0.0}).distance_m;
    const double quarter = binnacle::geodesic_inverse({0.0, 30.0}, {90.0, 30.0}).distance_m;
    EXPECT_NEAR(eq, 110574.4, 0.05);
    EXPECT_NEAR(pole, 111693.9, 0.05);
    EXPECT_NEAR(quarter, 10001965.729, 0.0005);
    EXPECT_NEAR(eq, meridian_arc(0, 1), 1e-6);
    EXPECT_NEAR(pole, meridian_arc(89, 90), 1e-6);
    EXPECT_NEAR(quarter, meridian_arc(0, 90), 1e-6);
}

TEST(GeodesicGeometry, EquatorialGeodesicsRunEastOrWestAlongTheEquator) {
    // Along the equator the geodesic is the equator itself (for |Δλ| < (1 − f)·180°): length a·Δλ.
    const auto e = binnacle::geodesic_inverse({0.0, 0.0}, {0.0, 1.0});
    EXPECT_EQ(e.azimuth_deg, 90.0);
    EXPECT_EQ(e.end_azimuth_deg, 90.0);
    EXPECT_NEAR(e.distance_m, kA * kDeg, 1e-6);  // 111 319.4908 m
    const auto w = binnacle::geodesic_inverse({0.0, 10.0}, {0.0, -20.0});
    EXPECT_EQ(w.azimuth_deg, 270.0);
    EXPECT_EQ(w.end_azimuth_deg, 270.0);
    EXPECT_NEAR(w.distance_m, kA * 30 * kDeg, 1e-6);
    // Across the antimeridian: 179.5°E to 179.5°W is 1° east.
    const auto x = binnacle::geodesic_inverse({0.0, 179.5}, {0.0, -179.5});
    EXPECT_EQ(x.azimuth_deg, 90.0);
    EXPECT_NEAR(x.distance_m, kA * kDeg, 1e-6);
}

TEST(GeodesicGeometry, AntipodalEquatorialPointsGoOverAPole) {
    // On an oblate ellipsoid the shortest way from (0, 0) to (0, 180) is over a pole: two quarter meridians.
    const auto g = binnacle::geodesic_inverse({0.0, 0.0}, {0.0, 180.0});
    EXPECT_NEAR(g.distance_m, 2 * meridian_arc(0, 90), 1e-6);
    EXPECT_TRUE(std::abs(angdiff(g.azimuth_deg, 0.0)) < 1e-9 || std::abs(angdiff(g.azimuth_deg, 180.0)) < 1e-9)
        << g.azimuth_deg;
}

TEST(GeodesicGeometry, CoincidentPointsHaveNoDirection) {
    expect_field([] { (void)binnacle::geodesic_inverse({45.0, 7.0}, {45.0, 7.0}); }, "", "coincide");
    // 367° is 7°; and the pole is one point whatever the longitude.
    EXPECT_THROW((void)binnacle::geodesic_inverse({45.0, 7.0}, {45.0, 367.0}), InputError);
    EXPECT_THROW((void)binnacle::geodesic_inverse({90.0, 0.0}, {90.0, 120.0}), InputError);
    // A decimetre apart is a direction.
    EXPECT_NO_THROW((void)binnacle::geodesic_inverse({45.0, 7.0}, {45.000001, 7.0}));
}

TEST(GeodesicGeometry, InvalidCoordinatesNameTheField) {
    const double nan = std::nan("");
    const double inf = HUGE_VAL;
    expect_field([] { (void)binnacle::geodesic_inverse({91.0, 0.0}, {0.0, 0.0}); }, "latitude", "91");
    expect_field([] { (void)binnacle::geodesic_inverse({0.0, 0.0}, {-90.5, 0.0}); }, "latitude", "-90.5");
    expect_field([&] { (void)binnacle::geodesic_inverse({nan, 0.0}, {0.0, 1.0}); }, "latitude");
    expect_field([&] { (void)binnacle::geodesic_inverse({0.0, inf}, {0.0, 1.0}); }, "longitude");
    expect_field([&] { (void)binnacle::geodesic_direct({0.0, nan}, 10.0, 100.0); }, "longitude");
    expect_field([&] { (void)binnacle::geodesic_direct({0.0, 0.0}, nan, 100.0); }, "azimuth");
    expect_field([&] { (void)binnacle::geodesic_direct({0.0, 0.0}, 10.0, inf); }, "distance");
    expect_field([] { (void)binnacle::geodesic_direct({100.0, 0.0}, 10.0, 1.0); }, "latitude");
    // The poles themselves are valid positions.
    EXPECT_NEAR(binnacle::geodesic_inverse({90.0, 0.0}, {89.0, 0.0}).distance_m, meridian_arc(89, 90), 1e-6);
}

TEST(GeodesicGeometry, DirectReducesLongitudeAndAzimuth) {
    // 1° of equator east from 179.5°E ends at 179.5°W; azimuth −270 is 90.
    const auto p = binnacle::geodesic_direct({0.0, 179.5}, -270.0, kA * kDeg);
    EXPECT_NEAR(p.position.lat_deg, 0.0, 1e-12);
    EXPECT_NEAR(p.position.lon_deg, -179.5, 1e-9);
    EXPECT_NEAR(p.azimuth_deg, 90.0, 1e-12);
    // Exactly onto the antimeridian: reported as −180, not +180.
    const auto q = binnacle::geodesic_direct({0.0, 179.0}, 90.0, kA * kDeg);
    EXPECT_NEAR(angdiff(q.position.lon_deg, 180.0), 0.0, 1e-9);
    EXPECT_GE(q.position.lon_deg, -180.0);
    EXPECT_LT(q.position.lon_deg, 180.0);
    // Along a meridian, by the independently integrated arc.
    const auto r = binnacle::geodesic_direct({59.0, 10.5}, 0.0, meridian_arc(59, 59.5));
    EXPECT_NEAR(r.position.lat_deg, 59.5, 1e-11);
    EXPECT_NEAR(r.position.lon_deg, 10.5, 1e-11);
    EXPECT_EQ(r.azimuth_deg, 0.0);
    // A negative distance goes backwards; the azimuth is still the forward one.
    const auto b = binnacle::geodesic_direct({59.5, 10.5}, 0.0, -meridian_arc(59, 59.5));
    EXPECT_NEAR(b.position.lat_deg, 59.0, 1e-11);
    EXPECT_EQ(b.azimuth_deg, 0.0);
}

// ---------------------------------------------------------------------------------------------------
// observe_bearing

TEST(ObserveBearing, LighthouseDueNorthOnTheSameMeridian) {
    // The ship is due south of a lighthouse on the same meridian: true bearing 000 exactly. The compass
    // reads 002 and the variation is 1°W (−1): compass error = 000 − 002 = −2 (2°W); deviation =
    // compass error − variation = −2 − (−1) = −1 (1°W). Check: KK 002 + δ (−1) + d (−1) = 000 = IK.
    const GeoPosition ship{59.0, 10.5}, light{59.05, 10.5};
    const auto ob = binnacle::observe_bearing(ship, light, 2.0, -1.0);
    EXPECT_EQ(ob.true_bearing_deg, 0.0);
    EXPECT_EQ(ob.compass_bearing_deg, 2.0);
    EXPECT_EQ(ob.variation_deg, -1.0);
    EXPECT_DOUBLE_EQ(ob.compass_error_deg, -2.0);
    EXPECT_DOUBLE_EQ(ob.deviation_deg, -1.0);
    EXPECT_NEAR(ob.distance_m, meridian_arc(59.0, 59.05), 1e-6);  // ≈ 5.57 km
    EXPECT_TRUE(ob.warnings.empty()) << all_warnings(ob);
}

TEST(ObserveBearing, SignConventionEasterlyPositive) {
    // An object due east on the equator: true bearing 090 exactly. Compass 085, variation 3°E:
    // compass error +5 (E), deviation +5 − 3 = +2 (E).
    const auto ob = binnacle::observe_bearing({0.0, 0.0}, {0.0, 0.05}, 85.0, 3.0);
    EXPECT_EQ(ob.true_bearing_deg, 90.0);
    EXPECT_DOUBLE_EQ(ob.compass_error_deg, 5.0);
    EXPECT_DOUBLE_EQ(ob.deviation_deg, 2.0);
    EXPECT_NEAR(ob.distance_m, kA * 0.05 * kDeg, 1e-6);
    // Due west, compass 272, variation 0: compass error −2.
    const auto w = binnacle::observe_bearing({0.0, 0.05}, {0.0, 0.0}, 272.0, 0.0);
    EXPECT_EQ(w.true_bearing_deg, 270.0);
    EXPECT_DOUBLE_EQ(w.compass_error_deg, -2.0);
    EXPECT_DOUBLE_EQ(w.deviation_deg, -2.0);
}

TEST(ObserveBearing, WrapsThroughNorth) {
    // True 359.5, compass 000.5: compass error −1 (not +359 or −359). The object is placed at 359.5°
    // with geodesic_direct, which test_geodesic_published.cpp checks against published data.
    const GeoPosition own{54.3, -4.2};
    const auto obj = binnacle::geodesic_direct(own, 359.5, 3000.0).position;
    const auto ob = binnacle::observe_bearing(own, obj, 0.5, 0.0);
    EXPECT_NEAR(ob.true_bearing_deg, 359.5, 1e-9);
    EXPECT_NEAR(ob.compass_error_deg, -1.0, 1e-9);
    EXPECT_NEAR(ob.deviation_deg, -1.0, 1e-9);
    // True 000.5, compass 359.5: +1. Compass 360 is north (0).
    const auto obj2 = binnacle::geodesic_direct(own, 0.5, 3000.0).position;
    const auto ob2 = binnacle::observe_bearing(own, obj2, 359.5, 0.0);
    EXPECT_NEAR(ob2.compass_error_deg, 1.0, 1e-9);
    const auto ob3 = binnacle::observe_bearing(own, obj2, 360.0, 2.0);
    EXPECT_EQ(ob3.compass_bearing_deg, 0.0);
    EXPECT_NEAR(ob3.compass_error_deg, 0.5, 1e-9);
    EXPECT_NEAR(ob3.deviation_deg, -1.5, 1e-9);
    // A deviation that wraps: true 359.5, compass 001.0, variation 179 E → −1.5 − 179 = −180.5 → 179.5.
    const auto ob4 = binnacle::observe_bearing(own, obj, 1.0, 179.0);
    EXPECT_NEAR(ob4.deviation_deg, 179.5, 1e-9);
}

TEST(ObserveBearing, StandardErrorsByHand) {
    // Object 0.01° of equator east: d = a·0.01·π/180 = 1113.1949079 m (exact along the equator).
    // Errors own 6 m, object 8 m → √(36 + 64) = 10 m; m_true = atan(10 / 1113.1949079) = 0.5146829°.
    // With m_compass 0.5° and m_variation 0.3°: m_δ = √(0.5146829² + 0.25 + 0.09) = 0.7777522°.
    BearingErrors e;
    e.own_position_m = 6;
    e.object_position_m = 8;
    e.compass_bearing_deg = 0.5;
    e.variation_deg = 0.3;
    const auto ob = binnacle::observe_bearing({0.0, 0.0}, {0.0, 0.01}, 90.0, 0.0, e);
    EXPECT_NEAR(ob.distance_m, 1113.1949079327, 1e-6);
    EXPECT_NEAR(ob.m_true_bearing_deg, 0.5146829003580, 1e-10);
    EXPECT_NEAR(ob.m_deviation_deg, 0.7777522021318, 1e-10);
    // 0.515° > 0.5°: too close for these positions, and the warning says so with the numbers.
    ASSERT_EQ(ob.warnings.size(), 1u) << all_warnings(ob);
    EXPECT_TRUE(any_warning_contains(ob, "1113 m")) << all_warnings(ob);
    EXPECT_TRUE(any_warning_contains(ob, "±0.51°")) << all_warnings(ob);
    // Exact positions and an exact variation: only the compass bearing's own error remains.
    BearingErrors exact;
    exact.own_position_m = 0;
    exact.object_position_m = 0;
    exact.compass_bearing_deg = 0.25;
    const auto ob2 = binnacle::observe_bearing({0.0, 0.0}, {0.0, 0.01}, 90.0, 0.0, exact);
    EXPECT_EQ(ob2.m_true_bearing_deg, 0.0);
    EXPECT_DOUBLE_EQ(ob2.m_deviation_deg, 0.25);
    EXPECT_TRUE(ob2.warnings.empty());
}

TEST(ObserveBearing, WarnsWhenTheObjectIsTooCloseForThePositions) {
    // Default errors 10 m and 5 m: √125 = 11.18 m subtends 0.5° at 11.1803/tan 0.5° = 1281.1 m.
    const GeoPosition own{50.0, -1.0};
    const auto near = binnacle::observe_bearing(own, binnacle::geodesic_direct(own, 120, 500).position, 125, -1);
    // atan(11.1803/500) = 1.281°.
    EXPECT_NEAR(near.m_true_bearing_deg, 1.2809, 1e-4);
    ASSERT_EQ(near.warnings.size(), 1u) << all_warnings(near);
    EXPECT_TRUE(any_warning_contains(near, "500 m")) << all_warnings(near);
    EXPECT_TRUE(any_warning_contains(near, "±1.28°")) << all_warnings(near);
    const auto just_in = binnacle::observe_bearing(own, binnacle::geodesic_direct(own, 120, 1270).position, 125, -1);
    EXPECT_EQ(just_in.warnings.size(), 1u) << all_warnings(just_in);
    const auto just_out = binnacle::observe_bearing(own, binnacle::geodesic_direct(own, 120, 1290).position, 125, -1);
    EXPECT_TRUE(just_out.warnings.empty()) << all_warnings(just_out);
}

TEST(ObserveBearing, WarnsWhenTheObjectIsFar) {
    const GeoPosition own{43.0, 5.0};
    const auto far = binnacle::observe_bearing(own, binnacle::geodesic_direct(own, 200, 31000).position, 200, 1);
    ASSERT_EQ(far.warnings.size(), 1u) << all_warnings(far);
    EXPECT_TRUE(any_warning_contains(far, "31.0 km")) << all_warnings(far);
    EXPECT_TRUE(any_warning_contains(far, "16.7 nmi")) << all_warnings(far);  // 31000/1852 = 16.74
    EXPECT_TRUE(any_warning_contains(far, "datum")) << all_warnings(far);
    const auto inside = binnacle::observe_bearing(own, binnacle::geodesic_direct(own, 200, 29000).position, 200, 1);
    EXPECT_TRUE(inside.warnings.empty()) << all_warnings(inside);
}

TEST(ObserveBearing, RefusesBadInputNamingTheField) {
    const GeoPosition own{50.0, 0.0}, obj{50.01, 0.0};
    const double nan = std::nan("");
    expect_field([&] { (void)binnacle::observe_bearing(own, own, 10, 0); }, "own position", "coincide");
    expect_field([&] { (void)binnacle::observe_bearing(own, obj, nan, 0); }, "compass bearing");
    expect_field([&] { (void)binnacle::observe_bearing(own, obj, 360.5, 0); }, "compass bearing", "360.5");
    expect_field([&] { (void)binnacle::observe_bearing(own, obj, -0.1, 0); }, "compass bearing");
    expect_field([&] { (void)binnacle::observe_bearing(own, obj, 10, nan); }, "variation");
    expect_field([&] { (void)binnacle::observe_bearing(own, obj, 10, 200); }, "variation", "200");
    expect_field([&] { (void)binnacle::observe_bearing({95.0, 0.0}, obj, 10, 0); }, "latitude", "own position");
    expect_field([&] { (void)binnacle::observe_bearing(own, {50.0, nan}, 10, 0); }, "longitude", "object");
    BearingErrors e;
    e.own_position_m = -1;
    expect_field([&] { (void)binnacle::observe_bearing(own, obj, 10, 0, e); }, "own position");
    e = {};
    e.compass_bearing_deg = nan;
    expect_field([&] { (void)binnacle::observe_bearing(own, obj, 10, 0, e); }, "compass bearing");
}

// ---------------------------------------------------------------------------------------------------
// observe_leading_line

TEST(LeadingLine, MarksOnAMeridian) {
    // Front mark at 60°N, rear mark 0.01° further north on the same meridian: the transit bears 000
    // exactly, from anywhere on the meridian south of the front mark (no convergence along a meridian).
    // Compass 358, variation 1°E: compass error +2, deviation +1 (E).
    const GeoPosition front{60.0, 5.0}, rear{60.01, 5.0}, own{59.95, 5.0};
    const auto without = binnacle::observe_leading_line(front, rear, 358.0, 1.0);
    EXPECT_EQ(without.true_bearing_deg, 0.0);
    EXPECT_EQ(without.distance_m, 0.0);
    EXPECT_DOUBLE_EQ(without.compass_error_deg, 2.0);
    EXPECT_DOUBLE_EQ(without.deviation_deg, 1.0);
    EXPECT_TRUE(without.warnings.empty()) << all_warnings(without);
    const auto with = binnacle::observe_leading_line(front, rear, 358.0, 1.0, {}, own);
    EXPECT_NEAR(with.true_bearing_deg, 0.0, 1e-12);
    EXPECT_NEAR(with.distance_m, meridian_arc(59.95, 60.0), 1e-6);
    EXPECT_NEAR(with.deviation_deg, 1.0, 1e-12);
    EXPECT_TRUE(with.warnings.empty()) << all_warnings(with);
}

TEST(LeadingLine, StandardErrorByHand) {
    // Marks 0.01° apart on the equator: separation a·0.01·π/180 = 1113.1949079 m, the line bears 090.
    // m_obj = 5 m: m_line = atan(√2·5 / 1113.1949079) = 0.3639407°; with m_compass 0.5° and an exact
    // variation m_δ = √(0.3639407² + 0.5²) = 0.6184277°. The own-position error does not enter.
    BearingErrors e;
    e.object_position_m = 5;
    e.compass_bearing_deg = 0.5;
    e.own_position_m = 25;
    const auto ob = binnacle::observe_leading_line({0.0, 0.0}, {0.0, 0.01}, 91.0, -0.5, e);
    EXPECT_EQ(ob.true_bearing_deg, 90.0);
    EXPECT_DOUBLE_EQ(ob.compass_error_deg, -1.0);
    EXPECT_DOUBLE_EQ(ob.deviation_deg, -0.5);
    EXPECT_NEAR(ob.m_true_bearing_deg, 0.3639406635363, 1e-10);
    EXPECT_NEAR(ob.m_deviation_deg, 0.6184276890432, 1e-10);
    const auto with_own = binnacle::observe_leading_line({0.0, 0.0}, {0.0, 0.01}, 91.0, -0.5, e,
                                                         GeoPosition{0.0, -0.02});
    EXPECT_NEAR(with_own.m_true_bearing_deg, 0.3639406635363, 1e-10);
    EXPECT_NEAR(with_own.true_bearing_deg, 90.0, 1e-12);  // along the equator: no convergence
    EXPECT_NEAR(with_own.distance_m, kA * 0.02 * kDeg, 1e-6);
}

namespace {

// An oblique line near 60°N: front mark, the line's azimuth there, rear mark 1.5 km on, and an
// observer exactly on the line extended 15 km seaward (built with geodesic_direct, checked against
// published data in test_geodesic_published.cpp).
struct ObliqueLine {
    GeoPosition front{60.0, 5.0};
    double azimuth = 80.0;
    GeoPosition rear = binnacle::geodesic_direct(front, 80.0, 1500.0).position;
    GeoPosition own = binnacle::geodesic_direct(front, 260.0, 15000.0).position;
};

/// Reduced (parametric) latitude β, tan β = (1 − f) tan φ.
double reduced_lat(double lat_deg) { return std::atan((1 - kF) * std::tan(lat_deg * kDeg)); }

}  // namespace

TEST(LeadingLine, WithAndWithoutOwnPositionDifferByTheConvergence) {
    const ObliqueLine L;
    const auto without = binnacle::observe_leading_line(L.front, L.rear, 80.0, 0.0);
    EXPECT_NEAR(without.true_bearing_deg, 80.0, 1e-9);
    const auto with = binnacle::observe_leading_line(L.front, L.rear, 80.0, 0.0, {}, L.own);
    EXPECT_NEAR(with.distance_m, 15000.0, 1e-6);
    EXPECT_TRUE(with.warnings.empty()) << all_warnings(with);

    // (1) Clairaut's relation, exact for geodesics on an ellipsoid of revolution: cos β sin α is the
    // same at every point of the line (β the reduced latitude). Independent of GeographicLib's method.
    const double c_front = std::cos(reduced_lat(L.front.lat_deg)) * std::sin(without.true_bearing_deg * kDeg);
    const double c_own = std::cos(reduced_lat(L.own.lat_deg)) * std::sin(with.true_bearing_deg * kDeg);
    EXPECT_NEAR(c_own, c_front, 1e-12);

    // (2) The convergence of the meridians: along any geodesic of an ellipsoid of revolution
    // dα = sin φ dλ, so α_front − α_own = ∫ sin φ dλ ≈ sin φ_mid · (λ_front − λ_own). Over 15 km the
    // latitude changes by ~0.03°, so the midpoint rule is good to ~1e-6 of the term; 1e-4 allowed.
    const double dlam = L.front.lon_deg - L.own.lon_deg;  // ≈ +0.266°: own is west of the front mark
    const double phi_mid = (L.front.lat_deg + L.own.lat_deg) / 2 * kDeg;
    const double convergence = dlam * std::sin(phi_mid);  // ≈ 0.2325°
    const double observed = angdiff(without.true_bearing_deg, with.true_bearing_deg);
    EXPECT_GT(convergence, 0.2);
    EXPECT_LT(convergence, 0.25);
    EXPECT_NEAR(observed, convergence, 1e-4 * convergence);

    // The deviations differ by the same small amount (same compass bearing, same variation).
    EXPECT_NEAR(angdiff(without.deviation_deg, with.deviation_deg), convergence, 1e-4 * convergence);

    // (3) A sphere check, cruder but from a different formula: the spherical great circle through the
    // front mark with azimuth 80° reaches the observer's longitude with an azimuth whose Clairaut
    // constant cos φ sin α is unchanged; the result agrees with the ellipsoid to O(f) of the term.
    const double c_sphere = std::cos(L.front.lat_deg * kDeg) * std::sin(80.0 * kDeg);
    const double alpha_sphere = deg(std::asin(c_sphere / std::cos(L.own.lat_deg * kDeg)));
    EXPECT_NEAR(angdiff(80.0, alpha_sphere), convergence, 0.01 * convergence);
}

TEST(LeadingLine, WarnsWhenOwnPositionIsOffTheLine) {
    const ObliqueLine L;
    // Move own position square off the line (the line runs ≈ 080/260 there).
    const auto off = [&](double metres, double side_azimuth) {
        return binnacle::geodesic_direct(L.own, side_azimuth, metres).position;
    };
    const auto far_off = binnacle::observe_leading_line(L.front, L.rear, 80.0, 0.0, {}, off(100, 350));
    ASSERT_EQ(far_off.warnings.size(), 1u) << all_warnings(far_off);
    EXPECT_TRUE(any_warning_contains(far_off, "100 m off the leading line")) << all_warnings(far_off);
    EXPECT_TRUE(any_warning_contains(far_off, "50 m")) << all_warnings(far_off);
    const auto other_side = binnacle::observe_leading_line(L.front, L.rear, 80.0, 0.0, {}, off(70, 170));
    EXPECT_TRUE(any_warning_contains(other_side, "70 m off")) << all_warnings(other_side);
    const auto close = binnacle::observe_leading_line(L.front, L.rear, 80.0, 0.0, {}, off(40, 350));
    EXPECT_TRUE(close.warnings.empty()) << all_warnings(close);
    // The allowance is max(3·m_own, 50 m): with m_own = 20 m it is 60 m.
    BearingErrors e;
    e.own_position_m = 20;
    EXPECT_TRUE(binnacle::observe_leading_line(L.front, L.rear, 80.0, 0.0, e, off(55, 350)).warnings.empty());
    const auto w = binnacle::observe_leading_line(L.front, L.rear, 80.0, 0.0, e, off(65, 350));
    EXPECT_TRUE(any_warning_contains(w, "65 m off")) << all_warnings(w);
    EXPECT_TRUE(any_warning_contains(w, "60 m")) << all_warnings(w);
}

TEST(LeadingLine, WarnsWhenOwnPositionIsOnTheWrongSideOfTheFrontMark) {
    const ObliqueLine L;
    // Between the marks, and beyond the rear mark: on the line, but the marks cannot be in transit.
    for (double s : {700.0, 3000.0}) {
        const auto p = binnacle::geodesic_direct(L.front, 80.0, s).position;
        const auto ob = binnacle::observe_leading_line(L.front, L.rear, 80.0, 0.0, {}, p);
        ASSERT_EQ(ob.warnings.size(), 1u) << all_warnings(ob);
        EXPECT_TRUE(any_warning_contains(ob, "not seaward of the front mark")) << all_warnings(ob);
    }
}

TEST(LeadingLine, WarnsAboutAWeakLine) {
    // Marks 0.01° apart on a meridian at 60°N (1114.1 m, the integrated arc): weak beyond 10× that.
    const GeoPosition front{60.0, 5.0}, rear{60.01, 5.0};
    const double sep = meridian_arc(60.0, 60.01);
    EXPECT_NEAR(sep, 1114.1, 0.05);
    const auto at = [&](double d) { return binnacle::geodesic_direct(front, 180.0, d).position; };
    const auto weak = binnacle::observe_leading_line(front, rear, 0.0, 0.0, {}, at(20000));
    ASSERT_EQ(weak.warnings.size(), 1u) << all_warnings(weak);
    EXPECT_TRUE(any_warning_contains(weak, "1114 m apart")) << all_warnings(weak);
    EXPECT_TRUE(any_warning_contains(weak, "20.0 km")) << all_warnings(weak);
    EXPECT_TRUE(binnacle::observe_leading_line(front, rear, 0.0, 0.0, {}, at(10 * sep - 1)).warnings.empty());
    EXPECT_EQ(binnacle::observe_leading_line(front, rear, 0.0, 0.0, {}, at(10 * sep + 1)).warnings.size(), 1u);
    // Without own position the distance is unknown and there is no such warning.
    EXPECT_TRUE(binnacle::observe_leading_line(front, rear, 0.0, 0.0).warnings.empty());
}

TEST(LeadingLine, RefusesBadInputNamingTheField) {
    const GeoPosition front{60.0, 5.0}, rear{60.01, 5.0};
    const double nan = std::nan("");
    expect_field([&] { (void)binnacle::observe_leading_line(front, front, 0, 0); }, "rear mark");
    expect_field([&] { (void)binnacle::observe_leading_line(front, rear, 0, 0, {}, front); }, "own position");
    expect_field([&] { (void)binnacle::observe_leading_line({nan, 5.0}, rear, 0, 0); }, "latitude", "front mark");
    expect_field([&] { (void)binnacle::observe_leading_line(front, {60.01, nan}, 0, 0); }, "longitude", "rear mark");
    expect_field([&] { (void)binnacle::observe_leading_line(front, rear, 0, 0, {}, GeoPosition{-91.0, 0.0}); },
                 "latitude", "own position");
    expect_field([&] { (void)binnacle::observe_leading_line(front, rear, 400, 0); }, "compass bearing");
    expect_field([&] { (void)binnacle::observe_leading_line(front, rear, 0, HUGE_VAL); }, "variation");
    BearingErrors e;
    e.object_position_m = nan;
    expect_field([&] { (void)binnacle::observe_leading_line(front, rear, 0, 0, e); }, "object position");
}
