// From a TriMesh and options to the text of the .inc file (pure, no files).
#pragma once

#include <cstddef>
#include <string>

#include "mesh_args.h"
#include "tri_mesh.h"

namespace qmesh {

struct ConvertReport {
  std::size_t vertices = 0, triangles = 0, normals = 0;
  std::size_t dropped_degenerate = 0, flipped_components = 0;
  bool closed = false;
  bool edges = false;
  std::size_t profile = 0, inner = 0, boundary = 0, nonmanifold = 0;
  double radius = 0;
  std::string error;  // non-empty when conversion failed
};

// Cleans the mesh (drops degenerate triangles, orients closed components
// outwards), computes crease normals and, when asked, the edge objects.
// source_label goes into the file's header comment.
ConvertReport convert_mesh(TriMesh mesh, const MeshOptions& options,
                           const std::string& source_label, std::string& content);

// The one-line summary qmap-mesh prints.
std::string summary_line(const MeshOptions& options, const ConvertReport& report);

}  // namespace qmesh
