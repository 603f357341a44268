// A plain indexed triangle mesh and the little vector algebra qmap-mesh needs.
// No CGAL here: everything except file reading works on this type.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace qmesh {

struct Vec3 {
  double x = 0, y = 0, z = 0;
};

inline Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 operator*(Vec3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
inline double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 cross(Vec3 a, Vec3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double length(Vec3 a) { return std::sqrt(dot(a, a)); }
inline Vec3 normalized(Vec3 a) {
  const double l = length(a);
  return l > 0 ? a * (1.0 / l) : Vec3{};
}
// Angle in degrees between two unit vectors (clamped so rounding never gives NaN).
inline double angle_deg(Vec3 a, Vec3 b) {
  double c = dot(a, b);
  c = c > 1 ? 1 : (c < -1 ? -1 : c);
  return std::acos(c) * (180.0 / 3.14159265358979323846);
}

using Tri = std::array<std::uint32_t, 3>;

struct TriMesh {
  std::vector<Vec3> points;
  std::vector<Tri> tris;
};

// Unnormalized face normal (length = twice the area), right-hand rule on the
// vertex order.
inline Vec3 face_cross(const TriMesh& m, const Tri& t) {
  return cross(m.points[t[1]] - m.points[t[0]], m.points[t[2]] - m.points[t[0]]);
}

}  // namespace qmesh
