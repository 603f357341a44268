// A stack of Q-maps (Fig. 12): one I for every Q-map, their compositing
// blocks in order.
#include <qmap/stack.h>

#include <qmap/aov.h>
#include <qmap/isa.h>
#include <qmap/lines.h>

#include "isa_path.h"  // the paths' entries

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#ifndef QMAP_HAS_AVX2_PATH  // set by CMakeLists.txt when it compiles the AVX2 path (src/shade_path.cpp)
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

bool Stack::shades() const { return !maps_.empty() || aovTarget() != nullptr; }

// The dispatch (qmap/isa.h): which path's entry shadeEntry holds.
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
Isa initialIsa() {
    const Isa best = cpuHasAvx2() ? Isa::Avx2 : Isa::Baseline;
    const char* v = std::getenv("QMAP_ISA");
    if (!v || !*v || std::strcmp(v, "auto") == 0) return best;
    if (std::strcmp(v, "baseline") == 0) return Isa::Baseline;
    if (std::strcmp(v, "avx2") == 0) {
        if (best == Isa::Avx2) return Isa::Avx2;
        std::fprintf(stderr, "libqmap: QMAP_ISA=avx2, but %s; using baseline\n",
                     QMAP_HAS_AVX2_PATH ? "this CPU has no AVX2" : "this build has no AVX2 path (x86-64 GCC or Clang only)");
        return Isa::Baseline;
    }
    std::fprintf(stderr, "libqmap: QMAP_ISA=%s is not one of auto, baseline, avx2; using %s\n", v,
                 best == Isa::Avx2 ? "avx2" : "baseline");
    return best;
}

detail::ShadeEntry entryOf(Isa isa) {
#if QMAP_HAS_AVX2_PATH
    if (isa == Isa::Avx2) return &detail::avx2::shade;
#endif
    (void)isa;
    return &detail::baseline::shade;
}
}  // namespace

// A test hook, not a path (docs/qmap-reference.md, "Limits"; the render test
// RayDifferentials): with QMAP_TEST_FOOTPRINT=s (a number > 0) in the
// environment at start-up, every Stack::shade of a Q-map that is not
// tone-true returns the footprint it was handed, opaque: red s * footprint,
// green s * pixelFootprint (s * footprint when that is 0), blue 0. It is
// chosen once, as the path is, so it costs nothing when unset.
namespace {
ShadeResult footprintShade(const Stack&, const ShadeInput& in) {
    static const double scale = std::strtod(std::getenv("QMAP_TEST_FOOTPRINT"), nullptr);
    ShadeResult c;
    c.r = scale * in.footprint;
    c.g = scale * (in.pixelFootprint > 0.0 ? in.pixelFootprint : in.footprint);
    c.a = 1.0;
    return c;
}

detail::ShadeEntry initialEntry() {
    const char* v = std::getenv("QMAP_TEST_FOOTPRINT");
    if (v && std::strtod(v, nullptr) > 0.0) return &footprintShade;
    return entryOf(initialIsa());
}
}  // namespace

// The baseline's entry until the start-up initialiser below has run (a
// stack shaded from another start-up initialiser, before it, takes the
// baseline path), then the path initialIsa() names.
std::atomic<detail::ShadeEntry> detail::shadeEntry{&detail::baseline::shade};
namespace {
const bool initialised = (detail::shadeEntry.store(initialEntry(), std::memory_order_relaxed), true);
}  // namespace

const char* isaName(Isa isa) { return isa == Isa::Avx2 ? "avx2" : "baseline"; }

bool isaSupported(Isa isa) { return isa == Isa::Baseline || cpuHasAvx2(); }

Isa activeIsa() {
    return detail::shadeEntry.load(std::memory_order_relaxed) == &detail::baseline::shade ? Isa::Baseline : Isa::Avx2;
}

bool forceIsa(Isa isa) {
    if (!isaSupported(isa)) return false;
    detail::shadeEntry.store(entryOf(isa), std::memory_order_relaxed);
    return true;
}

}  // namespace qmap
