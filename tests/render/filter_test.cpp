// File: tests/render/filter_test.cpp
// `filter on` (anti-aliased marks, qmap-reference.md section 5.8) along every path a
// texture takes to a surface. A filtering Q-map needs its pixel footprint, which only
// exists when the parser found the scene's objects to need ray cones: a plain texture,
// a texture_map entry, a mesh2 texture_list, a #default finish, a CSG child and a
// layered texture must each be found. Filtered marks have grey edges; `filter off`
// (the control) draws only ink and paper.
#include <gtest/gtest.h>

#include <ostream>
#include <string>

#include "image_compare.h"
#include "povray_runner.h"

namespace qmap_test {
namespace {

constexpr int kWidth = 64, kHeight = 48;

struct Counts {
  long object = 0, grey = 0;
};

Counts render_path(const std::string& tag, int path, int filter) {
  const fs::path dir = fresh_dir("FilterPaths", tag);
  RenderOptions o;
  o.width = kWidth;
  o.height = kHeight;
  o.extra = {"Declare=Path=" + std::to_string(path), "Declare=Filter=" + std::to_string(filter)};
  const fs::path png = dir / "out.png";
  const RunResult r = render(config().patched, config().scene_dir / "filter_paths.pov", png, o);
  EXPECT_TRUE(r.ok()) << tag << ": " << r.status() << "\n  " << r.command << "\n" << tail(r.out + r.err);
  const Image img = read_image(png);
  Counts c;
  if (!img.valid()) {
    ADD_FAILURE() << tag << ": " << img.error;
    return c;
  }
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      if (img.is_rgb(x, y, 0, 255, 0)) continue;  // background
      ++c.object;
      c.grey += !img.is_rgb(x, y, 0, 0, 0) && !img.is_rgb(x, y, 255, 255, 255);
    }
  return c;
}

// The paths of scenes/filter_paths.pov (its Declare=Path=N), each named for the ctest name.
struct FilterPath {
  int path;
  const char* name;
};
void PrintTo(const FilterPath& p, std::ostream* os) { *os << p.name; }
const FilterPath kPaths[] = {
    {0, "PlainTexture"},     {1, "TextureMapEntry"}, {2, "Mesh2TextureList"},
    {3, "DefaultFinish"},    {4, "CsgChildTexture"}, {5, "LayeredTextureTopLayer"},
};

class FilterPaths : public ::testing::TestWithParam<FilterPath> {};

TEST_P(FilterPaths, FilteredMarksHaveGreyEdgesAndUnfilteredDoNot) {
  const FilterPath p = GetParam();
  const Counts on = render_path(std::string(p.name) + "_on", p.path, 1);
  const Counts off = render_path(std::string(p.name) + "_off", p.path, 0);
  ASSERT_GT(on.object, kWidth * kHeight / 2) << "the quad should fill the picture";
  EXPECT_EQ(on.object, off.object);
  EXPECT_GT(on.grey, on.object / 10) << p.name << ": no anti-aliased edges with filter on";
  EXPECT_EQ(off.grey, 0) << p.name << ": filter off must stay binary";
}

INSTANTIATE_TEST_SUITE_P(Paths, FilterPaths, ::testing::ValuesIn(kPaths),
                         [](const ::testing::TestParamInfo<FilterPath>& i) { return std::string(i.param.name); });

}  // namespace
}  // namespace qmap_test
