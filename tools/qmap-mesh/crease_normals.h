// Vertex normals that are smooth within regions and split across creases.
#pragma once

#include <vector>

#include "mesh_topology.h"
#include "tri_mesh.h"

namespace qmesh {

struct SplitNormals {
  std::vector<Vec3> normals;         // unit vectors
  std::vector<Tri> normal_indices;   // one per triangle, parallel to TriMesh::tris
};

// Two triangles sharing an edge are smooth neighbours when the angle between
// their normals is at most crease_deg; edges used by more than two triangles
// are always sharp. Each corner of a triangle gets the normal of the smooth
// fan of triangles around its vertex that it belongs to: the sum of their
// unit normals weighted by the triangle's angle at that vertex, so the result
// does not depend on how a face was triangulated. crease_deg = 0 gives flat
// shading (except across coplanar triangles); 180 gives one normal per vertex.
SplitNormals crease_normals(const TriMesh& m, const std::vector<Edge>& edges,
                            const std::vector<Vec3>& face_normals, double crease_deg);

}  // namespace qmesh
