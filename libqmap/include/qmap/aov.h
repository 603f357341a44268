// Arbitrary output variables (AOVs) of a camera ray's hit, for a renderer
// that writes them beside the image (docs/qmap-reference.md, section 16: the
// layers of povray-qmap's OpenEXR file). What Stack::shade and
// LineStyle::composite compute at that hit, recorded as they compute it.
//
// Nothing is recorded unless the renderer asks: it hands Stack::shade an
// AovSample through ShadeInput::aov for the camera ray's own hit (null for
// every other ray: reflected, refracted, shadow, cut-away continuations),
// and makes the same sample the calling thread's target (setAovTarget) for
// the lines drawn at that hit. Recording changes no result: a recorded
// Stack::shade returns the very bits the unrecorded one does.
#pragma once

#include <qmap/colour.h>

#include <limits>

namespace qmap {

// Q-maps of a stack whose ink is recorded one by one (the stack's ink
// combines all of them).
constexpr int kAovMaxQMaps = 8;
constexpr double kAovNaN = std::numeric_limits<double>::quiet_NaN();

struct AovSample {
    // Stack::shade at the hit (the first call; a texture_map's later
    // sub-textures do not overwrite it).
    bool shaded = false;    // a Q-map stack, or a line style, shaded the hit
    Rgb light{0.0, 0.0, 0.0};  // L, the light at the hit before the stack
    double intensity = 0.0;    // I = clamp(max(L.r, L.g, L.b), 0, 1)
    int qmaps = 0;             // Q-maps in the stack
    // Each Q-map's in-coverage c_i in [0, 1]: its coverage P (filter on),
    // 0 or 1 (binary marks), the tone-true coverage (tone); 0 for a Q-map
    // whose in and out cases composite alike (it lays no ink).
    double ink[kAovMaxQMaps] = {};
    double stackInk = 0.0;  // 1 - prod_i (1 - c_i) over the whole stack
    // The first Q-map's band k of Eq. 8 for I (its first slab set's
    // gap_bands; 0 with one band), -1 without a Q-map.
    int band = -1;
    // The first Q-map's slab sets at the hit: d (Eq. 13) at the Q-map-space
    // point after M, R and N's first image, and the gap and slab width in
    // force there (Eq. 8, 9, screen_gap's octave, Eq. 10, tone's factor),
    // so that the point is in set s's slab iff e < w/2 or e > g - w/2 with
    // e = d - g floor(d / g) (Eq. 11, 12). NaN for sets the Q-map lacks, and
    // d NaN where the fracture gives the point no image.
    double d[3] = {kAovNaN, kAovNaN, kAovNaN};
    double gap[3] = {kAovNaN, kAovNaN, kAovNaN};
    double width[3] = {kAovNaN, kAovNaN, kAovNaN};
    // LineStyle::composite at the hit: each kind's coverage (profile,
    // inner, boundary; after the line style's mask), 0 where none is drawn.
    // linesArmed: the hit's own lines are to come (set by the hit's
    // Stack::shade when its stack has a line style, or by the renderer when
    // it draws a pixel's lines later).
    bool linesArmed = false;
    double lines[3] = {0.0, 0.0, 0.0};

    // Ready for the next hit: nothing recorded, lines not armed. The fields
    // Stack::shade fills (light .. width) are valid only when `shaded`.
    void clear();
};

// The sample that line compositing on the calling thread records into, or
// null (the default: nothing is recorded).
namespace detail {
extern thread_local AovSample* aovTarget;
}
inline AovSample* aovTarget() { return detail::aovTarget; }
inline void setAovTarget(AovSample* s) { detail::aovTarget = s; }

}  // namespace qmap
