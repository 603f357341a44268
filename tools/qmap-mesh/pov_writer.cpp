#include "pov_writer.h"

#include <algorithm>
#include <cctype>
#include <cstdio>

namespace qmesh {

std::string pov_identifier_problem(const std::string& ident) {
  if (ident.empty()) return "the name is empty";
  if (ident.size() > 40) return "the name is longer than 40 characters";
  if (!(std::isalpha(static_cast<unsigned char>(ident[0])) || ident[0] == '_'))
    return "the name must start with a letter or '_'";
  for (char c : ident)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_'))
      return std::string("the name may hold only letters, digits and '_' (found '") + c + "')";
  if (std::none_of(ident.begin(), ident.end(),
                   [](char c) { return std::isupper(static_cast<unsigned char>(c)); }))
    return "the name needs an uppercase letter, so it cannot clash with a POV-Ray keyword";
  return "";
}

std::string pov_number(double v) {
  if (v == 0) return "0";  // also turns -0 into 0
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

namespace {

std::string vec(Vec3 v) {
  return "<" + pov_number(v.x) + "," + pov_number(v.y) + "," + pov_number(v.z) + ">";
}

std::string ivec(const Tri& t) {
  return "<" + std::to_string(t[0]) + "," + std::to_string(t[1]) + "," + std::to_string(t[2]) +
         ">";
}

template <class T, class F>
void write_list(std::ostream& os, const char* keyword, const std::vector<T>& items, F fmt) {
  os << "  " << keyword << " {\n    " << items.size();
  for (const T& item : items) os << ",\n    " << fmt(item);
  os << "\n  }\n";
}

}  // namespace

void write_mesh2(std::ostream& os, const std::string& ident, const TriMesh& m,
                 const SplitNormals& normals, bool closed) {
  os << "#declare " << ident << " = mesh2 {\n";
  write_list(os, "vertex_vectors", m.points, vec);
  write_list(os, "normal_vectors", normals.normals, vec);
  write_list(os, "face_indices", m.tris, ivec);
  write_list(os, "normal_indices", normals.normal_indices, ivec);
  if (closed) os << "  inside_vector <0,0,1>\n";
  os << "}\n";
}

void write_flat_mesh2(std::ostream& os, const std::string& ident, const TriMesh& m) {
  os << "#declare " << ident << " = mesh2 {\n";
  write_list(os, "vertex_vectors", m.points, vec);
  write_list(os, "face_indices", m.tris, ivec);
  os << "}\n";
}

void write_edge_object(std::ostream& os, const std::string& name, const TriMesh& m,
                       const std::vector<Segment>& segments, double radius) {
  const std::string r = pov_number(radius);
  os << "#declare " << name << "_Count = " << segments.size() << ";\n";
  os << "#declare " << name << " = union {\n";
  if (segments.empty()) {
    os << "  // no edges: two zero-radius spheres keep the union valid and invisible\n";
    os << "  sphere { <0,0,0>, 0 }\n  sphere { <0,0,0>, 0 }\n";
  } else {
    std::vector<std::uint32_t> ends;
    ends.reserve(segments.size() * 2);
    for (const Segment& s : segments) {
      os << "  cylinder { " << vec(m.points[s.a]) << ", " << vec(m.points[s.b]) << ", " << r
         << " }\n";
      ends.push_back(s.a);
      ends.push_back(s.b);
    }
    std::sort(ends.begin(), ends.end());
    ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
    for (std::uint32_t v : ends) os << "  sphere { " << vec(m.points[v]) << ", " << r << " }\n";
  }
  os << "}\n";
}

}  // namespace qmesh
