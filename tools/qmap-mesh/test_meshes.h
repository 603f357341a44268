// Small meshes with known geometry for the tests, and writers for the file
// formats qmap-mesh reads (so the CLI tests need no external data).
#pragma once

#include <string>

#include "tri_mesh.h"

namespace qmesh::testing {

TriMesh cube(double half = 1.0);       // 8 points, 12 outward triangles
TriMesh tetrahedron();                 // 4 points, 4 outward triangles
TriMesh icosphere(int subdivisions);   // unit sphere, 20 * 4^n triangles
TriMesh square();                      // open: 4 points, 2 triangles in z = 0

// Writers; each returns false when the file cannot be written.
bool write_off(const std::string& path, const TriMesh& m);
bool write_obj_quads_cube(const std::string& path);  // the cube as 6 quads
bool write_ascii_ply(const std::string& path, const TriMesh& m);
bool write_ascii_stl(const std::string& path, const TriMesh& m);  // unindexed, as STL is

}  // namespace qmesh::testing
