// R's step of G's general path (Eq. 5, and Eq. 10 through R), shared by
// qmap.cpp and qmap_adaptive.cpp so that both paths take it alike.
#pragma once

#include <qmap/slab_set.h>
#include <qmap/squiggle.h>

#include "band_table.h"
#include "tables.h"

namespace qmap::detail {

// Eq. 10 through R (warpedWidthChange): each set's change of its width
// factor at y, the point before R, with unit normal n; null when R does not
// bend the slabs here (no squiggle, a = 0 in this band, or no Eq. 10).
static bool bendsSlabs(const Tables& t, const Band& b, bool adjust) {
    return adjust && !t.squiggle.identity() && b.amplitude != 0.0;
}
static const double* widthChanges(const Tables& t, const Mat3& J, const Vec3& n, double* change) {
    for (int s = 0; s < t.slabs.count(); ++s) change[s] = warpedWidthChange(J, t.slabs[s].normal, n);
    return change;
}

// z = R(y) (Eq. 5), and where R bends the slabs the change of each set's
// Eq. 10 factor (widthChange null elsewhere).
static Vec3 squiggled(const Tables& t, const Band& b, const Vec3& y, const Vec3& n, bool adjust, double* change,
                      const double*& widthChange) {
    widthChange = nullptr;
    if (!bendsSlabs(t, b, adjust)) return t.squiggle.apply(y, b.amplitude, b.wavelength);
    Mat3 J;
    const Vec3 z = t.squiggle.applyWithJacobian(y, b.amplitude, b.wavelength, J);
    widthChange = widthChanges(t, J, n, change);
    return z;
}

}  // namespace qmap::detail
