// qmap-compare: compares a test image with a reference; optionally writes a
// difference image and the tone curve (CSV and plot).
#include <OpenImageIO/imagebuf.h>

#include <cctype>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "common/text_file.h"
#include "compare_args.h"
#include "image_stats.h"
#include "lowfreq.h"
#include "tone_curve.h"
#include "tone_plot.h"

namespace {

using namespace qcmp;

bool read_image(const std::string& path, OIIO::ImageBuf& buf, std::string& error) {
  buf.reset(path);
  if (!buf.read(0, 0, true, OIIO::TypeDesc::FLOAT)) {
    std::string why = buf.geterror();
    if (why.empty()) why = "unknown error";
    error = path + ": cannot read image (" + why + ")";
    return false;
  }
  return true;
}

bool write_image(const OIIO::ImageBuf& img, const std::string& path, std::string& error) {
  // Float for formats that hold it well (small differences survive), else 8-bit.
  std::string ext = path.substr(path.find_last_of('.') == std::string::npos ? path.size()
                                                                           : path.find_last_of('.'));
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const bool keep_float = ext == ".exr" || ext == ".tif" || ext == ".tiff" || ext == ".hdr" ||
                          ext == ".pfm";
  if (!img.write(path, keep_float ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8)) {
    error = path + ": cannot write image (" + img.geterror() + ")";
    return false;
  }
  return true;
}

std::string num(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  const CompareParse args = parse_compare_args(qmap::tool::arguments(argc, argv));
  if (const auto status = qmap::tool::usage_exit("qmap-compare", args, compare_usage()))
    return *status;
  const CompareOptions& o = args.options;

  OIIO::ImageBuf ref_buf, test_buf;
  std::string error;
  if (!read_image(o.reference, ref_buf, error) || !read_image(o.test, test_buf, error)) {
    std::cerr << "qmap-compare: " << error << "\n";
    return kExitTrouble;
  }
  Rgba ref = to_rgba(ref_buf), test = to_rgba(test_buf);
  if (ref.width != test.width || ref.height != test.height) {
    std::cerr << "qmap-compare: sizes differ: " << o.reference << " is " << ref.width << "x"
              << ref.height << ", " << o.test << " is " << test.width << "x" << test.height << "\n";
    return kExitTrouble;
  }
  std::string where;
  if (o.have_region) {
    const std::string bad = check_region(o.region, ref.width, ref.height);
    if (!bad.empty()) {
      std::cerr << "qmap-compare: " << o.reference << ": " << bad << "\n";
      return kExitTrouble;
    }
    // From here on, the images are the region: every statistic and output is of it.
    ref = crop(ref, o.region);
    test = crop(test, o.region);
    where = ", region " + std::to_string(o.region.x0) + "," + std::to_string(o.region.y0) + "," +
            std::to_string(o.region.x1) + "," + std::to_string(o.region.y1) + " (" +
            std::to_string(ref.width) + "x" + std::to_string(ref.height) + ")";
  }

  const DiffStats st = compare(ref, test, o.threshold);
  std::cout << "qmap-compare: " << o.reference << " vs " << o.test << ": " << ref_buf.spec().width
            << "x" << ref_buf.spec().height << where << ", " << (st.channels == 4 ? "RGBA" : "RGB")
            << " compared\n"
            << "max abs diff:  " << num("%.6g", st.max_abs) << " (" << num("%.1f", st.max_abs * 255)
            << "/255)\n"
            << "mean abs diff: " << num("%.6g", st.mean_abs) << "\n"
            << "RMSE:          " << num("%.6g", st.rmse) << "\n"
            << "PSNR:          " << (st.mse > 0 ? num("%.2f dB", st.psnr) : "inf (identical)") << "\n"
            << "changed:       " << num("%.6f", st.changed_fraction()) << " (" << st.changed
            << " of " << st.pixels << " pixels differ by more than " << num("%.6g", o.threshold)
            << ")\n";
  if (o.have_lowfreq) {
    const LowFreqExcess lf = low_frequency_excess(ref, test, o.lowfreq_cutoff);
    std::cout << "lowfreq:       " << num("%.6g", lf.excess) << " (luminance power per pixel at 0 < |f| <= "
              << num("%g", lf.cutoff) << " cycles/pixel, " << lf.frequencies
              << " frequencies; test " << num("%.6g", lf.test_power) << ", reference "
              << num("%.6g", lf.reference_power) << ")\n";
    if (lf.frequencies == 0)
      std::cerr << "qmap-compare: warning: no DFT frequency of a " << ref.width << "x" << ref.height
                << " image lies in 0 < |f| <= " << num("%g", lf.cutoff)
                << " cycles/pixel; lowfreq is 0 (use a larger region or cutoff)\n";
  }

  bool write_ok = true;
  if (!o.diff.empty()) {
    write_ok &= write_image(diff_image(ref, test, o.diff_gain), o.diff, error);
    if (!write_ok) std::cerr << "qmap-compare: " << error << "\n";
  }
  if (!o.tone.empty() || !o.plot.empty()) {
    const auto curve = tone_curve(ref, test, o.bins, o.ink_threshold);
    if (!o.tone.empty() && !qmap::tool::write_file(o.tone, tone_csv(curve), error)) {
      std::cerr << "qmap-compare: " << error << "\n";
      write_ok = false;
    }
    if (!o.plot.empty()) {
      const Plot plot = plot_tone_curve(curve, o.ink_threshold);
      if (!plot.labelled)
        std::cerr << "qmap-compare: warning: no font for the plot's labels (install "
                     "fonts-dejavu-core for "
                  << kPlotFontPath << "); drew the curves only\n";
      if (!write_image(plot.image, o.plot, error)) {
        std::cerr << "qmap-compare: " << error << "\n";
        write_ok = false;
      }
    }
  }
  if (!write_ok) return kExitTrouble;

  const bool same = st.max_abs <= o.threshold;
  if (same)
    std::cout << (o.have_threshold ? "result: same within threshold " + num("%.6g", o.threshold)
                                   : std::string("result: identical"))
              << "\n";
  else
    std::cout << "result: DIFFERENT (max abs diff " << num("%.6g", st.max_abs)
              << (o.have_threshold ? " > threshold " + num("%.6g", o.threshold)
                                   : std::string(", exact comparison"))
              << ")\n";
  return same ? kExitSame : kExitDifferent;
}
