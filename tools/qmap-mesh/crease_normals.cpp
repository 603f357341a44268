#include "crease_normals.h"

#include <numeric>

namespace qmesh {
namespace {

// Corner id (3 * face + k) of vertex v in face f.
std::uint32_t corner_of(const TriMesh& m, std::uint32_t f, std::uint32_t v) {
  const Tri& t = m.tris[f];
  const std::uint32_t k = t[0] == v ? 0u : (t[1] == v ? 1u : 2u);
  return 3 * f + k;
}

double corner_angle(const TriMesh& m, std::uint32_t f, int k) {
  const Tri& t = m.tris[f];
  const Vec3 p = m.points[t[k]];
  const Vec3 a = normalized(m.points[t[(k + 1) % 3]] - p);
  const Vec3 b = normalized(m.points[t[(k + 2) % 3]] - p);
  return angle_deg(a, b);
}

}  // namespace

SplitNormals crease_normals(const TriMesh& m, const std::vector<Edge>& edges,
                            const std::vector<Vec3>& fn, double crease_deg) {
  const std::uint32_t ncorners = static_cast<std::uint32_t>(m.tris.size() * 3);
  std::vector<std::uint32_t> parent(ncorners);
  std::iota(parent.begin(), parent.end(), 0u);

  for (const Edge& e : edges) {
    if (e.faces.size() != 2) continue;
    const std::uint32_t f0 = e.faces[0], f1 = e.faces[1];
    if (angle_deg(fn[f0], fn[f1]) > crease_deg) continue;
    for (std::uint32_t v : {e.v0, e.v1})
      parent[find_root(parent, corner_of(m, f1, v))] = find_root(parent, corner_of(m, f0, v));
  }

  std::vector<Vec3> sum(ncorners);
  for (std::uint32_t c = 0; c < ncorners; ++c) {
    const std::uint32_t f = c / 3;
    const int k = static_cast<int>(c % 3);
    const std::uint32_t r = find_root(parent, c);
    sum[r] = sum[r] + fn[f] * corner_angle(m, f, k);
  }

  SplitNormals out;
  out.normal_indices.resize(m.tris.size());
  std::vector<std::uint32_t> index_of_root(ncorners, 0xFFFFFFFFu);
  for (std::uint32_t c = 0; c < ncorners; ++c) {
    const std::uint32_t r = find_root(parent, c);
    if (index_of_root[r] == 0xFFFFFFFFu) {
      Vec3 n = normalized(sum[r]);
      if (length(n) == 0) n = length(fn[c / 3]) > 0 ? fn[c / 3] : Vec3{0, 0, 1};
      index_of_root[r] = static_cast<std::uint32_t>(out.normals.size());
      out.normals.push_back(n);
    }
    out.normal_indices[c / 3][c % 3] = index_of_root[r];
  }
  return out;
}

}  // namespace qmesh
