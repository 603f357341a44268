// Command line of qmap-mesh (pure parsing, no I/O).
#pragma once

#include <string>
#include <vector>

#include "common/args.h"
#include "tri_mesh.h"

namespace qmesh {

constexpr double kDefaultCreaseDeg = 30.0;
// Default edge radius as a fraction of the bounding-box diagonal.
constexpr double kDefaultRadiusFraction = 0.002;

struct MeshOptions {
  std::string input;
  std::string output;
  std::string name;
  double crease_deg = kDefaultCreaseDeg;
  bool edges = false;
  bool have_eye = false;
  Vec3 eye;
  double radius = 0;  // 0: kDefaultRadiusFraction * bounding-box diagonal
  // --volume: an INRIA .inr voxel volume instead of a mesh (input holds its name)
  bool volume = false;
  bool have_iso = false;
  double iso = 0;
  bool voxel_size = false;  // --voxel-size: scale voxel i to [i, i+1) * VX (VY, VZ)
  bool help = false;
};

using ParseResult = qmap::tool::Parsed<MeshOptions>;

// args excludes the program name.
ParseResult parse_mesh_args(const std::vector<std::string>& args);

const char* mesh_usage();

}  // namespace qmesh
