#include "video_args.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace qvid {

namespace {

bool parse_double(const std::string& text, double& value) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (errno != 0 || end != text.c_str() + text.size() || !std::isfinite(v)) return false;
  value = v;
  return true;
}

bool parse_whole(const std::string& text, long lo, long hi, int& value) {
  if (text.empty() || text.size() > 9) return false;
  for (char c : text)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  const long v = std::strtol(text.c_str(), nullptr, 10);
  if (v < lo || v > hi) return false;
  value = static_cast<int>(v);
  return true;
}

bool is_identifier(const std::string& s) {
  if (s.empty() || s.size() > 40) return false;
  if (!(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

}  // namespace

bool parse_size(const std::string& text, int& width, int& height) {
  const auto x = text.find_first_of("xX");
  if (x == std::string::npos) return false;
  int w = 0, h = 0;
  if (!parse_whole(text.substr(0, x), 0, kMaxSize, w) ||
      !parse_whole(text.substr(x + 1), 0, kMaxSize, h) || (w == 0 && h == 0))
    return false;
  width = w;
  height = h;
  return true;
}

std::string normalize_style(const std::string& text) {
  if (!is_identifier(text)) return "";
  if (text.rfind("QMap_F_", 0) == 0) return text;
  return "QMap_F_" + text;
}

VideoParse parse_video_args(const std::vector<std::string>& args) {
  VideoParse r;
  VideoOptions& o = r.options;
  auto fail = [&r](const std::string& msg) {
    r.ok = false;
    r.error = msg;
    return r;
  };
  bool have_style = false;
  for (size_t i = 0; i < args.size(); ++i) {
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
      if (!value(v) || v.empty()) return fail(a + " needs an output directory");
      o.outdir = v;
    } else if (a == "--style") {
      if (!value(v)) return fail("--style needs a style name, e.g. QMap_F_Cross_Hatch");
      o.style = normalize_style(v);
      if (o.style.empty()) return fail("--style: '" + v + "' is not a style identifier");
      have_style = true;
    } else if (a == "--size") {
      if (!value(v) || !parse_size(v, o.width, o.height))
        return fail("--size needs WxH, whole numbers up to 16384, one of them may be 0 "
                    "(keep the aspect ratio), got '" + v + "'");
    } else if (a == "--time-scale") {
      if (!value(v) || !parse_double(v, o.time_scale) || o.time_scale < 0)
        return fail("--time-scale needs a number >= 0, got '" + v + "'");
    } else if (a == "--mark-scale") {
      if (!value(v) || !parse_double(v, o.mark_scale) || o.mark_scale <= 0)
        return fail("--mark-scale needs a number > 0 (pixels per style unit), got '" + v + "'");
    } else if (a == "--fps") {
      if (!value(v) || !parse_double(v, o.fps) || o.fps <= 0 || o.fps > 1000)
        return fail("--fps needs a number in (0, 1000], got '" + v + "'");
    } else if (a == "--threads") {
      if (!value(v) || !parse_whole(v, 1, 512, o.threads))
        return fail("--threads needs a whole number in 1..512, got '" + v + "'");
    } else if (a == "--video") {
      if (!value(v) || v.empty()) return fail("--video needs an output clip, e.g. out.mp4");
      o.video = v;
    } else if (a == "--force") {
      o.force = true;
    } else if (a == "--antialias") {
      o.antialias = true;
    } else if (a == "--keep-temp") {
      o.keep_temp = true;
    } else if (a == "-q" || a == "--quiet") {
      o.quiet = true;
    } else if (a == "--") {
      for (++i; i < args.size(); ++i) o.inputs.push_back(args[i]);
    } else if (a.size() > 1 && a[0] == '-') {
      return fail("unknown option '" + a + "'");
    } else {
      o.inputs.push_back(a);
    }
  }
  if (o.inputs.empty()) return fail("no INPUT given");
  if (o.outdir.empty()) return fail("no output directory given (-o OUTDIR)");
  if (!have_style) return fail("no style given (--style QMap_F_<Name>)");
  r.ok = true;
  return r;
}

const char* video_usage() {
  return "usage: qmap-video INPUT... -o OUTDIR --style QMap_F_<Name> [--size WxH]\n"
         "                  [--time-scale S] [--mark-scale P] [--force] [--video FILE.mp4]\n"
         "                  [--fps R] [--antialias] [--threads N] [--keep-temp] [--quiet]\n"
         "  INPUT          an image or an ordered sequence of images (any format OpenImageIO\n"
         "                 reads; every subimage of a multi-image file is a frame), or, with\n"
         "                 ffmpeg installed, one video clip\n"
         "  -o OUTDIR      writes OUTDIR/frame_0001.png, frame_0002.png, ...\n"
         "  --style NAME   a style of qmap_styles.inc, e.g. QMap_F_Cross_Hatch\n"
         "  --size WxH     output size (default: the first frame's; 0 keeps the aspect)\n"
         "  --time-scale S Q-map z of frame f is f*S pixels [0: marks depend on x, y only]\n"
         "  --mark-scale P pixels per unit of the style [100]\n"
         "  --force        overwrite existing output files\n"
         "  --video FILE   also assemble the frames into a clip (needs ffmpeg)\n"
         "  --fps R        frame rate of that clip [the input clip's, else 25]\n"
         "  --antialias    render with anti-aliasing (+A0.1 +AM2 +R2)\n"
         "  --threads N    povray-qmap render threads [POV-Ray's default]\n"
         "  --keep-temp    keep the converted inputs and scene files (OUTDIR/.qmap-video-*)\n"
         "  --quiet        no progress lines\n"
         "povray-qmap is taken from $QMAP_POVRAY, else from the directory of qmap-video;\n"
         "qmap_styles.inc from $QMAP_INCLUDE_DIR, else from the project's include_files.\n";
}

}  // namespace qvid
