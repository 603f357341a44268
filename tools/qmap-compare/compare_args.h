// Command line of qmap-compare (pure parsing, no I/O).
#pragma once

#include <string>
#include <vector>

#include "common/args.h"
#include "image_stats.h"
#include "tone_curve.h"

namespace qcmp {

// Exit statuses.
constexpr int kExitSame = 0;       // agree within the threshold
constexpr int kExitDifferent = 1;  // differ beyond it
constexpr int kExitTrouble = 2;    // bad usage, unreadable input, size mismatch, write failure
static_assert(kExitTrouble == qmap::tool::kExitUsage, "a bad command line is trouble");

struct CompareOptions {
  std::string reference, test;
  std::string diff, tone, plot;  // empty: not written
  bool have_threshold = false;
  double threshold = 0;          // 0 unless --fail is given: exact comparison
  double diff_gain = 1;
  int bins = kDefaultBins;
  double ink_threshold = kDefaultInkThreshold;
  bool have_region = false;
  Region region;                 // checked against the image size once it is read
  bool have_lowfreq = false;
  double lowfreq_cutoff = 0;     // cycles per pixel, 0 < cutoff <= 0.5
  bool help = false;
};

using CompareParse = qmap::tool::Parsed<CompareOptions>;

CompareParse parse_compare_args(const std::vector<std::string>& args);  // without argv[0]

const char* compare_usage();

}  // namespace qcmp
