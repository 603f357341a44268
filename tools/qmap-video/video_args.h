// Command line of qmap-video (pure parsing, no I/O).
#pragma once

#include <string>
#include <vector>

#include "common/args.h"

namespace qvid {

// Exit statuses (as qmap-mesh): 0 success, 1 trouble with an input, an output or a render,
// 2 a bad command line (the usage text follows the message).
constexpr int kExitOk = 0;
constexpr int kExitFailed = 1;
constexpr int kExitUsage = qmap::tool::kExitUsage;

constexpr double kDefaultMarkScale = 100;  // pixels per style unit
constexpr double kDefaultFps = 25;
constexpr int kMaxSize = 16384;

struct VideoOptions {
  std::vector<std::string> inputs;  // images (any OIIO format) or one clip, in order
  std::string outdir;               // -o
  std::string style;                // QMap_F_<Name> (a bare <Name> is completed)
  std::string video;                // --video FILE.mp4: also assemble a clip (ffmpeg)
  int width = 0, height = 0;        // --size WxH; 0: from the first frame (keeping its aspect)
  double time_scale = 0;            // --time-scale S: Q-map z = frame * S (pixels per frame)
  double mark_scale = kDefaultMarkScale;  // --mark-scale P: pixels per style unit
  double fps = 0;                   // --fps R for --video; 0: the clip's, else 25
  int threads = 0;                  // --threads N: povray-qmap +WTN; 0: POV-Ray's default
  bool antialias = false;           // --antialias: +A0.1 +AM2 +R2
  bool force = false;               // --force: overwrite existing outputs
  bool keep_temp = false;           // --keep-temp: keep the converted frames and scenes
  bool quiet = false;               // --quiet: no progress lines
  bool help = false;
};

using VideoParse = qmap::tool::Parsed<VideoOptions>;

VideoParse parse_video_args(const std::vector<std::string>& args);  // without argv[0]

// "WxH" with W, H whole numbers in 0..kMaxSize, not both 0. False on anything else.
bool parse_size(const std::string& text, int& width, int& height);

// The style name completed to its identifier: "Cross_Hatch" -> "QMap_F_Cross_Hatch".
// Empty when the text cannot be an identifier at all.
std::string normalize_style(const std::string& text);

const char* video_usage();

}  // namespace qvid
