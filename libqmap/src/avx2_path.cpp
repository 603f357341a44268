// libqmap's AVX2 copy (qmap/isa.h): every source of the library, compiled
// again with -mavx2 (no FMA: no product is fused into a sum, so the bits
// are the baseline's), for Stack::shade to call on a CPU with AVX2.
//
// CMakeLists.txt makes this copy self-contained: after compiling, objcopy
// turns every symbol it defines local, except qmap_shade_avx2, and drops its
// COMDAT groups, so that none of its code (its inline functions and
// template instances included) can stand in for the baseline's, and the
// baseline's never for its. Its calls into functions that it does not
// define (qmap_adaptive.cpp, libstdc++) run their baseline code. The data
// it reads are the baseline's: the same types, built by the baseline code.
#define QMAP_AVX2_COPY 1

#include "qmap_avx2_sources.inc"  // #include of each source (CMakeLists.txt writes it)

// Stack::shadeHere of this copy.
extern "C" __attribute__((flatten)) qmap::ShadeResult qmap_shade_avx2(const qmap::Stack& stack, const qmap::ShadeInput& in) {
    return stack.shadeHere(in);
}
