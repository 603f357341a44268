// POV-Ray 3.7 text for a mesh2 and for edge objects (pure; writes to a stream).
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "crease_normals.h"
#include "mesh_edges.h"
#include "tri_mesh.h"

namespace qmesh {

// A name POV-Ray accepts for #declare that cannot clash with a keyword:
// [A-Za-z_][A-Za-z0-9_]*, at most 40 characters, with at least one uppercase
// letter (every POV-Ray keyword is lowercase). Returns "" when valid, else why not.
std::string pov_identifier_problem(const std::string& ident);

// Formats a number so POV-Ray reads it back exactly enough (%.9g).
std::string pov_number(double v);

// #declare IDENT = mesh2 { vertex_vectors normal_vectors face_indices
// normal_indices [inside_vector] }. inside_vector is added only for closed meshes.
void write_mesh2(std::ostream& os, const std::string& ident, const TriMesh& m,
                 const SplitNormals& normals, bool closed);

// #declare IDENT = mesh2 { vertex_vectors face_indices }: flat faces, no normals.
void write_flat_mesh2(std::ostream& os, const std::string& ident, const TriMesh& m);

// #declare NAME = union { cylinder per segment, sphere per end point }, plus
// #declare NAME_Count = number of segments. With no segments the union holds
// two zero-radius spheres at the origin, which POV-Ray 3.7 parses without a
// warning and renders as nothing, so `object { NAME ... }` is always valid.
void write_edge_object(std::ostream& os, const std::string& name, const TriMesh& m,
                       const std::vector<Segment>& segments, double radius);

}  // namespace qmesh
