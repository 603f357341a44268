// ns per shading point for libqmap (Google Benchmark). Each iteration shades
// the next of 4096 precomputed random points (positions on a sphere, normals,
// light of every intensity), so branches do not settle into one pattern.
//   qmap_bench                   all cases
//   qmap_bench --benchmark_filter=Full
// The cases live in bench_cases.h, shared with qmap_points (instruction counts).
#include "bench_cases.h"

#include <benchmark/benchmark.h>

namespace {

using namespace qmap_bench;

void run(benchmark::State& state, const Stack& stack, const std::vector<ShadeInput>& pts = points()) {
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(stack.shade(pts[i]));
        i = (i + 1) & 4095;
    }
    state.counters["table_KiB"] = static_cast<double>(stack[0].tableBytes()) / 1024.0;
}

void BM_PlainSlabs(benchmark::State& state) { run(state, makeCase("plain")); }

void BM_FullModel(benchmark::State& state) {
    run(state, makeCase("full", static_cast<double>(state.range(0))));
}

void BM_PlainFiltered(benchmark::State& state) { run(state, makeCase("plainf"), filteredPoints()); }

void BM_FullFiltered(benchmark::State& state) { run(state, makeCase("fullf"), filteredPoints()); }

void BM_StackOfFour(benchmark::State& state) { run(state, makeCase("stack4")); }

void BM_Photoreal(benchmark::State& state) { run(state, makeCase("photoreal")); }

}  // namespace

BENCHMARK(BM_PlainSlabs);
BENCHMARK(BM_FullModel)->ArgName("fracture_samples")->Arg(4)->Arg(16);
BENCHMARK(BM_PlainFiltered);
BENCHMARK(BM_FullFiltered);
BENCHMARK(BM_StackOfFour);
BENCHMARK(BM_Photoreal);
BENCHMARK_MAIN();
