// Unit tests of the pure parts of qmap-mesh (no files, no CGAL).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "crease_normals.h"
#include "mesh_args.h"
#include "mesh_convert.h"
#include "mesh_edges.h"
#include "mesh_topology.h"
#include "pov_writer.h"
#include "test_meshes.h"

namespace qmesh {
namespace {

double signed_volume(const TriMesh& m) {
  double v = 0;
  for (const Tri& t : m.tris) v += dot(m.points[t[0]], cross(m.points[t[1]], m.points[t[2]]));
  return v / 6.0;
}

SplitNormals normals_for(const TriMesh& m, double crease) {
  return crease_normals(m, build_edges(m), face_normals(m), crease);
}

TEST(MeshTopology, CubeHas18EdgesAllShared) {
  const TriMesh c = testing::cube();
  const auto edges = build_edges(c);
  EXPECT_EQ(edges.size(), 18u);  // 12 cube edges + 6 quad diagonals
  EXPECT_TRUE(is_closed(edges));
  EXPECT_NEAR(signed_volume(c), 8.0, 1e-12);
}

TEST(MeshTopology, TestMeshesAreOutward) {
  EXPECT_GT(signed_volume(testing::tetrahedron()), 0);
  EXPECT_GT(signed_volume(testing::icosphere(2)), 0);
}

TEST(MeshTopology, SquareIsOpen) {
  const auto edges = build_edges(testing::square());
  EXPECT_EQ(edges.size(), 5u);
  EXPECT_FALSE(is_closed(edges));
}

TEST(MeshTopology, InvertedClosedMeshIsFlippedOpenIsNot) {
  TriMesh c = testing::cube();
  for (Tri& t : c.tris) std::swap(t[1], t[2]);
  EXPECT_LT(signed_volume(c), 0);
  EXPECT_EQ(orient_closed_components_outward(c), 1u);
  EXPECT_GT(signed_volume(c), 0);
  EXPECT_EQ(orient_closed_components_outward(c), 0u);

  TriMesh s = testing::square();
  const Tri before = s.tris[0];
  EXPECT_EQ(orient_closed_components_outward(s), 0u);
  EXPECT_EQ(s.tris[0], before);
}

TEST(MeshTopology, DropsDegenerateTrianglesAndUnusedPoints) {
  TriMesh m = testing::square();
  m.points.push_back({2, 2, 0});                 // 4: unused after the drop
  m.points.push_back({0.5, 0, 0});               // 5: on edge 0-1
  m.tris.push_back({0, 0, 1});                   // repeated vertex
  m.tris.push_back({0, 5, 1});                   // zero area
  m.tris.push_back({4, 4, 4});
  EXPECT_EQ(drop_degenerate_triangles(m), 3u);
  EXPECT_EQ(m.tris.size(), 2u);
  EXPECT_EQ(drop_unused_points(m), 2u);
  EXPECT_EQ(m.points.size(), 4u);
}

TEST(MeshTopology, BoundingBoxDiagonal) {
  EXPECT_NEAR(bounding_box_diagonal(testing::cube(1.0)), std::sqrt(12.0), 1e-12);
  EXPECT_EQ(bounding_box_diagonal(TriMesh{}), 0.0);
}

TEST(CreaseNormals, CubeAtCrease30StaysFlat) {
  const TriMesh c = testing::cube();
  const SplitNormals n = normals_for(c, 30);
  EXPECT_EQ(n.normals.size(), 24u);  // 3 per corner
  const auto fn = face_normals(c);
  for (std::size_t f = 0; f < c.tris.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const Vec3 v = n.normals[n.normal_indices[f][k]];
      EXPECT_NEAR(dot(v, fn[f]), 1.0, 1e-12) << "face " << f;
    }
}

TEST(CreaseNormals, CubeAt180IsSmoothAlongDiagonals) {
  const TriMesh c = testing::cube();
  const SplitNormals n = normals_for(c, 180);
  EXPECT_EQ(n.normals.size(), 8u);
  for (std::size_t f = 0; f < c.tris.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const Vec3 v = n.normals[n.normal_indices[f][k]];
      const Vec3 p = normalized(c.points[c.tris[f][k]]);
      EXPECT_NEAR(dot(v, p), 1.0, 1e-12);  // angle weighting: exactly the corner direction
    }
}

TEST(CreaseNormals, IcosphereAt60IsSmooth) {
  const TriMesh s = testing::icosphere(2);
  const SplitNormals n = normals_for(s, 60);
  EXPECT_EQ(n.normals.size(), s.points.size());
  for (std::size_t f = 0; f < s.tris.size(); ++f)
    for (int k = 0; k < 3; ++k)
      EXPECT_GT(dot(n.normals[n.normal_indices[f][k]], s.points[s.tris[f][k]]), 0.999);
}

TEST(CreaseNormals, TetrahedronAtAnyCreaseBelow109IsFlat) {
  const TriMesh t = testing::tetrahedron();  // dihedral normals differ by ~109.47 degrees
  EXPECT_EQ(normals_for(t, 100).normals.size(), 12u);
  EXPECT_EQ(normals_for(t, 110).normals.size(), 4u);
}

TEST(CreaseNormals, NormalsAreUnitAndIndicesInRange) {
  const TriMesh s = testing::icosphere(1);
  for (double crease : {0.0, 15.0, 45.0, 180.0}) {
    const SplitNormals n = normals_for(s, crease);
    for (const Vec3& v : n.normals) EXPECT_NEAR(length(v), 1.0, 1e-12);
    for (const Tri& t : n.normal_indices)
      for (auto i : t) EXPECT_LT(i, n.normals.size());
  }
}

TEST(MeshEdges, FacesEyeIsStrict) {
  EXPECT_TRUE(faces_eye({0, 0, 1}, {0, 0, 0}, {0, 0, 5}));
  EXPECT_FALSE(faces_eye({0, 0, 1}, {0, 0, 0}, {0, 0, -5}));
  EXPECT_FALSE(faces_eye({0, 0, 1}, {0, 0, 0}, {5, 0, 0}));  // edge-on
}

TEST(MeshEdges, CubeSeenAlongAxis) {
  // From far along +z only the top face faces the eye: its 4 outer edges are
  // profile edges, its diagonal has coplanar faces (not inner), no inner edges.
  const TriMesh c = testing::cube();
  const auto ec = classify_edges(c, build_edges(c), face_normals(c), {0, 0, 10}, 30);
  EXPECT_EQ(ec.profile.size(), 4u);
  EXPECT_EQ(ec.inner.size(), 0u);
  EXPECT_EQ(ec.boundary, 0u);
}

TEST(MeshEdges, CubeSeenFromCorner) {
  // From a corner direction three faces face the eye: 3 inner edges meet at
  // the near corner, and 6 profile edges form the hexagonal outline.
  const TriMesh c = testing::cube();
  const auto ec = classify_edges(c, build_edges(c), face_normals(c), {10, 9, 8}, 30);
  EXPECT_EQ(ec.profile.size(), 6u);
  EXPECT_EQ(ec.inner.size(), 3u);
  for (const Segment& s : ec.inner)  // all touch vertex 7 = (+,+,+)
    EXPECT_TRUE(s.a == 7 || s.b == 7);
  // A crease above 90 degrees filters out the cube's inner edges.
  const auto steep = classify_edges(c, build_edges(c), face_normals(c), {10, 9, 8}, 95);
  EXPECT_EQ(steep.inner.size(), 0u);
  EXPECT_EQ(steep.profile.size(), 6u);
}

TEST(MeshEdges, ProfileOfSphereIsAClosedLoop) {
  const TriMesh s = testing::icosphere(3);
  const auto ec = classify_edges(s, build_edges(s), face_normals(s), {0.3, 0.2, 20}, 30);
  ASSERT_GT(ec.profile.size(), 8u);
  EXPECT_EQ(ec.inner.size(), 0u);  // neighbouring faces are ~5 degrees apart
  std::map<std::uint32_t, int> degree;
  for (const Segment& e : ec.profile) {
    ++degree[e.a];
    ++degree[e.b];
  }
  for (const auto& [v, d] : degree) EXPECT_EQ(d % 2, 0) << "vertex " << v;
}

TEST(MeshEdges, BoundaryEdgesAreCounted) {
  const TriMesh sq = testing::square();
  const auto ec = classify_edges(sq, build_edges(sq), face_normals(sq), {0, 0, 5}, 30);
  EXPECT_EQ(ec.boundary, 4u);
  EXPECT_TRUE(ec.profile.empty());
  EXPECT_TRUE(ec.inner.empty());
}

TEST(PovWriter, Identifiers) {
  EXPECT_EQ(pov_identifier_problem("Bunny"), "");
  EXPECT_EQ(pov_identifier_problem("My_Mesh2"), "");
  EXPECT_NE(pov_identifier_problem(""), "");
  EXPECT_NE(pov_identifier_problem("mesh"), "");  // could be a keyword
  EXPECT_NE(pov_identifier_problem("2Cube"), "");
  EXPECT_NE(pov_identifier_problem("Cube-1"), "");
  EXPECT_NE(pov_identifier_problem(std::string(41, 'A')), "");
}

TEST(PovWriter, Numbers) {
  EXPECT_EQ(pov_number(0.0), "0");
  EXPECT_EQ(pov_number(-0.0), "0");
  EXPECT_EQ(pov_number(1.5), "1.5");
  EXPECT_EQ(pov_number(-2), "-2");
  EXPECT_EQ(pov_number(1e-7), "1e-07");
}

TEST(PovWriter, Mesh2Layout) {
  const TriMesh t = testing::tetrahedron();
  std::ostringstream os;
  write_mesh2(os, "Tet", t, normals_for(t, 30), true);
  const std::string s = os.str();
  EXPECT_EQ(s.rfind("#declare Tet = mesh2 {\n", 0), 0u);
  EXPECT_NE(s.find("vertex_vectors {\n    4,\n    <1,1,1>,"), std::string::npos);
  EXPECT_NE(s.find("normal_vectors {\n    12,"), std::string::npos);
  EXPECT_NE(s.find("face_indices {\n    4,\n    <0,1,2>,"), std::string::npos);
  EXPECT_NE(s.find("normal_indices {\n    4,"), std::string::npos);
  EXPECT_NE(s.find("inside_vector"), std::string::npos);
  EXPECT_EQ(s.substr(s.size() - 2), "}\n");
}

TEST(PovWriter, EdgeObjectsAndEmptyPlaceholder) {
  const TriMesh c = testing::cube();
  std::ostringstream os;
  write_edge_object(os, "C_Profile_Edges", c, {{0, 1}, {1, 3}}, 0.01);
  const std::string s = os.str();
  EXPECT_NE(s.find("#declare C_Profile_Edges_Count = 2;"), std::string::npos);
  EXPECT_NE(s.find("cylinder { <-1,-1,-1>, <1,-1,-1>, 0.01 }"), std::string::npos);
  std::size_t spheres = 0;
  for (auto p = s.find("sphere {"); p != std::string::npos; p = s.find("sphere {", p + 1)) ++spheres;
  EXPECT_EQ(spheres, 3u);  // one per distinct end point

  std::ostringstream empty;
  write_edge_object(empty, "C_Inner_Edges", c, {}, 0.01);
  EXPECT_NE(empty.str().find("C_Inner_Edges_Count = 0;"), std::string::npos);
  EXPECT_NE(empty.str().find("sphere { <0,0,0>, 0 }\n  sphere { <0,0,0>, 0 }"), std::string::npos);
}

TEST(MeshArgs, Defaults) {
  const auto r = parse_mesh_args({"in.off", "-o", "out.inc", "--name", "Cube"});
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.options.crease_deg, kDefaultCreaseDeg);
  EXPECT_FALSE(r.options.edges);
  EXPECT_EQ(r.options.radius, 0.0);
}

TEST(MeshArgs, EdgesAndEye) {
  const auto r = parse_mesh_args({"--edges", "--eye", "1,-2.5,3e1", "in.ply", "-o", "o.inc",
                                  "--name", "B", "--crease", "45", "--radius", "0.1"});
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_TRUE(r.options.edges);
  EXPECT_EQ(r.options.eye.y, -2.5);
  EXPECT_EQ(r.options.eye.z, 30.0);
  EXPECT_EQ(r.options.crease_deg, 45.0);
  EXPECT_EQ(r.options.radius, 0.1);
}

TEST(MeshArgs, Errors) {
  auto err = [](std::vector<std::string> a) { return parse_mesh_args(a).error; };
  EXPECT_EQ(err({"-o", "o.inc", "--name", "A"}), "no input file");
  EXPECT_EQ(err({"i.off", "--name", "A"}), "no output file (-o OUTPUT.inc)");
  EXPECT_EQ(err({"i.off", "-o", "o.inc"}), "no --name IDENT");
  EXPECT_EQ(err({"i.off", "-o", "o.inc", "--name", "A", "--edges"}), "--edges needs --eye X,Y,Z");
  EXPECT_EQ(err({"i.off", "-o", "o.inc", "--name", "A", "--eye", "1,2,3"}),
            "--eye is only used with --edges");
  EXPECT_NE(err({"i.off", "-o", "o.inc", "--name", "A", "--edges", "--eye", "1,2"}), "");
  EXPECT_NE(err({"i.off", "-o", "o.inc", "--name", "A", "--crease", "200"}), "");
  EXPECT_NE(err({"i.off", "-o", "o.inc", "--name", "A", "--crease", "abc"}), "");
  EXPECT_NE(err({"i.off", "-o", "o.inc", "--name", "lower"}), "");
  EXPECT_EQ(err({"i.off", "-o", "o.inc", "--name", "A", "--frobnicate"}),
            "unknown option --frobnicate");
  EXPECT_NE(err({"i.off", "j.off", "-o", "o.inc", "--name", "A"}), "");
}

TEST(MeshConvert, CubeSummaryAndContent) {
  MeshOptions o = parse_mesh_args({"cube.off", "-o", "cube.inc", "--name", "Cube", "--edges",
                                   "--eye", "10,9,8"})
                      .options;
  std::string content;
  const ConvertReport r = convert_mesh(testing::cube(), o, "cube.off", content);
  ASSERT_EQ(r.error, "");
  EXPECT_EQ(r.profile, 6u);
  EXPECT_EQ(r.inner, 3u);
  EXPECT_TRUE(r.closed);
  EXPECT_NEAR(r.radius, 0.002 * std::sqrt(12.0), 1e-12);
  const std::string line = summary_line(o, r);
  EXPECT_NE(line.find("profile 6"), std::string::npos) << line;
  EXPECT_NE(line.find("inner 3"), std::string::npos) << line;
  EXPECT_NE(content.find("#declare Cube = mesh2"), std::string::npos);
  EXPECT_NE(content.find("#declare Cube_Profile_Edges = union"), std::string::npos);
  EXPECT_NE(content.find("#declare Cube_Inner_Edges = union"), std::string::npos);
}

TEST(MeshConvert, AllDegenerateIsAnError) {
  TriMesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  m.tris = {{0, 1, 2}};
  MeshOptions o;
  o.name = "D";
  std::string content;
  EXPECT_NE(convert_mesh(m, o, "d.off", content).error, "");
  EXPECT_TRUE(content.empty());
}

}  // namespace
}  // namespace qmesh
