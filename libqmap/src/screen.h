// Screen-stable marks on the shading path (qmap/screen.h says the method):
// one slab set's coverage in its octave, inline for QMap::coverage.
#pragma once

#include <qmap/screen.h>

#include "fastmath.h"
#include "slab_fold.h"  // filteredSlab

#include <cmath>

namespace qmap::detail {

// Set coverage for the Eq. 12 distance d, the set's adapted gap g, its
// Eq. 10 width w (before the octave's scale) and footprint extent f (0: point
// tests): the lines on the planes k G and, while they fade in, on
// (k + 1/2) G, G = g 2^o. The two trains never overlap while w < g.
inline double screenSlab(double d, double g, double w, const ScreenOctave& o, double f) {
    const double G = std::ldexp(g, o.octave), invG = 1.0 / G;
    const double wide = std::ldexp(w, o.octave);                  // w 2^o: the octave's width
    const double e = d - G * fastFloor(d * invG);                 // Eq. 12 at gap G
    double c = filteredSlab(e, G, invG, 0.5 * wide * (1.0 - 0.5 * o.fade), f);
    if (o.fade > 0.0) {
        const double half = 0.5 * G;
        const double e2 = e < half ? e + half : e - half;         // the residue for the planes (k + 1/2) G
        c += filteredSlab(e2, G, invG, 0.25 * wide * o.fade, f);
    }
    return c < 1.0 ? c : 1.0;
}

}  // namespace qmap::detail
