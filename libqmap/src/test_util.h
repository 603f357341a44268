// Helpers shared by the unit tests: a fixed-seed generator and stock params.
#pragma once

#include <qmap/qmap.h>
#include <qmap/stack.h>
#include <qmap/validate.h>

#include "test_models.h"

#include <cstdint>
#include <random>
#include <string>
#include <thread>
#include <vector>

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

// Shades `inputs` on one thread, then on two (every other input each), and
// returns the index of the first point where they differ, or -1.
inline long firstThreadMismatch(const Stack& s, const std::vector<ShadeInput>& inputs) {
    std::vector<Colour> single(inputs.size()), threaded(inputs.size());
    for (std::size_t i = 0; i < inputs.size(); ++i) single[i] = s.shade(inputs[i]);
    auto work = [&](std::size_t first) {
        for (std::size_t i = first; i < inputs.size(); i += 2) threaded[i] = s.shade(inputs[i]);
    };
    std::thread a(work, 0), b(work, 1);
    a.join();
    b.join();
    for (std::size_t i = 0; i < inputs.size(); ++i)
        if (!(threaded[i] == single[i])) return static_cast<long>(i);
    return -1;
}

// validate(p)'s one problem's message, or how many problems there were.
inline std::string onlyProblem(const QMapParams& p) {
    const std::vector<Problem> problems = validate(p);
    return problems.size() == 1 ? problems[0].message : std::to_string(problems.size()) + " problems";
}

// The photoreal case: in and out both (B_ALONE, A_ALONE), so X' = L, Y' = L.
inline void makePhotoreal(QMapParams& p) {
    p.in.operator1 = p.out.operator1 = op(Op::BAlone);
    p.in.operator2 = p.out.operator2 = op(Op::AAlone);
}

}  // namespace qmap::test
