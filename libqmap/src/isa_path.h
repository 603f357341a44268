// The instruction-set paths of Stack::shade (qmap/isa.h): the shade path
// (src/shade_path.cpp) is compiled once per instruction set, each time into
// a namespace of its own, qmap::detail::baseline or qmap::detail::avx2
// (QMAP_ISA_NS, set by CMakeLists.txt for each compilation; baseline
// otherwise). The headers of the hot path (fastmath.h, slab_kernel.h, ...)
// put their functions in that namespace, made inline so that code calls
// them unqualified: every function the AVX2 compilation defines is in
// qmap::detail::avx2, or is a member template instantiated for its tag
// qmap::detail::avx2::Isa. The data types (QMap, Tables, Band, SlabSets,
// ...) and everything built before the first point (readers, validation,
// tables, caches) are defined once, in baseline code.
#pragma once

#include <qmap/colour.h>

#ifndef QMAP_ISA_NS
#define QMAP_ISA_NS baseline
#endif
#ifndef QMAP_ISA_BASELINE  // 0 in the other paths' compilations
#define QMAP_ISA_BASELINE 1
#endif

// A step of the path that the baseline keeps out of line, as the unity
// build did, where flattening it into the entry costs more than the call
// (measured: bench/RESULTS.md); the AVX2 path inlines it.
#if QMAP_ISA_BASELINE && defined(__GNUC__)
#define QMAP_BASELINE_NOINLINE __attribute__((noinline))
#else
#define QMAP_BASELINE_NOINLINE
#endif

// Around the functions of a hot-path header, inside namespace qmap::detail.
#define QMAP_ISA_BEGIN inline namespace QMAP_ISA_NS {
#define QMAP_ISA_END }

namespace qmap {
class Stack;
struct ShadeInput;
namespace detail {
QMAP_ISA_BEGIN
QMAP_ISA_END
// Each path's tag (the Isa of the hot classes' member templates, e.g.
// QMap::coverageOn<Isa>) and its entry, Stack::shadeOn<Isa> (stack.cpp
// keeps the one activeIsa() names in shadeEntry, qmap/stack.h).
// (Each reopened as it was first declared: inline where it is this compilation's path.)
#if QMAP_ISA_BASELINE
#define QMAP_ISA_INLINE_IF_BASELINE inline
#define QMAP_ISA_INLINE_IF_AVX2
#else
#define QMAP_ISA_INLINE_IF_BASELINE
#define QMAP_ISA_INLINE_IF_AVX2 inline
#endif
QMAP_ISA_INLINE_IF_BASELINE namespace baseline {
struct Isa {};
Colour shade(const Stack& stack, const ShadeInput& in);
}  // namespace baseline
QMAP_ISA_INLINE_IF_AVX2 namespace avx2 {
struct Isa {};
Colour shade(const Stack& stack, const ShadeInput& in);
}  // namespace avx2
}  // namespace detail
}  // namespace qmap
