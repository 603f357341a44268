// Helpers shared by the unit tests: a fixed-seed generator and stock params.
#pragma once

#include <qmap/qmap.h>

#include <cstdint>
#include <random>

namespace qmap::test {

// std::mt19937_64's raw output is fixed by the standard (distributions are
// not), so these numbers are the same everywhere.
class Random {
public:
    explicit Random(std::uint64_t seed = 12345) : engine_(seed) {}
    double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }  // [0, 1)
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    Vec3 vec(double lo, double hi) { return Vec3(uniform(lo, hi), uniform(lo, hi), uniform(lo, hi)); }
    Vec3 unit() {
        for (;;) {
            const Vec3 v = vec(-1.0, 1.0);
            const double l2 = v.x * v.x + v.y * v.y + v.z * v.z;
            if (l2 > 1e-6 && l2 <= 1.0) return v / std::sqrt(l2);
        }
    }
    Colour premultiplied() {
        const double a = uniform();
        return premultiply(Rgb{uniform(), uniform(), uniform()}, a);
    }
private:
    std::mt19937_64 engine_;
};

inline double op(Op o) { return static_cast<double>(o); }

// The photoreal case: in and out both (B_ALONE, A_ALONE), so X' = L, Y' = L.
inline void makePhotoreal(QMapParams& p) {
    p.in.operator1 = p.out.operator1 = op(Op::BAlone);
    p.in.operator2 = p.out.operator2 = op(Op::AAlone);
}

// Every stage on: squiggle with noise boxes, fracture, three adapted sets,
// three marks, a colour map.
inline QMapParams fullModel(double fractureSamples = 4.0, double seed = 1.0) {
    QMapParams p;
    p.objectFromQmap = Transform::scale(Vec3(0.25)).followedBy(Transform::rotate(Vec3(10.0, 20.0, 30.0)));
    p.squiggle.amplitude = Adaptive{0.1, 2.0, 2.0};
    p.squiggle.wavelength = Adaptive{0.7, 1.0, 0.0};
    p.squiggle.amplitudeNoise = NoiseBoxParams{0.5, 1.5, 8.0, 4.0, seed};
    p.squiggle.wavelengthNoise = NoiseBoxParams{0.8, 1.2, 8.0, 4.0, seed + 1.0};
    p.fracture = FractureParams{15.0, 4.0, fractureSamples, seed + 2.0};
    p.gap = Adaptive{0.5, 2.0, 3.0};
    p.width = Adaptive{0.1, 2.0, 3.0};
    p.marks = {"11111111", "01111111", "00000001"};
    p.in.colour = Colour{0.0, 0.0, 0.0, 1.0};
    p.out.colourMap = {ColourMapEntry{0.0, Rgb{0.2, 0.2, 0.3}, 1.0}, ColourMapEntry{1.0, Rgb{1.0, 1.0, 0.9}, 0.5}};
    p.out.operator2 = op(Op::AOverB);
    return p;
}

}  // namespace qmap::test
