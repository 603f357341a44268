// The general path of G for a Q-map whose M or N adapts to I (M's
// FrameAdaptation, the fracture's angle bands; docs/qmap-reference.md,
// section 5.1.1): QMap::inside and QMap::coverage hand such Q-maps, which
// are never plain, to these functions (src/shade_path.cpp, one instance per
// path), out of line, so that the code of Q-maps without adaptation is
// compiled as it would be without them.
#pragma once

#include <qmap/qmap.h>

#include "band_table.h"
#include "isa_path.h"
#include "tables.h"

// A branch the Q-maps without adaptation take: the compiler lays the other
// side out of their way.
#if defined(__GNUC__)
#define QMAP_ADAPTS(x) __builtin_expect(static_cast<bool>(x), 0)
#else
#define QMAP_ADAPTS(x) static_cast<bool>(x)
#endif

namespace qmap::detail {
QMAP_ISA_BEGIN

// insideImages (general_path.h) with this band's A^-1 after M (and A^T on
// the normal) and this band's fracture.
bool adaptiveInside(const QMap& m, const Tables& t, const Band& b, const Vec3& p, const Vec3& n, bool allIn);
// coverageImages likewise (filtered).
double adaptiveCoverage(const QMap& m, const Tables& t, const Band& b, const ShadeInput& in, bool allIn);
// screenImages likewise (screen_gap), the octaves through the band's frame
// without its scale.
double adaptiveScreenCoverage(const QMap& m, const Tables& t, const Band& b, const ShadeInput& in, bool allIn);

QMAP_ISA_END
}  // namespace qmap::detail
