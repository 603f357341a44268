// Screen-stable marks on the shading path (qmap/screen.h says the method):
// one slab set's coverage in its octave, inline for QMap::coverage.
#pragma once

#include "isa_path.h"  // QMAP_ISA_BEGIN

#include <qmap/screen.h>

#include "fastmath.h"
#include "slab_kernel.h"  // filteredSlab

#include <cmath>
#include <cstdint>
#include <cstring>

namespace qmap::detail {
QMAP_ISA_BEGIN

// The octave for x = 2 T f / g0 = 2^lambda (qmap/screen.h). x = m 2^e with
// m in [1, 2) is read from the bits of a normal x, so lambda = e + log2(m)
// needs log2 only inside the fade window (m from 2^kScreenFadeStart to
// 2^kScreenFadeEnd), or when `phase` is asked for.
inline ScreenOctave octaveOf(double x, bool phase) {
    ScreenOctave o;
    if (!(x > 0.0) || !std::isfinite(x)) return o;  // no footprint: octave 0, no fade
    std::uint64_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    const int biased = static_cast<int>((bits >> 52) & 0x7ffu);
    int level;
    if (biased == 0) {  // subnormal: the slow way
        const double lambda = std::log2(x);
        level = static_cast<int>(std::floor(lambda));
        o.phase = lambda - level;
        o.fade = screenFade(o.phase);
    } else {
        level = biased - 1023;
        const std::uint64_t mantissa = (bits & 0x000fffffffffffffull) | 0x3ff0000000000000ull;
        double m;
        std::memcpy(&m, &mantissa, sizeof m);
        constexpr double kLow = 1.2968395546510096;   // 2^0.375 (kScreenFadeStart)
        constexpr double kHigh = 1.5422108254079407;  // 2^0.625 (kScreenFadeEnd)
        static_assert(kScreenFadeStart == 0.375 && kScreenFadeEnd == 0.625, "kLow, kHigh are 2^start, 2^end");
        const bool window = m > kLow && m < kHigh;
        if (window || phase) o.phase = std::log2(m);
        o.fade = window ? screenFade(o.phase) : (m <= kLow ? 1.0 : 0.0);
    }
    if (level > kScreenMaxOctave) level = kScreenMaxOctave, o.phase = 1.0, o.fade = 0.0;    // the coarsest: no in-betweens
    if (level < -kScreenMaxOctave) level = -kScreenMaxOctave, o.phase = 0.0, o.fade = 1.0;  // the finest: all of them
    o.octave = level;
    const std::uint64_t power = static_cast<std::uint64_t>(level + 1023) << 52;  // 2^level, exactly
    std::memcpy(&o.scale, &power, sizeof o.scale);
    return o;
}

// beta(q), qmap/screen.h.
inline double screenContrast(double pixels) {
    if (!(pixels < kScreenCrowdFull)) return 1.0;
    if (!(pixels > kScreenCrowdGrey)) return 0.0;
    const double t = (pixels - kScreenCrowdGrey) / (kScreenCrowdFull - kScreenCrowdGrey);
    return t * t * (3.0 - 2.0 * t);
}

// Set coverage for the Eq. 12 distance d, the set's adapted gap g, its
// Eq. 10 width w (before the octave's scale) and footprint extent f (0: point
// tests): the lines on the planes k G and, while they fade in, on
// (k + 1/2) G, G = g 2^o. The two trains never overlap while w < g.
inline double screenSlab(double d, double g, double w, const ScreenOctave& o, double f) {
    double beta = 1.0;
    if (o.crowding > 0.0) {  // the frequency clamp (qmap/screen.h): crowded lines become their tone
        beta = screenContrast(g * o.crowding);
        if (beta == 0.0) return w < g ? w / g : 1.0;  // their tone alone
    }
    const double G = g * o.scale, invG = 1.0 / G;                // exact: scale is a power of 2
    const double wide = w * o.scale;                              // w 2^o: the octave's width
    const double e = slabResidue(d, G, invG);                     // Eq. 12 at gap G
    double c = filteredSlab(e, G, invG, 0.5 * wide * (1.0 - 0.5 * o.fade), f);
    if (o.fade > 0.0) {
        const double half = 0.5 * G;
        const double e2 = e < half ? e + half : e - half;         // the residue for the planes (k + 1/2) G
        c += filteredSlab(e2, G, invG, 0.25 * wide * o.fade, f);
    }
    if (beta < 1.0) {
        const double mean = w / g;
        c = mean + beta * (c - mean);
    }
    return c < 1.0 ? c : 1.0;
}

QMAP_ISA_END
}  // namespace qmap::detail
