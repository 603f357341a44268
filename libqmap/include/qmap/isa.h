// Which instruction set the hot path (Stack::shade) runs on. libqmap is
// built for baseline x86-64 (SSE2), as Debian builds it; on x86-64 it also
// holds a copy of itself compiled for AVX2 (src/avx2_path.cpp), taken on a
// CPU that has AVX2. Both give the same bits: AVX2 without FMA (no product
// is fused into a sum), and the same operations in the same order, whatever
// the lanes.
//
// The choice is made once, at start-up (a static initialiser in
// src/stack.cpp): the environment variable QMAP_ISA (auto, baseline or avx2;
// unset means auto) or, for auto, the best that this build and CPU support.
// forceIsa() overrides it.
#pragma once

namespace qmap {

enum class Isa { Baseline, Avx2 };

const char* isaName(Isa isa);  // "baseline", "avx2"
bool isaSupported(Isa isa);    // by this build and this CPU
Isa activeIsa();               // the path Stack::shade takes
// Makes Stack::shade take `isa` from now on (tests, benchmarks); false, and
// nothing changed, if it is not supported. Not while other threads shade.
bool forceIsa(Isa isa);

}  // namespace qmap
