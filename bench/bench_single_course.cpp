// Benchmarks of the single-course method (docs/performance.md): one exact actualization, and Monte Carlo
// trials per second through the exact solution.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "binnacle/single_course/accuracy.hpp"
#include "binnacle/core/angle.hpp"
#include "binnacle/ship/simulator.hpp"
#include "binnacle/single_course/single_course.hpp"

namespace {
using namespace binnacle;

struct Case {
    CompassTable table;
    SingleCourseObservation obs;
};

/// 256 realistic cases: a ship's table, and its drifted self observed on a random compass course.
std::vector<Case> cases() {
    std::mt19937_64 rng(20261212);
    std::uniform_real_distribution<double> u(-1.0, 1.0), course(0.0, 360.0);
    const EarthField field{18000, 45000};
    std::vector<Case> out;
    while (out.size() < 256) {
        PoissonShip s;
        s.a = -0.06 + 0.03 * u(rng), s.e = -0.09 + 0.03 * u(rng), s.b = 0.01 * u(rng), s.d = 0.01 * u(rng);
        s.c = 0.01 * u(rng), s.f = 0.01 * u(rng), s.P = 800 * u(rng), s.Q = 800 * u(rng);
        PoissonShip drifted = s;
        drifted.P += 1000 * u(rng), drifted.Q += 1000 * u(rng);
        const double kk = course(rng);
        const SimulatedHeading h = on_compass_course(drifted, field, deg_to_rad(kk));
        out.push_back({{s.coefficients(field), s.lambda()}, {kk, rad_to_deg(h.deviation_rad), h.hk_ratio}});
    }
    return out;
}

void BM_Actualize(benchmark::State& state) {
    const auto cs = cases();
    std::size_t i = 0;
    for (auto _ : state) {
        const Case& c = cs[i++ & 255];
        benchmark::DoNotOptimize(actualize(c.table, c.obs));
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Actualize);

void BM_RestoreBC(benchmark::State& state) {
    const auto cs = cases();
    std::size_t i = 0;
    for (auto _ : state) {
        const Case& c = cs[i++ & 255];
        benchmark::DoNotOptimize(restore_b_c(c.table.coefficients, c.table.lambda, deg_to_rad(c.obs.compass_course_deg),
                                             deg_to_rad(c.obs.deviation_deg), c.obs.hk_ratio));
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_RestoreBC);

/// Monte Carlo trials per second: one call of 2^20 trials per iteration, on 1 and on 2 threads.
void BM_MonteCarlo(benchmark::State& state) {
    const auto cs = cases();
    const ActualizeErrors e;  // the seed's levels: 0.5°, 1 %, 1 %, 1 %
    const long long trials = 1 << 20;
    for (auto _ : state)
        benchmark::DoNotOptimize(monte_carlo(cs[0].table, cs[0].obs, e, trials, 1, static_cast<unsigned>(state.range(0))));
    state.SetItemsProcessed(state.iterations() * trials);
}
BENCHMARK(BM_MonteCarlo)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
