// qmap-mesh: OFF/OBJ/PLY/STL -> POV-Ray mesh2 with crease normals, and
// optionally the profile and inner edges seen from an eye point.
#include <iostream>
#include <string>

#include "atomic_file.h"
#include "mesh_args.h"
#include "mesh_convert.h"
#include "mesh_io.h"

int main(int argc, char** argv) {
  using namespace qmesh;
  const ParseResult args = parse_mesh_args(qmap::tool::arguments(argc, argv));
  if (const auto status = qmap::tool::usage_exit("qmap-mesh", args, mesh_usage())) return *status;
  const MeshOptions& o = args.options;

  ReadResult in = read_mesh_file(o.input);
  if (!in.ok) {
    std::cerr << "qmap-mesh: " << in.error << "\n";
    return 1;
  }
  if (in.repaired_nonmanifold)
    std::cerr << "qmap-mesh: warning: " << o.input
              << ": non-manifold vertices were duplicated to make a valid mesh\n";

  std::string content;
  const ConvertReport rep = convert_mesh(std::move(in.mesh), o, o.input, content);
  if (!rep.error.empty()) {
    std::cerr << "qmap-mesh: " << o.input << ": " << rep.error << "\n";
    return 1;
  }
  if (rep.dropped_degenerate > 0)
    std::cerr << "qmap-mesh: warning: " << o.input << ": dropped " << rep.dropped_degenerate
              << " degenerate triangles\n";
  if (rep.boundary > 0 || rep.nonmanifold > 0)
    std::cerr << "qmap-mesh: note: " << rep.boundary << " boundary and " << rep.nonmanifold
              << " non-manifold edges are neither profile nor inner edges\n";

  std::string error;
  if (!write_file_atomically(o.output, content, error)) {
    std::cerr << "qmap-mesh: " << error << "\n";
    return 1;
  }
  std::cout << summary_line(o, rep) << "\n";
  return 0;
}
