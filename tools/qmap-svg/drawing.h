// Paper, pens and the SVG text: strokes in image pixels placed on a sheet in millimetres, one
// Inkscape layer (vpype's and AxiDraw's convention) per ink colour.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "paths.h"

namespace qsvg {

struct Paper {
  double width_mm = 210, height_mm = 297;  // as named: a4 is 210 x 297 (portrait)
  std::string name = "a4";
};
// "a4", "a3", "a5", "letter" (any case) or "WxHmm" (e.g. "300x200mm", decimals allowed).
bool parse_paper(const std::string& text, Paper& paper);

enum class Orientation { Auto, Portrait, Landscape };

// Image pixel (x, y) is paper point (ox + x scale, oy + y scale) mm: the image fitted inside
// the margin, centred. Auto turns the sheet to the image's orientation (landscape when it is
// wider than high).
struct Placement {
  double sheet_w = 0, sheet_h = 0;  // mm, as the sheet lies
  double scale = 1;                 // mm per pixel
  double ox = 0, oy = 0;            // mm
  bool landscape = false;
  Point to_mm(Point px) const { return {ox + px.x * scale, oy + px.y * scale}; }
  Point to_px(Point mm) const { return {(mm.x - ox) / scale, (mm.y - oy) / scale}; }
};
// Empty when the image does not fit (margin too wide): `error` says why.
std::optional<Placement> place(const Paper& paper, Orientation orientation, double margin_mm,
                               int width, int height, std::string& error);

using Rgb = std::array<float, 3>;
// "#rrggbb" or "#rgb".
bool parse_colour(const std::string& text, Rgb& rgb);
std::string hex(const Rgb& rgb);

struct Pen {
  Rgb rgb{0, 0, 0};
  std::vector<Kind> kinds;  // what it draws, in Kind order
  std::size_t strokes = 0;
  double length_px = 0;
};

// Gives every stroke its pen (Stroke::layer): a kind with a colour in `fixed` is drawn in that
// colour. The others: each kind on each object (Stroke::object; lines: one per kind) has one
// ink colour, the length-weighted median of its strokes' colours (Stroke::rgb), and inks
// within `tolerance` (Euclidean, sRGB in 0..1) of a pen's colour share that pen, the longest
// first. Pens are ordered lightest first (Rec. 709 luminance), as a plotter draws them; a
// pen's colour is the length-weighted mean of its inks' (or the fixed one).
std::vector<Pen> assign_pens(std::vector<Stroke>& strokes,
                             const std::array<std::optional<Rgb>, kKinds>& fixed,
                             double tolerance = 0.25);

// The whole SVG document. pen_width_mm > 0 draws every stroke that wide; else each stroke has
// its own width (scaled to mm). `comment` goes into an XML comment at the top.
std::string svg_document(const std::vector<Stroke>& strokes, const std::vector<Pen>& pens,
                         const Placement& placement, double pen_width_mm,
                         const std::string& comment);

}  // namespace qsvg
