// The whole conversion, AOV layers to SVG text, without I/O.
#pragma once

#include <string>
#include <vector>

#include "aov.h"
#include "drawing.h"
#include "svg_args.h"

namespace qsvg {

struct Conversion {
  bool ok = false;
  std::string error;  // why not: names the layer, without the file's name
  std::string svg;
  Placement placement;
  std::vector<Pen> pens;
  std::size_t traced = 0, joined = 0;  // strokes as traced, after joining
  double travel_unordered_mm = 0;      // pen-up travel of the strokes as traced (by layer)
  double travel_mm = 0;                // ... of the strokes written
  double drawn_mm = 0;
  double trace_seconds = 0, order_seconds = 0;
};

Conversion convert(const Aov& aov, const SvgOptions& options);

// The --stats lines (each ending in a newline).
std::string stats_text(const Conversion& c, const SvgOptions& options);

}  // namespace qsvg
