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
  using Value = const std::string&;
  qmap::tool::ArgParser p;
  auto non_empty = [](std::string& target) {
    return [&target](Value v) {
      target = v;
      return !v.empty();
    };
  };
  // The messages quote the value rejected, also an absent one: "--fps needs ..., got ''".
  auto quoting = [&p](const char* name, const std::string& needs,
                      qmap::tool::ArgParser::Accept accept) {
    p.checked_option({name}, needs + ", got ''", [=](Value v) {
      return accept(v) ? std::string() : name + (" needs " + needs) + ", got '" + v + "'";
    });
  };
  p.option({"-o", "--output"}, "an output directory", non_empty(o.outdir));
  bool have_style = false;
  p.checked_option({"--style"}, "a style name, e.g. QMap_F_Cross_Hatch", [&](Value v) {
    o.style = normalize_style(v);
    have_style = !o.style.empty();
    return have_style ? std::string() : "--style: '" + v + "' is not a style identifier";
  });
  quoting("--size", "WxH, whole numbers up to 16384, one of them may be 0 (keep the aspect ratio)",
          [&o](Value v) { return parse_size(v, o.width, o.height); });
  quoting("--time-scale", "a number >= 0",
          [&o](Value v) { return parse_double(v, o.time_scale) && o.time_scale >= 0; });
  quoting("--mark-scale", "a number > 0 (pixels per style unit)",
          [&o](Value v) { return parse_double(v, o.mark_scale) && o.mark_scale > 0; });
  quoting("--fps", "a number in (0, 1000]",
          [&o](Value v) { return parse_double(v, o.fps) && o.fps > 0 && o.fps <= 1000; });
  quoting("--threads", "a whole number in 1..512",
          [&o](Value v) { return parse_whole(v, 1, 512, o.threads); });
  p.option({"--video"}, "an output clip, e.g. out.mp4", non_empty(o.video));
  p.flag({"--force"}, o.force);
  p.flag({"--antialias"}, o.antialias);
  p.flag({"--keep-temp"}, o.keep_temp);
  p.flag({"-q", "--quiet"}, o.quiet);
  p.positional([&o](Value a) {
    o.inputs.push_back(a);
    return std::string();
  });
  p.quote_unknown_options().double_dash_ends_options();
  if (!r.take(p.parse(args))) return r;
  if (o.inputs.empty()) return r.fail("no INPUT given");
  if (o.outdir.empty()) return r.fail("no output directory given (-o OUTDIR)");
  if (!have_style) return r.fail("no style given (--style QMap_F_<Name>)");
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
         "  --version      the project's version\n"
         "povray-qmap is taken from $QMAP_POVRAY, else from the directory of qmap-video, else\n"
         "from $PATH; qmap_styles.inc from $QMAP_INCLUDE_DIR, else from\n"
         "../share/povray-qmap/include beside qmap-video, else from the project's include_files.\n";
}

}  // namespace qvid
