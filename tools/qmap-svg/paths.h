// Strokes in image space (pixels, x right, y down, pixel (i, j) centred at (i + 0.5, j + 0.5))
// and what is done to them before they are written: simplification, joining and ordering for
// short pen-up travel.
#pragma once

#include <cstddef>
#include <vector>

namespace qsvg {

struct Point {
  double x = 0, y = 0;
};
inline bool operator==(const Point& a, const Point& b) { return a.x == b.x && a.y == b.y; }
double distance(const Point& a, const Point& b);

enum class Kind { Hatching, Profile, Inner, Boundary };
constexpr int kKinds = 4;
const char* kind_name(Kind k);  // "hatching", "profile", "inner", "boundary"

struct Stroke {
  std::vector<Point> points;  // at least 2
  double width = 1;           // stroke width, pixels
  Kind kind = Kind::Hatching;
  float rgb[3] = {0, 0, 0};   // the image's colour where the stroke's ink is
  int layer = 0;              // the pen (SVG layer) it is drawn with, 0-based
  int object = -1;            // hatching: the object (id layer) it lies on; -1 for lines

  double length() const;
  bool closed() const { return points.size() > 2 && points.front() == points.back(); }
};

// Ramer-Douglas-Peucker: drops the points within `tolerance` pixels of the simplified line.
void simplify(std::vector<Point>& points, double tolerance);

// Joins strokes of the same layer and width whose ends lie within `tolerance` pixels of each
// other (reversing one when needed), into longer strokes. Returns the joined strokes.
std::vector<Stroke> join(std::vector<Stroke> strokes, double tolerance);

// Reorders (and reverses, where that is shorter) the strokes of each layer by greedy nearest
// neighbour from `home`, the pen's resting point; a closed stroke then starts at its point
// nearest the pen. Layers stay in their order, each starting from home.
std::vector<Stroke> order(std::vector<Stroke> strokes, Point home);

// Pen-up travel in pixels: from home to the first stroke of each layer, and from each stroke's
// end to the next one's start within the layer (not back home at the end).
double pen_up_travel(const std::vector<Stroke>& strokes, Point home);

}  // namespace qsvg
