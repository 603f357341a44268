// File: tests/render/lines_test.cpp
// Feature lines (issue 16) measured in the picture. scenes/lines.pov draws flat
// white objects on green with profile lines black, inner lines red and
// boundary lines blue, so each pixel tells its kind by colour; the test
// projects the scene's geometry itself (the camera's right vector follows the
// aspect ratio) and checks where each kind of line is:
//
//  * SphereProfile, IsosurfaceProfile, BlobProfile: every line pixel lies
//    within half the width plus 1 pixel of the band the profile should fill
//    (drawn on the near side: from the projected circle inward by the width),
//    the band's centre circle is covered to at least 98%, and a smooth round
//    object has no inner or boundary line.
//  * StencilSeesWhatTheRaySees: a no_image shell around the sphere changes nothing.
//  * SmoothMeshHasNoFalseCreases: a mesh2 sphere with normals draws no facet
//    edge at a 10-degree crease angle; the same mesh without normals does.
//  * CsgCubeEdges: a cube made of two CSG halves, from <3, 4, -5>: along its
//    6 projected profile edges there are profile pixels, along its 3 inner
//    edges inner pixels (>= 90% of the samples of each kind), every line
//    pixel lies near a projected visible edge (so the CSG seam draws nothing),
//    and there is no boundary line (one object).
//  * CubeAgreesWithQmapMeshEdges: the same cube through qmap-mesh --edges (edge
//    cylinders from the same eye): >= 90% of our profile and inner pixels lie
//    on its profile and inner edges respectively.
//  * CylinderCrease: no inner line on the side (interpolated normals turn
//    slowly); inner lines along the front of the top cap's rim, profile lines
//    along its back and along the bottom rim.
//  * CylinderOnBoxBoundary: a boundary line where the cylinder stands on the box.
//  * RefractedLines: the cube behind a glass sphere keeps its lines inside the
//    sphere's disc, moved by the refraction, and the glass alone draws none.
//  * DashesMoveWithTheObject, PatternDashesMoveWithTheObject: a Q-map inside
//    the line style dashes the profile (from slabs; from a pattern); moving the
//    sphere with its texture moves the dashes with it.
//  * ResolutionPair: 320x240 against 1280x960 box-filtered to 320x240: the
//    ink maps agree (the width follows the image).
//  * AntialiasingKeepsTheWidth: +A0.05 +R3 draws as much ink in the same places
//    as one sample per pixel (the supersamples' cones are 1/3 of a pixel).
//  * HorizonIsNoWiderThanAProfile: a floor plane's horizon draws no more ink than the
//    sphere's profile beside it (1.5x at most) at 320, 640 and 1280 wide.
//  * OneAndTwoThreadsAgree: +WT1 and +WT2 give the same pixels with lines.
//  * WithoutLinesRendersAsStock: without lines the scene renders exactly as
//    stock POV-Ray.
//  * DeclaredStyleDrawsAsWritten: lines { Style } with a declared (and copied) style draws
//    the same pixels as the block written out; lines { Style inner off } changes it.
//  * BadInputIsAParseError: a negative width, an angle outside 0..180, too few
//    samples and an unknown kind are parse errors naming file, line and range;
//    an unknown or misspelt item names the section's items and the nearest keyword.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "image_compare.h"
#include "povray_runner.h"

namespace qmap_test {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kWidth = 0.01;  // the scene's default line width (fraction of the image width)
constexpr int W = 320, H = 240;  // the tests' image size, unless a test says otherwise

struct V3 {
  double x = 0, y = 0, z = 0;
};
V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
V3 operator*(V3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V3 cross(V3 a, V3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
V3 unit(V3 a) { return a * (1.0 / std::sqrt(dot(a, a))); }

// POV-Ray's perspective camera with location, look_at, angle (horizontal),
// sky y, right = x * W / H, up = y. Pixel (i, j) covers [i, i+1) x [j, j+1).
struct Camera {
  V3 loc, dir, right, up;
  double dirLen, rightLen;
  int W, H;
  Camera(V3 location, V3 look_at, double angle_deg, int w, int h) : loc(location), W(w), H(h) {
    dir = unit(look_at - location);
    right = unit(cross(V3{0, 1, 0}, dir));
    up = unit(cross(dir, right));
    rightLen = double(w) / h;
    dirLen = 0.5 * rightLen / std::tan(angle_deg * kPi / 360.0);
  }
  void project(V3 p, double& x, double& y) const {
    const V3 q = p - loc;
    const double a = dot(q, dir), b = dot(q, right), c = dot(q, up);
    x = ((b / a) * dirLen / rightLen + 0.5) * W;
    y = (0.5 - (c / a) * dirLen) * H;
  }
};

enum class Px { Background, Surface, Profile, Inner, Boundary, Partial };

Px classify(const Image& img, int x, int y) {
  const uint8_t* p = img.at(x, y);
  const int r = p[0], g = p[1], b = p[2];
  if (r == 0 && g == 255 && b == 0) return Px::Background;
  if (std::min({r, g, b}) >= 200) return Px::Surface;
  if (std::max({r, g, b}) < 128) return Px::Profile;
  if (r >= 128 && g < 128 && b < 128) return Px::Inner;
  if (b >= 128 && r < 128 && g < 128) return Px::Boundary;
  return Px::Partial;
}
bool is_line(Px k) { return k == Px::Profile || k == Px::Inner || k == Px::Boundary; }
bool is_ink(Px k) { return k != Px::Background && k != Px::Surface; }

// Is there a pixel of kind k within `r` pixels (a square) of the point?
bool near_kind(const Image& img, double x, double y, Px k, int r = 1) {
  const int cx = int(std::floor(x)), cy = int(std::floor(y));
  for (int j = cy - r; j <= cy + r; ++j)
    for (int i = cx - r; i <= cx + r; ++i)
      if (i >= 0 && j >= 0 && i < img.width && j < img.height && classify(img, i, j) == k) return true;
  return false;
}

double seg_distance(double px, double py, double ax, double ay, double bx, double by) {
  const double dx = bx - ax, dy = by - ay, l2 = dx * dx + dy * dy;
  double t = l2 > 0 ? ((px - ax) * dx + (py - ay) * dy) / l2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(px - (ax + t * dx), py - (ay + t * dy));
}

// The scenes of scenes/lines.pov (its Declare=Scene=N), and the round objects of its
// Scene::Round (Declare=Shape=N); the values are the scene's numbers.
enum class Scene {
  Round = 0,            // a round object of radius 1 at the origin (Shape)
  CsgCube = 1,          // a cube of two CSG halves, seen from <3, 4, -5>
  Cylinder = 2,         // a cylinder seen from <0, 3, -6>
  CylinderOnBox = 3,    // a cylinder standing on a box: two objects
  CubeBehindGlass = 4,  // the cube behind a glass sphere (Glass=0: without the sphere)
  DashedSphere = 5,     // a sphere's profile dashed by a Q-map (Shift moves it, Pattern)
  FloorToTheHorizon = 6,  // a floor plane to the horizon (the middle row), a sphere on it
};
enum class Shape { Sphere = 0, Isosurface = 1, Blob = 2, SmoothMesh = 3, FlatMesh = 4 };
std::string declare(Shape s) { return "Shape=" + std::to_string(int(s)); }
// Where DashedSphere's dashes come from: a slab set's Q-map, or a pattern's (Pattern=1).
enum class Dashes { FromSlabs = 0, FromPattern = 1 };

// A render of scenes/lines.pov other than the default one.
struct Render {
  int width = W, height = H;
  int threads = 1;
  const fs::path* binary = nullptr;  // povray-qmap unless given
  std::vector<std::string> options;  // e.g. "+A0.05"
};

// Every test renders into its own fresh scratch directory, work/Lines/<test name>.
class Lines : public ::testing::Test {
 protected:
  void SetUp() override { dir = fresh_dir("Lines", ::testing::UnitTest::GetInstance()->current_test_info()->name()); }

  // dir/<tag>.png: the scene `scene` of lines.pov with the declares (e.g.
  // "Glass=0"). A render that fails is a test failure; an image that cannot be
  // read stops the test (an exception).
  Image render_lines(const std::string& tag, Scene scene, const std::vector<std::string>& declares = {},
                     const Render& run = Render()) const {
    RenderOptions o;
    o.width = run.width;
    o.height = run.height;
    o.threads = run.threads;
    o.extra = {"Declare=Scene=" + std::to_string(int(scene))};
    for (const auto& d : declares) o.extra.push_back("Declare=" + d);
    for (const auto& x : run.options) o.extra.push_back(x);
    const fs::path png = dir / (tag + ".png");
    RunResult r = render(run.binary ? *run.binary : config().patched, config().scene_dir / "lines.pov", png, o);
    EXPECT_TRUE(r.ok()) << tag << ": " << r.status() << "\n  " << r.command << "\n" << tail(r.out + r.err);
    Image img = read_image(png);
    if (!img.valid()) throw std::runtime_error(tag + ": no image in " + dir.string() + ": " + img.error);
    return img;
  }

  // The scene's camera (angle 40) from `eye` to `look_at`, for a W x H image.
  static Camera camera(V3 eye, V3 look_at) { return Camera(eye, look_at, 40, W, H); }

  void expect_round_profile(Shape shape) const;
  void expect_dashes_move_with_the_object(Dashes dashes) const;
  void expect_same_ink(const Image& reference, int reference_factor, const Image& test, int test_factor,
                       const std::string& what) const;

  fs::path dir;
};

// ---- round objects: the profile against the projected circle ----------------

void Lines::expect_round_profile(Shape shape) const {
  const Image img = render_lines("round", Scene::Round, {declare(shape)});
  // A unit sphere 5 away on the axis: its silhouette is a circle of angular
  // radius asin(1/5) around the image centre.
  const Camera cam = camera({0, 0, -5}, {0, 0, 0});
  const double rho = std::tan(std::asin(0.2)) * cam.dirLen / cam.rightLen * W;
  const double w = kWidth * W;  // 3.2 pixels
  const double cx = W / 2.0, cy = H / 2.0;
  long line = 0, outside = 0, other_kinds = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const Px k = classify(img, x, y);
      if (!is_ink(k)) continue;
      const double d = std::hypot(x + 0.5 - cx, y + 0.5 - cy);
      // the band's centre circle is rho - w/2: within w/2 + 1 pixel of it
      ++line;
      if (std::fabs(d - (rho - 0.5 * w)) > 0.5 * w + 1.0) ++outside;
      if (k == Px::Inner || k == Px::Boundary) ++other_kinds;
    }
  int samples = 720, covered = 0;
  for (int i = 0; i < samples; ++i) {
    const double a = 2 * kPi * (i + 0.5) / samples, r = rho - 0.5 * w;
    const int x = int(std::floor(cx + r * std::cos(a))), y = int(std::floor(cy + r * std::sin(a)));
    covered += classify(img, x, y) == Px::Profile;
  }
  EXPECT_GT(line, long(2 * kPi * rho * w * 0.8)) << "too few line pixels; in " << dir;
  EXPECT_EQ(outside, 0) << "line pixels farther than w/2 + 1 px from the profile band (of " << line
                        << "); in " << dir;
  EXPECT_GE(covered, int(std::ceil(0.98 * samples))) << "profile coverage of the circle; in " << dir;
  EXPECT_EQ(other_kinds, 0) << "inner or boundary pixels on a smooth round object; in " << dir;
}

TEST_F(Lines, SphereProfile) { expect_round_profile(Shape::Sphere); }
TEST_F(Lines, IsosurfaceProfile) { expect_round_profile(Shape::Isosurface); }
TEST_F(Lines, BlobProfile) { expect_round_profile(Shape::Blob); }

// A no_image sphere just around the sphere: the camera rays pass through it,
// and so must the stencil rays (no boundary lines against it, the same picture).
TEST_F(Lines, StencilSeesWhatTheRaySees) {
  const Image plain = render_lines("plain", Scene::Round);
  const Image shell = render_lines("shell", Scene::Round, {"Shell=1"});
  const ImageDiff d = diff(plain, shell);
  EXPECT_TRUE(d.identical()) << "a no_image object changes the lines: " << d.summary() << "\n  in " << dir;
}

// A mesh2 sphere of 15-degree facets: with its normals (smooth) no facet edge
// is drawn even at a crease angle of 10 degrees; without them (flat facets)
// the facet edges are inner lines.
TEST_F(Lines, SmoothMeshHasNoFalseCreases) {
  auto inner_pixels = [&](Shape shape, const std::string& tag) {
    const Image img = render_lines(tag, Scene::Round, {declare(shape), "Angle=10"});
    long n = 0, ink = 0;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) {
        n += classify(img, x, y) == Px::Inner;
        ink += is_ink(classify(img, x, y));
      }
    EXPECT_GT(ink, 800) << tag << ": no profile; in " << dir;
    return n;
  };
  EXPECT_EQ(inner_pixels(Shape::SmoothMesh, "smooth"), 0) << "facet edges drawn on a smooth mesh; in " << dir;
  EXPECT_GT(inner_pixels(Shape::FlatMesh, "flat"), 1000) << "the flat mesh's facet edges are missing; in " << dir;
}

// ---- the CSG cube from <3, 4, -5> ---------------------------------------------

struct Edge {
  V3 a, b;
  bool inner;
  V3 face;  // the centre of a visible adjacent face
};

std::vector<Edge> visible_cube_edges(V3 eye) {
  std::vector<Edge> out;
  const V3 n[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  auto visible = [&](V3 f) { return dot(f, eye - f) > 0; };
  for (int i = 0; i < 6; ++i)
    for (int j = i + 1; j < 6; ++j) {
      if (dot(n[i], n[j]) != 0) continue;  // opposite faces share no edge
      const V3 c = n[i] + n[j];             // the edge's midpoint
      const V3 along = cross(n[i], n[j]);
      const bool vi = visible(n[i]), vj = visible(n[j]);
      if (!vi && !vj) continue;
      out.push_back(Edge{c - along, c + along, vi && vj, vi ? n[i] : n[j]});
    }
  return out;
}

TEST_F(Lines, CsgCubeEdges) {
  const Image img = render_lines("cube", Scene::CsgCube);
  const V3 eye{3, 4, -5};
  const Camera cam = camera(eye, {0, 0, 0});
  const std::vector<Edge> edges = visible_cube_edges(eye);
  int profile_edges = 0, inner_edges = 0;
  int samples[2] = {0, 0}, hits[2] = {0, 0};
  for (const Edge& e : edges) {
    (e.inner ? inner_edges : profile_edges)++;
    int s = 0, h = 0;
    for (int i = 0; i < 50; ++i) {
      const double t = 0.15 + 0.7 * i / 49.0;
      double x, y;
      cam.project(e.a + (e.b - e.a) * t, x, y);
      ++s;
      h += near_kind(img, x, y, e.inner ? Px::Inner : Px::Profile);
    }
    samples[e.inner] += s;
    hits[e.inner] += h;
    EXPECT_GE(h, 40) << (e.inner ? "inner" : "profile") << " edge mostly missing; in " << dir;
  }
  ASSERT_EQ(profile_edges, 6);
  ASSERT_EQ(inner_edges, 3);
  EXPECT_GE(hits[0], 0.9 * samples[0]) << "profile edges; in " << dir;
  EXPECT_GE(hits[1], 0.9 * samples[1]) << "inner edges; in " << dir;

  // Every line pixel near a projected visible edge: nothing on the faces, nothing on the seam.
  const double w = kWidth * W;
  long line = 0, stray = 0, boundary = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const Px k = classify(img, x, y);
      if (!is_line(k)) continue;
      ++line;
      boundary += k == Px::Boundary;
      double best = 1e9;
      for (const Edge& e : edges) {
        double ax, ay, bx, by;
        cam.project(e.a, ax, ay);
        cam.project(e.b, bx, by);
        best = std::min(best, seg_distance(x + 0.5, y + 0.5, ax, ay, bx, by));
      }
      if (best > w + 1.5) ++stray;
    }
  EXPECT_GT(line, 200);
  EXPECT_LE(stray, line / 100) << "line pixels away from every edge (of " << line << "); in " << dir;
  EXPECT_EQ(boundary, 0) << "a boundary inside one CSG object; in " << dir;
}

// The same cube as a mesh through qmap-mesh --edges (its profile edges seen
// from the eye, and its creases, as cylinders): our line pixels lie on its
// edges, kind by kind, for at least 90% of them.
TEST_F(Lines, CubeAgreesWithQmapMeshEdges) {
  const fs::path mesh_tool = config().patched.parent_path() / "qmap-mesh";
  if (!fs::exists(mesh_tool)) GTEST_SKIP() << "no " << mesh_tool;
  write_text(dir / "cube.off",
             "OFF\n8 12 0\n-1 -1 -1\n1 -1 -1\n1 1 -1\n-1 1 -1\n-1 -1 1\n1 -1 1\n1 1 1\n-1 1 1\n"
             "3 0 2 1\n3 0 3 2\n3 4 5 6\n3 4 6 7\n3 0 1 5\n3 0 5 4\n3 3 7 6\n3 3 6 2\n"
             "3 0 4 7\n3 0 7 3\n3 1 2 6\n3 1 6 5\n");
  const RunResult m = run_process({mesh_tool.string(), (dir / "cube.off").string(), "-o",
                                   (dir / "cube.inc").string(), "--name", "Cube", "--crease", "30",
                                   "--edges", "--eye", "3,4,-5", "--radius", "0.02"},
                                  dir, dir, 60);
  ASSERT_TRUE(m.ok()) << m.status() << "\n" << m.out << m.err;
  write_text(dir / "mesh.pov",
             "#version 3.7;\nglobal_settings { assumed_gamma 1 }\n#include \"cube.inc\"\n"
             "background { rgb <0, 1, 0> }\n"
             "camera { location <3, 4, -5> look_at <0, 0, 0> angle 40 right x*image_width/image_height up y }\n"
             "object { Cube pigment { rgb 1 } finish { ambient 1 diffuse 0 } }\n"
             "object { Cube_Profile_Edges pigment { rgb 0 } finish { ambient 1 diffuse 0 } }\n"
             "object { Cube_Inner_Edges pigment { rgb <1, 0, 0> } finish { ambient 1 diffuse 0 } }\n");
  RenderOptions o;
  o.width = 320;
  o.height = 240;
  o.cwd = dir;
  o.library_paths = {dir};
  const RunResult r = render(config().patched, dir / "mesh.pov", dir / "mesh.png", o);
  ASSERT_TRUE(r.ok()) << r.status() << "\n" << tail(r.out + r.err);
  const Image mesh = read_image(dir / "mesh.png");
  const Image ours = render_lines("ours", Scene::CsgCube);
  ASSERT_TRUE(mesh.valid()) << mesh.error;
  long lines = 0, agree = 0, mesh_edge = 0;
  for (int y = 0; y < ours.height; ++y)
    for (int x = 0; x < ours.width; ++x) {
      mesh_edge += is_line(classify(mesh, x, y));
      const Px k = classify(ours, x, y);
      if (k != Px::Profile && k != Px::Inner) continue;
      ++lines;
      agree += near_kind(mesh, x + 0.5, y + 0.5, k, 4);  // within the line's width (3.2 px)
    }
  EXPECT_GT(mesh_edge, 300) << "qmap-mesh's edges are missing; in " << dir;
  EXPECT_GT(lines, 300);
  EXPECT_GE(agree, lines * 9 / 10) << agree << " of " << lines << " line pixels on qmap-mesh's edges; in "
                                   << dir;
}

// ---- cylinders -------------------------------------------------------------------

TEST_F(Lines, CylinderCrease) {
  const Image img = render_lines("cylinder", Scene::Cylinder);
  const V3 eye{0, 3, -6};
  const Camera cam = camera(eye, {0, 0, 0});
  // The side, away from its rims and its profile: white, no inner line.
  long side = 0, side_white = 0, side_inner = 0;
  for (int i = 0; i < 60; ++i)
    for (int j = 0; j < 20; ++j) {
      const double phi = -kPi / 2 + (i - 29.5) / 29.5 * 0.9;  // around the front (-z), off the profile
      const V3 p{std::cos(phi), -0.75 + 1.5 * j / 19.0, std::sin(phi)};
      double x, y;
      cam.project(p, x, y);
      const Px k = classify(img, int(x), int(y));
      ++side;
      side_white += k == Px::Surface;
      side_inner += k == Px::Inner;
    }
  EXPECT_EQ(side_inner, 0) << "inner lines on the cylinder's side; in " << dir;
  EXPECT_GE(side_white, side * 99 / 100) << "the side should be plain; in " << dir;
  // The rims: top front = inner, top back = profile, bottom front = profile.
  int n[3] = {0, 0, 0}, h[3] = {0, 0, 0};
  for (int i = 0; i < 180; ++i) {
    const double phi = 2 * kPi * (i + 0.5) / 180;
    const V3 nside{std::cos(phi), 0, std::sin(phi)};
    const V3 top{nside.x, 1, nside.z}, bottom{nside.x, -1, nside.z};
    const double facing = dot(nside, unit(eye - top));
    if (std::fabs(facing) < 0.15) continue;  // near the profile's turning points
    double x, y;
    if (facing > 0) {
      cam.project(top, x, y);
      ++n[0];
      h[0] += near_kind(img, x, y, Px::Inner);
      if (dot(nside, unit(eye - bottom)) > 0.15) {
        cam.project(bottom, x, y);
        ++n[2];
        h[2] += near_kind(img, x, y, Px::Profile);
      }
    } else {
      cam.project(top, x, y);
      ++n[1];
      h[1] += near_kind(img, x, y, Px::Profile);
    }
  }
  EXPECT_GE(h[0], 0.9 * n[0]) << "inner line at the top cap's front rim (" << h[0] << " of " << n[0]
                              << "); in " << dir;
  EXPECT_GE(h[1], 0.9 * n[1]) << "profile at the top cap's back rim (" << h[1] << " of " << n[1]
                              << "); in " << dir;
  EXPECT_GE(h[2], 0.9 * n[2]) << "profile at the bottom rim (" << h[2] << " of " << n[2] << "); in "
                              << dir;
}

TEST_F(Lines, CylinderOnBoxBoundary) {
  const Image img = render_lines("stand", Scene::CylinderOnBox);
  const V3 eye{0, 3, -6};
  const Camera cam = camera(eye, {0, 0.5, 0});
  int n = 0, h = 0;
  for (int i = 0; i < 180; ++i) {
    const double phi = 2 * kPi * (i + 0.5) / 180;
    const V3 p{0.8 * std::cos(phi), 0, 0.8 * std::sin(phi)};
    if (dot(V3{std::cos(phi), 0, std::sin(phi)}, unit(eye - p)) < 0.15) continue;  // the front half
    double x, y;
    cam.project(p, x, y);
    ++n;
    h += near_kind(img, x, y, Px::Boundary);
  }
  EXPECT_GT(n, 60);
  EXPECT_GE(h, 0.9 * n) << "boundary where the cylinder stands (" << h << " of " << n << "); in " << dir;
  // No boundary line away from the contact: the box's own edges are profile or inner.
  long boundary = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) boundary += classify(img, x, y) == Px::Boundary;
  EXPECT_LE(boundary, long(2 * kPi * 0.8 * 60 * 3)) << "boundary pixels far too many; in " << dir;
}

// ---- refraction -------------------------------------------------------------------

TEST_F(Lines, RefractedLines) {
  const Image glass = render_lines("glass", Scene::CubeBehindGlass);
  const Image bare = render_lines("bare", Scene::CubeBehindGlass, {"Glass=0"});
  const Image plain = render_lines("glass_nolines", Scene::CubeBehindGlass, {"Lines=0"});
  const Camera cam = camera({0, 0, -6}, {0, 0, 0});
  // The glass sphere <0, 0, -1>, 1.2 is 5 away on the axis: a disc.
  const double rho = std::tan(std::asin(1.2 / 5.0)) * cam.dirLen / cam.rightLen * W;
  long in_glass = 0, moved = 0, plain_lines = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      if (std::hypot(x + 0.5 - W / 2.0, y + 0.5 - H / 2.0) > rho - 3) continue;
      const bool g = is_line(classify(glass, x, y));
      in_glass += g;
      moved += g && !is_line(classify(bare, x, y));
      plain_lines += is_line(classify(plain, x, y));
    }
  EXPECT_GT(in_glass, 150) << "the cube's lines are missing behind the glass; in " << dir;
  EXPECT_GT(moved, in_glass / 4) << "the lines seen through the glass should be refracted; in " << dir;
  EXPECT_EQ(plain_lines, 0) << "line-coloured pixels without lines; in " << dir;
}

// ---- Q-mapped lines ---------------------------------------------------------------------

// Dashes of a Q-map inside the line style stay on the object: moved up by 0.1
// (6 pixels, a quarter of the dashes' period) with its texture, the sphere's
// dashed profile is the first picture moved by 6 pixels, and not the same
// picture (the dashes are not fixed to the screen).
void Lines::expect_dashes_move_with_the_object(Dashes dashes) const {
  constexpr int kShift = 6;  // 60 pixels per unit
  const std::string pattern = std::to_string(int(dashes)), p = "Pattern=" + pattern;
  const Image a = render_lines("at0_p" + pattern, Scene::DashedSphere, {p});
  const Image b = render_lines("moved_p" + pattern, Scene::DashedSphere, {"Shift=0.1", p});
  long ink = 0, moved_same = 0, fixed_same = 0, surface = 0;
  for (int y = kShift; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const bool ia = classify(a, x, y) == Px::Profile;
      const bool ib = classify(b, x, y - kShift) == Px::Profile;  // image y grows downward
      ink += ia;
      moved_same += ia && ib;
      fixed_same += ia && classify(b, x, y) == Px::Profile;
      surface += classify(a, x, y) != Px::Background;
    }
  // A dashed profile: at most about half of a full one (2 pi 90 px * 3.2 px = 1800).
  EXPECT_GT(ink, 300) << "no dashes; in " << dir;
  EXPECT_LT(ink, 1200) << "the profile is not dashed; in " << dir;
  EXPECT_GE(moved_same, ink * 85 / 100) << "dashes should move with the sphere; in " << dir;
  EXPECT_LE(fixed_same, ink * 70 / 100) << "dashes look fixed to the screen; in " << dir;
  EXPECT_GT(surface, 20000);
}

TEST_F(Lines, DashesMoveWithTheObject) { expect_dashes_move_with_the_object(Dashes::FromSlabs); }

// The same dashes from a pattern (gradient y) in the line style's Q-map: it is
// evaluated with the rendering thread's data there too.
TEST_F(Lines, PatternDashesMoveWithTheObject) { expect_dashes_move_with_the_object(Dashes::FromPattern); }

// ---- resolution, threads, stock ---------------------------------------------------------

// 255 - min(r, g, b) on object pixels (lines are dark in some channel), 0 on the background.
std::vector<double> ink_map(const Image& img, int factor) {
  const int w = img.width / factor, h = img.height / factor;
  std::vector<double> m(size_t(w) * h, 0.0);
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const uint8_t* p = img.at(x, y);
      const bool bg = p[0] == 0 && p[1] == 255 && p[2] == 0;
      const double ink = bg ? 0.0 : 255.0 - std::min({p[0], p[1], p[2]});
      m[size_t(y / factor) * w + x / factor] += ink / (factor * factor);
    }
  return m;
}

double total_ink(const std::vector<double>& m) {
  double ink = 0;
  for (double v : m) ink += v;
  return ink;
}

// The ink of `test` against `reference`, each box-filtered by its factor to
// one size: the same amount within 15%, in the same places (weighted Jaccard
// overlap at least 0.75).
void Lines::expect_same_ink(const Image& reference, int reference_factor, const Image& test, int test_factor,
                            const std::string& what) const {
  const std::vector<double> a = ink_map(reference, reference_factor), b = ink_map(test, test_factor);
  ASSERT_EQ(a.size(), b.size()) << what;
  double both = 0, either = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    both += std::min(a[i], b[i]);
    either += std::max(a[i], b[i]);
  }
  const double ratio = total_ink(b) / total_ink(a), jaccard = both / either;
  std::printf("ink %s = %.3f, weighted Jaccard = %.3f\n", what.c_str(), ratio, jaccard);
  EXPECT_NEAR(ratio, 1.0, 0.15) << "total ink " << what << "; in " << dir;
  EXPECT_GE(jaccard, 0.75) << "ink overlap (weighted Jaccard), " << what << "; in " << dir;
}

// The widths scale with the image: 1280x960, box-filtered to 320x240, has the
// same ink as 320x240.
TEST_F(Lines, ResolutionPair) {
  const Image small = render_lines("small", Scene::CsgCube);
  expect_same_ink(small, 1, render_lines("large", Scene::CsgCube, {}, Render{1280, 960}), 4, "1280x960 / 320x240");
  // And a thin-line control: half the width gives clearly less ink.
  const Image thin = render_lines("thin", Scene::CsgCube, {"Width=0.005"});
  EXPECT_LT(total_ink(ink_map(thin, 1)), 0.75 * total_ink(ink_map(small, 1)))
      << "halving the width should thin the lines; in " << dir;
}

// +A (method 1, 3x3 supersamples at the edges): the supersamples' ray cones
// are a third of a pixel, and the lines keep their width (same ink as 1 spp).
TEST_F(Lines, AntialiasingKeepsTheWidth) {
  const Image one = render_lines("spp1", Scene::CsgCube);
  const Image aa = render_lines("aa", Scene::CsgCube, {}, Render{W, H, 1, nullptr, {"+A0.05", "+AM1", "+R3"}});
  expect_same_ink(one, 1, aa, 1, "+A / 1 spp");
}

// +WT1 and +WT2 give the same pixels with lines; the pixels compared do hold lines (the
// same scene without them differs).
TEST_F(Lines, OneAndTwoThreadsAgree) {
  const Image one = render_lines("wt1", Scene::CsgCube);
  const Image two = render_lines("wt2", Scene::CsgCube, {}, Render{W, H, 2});
  const ImageDiff d = diff(one, two);
  EXPECT_TRUE(d.identical()) << "+WT1 vs +WT2: " << d.summary() << "\n  in " << dir;
  const Image plain = render_lines("nolines", Scene::CsgCube, {"Lines=0"});
  EXPECT_GT(diff(one, plain).differing_pixels, 500) << "the lines are not drawn; in " << dir;
}

// Without lines the scene renders exactly as stock POV-Ray renders it.
TEST_F(Lines, WithoutLinesRendersAsStock) {
  const Image plain = render_lines("nolines", Scene::CsgCube, {"Lines=0"});
  const Image stock = render_lines("stock", Scene::CsgCube, {"Lines=0"}, Render{W, H, 1, &config().stock});
  const ImageDiff s = diff(plain, stock);
  EXPECT_TRUE(s.identical()) << "without lines vs stock: " << s.summary() << "\n  in " << dir;
}

// An infinite floor's horizon (the middle row) is drawn as a profile no wider than the
// sphere's beside it: the ink down a column left of the sphere, across the horizon, is at
// most 1.5 times the ink down the middle column across the sphere's top, at 320, 640 and
// 1280 wide with width 0.004 (1.3, 2.6, 5.1 px). Before, the stencil rays offset into the
// floor started behind it at such grazing angles and missed it: 10, 20 and 41 rows.
TEST_F(Lines, HorizonIsNoWiderThanAProfile) {
  for (const int w : {320, 640, 1280}) {
    const int h = w * 3 / 4;
    const Image img = render_lines("horizon" + std::to_string(w), Scene::FloorToTheHorizon, {"Width=0.004"},
                                   Render{w, h});
    auto column_ink = [&](int x, int y0, int y1) {
      double ink = 0.0;
      for (int y = y0; y < y1; ++y) {
        const uint8_t* p = img.at(x, y);
        ink += 1.0 - std::max({p[0], p[1], p[2]}) / 255.0;
      }
      return ink;
    };
    const double horizon = column_ink(w / 20, h / 4, 3 * h / 4);
    const double profile = column_ink(w / 2, 0, h / 2);  // the sphere's top
    EXPECT_GT(profile, 0.3 * 0.004 * w) << w << " wide: no profile at the sphere's top; in " << dir;
    EXPECT_GT(horizon, 0.0) << w << " wide: the horizon is drawn (a profile against the sky); in " << dir;
    EXPECT_LE(horizon, 1.5 * profile) << w << " wide: horizon ink " << horizon << " px against the profile's "
                                      << profile << " px; in " << dir;
  }
}

// A declared line style (#declare Style = lines { ... }, copied, then lines { Style })
// draws exactly what the same block written in the finish draws, and a block that starts
// from it can change it (lines { Style inner off }: no inner line is left).
TEST_F(Lines, DeclaredStyleDrawsAsWritten) {
  const Image written = render_lines("written", Scene::CsgCube);
  const Image declared = render_lines("declared", Scene::CsgCube, {"Declared=1"});
  const ImageDiff d = diff(written, declared);
  EXPECT_TRUE(d.identical()) << "lines { Style } vs the block written out: " << d.summary() << "\n  in " << dir;
  auto count = [](const Image& img, Px kind) {
    long n = 0;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) n += classify(img, x, y) == kind;
    return n;
  };
  EXPECT_GT(count(written, Px::Inner), 200) << "the cube's inner lines; in " << dir;
  const Image changed = render_lines("changed", Scene::CsgCube, {"Declared=2"});
  EXPECT_EQ(count(changed, Px::Inner), 0) << "lines { Style inner off } keeps inner lines; in " << dir;
  EXPECT_GT(count(changed, Px::Profile), 0.8 * count(written, Px::Profile)) << "the profile stays; in " << dir;
}

// ---- lines found in image space (issue 29) ------------------------------------------------

// QMAP_LINES=stencil in povray-qmap's environment, for one scope: the stencil at every
// pixel, as before lines were found in image space. ctest runs each test in its own process.
struct StencilEverywhere {
  StencilEverywhere() { setenv("QMAP_LINES", "stencil", 1); }
  ~StencilEverywhere() { unsetenv("QMAP_LINES"); }
};

// A scene for the image-space tests: the file, its declares and library paths.
struct LinesScene {
  std::string name;
  fs::path file;
  std::vector<std::string> declares;  // Declare=... items, without "Lines="
  std::vector<fs::path> library;
};

std::vector<LinesScene> image_space_scenes() {
  const fs::path root = config().include_dir.parent_path(), lines = config().scene_dir / "lines.pov";
  std::vector<LinesScene> s = {
      {"sphere", lines, {"Scene=0"}, {}},
      {"isosurface", lines, {"Scene=0", "Shape=1"}, {}},
      {"csg_cube", lines, {"Scene=1"}, {}},
      {"cylinder_on_box", lines, {"Scene=3"}, {}},
      {"floor", lines, {"Scene=6", "Width=0.004"}, {}},
      {"still_life", root / "scenes" / "demo_still_life.pov", {}, {}},
  };
  const fs::path meshes = QMAP_SCENE_MESH_DIR_DEFAULT;
  if (!meshes.empty() && fs::exists(meshes / "bunny.inc"))
    s.push_back({"bunny", root / "bench" / "scenes" / "bunny.pov", {}, {root / "bench" / "scenes", meshes}});
  return s;
}

// POV-Ray's "Transmitted Rays" (the stencil rays count there) of a render's statistics.
long transmitted_rays(const std::string& text) {
  const size_t at = text.find("Transmitted Rays:");
  return at == std::string::npos ? -1 : std::atol(text.c_str() + at + std::strlen("Transmitted Rays:"));
}

class ImageSpaceLines : public Lines {
 protected:
  // dir/<tag>.png of a scene, with lines (or not); the statistics in *stats.
  Image render_scene(const LinesScene& sc, const std::string& tag, bool lines, const Render& run = Render(),
                     std::string* stats = nullptr) const {
    RenderOptions o;
    o.width = run.width;
    o.height = run.height;
    o.threads = run.threads;
    o.library_paths = sc.library;
    o.extra = {"Declare=Lines=" + std::string(lines ? "1" : "0")};
    for (const auto& d : sc.declares) o.extra.push_back("Declare=" + d);
    for (const auto& x : run.options) o.extra.push_back(x);
    o.statistics = stats != nullptr;
    const fs::path png = dir / (sc.name + "_" + tag + ".png");
    RunResult r = render(config().patched, sc.file, png, o);
    EXPECT_TRUE(r.ok()) << tag << ": " << r.status() << "\n  " << r.command << "\n" << tail(r.out + r.err);
    if (stats) *stats = r.out + r.err;
    Image img = read_image(png);
    if (!img.valid()) throw std::runtime_error(tag + ": no image in " + dir.string() + ": " + img.error);
    return img;
  }
};

// Against the stencil at every pixel (one sample per pixel, 320x240), on the bench scenes
// and the test scenes: the line pixels (where the render differs from the same scene
// without lines) overlap by at least 0.9, and the RMSE is at most 0.02 (0..1 channels).
// The image-space path takes most stencil samples from the cells around, with the edges
// placed between them; measured 2026-12-24: overlap 0.927..0.991, RMSE 0.005..0.016. And it
// must trace fewer rays: at most 4/5 of the stencil's (POV-Ray's ray statistics, where the
// rays image space traces between pixels count too), or it is not in use.
TEST_F(ImageSpaceLines, AgreesWithTheStencilEverywhere) {
  for (const LinesScene& sc : image_space_scenes()) {
    std::string st_stats, im_stats;
    const Image plain = render_scene(sc, "plain", false);
    const Image image = render_scene(sc, "image", true, Render(), &im_stats);
    Image stencil;
    {
      StencilEverywhere everywhere;
      stencil = render_scene(sc, "stencil", true, Render(), &st_stats);
    }
    ASSERT_EQ(image.width, stencil.width);
    long both = 0, either = 0;
    double se = 0.0;
    for (int y = 0; y < image.height; ++y)
      for (int x = 0; x < image.width; ++x) {
        const uint8_t *a = image.at(x, y), *b = stencil.at(x, y), *p = plain.at(x, y);
        const bool la = a[0] != p[0] || a[1] != p[1] || a[2] != p[2];
        const bool lb = b[0] != p[0] || b[1] != p[1] || b[2] != p[2];
        both += la && lb;
        either += la || lb;
        for (int c = 0; c < 3; ++c) se += std::pow((a[c] - b[c]) / 255.0, 2.0) / 3.0;
      }
    const double overlap = either ? double(both) / double(either) : 1.0;
    const double rmse = std::sqrt(se / (double(image.width) * image.height));
    EXPECT_GT(either, 500) << sc.name << ": too few line pixels to compare; in " << dir;
    EXPECT_GE(overlap, 0.9) << sc.name << ": line pixels' overlap with the stencil's; in " << dir;
    EXPECT_LE(rmse, 0.02) << sc.name << ": RMSE against the stencil; in " << dir;
    const long ts = transmitted_rays(st_stats), ti = transmitted_rays(im_stats);
    EXPECT_GT(ts, 0) << sc.name << ": no ray statistics\n" << tail(st_stats);
    EXPECT_LE(ti, ts * 4 / 5) << sc.name << ": image space traced " << ti << " stencil rays against " << ts;
    std::printf("%s: overlap %.4f, RMSE %.4f, transmitted rays %ld (stencil everywhere %ld)\n", sc.name.c_str(),
                overlap, rmse, ti, ts);
  }
}

// Against a reference of 16 samples a pixel (the stencil at 4 times the width and height,
// box-filtered down: line widths follow the image), image space is as close as the stencil
// at one sample a pixel, within 5% of its RMSE (0..1 channels). Measured 2026-12-24, RMSE
// stencil / image space: CSG cube 0.0376 / 0.0381, sphere 0.0311 / 0.0280, still life
// 0.0441 / 0.0443.
TEST_F(ImageSpaceLines, AsCloseToASixteenSampleReferenceAsTheStencil) {
  const std::vector<LinesScene> all = image_space_scenes();
  for (const LinesScene& sc : {all[0], all[2], all[5]}) {  // sphere, CSG cube, still life
    Image reference, stencil;
    {
      StencilEverywhere everywhere;
      reference = render_scene(sc, "reference", true, Render{4 * W, 4 * H, 2});
      stencil = render_scene(sc, "stencil", true, Render{W, H, 2});
    }
    const Image image = render_scene(sc, "image", true, Render{W, H, 2});
    ASSERT_EQ(reference.width, 4 * image.width);
    auto rmse = [&](const Image& img) {
      double se = 0.0;
      for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x)
          for (int c = 0; c < 3; ++c) {
            double r = 0.0;
            for (int j = 0; j < 4; ++j)
              for (int i = 0; i < 4; ++i) r += reference.at(4 * x + i, 4 * y + j)[c];
            se += std::pow((img.at(x, y)[c] - r / 16.0) / 255.0, 2.0) / 3.0;
          }
      return std::sqrt(se / (double(W) * H));
    };
    const double rs = rmse(stencil), ri = rmse(image);
    EXPECT_GT(rs, 0.0) << sc.name << ": the reference is the 1 spp render; in " << dir;
    EXPECT_LE(ri, 1.05 * rs) << sc.name << ": RMSE against 16 spp, image space " << ri << ", stencil " << rs
                             << "; in " << dir;
    std::printf("%s: RMSE against 16 spp: stencil %.4f, image space %.4f\n", sc.name.c_str(), rs, ri);
  }
}

// The pixels do not depend on the threads or the block size, whose borders need the
// neighbours' cells: +WT1 +BS64, +WT2 +BS8 and +WT2 +BS16 (and a block size that does not
// divide the image) give the same pixels.
TEST_F(ImageSpaceLines, ThreadsAndBlockSizesAgree) {
  for (const LinesScene& sc : image_space_scenes()) {
    if (sc.name != "csg_cube" && sc.name != "still_life") continue;
    const Image a = render_scene(sc, "wt1_bs64", true, Render{W, H, 1, nullptr, {"+BS64"}});
    for (const auto& run : {Render{W, H, 2, nullptr, {"+BS8"}}, Render{W, H, 2, nullptr, {"+BS16"}},
                            Render{W, H, 2, nullptr, {"+BS27"}}}) {
      const std::string tag = "wt2_" + run.options[0].substr(1);
      const ImageDiff d = diff(a, render_scene(sc, tag, true, run));
      EXPECT_TRUE(d.identical()) << sc.name << ": +WT1 +BS64 vs " << tag << ": " << d.summary() << "\n  in " << dir;
    }
  }
}

// A partial render (+SC +EC +SR +ER) draws the lines of its part as the whole render does:
// the pixels outside the part that its border needs are traced for their cells.
TEST_F(ImageSpaceLines, PartialRenderDrawsThePartsLines) {
  const LinesScene sc = image_space_scenes()[2];  // the CSG cube
  const Image whole = render_scene(sc, "whole", true);
  const Image part = render_scene(sc, "part", true, Render{W, H, 2, nullptr, {"+SC101", "+EC220", "+SR61", "+ER180"}});
  long differing = 0, compared = 0;
  for (int y = 60; y < 180; ++y)
    for (int x = 100; x < 220; ++x) {
      const uint8_t *a = whole.at(x, y), *b = part.at(x, y);
      differing += a[0] != b[0] || a[1] != b[1] || a[2] != b[2];
      ++compared;
    }
  EXPECT_EQ(differing, 0) << "of " << compared << " pixels of the part; in " << dir;
}

// ---- parse errors -----------------------------------------------------------------------

TEST_F(Lines, BadInputIsAParseError) {
  struct Case {
    const char* name;
    const char* item;      // on line 4
    const char* expected;  // in the message
  };
  const Case cases[] = {
      {"negative_width", "profile { width -0.01 }", "profile width must be in 0..0.1"},
      {"angle", "inner { angle 190 }", "inner angle must be in 0..180"},
      {"angle_top", "angle -5", "inner angle must be in 0..180"},
      {"samples", "samples 2", "lines samples must be a whole number in 4..64"},
      {"width_base", "boundary { width_base 0 }", "boundary width_base must be > 0"},
      {"unknown_kind", "outline { width 0.01 }",
       "'outline' is not an item of lines; its items are: profile, inner, boundary, angle, samples, qmap"},
      {"unknown_item", "inner { radius 2 }",
       "'radius' is not an item of inner; its items are: on, off, width, width_base, width_bands, angle, color"},
      {"typo_kind", "profil { width 0.01 }", "'profil' is not an item of lines (did you mean 'profile'?)"},
      {"typo_item", "boundary { widht 0.01 }", "'widht' is not an item of boundary (did you mean 'width'?)"},
      {"declared_not_first", "inner off Declared", "a declared line style (Declared) must be the block's first item"},
      {"declared_in_a_kind", "profile { Declared }", "a declared line style (Declared) must be the block's first item"},
  };
  for (const Case& c : cases) {
    const fs::path scene = dir / (std::string(c.name) + ".pov");
    write_text(scene, std::string("#version 3.7;\ncamera { location -3*z look_at 0 } #declare Declared = lines { }\n") +
                          "sphere { 0, 1 pigment { rgb 1 } finish { lines {\n" + c.item +
                          " } } }\n");
    RenderOptions o;
    o.width = 32;
    o.height = 24;
    o.quiet = false;
    const RunResult r = render(config().patched, scene, dir / (std::string(c.name) + ".png"), o);
    const std::string text = r.out + r.err;
    EXPECT_TRUE(r.exited && r.exit_code != 0) << c.name << ": " << r.status();
    std::string flat;  // POV-Ray wraps long messages at 80 columns
    for (char ch : text)
      if (ch != '\n') flat += ch;
    EXPECT_NE(flat.find(std::string(c.name) + ".pov' line 4:"), std::string::npos)
        << c.name << ": file and line\n" << tail(text);
    EXPECT_NE(flat.find(c.expected), std::string::npos) << c.name << ": message\n" << tail(text);
  }
}

}  // namespace
}  // namespace qmap_test
