// Shared by qmap_bench (Google Benchmark, ns per point) and qmap_points
// (a fixed number of points, for callgrind's instruction counts): the
// 4096 test points and the Q-maps of each case.
#pragma once

#include <qmap/qmap.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace qmap_bench {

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

inline const std::vector<ShadeInput>& points() {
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

inline QMapParams plain() {
    QMapParams p;  // three default slab sets, cross-hatch, black on white
    p.objectFromQmap = Transform::scale(Vec3(0.1));
    return p;
}

inline QMapParams full(double fractureSamples, double seed) {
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

// The cases, by name: plain (slabs only), full (squiggle + fracture + three
// marks), stack4 (four full models), photoreal (in and out alike: G skipped).
inline Stack makeCase(const std::string& name, double fractureSamples = 4) {
    if (name == "plain") return Stack({QMap(plain())});
    if (name == "full") return Stack({QMap(full(fractureSamples, 1))});
    if (name == "stack4") return Stack({QMap(full(4, 1)), QMap(full(4, 11)), QMap(full(4, 21)), QMap(full(4, 31))});
    QMapParams p = full(4, 1);  // photoreal
    p.in.operator1 = p.out.operator1 = static_cast<double>(Op::BAlone);
    p.in.operator2 = p.out.operator2 = static_cast<double>(Op::AAlone);
    return Stack({QMap(p)});
}

}  // namespace qmap_bench
