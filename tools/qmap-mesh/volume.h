// Voxel volumes for qmap-mesh --volume: an INRIA .inr reader and the cuberille
// (the boundary faces of the voxels at or above an iso value). Pure except
// read_inr_file.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "tri_mesh.h"

namespace qmesh {

struct Volume {
  int nx = 0, ny = 0, nz = 0;       // XDIM, YDIM, ZDIM
  double vx = 1, vy = 1, vz = 1;    // VX, VY, VZ: voxel size
  std::vector<float> values;        // nx * ny * nz, x fastest, then y, then z
  float at(int i, int j, int k) const {
    return values[(static_cast<std::size_t>(k) * ny + j) * nx + i];
  }
};

struct VolumeResult {
  bool ok = false;
  Volume volume;
  std::string error;  // names the file (label) and the bad field
};

// Parses the bytes of an INRIA image ("#INRIMAGE-4#{" header of KEY=VALUE lines padded
// to a multiple of 256 bytes and closed by "##}\n", then raw voxels). Supported: VDIM=1,
// TYPE=float (PIXSIZE 32 or 64), TYPE=unsigned fixed or signed fixed (PIXSIZE 8 or 16),
// CPU decm/alpha/pc (little endian) or sun/sgi (big endian). label names the file in errors.
VolumeResult parse_inr(const std::string& bytes, const std::string& label);
VolumeResult read_inr_file(const std::string& path);

// Axis-aligned face directions, in the order of the include's six mesh2 objects.
enum FaceDir : std::uint8_t { kXNeg, kXPos, kYNeg, kYPos, kZNeg, kZPos };
const char* face_dir_suffix(int dir);  // "XNeg", "XPos", ...

struct VoxelMesh {
  TriMesh mesh;                  // corners shared: one point per used grid corner
  std::vector<std::uint8_t> dir; // FaceDir of each triangle
  std::size_t solid = 0;         // voxels at or above iso
};

// Voxel (i, j, k) is the box [i, i+1) x [j, j+1) x [k, k+1) (times vx, vy, vz when
// voxel_size). Each solid voxel (value >= iso; NaN is empty) gets a quad, two
// triangles wound outward, on each face whose neighbour is empty or outside the volume.
VoxelMesh cuberille(const Volume& v, double iso, bool voxel_size);

// The include: IDENT_Size, one mesh2 per face direction (IDENT_XNeg ... IDENT_ZPos,
// flat: no normal_vectors; each with its own shared vertices) and IDENT, their union.
void write_voxel_include(std::ostream& os, const std::string& ident, const VoxelMesh& m,
                         const Volume& v, double iso, bool voxel_size,
                         const std::string& source_label);

}  // namespace qmesh
