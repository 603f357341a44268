// Profile and inner edges as seen from an eye point (pure classification).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "mesh_topology.h"
#include "tri_mesh.h"

namespace qmesh {

struct Segment {
  std::uint32_t a = 0, b = 0;  // point indices
};

struct EdgeClasses {
  std::vector<Segment> profile;  // front-facing face next to a back-facing one
  std::vector<Segment> inner;    // two front-facing faces, normals apart > crease
  std::size_t boundary = 0;      // edges with one face: not classified
  std::size_t nonmanifold = 0;   // edges with three or more faces: not classified
};

// A face faces the eye when the eye lies strictly on the side its normal
// points to. The test uses a point of the shared edge, which lies in both
// faces' planes, so both faces are judged from the same place.
bool faces_eye(Vec3 face_normal, Vec3 point_on_face, Vec3 eye);

// Classifies every edge shared by exactly two faces (P. Hall 1999: profile
// edges separate front from back faces; inner edges are kept only when the
// faces meet at more than crease_deg, filtering out shallow ones).
EdgeClasses classify_edges(const TriMesh& m, const std::vector<Edge>& edges,
                           const std::vector<Vec3>& face_normals, Vec3 eye, double crease_deg);

}  // namespace qmesh
