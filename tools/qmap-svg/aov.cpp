#include "aov.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

namespace qsvg {

std::vector<float>& Aov::add(const std::string& name) {
  auto& plane = channels[name];
  if (plane.empty()) plane.assign(static_cast<std::size_t>(width) * height, 0.0f);
  return plane;
}

bool read_aov(const std::string& path, Aov& aov, std::string& error,
              const std::vector<std::string>* only) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) {
    std::string why = OIIO::geterror();
    if (why.empty()) why = "unknown error";
    error = path + ": cannot read image (" + why + ")";
    return false;
  }
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.depth > 1) {
    error = path + ": not a 2D image";
    return false;
  }
  aov = Aov();
  aov.width = spec.width;
  aov.height = spec.height;
  const int nch = spec.nchannels;
  // the channels kept, and where each goes
  std::vector<std::vector<float>*> plane(nch, nullptr);
  for (int c = 0; c < nch; ++c) {
    const std::string name = c < static_cast<int>(spec.channelnames.size())
                                 ? spec.channelnames[c]
                                 : "channel" + std::to_string(c);
    if (only && std::find(only->begin(), only->end(), name) == only->end()) continue;
    plane[c] = &aov.add(name);
  }
  // a band of rows at a time: the file's channels interleaved, then each kept one copied out
  const int band = 64;
  const int y0 = spec.y;
  std::vector<float> rows(static_cast<std::size_t>(spec.width) * band * nch);
  for (int y = 0; y < spec.height; y += band) {
    const int n = std::min(band, spec.height - y);
    if (!in->read_scanlines(0, 0, y0 + y, y0 + y + n, 0, 0, nch, OIIO::TypeDesc::FLOAT,
                            rows.data())) {
      error = path + ": cannot read image (" + in->geterror() + ")";
      return false;
    }
    const std::size_t count = static_cast<std::size_t>(spec.width) * n;
    const std::size_t base = static_cast<std::size_t>(y) * spec.width;
    for (int c = 0; c < nch; ++c) {
      if (!plane[c]) continue;
      float* out = plane[c]->data() + base;
      const float* src = rows.data() + c;
      for (std::size_t i = 0; i < count; ++i) out[i] = src[i * nch];
    }
  }
  return true;
}

bool write_aov(const std::string& path, const Aov& aov, std::string& error) {
  std::vector<std::string> names;
  for (const auto& [name, plane] : aov.channels) names.push_back(name);
  const int nch = static_cast<int>(names.size());
  OIIO::ImageSpec spec(aov.width, aov.height, nch, OIIO::TypeDesc::FLOAT);
  spec.channelnames = names;
  spec.alpha_channel = -1;
  spec.z_channel = -1;
  for (int c = 0; c < nch; ++c) {
    if (names[c] == "A") spec.alpha_channel = c;
    if (names[c] == "Z") spec.z_channel = c;
  }
  spec.attribute("compression", "zip");
  const std::size_t n = static_cast<std::size_t>(aov.width) * aov.height;
  std::vector<float> pixels(n * nch);
  for (int c = 0; c < nch; ++c) {
    const auto& plane = aov.channels.at(names[c]);
    for (std::size_t i = 0; i < n; ++i) pixels[i * nch + c] = plane[i];
  }
  auto out = OIIO::ImageOutput::create(path);
  if (!out || !out->open(path, spec) ||
      !out->write_image(OIIO::TypeDesc::FLOAT, pixels.data()) || !out->close()) {
    error = path + ": cannot write image (" + (out ? out->geterror() : OIIO::geterror()) + ")";
    return false;
  }
  return true;
}

const std::vector<std::string>& used_channels() {
  static const std::vector<std::string> names = {
      "R",      "G",      "B",      "A",      "I",      "ink",          "qmap1.ink",
      "id",     "d1",     "d2",     "d3",     "gap1",   "gap2",         "gap3",
      "width1", "width2", "width3", "line.profile", "line.inner", "line.boundary"};
  return names;
}

int slab_sets(const Aov& aov) {
  int n = 0;
  while (n < 3 && aov.has("d" + std::to_string(n + 1))) ++n;
  return n;
}

namespace {

std::string at_pixel(const Aov& aov, std::size_t i) {
  std::ostringstream s;
  s << "pixel (" << i % aov.width << ", " << i / aov.width << ")";
  return s.str();
}

std::string num(float v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// A coverage layer: NaN or values in 0..1 (a little slack for filter overshoot).
std::string check_coverage(const Aov& aov, const std::string& name) {
  const auto& p = aov.at(name);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!std::isnan(p[i]) && !(p[i] >= -0.01f && p[i] <= 1.01f))
      return "layer '" + name + "' is malformed: " + num(p[i]) + " at " + at_pixel(aov, i) +
             " is outside 0..1";
  return "";
}

}  // namespace

std::string check_layers(const Aov& aov, const Needs& needs) {
  const char* from = " (povray-qmap writes it with its AOV output)";
  std::vector<std::string> required;
  if (needs.hatching) required = {"ink", "d1"};
  if (needs.lines) {
    required.push_back("line.profile");
    required.push_back("line.inner");
    required.push_back("line.boundary");
  }
  for (const auto& name : required)
    if (!aov.has(name)) return "no '" + name + "' layer" + from;
  if (needs.hatching) {
    if (std::string bad = check_coverage(aov, "ink"); !bad.empty()) return bad;
    for (int s = 1; s <= slab_sets(aov); ++s) {
      const std::string d = "d" + std::to_string(s), g = "gap" + std::to_string(s),
                        w = "width" + std::to_string(s);
      for (const auto& name : {g, w})
        if (!aov.has(name)) return "no '" + name + "' layer (needed with '" + d + "')";
      const auto &dp = aov.at(d), &gp = aov.at(g), &wp = aov.at(w);
      for (std::size_t i = 0; i < dp.size(); ++i) {
        if (std::isnan(dp[i])) continue;
        if (!std::isfinite(dp[i]))
          return "layer '" + d + "' is malformed: " + num(dp[i]) + " at " + at_pixel(aov, i);
        if (!(gp[i] > 0) || !std::isfinite(gp[i]))
          return "layer '" + g + "' is malformed: " + num(gp[i]) + " at " + at_pixel(aov, i) +
                 ", where '" + d + "' is " + num(dp[i]) + " (a gap must be > 0)";
        if (!(wp[i] >= 0) || !std::isfinite(wp[i]))
          return "layer '" + w + "' is malformed: " + num(wp[i]) + " at " + at_pixel(aov, i) +
                 ", where '" + d + "' is " + num(dp[i]) + " (a width must be >= 0)";
      }
    }
  }
  if (needs.lines)
    for (const char* name : {"line.profile", "line.inner", "line.boundary"})
      if (std::string bad = check_coverage(aov, name); !bad.empty()) return bad;
  return "";
}

}  // namespace qsvg
