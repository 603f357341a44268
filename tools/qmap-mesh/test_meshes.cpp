#include "test_meshes.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <utility>

namespace qmesh::testing {

TriMesh cube(double h) {
  TriMesh m;
  for (int i = 0; i < 8; ++i)
    m.points.push_back({(i & 1) ? h : -h, (i & 2) ? h : -h, (i & 4) ? h : -h});
  // Quads listed counter-clockwise seen from outside, split into two triangles.
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.tris.push_back({std::uint32_t(q[0]), std::uint32_t(q[1]), std::uint32_t(q[2])});
    m.tris.push_back({std::uint32_t(q[0]), std::uint32_t(q[2]), std::uint32_t(q[3])});
  }
  return m;
}

TriMesh tetrahedron() {
  TriMesh m;
  m.points = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  m.tris = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
  return m;
}

TriMesh square() {
  TriMesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  m.tris = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

TriMesh icosphere(int subdivisions) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  TriMesh m;
  m.points = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
              {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (Vec3& p : m.points) p = normalized(p);
  m.tris = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
            {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
            {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> mid;
    auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
      const auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      const auto idx = static_cast<std::uint32_t>(m.points.size());
      m.points.push_back(normalized(m.points[a] + m.points[b]));
      mid.emplace(key, idx);
      return idx;
    };
    std::vector<Tri> next;
    for (const Tri& tr : m.tris) {
      const std::uint32_t a = midpoint(tr[0], tr[1]), b = midpoint(tr[1], tr[2]),
                          c = midpoint(tr[2], tr[0]);
      next.push_back({tr[0], a, c});
      next.push_back({tr[1], b, a});
      next.push_back({tr[2], c, b});
      next.push_back({a, b, c});
    }
    m.tris = std::move(next);
  }
  return m;
}

bool write_off(const std::string& path, const TriMesh& m) {
  std::ofstream f(path);
  f << "OFF\n" << m.points.size() << " " << m.tris.size() << " 0\n";
  f.precision(17);
  for (const Vec3& p : m.points) f << p.x << " " << p.y << " " << p.z << "\n";
  for (const Tri& t : m.tris) f << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  return bool(f);
}

bool write_obj_quads_cube(const std::string& path) {
  const TriMesh c = cube();
  std::ofstream f(path);
  f << "# cube as quads\n";
  for (const Vec3& p : c.points) f << "v " << p.x << " " << p.y << " " << p.z << "\n";
  for (std::size_t i = 0; i < c.tris.size(); i += 2)  // rebuild each quad from its two halves
    f << "f " << c.tris[i][0] + 1 << " " << c.tris[i][1] + 1 << " " << c.tris[i][2] + 1 << " "
      << c.tris[i + 1][2] + 1 << "\n";
  return bool(f);
}

bool write_ascii_ply(const std::string& path, const TriMesh& m) {
  std::ofstream f(path);
  f << "ply\nformat ascii 1.0\nelement vertex " << m.points.size()
    << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << m.tris.size()
    << "\nproperty list uchar int vertex_indices\nend_header\n";
  f.precision(9);
  for (const Vec3& p : m.points) f << p.x << " " << p.y << " " << p.z << "\n";
  for (const Tri& t : m.tris) f << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  return bool(f);
}

bool write_ascii_stl(const std::string& path, const TriMesh& m) {
  std::ofstream f(path);
  f.precision(9);
  f << "solid test\n";
  for (const Tri& t : m.tris) {
    const Vec3 n = normalized(face_cross(m, t));
    f << " facet normal " << n.x << " " << n.y << " " << n.z << "\n  outer loop\n";
    for (std::uint32_t v : t)
      f << "   vertex " << m.points[v].x << " " << m.points[v].y << " " << m.points[v].z << "\n";
    f << "  endloop\n endfacet\n";
  }
  f << "endsolid test\n";
  return bool(f);
}

}  // namespace qmesh::testing
