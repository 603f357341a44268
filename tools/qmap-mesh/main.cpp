// qmap-mesh: OFF/OBJ/PLY/STL -> POV-Ray mesh2 with crease normals, and
// optionally the profile and inner edges seen from an eye point.
#include <cstring>
#include <iostream>
#include <sstream>
#include <string>

#include "common/atomic_file.h"
#include "mesh_args.h"
#include "mesh_convert.h"
#include "mesh_io.h"
#include "pov_writer.h"
#include "volume.h"

namespace {

// The output, whole or not at all, replacing the file there; false with error naming it.
bool write_output(const std::string& path, const std::string& content, std::string& error) {
  using Failure = qmap::tool::AtomicWrite::Failure;
  const qmap::tool::AtomicWrite w = qmap::tool::write_file_atomically(path, content, true);
  const std::string why = w.error_number ? std::string(" (") + std::strerror(w.error_number) + ")" : "";
  switch (w.failure) {
    case Failure::None: return true;
    case Failure::NamesDirectory: error = path + ": output path names a directory"; break;
    case Failure::Create: error = path + ": cannot create a temporary file in " + w.dir + why; break;
    case Failure::Write: error = path + ": write failed" + why; break;
    case Failure::Exists:
    case Failure::Move: error = path + ": cannot replace the file" + why; break;
  }
  return false;
}

// qmap-mesh --volume: an .inr volume -> its cuberille (see volume.h).
int volume_main(const qmesh::MeshOptions& o) {
  using namespace qmesh;
  const VolumeResult in = read_inr_file(o.input);
  if (!in.ok) {
    std::cerr << "qmap-mesh: " << in.error << "\n";
    return 1;
  }
  const VoxelMesh m = cuberille(in.volume, o.iso, o.voxel_size);
  if (m.solid == 0) {
    std::cerr << "qmap-mesh: " << o.input << ": no voxel is at or above --iso "
              << pov_number(o.iso) << "\n";
    return 1;
  }
  std::ostringstream os;
  write_voxel_include(os, o.name, m, in.volume, o.iso, o.voxel_size, o.input);
  std::string error;
  if (!write_output(o.output, os.str(), error)) {
    std::cerr << "qmap-mesh: " << error << "\n";
    return 1;
  }
  std::cout << "qmap-mesh: " << o.input << " -> " << o.output << ": " << o.name << ", "
            << in.volume.nx << "x" << in.volume.ny << "x" << in.volume.nz << " voxels, "
            << m.solid << " at or above iso " << pov_number(o.iso) << ", "
            << m.mesh.points.size() << " vertices, " << m.mesh.tris.size() << " triangles\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace qmesh;
  const ParseResult args = parse_mesh_args(qmap::tool::arguments(argc, argv));
  if (const auto status = qmap::tool::usage_exit("qmap-mesh", args, mesh_usage())) return *status;
  const MeshOptions& o = args.options;
  if (o.volume) return volume_main(o);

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
  if (!write_output(o.output, content, error)) {
    std::cerr << "qmap-mesh: " << error << "\n";
    return 1;
  }
  std::cout << summary_line(o, rep) << "\n";
  return 0;
}
