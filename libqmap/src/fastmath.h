// Small, exact-enough, libm-independent helpers for the hot path. Being our
// own code (not libm's), they give the same bits with every C library, which
// keeps "same scene, same pixels on every machine" (contract, Interpretation).
#pragma once

#include "isa_path.h"  // QMAP_ISA_BEGIN

#include <qmap/detail/inline.h>  // QMAP_NOINLINE, QMAP_ALWAYS_INLINE, QMAP_FLATTEN, QMAP_LAMBDA_INLINE

#include <cmath>
#include <cstdint>
#if defined(__SSE2__) && defined(__x86_64__)
#include <emmintrin.h>
#endif

namespace qmap::detail {
QMAP_ISA_BEGIN

// floor(x), exactly, without a library call: truncation is exact below 2^52,
// and every double at or above 2^52 in magnitude (or NaN) is its own floor.
inline double fastFloor(double x) {
    if (!(std::fabs(x) < 4503599627370496.0)) return x;
#if defined(__SSE2__) && defined(__x86_64__)
    // t = trunc(x), minus 1 where t > x, as a mask: branch-free (the sign of
    // x is random) and without a second conversion.
#if defined(__AVX__)
    const __m128d xv = _mm_set1_pd(x);  // the AVX2 path: no lane zeroed (lanes012); the upper lane is not read
#else
    const __m128d xv = _mm_set_sd(x);
#endif
    const __m128d t = _mm_cvtsi64_sd(xv, _mm_cvttsd_si64(xv));
    return _mm_cvtsd_f64(_mm_sub_sd(t, _mm_and_pd(_mm_cmplt_sd(xv, t), _mm_set_sd(1.0))));
#else
    const std::int64_t t = static_cast<std::int64_t>(x);  // toward 0
    // Integer arithmetic keeps this branch-free (the sign of x is random).
    return static_cast<double>(t - static_cast<std::int64_t>(static_cast<double>(t) > x));
#endif
}

// x > 0 ? x : 0 (NaN -> 0), and std::sqrt, as overloads for code written
// once for double and Double2 lanes.
inline double positive(double x) { return x > 0.0 ? x : 0.0; }
inline double sqrtLanes(double x) { return std::sqrt(x); }
inline unsigned laneBits(bool b) { return static_cast<unsigned>(b); }
inline double absLanes(double x) { return std::fabs(x); }
inline double copySign(double x, double y) { return std::copysign(x, y); }

// std::fmin(x, y) as glibc computes it on x86-64 (minsd when ordered, so y
// for equal zeros; the number when one is NaN), inline: GCC calls libm's.
inline double minNum(double x, double y) { return x < y || y != y ? x : y; }

// floor(x) as an integer, for |x| < 2^31 (the caller checks the range);
// the same value as fastFloor(x).
inline std::int32_t floorToInt(double x) {
    const std::int32_t t = static_cast<std::int32_t>(x);  // toward 0
    return t - static_cast<std::int32_t>(x < static_cast<double>(t));
}

// x mod n for a lattice index x with |x| < 2^24 and 1 <= n <= 64, without a
// division: x + bias (bias a multiple of n, >= 2^24) lies in [0, 2^26), and
// there floor(y / n) = (y * ceil(2^32 / n)) >> 32 exactly, because
// y * (ceil(2^32 / n) * n - 2^32) < 2^26 * 64 = 2^32.
struct SmallModulus {
    std::uint32_t n, bias;
    std::uint64_t multiplier;

    static SmallModulus of(std::uint32_t divisor) {
        return SmallModulus{divisor, ((1u << 24) + divisor - 1) / divisor * divisor,
                            ((std::uint64_t{1} << 32) + divisor - 1) / divisor};
    }
    std::uint32_t operator()(std::int32_t x) const {
        const std::uint32_t y = static_cast<std::uint32_t>(x + static_cast<std::int32_t>(bias));
        const std::uint32_t q = static_cast<std::uint32_t>((y * multiplier) >> 32);
        return y - q * n;
    }
};

// Below this magnitude (in lattice cells) the integer paths above apply.
constexpr double kIntegerCells = 16777216.0;  // 2^24

// cos(2 pi q) for q in [0, 1/4] (any lane type: double, Double2, Double4):
// 1 - t^2/2! + t^4/4! - ... - t^18/18! with t = 2 pi q, a degree-9
// polynomial in x = t^2 evaluated by Estrin's scheme (short dependency
// chains). Every lane does the scalar's operations in the same order.
template <class V>
inline V cosQuarterTurn(V q) {
    const V t = 6.283185307179586476925286766559 * q;
    const V x = t * t, x2 = x * x, x4 = x2 * x2, x8 = x4 * x4;
    const V p01 = 1.0 - 0.5 * x;                                      // 1, -1/2!
    const V p23 = 0.041666666666666664 - 0.001388888888888889 * x;    // 1/4!, -1/6!
    const V p45 = 2.48015873015873e-05 - 2.755731922398589e-07 * x;   // 1/8!, -1/10!
    const V p67 = 2.08767569878681e-09 - 1.1470745597729725e-11 * x;  // 1/12!, -1/14!
    const V p89 = 4.779477332387385e-14 - 1.5619206968586225e-16 * x; // 1/16!, -1/18!
    return (p01 + x2 * p23) + x4 * (p45 + x2 * p67) + x8 * p89;
}

// cos(2 pi turns): reduced to a quarter turn, then the Taylor series of cos
// to theta^18 (cosQuarterTurn; error below 4e-15 on [0, pi/2]). Branch-free
// (the phase is random): u = |x - floor(x + 1/2)| in [0, 1/2]; past a quarter turn,
// cos(2 pi u) = -cos(2 pi (1/2 - u)), and 1/2 - u is exact there.
inline double cosTurns(double turns) {
    const double h = turns + 0.5;
    const double r = std::fabs(h) < 2147483648.0 ? static_cast<double>(floorToInt(h)) : fastFloor(h);
    const double u = std::fabs(turns - r);
    const bool past = u > 0.25;
    const double q = past ? 0.5 - u : u;  // [0, 1/4]
    const double p = cosQuarterTurn(q);
    return past ? -p : p;
}

#if defined(__GNUC__)
// Two lanes of doubles (GCC and Clang vector extensions: one SSE2 register on
// x86-64, lane by lane elsewhere). Each operation is the IEEE operation of
// each lane, so a lane's result has the bits of the scalar code.
typedef double Double2 __attribute__((vector_size(16)));
typedef std::int64_t Mask2 __attribute__((vector_size(16)));
typedef std::int32_t Int2 __attribute__((vector_size(8)));

inline Double2 splat(double c) { return Double2{c, c}; }
inline Double2 select(Mask2 m, Double2 a, Double2 b) {  // m ? a : b, per lane
    return (Double2)(((Mask2)a & m) | ((Mask2)b & ~m));  // vector casts reinterpret the bits
}
inline Double2 abs(Double2 a) { return (Double2)((Mask2)a & Mask2{INT64_MAX, INT64_MAX}); }
inline bool allLanes(Mask2 m) {
#if defined(__SSE2__) && defined(__x86_64__)
    return __builtin_ia32_movmskpd((Double2)m) == 3;
#else
    return (m[0] & m[1]) != 0;
#endif
}

inline Double2 positive(Double2 x) { return select(x > splat(0.0), x, splat(0.0)); }
inline Double2 absLanes(Double2 x) { return abs(x); }
// x[0] and x[1] as the lanes (per-set arrays: sets 0 and 1).
inline Double2 lanes01(const double* x) { return Double2{x[0], x[1]}; }
// std::copysign of each lane: |x| with the sign bit of y.
inline Double2 copySign(Double2 x, Double2 y) {
    return (Double2)(((Mask2)x & Mask2{INT64_MAX, INT64_MAX}) | ((Mask2)y & Mask2{INT64_MIN, INT64_MIN}));
}

// The lanes of a mask as bits: lane 0 is bit 0. (Or the bits, not the masks:
// GCC 12 turns an | of two compare masks into a round trip through integers.)
inline unsigned laneBits(Mask2 m) {
#if defined(__SSE2__) && defined(__x86_64__)
    return static_cast<unsigned>(__builtin_ia32_movmskpd((Double2)m));
#else
    return static_cast<unsigned>(m[0] & 1) | static_cast<unsigned>(m[1] & 1) << 1;
#endif
}

// std::sqrt of each lane (IEEE, correctly rounded).
inline Double2 sqrtLanes(Double2 x) {
#if defined(__SSE2__) && defined(__x86_64__)
    return __builtin_ia32_sqrtpd(x);
#else
    return Double2{std::sqrt(x[0]), std::sqrt(x[1])};
#endif
}

// fastFloor of each lane: the same values (floor is exact).
inline Double2 fastFloor(Double2 x) {
    if (!allLanes(abs(x) < splat(2147483648.0))) return Double2{fastFloor(x[0]), fastFloor(x[1])};  // rare
    const Double2 t = __builtin_convertvector(__builtin_convertvector(x, Int2), Double2);  // toward 0
    return t - select(x < t, splat(1.0), splat(0.0));
}

// cosTurns of both lanes, with cosTurns' arithmetic.
inline Double2 cosTurns(Double2 turns) {
    const Double2 h = turns + splat(0.5);
    if (!allLanes(abs(h) < splat(2147483648.0))) {  // huge, Inf, NaN
        return Double2{cosTurns(turns[0]), cosTurns(turns[1])};
    }
    const Double2 t0 = __builtin_convertvector(__builtin_convertvector(h, Int2), Double2);  // toward 0
    const Double2 r = t0 - select(h < t0, splat(1.0), splat(0.0));                         // floor
    const Double2 d = turns - r;
    const Double2 u = abs(d);
    const Mask2 past = u > splat(0.25);
    const Double2 w = splat(0.5) - u;
    const Double2 q = u < w ? u : w;  // = past ? w : u (equal at u = 1/4; no NaN here)
    const Double2 p = cosQuarterTurn(q);
    return (Double2)((Mask2)p ^ (past & Mask2{INT64_MIN, INT64_MIN}));  // past ? -p : p
}
#endif

#if defined(__GNUC__) && defined(__AVX2__)
// Four lanes of doubles: one AVX register, in libqmap's AVX2 path only
// (src/shade_path.cpp compiled with -mavx2). As for Double2, each operation is the IEEE
// operation of each lane, so a lane has the bits of the scalar code.
typedef double Double4 __attribute__((vector_size(32)));
typedef std::int64_t Mask4 __attribute__((vector_size(32)));
typedef std::int32_t Int4 __attribute__((vector_size(16)));

inline Double4 splat4(double c) { return Double4{c, c, c, c}; }
// x[0], x[1] and x[2] as lanes 0 to 2, lane 3 idle (per-set arrays: the
// three sets). The idle lane holds a copy of lane 2, as every idle lane of
// the AVX2 path does: the rare-path tests over all lanes (allLanes) decide
// as they do for the three, and no lane is zeroed (Valgrind 3.19 cannot
// decode the register form of VMOVQ that zeroing a lane takes;
// bench/RESULTS.md).
inline Double4 lanes012(const double* x) { return Double4{x[0], x[1], x[2], x[2]}; }
inline Double4 select(Mask4 m, Double4 a, Double4 b) { return (Double4)(((Mask4)a & m) | ((Mask4)b & ~m)); }
inline Double4 abs(Double4 a) { return (Double4)((Mask4)a & INT64_MAX); }
inline bool allLanes(Mask4 m) { return __builtin_ia32_movmskpd256((Double4)m) == 15; }
inline Double4 positive(Double4 x) { return select(x > 0.0, x, splat4(0.0)); }
inline Double4 absLanes(Double4 x) { return abs(x); }
inline Double4 copySign(Double4 x, Double4 y) { return (Double4)(((Mask4)x & INT64_MAX) | ((Mask4)y & INT64_MIN)); }
inline unsigned laneBits(Mask4 m) { return static_cast<unsigned>(__builtin_ia32_movmskpd256((Double4)m)); }
inline Double4 sqrtLanes(Double4 x) { return __builtin_ia32_sqrtpd256(x); }

// fastFloor of each lane.
inline Double4 fastFloor(Double4 x) {
    if (!allLanes(abs(x) < 2147483648.0))
        return Double4{fastFloor(x[0]), fastFloor(x[1]), fastFloor(x[2]), fastFloor(x[3])};  // rare
    const Double4 t = __builtin_convertvector(__builtin_convertvector(x, Int4), Double4);  // toward 0
    return t - select(x < t, splat4(1.0), splat4(0.0));
}

// cosTurns of each lane, with cosTurns' arithmetic (Double2's, four wide).
inline Double4 cosTurns(Double4 turns) {
    const Double4 h = turns + 0.5;
    if (!allLanes(abs(h) < 2147483648.0))  // huge, Inf, NaN
        return Double4{cosTurns(turns[0]), cosTurns(turns[1]), cosTurns(turns[2]), cosTurns(turns[3])};
    const Double4 t0 = __builtin_convertvector(__builtin_convertvector(h, Int4), Double4);  // toward 0
    const Double4 r = t0 - select(h < t0, splat4(1.0), splat4(0.0));                        // floor
    const Double4 u = abs(turns - r);
    const Mask4 past = u > 0.25;
    const Double4 w = 0.5 - u;
    const Double4 q = select(u < w, u, w);  // = past ? w : u (equal at u = 1/4; no NaN here)
    const Double4 p = cosQuarterTurn(q);
    return (Double4)((Mask4)p ^ (past & INT64_MIN));  // past ? -p : p
}
#endif

QMAP_ISA_END
}  // namespace qmap::detail
