// Inlining hints of the hot paths, for libqmap's sources and its inline headers.
#pragma once

// The far side of a hot function: out of line, so that the near side does
// not pay for its registers.
#if defined(__GNUC__)
#define QMAP_NOINLINE __attribute__((noinline))
#else
#define QMAP_NOINLINE
#endif
// A small function of the hot path that must stay inlined: GCC's budget for
// inlining is the whole unit's (src/shade_path.cpp holds the data path), so
// that code added anywhere in it can otherwise move it out of line.
#if defined(__GNUC__)
#define QMAP_ALWAYS_INLINE __attribute__((always_inline)) inline
#else
#define QMAP_ALWAYS_INLINE inline
#endif

// A shading path's entry point that inlines the whole data path below it
// (M, R, N, G, the compositing), except the far paths marked QMAP_NOINLINE.
#if defined(__GNUC__)
#define QMAP_FLATTEN __attribute__((flatten))
#else
#define QMAP_FLATTEN
#endif
// The same as QMAP_ALWAYS_INLINE for a lambda of the hot path: [&](auto x) QMAP_LAMBDA_INLINE { ... }.
#if defined(__GNUC__)
#define QMAP_LAMBDA_INLINE __attribute__((always_inline))
#else
#define QMAP_LAMBDA_INLINE
#endif
