#include "mesh_topology.h"

#include <algorithm>
#include <limits>
#include <numeric>
#include <utility>

namespace qmesh {

std::vector<Edge> build_edges(const TriMesh& m) {
  struct HalfKey {
    std::uint32_t a, b, face;
  };
  std::vector<HalfKey> keys;
  keys.reserve(m.tris.size() * 3);
  for (std::uint32_t f = 0; f < m.tris.size(); ++f) {
    const Tri& t = m.tris[f];
    for (int k = 0; k < 3; ++k) {
      std::uint32_t a = t[k], b = t[(k + 1) % 3];
      if (a > b) std::swap(a, b);
      keys.push_back({a, b, f});
    }
  }
  std::sort(keys.begin(), keys.end(), [](const HalfKey& x, const HalfKey& y) {
    return x.a != y.a ? x.a < y.a : (x.b != y.b ? x.b < y.b : x.face < y.face);
  });
  std::vector<Edge> edges;
  for (const HalfKey& k : keys) {
    if (edges.empty() || edges.back().v0 != k.a || edges.back().v1 != k.b)
      edges.push_back(Edge{k.a, k.b, {}});
    edges.back().faces.push_back(k.face);
  }
  return edges;
}

double bounding_box_diagonal(const TriMesh& m) {
  if (m.points.empty()) return 0.0;
  Vec3 lo = m.points[0], hi = m.points[0];
  for (const Vec3& p : m.points) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  return length(hi - lo);
}

std::size_t drop_degenerate_triangles(TriMesh& m) {
  const double diag = bounding_box_diagonal(m);
  // Twice-area threshold: far below any real triangle, above rounding noise.
  const double min_cross = 1e-14 * diag * diag;
  const std::size_t before = m.tris.size();
  m.tris.erase(std::remove_if(m.tris.begin(), m.tris.end(),
                              [&](const Tri& t) {
                                if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return true;
                                return !(length(face_cross(m, t)) > min_cross);
                              }),
               m.tris.end());
  return before - m.tris.size();
}

std::size_t drop_unused_points(TriMesh& m) {
  constexpr auto kUnused = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> remap(m.points.size(), kUnused);
  std::vector<Vec3> kept;
  for (Tri& t : m.tris)
    for (std::uint32_t& v : t) {
      if (remap[v] == kUnused) {
        remap[v] = static_cast<std::uint32_t>(kept.size());
        kept.push_back(m.points[v]);
      }
      v = remap[v];
    }
  const std::size_t dropped = m.points.size() - kept.size();
  m.points = std::move(kept);
  return dropped;
}

bool is_closed(const std::vector<Edge>& edges) {
  return std::all_of(edges.begin(), edges.end(),
                     [](const Edge& e) { return e.faces.size() == 2; });
}

std::vector<Vec3> face_normals(const TriMesh& m) {
  std::vector<Vec3> n(m.tris.size());
  for (std::size_t f = 0; f < m.tris.size(); ++f) n[f] = normalized(face_cross(m, m.tris[f]));
  return n;
}

std::uint32_t find_root(std::vector<std::uint32_t>& parent, std::uint32_t x) {
  while (parent[x] != x) {
    parent[x] = parent[parent[x]];
    x = parent[x];
  }
  return x;
}

std::size_t orient_closed_components_outward(TriMesh& m) {
  const std::vector<Edge> edges = build_edges(m);
  const std::size_t nf = m.tris.size();
  std::vector<std::uint32_t> parent(nf);
  std::iota(parent.begin(), parent.end(), 0u);
  for (const Edge& e : edges)
    for (std::size_t i = 1; i < e.faces.size(); ++i)
      parent[find_root(parent, e.faces[i])] = find_root(parent, e.faces[0]);

  std::vector<char> open(nf, 0);
  for (const Edge& e : edges)
    if (e.faces.size() != 2) open[find_root(parent, e.faces[0])] = 1;

  // Signed volume per component (divergence theorem, relative to a centre
  // point for accuracy far from the origin).
  Vec3 centre{};
  for (const Vec3& p : m.points) centre = centre + p;
  if (!m.points.empty()) centre = centre * (1.0 / static_cast<double>(m.points.size()));
  std::vector<double> volume(nf, 0.0);
  for (std::uint32_t f = 0; f < nf; ++f) {
    const Tri& t = m.tris[f];
    const Vec3 a = m.points[t[0]] - centre, b = m.points[t[1]] - centre,
               c = m.points[t[2]] - centre;
    volume[find_root(parent, f)] += dot(a, cross(b, c));
  }
  std::size_t flipped = 0;
  std::vector<char> flip(nf, 0);
  for (std::uint32_t f = 0; f < nf; ++f)
    if (parent[f] == f && !open[f] && volume[f] < 0) {
      flip[f] = 1;
      ++flipped;
    }
  for (std::uint32_t f = 0; f < nf; ++f)
    if (flip[find_root(parent, f)]) std::swap(m.tris[f][1], m.tris[f][2]);
  return flipped;
}

}  // namespace qmesh
