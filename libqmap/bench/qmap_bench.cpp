// ns per shading point for libqmap (Google Benchmark). Each iteration shades
// the next of 4096 precomputed random points (positions on a sphere, normals,
// light of every intensity), so branches do not settle into one pattern.
//   qmap_bench                   all cases
//   qmap_bench --benchmark_filter=Full
#include <qmap/qmap.h>

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace {

using namespace qmap;

// splitmix64: deterministic points without <random> distributions.
struct Rng {
    std::uint64_t s;
    double next() {
        std::uint64_t x = (s += 0x9E3779B97F4A7C15ull);
        x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
        x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
        return static_cast<double>((x ^ (x >> 31)) >> 11) * 0x1.0p-53;
    }
};

const std::vector<ShadeInput>& points() {
    static const std::vector<ShadeInput> pts = [] {
        Rng rng{42};
        std::vector<ShadeInput> v;
        for (int i = 0; i < 4096; ++i) {
            Vec3 n;
            do n = Vec3(2 * rng.next() - 1, 2 * rng.next() - 1, 2 * rng.next() - 1);
            while (n.x * n.x + n.y * n.y + n.z * n.z > 1.0 || n.x * n.x + n.y * n.y + n.z * n.z < 1e-6);
            n /= std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
            const double I = rng.next();
            v.push_back(ShadeInput{2.0 * n, n, Rgb{I, 0.8 * I, 0.6 * I}, Rgb{0.7, 0.5, 0.3}, 1.0});
        }
        return v;
    }();
    return pts;
}

QMapParams plain() {
    QMapParams p;  // three default slab sets, cross-hatch, black on white
    p.objectFromQmap = Transform::scale(Vec3(0.1));
    return p;
}

QMapParams full(double fractureSamples, double seed) {
    QMapParams p;
    p.objectFromQmap = Transform::scale(Vec3(0.1)).followedBy(Transform::rotate(Vec3(10, 20, 30)));
    p.squiggle.amplitude = Adaptive{0.1, 2.0, 2.0};
    p.squiggle.wavelength = Adaptive{0.7, 1.0, 0.0};
    p.squiggle.amplitudeNoise = NoiseBoxParams{0.5, 1.5, 8.0, 4.0, seed};
    p.squiggle.wavelengthNoise = NoiseBoxParams{0.8, 1.2, 8.0, 4.0, seed + 1};
    p.fracture = FractureParams{15.0, 4.0, fractureSamples, seed + 2};
    p.gap = Adaptive{0.5, 2.0, 3.0};
    p.width = Adaptive{0.1, 2.0, 3.0};
    p.marks = {"11111111", "01111111", "00000001"};
    p.out.colourMap = {ColourMapEntry{0.0, Rgb{0.2, 0.2, 0.3}, 1.0}, ColourMapEntry{1.0, Rgb{1, 1, 0.9}, 1.0}};
    p.out.operator2 = static_cast<double>(Op::AOverB);
    return p;
}

void run(benchmark::State& state, const Stack& stack) {
    const std::vector<ShadeInput>& pts = points();
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(stack.shade(pts[i]));
        i = (i + 1) & 4095;
    }
    state.counters["table_KiB"] = static_cast<double>(stack[0].tableBytes()) / 1024.0;
}

void BM_PlainSlabs(benchmark::State& state) { run(state, Stack({QMap(plain())})); }

void BM_FullModel(benchmark::State& state) {
    run(state, Stack({QMap(full(static_cast<double>(state.range(0)), 1))}));
}

void BM_StackOfFour(benchmark::State& state) {
    run(state, Stack({QMap(full(4, 1)), QMap(full(4, 11)), QMap(full(4, 21)), QMap(full(4, 31))}));
}

void BM_Photoreal(benchmark::State& state) {
    QMapParams p = full(4, 1);
    p.in.operator1 = p.out.operator1 = static_cast<double>(Op::BAlone);
    p.in.operator2 = p.out.operator2 = static_cast<double>(Op::AAlone);
    run(state, Stack({QMap(p)}));
}

}  // namespace

BENCHMARK(BM_PlainSlabs);
BENCHMARK(BM_FullModel)->ArgName("fracture_samples")->Arg(4)->Arg(16);
BENCHMARK(BM_StackOfFour);
BENCHMARK(BM_Photoreal);
BENCHMARK_MAIN();
