#include "mesh_args.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "pov_writer.h"

namespace qmesh {

using qmap::tool::ArgParser;
using qmap::tool::store;
using Value = const std::string&;  // of an option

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
         "  --radius R    edge cylinder radius (default 0.002 x bounding-box diagonal)\n"
         "   or: qmap-mesh --volume INPUT.inr --iso V -o OUTPUT.inc --name IDENT [--voxel-size]\n"
         "  --volume FILE INRIA .inr voxel volume: the boundary faces of its voxels >= V\n"
         "  --iso V       the iso value (voxels at or above it are solid)\n"
         "  --voxel-size  scale voxel i from [i, i+1) by the file's VX, VY, VZ\n";
}

ParseResult parse_mesh_args(const std::vector<std::string>& args) {
  bool have_radius = false;  // --radius given
  bool have_crease = false;  // --crease given
  ParseResult r;
  MeshOptions& o = r.options;
  ArgParser p;
  p.option({"-o", "--output"}, "a file name", store(o.output));
  p.option({"--name"}, "an identifier", store(o.name));
  p.option({"--crease"}, "an angle in degrees between 0 and 180", [&](Value v) {
    return have_crease =
               parse_double(v, o.crease_deg) && o.crease_deg >= 0 && o.crease_deg <= 180;
  });
  p.flag({"--edges"}, o.edges);
  p.option({"--eye"}, "X,Y,Z (three numbers)",
           [&o](Value v) { return o.have_eye = parse_vec3(v, o.eye); });
  p.option({"--radius"}, "a positive number",
           [&](Value v) { return have_radius = parse_double(v, o.radius) && o.radius > 0; });
  std::string volume;
  p.option({"--volume"}, "an .inr file name", store(volume));
  p.option({"--iso"}, "a number", [&o](Value v) { return o.have_iso = parse_double(v, o.iso); });
  p.flag({"--voxel-size"}, o.voxel_size);
  p.positional([&o](Value a) {
    if (!o.input.empty()) return "more than one input file (" + o.input + ", " + a + ")";
    o.input = a;
    return std::string();
  });
  if (!r.take(p.parse(args))) return r;
  if (!volume.empty()) {
    if (!o.input.empty())
      return r.fail("--volume " + volume + " and the mesh " + o.input + ": give one input");
    o.input = volume;
    o.volume = true;
    if (!o.have_iso) return r.fail("--volume needs --iso V");
    if (o.edges || o.have_eye || have_radius || have_crease)
      return r.fail("--crease, --edges, --eye and --radius are for meshes, not --volume");
  } else {
    if (o.have_iso) return r.fail("--iso is only used with --volume");
    if (o.voxel_size) return r.fail("--voxel-size is only used with --volume");
  }
  if (o.input.empty()) return r.fail("no input file");
  if (o.output.empty()) return r.fail("no output file (-o OUTPUT.inc)");
  if (o.name.empty()) return r.fail("no --name IDENT");
  const std::string problem = pov_identifier_problem(o.name);
  if (!problem.empty()) return r.fail("--name " + o.name + ": " + problem);
  if (o.edges && !o.have_eye) return r.fail("--edges needs --eye X,Y,Z");
  if (!o.edges && o.have_eye) return r.fail("--eye is only used with --edges");
  if (!o.edges && have_radius) return r.fail("--radius is only used with --edges");
  return r;
}

}  // namespace qmesh
