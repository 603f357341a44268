// Blending two Q-maps at a parameter t: "all Q-maps live in one parametric
// space" (the paper's section 5 on Fig. 1), so a style can be animated from
// any Q-map to any other. docs/qmap-reference.md section 8.1 gives the rules;
// in brief:
//  * t = 0 gives a's parameters and t = 1 b's, unchanged (bit for bit);
//  * every numeric parameter is interpolated linearly, (1 - t) a + t b: the
//    map M (its object -> Q-map matrices, so that each point's Q-map
//    coordinates y = M p blend, Eq. 1), the frame adaptation's bases, the
//    squiggle's amplitude and wavelength with their bases and noise ranges
//    and periods (Eq. 5, 6), the fracture's angle, angle base and period
//    (Eq. 7; a missing fracture counts as angle 0 with the other's lattice),
//    gap, width and their bases (Eq. 8, 9), each slab set's normal, origin
//    and gap and width (Eq. 10-13; a set's missing override is its block's
//    value), the pattern thresholds (of the same pattern), the in and out
//    colours (premultiplied, so their opacities blend too, Eq. 3), colour
//    maps entry by entry, screen_gap, tone_gamma and tone curves point by
//    point, light_opacity and diffuse_opacity;
//  * every discrete parameter is a's for t < 1/2 and b's from t = 1/2 on,
//    all at the same t so that they stay consistent: the band counts, the
//    noise boxes' samples and seeds, the fracture's samples, seed and angle
//    bands, the number of slab sets and patterns (a set only one side has
//    comes from the side that is chosen), the marks, the operators and their
//    bands, restore_light and restore_diffuse, width_adjust, filter,
//    screen_foreshortening, tone, and a colour map or curve against none;
//  * pairs that cannot be interpolated throw BlendError: t outside 0..1 or
//    not finite, two colour maps (or two tone curves) of different lengths,
//    and a blend whose M is singular or whose slab normal is zero (the two
//    sides cancel at this t).
#pragma once

#include <qmap/params.h>

#include <stdexcept>
#include <string>

namespace qmap {

// What makes a pair impossible to blend; what() is the reason, without the
// two Q-maps' names (a parser adds them).
class BlendError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The Q-map between a (t = 0) and b (t = 1).
QMapParams blend(const QMapParams& a, const QMapParams& b, double t);

}  // namespace qmap
