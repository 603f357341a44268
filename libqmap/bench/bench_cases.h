// Shared by qmap_bench (Google Benchmark, ns per point) and qmap_points
// (a fixed number of points, for callgrind's instruction counts): the
// 4096 test points and the Q-maps of each case.
#pragma once

#include <qmap/qmap.h>
#include <qmap/stack.h>

#include "test_models.h"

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

// The same points seen by a camera ray with a pixel footprint (filter on):
// unit directions toward the surface (n . v < 0) at angles of incidence up
// to about 70 degrees, and footprints of 0.002 to 0.012 object units, pixel
// sized against the cases' gaps (0.1 object units for plain, 0.05 to 0.2 for
// full), so that 20 to 50% of the points have a footprint that reaches a
// slab edge (the filtered path proper); the rest take the quick exit.
inline const std::vector<ShadeInput>& filteredPoints() {
    static const std::vector<ShadeInput> pts = [] {
        Rng rng{4242};
        std::vector<ShadeInput> v = points();
        for (ShadeInput& in : v) {
            const Vec3& n = in.normal;  // unit
            Vec3 u;  // a random unit tangent
            do {
                const Vec3 t(2 * rng.next() - 1, 2 * rng.next() - 1, 2 * rng.next() - 1);
                u = t - n * (t.x * n.x + t.y * n.y + t.z * n.z);
            } while (u.x * u.x + u.y * u.y + u.z * u.z < 1e-4);
            u /= std::sqrt(u.x * u.x + u.y * u.y + u.z * u.z);
            const Vec3 d = u * (2.75 * rng.next()) - n;  // tan(incidence) in [0, 2.75]: up to 70 degrees
            in.direction = d / std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
            in.footprint = 0.002 + 0.010 * rng.next();
        }
        return v;
    }();
    return pts;
}

inline QMapParams plain() {
    QMapParams p;  // three default slab sets, cross-hatch, black on white
    p.objectFromQMap = Transform::scale(Vec3(0.1));
    return p;
}

// The benchmark's full model: marks at scale 0.1.
inline QMapParams full(double fractureSamples, double seed) { return test::fullModel(fractureSamples, seed, 0.1); }

// The cases, by name: plain (slabs only), full (squiggle + fracture + three
// marks), stack4 (four full models), photoreal (in and out alike: G skipped);
// plainf and fullf: plain and full shading filteredPoints() (filter on, the
// default, with a footprint); plainframe, plainframef, fullframe and
// fullframef: the same four with a frame that rotates over three bands of I
// (the adaptive path, section 5.1.1 of the reference); plaintone and
// plainftone: plain and plainf with tone-true marks (section 5.10).
inline bool isCase(const std::string& name) {
    return name == "plain" || name == "plainf" || name == "full" || name == "fullf" || name == "stack4" ||
           name == "photoreal" || name == "plainframe" || name == "plainframef" || name == "fullframe" ||
           name == "fullframef" || name == "plaintone" || name == "plainftone";
}
inline bool filteredCase(const std::string& name) {
    return name == "plainf" || name == "fullf" || name == "plainframef" || name == "fullframef" || name == "plainftone";
}
inline QMapParams withRotatingFrame(QMapParams p) {
    p.frameAdaptation.rotateBase = Vec3(0.0, 15.0, 30.0);
    p.frameAdaptation.rotateBands = 3.0;
    return p;
}
inline const std::vector<ShadeInput>& pointsOf(const std::string& name) {
    return filteredCase(name) ? filteredPoints() : points();
}
inline Stack makeCase(const std::string& name, double fractureSamples = 4) {
    if (name == "plain" || name == "plainf") return Stack({QMap(plain())});
    if (name == "plaintone" || name == "plainftone") {
        QMapParams p = plain();
        p.tone.on = true;
        return Stack({QMap(p)});
    }
    if (name == "full" || name == "fullf") return Stack({QMap(full(fractureSamples, 1))});
    if (name == "plainframe" || name == "plainframef") return Stack({QMap(withRotatingFrame(plain()))});
    if (name == "fullframe" || name == "fullframef") return Stack({QMap(withRotatingFrame(full(fractureSamples, 1)))});
    if (name == "stack4") return Stack({QMap(full(4, 1)), QMap(full(4, 11)), QMap(full(4, 21)), QMap(full(4, 31))});
    QMapParams p = full(4, 1);  // photoreal
    p.in.operator1 = p.out.operator1 = static_cast<double>(Op::BAlone);
    p.in.operator2 = p.out.operator2 = static_cast<double>(Op::AAlone);
    return Stack({QMap(p)});
}

}  // namespace qmap_bench
