// Unit tests of qmap-mesh --volume: the .inr parser and the cuberille (no files).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>

#include "mesh_args.h"
#include "volume.h"

namespace qmesh {
namespace {

// An INRIA image: the header's fields, padded with newlines to 256 bytes, then data.
std::string inr(const std::string& fields, const std::string& data) {
  std::string h = "#INRIMAGE-4#{\n" + fields;
  const std::string end = "##}\n";
  h.append(256 - (h.size() + end.size()) % 256, '\n');
  return h + end + data;
}

std::string floats_le(const std::vector<float>& v) {
  std::string s(v.size() * 4, '\0');
  std::memcpy(&s[0], v.data(), s.size());  // the test machine is little endian (checked below)
  return s;
}

std::string header(int x, int y, int z, const std::string& type, int bits,
                   const std::string& cpu = "decm") {
  return "XDIM=" + std::to_string(x) + "\nYDIM=" + std::to_string(y) + "\nZDIM=" +
         std::to_string(z) + "\nVDIM=1\nTYPE=" + type + "\nPIXSIZE=" + std::to_string(bits) +
         " bits\nCPU=" + cpu + "\nVX=2\nVY=3\nVZ=0.5\n";
}

double signed_volume(const TriMesh& m) {
  double v = 0;
  for (const Tri& t : m.tris) v += dot(m.points[t[0]], cross(m.points[t[1]], m.points[t[2]]));
  return v / 6.0;
}

TEST(Volume, LittleEndianHost) {
  const std::uint16_t one = 1;
  unsigned char b;
  std::memcpy(&b, &one, 1);
  ASSERT_EQ(b, 1) << "floats_le assumes a little-endian host";
}

TEST(Volume, ParsesFloatHeader) {
  const VolumeResult r = parse_inr(inr(header(2, 1, 1, "float", 32), floats_le({1, 2})), "t.inr");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.volume.nx, 2);
  EXPECT_EQ(r.volume.ny, 1);
  EXPECT_EQ(r.volume.nz, 1);
  EXPECT_EQ(r.volume.vx, 2);
  EXPECT_EQ(r.volume.vy, 3);
  EXPECT_EQ(r.volume.vz, 0.5);
  EXPECT_EQ(r.volume.at(0, 0, 0), 1.0f);
  EXPECT_EQ(r.volume.at(1, 0, 0), 2.0f);
}

TEST(Volume, TwoVoxelBoxHasTenQuadsAndTwelveVertices) {
  const VolumeResult r = parse_inr(inr(header(2, 1, 1, "float", 32), floats_le({1, 1})), "t.inr");
  ASSERT_TRUE(r.ok) << r.error;
  const VoxelMesh m = cuberille(r.volume, 0.5, false);
  EXPECT_EQ(m.solid, 2u);
  EXPECT_EQ(m.mesh.tris.size(), 20u);
  EXPECT_EQ(m.mesh.points.size(), 12u);
  EXPECT_NEAR(signed_volume(m.mesh), 2.0, 1e-12);  // wound outward, encloses both voxels
  int per_dir[6] = {};
  for (std::size_t t = 0; t < m.dir.size(); ++t) {
    ++per_dir[m.dir[t]];
    // each triangle's normal is its direction's axis, pointing outward
    const Vec3 n = normalized(face_cross(m.mesh, m.mesh.tris[t]));
    const double axis[3] = {n.x, n.y, n.z};
    EXPECT_NEAR(axis[m.dir[t] / 2], (m.dir[t] % 2) ? 1.0 : -1.0, 1e-12) << "triangle " << t;
  }
  EXPECT_EQ(per_dir[kXNeg], 2);
  EXPECT_EQ(per_dir[kXPos], 2);
  for (int d : {kYNeg, kYPos, kZNeg, kZPos}) EXPECT_EQ(per_dir[d], 4) << face_dir_suffix(d);
  double maxc[3] = {};
  for (const Vec3& p : m.mesh.points) {
    maxc[0] = std::max(maxc[0], p.x);
    maxc[1] = std::max(maxc[1], p.y);
    maxc[2] = std::max(maxc[2], p.z);
  }
  EXPECT_EQ(maxc[0], 2);  // voxel i spans [i, i+1)
  EXPECT_EQ(maxc[1], 1);
  EXPECT_EQ(maxc[2], 1);
  const VoxelMesh scaled = cuberille(r.volume, 0.5, true);
  EXPECT_NEAR(signed_volume(scaled.mesh), 2.0 * 2 * 3 * 0.5, 1e-12);
}

TEST(Volume, IsoSelectsVoxelsAndNanIsEmpty) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const VolumeResult r =
      parse_inr(inr(header(4, 1, 1, "float", 32), floats_le({0.4f, 0.5f, nan, 3})), "t.inr");
  ASSERT_TRUE(r.ok) << r.error;
  const VoxelMesh m = cuberille(r.volume, 0.5, false);
  EXPECT_EQ(m.solid, 2u);                 // 0.5 (at iso) and 3; not 0.4, not NaN
  EXPECT_EQ(m.mesh.tris.size(), 24u);     // two separate cubes
  EXPECT_EQ(m.mesh.points.size(), 16u);
  EXPECT_EQ(cuberille(r.volume, 10, false).solid, 0u);
}

TEST(Volume, NeighboursInsideShareNoFace) {
  // a 3x3x3 block with its centre empty: the outside 6 x 9 faces plus the 6 inner ones
  std::vector<float> v(27, 1);
  v[13] = 0;
  const VolumeResult r = parse_inr(inr(header(3, 3, 3, "float", 32), floats_le(v)), "t.inr");
  ASSERT_TRUE(r.ok) << r.error;
  const VoxelMesh m = cuberille(r.volume, 0.5, false);
  EXPECT_EQ(m.mesh.tris.size(), 2u * (54 + 6));
  EXPECT_EQ(m.mesh.points.size(), 56u + 8u);  // 4^3 - 2^3 outside corners + the cavity's 8
  EXPECT_NEAR(signed_volume(m.mesh), 26.0, 1e-12);
}

TEST(Volume, ByteOrderAndTypes) {
  // unsigned 16 bit: 0x0102 = 258, 0x0300 = 768
  const std::string le("\x02\x01\x00\x03", 4), be("\x01\x02\x03\x00", 4);
  const VolumeResult a = parse_inr(inr(header(2, 1, 1, "unsigned fixed", 16, "decm"), le), "a");
  const VolumeResult b = parse_inr(inr(header(2, 1, 1, "unsigned fixed", 16, "sun"), be), "b");
  ASSERT_TRUE(a.ok) << a.error;
  ASSERT_TRUE(b.ok) << b.error;
  EXPECT_EQ(a.volume.at(0, 0, 0), 258.0f);
  EXPECT_EQ(a.volume.at(1, 0, 0), 768.0f);
  EXPECT_EQ(b.volume.at(0, 0, 0), 258.0f);
  EXPECT_EQ(b.volume.at(1, 0, 0), 768.0f);
  // the same bytes in the other order are other numbers
  const VolumeResult c = parse_inr(inr(header(2, 1, 1, "unsigned fixed", 16, "sgi"), le), "c");
  ASSERT_TRUE(c.ok) << c.error;
  EXPECT_EQ(c.volume.at(0, 0, 0), 513.0f);
  // 8 bit, unsigned and signed
  const std::string bytes("\xff\x01", 2);
  const VolumeResult u8 = parse_inr(inr(header(2, 1, 1, "unsigned fixed", 8), bytes), "u8");
  const VolumeResult s8 = parse_inr(inr(header(2, 1, 1, "signed fixed", 8), bytes), "s8");
  ASSERT_TRUE(u8.ok && s8.ok) << u8.error << s8.error;
  EXPECT_EQ(u8.volume.at(0, 0, 0), 255.0f);
  EXPECT_EQ(s8.volume.at(0, 0, 0), -1.0f);
  EXPECT_EQ(s8.volume.at(1, 0, 0), 1.0f);
  // float, big endian: 1.5f = 0x3fc00000
  const std::string fbe("\x3f\xc0\x00\x00", 4);
  const VolumeResult f = parse_inr(inr(header(1, 1, 1, "float", 32, "sun"), fbe), "f");
  ASSERT_TRUE(f.ok) << f.error;
  EXPECT_EQ(f.volume.at(0, 0, 0), 1.5f);
  // double, little endian
  const double d = -2.25;
  std::string dle(8, '\0');
  std::memcpy(&dle[0], &d, 8);
  const VolumeResult g = parse_inr(inr(header(1, 1, 1, "float", 64), dle), "g");
  ASSERT_TRUE(g.ok) << g.error;
  EXPECT_EQ(g.volume.at(0, 0, 0), -2.25f);
}

void expect_error(const std::string& bytes, const std::string& part) {
  const VolumeResult r = parse_inr(bytes, "bad.inr");
  EXPECT_FALSE(r.ok) << "accepted; expected an error with: " << part;
  EXPECT_EQ(r.error.rfind("bad.inr: ", 0), 0u) << r.error;
  EXPECT_NE(r.error.find(part), std::string::npos) << r.error;
}

TEST(Volume, BadHeadersAreClearErrors) {
  const std::string one = floats_le({1});
  expect_error("P5\n1 1\n255\n", "must start with \"#INRIMAGE-4#{\"");
  expect_error("#INRIMAGE-4#{\nXDIM=1\n", "no closing \"##}\"");
  expect_error("#INRIMAGE-4#{\nXDIM=1\nYDIM=1\nZDIM=1\nTYPE=float\nPIXSIZE=32 bits\n##}\n" + one,
               "multiple of 256");
  expect_error(inr("YDIM=1\nZDIM=1\nTYPE=float\nPIXSIZE=32 bits\nCPU=decm\n", one),
               "no XDIM field");
  expect_error(inr("XDIM=0\nYDIM=1\nZDIM=1\nTYPE=float\nPIXSIZE=32 bits\nCPU=decm\n", one),
               "header line 2: XDIM=0: XDIM must be a whole number from 1");
  expect_error(inr("XDIM=1\nYDIM=one\nZDIM=1\nTYPE=float\nPIXSIZE=32 bits\nCPU=decm\n", one),
               "YDIM=one");
  expect_error(inr(header(1, 1, 1, "complex", 32), one), "TYPE=complex: TYPE must be");
  expect_error(inr(header(1, 1, 1, "float", 16), one), "PIXSIZE=16 bits: a float volume");
  expect_error(inr(header(1, 1, 1, "unsigned fixed", 32), one), "a fixed-point volume");
  expect_error(inr(header(1, 1, 1, "float", 32, "vax"), one), "CPU=vax: CPU must be");
  expect_error(inr("XDIM=1\nYDIM=1\nZDIM=1\nTYPE=float\nPIXSIZE=32 bits\n", one), "no CPU field");
  expect_error(inr("XDIM=1\nYDIM=1\nZDIM=1\nVDIM=3\nTYPE=float\nPIXSIZE=32 bits\nCPU=decm\n", one),
               "VDIM=3: only scalar volumes");
  expect_error(inr("XDIM=1\nYDIM=1\nZDIM=1\nTYPE=float\nPIXSIZE=32 bits\nCPU=decm\nVX=-1\n", one),
               "VX=-1: VX must be a positive number");
  expect_error(inr("XDIM=1\nYDIM=1\nZDIM=1\nTYPE=float\ngarbage\n", one),
               "header line 6: \"garbage\" is not KEY=VALUE");
  expect_error(inr(header(2, 1, 1, "float", 32), one), "need 8 (truncated)");
  expect_error(inr(header(1, 1, 1, "float", 32), one + one), "data is 8 bytes");
}

TEST(Volume, IncludeIsSixFlatMeshesAndTheirUnion) {
  const VolumeResult r = parse_inr(inr(header(2, 1, 1, "float", 32), floats_le({1, 1})), "t.inr");
  ASSERT_TRUE(r.ok) << r.error;
  const VoxelMesh m = cuberille(r.volume, 0.5, false);
  std::ostringstream os;
  write_voxel_include(os, "Box", m, r.volume, 0.5, false, "t.inr");
  const std::string s = os.str();
  EXPECT_EQ(s.find("normal_vectors"), std::string::npos);
  for (const char* part : {"Box_XNeg", "Box_XPos", "Box_YNeg", "Box_YPos", "Box_ZNeg", "Box_ZPos"})
    EXPECT_NE(s.find(std::string("#declare ") + part + " = mesh2 {"), std::string::npos) << part;
  EXPECT_NE(s.find("#declare Box = union {"), std::string::npos);
  EXPECT_NE(s.find("#declare Box_Size = <2,1,1>;"), std::string::npos);
  // the +x part is one quad: 4 vertices, 2 triangles, all at x = 2
  const std::size_t at = s.find("#declare Box_XPos");
  EXPECT_NE(s.find("vertex_vectors {\n    4,\n    <2,", at), std::string::npos) << s.substr(at, 200);
  EXPECT_NE(s.find("face_indices {\n    2,", at), std::string::npos);
}

ParseResult parse(std::vector<std::string> a) { return parse_mesh_args(a); }

TEST(VolumeArgs, Volume) {
  ParseResult r = parse({"--volume", "s.inr", "--iso", "2.5", "-o", "s.inc", "--name", "Skull"});
  ASSERT_TRUE(r.error.empty()) << r.error;
  EXPECT_TRUE(r.options.volume);
  EXPECT_EQ(r.options.input, "s.inr");
  EXPECT_EQ(r.options.iso, 2.5);
  EXPECT_FALSE(r.options.voxel_size);
  EXPECT_NE(parse({"--volume", "s.inr", "-o", "s.inc", "--name", "S"}).error.find("--iso"),
            std::string::npos);
  EXPECT_FALSE(parse({"--volume", "s.inr", "--iso", "1", "-o", "s.inc", "--name", "S", "--edges",
                      "--eye", "1,2,3"})
                   .error.empty());
  EXPECT_FALSE(
      parse({"--volume", "s.inr", "m.off", "--iso", "1", "-o", "s.inc", "--name", "S"}).error.empty());
  EXPECT_FALSE(parse({"m.off", "--iso", "1", "-o", "s.inc", "--name", "S"}).error.empty());
  EXPECT_FALSE(parse({"m.off", "--voxel-size", "-o", "s.inc", "--name", "S"}).error.empty());
  EXPECT_FALSE(parse({"--volume", "s.inr", "--iso", "x", "-o", "s.inc", "--name", "S"}).error.empty());
}

}  // namespace
}  // namespace qmesh
