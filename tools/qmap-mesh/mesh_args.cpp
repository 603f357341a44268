#include "mesh_args.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "pov_writer.h"

namespace qmesh {
namespace {

bool parse_double(const std::string& s, double& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end && *end == '\0' && std::isfinite(out);
}

bool parse_vec3(const std::string& s, Vec3& out) {
  std::vector<double> v;
  std::stringstream ss(s);
  std::string part;
  while (std::getline(ss, part, ',')) {
    double d;
    if (!parse_double(part, d)) return false;
    v.push_back(d);
  }
  if (v.size() != 3 || s.back() == ',') return false;
  out = {v[0], v[1], v[2]};
  return true;
}

}  // namespace

const char* mesh_usage() {
  return "usage: qmap-mesh INPUT -o OUTPUT.inc --name IDENT [--crease DEGREES]\n"
         "                 [--edges --eye X,Y,Z] [--radius R]\n"
         "  INPUT         .off, .obj, .ply or .stl\n"
         "  -o FILE       POV-Ray include file to write (replaced atomically)\n"
         "  --name IDENT  #declare IDENT = mesh2 {...}\n"
         "  --crease DEG  split normals across edges sharper than DEG (default 30)\n"
         "  --edges       also declare IDENT_Profile_Edges and IDENT_Inner_Edges\n"
         "  --eye X,Y,Z   eye point for --edges, in the mesh's coordinates\n"
         "  --radius R    edge cylinder radius (default 0.002 x bounding-box diagonal)\n";
}

ParseResult parse_mesh_args(const std::vector<std::string>& args) {
  ParseResult r;
  MeshOptions& o = r.options;
  bool have_radius = false;
  auto fail = [&](const std::string& msg) {
    r.ok = false;
    r.error = msg;
    return r;
  };
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](std::string& out) {
      if (i + 1 >= args.size()) return false;
      out = args[++i];
      return true;
    };
    std::string v;
    if (a == "-h" || a == "--help") {
      o.help = true;
      r.ok = true;
      return r;
    } else if (a == "-o" || a == "--output") {
      if (!value(o.output)) return fail(a + " needs a file name");
    } else if (a == "--name") {
      if (!value(o.name)) return fail("--name needs an identifier");
    } else if (a == "--crease") {
      if (!value(v) || !parse_double(v, o.crease_deg) || o.crease_deg < 0 || o.crease_deg > 180)
        return fail("--crease needs an angle in degrees between 0 and 180");
    } else if (a == "--edges") {
      o.edges = true;
    } else if (a == "--eye") {
      if (!value(v) || !parse_vec3(v, o.eye)) return fail("--eye needs X,Y,Z (three numbers)");
      o.have_eye = true;
    } else if (a == "--radius") {
      if (!value(v) || !parse_double(v, o.radius) || !(o.radius > 0))
        return fail("--radius needs a positive number");
      have_radius = true;
    } else if (a.size() > 1 && a[0] == '-') {
      return fail("unknown option " + a);
    } else if (o.input.empty()) {
      o.input = a;
    } else {
      return fail("more than one input file (" + o.input + ", " + a + ")");
    }
  }
  if (o.input.empty()) return fail("no input file");
  if (o.output.empty()) return fail("no output file (-o OUTPUT.inc)");
  if (o.name.empty()) return fail("no --name IDENT");
  const std::string problem = pov_identifier_problem(o.name);
  if (!problem.empty()) return fail("--name " + o.name + ": " + problem);
  if (o.edges && !o.have_eye) return fail("--edges needs --eye X,Y,Z");
  if (!o.edges && o.have_eye) return fail("--eye is only used with --edges");
  if (!o.edges && have_radius) return fail("--radius is only used with --edges");
  r.ok = true;
  return r;
}

}  // namespace qmesh
