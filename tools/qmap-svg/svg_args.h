// Command line of qmap-svg (pure parsing, no I/O).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "common/args.h"
#include "drawing.h"
#include "paths.h"

namespace qsvg {

constexpr int kExitOk = 0;
constexpr int kExitTrouble = 1;  // unreadable input, bad or missing layer, existing output, write failure

struct SvgOptions {
  std::string input;
  std::string output;  // default: the input's name with .svg
  bool force = false;
  Paper paper;         // default a4
  Orientation orientation = Orientation::Auto;
  double margin_mm = 10;
  std::array<std::optional<Rgb>, kKinds> colours;  // --color KIND=#rrggbb
  double pen_width_mm = 0;                          // 0: the slabs' and lines' own widths
  bool hatching = true, lines = true;
  double join_px = 1.0;
  double simplify_px = 0.25;
  double min_width_px = 1.0;
  double ink_threshold = 0.5;
  bool order = true;
  bool stats = false;
  bool help = false;
};

using SvgParse = qmap::tool::Parsed<SvgOptions>;

SvgParse parse_svg_args(const std::vector<std::string>& args);  // without argv[0]
const char* svg_usage();
// "in.exr" -> "in.svg", "dir/a.b" -> "dir/a.svg", "noext" -> "noext.svg"
std::string default_output(const std::string& input);

}  // namespace qsvg
