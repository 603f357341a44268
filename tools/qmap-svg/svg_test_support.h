// What the tests that run qmap-svg share: running it, reading back its SVG (polylines per
// layer, in millimetres and in image pixels), rasterising it with rsvg-convert at the render's
// size, and measuring it against the AOV layers.
#pragma once

#include <OpenImageIO/imagebuf.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include "common/process.h"
#include "common/text_file.h"
#include "paths.h"
#include "test_aov.h"

namespace qsvg::test {

namespace fs = std::filesystem;

struct ToolRun {
  int status = -1;
  std::string output;  // stdout and stderr
};

// Runs `argv` (argv[0] a path) with stdout and stderr into one file beside `work`.
inline ToolRun run(const std::vector<std::string>& argv, const fs::path& work) {
  qmap::tool::RunOptions options;
  options.stdout_file = options.stderr_file = (work / ("run-" + std::to_string(::getpid()) + ".log")).string();
  options.timeout_seconds = 600;
  const qmap::tool::RunResult r = qmap::tool::run_program(argv, options);
  return {r.exited ? r.exit_code : -1, qmap::tool::read_text(options.stdout_file) + r.error};
}

// A per-test work directory under `root`, emptied first.
inline fs::path work_dir(const std::string& root) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path d = fs::path(root) / (std::string(info->test_suite_name()) + "." + info->name());
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

struct SvgFile {
  double width_mm = 0, height_mm = 0;
  std::vector<std::string> layer_labels, layer_strokes;  // label, stroke colour
  std::vector<Stroke> strokes;                          // in mm; layer = 0-based layer index
};

// Reads qmap-svg's own output (one element a line).
inline SvgFile parse_svg(const std::string& text) {
  SvgFile f;
  std::smatch m;
  const std::regex svg_re("<svg [^>]*width=\"([0-9.]+)mm\" height=\"([0-9.]+)mm\"");
  if (std::regex_search(text, m, svg_re)) {
    f.width_mm = std::stod(m[1]);
    f.height_mm = std::stod(m[2]);
  }
  const std::regex layer_re("<g id=\"layer[0-9]+\" inkscape:groupmode=\"layer\" inkscape:label=\"([^\"]*)\"[^>]* stroke=\"(#[0-9a-f]{6})\"");
  const std::regex poly_re("<polyline(?: stroke-width=\"([0-9.]+)\")? points=\"([^\"]*)\"/>");
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t eol = text.find('\n', pos);
    const std::string line = text.substr(pos, eol == std::string::npos ? std::string::npos : eol - pos);
    pos = eol == std::string::npos ? text.size() : eol + 1;
    if (std::regex_search(line, m, layer_re)) {
      f.layer_labels.push_back(m[1]);
      f.layer_strokes.push_back(m[2]);
    } else if (line.compare(0, 9, "<polyline") == 0 && std::regex_search(line, m, poly_re)) {
      Stroke s;
      s.layer = static_cast<int>(f.layer_labels.size()) - 1;
      s.width = m[1].matched ? std::stod(m[1]) : 0;
      const std::string pts = m[2];
      const char* p = pts.c_str();
      char* end = nullptr;
      for (;;) {
        const double x = std::strtod(p, &end);
        if (end == p || *end != ',') break;
        const double y = std::strtod(end + 1, &end);
        s.points.push_back({x, y});
        p = end;
      }
      f.strokes.push_back(std::move(s));
    }
  }
  return f;
}

// rsvg-convert's rendering of `svg` at width x height pixels: 1 where its alpha >= 0.5.
inline std::vector<char> rasterise(const fs::path& svg, int width, int height, const fs::path& work,
                                   const fs::path& png) {
  const ToolRun r = run({QMAP_RSVG_CONVERT, "-w", std::to_string(width), "-h", std::to_string(height),
                     "-o", png.string(), svg.string()},
                    work);
  EXPECT_EQ(r.status, 0) << r.output;
  OIIO::ImageBuf img(png.string());
  EXPECT_TRUE(img.read(0, 0, true, OIIO::TypeDesc::FLOAT)) << img.geterror();
  std::vector<char> m(static_cast<std::size_t>(width) * height, 0);
  if (img.spec().width != width || img.spec().height != height) {
    ADD_FAILURE() << png << " is " << img.spec().width << "x" << img.spec().height;
    return m;
  }
  const int nch = img.spec().nchannels;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      float px[4] = {0, 0, 0, 1};
      img.getpixel(x, y, px, 4);
      m[static_cast<std::size_t>(y) * width + x] = (nch == 4 ? px[3] : 1 - px[0]) >= 0.5f;
    }
  return m;
}

// A point (image pixels) lies on visible ink when one of the pixels whose centres are
// within one pixel of it each way has raster ink (raster_ink).
inline bool on_ink(const std::vector<char>& ink, int width, int height, Point p) {
  const int x0 = static_cast<int>(std::floor(p.x - 1)), y0 = static_cast<int>(std::floor(p.y - 1));
  for (int y = y0; y <= y0 + 2; ++y)
    for (int x = x0; x <= x0 + 2; ++x) {
      if (x < 0 || y < 0 || x >= width || y >= height) continue;
      if (std::hypot(x + 0.5 - p.x, y + 0.5 - p.y) > 1.0) continue;
      if (ink[static_cast<std::size_t>(y) * width + x]) return true;
    }
  return false;
}

// Pen-up travel of the strokes as written (mm): from the sheet's corner to each layer's first
// stroke, then from each stroke's end to the next's start.
inline double travel(const SvgFile& f) { return pen_up_travel(f.strokes, {0, 0}); }

}  // namespace qsvg::test
