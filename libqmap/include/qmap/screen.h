// Screen-stable marks (`screen_gap`, docs/qmap-reference.md section 5.9):
// slabs that keep their spacing on screen and still stick to the surface.
//
// The planes d = k g 2^o of octave o contain every plane of octave o + 1, so
// octaves nest. A slab set's octave at a shading point comes from its
// footprint extent f (the change of d across one pixel, detail::Footprint):
// with T the target spacing in pixels and g0 the set's own unadapted gap,
//   lambda = log2(2 T f / g0),  o = floor(lambda),  phi = lambda - o,
// and the set draws the planes at gap G = g_s 2^o (g_s its gap adapted to I, Eq. 8)
// plus the in-between planes at odd multiples of G / 2 with weight
// alpha = fade(phi): 1 up to kFadeStart, 0 from kFadeEnd, a smoothstep between.
// Width keeps the tone: the lines at G are w_s 2^o (1 - alpha / 2) wide and
// the in-between ones w_s 2^o alpha / 2, so the inked share of a period stays
// w_s / g_s (Eq. 8, 9 and 10 as without the option) while lines appear
// between lines; at phi = 0 octave o, all in, is octave o - 1 at phi -> 1,
// all out, so coverage is continuous across octave changes. No line moves:
// every line is centred on a plane of the set.
//
// With screen_foreshortening on (the default) f is the tangential extent
// f_t = W |G_t| (the footprint with the surface facing the ray), so a
// surface's slant still crowds the lines across it on screen, by f / f_t.
// Their period there is at least q = T (g_s / g0) f_t / f pixels; the set's
// coverage c fades to its mean w_s / g_s as q falls from kScreenCrowdFull
// to kScreenCrowdGrey pixels (a frequency clamp: lines too close for the
// pixels become their tone instead of aliasing),
//   c' = w_s / g_s + beta(q) (c - w_s / g_s),
// beta a smoothstep from 0 to 1. It depends on the footprint alone, so the
// coverage stays continuous, and it keeps the mean: the tone is kept.
#pragma once

namespace qmap {

struct ScreenOctave {
    int octave = 0;      // o: the set's gap and width are scaled by 2^o
    double phase = 0.0;  // phi in [0, 1]: where the footprint lies within the octave
    double fade = 0.0;   // alpha in [0, 1]: the in-between planes' share of the width
    double scale = 1.0;  // 2^o
    // The frequency clamp: q / g_s = T f_t / (g0 f), the set's period on
    // screen in pixels per unit of its adapted gap; 0: no clamp
    // (screen_foreshortening off, filter off, or a set parallel to the surface).
    double crowding = 0.0;
    // True while the in-between planes are fading (0 < alpha < 1): the only
    // places where a surface point's ink changes with the footprint beyond
    // the filter's own blur.
    bool fading() const { return fade > 0.0 && fade < 1.0; }
    // beta for the set's adapted gap g_s: the share of its lines' contrast
    // the frequency clamp keeps (1: no clamp).
    double contrast(double adaptedGap) const;
};

constexpr double kScreenFadeStart = 0.375; // phi up to here: the in-between planes are full lines
constexpr double kScreenFadeEnd = 0.625;   // phi from here: they are not drawn
constexpr int kScreenMaxOctave = 60;       // |o| is held to this (2^60: far beyond any scene)
constexpr double kScreenCrowdFull = 4.0;   // lines at least this many pixels apart: drawn in full
constexpr double kScreenCrowdGrey = 2.0;   // at most this many: their mean tone alone

// beta(q) for lines q pixels apart on screen: 0 at or below
// kScreenCrowdGrey, 1 at or above kScreenCrowdFull, a smoothstep between.
double screenContrast(double pixels);

// alpha(phi): 1 at or below kScreenFadeStart, 0 at or above kScreenFadeEnd,
// 1 - smoothstep between (C1-continuous).
double screenFade(double phase);

// The octave for a footprint extent f (d units per pixel), the set's unadapted gap g
// and the target spacing in pixels T = screen_gap * image width. No usable
// footprint (f <= 0 or not finite): octave 0, no fade (the object-space marks).
ScreenOctave screenOctave(double extent, double gap, double targetPixels);

// One set's coverage in [0, 1] at distance d (Eq. 13) with its adapted gap g
// and its Eq. 10 width w, in octave `o`: the box filter over f of the lines
// at G = g 2^o and of the fading in-between lines (f = 0: the point test, 0
// or 1).
double screenSlabCoverage(double d, double g, double w, const ScreenOctave& o, double f);

}  // namespace qmap
