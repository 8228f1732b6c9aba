// table.hpp: the deviation table and its largest deviation, refereed by the simulator.
#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "random_ship.hpp"

#include "binnacle/core/angle.hpp"
#include "binnacle/core/error.hpp"
#include "binnacle/ship/simulator.hpp"
#include "binnacle/core/table.hpp"

namespace {

using binnacle::Coefficients;
using binnacle::deg_to_rad;
using binnacle::EarthField;
using binnacle::InputError;
using binnacle::PoissonShip;
using binnacle::rad_to_deg;
using binnacle::TableEntry;

using binnacle::testing::random_scenario;
using binnacle::testing::Scenario;

/// |a − b| for two courses in degrees, across north.
double course_gap(double a, double b) { return std::fabs(binnacle::wrap_180(a - b)); }

TEST(Table, RowCountsAndCourses) {
    const Coefficients c{0.01, 0.05, -0.03, 0.02, 0.005};
    struct Case {
        double step;
        std::size_t rows;
    };
    for (const Case k : {Case{15, 24}, Case{10, 36}, Case{180, 2}, Case{0.5, 720}, Case{7.5, 48}, Case{1, 360},
                         Case{120, 3}}) {
        SCOPED_TRACE(k.step);
        for (TableEntry entry : {TableEntry::compass, TableEntry::magnetic}) {
            const auto rows = binnacle::deviation_table(c, k.step, entry);
            ASSERT_EQ(rows.size(), k.rows);
            for (std::size_t i = 0; i < rows.size(); ++i) {
                const double course = static_cast<double>(i) * k.step;
                EXPECT_NEAR(entry == TableEntry::compass ? rows[i].compass_course_deg : rows[i].magnetic_course_deg,
                            course, 1e-12);
            }
        }
    }
}

TEST(Table, CompassEntryAgreesWithTheSimulator) {
    std::mt19937_64 rng(0x5eed0601);
    for (int i = 0; i < 8; ++i) {
        const Scenario s = random_scenario(rng);
        const auto rows = binnacle::deviation_table(s.ship.coefficients(s.field), i % 2 ? 15.0 : 10.0);
        ASSERT_EQ(rows.size(), i % 2 ? 24u : 36u);
        for (const auto& r : rows) {
            const auto sim = binnacle::on_compass_course(s.ship, s.field, deg_to_rad(r.compass_course_deg));
            EXPECT_NEAR(r.deviation_deg, rad_to_deg(sim.deviation_rad), 1e-10) << r.compass_course_deg;
            EXPECT_LT(course_gap(r.magnetic_course_deg, rad_to_deg(sim.magnetic_course_rad)), 1e-10);
            EXPECT_GE(r.magnetic_course_deg, 0.0);
            EXPECT_LT(r.magnetic_course_deg, 360.0);
        }
    }
}

TEST(Table, MagneticEntryGivesTheCompassCourseToSteer) {
    std::mt19937_64 rng(0x5eed0602);
    for (int i = 0; i < 8; ++i) {
        const Scenario s = random_scenario(rng);
        const auto rows = binnacle::deviation_table(s.ship.coefficients(s.field), 10.0, TableEntry::magnetic);
        ASSERT_EQ(rows.size(), 36u);
        for (const auto& r : rows) {
            const auto sim = binnacle::on_magnetic_course(s.ship, s.field, deg_to_rad(r.magnetic_course_deg));
            EXPECT_NEAR(r.deviation_deg, rad_to_deg(sim.deviation_rad), 1e-10) << r.magnetic_course_deg;
            EXPECT_LT(course_gap(r.compass_course_deg, rad_to_deg(sim.compass_course_rad)), 1e-10);
            // compass course to steer + deviation = magnetic course
            EXPECT_LT(course_gap(r.compass_course_deg + r.deviation_deg, r.magnetic_course_deg), 1e-12);
            EXPECT_GE(r.compass_course_deg, 0.0);
            EXPECT_LT(r.compass_course_deg, 360.0);
        }
    }
}

TEST(Table, RefusesStepsThatDoNotDivideTheCircle) {
    const Coefficients c{0.01, 0.05, -0.03, 0.02, 0.005};
    for (double step : {7.0, 0.0, -5.0, 200.0, 360.0, 11.0, 180.0001, std::numeric_limits<double>::quiet_NaN(),
                        std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()}) {
        SCOPED_TRACE(step);
        EXPECT_THROW((void)binnacle::deviation_table(c, step), InputError);
        EXPECT_THROW((void)binnacle::deviation_table(c, step, TableEntry::magnetic), InputError);
    }
    try {
        (void)binnacle::deviation_table(c, 7.0);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "step");
    }
}

TEST(Table, RefusesAStepTooSmallForATable) {
    const Coefficients c{0.01, 0.05, -0.03, 0.02, 0.005};
    EXPECT_THROW((void)binnacle::deviation_table(c, 1e-7), InputError);
    EXPECT_THROW((void)binnacle::deviation_table(c, 1e-300), InputError);
}

TEST(Table, UnphysicalShipIsADomainError) {
    EXPECT_THROW((void)binnacle::deviation_table({0, 1.5, 0, 0, 0}, 10.0), binnacle::DomainError);
    EXPECT_THROW((void)binnacle::largest_deviation({0, 1.5, 0, 0, 0}), binnacle::DomainError);
}

/// The largest |δ| of the simulated ship by brute force: a 0.001° scan of magnetic courses (the curve
/// (KK(θ), δ(θ)) is the same curve as δ(KK), so its maximum is the same), then refined by bisection on
/// the sign of the slope of |δ(θ)| within ±0.001° of the best sample: far finer than the 1e-6° asked.
struct Brute {
    double deviation_deg = 0;
    double compass_course_deg = 0;
};
Brute brute_force_largest(const Scenario& s) {
    auto absdev = [&](double theta) { return std::fabs(binnacle::on_magnetic_course(s.ship, s.field, theta).deviation_rad); };
    double best = -1, at = 0;
    for (int i = 0; i < 360000; ++i) {
        const double theta = deg_to_rad(i * 0.001), v = absdev(theta);
        if (v > best) {
            best = v;
            at = theta;
        }
    }
    double lo = at - deg_to_rad(0.001), hi = at + deg_to_rad(0.001);
    for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (lo + hi), h = 1e-9;
        if (absdev(mid + h) > absdev(mid - h)) lo = mid;
        else hi = mid;
    }
    const auto top = binnacle::on_magnetic_course(s.ship, s.field, 0.5 * (lo + hi));
    Brute b;
    b.deviation_deg = rad_to_deg(top.deviation_rad);
    b.compass_course_deg = rad_to_deg(top.compass_course_rad);
    if (std::fabs(top.deviation_rad) < best) {  // never worse than the best sample
        const auto g = binnacle::on_magnetic_course(s.ship, s.field, at);
        b.deviation_deg = rad_to_deg(g.deviation_rad);
        b.compass_course_deg = rad_to_deg(g.compass_course_rad);
    }
    return b;
}

TEST(Table, LargestDeviationAgreesWithABruteForceScan) {
    std::mt19937_64 rng(0x5eed0603);
    for (int i = 0; i < 6; ++i) {
        const Scenario s = random_scenario(rng);
        const Coefficients c = s.ship.coefficients(s.field);
        const Brute b = brute_force_largest(s);
        const auto got = binnacle::largest_deviation(c, 3.0);
        EXPECT_NEAR(got.deviation_deg, b.deviation_deg, 1e-9);  // asked: 1e-6°; both are far better
        EXPECT_LT(course_gap(got.compass_course_deg, b.compass_course_deg), 0.01);
        // The reported course really shows the reported deviation.
        const auto sim = binnacle::on_compass_course(s.ship, s.field, deg_to_rad(got.compass_course_deg));
        EXPECT_NEAR(rad_to_deg(sim.deviation_rad), got.deviation_deg, 1e-9);
        EXPECT_EQ(got.limit_deg, 3.0);
        EXPECT_EQ(got.within_limit, std::fabs(got.deviation_deg) <= 3.0);
        const double a = std::fabs(got.deviation_deg);
        EXPECT_TRUE(binnacle::largest_deviation(c, a + 0.01).within_limit);
        EXPECT_FALSE(binnacle::largest_deviation(c, a - 0.01).within_limit);
    }
}

TEST(Table, LargestDeviationHandValues) {
    // B only: sin δ = B sin KK, largest at 090°: asin 0.2 = 11.536959032815489°.
    const auto b = binnacle::largest_deviation({0, 0.2, 0, 0, 0});
    EXPECT_NEAR(b.deviation_deg, 11.536959032815489, 1e-9);
    EXPECT_NEAR(b.compass_course_deg, 90.0, 1e-3);
    EXPECT_FALSE(b.within_limit);
    // A and C: sin δ − A cos δ = C cos KK, i.e. δ = atan A + asin(C cos KK / √(1 + A²)); with A and C both
    // negative the largest |δ| is on 000°: across north for the grid and the golden-section search.
    const double A = -0.01, C = -0.04;
    const auto c = binnacle::largest_deviation({A, 0, C, 0, 0}, 3.0);
    EXPECT_NEAR(c.deviation_deg, rad_to_deg(std::atan(A) + std::asin(C / std::sqrt(1 + A * A))), 1e-9);
    EXPECT_LT(course_gap(c.compass_course_deg, 0.0), 1e-3);
    EXPECT_TRUE(c.within_limit);  // 2.87°
    // A ship within the Register's 3°.
    const auto small = binnacle::largest_deviation({0.005, 0.02, 0.01, 0.005, -0.005});
    EXPECT_TRUE(small.within_limit);
    EXPECT_LT(std::fabs(small.deviation_deg), 3.0);
}

TEST(Table, TextAndCsv) {
    const Coefficients c{0.0, deg_to_rad(3.5), 0.0, 0.0, 0.0};
    const auto rows = binnacle::deviation_table(c, 90.0);
    ASSERT_EQ(rows.size(), 4u);
    const std::string csv = binnacle::format_table_csv(rows, 2);
    std::istringstream in(csv);
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "compass_course,deviation,magnetic_course");
    std::vector<std::string> lines;
    while (std::getline(in, line)) lines.push_back(line);
    ASSERT_EQ(lines.size(), 4u);
    // δ on 090° is asin(sin 3.5°) = 3.5°: "90.00,3.50,93.50"; on 270° it is −3.5°.
    EXPECT_EQ(lines[0], "0.00,0.00,0.00");
    EXPECT_EQ(lines[1], "90.00,3.50,93.50");
    EXPECT_EQ(lines[3], "270.00,-3.50,266.50");
    const std::string text = binnacle::format_table_text(rows, TableEntry::compass, 1);
    EXPECT_NE(text.find("090.0\xC2\xB0"), std::string::npos) << text;
    EXPECT_NE(text.find("3.5\xC2\xB0" "E"), std::string::npos) << text;
    EXPECT_NE(text.find("3.5\xC2\xB0" "W"), std::string::npos) << text;
    EXPECT_NE(text.find("093.5\xC2\xB0"), std::string::npos) << text;
    EXPECT_EQ(text.find("-0.0"), std::string::npos) << text;
    const std::string mtext =
        binnacle::format_table_text(binnacle::deviation_table(c, 90.0, TableEntry::magnetic), TableEntry::magnetic, 1);
    EXPECT_NE(mtext.find("compass to steer"), std::string::npos) << mtext;
}

}  // namespace
