// Which instruction set the hot path (Stack::shade) runs on. libqmap is
// built for baseline x86-64 (SSE2), as Debian builds it; on x86-64 it also
// holds its shade path (src/shade_path.cpp: the data path of a shading
// point) compiled for AVX2, taken on a CPU that has AVX2; everything else,
// the tables the path reads included, exists once. Both give the same bits: AVX2 without FMA (no product
// is fused into a sum), and the same operations in the same order, whatever
// the lanes.
//
// The choice is made once, at start-up (a static initialiser in
// src/stack.cpp): the environment variable QMAP_ISA (auto, baseline or avx2;
// unset means auto) or, for auto, the best that this build and CPU support.
// forceIsa() overrides it. Stack::shade reads the choice at every point
// (the path's entry, one pointer), so a forced path holds for every Stack,
// whenever it was built. The tone-true path (QMap::toneComposite) is
// baseline code on either.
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
