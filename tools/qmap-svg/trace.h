// From AOV layers to strokes, in image space (pixels; pixel (i, j) centred at (i + 0.5, j + 0.5)).
#pragma once

#include <vector>

#include "aov.h"
#include "paths.h"

namespace qsvg {

struct TraceOptions {
  double ink_threshold = 0.5;     // a point of a hatching line is kept where the ink is at least this
  double line_threshold = 0.5;    // a pixel is on a line where its coverage is at least this
  double width_step = 1.189207;   // widths are quantised to powers of this (2^(1/4)); a stroke
                                  // is split where its quantised width changes
  double simplify = 0.25;         // Ramer-Douglas-Peucker tolerance, pixels (0: none)
  double min_width = 1.0;         // no stroke is narrower (pixels): a raster render without
                                  // anti-aliasing draws a thinner slab one pixel wide, where
                                  // its pixel's centre falls in it
};

// Hatching: for each slab set s (d_s, gap_s, width_s), the level sets d_s = k gap_s, traced by
// marching squares over the cells between four pixel centres of one object (same `id`, all
// finite) on the phase d_s / g, once for each gap g in force at the cell's corners; where the
// gap changes inside a cell (a band boundary: the phase jumps) a segment of gap g is kept only
// when the corner nearest its middle has gap g, so no spurious lines fill the jump. Segments
// are stitched into polylines through the cell edges they share, cut where the ink (the larger
// of the two pixels' `ink` at each point) is below ink_threshold, and split by quantised
// width w_s / |grad d_s| (pixels; at most 3 times the set's median, as |grad d_s| falls to 0
// where a slab plane turns edge-on to the view). A stroke is dropped when its set makes none of its ink:
// when, at every point, the pixels of that intensity with the same slabs but out of its set's
// are inked too (the mark expression read off the layers: a set's line that only crosses
// another set's marks, as in a band that draws one set of three). Strokes come out in the
// order traced (rows, top down).
std::vector<Stroke> trace_hatching(const Aov& aov, const TraceOptions& options);

// Profile, inner and boundary lines: each coverage layer thresholded at line_threshold,
// thinned to its centre line (Zhang-Suen), and the centre line traced into polylines; the width
// of a connected line is its area (coverage summed over it and the pixels beside it) over its
// centre line's length.
//
// Each stroke's rgb is the image's colour (R, G, B over A where A > 0, linear as OpenEXR's
// are, encoded to sRGB as an SVG's colours are) at the pixels of its
// points where its own ink (hatching: the ink where no line covers more than 0.1; a line:
// its coverage) is within 0.05 of its largest along the stroke, averaged; NaN when no pixel
// of it has its own ink showing (assign_pens then gives it its kind's main pen).
std::vector<Stroke> trace_lines(const Aov& aov, const TraceOptions& options);

}  // namespace qsvg
