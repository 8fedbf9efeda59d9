// Google Benchmark of the fused fluid pair pass alone (docs/performance.md): the pass over
// blocks of four (what the stepper runs) against the scalar path over the stored active pairs (the tests'
// reference, tests/fluid_pair_reference.hpp), on a jittered square lattice disc at h = 1.2 Delta with the fresh
// cell's spacing.
// Reports s_per_pair, the wall time per pair within 2h (printed with an SI prefix: 4.5n = 4.5 ns). Not a
// test: it prints numbers and asserts nothing.
//   build/bin/pair_pass_bench [--benchmark_repetitions=5]
#include <benchmark/benchmark.h>

#include <cstdint>
#include <vector>

#include "../fluid_pair_reference.hpp"
#include "engine/step/fluid_pair_pass.hpp"
#include "engine/step/neighbour_search.hpp"
#include "engine/core/world.hpp"

namespace {

using namespace cellsim;

constexpr double kSpacing_m = 1.4e-6;

// A disc of `radius` spacings, row by row as engine/scene/setup.cpp lays out the lattice, every particle moved by up
// to 0.2 spacings; velocities, densities and pressure terms vary per particle (deterministic).
struct Disc {
    World world;
    std::vector<double> pressure_coeff;
    NeighbourSearch search{0.15 * 1.2 * kSpacing_m};

    explicit Disc(int radius) {
        std::uint64_t state = 12345;
        auto next = [&state] {  // in [-1, 1)
            state = state * 6364136223846793005ull + 1442695040888963407ull;
            return static_cast<double>(state >> 11) / static_cast<double>(1ull << 52) - 1.0;
        };
        World& w = world;
        w.smoothing_length_m = 1.2 * kSpacing_m;
        w.height_m = 100e-6;
        auto& f = w.fluid;
        for (int j = -radius; j <= radius; ++j)
            for (int i = -radius; i <= radius; ++i)
                if (i * i + j * j <= radius * radius) {
                    f.x.push_back((i + 0.2 * next()) * kSpacing_m);
                    f.y.push_back((j + 0.2 * next()) * kSpacing_m);
                }
        const std::size_t n = f.x.size();
        for (auto* v : {&f.vx_pred, &f.vy_pred, &f.rho_pred, &f.mass, &f.drho, &f.fx, &f.fy}) v->assign(n, 0.0);
        pressure_coeff.resize(n);
        for (std::size_t a = 0; a < n; ++a) {
            f.vx_pred[a] = 1e-3 * next();
            f.vy_pred[a] = 1e-3 * next();
            f.rho_pred[a] = 1000.0 * (1.0 + 0.01 * next());
            f.mass[a] = 1000.0 * kSpacing_m * kSpacing_m * w.height_m;
            pressure_coeff[a] = f.mass[a] * 2e5 / 1e6;
        }
        w.request.fluid_blocks = true;
        w.request.fluid_pairs = true;  // the stored active pairs too, for the scalar path
        w.pair_terms.continuity = w.pair_terms.pressure = w.pair_terms.viscosity = true;
        w.pair_terms.pressure_coeff = pressure_coeff.data();
        w.pair_terms.viscosity_Pa_s = 1e-3;
        search.update(w);
    }
};

// Radii giving about 500, 2000 and 8000 particles.
constexpr int kRadii[] = {12, 25, 50};

void blocksOfFour(benchmark::State& st) {
    Disc d(static_cast<int>(st.range(0)));
    FluidPairPass pass;
    for (auto _ : st) {
        pass.run(d.world, nullptr);
        benchmark::DoNotOptimize(d.world.fluid.fx.data());
    }
    st.counters["particles"] = static_cast<double>(d.world.fluid.size());
    st.counters["s_per_pair"] = benchmark::Counter(static_cast<double>(pass.activePairs()),
                                                    benchmark::Counter::kIsIterationInvariantRate |
                                                        benchmark::Counter::kInvert);
}

void storedPairsScalar(benchmark::State& st) {
    Disc d(static_cast<int>(st.range(0)));
    for (auto _ : st) {
        test::referencePairSums(d.world, d.world.pair_terms);
        benchmark::DoNotOptimize(d.world.fluid.fx.data());
    }
    st.counters["particles"] = static_cast<double>(d.world.fluid.size());
    st.counters["s_per_pair"] = benchmark::Counter(static_cast<double>(d.world.fluid_pairs.count),
                                                    benchmark::Counter::kIsIterationInvariantRate |
                                                        benchmark::Counter::kInvert);
}

BENCHMARK(blocksOfFour)->Arg(kRadii[0])->Arg(kRadii[1])->Arg(kRadii[2]);
BENCHMARK(storedPairsScalar)->Arg(kRadii[0])->Arg(kRadii[1])->Arg(kRadii[2]);

}  // namespace

BENCHMARK_MAIN();
