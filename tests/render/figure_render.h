// File: tests/render/figure_render.h
// The picture tests (figures_test.cpp, figures_motion_test.cpp, pattern_test.cpp,
// tone_test.cpp) render a scene with the patched binary, linear output, and read the picture
// back; the figure scenes are those of scenes/ (or of QMAP_FIGURE_SCENE_DIR, for mutation
// checks on a copy).
#pragma once

#include <cstdlib>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "image_compare.h"
#include "povray_runner.h"

namespace qmap_test {

inline fs::path figure_scene(const std::string& stem) {
  const char* v = std::getenv("QMAP_FIGURE_SCENE_DIR");
  const fs::path dir = (v && *v) ? fs::path(v) : fs::path(QMAP_FIGURE_SCENE_DIR_DEFAULT);
  return dir / (stem + ".pov");
}

// Renders SCENE with the patched binary at WIDTH x HEIGHT on THREADS threads, in linear light
// (File_Gamma=1.0, plus MORE), to DIR/TAG.png; a failed render or an unreadable picture is a
// test failure, and the image is then invalid.
inline Image render_linear(const fs::path& scene, const fs::path& dir, const std::string& tag, int width,
                           int height, const std::vector<std::string>& more = {}, int threads = 1) {
  RenderOptions o;
  o.width = width;
  o.height = height;
  o.threads = threads;
  o.extra = {"File_Gamma=1.0"};
  o.extra.insert(o.extra.end(), more.begin(), more.end());
  const fs::path png = dir / (tag + ".png");
  RunResult r = render(config().patched, scene, png, o);
  EXPECT_TRUE(r.ok()) << tag << ": " << r.status() << "\n  " << r.command << "\n"
                      << tail(r.out + r.err);
  Image img = read_image(png);
  EXPECT_TRUE(img.valid()) << png << ": " << img.error;
  return img;
}

// `Declare=NAME=VALUE` options for DECLARES ("NAME=VALUE" each).
inline std::vector<std::string> declares(const std::vector<std::string>& names) {
  std::vector<std::string> out;
  for (const std::string& d : names) out.push_back("Declare=" + d);
  return out;
}

// The figure scene STEM.pov (figure_scene) by render_linear.
inline Image render_figure(const std::string& stem, const fs::path& dir, const std::string& tag,
                           int width, int height, const std::vector<std::string>& more = {}) {
  return render_linear(figure_scene(stem), dir, tag, width, height, more);
}

}  // namespace qmap_test
