#include "volume.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <ostream>
#include <sstream>

#include "pov_writer.h"

namespace qmesh {

namespace {

const char kMagic[] = "#INRIMAGE-4#{\n";
const char kEnd[] = "##}\n";

bool parse_int(const std::string& s, long& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  out = std::strtol(s.c_str(), &end, 10);
  return end && *end == '\0';
}

bool parse_real(const std::string& s, double& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end && *end == '\0' && std::isfinite(out);
}

VolumeResult fail(const std::string& label, const std::string& why) {
  VolumeResult r;
  r.error = label + ": " + why;
  return r;
}

// Reads one sample of `bytes` bytes at p, in the file's byte order, as unsigned bits.
std::uint64_t load(const unsigned char* p, int bytes, bool big) {
  std::uint64_t u = 0;
  for (int b = 0; b < bytes; ++b) u |= std::uint64_t(p[big ? bytes - 1 - b : b]) << (8 * b);
  return u;
}

}  // namespace

VolumeResult parse_inr(const std::string& bytes, const std::string& label) {
  const std::size_t magic_len = sizeof kMagic - 1;
  if (bytes.compare(0, magic_len, kMagic) != 0)
    return fail(label, "not an INRIA image (the file must start with \"#INRIMAGE-4#{\")");
  const std::size_t end = bytes.find(kEnd, magic_len);
  if (end == std::string::npos)
    return fail(label, "header has no closing \"##}\" line");
  const std::size_t header_size = end + sizeof kEnd - 1;
  if (header_size % 256 != 0)
    return fail(label, "header is " + std::to_string(header_size) +
                           " bytes; an INRIA header is padded to a multiple of 256");

  std::map<std::string, std::pair<std::string, int>> fields;  // key -> value, line
  std::istringstream hs(bytes.substr(magic_len, end - magic_len));
  std::string line;
  int line_no = 1;
  while (std::getline(hs, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;  // padding and comments
    const std::size_t eq = line.find('=');
    if (eq == std::string::npos || eq == 0)
      return fail(label, "header line " + std::to_string(line_no) + ": \"" + line +
                             "\" is not KEY=VALUE");
    fields[line.substr(0, eq)] = {line.substr(eq + 1), line_no};
  }
  auto where = [&](const std::string& key) {
    return "header line " + std::to_string(fields[key].second) + ": " + key + "=" +
           fields[key].first;
  };
  auto get_int = [&](const std::string& key, long lo, long hi, long dflt, bool required,
                     long& out, std::string& err) {
    auto it = fields.find(key);
    if (it == fields.end()) {
      if (required) err = "header has no " + key + " field";
      out = dflt;
      return err.empty();
    }
    if (!parse_int(it->second.first, out) || out < lo || out > hi)
      err = where(key) + ": " + key + " must be a whole number from " + std::to_string(lo) +
            " to " + std::to_string(hi);
    return err.empty();
  };

  std::string err;
  long nx, ny, nz, vdim;
  if (!get_int("XDIM", 1, 1 << 16, 0, true, nx, err) ||
      !get_int("YDIM", 1, 1 << 16, 0, true, ny, err) ||
      !get_int("ZDIM", 1, 1 << 16, 0, true, nz, err) ||
      !get_int("VDIM", 1, 1 << 16, 1, false, vdim, err))
    return fail(label, err);
  if (vdim != 1) return fail(label, where("VDIM") + ": only scalar volumes (VDIM=1) are read");

  if (!fields.count("TYPE")) return fail(label, "header has no TYPE field");
  const std::string type = fields["TYPE"].first;
  enum { kFloat, kUnsigned, kSigned } kind;
  if (type == "float")
    kind = kFloat;
  else if (type == "unsigned fixed")
    kind = kUnsigned;
  else if (type == "signed fixed")
    kind = kSigned;
  else
    return fail(label, where("TYPE") + ": TYPE must be float, unsigned fixed or signed fixed");

  if (!fields.count("PIXSIZE")) return fail(label, "header has no PIXSIZE field");
  const std::string pixsize = fields["PIXSIZE"].first;
  int bits = 0;
  for (int b : {8, 16, 32, 64})
    if (pixsize == std::to_string(b) + " bits") bits = b;
  if (kind == kFloat && bits != 32 && bits != 64)
    return fail(label, where("PIXSIZE") + ": a float volume needs PIXSIZE=32 bits or 64 bits");
  if (kind != kFloat && bits != 8 && bits != 16)
    return fail(label, where("PIXSIZE") + ": a fixed-point volume needs PIXSIZE=8 bits or 16 bits");
  const int nbytes = bits / 8;

  bool big = false;
  if (fields.count("CPU")) {
    const std::string cpu = fields["CPU"].first;
    if (cpu == "decm" || cpu == "alpha" || cpu == "pc")
      big = false;
    else if (cpu == "sun" || cpu == "sgi")
      big = true;
    else
      return fail(label, where("CPU") + ": CPU must be decm, alpha or pc (little endian) or "
                                        "sun or sgi (big endian)");
  } else if (nbytes > 1) {
    return fail(label, "header has no CPU field (the byte order of " + pixsize + " voxels)");
  }

  Volume v;
  v.nx = int(nx);
  v.ny = int(ny);
  v.nz = int(nz);
  for (auto [key, out] : {std::pair<const char*, double*>{"VX", &v.vx}, {"VY", &v.vy},
                          {"VZ", &v.vz}}) {
    if (!fields.count(key)) continue;
    if (!parse_real(fields[key].first, *out) || *out <= 0)
      return fail(label, where(key) + ": " + key + " must be a positive number");
  }

  const std::size_t count = std::size_t(nx) * std::size_t(ny) * std::size_t(nz);
  const std::size_t need = count * std::size_t(nbytes);
  const std::size_t have = bytes.size() - header_size;
  if (have != need)
    return fail(label, "data is " + std::to_string(have) + " bytes after the header, but " +
                           std::to_string(nx) + "x" + std::to_string(ny) + "x" +
                           std::to_string(nz) + " voxels of " + pixsize + " need " +
                           std::to_string(need) + (have < need ? " (truncated)" : ""));

  v.values.resize(count);
  const auto* p = reinterpret_cast<const unsigned char*>(bytes.data()) + header_size;
  for (std::size_t i = 0; i < count; ++i, p += nbytes) {
    const std::uint64_t u = load(p, nbytes, big);
    float f = 0;
    if (kind == kFloat && nbytes == 4) {
      const std::uint32_t u32 = std::uint32_t(u);
      std::memcpy(&f, &u32, 4);
    } else if (kind == kFloat) {
      double d;
      std::memcpy(&d, &u, 8);
      f = float(d);
    } else if (kind == kUnsigned) {
      f = float(u);
    } else {
      const std::int64_t s = nbytes == 1 ? std::int64_t(std::int8_t(u)) : std::int64_t(std::int16_t(u));
      f = float(s);
    }
    v.values[i] = f;
  }
  VolumeResult r;
  r.ok = true;
  r.volume = std::move(v);
  return r;
}

VolumeResult read_inr_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return fail(path, "cannot open (" + std::string(std::strerror(errno)) + ")");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) return fail(path, "read error");
  return parse_inr(ss.str(), path);
}

const char* face_dir_suffix(int dir) {
  static const char* const names[6] = {"XNeg", "XPos", "YNeg", "YPos", "ZNeg", "ZPos"};
  return names[dir];
}

VoxelMesh cuberille(const Volume& v, double iso, bool voxel_size) {
  VoxelMesh out;
  const double s[3] = {voxel_size ? v.vx : 1.0, voxel_size ? v.vy : 1.0,
                       voxel_size ? v.vz : 1.0};
  auto solid = [&](int i, int j, int k) {
    if (i < 0 || j < 0 || k < 0 || i >= v.nx || j >= v.ny || k >= v.nz) return false;
    return double(v.at(i, j, k)) >= iso;  // NaN compares false: empty
  };
  const std::size_t cx = std::size_t(v.nx) + 1, cy = std::size_t(v.ny) + 1;
  std::vector<std::uint32_t> corner_id(cx * cy * (std::size_t(v.nz) + 1),
                                       std::numeric_limits<std::uint32_t>::max());
  auto corner = [&](const int c[3]) {
    std::uint32_t& id = corner_id[(std::size_t(c[2]) * cy + c[1]) * cx + c[0]];
    if (id == std::numeric_limits<std::uint32_t>::max()) {
      id = std::uint32_t(out.mesh.points.size());
      out.mesh.points.push_back({c[0] * s[0], c[1] * s[1], c[2] * s[2]});
    }
    return id;
  };
  for (int k = 0; k < v.nz; ++k)
    for (int j = 0; j < v.ny; ++j)
      for (int i = 0; i < v.nx; ++i) {
        if (!solid(i, j, k)) continue;
        ++out.solid;
        const int p[3] = {i, j, k};
        for (int a = 0; a < 3; ++a)
          for (int side = 0; side < 2; ++side) {  // 0: towards -a, 1: towards +a
            int q[3] = {i, j, k};
            q[a] += side ? 1 : -1;
            if (solid(q[0], q[1], q[2])) continue;
            // Corners of the face: base on the face's plane, then along u and v, where
            // e_u x e_v = e_a (u, v cyclic after a); the -a face runs the other way round.
            const int u = (a + 1) % 3, w = (a + 2) % 3;
            int c0[3] = {p[0], p[1], p[2]};
            c0[a] += side;
            int cu[3] = {c0[0], c0[1], c0[2]}, cv[3] = {c0[0], c0[1], c0[2]},
                cuv[3] = {c0[0], c0[1], c0[2]};
            cu[u] += 1;
            cv[w] += 1;
            cuv[u] += 1;
            cuv[w] += 1;
            const std::uint32_t A = corner(c0), U = corner(cu), UV = corner(cuv), V = corner(cv);
            const std::uint8_t d = std::uint8_t(2 * a + side);
            if (side) {
              out.mesh.tris.push_back({A, U, UV});
              out.mesh.tris.push_back({A, UV, V});
            } else {
              out.mesh.tris.push_back({A, V, UV});
              out.mesh.tris.push_back({A, UV, U});
            }
            out.dir.push_back(d);
            out.dir.push_back(d);
          }
      }
  return out;
}

void write_voxel_include(std::ostream& os, const std::string& ident, const VoxelMesh& m,
                         const Volume& v, double iso, bool voxel_size,
                         const std::string& source_label) {
  os << "// " << ident << ": generated by qmap-mesh --volume from " << source_label << "\n"
     << "// " << v.nx << "x" << v.ny << "x" << v.nz << " voxels, " << m.solid
     << " at or above iso " << pov_number(iso) << "; " << m.mesh.points.size() << " vertices, "
     << m.mesh.tris.size() << " triangles (" << m.mesh.tris.size() / 2 << " voxel faces)\n"
     << "// Units: voxel (i, j, k) is the box [i, i+1) x [j, j+1) x [k, k+1)";
  if (voxel_size)
    os << " scaled by its size <" << pov_number(v.vx) << "," << pov_number(v.vy) << ","
       << pov_number(v.vz) << "> (VX, VY, VZ)";
  os << ".\n"
     << "// " << ident << "_XNeg ... " << ident << "_ZPos hold the faces whose outward normal is\n"
     << "// -x ... +z: a texture moved half a voxel along that normal samples the voxel's inside,\n"
     << "// so a pattern that is constant per voxel colours each face by its own voxel.\n"
     << "// " << ident << " is their union (a closed surface).\n\n";
  os << "#declare " << ident << "_Size = <" << pov_number(v.nx * (voxel_size ? v.vx : 1)) << ","
     << pov_number(v.ny * (voxel_size ? v.vy : 1)) << ","
     << pov_number(v.nz * (voxel_size ? v.vz : 1)) << ">;\n";
  os << "#declare " << ident << "_Dims = <" << v.nx << "," << v.ny << "," << v.nz << ">;\n";
  for (int d = 0; d < 6; ++d) {
    std::vector<std::uint32_t> local(m.mesh.points.size(), std::numeric_limits<std::uint32_t>::max());
    TriMesh part;
    for (std::size_t t = 0; t < m.mesh.tris.size(); ++t) {
      if (m.dir[t] != d) continue;
      Tri nt;
      for (int c = 0; c < 3; ++c) {
        std::uint32_t& id = local[m.mesh.tris[t][c]];
        if (id == std::numeric_limits<std::uint32_t>::max()) {
          id = std::uint32_t(part.points.size());
          part.points.push_back(m.mesh.points[m.mesh.tris[t][c]]);
        }
        nt[c] = id;
      }
      part.tris.push_back(nt);
    }
    os << "\n";
    write_flat_mesh2(os, ident + "_" + face_dir_suffix(d), part);
  }
  os << "\n#declare " << ident << " = union {\n";
  for (int d = 0; d < 6; ++d) os << "  object { " << ident << "_" << face_dir_suffix(d) << " }\n";
  os << "}\n";
}

}  // namespace qmesh
