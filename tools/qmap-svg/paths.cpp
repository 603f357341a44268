#include "paths.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <unordered_map>
#include <utility>

namespace qsvg {

double distance(const Point& a, const Point& b) { return std::hypot(a.x - b.x, a.y - b.y); }

const char* kind_name(Kind k) {
  switch (k) {
    case Kind::Hatching: return "hatching";
    case Kind::Profile: return "profile";
    case Kind::Inner: return "inner";
    case Kind::Boundary: return "boundary";
  }
  return "?";
}

double Stroke::length() const {
  double l = 0;
  for (std::size_t i = 1; i < points.size(); ++i) l += distance(points[i - 1], points[i]);
  return l;
}

namespace {

double segment_distance(const Point& p, const Point& a, const Point& b) {
  const double dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy;
  if (l2 == 0) return distance(p, a);
  const double t = std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / l2, 0.0, 1.0);
  return distance(p, {a.x + t * dx, a.y + t * dy});
}

// A uniform grid of stroke ends: end 2i is stroke i's start, 2i + 1 its end.
class EndGrid {
 public:
  EndGrid(const std::vector<Stroke>& strokes, const std::vector<std::size_t>& members, double cell)
      : cell_(cell) {
    for (std::size_t i : members) {
      insert(2 * i, strokes[i].points.front());
      insert(2 * i + 1, strokes[i].points.back());
    }
  }
  void insert(std::size_t end, Point p) {
    cells_[key(p)].push_back(end);
    where_[end] = p;
  }
  void remove(std::size_t end) {
    auto w = where_.find(end);
    if (w == where_.end()) return;
    auto& v = cells_[key(w->second)];
    v.erase(std::find(v.begin(), v.end(), end));
    where_.erase(w);
  }
  bool empty() const { return where_.empty(); }
  // The nearest end to p accepted by `ok`, within `radius` (infinite: anywhere).
  template <class Ok>
  std::pair<std::size_t, double> nearest(Point p, double radius, Ok ok) const {
    std::size_t best = std::numeric_limits<std::size_t>::max();
    double best_d = std::numeric_limits<double>::infinity();
    const long cx = cell_of(p.x), cy = cell_of(p.y);
    for (long ring = 0;; ++ring) {
      // every end in a ring further out is at least (ring - 1) cells away
      if ((ring - 1) * cell_ > std::min(best_d, radius)) break;
      if (ring > max_ring_) break;
      for (long y = cy - ring; y <= cy + ring; ++y)
        for (long x = cx - ring; x <= cx + ring; ++x) {
          if (std::max(std::labs(x - cx), std::labs(y - cy)) != ring) continue;
          auto c = cells_.find(pack(x, y));
          if (c == cells_.end()) continue;
          for (std::size_t e : c->second) {
            const double d = distance(p, where_.at(e));
            if (d < best_d && d <= radius && ok(e)) {
              best_d = d;
              best = e;
            }
          }
        }
    }
    return {best, best_d};
  }
  void set_max_ring(long r) { max_ring_ = r; }

 private:
  long cell_of(double v) const { return static_cast<long>(std::floor(v / cell_)); }
  static std::uint64_t pack(long x, long y) {  // two 32-bit cell numbers (negative ones too)
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(x)) << 32) |
           static_cast<std::uint32_t>(y);
  }
  std::uint64_t key(Point p) const { return pack(cell_of(p.x), cell_of(p.y)); }
  double cell_;
  long max_ring_ = 1L << 20;
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> cells_;
  std::unordered_map<std::size_t, Point> where_;
};

void append(Stroke& to, Stroke from, bool reverse) {
  if (reverse) std::reverse(from.points.begin(), from.points.end());
  to.points.insert(to.points.end(), from.points.begin() + 1, from.points.end());
}

}  // namespace

void simplify(std::vector<Point>& points, double tolerance) {
  if (points.size() < 3 || tolerance <= 0) return;
  std::vector<char> keep(points.size(), 0);
  keep.front() = keep.back() = 1;
  std::vector<std::pair<std::size_t, std::size_t>> todo = {{0, points.size() - 1}};
  while (!todo.empty()) {
    auto [a, b] = todo.back();
    todo.pop_back();
    double worst = -1;
    std::size_t at = a;
    for (std::size_t i = a + 1; i < b; ++i) {
      const double d = segment_distance(points[i], points[a], points[b]);
      if (d > worst) {
        worst = d;
        at = i;
      }
    }
    if (worst > tolerance) {
      keep[at] = 1;
      todo.push_back({a, at});
      todo.push_back({at, b});
    }
  }
  std::size_t n = 0;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (keep[i]) points[n++] = points[i];
  points.resize(n);
}

std::vector<Stroke> join(std::vector<Stroke> strokes, double tolerance) {
  if (tolerance <= 0) return strokes;
  // groups that may be joined: one layer, one width
  std::map<std::pair<int, double>, std::vector<std::size_t>> groups;
  for (std::size_t i = 0; i < strokes.size(); ++i)
    groups[{strokes[i].layer, strokes[i].width}].push_back(i);
  std::vector<char> used(strokes.size(), 0);
  std::vector<Stroke> out;
  out.reserve(strokes.size());
  for (auto& [key, members] : groups) {
    EndGrid grid(strokes, members, std::max(tolerance, 1e-6));
    for (std::size_t i : members) {
      if (used[i]) continue;
      used[i] = 1;
      grid.remove(2 * i);
      grid.remove(2 * i + 1);
      Stroke s = std::move(strokes[i]);
      if (s.closed()) {
        out.push_back(std::move(s));
        continue;
      }
      for (int side = 0; side < 2; ++side) {  // grow the end, then the start
        for (;;) {
          if (s.closed()) break;
          const Point tip = s.points.back();
          auto [e, d] = grid.nearest(tip, tolerance, [](std::size_t) { return true; });
          if (e == std::numeric_limits<std::size_t>::max()) break;
          const std::size_t j = e / 2;
          grid.remove(2 * j);
          grid.remove(2 * j + 1);
          used[j] = 1;
          const bool from_end = e % 2 == 1;  // its end touches our tip: walk it backwards
          if (d > 0) s.points.push_back(from_end ? strokes[j].points.back() : strokes[j].points.front());
          append(s, std::move(strokes[j]), from_end);
        }
        std::reverse(s.points.begin(), s.points.end());
      }
      out.push_back(std::move(s));
    }
  }
  // keep the layers in order; within one, the joined strokes in the order they were found
  std::stable_sort(out.begin(), out.end(),
                   [](const Stroke& a, const Stroke& b) { return a.layer < b.layer; });
  return out;
}

std::vector<Stroke> order(std::vector<Stroke> strokes, Point home) {
  std::map<int, std::vector<std::size_t>> layers;
  double extent = 1;
  for (std::size_t i = 0; i < strokes.size(); ++i) {
    layers[strokes[i].layer].push_back(i);
    for (const Point& p : {strokes[i].points.front(), strokes[i].points.back()})
      extent = std::max({extent, std::fabs(p.x), std::fabs(p.y)});
  }
  std::vector<Stroke> out;
  out.reserve(strokes.size());
  for (auto& [layer, members] : layers) {
    // about four ends a cell
    const double cell = std::max(1.0, extent * 2 / std::sqrt(members.size() / 2.0 + 1));
    EndGrid grid(strokes, members, cell);
    Point at = home;
    while (!grid.empty()) {
      auto [e, d] = grid.nearest(at, std::numeric_limits<double>::infinity(),
                                 [](std::size_t) { return true; });
      const std::size_t j = e / 2;
      grid.remove(2 * j);
      grid.remove(2 * j + 1);
      Stroke s = std::move(strokes[j]);
      if (e % 2 == 1) std::reverse(s.points.begin(), s.points.end());
      if (s.closed()) {  // a loop starts (and ends) at its point nearest the pen
        std::size_t near = 0;
        for (std::size_t k = 1; k + 1 < s.points.size(); ++k)
          if (distance(at, s.points[k]) < distance(at, s.points[near])) near = k;
        if (near > 0) {
          s.points.pop_back();
          std::rotate(s.points.begin(), s.points.begin() + near, s.points.end());
          s.points.push_back(s.points.front());
        }
      }
      at = s.points.back();
      out.push_back(std::move(s));
    }
  }
  return out;
}

double pen_up_travel(const std::vector<Stroke>& strokes, Point home) {
  double t = 0;
  Point at = home;
  int layer = -1;
  for (const Stroke& s : strokes) {
    if (s.layer != layer) {
      at = home;
      layer = s.layer;
    }
    t += distance(at, s.points.front());
    at = s.points.back();
  }
  return t;
}

}  // namespace qsvg
