#include "convert.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "common/args.h"
#include "trace.h"

namespace qsvg {

namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

Conversion convert(const Aov& aov, const SvgOptions& o) {
  Conversion c;
  Needs needs;
  needs.hatching = o.hatching;
  needs.lines = o.lines;
  c.error = check_layers(aov, needs);
  if (!c.error.empty()) return c;
  auto placed = place(o.paper, o.orientation, o.margin_mm, aov.width, aov.height, c.error);
  if (!placed) return c;
  c.placement = *placed;

  const auto t0 = std::chrono::steady_clock::now();
  TraceOptions to;
  to.ink_threshold = o.ink_threshold;
  to.simplify = o.simplify_px;
  to.min_width = o.min_width_px;
  // one pen width for all: nothing to split a stroke for where its slab's width changes
  if (o.pen_width_mm > 0) to.width_step = 1e30;
  std::vector<Stroke> strokes;
  if (o.hatching) strokes = trace_hatching(aov, to);
  if (o.lines) {
    auto lines = trace_lines(aov, to);
    strokes.insert(strokes.end(), std::make_move_iterator(lines.begin()),
                   std::make_move_iterator(lines.end()));
  }
  c.pens = assign_pens(strokes, o.colours);
  std::stable_sort(strokes.begin(), strokes.end(),
                   [](const Stroke& a, const Stroke& b) { return a.layer < b.layer; });
  c.trace_seconds = seconds_since(t0);
  c.traced = strokes.size();

  const auto t1 = std::chrono::steady_clock::now();
  const Point home = c.placement.to_px({0, 0});  // the sheet's top left corner
  c.travel_unordered_mm = pen_up_travel(strokes, home) * c.placement.scale;
  if (o.order) {
    strokes = order(join(std::move(strokes), o.join_px), home);
  }
  c.joined = strokes.size();
  c.travel_mm = pen_up_travel(strokes, home) * c.placement.scale;
  for (Pen& p : c.pens) p.strokes = 0;
  for (const Stroke& s : strokes) {
    c.drawn_mm += s.length() * c.placement.scale;
    ++c.pens[s.layer].strokes;
  }
  c.order_seconds = seconds_since(t1);

  char comment[512];
  std::snprintf(comment, sizeof comment,
                "qmap-svg (povray-qmap) %s: %dx%d px on %s %s, %.4f mm per pixel; %zu strokes in "
                "%zu layers",
                qmap::tool::project_version(), aov.width, aov.height, o.paper.name.c_str(),
                c.placement.landscape ? "landscape" : "portrait", c.placement.scale,
                strokes.size(), c.pens.size());
  c.svg = svg_document(strokes, c.pens, c.placement, o.pen_width_mm, comment);
  c.ok = true;
  return c;
}

std::string stats_text(const Conversion& c, const SvgOptions& o) {
  std::string out;
  char buf[512];
  for (std::size_t l = 0; l < c.pens.size(); ++l) {
    const Pen& p = c.pens[l];
    std::string kinds;
    for (Kind k : p.kinds) kinds += std::string(kinds.empty() ? "" : " ") + kind_name(k);
    std::snprintf(buf, sizeof buf, "layer %zu %s (%s): %zu strokes, %.1f mm drawn\n", l + 1,
                  hex(p.rgb).c_str(), kinds.c_str(), p.strokes, p.length_px * c.placement.scale);
    out += buf;
  }
  if (o.order)
    std::snprintf(buf, sizeof buf, "strokes: %zu traced, %zu after joining ends within %g px\n",
                  c.traced, c.joined, o.join_px);
  else
    std::snprintf(buf, sizeof buf, "strokes: %zu traced, written as traced (--no-order)\n", c.traced);
  out += buf;
  const double cut = c.travel_unordered_mm > 0 ? 100 * (1 - c.travel_mm / c.travel_unordered_mm) : 0;
  std::snprintf(buf, sizeof buf,
                "pen-up travel: %.1f mm as traced, %.1f mm as written (%.1f%% less); %.1f mm drawn\n",
                c.travel_unordered_mm, c.travel_mm, cut, c.drawn_mm);
  out += buf;
  std::snprintf(buf, sizeof buf, "time: trace %.3f s, join and order %.3f s\n", c.trace_seconds,
                c.order_seconds);
  out += buf;
  return out;
}

}  // namespace qsvg
