// Helpers shared by the unit tests: a fixed-seed generator and stock params.
#pragma once

#include <qmap/qmap.h>

#include "test_models.h"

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

}  // namespace qmap::test
