// The AOV layers qmap-svg reads: a single-part OpenEXR of float channels written by
// povray-qmap beside its image (R,G,B,A; ink; line.profile, line.inner, line.boundary; id;
// d1..d3, gap1..gap3, width1..width3; ...). Held as one float plane per channel, row 0 at
// the top, pixel (x, y) at index y * width + x.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace qsvg {

struct Aov {
  int width = 0, height = 0;
  std::map<std::string, std::vector<float>> channels;

  bool has(const std::string& name) const { return channels.count(name) != 0; }
  // The plane of `name`; it must exist (see check_layers).
  const std::vector<float>& at(const std::string& name) const { return channels.at(name); }
  std::vector<float>& add(const std::string& name);  // a plane of zeros, or the existing one
  std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * width + x; }
};

// Reads the channels of `path` as float: every one, or those named in `only` that it has.
// On failure `error` is "PATH: cannot read ..."
bool read_aov(const std::string& path, Aov& aov, std::string& error,
              const std::vector<std::string>* only = nullptr);
// The channels qmap-svg uses (R, G, B, A, I, ink, qmap1.ink, id, dN, gapN, widthN and the
// three line layers).
const std::vector<std::string>& used_channels();
// Writes `aov` as a float OpenEXR (the tests' and the benchmark's synthetic inputs).
bool write_aov(const std::string& path, const Aov& aov, std::string& error);

// The number of slab sets with a layer: 3 when d1, d2 and d3 exist, 0 when d1 does not.
int slab_sets(const Aov& aov);

// What qmap-svg needs, checked before any work. Empty when all is well, else one message
// naming the layer, e.g. "no 'gap2' layer (needed with 'd2': ...)" or "layer 'ink' is
// malformed: 3.5 at pixel (10, 4) is outside 0..1".
struct Needs {
  bool hatching = true;  // ink, d1 (and gapN, widthN for each dN present)
  bool lines = true;     // line.profile, line.inner, line.boundary
};
std::string check_layers(const Aov& aov, const Needs& needs);

}  // namespace qsvg
