// Reading OFF / OBJ / PLY / STL into a TriMesh. This is the only file that
// includes CGAL (it is slow to compile; keep it that way).
#pragma once

#include <string>

#include "tri_mesh.h"

namespace qmesh {

struct ReadResult {
  bool ok = false;
  std::string error;            // set when !ok: what went wrong, naming the file
  TriMesh mesh;
  std::size_t input_polygons = 0;
  bool repaired_nonmanifold = false;  // vertices were duplicated to make a mesh
};

// True for the extensions read_mesh_file understands (case-insensitive).
bool is_supported_mesh_extension(const std::string& path);

// Reads a polygon soup with CGAL, repairs it (duplicate points, degenerate
// polygons), orients it consistently, turns it into a Surface_mesh and
// triangulates every face.
ReadResult read_mesh_file(const std::string& path);

}  // namespace qmesh
