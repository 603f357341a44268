// The one CGAL translation unit of qmap-mesh.
#include "mesh_io.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <unordered_map>

namespace qmesh {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;
namespace PMP = CGAL::Polygon_mesh_processing;

std::string lower_extension(const std::string& path) {
  const auto slash = path.find_last_of('/');
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace

bool is_supported_mesh_extension(const std::string& path) {
  const std::string ext = lower_extension(path);
  return ext == "off" || ext == "obj" || ext == "ply" || ext == "stl";
}

ReadResult read_mesh_file(const std::string& path) {
  ReadResult r;
  if (!is_supported_mesh_extension(path)) {
    r.error = path + ": unsupported file type (expected .off, .obj, .ply or .stl)";
    return r;
  }
  if (!std::ifstream(path, std::ios::binary)) {
    r.error = path + ": cannot open file";
    return r;
  }

  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  bool read_ok = false;
  try {
    read_ok = CGAL::IO::read_polygon_soup(path, points, polygons,
                                          CGAL::parameters::verbose(false));
  } catch (const std::exception& e) {
    r.error = path + ": cannot parse mesh (" + e.what() + ")";
    return r;
  }
  // Readers can stop early on malformed input; reject indices they let through.
  for (const auto& poly : polygons)
    for (std::size_t i : poly)
      if (i >= points.size()) read_ok = false;
  if (!read_ok) {
    r.error = path + ": cannot parse mesh (malformed or truncated " + lower_extension(path) +
              " file)";
    return r;
  }
  r.input_polygons = polygons.size();
  if (polygons.empty()) {
    r.error = path + ": the file holds no faces";
    return r;
  }

  PMP::repair_polygon_soup(points, polygons);
  if (polygons.empty()) {
    r.error = path + ": every face is degenerate";
    return r;
  }
  // orient_polygon_soup returns false when it had to duplicate vertices to
  // remove non-manifold configurations; the result is still a valid mesh.
  r.repaired_nonmanifold = !PMP::orient_polygon_soup(points, polygons);
  if (!PMP::is_polygon_soup_a_polygon_mesh(polygons)) {
    r.error = path + ": the faces do not form a polygon mesh, even after repair";
    return r;
  }

  SurfaceMesh sm;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, sm);
  if (!PMP::triangulate_faces(sm)) {
    r.error = path + ": some faces could not be triangulated";
    return r;
  }

  std::unordered_map<std::uint32_t, std::uint32_t> index;  // vertex -> compact index
  r.mesh.points.reserve(sm.number_of_vertices());
  for (auto v : sm.vertices()) {
    const Point& p = sm.point(v);
    index[static_cast<std::uint32_t>(v.idx())] = static_cast<std::uint32_t>(r.mesh.points.size());
    r.mesh.points.push_back({p.x(), p.y(), p.z()});
  }
  r.mesh.tris.reserve(sm.number_of_faces());
  for (auto f : sm.faces()) {
    Tri t{};
    int k = 0;
    for (auto v : CGAL::vertices_around_face(sm.halfedge(f), sm)) {
      if (k < 3) t[k] = index.at(static_cast<std::uint32_t>(v.idx()));
      ++k;
    }
    if (k != 3) {
      r.error = path + ": internal error: a face was left untriangulated";
      return r;
    }
    r.mesh.tris.push_back(t);
  }
  r.ok = true;
  return r;
}

}  // namespace qmesh
