// Unit tests of qmap-svg's parts on fields with known answers (no files, no programs).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "aov.h"
#include "convert.h"
#include "drawing.h"
#include "paths.h"
#include "svg_args.h"
#include "test_aov.h"
#include "trace.h"

using namespace qsvg;

namespace {

// One object (id 1) with d1 = a X + b where X is the pixel column's centre (x + 0.5), the
// given gap and width everywhere, ink 1 in the slabs (Eq. 11-13) and 0 out, no lines.
Aov linear_field(int W, int H, double a, double b, double gap, double width) {
  Aov aov;
  aov.width = W;
  aov.height = H;
  auto& d = aov.add("d1");
  auto& g = aov.add("gap1");
  auto& w = aov.add("width1");
  auto& ink = aov.add("ink");
  auto& id = aov.add("id");
  for (const char* l : {"line.profile", "line.inner", "line.boundary"}) aov.add(l);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const std::size_t i = aov.index(x, y);
      d[i] = static_cast<float>(a * (x + 0.5) + b);
      g[i] = static_cast<float>(gap);
      w[i] = static_cast<float>(width);
      const double e = d[i] - gap * std::floor(d[i] / gap);
      ink[i] = e < width / 2 || e > gap - width / 2 ? 1 : 0;
      id[i] = 1;
    }
  return aov;
}

TraceOptions exact() {
  TraceOptions o;
  o.simplify = 0.01;
  return o;
}

std::vector<double> columns(const std::vector<Stroke>& strokes) {
  std::vector<double> xs;
  for (const Stroke& s : strokes) xs.push_back(s.points.front().x);
  std::sort(xs.begin(), xs.end());
  return xs;
}

}  // namespace

TEST(Paper, NamedAndMillimetres) {
  Paper p;
  ASSERT_TRUE(parse_paper("a4", p));
  EXPECT_EQ(p.width_mm, 210);
  EXPECT_EQ(p.height_mm, 297);
  ASSERT_TRUE(parse_paper("A3", p));
  EXPECT_EQ(p.height_mm, 420);
  ASSERT_TRUE(parse_paper("letter", p));
  EXPECT_DOUBLE_EQ(p.width_mm, 215.9);
  ASSERT_TRUE(parse_paper("300x200.5mm", p));
  EXPECT_EQ(p.width_mm, 300);
  EXPECT_EQ(p.height_mm, 200.5);
  for (const char* bad : {"a6", "300x200", "x200mm", "300xmm", "-3x2mm", "0x2mm", "3x2cm", ""})
    EXPECT_FALSE(parse_paper(bad, p)) << bad;
}

TEST(Paper, FitsAndCentresInsideTheMargin) {
  Paper a4;
  parse_paper("a4", a4);
  std::string error;
  auto pl = place(a4, Orientation::Auto, 10, 320, 240, error);
  ASSERT_TRUE(pl);
  EXPECT_TRUE(pl->landscape);  // a wide image turns the sheet
  EXPECT_EQ(pl->sheet_w, 297);
  EXPECT_EQ(pl->sheet_h, 210);
  EXPECT_DOUBLE_EQ(pl->scale, 190.0 / 240);  // the height is the tighter fit
  EXPECT_DOUBLE_EQ(pl->oy, 10);
  EXPECT_NEAR(pl->ox + 320 * pl->scale, 297 - pl->ox, 1e-9);  // centred
  pl = place(a4, Orientation::Portrait, 10, 320, 240, error);
  EXPECT_EQ(pl->sheet_w, 210);
  EXPECT_DOUBLE_EQ(pl->scale, 190.0 / 320);
  EXPECT_DOUBLE_EQ(pl->ox, 10);
  EXPECT_FALSE(place(a4, Orientation::Auto, 120, 320, 240, error));
  EXPECT_NE(error.find("margin of 120 mm"), std::string::npos) << error;
  Paper custom;
  parse_paper("320x240mm", custom);
  pl = place(custom, Orientation::Auto, 0, 320, 240, error);
  EXPECT_DOUBLE_EQ(pl->scale, 1);
  EXPECT_DOUBLE_EQ(pl->ox, 0);
  EXPECT_DOUBLE_EQ(pl->oy, 0);
}

TEST(Args, DefaultsAndColours) {
  auto r = parse_svg_args({"dir/render.exr"});
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.options.output, "dir/render.svg");
  EXPECT_EQ(r.options.paper.name, "a4");
  EXPECT_FALSE(r.options.force);
  r = parse_svg_args({"a.exr", "-o", "b.svg", "--force", "--color", "lines=#c00", "--paper", "a3",
                      "--stats", "--no-order"});
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_TRUE(r.options.force);
  EXPECT_FALSE(r.options.order);
  ASSERT_TRUE(r.options.colours[static_cast<int>(Kind::Profile)]);
  EXPECT_FLOAT_EQ((*r.options.colours[static_cast<int>(Kind::Boundary)])[0], 0.8f);
  EXPECT_FALSE(r.options.colours[static_cast<int>(Kind::Hatching)]);
  EXPECT_EQ(default_output("x"), "x.svg");
  EXPECT_EQ(default_output("a.b/c"), "a.b/c.svg");
  EXPECT_EQ(default_output(".hidden"), ".hidden.svg");
}

TEST(Args, Errors) {
  EXPECT_EQ(parse_svg_args({}).error, "no input file (an OpenEXR of povray-qmap's AOV layers)");
  EXPECT_EQ(parse_svg_args({"a.exr", "b.exr"}).error, "one input file only (got 2)");
  EXPECT_EQ(parse_svg_args({"a.exr", "--paper", "b5"}).error,
            "--paper needs a4, a3, a5, letter or WxHmm (e.g. 300x200mm)");
  EXPECT_EQ(parse_svg_args({"a.exr", "--color", "ink=#000"}).error,
            "--color: unknown kind 'ink' (hatching, profile, inner, boundary, lines or all)");
  EXPECT_EQ(parse_svg_args({"a.exr", "--color", "hatching=black"}).error,
            "--color needs KIND=#RRGGBB, e.g. hatching=#000000 (got 'hatching=black')");
  EXPECT_EQ(parse_svg_args({"a.exr", "--portrait", "--landscape"}).error,
            "--portrait and --landscape exclude each other");
  EXPECT_EQ(parse_svg_args({"a.exr", "-o", "a.exr"}).error, "the output would replace the input a.exr");
  EXPECT_EQ(parse_svg_args({"a.exr", "--margin", "-1"}).error, "--margin needs a margin in millimetres >= 0");
}

TEST(Layers, MissingAndMalformedAreNamed) {
  Aov a = linear_field(8, 8, 1, 0, 2, 0.5);
  EXPECT_EQ(check_layers(a, {}), "");
  Aov b = a;
  b.channels.erase("ink");
  EXPECT_EQ(check_layers(b, {}), "no 'ink' layer (povray-qmap writes it with its AOV output)");
  b = a;
  b.channels.erase("line.inner");
  EXPECT_EQ(check_layers(b, {}), "no 'line.inner' layer (povray-qmap writes it with its AOV output)");
  Needs no_lines;
  no_lines.lines = false;
  EXPECT_EQ(check_layers(b, no_lines), "");
  b = a;
  b.add("d2");
  EXPECT_EQ(check_layers(b, {}), "no 'gap2' layer (needed with 'd2')");
  b = a;
  b.channels["ink"][b.index(3, 2)] = 3.5f;
  EXPECT_EQ(check_layers(b, {}), "layer 'ink' is malformed: 3.5 at pixel (3, 2) is outside 0..1");
  b = a;
  b.channels["gap1"][b.index(1, 0)] = 0;
  EXPECT_EQ(check_layers(b, {}),
            "layer 'gap1' is malformed: 0 at pixel (1, 0), where 'd1' is 1.5 (a gap must be > 0)");
  b = a;
  b.channels["d1"][0] = std::numeric_limits<float>::infinity();
  EXPECT_EQ(check_layers(b, {}), "layer 'd1' is malformed: inf at pixel (0, 0)");
}

TEST(Hatching, LevelSetsOfALinearField) {
  // d = X + 0.2, gap 5: lines at X = 4.8, 9.8, ..., 34.8, the height of the image
  const auto s = trace_hatching(linear_field(40, 20, 1, 0.2, 5, 1), exact());
  ASSERT_EQ(s.size(), 7u);
  const auto xs = columns(s);
  for (int k = 0; k < 7; ++k) EXPECT_NEAR(xs[k], 5 * (k + 1) - 0.2, 1e-5);
  for (const Stroke& st : s) {
    ASSERT_EQ(st.points.size(), 2u);  // straight: simplified to its ends
    EXPECT_NEAR(std::fabs(st.points.back().y - st.points.front().y), 19, 1e-9);
    EXPECT_NEAR(st.width, 1, 1e-9);  // w / |grad d| = 1 / 1
  }
}

TEST(Hatching, WidthIsTheSlabOnTheImage) {
  // d = X / 2: |grad d| = 0.5 per pixel, so a slab of width 1 is 2 pixels wide
  const auto s = trace_hatching(linear_field(40, 10, 0.5, 0, 4, 1), exact());
  ASSERT_FALSE(s.empty());
  for (const Stroke& st : s) EXPECT_NEAR(st.width, 2, 1e-6);
}

TEST(Hatching, NoSpuriousLinesWhereTheGapJumps) {
  // gap 5 left of X = 20, 10 right of it: d / g jumps from 3.94 to 2.07 between the columns
  // 19 and 20; lines only at X = 4.8, 9.8, 14.8, 19.8 (gap 5) and 29.8 (gap 10)
  Aov a = linear_field(40, 12, 1, 0.2, 5, 1);
  for (int y = 0; y < 12; ++y)
    for (int x = 20; x < 40; ++x) a.channels["gap1"][a.index(x, y)] = 10;
  const auto xs = columns(trace_hatching(a, exact()));
  const std::vector<double> want = {4.8, 9.8, 14.8, 19.8, 29.8};
  ASSERT_EQ(xs.size(), want.size());
  for (std::size_t k = 0; k < want.size(); ++k) EXPECT_NEAR(xs[k], want[k], 1e-5);
}

TEST(Hatching, CutWhereTheInkIsOutAndNeverAcrossObjects) {
  Aov a = linear_field(40, 20, 1, 0.2, 5, 1);
  for (int y = 8; y < 12; ++y)
    for (int x = 0; x < 40; ++x) a.channels["ink"][a.index(x, y)] = 0.2f;
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 20; ++x) a.channels["id"][a.index(x, y)] = 2;  // another object left
  const auto s = trace_hatching(a, exact());
  // the line at X = 19.8 lies in the cells between the objects: none; the 6 others are cut in
  // two by the ink gap
  ASSERT_EQ(s.size(), 12u);
  for (const Stroke& st : s)
    for (const Point& p : st.points) {
      EXPECT_FALSE(p.y > 7.5 && p.y < 12.5) << p.x << "," << p.y;
      EXPECT_FALSE(p.x > 19.5 && p.x < 20.5) << p.x << "," << p.y;
    }
}

TEST(Hatching, ALineThatOnlyCrossesAnotherSetsMarksIsDropped) {
  // set 1: vertical slabs, inked; set 2: horizontal slabs, never inked alone (a mark
  // expression "0101": set 1 only). Set 2's lines have ink only where they cross set 1's.
  Aov a = linear_field(40, 40, 1, 0.2, 5, 1.5);
  auto& d2 = a.add("d2");
  auto& g2 = a.add("gap2");
  auto& w2 = a.add("width2");
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 40; ++x) {
      const std::size_t i = a.index(x, y);
      d2[i] = static_cast<float>(y + 0.5 + 0.2);
      g2[i] = 5;
      w2[i] = 1.5;
    }
  const auto s = trace_hatching(a, exact());
  ASSERT_EQ(s.size(), 7u);  // set 1's lines, none of set 2's crossings
  for (const Stroke& st : s) EXPECT_NEAR(st.points.front().x, st.points.back().x, 1e-6);
  // with set 2 inked too ("0111"), its lines are drawn
  auto& ink = a.channels["ink"];
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 40; ++x) {
      const double e = d2[a.index(x, y)] - 5 * std::floor(d2[a.index(x, y)] / 5);
      if (e < 0.75 || e > 4.25) ink[a.index(x, y)] = 1;
    }
  EXPECT_EQ(trace_hatching(a, exact()).size(), 14u);
}

TEST(Lines, CentreLineAndWidthOfABand) {
  Aov a = linear_field(60, 30, 1, 0, 1000, 0);
  auto& prof = a.channels["line.profile"];
  for (int y = 9; y < 12; ++y)
    for (int x = 10; x < 50; ++x) prof[a.index(x, y)] = 1;  // 3 px wide, 40 long
  const auto s = trace_lines(a, exact());
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].kind, Kind::Profile);
  for (const Point& p : s[0].points) EXPECT_NEAR(p.y, 10.5, 0.51);
  // drawn with round caps it covers the band: width 3, length 40
  EXPECT_NEAR(s[0].width, 3, 0.35);
  EXPECT_NEAR(s[0].length() + s[0].width, 40, 2.5);
}

TEST(Lines, ARingIsOneClosedStroke) {
  Aov a = linear_field(64, 64, 1, 0, 1000, 0);
  auto& inner = a.channels["line.inner"];
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const double r = std::hypot(x + 0.5 - 32, y + 0.5 - 32);
      inner[a.index(x, y)] = static_cast<float>(std::clamp(1.25 - std::fabs(r - 20), 0.0, 1.0));
    }
  const auto s = trace_lines(a, exact());
  ASSERT_EQ(s.size(), 1u);
  EXPECT_TRUE(s[0].closed());
  EXPECT_NEAR(s[0].length(), 2 * M_PI * 20, 4);
  EXPECT_NEAR(s[0].width, 1.5, 0.2);  // the coverage's integral across the ring
}

TEST(Paths, JoinWithinTheToleranceReversingWhereNeeded) {
  Stroke a, b, c;
  a.points = {{0, 0}, {10, 0}};
  b.points = {{20, 0}, {10.5, 0}};  // its end meets a's end
  c.points = {{22, 0}, {30, 0}};    // 2 px from b's start
  auto j = join({a, b, c}, 1.0);
  ASSERT_EQ(j.size(), 2u);
  EXPECT_EQ(j[0].points.size(), 4u);
  EXPECT_EQ(j[0].points.front(), (Point{0, 0}));
  EXPECT_EQ(j[0].points.back(), (Point{20, 0}));
  c.width = 2;  // only strokes of one width and one pen are joined
  c.points = {{20.5, 0}, {30, 0}};
  EXPECT_EQ(join({a, b, c}, 1.0).size(), 2u);
  c.width = 1;
  c.layer = 1;
  EXPECT_EQ(join({a, b, c}, 1.0).size(), 2u);
  EXPECT_EQ(join({a, b}, 0).size(), 2u);
}

TEST(Paths, GreedyOrderShortensTravelAndKeepsEveryStroke) {
  std::vector<Stroke> strokes;
  // short dashes scattered in a shuffled order (a fixed LCG)
  unsigned v = 12345;
  auto rnd = [&v] { return (v = v * 1103515245u + 12345u) / 4294967296.0; };
  for (int i = 0; i < 400; ++i) {
    Stroke s;
    const double x = rnd() * 500, y = rnd() * 400;
    s.points = {{x, y}, {x + 3, y + 1}};
    strokes.push_back(s);
  }
  const Point home{-10, -10};
  const double before = pen_up_travel(strokes, home);
  const auto ordered = order(strokes, home);
  ASSERT_EQ(ordered.size(), strokes.size());
  const double after = pen_up_travel(ordered, home);
  EXPECT_LT(after, 0.3 * before) << before << " -> " << after;
  double len_before = 0, len_after = 0;
  for (const Stroke& s : strokes) len_before += s.length();
  for (const Stroke& s : ordered) len_after += s.length();
  EXPECT_NEAR(len_before, len_after, 1e-6);
}

TEST(Paths, ALoopStartsNearestThePen) {
  Stroke loop, dash;
  dash.points = std::vector<Point>{{0, 0}, {1, 0}};
  // nearest the dash's end (1, 0): (50, 10)
  loop.points = std::vector<Point>{{50, 50}, {60, 50}, {60, 10}, {50, 10}, {50, 50}};
  const auto o = order({loop, dash}, {0, 0});
  ASSERT_EQ(o.size(), 2u);
  ASSERT_TRUE(o[1].closed());
  EXPECT_EQ(o[1].points.front(), (Point{50, 10}));
  EXPECT_EQ(o[1].points.size(), 5u);
  EXPECT_NEAR(o[1].length(), loop.length(), 1e-9);
  EXPECT_NEAR(pen_up_travel(o, {0, 0}), distance({1, 0}, {50, 10}), 1e-9);
}

TEST(Paths, SimplifyKeepsCorners) {
  std::vector<Point> p = {{0, 0}, {1, 0.01}, {2, 0}, {2, 1}, {2.01, 2}, {2, 3}};
  simplify(p, 0.1);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[1], (Point{2, 0}));
}

TEST(Pens, OneLayerPerInkColourLightestFirst) {
  Aov a = synthetic_sphere(160, 120);
  SvgOptions o;
  const Conversion c = convert(a, o);
  ASSERT_TRUE(c.ok) << c.error;
  ASSERT_EQ(c.pens.size(), 2u);
  // the dark red lines: linear (0.6, 0.05, 0.05) is sRGB #cb3f3f
  EXPECT_EQ(hex(c.pens[0].rgb), "#cb3f3f");
  EXPECT_EQ(c.pens[0].kinds, (std::vector<Kind>{Kind::Profile, Kind::Inner}));
  EXPECT_EQ(c.pens[1].kinds, (std::vector<Kind>{Kind::Hatching}));
  EXPECT_EQ(hex(c.pens[1].rgb), "#3f3f3f");  // the hatching: linear 0.05
  EXPECT_NE(c.svg.find("<g id=\"layer1\" inkscape:groupmode=\"layer\" inkscape:label=\"1 #"),
            std::string::npos);
  EXPECT_NE(c.svg.find("inkscape:label=\"2 #"), std::string::npos);
  // one pen for everything
  o.colours.fill(Rgb{0, 0, 0});
  const Conversion one = convert(a, o);
  ASSERT_EQ(one.pens.size(), 1u);
  EXPECT_EQ(hex(one.pens[0].rgb), "#000000");
  EXPECT_EQ(one.svg.find("layer2"), std::string::npos);
}

TEST(Convert, OrderingCutsTheSpheresPenUpTravel) {
  const Conversion c = convert(synthetic_sphere(320, 240), SvgOptions());
  ASSERT_TRUE(c.ok) << c.error;
  EXPECT_LT(c.travel_mm, 0.7 * c.travel_unordered_mm);
  EXPECT_LT(c.joined, c.traced);
}
