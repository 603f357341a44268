// R's step of G's general path (Eq. 5, and Eq. 10 through R), shared by
// the fixed and the adaptive frames' instances so that both take it alike.
#pragma once

#include "isa_path.h"  // QMAP_ISA_BEGIN

#include <qmap/slab_set.h>
#include <qmap/squiggle.h>

#include "band_table.h"
#include "fastmath.h"
#include "tables.h"

namespace qmap::detail {
QMAP_ISA_BEGIN

// Eq. 10 through R (warpedWidthChange): each set's change of its width
// factor at y, the point before R, with unit normal n; null when R does not
// bend the slabs here (no squiggle, a = 0 in this band, or no Eq. 10).
static bool bendsSlabs(const Tables& t, const Band& b, bool adjust) {
    return adjust && !t.squiggle.identity() && b.amplitude != 0.0;
}
// warpedWidthChange(J, m_s, n) of each set s, written once for a lane type
// (double, or Double2 for sets 0 and 1 at a time, set 2 alone) with glm's
// order of operations: g = m + (J^T m), |g x n| - |m x n|.
static const double* widthChanges(const Tables& t, const Mat3& J, const Vec3& n, double* change) {
    auto length = [](auto x, auto y, auto z) { return sqrtLanes((x * x + y * y) + z * z); };
    auto crossLength = [&](auto x, auto y, auto z) {  // |(x, y, z) x n|
        return length(y * n.z - n.y * z, z * n.x - n.z * x, x * n.y - n.x * y);
    };
    auto of = [&](auto mx, auto my, auto mz) {
        const auto gx = mx + ((J[0][0] * mx + J[0][1] * my) + J[0][2] * mz);
        const auto gy = my + ((J[1][0] * mx + J[1][1] * my) + J[1][2] * mz);
        const auto gz = mz + ((J[2][0] * mx + J[2][1] * my) + J[2][2] * mz);
        return crossLength(gx, gy, gz) - crossLength(mx, my, mz);
    };
    const int count = t.slabs.count();
#if defined(__GNUC__) && defined(__AVX2__)  // the AVX2 path: the three sets as lanes (lane 3 idle)
    const Vec3 &m0 = t.slabs[0].normal, &m1 = t.slabs[1].normal, &m2 = t.slabs[2].normal;
    const Double4 c = of(Double4{m0.x, m1.x, m2.x, m2.x}, Double4{m0.y, m1.y, m2.y, m2.y}, Double4{m0.z, m1.z, m2.z, m2.z});
    for (int s = 0; s < count; ++s) change[s] = c[s];
#elif defined(__GNUC__)
    const Vec3 &m0 = t.slabs[0].normal, &m1 = t.slabs[1].normal;  // (unused sets: not written)
    const Double2 c01 = of(Double2{m0.x, m1.x}, Double2{m0.y, m1.y}, Double2{m0.z, m1.z});
    change[0] = c01[0];
    if (count > 1) change[1] = c01[1];
    if (count > 2) {
        const Vec3& m2 = t.slabs[2].normal;
        change[2] = of(m2.x, m2.y, m2.z);
    }
#else
    for (int s = 0; s < count; ++s) {
        const Vec3& m = t.slabs[s].normal;
        change[s] = of(m.x, m.y, m.z);
    }
#endif
    return change;
}

// z = R(y) (Eq. 5), and where R bends the slabs the change of each set's
// Eq. 10 factor (widthChange null elsewhere).
static QMAP_ALWAYS_INLINE Vec3 squiggled(const Tables& t, const Band& b, const Vec3& y, const Vec3& n, bool adjust, double* change,
                      const double*& widthChange) {
    widthChange = nullptr;
    if (!bendsSlabs(t, b, adjust)) return t.squiggle.applyOn<Isa>(y, b.amplitude, b.wavelength);
    Mat3 J;
    const Vec3 z = t.squiggle.applyWithJacobianOn<Isa>(y, b.amplitude, b.wavelength, J);
    widthChange = widthChanges(t, J, n, change);
    return z;
}

QMAP_ISA_END
}  // namespace qmap::detail
