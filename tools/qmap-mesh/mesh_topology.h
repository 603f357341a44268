// Edge adjacency and clean-up of a TriMesh (pure; no CGAL, no files).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "tri_mesh.h"

namespace qmesh {

// An undirected edge (v0 < v1) and the triangles that use it. faces holds
// every incident triangle; a manifold interior edge has exactly two.
struct Edge {
  std::uint32_t v0 = 0, v1 = 0;
  std::vector<std::uint32_t> faces;
};

// Every distinct edge of the mesh, sorted by (v0, v1).
std::vector<Edge> build_edges(const TriMesh& m);

// Removes triangles that repeat a vertex or have (near) zero area, relative
// to the mesh size. Returns how many were removed.
std::size_t drop_degenerate_triangles(TriMesh& m);

// Removes points no triangle uses, renumbering the triangles. Returns the count.
std::size_t drop_unused_points(TriMesh& m);

// For each connected component that is closed (every edge has two faces) and
// encloses a negative signed volume, reverses its triangles so that face
// normals point outwards. Returns the number of components flipped.
std::size_t orient_closed_components_outward(TriMesh& m);

// Union-find over element ids: the root of x's set, halving paths on the way.
std::uint32_t find_root(std::vector<std::uint32_t>& parent, std::uint32_t x);

// Unit face normals (zero vector for a degenerate face).
std::vector<Vec3> face_normals(const TriMesh& m);

// Length of the diagonal of the axis-aligned bounding box (0 for no points).
double bounding_box_diagonal(const TriMesh& m);

// True when every edge has exactly two faces.
bool is_closed(const std::vector<Edge>& edges);

}  // namespace qmesh
