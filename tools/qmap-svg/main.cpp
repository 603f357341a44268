// qmap-svg: povray-qmap's AOV layers (OpenEXR) to an SVG drawing for a pen plotter.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "aov.h"
#include "convert.h"
#include "svg_args.h"

namespace {

using namespace qsvg;

// Writes `content` beside `path` and moves it there: replacing an existing file only when
// `force`, and never leaving a partial file or a temporary one behind.
bool write_output(const std::string& path, const std::string& content, bool force,
                  std::string& error) {
  const auto slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "" : path.substr(0, slash + 1);
  const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  if (base.empty()) {
    error = path + ": the output names a directory";
    return false;
  }
  std::string tmpl = dir + "." + base + ".tmp-XXXXXX";
  std::vector<char> name(tmpl.begin(), tmpl.end());
  name.push_back('\0');
  const int fd = mkstemp(name.data());
  if (fd < 0) {
    error = path + ": cannot create a file in " + (dir.empty() ? "." : dir) + " (" +
            std::strerror(errno) + ")";
    return false;
  }
  const std::string tmp(name.data());
  const mode_t mask = umask(0);
  umask(mask);
  fchmod(fd, 0666 & ~mask);
  const char* p = content.data();
  std::size_t left = content.size();
  bool ok = true;
  while (left > 0) {
    const ssize_t n = write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      ok = false;
      break;
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (close(fd) != 0) ok = false;
  if (!ok) {
    error = path + ": cannot write (" + std::strerror(errno) + ")";
    unlink(tmp.c_str());
    return false;
  }
  if (force) {
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
      error = path + ": cannot write (" + std::strerror(errno) + ")";
      unlink(tmp.c_str());
      return false;
    }
    return true;
  }
  // link() fails on an existing name: a file that appeared meanwhile is not replaced either
  if (link(tmp.c_str(), path.c_str()) != 0) {
    const int e = errno;
    unlink(tmp.c_str());
    error = e == EEXIST ? path + ": already exists (use --force to replace it)"
                        : path + ": cannot write (" + std::strerror(e) + ")";
    return false;
  }
  unlink(tmp.c_str());
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  const SvgParse args = parse_svg_args(qmap::tool::arguments(argc, argv));
  if (const auto status = qmap::tool::usage_exit("qmap-svg", args, svg_usage())) return *status;
  const SvgOptions& o = args.options;

  struct stat st;
  if (stat(o.output.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) {
    std::cerr << "qmap-svg: " << o.output << ": is a directory (-o names the SVG file)\n";
    return kExitTrouble;
  }
  if (!o.force && stat(o.output.c_str(), &st) == 0) {  // before any work
    std::cerr << "qmap-svg: " << o.output << ": already exists (use --force to replace it)\n";
    return kExitTrouble;
  }
  const auto t0 = std::chrono::steady_clock::now();
  Aov aov;
  std::string error;
  if (!read_aov(o.input, aov, error, &used_channels())) {
    std::cerr << "qmap-svg: " << error << "\n";
    return kExitTrouble;
  }
  const double read_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const Conversion c = convert(aov, o);
  if (!c.ok) {
    std::cerr << "qmap-svg: " << o.input << ": " << c.error << "\n";
    return kExitTrouble;
  }
  if (!write_output(o.output, c.svg, o.force, error)) {
    std::cerr << "qmap-svg: " << error << "\n";
    return kExitTrouble;
  }
  std::size_t strokes = 0;
  for (const Pen& p : c.pens) strokes += p.strokes;
  std::printf("qmap-svg: %s -> %s: %dx%d px on %s %s (%gx%g mm, %.4f mm per pixel), %zu layers, %zu strokes\n",
              o.input.c_str(), o.output.c_str(), aov.width, aov.height, o.paper.name.c_str(),
              c.placement.landscape ? "landscape" : "portrait", c.placement.sheet_w,
              c.placement.sheet_h, c.placement.scale, c.pens.size(), strokes);
  if (o.stats) {
    std::printf("%s", stats_text(c, o).c_str());
    std::printf("time: read %.3f s, total %.3f s\n", read_s,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return kExitOk;
}
