// A stack of Q-maps (Fig. 12): one I for every Q-map, their compositing
// blocks in order.
#include <qmap/stack.h>

#include <qmap/isa.h>
#include <qmap/lines.h>

#include "fastmath.h"  // QMAP_FLATTEN

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#ifndef QMAP_AVX2_COPY
#define QMAP_AVX2_COPY 0
#endif
#ifndef QMAP_HAS_AVX2_PATH  // set by CMakeLists.txt when it builds src/avx2_path.cpp
#define QMAP_HAS_AVX2_PATH 0
#endif

namespace qmap {

void Stack::transform(const Transform& t) {
    for (QMap& m : maps_) m.transform(t);
    if (lines_ && lines_->hasQMap()) lines_ = std::make_shared<const LineStyle>(lines_->transformed(t));
}

bool Stack::usesFootprint() const {
    if (lines_) return true;  // lines size their stencil with the footprint
    for (const QMap& m : maps_)
        if (m.usesFootprint()) return true;
    return false;
}

QMAP_FLATTEN ShadeResult Stack::shadeHere(const ShadeInput& in) const {
    if (maps_.empty()) return premultiply(in.light, 1.0);
    const double I = intensity(in.light);  // one I for every Q-map
    const QMap& front = maps_.front();
    const bool one = maps_.size() == 1;  // read before the call (else it is read again after it)
    const double P0 = front.caseIndependent() ? 0.0 : front.coverage(in, I);  // 0 or 1 unless filtered
    // One Q-map whose cases are constant: Y' reads neither L nor D.
    Colour constant;
    if (one && front.constantResult(P0, &constant)) return constant;
    const QMapParams& first = front.params();
    const Colour L = premultiply(in.light, first.lightOpacity);
    const Colour D = premultiply(in.diffuse, first.diffuseOpacity.value_or(in.diffuseOpacity));
    Channels p = front.composite(P0, I, Channels{L, D}, L, D);  // X_prev, Y_prev of the first: L, D
    for (std::size_t i = 1; i < maps_.size(); ++i) {
        const QMap& m = maps_[i];
        p = m.composite(m.caseIndependent() ? 0.0 : m.coverage(in, I), I, p, L, D);
    }
    return p.y;
}

#if !QMAP_AVX2_COPY
// A stack with a tone-true Q-map (QMap::toneComposite needs the cases'
// results before the coverage), on the baseline path.
ShadeResult Stack::shadeTone(const ShadeInput& in) const {
    if (maps_.empty()) return premultiply(in.light, 1.0);
    const double I = intensity(in.light);
    const QMapParams& first = maps_.front().params();
    const Colour L = premultiply(in.light, first.lightOpacity);
    const Colour D = premultiply(in.diffuse, first.diffuseOpacity.value_or(in.diffuseOpacity));
    Channels p{L, D};
    for (const QMap& m : maps_)
        p = m.tone() ? m.toneComposite(in, I, p, L, D) : m.composite(m.caseIndependent() ? 0.0 : m.coverage(in, I), I, p, L, D);
    return p.y;
}
#endif

#if !QMAP_AVX2_COPY  // the dispatch, once (src/avx2_path.cpp compiles this file again)
namespace {
bool cpuHasAvx2() {
#if QMAP_HAS_AVX2_PATH
    // Called from a start-up initialiser, which may run before libgcc's own
    // (GCC's manual, __builtin_cpu_init): initialise the CPU model first.
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2");  // libgcc checks that the OS saves the AVX state, too
#else
    return false;
#endif
}

// The path from QMAP_ISA and the CPU (at start-up: one message at most).
int initialPath() {
    using detail::kAvx2Path;
    using detail::kBaselinePath;
    const int best = cpuHasAvx2() ? kAvx2Path : kBaselinePath;
    const char* v = std::getenv("QMAP_ISA");
    if (!v || !*v || std::strcmp(v, "auto") == 0) return best;
    if (std::strcmp(v, "baseline") == 0) return kBaselinePath;
    if (std::strcmp(v, "avx2") == 0) {
        if (best == kAvx2Path) return kAvx2Path;
        std::fprintf(stderr, "libqmap: QMAP_ISA=avx2, but %s; using baseline\n",
                     QMAP_HAS_AVX2_PATH ? "this CPU has no AVX2" : "this build has no AVX2 path (x86-64 GCC or Clang only)");
        return kBaselinePath;
    }
    std::fprintf(stderr, "libqmap: QMAP_ISA=%s is not one of auto, baseline, avx2; using %s\n", v,
                 best == kAvx2Path ? "avx2" : "baseline");
    return best;
}
}  // namespace

// Before the first shading point (a stack shaded from another start-up
// initialiser, before this one, takes the baseline path: 0 is not kAvx2Path).
std::atomic<int> detail::shadePath{initialPath()};

const char* isaName(Isa isa) { return isa == Isa::Avx2 ? "avx2" : "baseline"; }

bool isaSupported(Isa isa) { return isa == Isa::Baseline || cpuHasAvx2(); }

Isa activeIsa() { return detail::shadePath.load(std::memory_order_relaxed) == detail::kAvx2Path ? Isa::Avx2 : Isa::Baseline; }

bool forceIsa(Isa isa) {
    if (!isaSupported(isa)) return false;
    detail::shadePath.store(isa == Isa::Avx2 ? detail::kAvx2Path : detail::kBaselinePath, std::memory_order_relaxed);
    return true;
}
#endif

#if !QMAP_HAS_AVX2_PATH  // Stack::shade names it; without the copy it is never taken
}  // namespace qmap
extern "C" qmap::ShadeResult qmap_shade_avx2(const qmap::Stack& stack, const qmap::ShadeInput& in) {
    return stack.shadeHere(in);
}
namespace qmap {
#endif

}  // namespace qmap
