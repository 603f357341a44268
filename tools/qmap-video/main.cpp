// qmap-video: a picture, an image sequence or a clip, Q-mapped frame by frame with
// povray-qmap (include_files/qmap_image.inc's QMap_Image_Frame) into OUTDIR/frame_NNNN.png and,
// with ffmpeg, a clip. Frame f's pixel (x, y) is the Q-map point (x, y, f * time scale).
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "common/process.h"
#include "common/text_file.h"
#include "frame_plan.h"
#include "video_args.h"

#ifndef QMAP_VIDEO_INCLUDE_DIR
#define QMAP_VIDEO_INCLUDE_DIR ""
#endif

namespace fs = std::filesystem;
using namespace qvid;
using qmap::tool::find_on_path;
using qmap::tool::self_directory;

namespace {

struct Failure {
  int status;
  std::string message;
};

[[noreturn]] void fail(const std::string& message, int status = kExitFailed) {
  throw Failure{status, message};
}

// One input frame: a file and the subimage in it.
struct Frame {
  std::string path;
  int subimage = 0;
  int width = 0, height = 0;
  std::string label;  // for progress lines and messages
};

// Removes the temporary directory on every way out, unless asked to keep it.
struct TempDir {
  fs::path path;
  bool keep = false;
  ~TempDir() {
    if (path.empty()) return;
    if (keep) {
      std::cerr << "qmap-video: kept the temporary files in " << path.string() << "\n";
      return;
    }
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

using qmap::tool::read_text;

void write_text(const fs::path& p, const std::string& text) {
  std::string error;
  if (!qmap::tool::write_file(p, text, error)) fail(error);
}

// Runs argv in `cwd` (empty: here) with stdout and stderr appended to `log`. Returns the exit
// status, 128 + the signal that ended it, or -1 when it could not start (`error` says why).
int run_logged(const std::vector<std::string>& argv, const fs::path& cwd, const fs::path& log,
               std::string& error, std::function<void()> poll = {}) {
  qmap::tool::RunOptions options;
  options.cwd = cwd;
  options.stdout_file = options.stderr_file = log;
  options.append = true;
  options.poll = std::move(poll);
  const qmap::tool::RunResult r = qmap::tool::run_program(argv, options);
  error = r.error;
  return r.status_code();
}

std::string oiio_error(const std::string& fallback) {
  std::string e = OIIO::geterror();
  while (!e.empty() && (e.back() == '\n' || e.back() == ' ')) e.pop_back();
  return e.empty() ? fallback : e;
}

OIIO::ImageSpec read_config() {
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);  // colours as stored, not premultiplied
  return config;
}

// Opens `path` with OIIO and appends one Frame per subimage.
void probe_image(const std::string& path, std::vector<Frame>& frames) {
  const OIIO::ImageSpec config = read_config();
  auto in = OIIO::ImageInput::open(path, &config);
  if (!in) fail(path + ": cannot read image (" + oiio_error("unknown format") + ")");
  int n = 0;
  while (in->seek_subimage(n, 0)) {
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.width < 1 || spec.height < 1) fail(path + ": image has no pixels");
    Frame f;
    f.path = path;
    f.subimage = n;
    f.width = spec.width;
    f.height = spec.height;
    f.label = n == 0 ? path : path + " [subimage " + std::to_string(n) + "]";
    frames.push_back(f);
    ++n;
  }
  if (n == 0) fail(path + ": cannot read image (no subimage)");
  // A single-image file is one frame; label subimage 0 plainly also for multi-image files.
  in->close();
}

// Converts one frame to an 8-bit RGB (or grey) PNG for POV-Ray: alpha dropped, linear float
// sources (EXR, HDR) encoded to sRGB. Always 8 bits: povray-qmap (3.7.0.10) reads the 16-bit
// PNGs OIIO writes with a different gamma than the 8-bit ones, ignoring `gamma 1.0`, and the
// marks are binary anyway.
void convert_frame(const Frame& f, const fs::path& out) {
  const OIIO::ImageSpec config = read_config();
  OIIO::ImageBuf src(f.path, f.subimage, 0, nullptr, &config);
  if (!src.read(f.subimage, 0, true, OIIO::TypeDesc::FLOAT))
    fail(f.label + ": cannot read image (" + src.geterror() + ")");
  const OIIO::ImageSpec& spec = src.spec();
  const int keep = spec.nchannels >= 3 ? 3 : 1;
  OIIO::ImageBuf img = OIIO::ImageBufAlgo::channels(src, keep, {});
  if (img.has_error()) fail(f.label + ": cannot convert image (" + img.geterror() + ")");
  const OIIO::ImageSpec& native = src.nativespec();  // spec() is the float copy's
  const std::string cs = native.get_string_attribute("oiio:ColorSpace");
  if (native.format.is_floating_point() && cs != "sRGB") {
    OIIO::ImageBuf enc = OIIO::ImageBufAlgo::colorconvert(img, "linear", "sRGB");
    if (!enc.has_error()) img = std::move(enc);
  }
  img = OIIO::ImageBufAlgo::clamp(img, 0.0f, 1.0f);
  if (!img.write(out.string(), OIIO::TypeDesc::UINT8))
    fail(out.string() + ": cannot write image (" + img.geterror() + ")");
}

// The last lines of a log, those naming an error first.
std::string log_excerpt(const fs::path& log) {
  std::istringstream in(read_text(log));
  std::vector<std::string> lines, errors;
  std::string line;
  while (std::getline(in, line)) {
    // POV-Ray's progress uses \r; keep the last part of such a line
    const auto cr = line.find_last_of('\r');
    if (cr != std::string::npos) line = line.substr(cr + 1);
    if (line.empty()) continue;
    lines.push_back(line);
    if (line.find("rror") != std::string::npos) errors.push_back(line);
  }
  std::string s;
  const size_t from = lines.size() > 12 ? lines.size() - 12 : 0;
  for (size_t i = from; i < lines.size(); ++i) s += "    " + lines[i] + "\n";
  return s;
}

std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f s", s);
  return buf;
}

double now() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

std::string find_povray() {
  if (const char* env = std::getenv("QMAP_POVRAY"); env && *env) {
    if (::access(env, X_OK) != 0) fail(std::string("$QMAP_POVRAY=") + env + ": not an executable");
    return env;
  }
  const std::string dir = self_directory();
  const std::string p = dir + "/povray-qmap";
  if (!dir.empty() && ::access(p.c_str(), X_OK) == 0) return p;
  const std::string on_path = find_on_path("povray-qmap");
  if (!on_path.empty()) return on_path;
  fail("povray-qmap not found next to qmap-video (" + p + ") nor on $PATH; install it or set "
       "$QMAP_POVRAY to its path");
}

fs::path find_include_dir() {
  std::vector<fs::path> dirs;
  if (const char* env = std::getenv("QMAP_INCLUDE_DIR"); env && *env) {
    dirs.push_back(env);
  } else {
    // an installed tree: <prefix>/bin/qmap-video, <prefix>/share/povray-qmap/include
    if (const std::string self = self_directory(); !self.empty())
      dirs.push_back(fs::path(self) / ".." / "share" / "povray-qmap" / "include");
    if (*QMAP_VIDEO_INCLUDE_DIR) dirs.push_back(QMAP_VIDEO_INCLUDE_DIR);  // the checkout's
  }
  std::string looked;
  for (const fs::path& d : dirs) {
    if (fs::is_regular_file(d / "qmap_styles.inc")) return fs::weakly_canonical(fs::absolute(d));
    looked += (looked.empty() ? "" : ", ") + d.lexically_normal().string();
  }
  fail("qmap_styles.inc not found (looked in " + (looked.empty() ? std::string("nothing") :
       looked) + "); set $QMAP_INCLUDE_DIR to the directory of the project's include files");
}

std::string ffmpeg_or_fail(const std::string& why) {
  std::string p;
  if (const char* env = std::getenv("QMAP_FFMPEG"); env && *env) p = env;
  else p = find_on_path("ffmpeg");
  if (p.empty() || ::access(p.c_str(), X_OK) != 0)
    fail(why + " needs ffmpeg, which is not installed (no 'ffmpeg' on $PATH; "
         "Debian: apt-get install ffmpeg). The frames themselves need no ffmpeg: "
         "give images instead, and leave out --video");
  return p;
}

// Extracts every frame of a clip as PNG into dir; returns their paths in order.
std::vector<std::string> extract_clip(const std::string& ffmpeg, const std::string& clip,
                                      const fs::path& dir, int index, double& fps) {
  const fs::path sub = dir / ("clip" + std::to_string(index));
  fs::create_directories(sub);
  const fs::path log = dir / "ffmpeg.log";
  std::string err;
  const int rc = run_logged({ffmpeg, "-nostdin", "-loglevel", "error", "-i",
                             fs::absolute(clip).string(), "-vsync", "0",
                             (sub / "f_%06d.png").string()},
                            "", log, err);
  if (rc != 0)
    fail(clip + ": ffmpeg could not read the clip" + (err.empty() ? "" : " (" + err + ")") +
         "\n" + log_excerpt(log));
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(sub)) files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  if (files.empty()) fail(clip + ": the clip holds no frames");
  if (fps <= 0) {  // the clip's frame rate, when ffprobe can tell it
    const std::string ffprobe = find_on_path("ffprobe");
    if (!ffprobe.empty()) {
      const fs::path out = dir / "ffprobe.txt";
      if (run_logged({ffprobe, "-v", "error", "-select_streams", "v:0", "-show_entries",
                      "stream=r_frame_rate", "-of", "csv=p=0", fs::absolute(clip).string()},
                     "", out, err) == 0) {
        double num = 0, den = 1;
        if (std::sscanf(read_text(out).c_str(), "%lf/%lf", &num, &den) >= 1 && num > 0 &&
            den > 0)
          fps = num / den;
      }
    }
  }
  return files;
}

int run(const VideoOptions& o) {
  const double t0 = now();
  // 1. Everything that can be checked before any work: tools, style, inputs.
  const std::string povray = find_povray();
  const fs::path include_dir = find_include_dir();
  const std::vector<std::string> styles = parse_style_names(read_text(include_dir / "qmap_styles.inc"));
  if (std::find(styles.begin(), styles.end(), o.style) == styles.end()) {
    std::string list;
    for (const std::string& s : styles) list += (list.empty() ? "" : ", ") + s;
    fail("unknown style '" + o.style + "': " + (include_dir / "qmap_styles.inc").string() +
             " declares " + list,
         kExitUsage);
  }
  bool any_clip = false;
  for (const std::string& in : o.inputs) {
    std::error_code ec;
    const auto st = fs::status(in, ec);
    if (!fs::exists(st)) fail(in + ": no such file");
    if (fs::is_directory(st)) fail(in + ": is a directory, not an image");
    any_clip = any_clip || is_clip_name(in);
  }
  std::string ffmpeg;
  if (!o.video.empty()) ffmpeg = ffmpeg_or_fail("--video " + o.video);
  else if (any_clip) ffmpeg = ffmpeg_or_fail("reading a video clip");

  // 2. The output directory and a temporary directory inside it (same file system, so
  //    finished frames are moved into place by rename).
  const fs::path outdir = o.outdir;
  {
    std::error_code ec;
    if (fs::exists(outdir) && !fs::is_directory(outdir))
      fail(o.outdir + ": exists and is not a directory");
    fs::create_directories(outdir, ec);
    if (ec) fail(o.outdir + ": cannot create directory (" + ec.message() + ")");
  }
  TempDir tmp;
  tmp.keep = o.keep_temp;
  {
    std::string templ = (fs::absolute(outdir) / ".qmap-video-XXXXXX").string();
    if (!::mkdtemp(templ.data())) fail(o.outdir + ": cannot create a temporary directory");
    tmp.path = templ;
  }

  // 3. The frames: every subimage of every image, every frame of every clip.
  double fps = o.fps;
  std::vector<Frame> frames;
  for (size_t i = 0; i < o.inputs.size(); ++i) {
    if (is_clip_name(o.inputs[i])) {
      for (const std::string& f : extract_clip(ffmpeg, o.inputs[i], tmp.path, int(i), fps)) {
        probe_image(f, frames);
        frames.back().label = o.inputs[i] + " [frame " + std::to_string(frames.size()) + "]";
      }
    } else {
      probe_image(o.inputs[i], frames);
    }
  }
  const int count = static_cast<int>(frames.size());
  int width = 0, height = 0;
  resolve_size(o.width, o.height, frames[0].width, frames[0].height, width, height);

  // 4. Never overwrite without --force; check before rendering anything.
  std::vector<fs::path> outputs;
  std::vector<std::string> existing;
  for (int i = 0; i < count; ++i) {
    outputs.push_back(outdir / frame_file_name(i + 1, count));
    if (fs::exists(outputs.back())) existing.push_back(outputs.back().string());
  }
  if (!o.video.empty() && fs::exists(o.video)) existing.push_back(o.video);
  if (!existing.empty() && !o.force)
    fail(existing[0] + ": exists" +
         (existing.size() > 1 ? " (and " + std::to_string(existing.size() - 1) + " more)" : "") +
         "; not overwritten without --force");

  // 5. Convert every frame first, so an unreadable one stops the run before any render.
  for (int i = 0; i < count; ++i) convert_frame(frames[i], tmp.path / input_frame_name(i + 1));

  // 6. Render: one povray-qmap run for the whole clip (an animation, frame f reading
  //    in_<f>.png), as POV-Ray's start-up costs far more than a small frame. Progress is
  //    shown as the frames appear; they are moved into OUTDIR when all are done.
  if (!o.quiet)
    std::cerr << "qmap-video: " << count << (count == 1 ? " frame" : " frames") << ", "
              << width << "x" << height << ", " << o.style << ", time scale " << o.time_scale
              << ", mark scale " << o.mark_scale << "\n";
  write_text(tmp.path / "clip.pov", clip_scene(o.style, o.time_scale, o.mark_scale));
  std::vector<std::string> argv = {povray, "+Iclip.pov", "+Orender_.png",
                                   "+W" + std::to_string(width), "+H" + std::to_string(height),
                                   "-D", "+FN", "-UA", "File_Gamma=1.0",
                                   "+L" + include_dir.string()};
  if (count > 1) argv.insert(argv.end(), {"+KFI1", "+KFF" + std::to_string(count)});
  if (o.antialias) argv.insert(argv.end(), {"+A0.1", "+AM2", "+R2"});
  else argv.push_back("-A");
  if (o.threads > 0) argv.push_back("+WT" + std::to_string(o.threads));
  int done = 0;
  double last = now();
  const auto report = [&]() {
    // a frame is finished when its file exists and POV-Ray has gone on (or ended)
    while (done < count && fs::exists(tmp.path / pov_render_name(done + 1, count)) &&
           (done + 2 > count || fs::exists(tmp.path / pov_render_name(done + 2, count)))) {
      ++done;
      if (!o.quiet)
        std::cerr << "qmap-video: [" << done << "/" << count << "] " << frames[done - 1].label
                  << " (" << seconds(now() - last) << ")\n";
      last = now();
    }
  };
  const fs::path log = tmp.path / "povray.log";
  std::string err;
  const int rc = run_logged(argv, tmp.path, log, err, [&]() {
    if (done + 1 < count) report();
  });
  if (rc != 0) {
    tmp.keep = true;
    int failed = 1;
    while (failed < count && fs::exists(tmp.path / pov_render_name(failed + 1, count))) ++failed;
    fail("povray-qmap " +
         (rc < 0 ? "could not run: " + err : "failed (status " + std::to_string(rc) + ")") +
         " at frame " + std::to_string(failed) + " (" + frames[failed - 1].label +
         "); nothing was written to " + o.outdir + "; the log " + log.string() + " ends:\n" +
         log_excerpt(log));
  }
  report();
  for (int i = 0; i < count; ++i) {
    const fs::path render = tmp.path / pov_render_name(i + 1, count);
    if (!fs::is_regular_file(render)) {
      tmp.keep = true;
      fail("povray-qmap wrote no image for frame " + std::to_string(i + 1) + " (" +
           render.string() + "); its log " + log.string() + " ends:\n" + log_excerpt(log));
    }
  }
  for (int i = 0; i < count; ++i) {
    std::error_code ec;
    fs::rename(tmp.path / pov_render_name(i + 1, count), outputs[i], ec);
    if (ec) fail(outputs[i].string() + ": cannot write (" + ec.message() + ")");
  }
  if (!o.quiet)
    std::cerr << "qmap-video: wrote " << outputs.front().string()
              << (count > 1 ? " .. " + outputs.back().filename().string() : std::string()) << "\n";

  // 7. The clip.
  if (!o.video.empty()) {
    if (fps <= 0) fps = kDefaultFps;
    const std::string pattern = (outdir / frame_file_name(0, count)).string();
    std::string pat = pattern;  // frame_0000.png -> frame_%04d.png
    const auto u = pat.find_last_of('_');
    const int digits = static_cast<int>(pat.size() - u - 1 - 4);
    pat = pat.substr(0, u + 1) + "%0" + std::to_string(digits) + "d.png";
    std::vector<std::string> argv = {ffmpeg, "-nostdin", "-loglevel", "error", "-y",
                                     "-framerate", std::to_string(fps), "-start_number", "1",
                                     "-i", pat, "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2"};
    std::string ext = fs::path(o.video).extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext == ".mp4" || ext == ".mov" || ext == ".mkv" || ext == ".m4v")
      argv.insert(argv.end(), {"-c:v", "libx264", "-pix_fmt", "yuv420p"});
    argv.push_back(o.video);
    const fs::path log = tmp.path / "ffmpeg-out.log";
    std::string err;
    const int rc = run_logged(argv, "", log, err);
    if (rc != 0)
      fail(o.video + ": ffmpeg could not write the clip" + (err.empty() ? "" : " (" + err + ")") +
           "\n" + log_excerpt(log));
    if (!o.quiet) std::cerr << "qmap-video: clip " << o.video << " (" << fps << " fps)\n";
  }
  if (!o.quiet)
    std::cerr << "qmap-video: " << count << (count == 1 ? " frame" : " frames") << " in "
              << o.outdir << " (" << seconds(now() - t0) << ")\n";
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  const VideoParse args = parse_video_args(qmap::tool::arguments(argc, argv));
  if (const auto status = qmap::tool::usage_exit("qmap-video", args, video_usage())) return *status;
  try {
    return run(args.options);
  } catch (const Failure& f) {
    std::cerr << "qmap-video: " << f.message << "\n";
    if (f.status == kExitUsage) std::cerr << "Try 'qmap-video --help'.\n";
    return f.status;
  } catch (const std::exception& e) {
    std::cerr << "qmap-video: " << e.what() << "\n";
    return kExitFailed;
  }
}
