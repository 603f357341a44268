#include "test_aov.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace qsvg {

namespace {
struct V3 {
  double x, y, z;
};
double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V3 unit(V3 a) {
  const double l = std::sqrt(dot(a, a));
  return {a.x / l, a.y / l, a.z / l};
}
}  // namespace

Aov synthetic_sphere(int W, int H, const SphereStyle& st) {
  Aov a;
  a.width = W;
  a.height = H;
  const double R = 0.4 * std::min(W, H), cx = W / 2.0, cy = H / 2.0;
  const V3 m1 = unit({1, 0.3, 0.2}), m2 = unit({-0.3, 1, 0.1}), light = unit({-0.5, 0.6, 0.6});
  const double g0 = st.gap_px / R, w0 = 0.3 * g0;
  const float nan = std::numeric_limits<float>::quiet_NaN(),
              inf = std::numeric_limits<float>::infinity();
  auto& r = a.add("R");
  auto& g = a.add("G");
  auto& b = a.add("B");
  auto& al = a.add("A");
  auto& I = a.add("I");
  auto& ink = a.add("ink");
  auto& q1 = a.add("qmap1.ink");
  auto& prof = a.add("line.profile");
  auto& inner = a.add("line.inner");
  a.add("line.boundary");
  auto& band = a.add("band");
  auto& id = a.add("id");
  auto& Z = a.add("Z");
  std::vector<float>* d[3] = {&a.add("d1"), &a.add("d2"), &a.add("d3")};
  std::vector<float>* gap[3] = {&a.add("gap1"), &a.add("gap2"), &a.add("gap3")};
  std::vector<float>* wid[3] = {&a.add("width1"), &a.add("width2"), &a.add("width3")};

  struct Sample {
    bool on = false;
    double intensity = 0, d1 = 0, d2 = 0, gap = 0;
    V3 p{0, 0, 0};
  };
  auto sample = [&](double px, double py) {
    Sample s;
    const double u = (px - cx) / R, v = (py - cy) / R, r2 = u * u + v * v;
    if (r2 >= 1) return s;
    s.on = true;
    s.p = {u, -v, std::sqrt(1 - r2)};
    s.intensity = std::clamp(0.05 + 0.95 * std::max(0.0, dot(s.p, light)), 0.0, 1.0);
    s.d1 = dot(s.p, m1);
    s.d2 = dot(s.p, m2);
    s.gap = s.intensity < 0.5 ? g0 : 1.5 * g0;
    return s;
  };
  auto in_slab = [&](double dd, double gg) {
    const double e = dd - gg * std::floor(dd / gg);
    return e < w0 / 2 || e > gg - w0 / 2;
  };
  auto inked = [&](const Sample& s) {
    if (!s.on) return false;
    const bool a1 = in_slab(s.d1, s.gap), a2 = in_slab(s.d2, s.gap);
    if (s.intensity < 1.0 / 3) return a1 || a2;
    if (s.intensity < 2.0 / 3) return a1;
    return false;
  };
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const std::size_t i = a.index(x, y);
      double cov = 0, cp = 0, ci = 0;
      const int n = std::max(1, st.samples);
      for (int sy = 0; sy < n; ++sy)
        for (int sx = 0; sx < n; ++sx) {
          const double px = x + (sx + 0.5) / n, py = y + (sy + 0.5) / n;
          const Sample s = sample(px, py);
          cov += inked(s);
          const double dist = std::hypot(px - cx, py - cy);
          cp += std::fabs(dist - R) < st.profile_px / 2;
          ci += s.on && std::fabs(py - cy) < st.inner_px / 2;
        }
      cov /= n * n;
      cp /= n * n;
      ci /= n * n;
      const Sample c = sample(x + 0.5, y + 0.5);
      ink[i] = q1[i] = static_cast<float>(cov);
      prof[i] = static_cast<float>(cp);
      inner[i] = static_cast<float>(ci);
      double col[3] = {1, 1, 1};
      for (double& v : col) v = v * (1 - cov) + 0.05 * cov;
      const double lc = std::max(cp, ci);
      const double red[3] = {0.6, 0.05, 0.05};
      for (int k = 0; k < 3; ++k) col[k] = col[k] * (1 - lc) + red[k] * lc;
      r[i] = static_cast<float>(col[0]);
      g[i] = static_cast<float>(col[1]);
      b[i] = static_cast<float>(col[2]);
      al[i] = 1;
      if (c.on) {
        I[i] = static_cast<float>(c.intensity);
        band[i] = c.intensity < 1.0 / 3 ? 0 : c.intensity < 2.0 / 3 ? 1 : 2;
        id[i] = 1;
        Z[i] = static_cast<float>(10 - c.p.z);
        (*d[0])[i] = static_cast<float>(c.d1);
        (*d[1])[i] = static_cast<float>(c.d2);
        (*d[2])[i] = static_cast<float>(c.p.z);
        (*gap[0])[i] = (*gap[1])[i] = static_cast<float>(c.gap);
        (*wid[0])[i] = (*wid[1])[i] = static_cast<float>(w0);
        // the third set (normal z) never inks here: its gap is in force, its marks are out
        (*gap[2])[i] = static_cast<float>(c.gap);
        (*wid[2])[i] = 0;
      } else {
        I[i] = 1;
        band[i] = -1;
        id[i] = 0;
        Z[i] = inf;
        for (int k = 0; k < 3; ++k) (*d[k])[i] = (*gap[k])[i] = (*wid[k])[i] = nan;
      }
    }
  return a;
}

std::vector<char> raster_ink(const Aov& aov) {
  std::vector<char> m(static_cast<std::size_t>(aov.width) * aov.height, 0);
  for (const char* name : {"ink", "line.profile", "line.inner", "line.boundary"}) {
    if (!aov.has(name)) continue;
    const auto& p = aov.at(name);
    for (std::size_t i = 0; i < m.size(); ++i) m[i] |= p[i] >= 0.5f;
  }
  return m;
}

double iou(const std::vector<char>& a, const std::vector<char>& b) {
  std::size_t both = 0, either = 0;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
    both += a[i] && b[i];
    either += a[i] || b[i];
  }
  return either ? static_cast<double>(both) / either : 1.0;
}

}  // namespace qsvg
