// File: tests/render/figure_render.h
// The figure scenes' picture tests (figures_test.cpp, figures_motion_test.cpp) render a scene
// of scenes/ (or of QMAP_FIGURE_SCENE_DIR, for mutation checks on a copy) with the patched
// binary, linear output, and read the picture back.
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

// Renders STEM.pov at WIDTH x HEIGHT (File_Gamma=1.0, plus MORE) to DIR/TAG.png; a failed
// render or an unreadable picture is a test failure, and the image is then invalid.
inline Image render_figure(const std::string& stem, const fs::path& dir, const std::string& tag,
                           int width, int height, const std::vector<std::string>& more = {}) {
  RenderOptions o;
  o.width = width;
  o.height = height;
  o.extra = {"File_Gamma=1.0"};
  o.extra.insert(o.extra.end(), more.begin(), more.end());
  const fs::path png = dir / (tag + ".png");
  RunResult r = render(config().patched, figure_scene(stem), png, o);
  EXPECT_TRUE(r.ok()) << tag << ": " << r.status() << "\n  " << r.command << "\n"
                      << tail(r.out + r.err);
  Image img = read_image(png);
  EXPECT_TRUE(img.valid()) << png << ": " << img.error;
  return img;
}

}  // namespace qmap_test
