// qmap-svg: povray-qmap's AOV layers (OpenEXR) to an SVG drawing for a pen plotter.
#include <sys/stat.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>

#include "aov.h"
#include "common/atomic_file.h"
#include "convert.h"
#include "svg_args.h"

namespace {

using namespace qsvg;

// The SVG, whole or not at all: replacing an existing file only when `force`.
bool write_output(const std::string& path, const std::string& content, bool force, std::string& error) {
  using Failure = qmap::tool::AtomicWrite::Failure;
  const qmap::tool::AtomicWrite w = qmap::tool::write_file_atomically(path, content, force);
  const std::string why = std::string(" (") + std::strerror(w.error_number) + ")";
  switch (w.failure) {
    case Failure::None: return true;
    case Failure::NamesDirectory: error = path + ": the output names a directory"; break;
    case Failure::Create: error = path + ": cannot create a file in " + w.dir + why; break;
    case Failure::Exists: error = path + ": already exists (use --force to replace it)"; break;
    case Failure::Write:
    case Failure::Move: error = path + ": cannot write" + why; break;
  }
  return false;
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
