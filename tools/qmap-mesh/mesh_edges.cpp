#include "mesh_edges.h"

namespace qmesh {

bool faces_eye(Vec3 face_normal, Vec3 point_on_face, Vec3 eye) {
  return dot(face_normal, eye - point_on_face) > 0;
}

EdgeClasses classify_edges(const TriMesh& m, const std::vector<Edge>& edges,
                           const std::vector<Vec3>& fn, Vec3 eye, double crease_deg) {
  EdgeClasses out;
  for (const Edge& e : edges) {
    if (e.faces.size() == 1) {
      ++out.boundary;
      continue;
    }
    if (e.faces.size() > 2) {
      ++out.nonmanifold;
      continue;
    }
    const Vec3 p = m.points[e.v0];
    const Vec3 n0 = fn[e.faces[0]], n1 = fn[e.faces[1]];
    const bool front0 = faces_eye(n0, p, eye), front1 = faces_eye(n1, p, eye);
    if (front0 != front1)
      out.profile.push_back({e.v0, e.v1});
    else if (front0 && angle_deg(n0, n1) > crease_deg)
      out.inner.push_back({e.v0, e.v1});
  }
  return out;
}

}  // namespace qmesh
