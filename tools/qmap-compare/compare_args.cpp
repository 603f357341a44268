#include "compare_args.h"

#include <cstdlib>

#include "image_stats.h"

namespace qcmp {

using qmap::tool::ArgParser;
using qmap::tool::store;
using Value = const std::string&;  // of an option

const char* compare_usage() {
  return "usage: qmap-compare REFERENCE TEST [--diff FILE] [--tone FILE.csv] [--plot FILE.png]\n"
         "                    [--fail THRESHOLD] [--bins N] [--ink-threshold L] [--diff-gain G]\n"
         "                    [--region X0,Y0,X1,Y1] [--lowfreq CUTOFF]\n"
         "  --diff FILE        write |REFERENCE - TEST| (times --diff-gain, default 1)\n"
         "  --tone FILE.csv    tone curve: per bin of reference intensity (max R,G,B), the\n"
         "                     pixel count, mean test luminance (Rec. 709) and ink coverage\n"
         "  --plot FILE.png    the tone curve drawn with labelled axes\n"
         "  --fail THRESHOLD   allowed max abs difference, e.g. 0.01 or 2/255 (default: exact)\n"
         "  --bins N           tone curve bins over [0,1] (default 16)\n"
         "  --ink-threshold L  a test pixel is ink when its luminance < L (default 0.5)\n"
         "  --region X0,Y0,X1,Y1  compare only the pixels x0 <= x < x1, y0 <= y < y1\n"
         "                     (row 0 at the top); every statistic and output is of it\n"
         "  --lowfreq CUTOFF   moire: low-frequency luminance power the test has and the\n"
         "                     reference lacks, 0 < |f| <= CUTOFF cycles/pixel (<= 0.5)\n"
         "exit status: 0 same within THRESHOLD, 1 different, 2 unreadable input, mismatched\n"
         "sizes, bad usage or an output that cannot be written\n";
}

CompareParse parse_compare_args(const std::vector<std::string>& args) {
  CompareParse r;
  CompareOptions& o = r.options;
  ArgParser p;
  p.option({"--diff"}, "a file name", store(o.diff));
  p.option({"--tone"}, "a file name", store(o.tone));
  p.option({"--plot"}, "a file name", store(o.plot));
  p.option({"--fail"}, "a threshold >= 0, e.g. 0.01 or 2/255",
           [&o](Value v) { return o.have_threshold = parse_threshold(v, o.threshold); });
  p.option({"--diff-gain"}, "a positive number",
           [&o](Value v) { return parse_threshold(v, o.diff_gain) && o.diff_gain > 0; });
  p.option({"--ink-threshold"}, "a luminance >= 0",
           [&o](Value v) { return parse_threshold(v, o.ink_threshold); });
  p.option({"--region"}, "X0,Y0,X1,Y1: four whole numbers, e.g. 0,0,64,32",
           [&o](Value v) { return o.have_region = parse_region(v, o.region); });
  p.checked_option({"--lowfreq"}, "a cutoff in cycles per pixel", [&o](Value v) {
    char* end = nullptr;
    o.lowfreq_cutoff = std::strtod(v.c_str(), &end);
    if (v.empty() || *end != '\0' || !(o.lowfreq_cutoff > 0 && o.lowfreq_cutoff <= 0.5))
      return "--lowfreq needs a cutoff in cycles per pixel, 0 < CUTOFF <= 0.5 (got " + v + ")";
    o.have_lowfreq = true;
    return std::string();
  });
  p.checked_option({"--bins"}, "a number", [&o](Value v) {
    char* end = nullptr;
    const long n = std::strtol(v.c_str(), &end, 10);
    if (v.empty() || *end != '\0' || n < 1 || n > 4096)
      return std::string("--bins needs a whole number from 1 to 4096");
    o.bins = static_cast<int>(n);
    return std::string();
  });
  std::vector<std::string> images;
  p.positional([&images](Value a) {
    images.push_back(a);
    return std::string();
  });
  if (!r.take(p.parse(args))) return r;
  if (images.size() != 2)
    return r.fail("expected two images, REFERENCE and TEST (got " + std::to_string(images.size()) +
                  ")");
  o.reference = images[0];
  o.test = images[1];
  return r;
}

}  // namespace qcmp
