#include "svg_args.h"

#include <cmath>
#include <cstdlib>

namespace qsvg {

using qmap::tool::ArgParser;
using Value = const std::string&;

const char* svg_usage() {
  return "usage: qmap-svg INPUT.exr [-o OUTPUT.svg] [--force] [--paper a4|a3|a5|letter|WxHmm]\n"
         "                [--portrait|--landscape] [--margin MM] [--color KIND=#RRGGBB]...\n"
         "                [--pen-width MM] [--no-hatching] [--no-lines] [--join PX]\n"
         "                [--simplify PX] [--min-width PX] [--ink-threshold T] [--no-order]\n"
         "                [--stats]\n"
         "Turns povray-qmap's AOV layers (OpenEXR) into an SVG drawing for a pen plotter:\n"
         "hatching along the slab planes d = k g where the ink is, profile, inner and\n"
         "boundary lines along their centres, one Inkscape layer per ink colour.\n"
         "  -o, --output FILE  the SVG (default: INPUT with .svg); never replaced without --force\n"
         "  --force            replace an existing OUTPUT\n"
         "  --paper P          a4 (default), a3, a5, letter or WxHmm, e.g. 300x200mm\n"
         "  --portrait, --landscape  the sheet's orientation (default: the image's)\n"
         "  --margin MM        blank border of the sheet (default 10); the image is fitted\n"
         "                     inside and centred\n"
         "  --color KIND=#RRGGBB  draw KIND (hatching, profile, inner, boundary, lines: the\n"
         "                     three line kinds, all) in that colour (default: the image's\n"
         "                     colour where that ink is)\n"
         "  --pen-width MM     every stroke this wide (default: the slabs' and lines' widths)\n"
         "  --no-hatching, --no-lines  leave the hatching or the lines out\n"
         "  --join PX          join strokes whose ends are within PX pixels (default 1; 0: no)\n"
         "  --simplify PX      drop points within PX pixels of the line (default 0.25; 0: no)\n"
         "  --min-width PX     no stroke narrower than PX image pixels (default 1)\n"
         "  --ink-threshold T  hatching is kept where the ink is at least T (default 0.5)\n"
         "  --no-order         keep the strokes as traced: no joining, no reordering\n"
         "  --stats            print the layers, stroke counts and pen-up travel\n"
         "exit status: 0 written, 1 unreadable input, bad or missing layer, existing output,\n"
         "output not written, 2 bad usage\n";
}

std::string default_output(const std::string& input) {
  const auto slash = input.find_last_of('/');
  const auto dot = input.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash) ||
      dot == (slash == std::string::npos ? 0 : slash + 1))
    return input + ".svg";
  return input.substr(0, dot) + ".svg";
}

namespace {
bool number(Value v, double& out, double min_inclusive) {
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  if (v.empty() || *end != '\0' || !std::isfinite(x) || x < min_inclusive) return false;
  out = x;
  return true;
}
}  // namespace

SvgParse parse_svg_args(const std::vector<std::string>& args) {
  SvgParse r;
  SvgOptions& o = r.options;
  ArgParser p;
  bool portrait = false, landscape = false, no_hatching = false, no_lines = false,
       no_order = false;
  p.option({"-o", "--output"}, "a file name", [&o](Value v) {
    o.output = v;
    return !v.empty();
  });
  p.flag({"--force"}, o.force);
  p.flag({"--portrait"}, portrait);
  p.flag({"--landscape"}, landscape);
  p.flag({"--no-hatching"}, no_hatching);
  p.flag({"--no-lines"}, no_lines);
  p.flag({"--no-order"}, no_order);
  p.flag({"--stats"}, o.stats);
  p.option({"--paper"}, "a4, a3, a5, letter or WxHmm (e.g. 300x200mm)",
           [&o](Value v) { return parse_paper(v, o.paper); });
  p.option({"--margin"}, "a margin in millimetres >= 0", [&o](Value v) { return number(v, o.margin_mm, 0); });
  p.option({"--pen-width"}, "a width in millimetres > 0", [&o](Value v) {
    return number(v, o.pen_width_mm, 0) && o.pen_width_mm > 0;
  });
  p.option({"--join"}, "a distance in pixels >= 0", [&o](Value v) { return number(v, o.join_px, 0); });
  p.option({"--min-width"}, "a width in pixels >= 0",
           [&o](Value v) { return number(v, o.min_width_px, 0); });
  p.option({"--simplify"}, "a distance in pixels >= 0",
           [&o](Value v) { return number(v, o.simplify_px, 0); });
  p.option({"--ink-threshold"}, "a coverage in 0..1", [&o](Value v) {
    return number(v, o.ink_threshold, 0) && o.ink_threshold <= 1;
  });
  p.checked_option({"--color", "--colour"}, "KIND=#RRGGBB", [&o](Value v) {
    const auto eq = v.find('=');
    const std::string kind = eq == std::string::npos ? "" : v.substr(0, eq);
    Rgb rgb;
    if (eq == std::string::npos || !parse_colour(v.substr(eq + 1), rgb))
      return "--color needs KIND=#RRGGBB, e.g. hatching=#000000 (got '" + v + "')";
    std::vector<Kind> kinds;
    if (kind == "hatching") kinds = {Kind::Hatching};
    else if (kind == "profile") kinds = {Kind::Profile};
    else if (kind == "inner") kinds = {Kind::Inner};
    else if (kind == "boundary") kinds = {Kind::Boundary};
    else if (kind == "lines") kinds = {Kind::Profile, Kind::Inner, Kind::Boundary};
    else if (kind == "all") kinds = {Kind::Hatching, Kind::Profile, Kind::Inner, Kind::Boundary};
    else
      return "--color: unknown kind '" + kind +
             "' (hatching, profile, inner, boundary, lines or all)";
    for (Kind k : kinds) o.colours[static_cast<int>(k)] = rgb;
    return std::string();
  });
  std::vector<std::string> inputs;
  p.positional([&inputs](Value a) {
    inputs.push_back(a);
    return std::string();
  });
  if (!r.take(p.parse(args))) return r;
  if (inputs.empty()) return r.fail("no input file (an OpenEXR of povray-qmap's AOV layers)");
  if (inputs.size() > 1) return r.fail("one input file only (got " + std::to_string(inputs.size()) + ")");
  if (portrait && landscape) return r.fail("--portrait and --landscape exclude each other");
  if (no_hatching && no_lines) return r.fail("--no-hatching and --no-lines leave nothing to draw");
  o.input = inputs[0];
  if (o.output.empty()) o.output = default_output(o.input);
  if (o.output == o.input) return r.fail("the output would replace the input " + o.input);
  o.orientation = portrait ? Orientation::Portrait : landscape ? Orientation::Landscape : Orientation::Auto;
  o.hatching = !no_hatching;
  o.lines = !no_lines;
  o.order = !no_order;
  return r;
}

}  // namespace qsvg
