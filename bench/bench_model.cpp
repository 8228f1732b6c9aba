// Google Benchmark programs for the deviation model (docs/performance.md).
//
// Inputs are realistic and random (a fixed seed), prepared outside the timed loops: coefficients of an
// adjusted or unadjusted ship (A, D, E within a few degrees, B, C up to ±12°), λ in [0.85, 1.0], courses
// uniform on the circle. Each timed iteration performs ONE operation; the per-call inputs cycle through
// a prepared pool (a power of two, indexed with a mask) so the compiler cannot hoist the work and the
// branch predictor does not see the same course every time.
#include <cstddef>
#include <cstdint>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "binnacle/core/analysis.hpp"
#include "binnacle/core/angle.hpp"
#include "binnacle/core/coefficients.hpp"
#include "binnacle/core/model.hpp"
#include "binnacle/ship/simulator.hpp"
#include "binnacle/core/swing_csv.hpp"
#include "binnacle/core/table.hpp"

namespace {

using namespace binnacle;

constexpr std::size_t kPool = 1024;  // power of two
constexpr std::size_t kMask = kPool - 1;

std::mt19937_64& rng() {
    static std::mt19937_64 r(20261128);
    return r;
}

double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng()); }

/// A realistic ship: degrees as the CLI takes them, converted to the exact (dimensionless) coefficients.
Coefficients random_ship() {
    CoefficientsDeg d;
    d.A = uniform(-1.5, 1.5);
    d.B = uniform(-12.0, 12.0);
    d.C = uniform(-12.0, 12.0);
    d.D = uniform(-3.0, 3.0);
    d.E = uniform(-1.5, 1.5);
    return from_degrees(d);
}

struct ShipCourse {
    Coefficients c;
    double course_rad;
};

std::vector<ShipCourse> ship_course_pool() {
    std::vector<ShipCourse> pool(kPool);
    for (auto& p : pool) p = {random_ship(), uniform(0.0, 2.0 * pi)};
    return pool;
}

// ---- the exact model: closed forms -------------------------------------------------------------

/// δ on a compass course: eq. (1) solved in closed form (the table's and analysis's inner operation).
void BM_DeviationOnCompassCourse(benchmark::State& state) {
    const auto pool = ship_course_pool();
    std::size_t i = 0;
    for (auto _ : state) {
        const ShipCourse& p = pool[i++ & kMask];
        double dev = deviation_on_compass_course(p.c, p.course_rad);
        benchmark::DoNotOptimize(dev);
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_DeviationOnCompassCourse);

/// δ and H_k/(λH) on a magnetic course: the argument and modulus of the complex field.
void BM_SolveOnMagneticCourse(benchmark::State& state) {
    const auto pool = ship_course_pool();
    std::size_t i = 0;
    for (auto _ : state) {
        const ShipCourse& p = pool[i++ & kMask];
        HeadingSolution s = solve_on_magnetic_course(p.c, p.course_rad);
        benchmark::DoNotOptimize(s);
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SolveOnMagneticCourse);

// ---- the simulator (the tests' referee) --------------------------------------------------------

struct PoissonCourse {
    PoissonShip ship;
    double course_rad;
};

std::vector<PoissonCourse> poisson_pool(const EarthField& field) {
    std::vector<PoissonCourse> pool(kPool);
    for (auto& p : pool) p = {PoissonShip::from_coefficients(random_ship(), uniform(0.85, 1.0), field), uniform(0.0, 2.0 * pi)};
    return pool;
}

/// The Poisson ship on a magnetic course: the forward physics, one evaluation (for scale).
void BM_SimulatorOnMagneticCourse(benchmark::State& state) {
    const EarthField field;
    const auto pool = poisson_pool(field);
    std::size_t i = 0;
    for (auto _ : state) {
        const PoissonCourse& p = pool[i++ & kMask];
        SimulatedHeading h = on_magnetic_course(p.ship, field, p.course_rad);
        benchmark::DoNotOptimize(h);
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SimulatorOnMagneticCourse);

/// The Poisson ship steadied on a compass course: bracketing on a 1° grid and bisection (iterative).
/// The same question BM_DeviationOnCompassCourse answers in closed form.
void BM_SimulatorOnCompassCourse(benchmark::State& state) {
    const EarthField field;
    const auto pool = poisson_pool(field);
    std::size_t i = 0;
    for (auto _ : state) {
        const PoissonCourse& p = pool[i++ & kMask];
        SimulatedHeading h = on_compass_course(p.ship, field, p.course_rad);
        benchmark::DoNotOptimize(h);
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SimulatorOnCompassCourse);

// ---- swing analysis ----------------------------------------------------------------------------

/// A noise-free simulated swing on `headings` equally spaced compass courses, with H_k/H: the exact
/// least-squares fit recovers the ship (the case the CLI tests check to 1e-9).
std::vector<Observation> simulated_swing(int headings) {
    const EarthField field;
    const PoissonShip ship = PoissonShip::from_coefficients(random_ship(), uniform(0.85, 1.0), field);
    std::vector<double> courses;
    for (int k = 0; k < headings; ++k) courses.push_back(360.0 * k / headings);
    return simulate_swing(ship, field, courses, SimulationNoise{});
}

/// analyze_swing on a swing of state.range(0) headings: the weighted exact fit, SVD check, residuals,
/// leverages, studentized residuals, λ and the classical formulas.
void BM_AnalyzeSwing(benchmark::State& state) {
    const int headings = static_cast<int>(state.range(0));
    std::vector<std::vector<Observation>> swings;
    for (int s = 0; s < 16; ++s) swings.push_back(simulated_swing(headings));
    std::size_t i = 0;
    for (auto _ : state) {
        SwingAnalysis a = analyze_swing(swings[i++ & 15]);
        benchmark::DoNotOptimize(a);
    }
    state.SetItemsProcessed(state.iterations());
    state.counters["headings"] = headings;
}
BENCHMARK(BM_AnalyzeSwing)->Arg(24)->Arg(8);

// ---- the deviation table -----------------------------------------------------------------------

/// deviation_table(c, 10): 36 closed-form deviations and the rows (one vector allocation).
void BM_DeviationTableStep10(benchmark::State& state) {
    std::vector<Coefficients> ships;
    for (std::size_t s = 0; s < 64; ++s) ships.push_back(random_ship());
    std::size_t i = 0;
    for (auto _ : state) {
        std::vector<TableRow> rows = deviation_table(ships[i++ & 63], 10.0);
        benchmark::DoNotOptimize(rows.data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_DeviationTableStep10);

// ---- the swing file ----------------------------------------------------------------------------

/// read_swing_csv of a 24-line swing (header + 24 observations with hk_ratio, the shortest round-trip
/// decimals that write_swing_csv produces) held in memory; the istringstream is built in the loop.
void BM_ReadSwingCsv24(benchmark::State& state) {
    std::ostringstream out;
    write_swing_csv(out, simulated_swing(24));
    const std::string text = out.str();
    for (auto _ : state) {
        std::istringstream in(text);
        std::vector<Observation> obs = read_swing_csv(in, "bench.csv");
        benchmark::DoNotOptimize(obs.data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations());
    state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(text.size()));
}
BENCHMARK(BM_ReadSwingCsv24);

}  // namespace
