// qmap-mesh-testdata DIR: writes the small meshes the CLI tests read.
#include <iostream>
#include <string>
#include <utility>

#include "common/testdata.h"
#include "common/text_file.h"
#include "test_meshes.h"

namespace {

using namespace qmesh;
using namespace qmesh::testing;

bool write_meshes(const std::string& d) {
  TriMesh inverted = cube();
  for (Tri& t : inverted.tris) std::swap(t[1], t[2]);
  bool ok = write_off(d + "cube.off", cube()) && write_obj_quads_cube(d + "cube_quads.obj") &&
            write_ascii_ply(d + "ico.ply", icosphere(2)) &&
            write_ascii_stl(d + "tetra.stl", tetrahedron()) &&
            write_off(d + "inverted_cube.off", inverted) && write_off(d + "square.off", square());
  std::string error;
  auto text = [&](const std::string& name, const char* body) {
    ok = qmap::tool::write_file(d + name, body, error) && ok;
  };
  text("garbage.off", "this is not a mesh\n");
  text("empty.off", "OFF\n0 0 0\n");
  text("badindex.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n");
  text("truncated.ply",
       "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
       "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
       "0 0 0\n1 0\n");
  text("cube.txt", "not a mesh format\n");
  // INRIA volumes for --volume: a 2x1x1 box of little-endian floats 1 and 3, and a bad TYPE
  auto inr = [&](const std::string& name, const std::string& fields, const std::string& data) {
    std::string h = "#INRIMAGE-4#{\n" + fields;
    h.append(256 - (h.size() + 4) % 256, '\n');
    ok = qmap::tool::write_file(d + name, h + "##}\n" + data, error) && ok;
  };
  const std::string floats("\x00\x00\x80\x3f\x00\x00\x40\x40", 8);  // 1.0f, 3.0f
  const std::string box = "XDIM=2\nYDIM=1\nZDIM=1\nVDIM=1\nPIXSIZE=32 bits\nCPU=decm\n";
  inr("box.inr", box + "TYPE=float\n", floats);
  inr("badtype.inr", box + "TYPE=complex\n", floats);
  if (!ok) std::cerr << "qmap-mesh-testdata: cannot write into " << d << "\n";
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  return qmap::tool::testdata_main(argc, argv, "qmap-mesh-testdata", write_meshes);
}
