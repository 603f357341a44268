#include "trace.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <deque>
#include <limits>
#include <unordered_map>

namespace qsvg {

namespace {

// A point of a traced line, before it becomes a Stroke point.
struct Vertex {
  Point p;
  float ink = 0;    // the larger ink of the two pixels of its cell edge
  float width = 0;  // slab width on the image, pixels
  bool own = true;  // its set's slab makes ink here (MarkTable::needed)
  int object = -1;  // the id of its pixels
};

// Where a segment's end lies: a cell edge (2 (y W + x) for the edge from pixel (x, y) to
// (x + 1, y), + 1 for the one to (x, y + 1)), the level k and the gap (its bits).
struct EdgeKey {
  std::uint64_t edge;
  std::int64_t level;
  std::uint32_t gap;
  bool operator==(const EdgeKey& o) const {
    return edge == o.edge && level == o.level && gap == o.gap;
  }
};
struct EdgeKeyHash {
  std::size_t operator()(const EdgeKey& k) const {
    std::uint64_t h = k.edge * 0x9E3779B97F4A7C15ull;
    h ^= static_cast<std::uint64_t>(k.level) + 0x7F4A7C15ull + (h << 6) + (h >> 2);
    h ^= static_cast<std::uint64_t>(k.gap) * 0xC2B2AE3D27D4EB4Full;
    return static_cast<std::size_t>(h ^ (h >> 31));
  }
};

struct Segment {
  EdgeKey key[2];
  Vertex v[2];
};

std::uint32_t float_bits(float f) {
  std::uint32_t u;
  static_assert(sizeof u == sizeof f, "");
  std::memcpy(&u, &f, sizeof u);
  return u;
}

float unpremultiplied(const Aov& aov, const char* c, std::size_t i) {
  const float v = aov.at(c)[i];
  if (!aov.has("A")) return v;
  const float a = aov.at("A")[i];
  return a > 1e-6f ? v / a : v;
}

// The stroke's colour: the image's mean colour at the pixels of `pts` where `coverage` (its
// own ink there) is within 0.05 of its largest along the stroke, so that pixels its ink only
// partly covers (mixed with the paper) do not lighten it; with no coverage, at every point.
template <class Coverage>
void sample_colour(const Aov& aov, Stroke& s, const std::vector<Point>& pts, Coverage coverage) {
  if (!aov.has("R") || !aov.has("G") || !aov.has("B") || pts.empty()) return;
  std::vector<std::size_t> at;
  std::vector<float> cov;
  float best = 0;
  for (const Point& p : pts) {
    const int x = std::clamp(static_cast<int>(std::floor(p.x)), 0, aov.width - 1);
    const int y = std::clamp(static_cast<int>(std::floor(p.y)), 0, aov.height - 1);
    at.push_back(aov.index(x, y));
    cov.push_back(coverage(at.back()));
    best = std::max(best, cov.back());
  }
  if (!(best > 0)) {  // none of its own ink shows (a line covers it): its kind's pen decides
    s.rgb[0] = s.rgb[1] = s.rgb[2] = std::numeric_limits<float>::quiet_NaN();
    return;
  }
  double sum[3] = {0, 0, 0};
  int n = 0;
  const char* names[3] = {"R", "G", "B"};
  for (std::size_t k = 0; k < at.size(); ++k) {
    if (cov[k] < best - 0.05f) continue;
    for (int c = 0; c < 3; ++c) sum[c] += unpremultiplied(aov, names[c], at[k]);
    ++n;
  }
  // OpenEXR's colours are linear, an SVG's are sRGB
  for (int c = 0; c < 3; ++c) {
    const double v = std::clamp(sum[c] / n, 0.0, 1.0);
    s.rgb[c] = static_cast<float>(v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1 / 2.4) - 0.055);
  }
}

// Smooths a centre line traced through pixel centres (a staircase): two passes of
// (1/4, 1/2, 1/4) over its points, its ends kept (a closed line all round).
void smooth(std::vector<Point>& p) {
  if (p.size() < 3) return;
  const bool closed = p.front() == p.back();
  const std::size_t n = closed ? p.size() - 1 : p.size();
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<Point> q = p;
    for (std::size_t i = 0; i < n; ++i) {
      if (!closed && (i == 0 || i + 1 == n)) continue;
      const Point& a = p[(i + n - 1) % n];
      const Point& b = p[(i + 1) % n];
      q[i] = {0.25 * a.x + 0.5 * p[i].x + 0.25 * b.x, 0.25 * a.y + 0.5 * p[i].y + 0.25 * b.y};
    }
    if (closed) q[n] = q[0];
    p = std::move(q);
  }
}

// What the first Q-map's mark expression (Eq. 14) does, read off the layers: per bin of the
// intensity I (32 bins; one without an I layer) and per combination r = In_1 + 2 In_2 + 4 In_3
// of slab membership (In_s from d_s, gap_s, width_s: e = d - g floor(d / g), in when
// e < w / 2 or e > g - w / 2, Eq. 11-13), the share of pixels with the first Q-map's ink
// (qmap1.ink, else ink) at least 0.5.
class MarkTable {
 public:
  explicit MarkTable(const Aov& aov) : sets_(slab_sets(aov)) {
    const std::size_t n = static_cast<std::size_t>(aov.width) * aov.height;
    combo_.assign(n, kNone);
    bin_.assign(n, 0);
    count_.assign(kBins * 8, 0);
    inked_.assign(kBins * 8, 0);
    if (sets_ == 0) return;
    const auto& ink = aov.at(aov.has("qmap1.ink") ? "qmap1.ink" : "ink");
    const std::vector<float>* I = aov.has("I") ? &aov.at("I") : nullptr;
    const std::vector<float>*d[3], *g[3], *w[3];
    for (int s = 0; s < sets_; ++s) {
      d[s] = &aov.at("d" + std::to_string(s + 1));
      g[s] = &aov.at("gap" + std::to_string(s + 1));
      w[s] = &aov.at("width" + std::to_string(s + 1));
    }
    for (std::size_t i = 0; i < n; ++i) {
      int r = 0;
      bool all = true;
      for (int s = 0; s < sets_ && all; ++s) {
        const double dd = (*d[s])[i], gg = (*g[s])[i], ww = (*w[s])[i];
        if (!std::isfinite(dd) || !(gg > 0)) {
          all = false;
          break;
        }
        const double e = dd - gg * std::floor(dd / gg);
        if (e < ww / 2 || e > gg - ww / 2) r |= 1 << s;
      }
      if (!all) continue;
      combo_[i] = static_cast<std::uint8_t>(r);
      const float v = I ? std::clamp((*I)[i], 0.0f, 1.0f) : 0.0f;
      bin_[i] = static_cast<std::uint8_t>(std::min(kBins - 1, static_cast<int>(v * kBins)));
      ++count_[bin_[i] * 8 + r];
      inked_[bin_[i] * 8 + r] += ink[i] >= 0.5f;
    }
  }
  // Whether set s (0-based) makes the ink at pixel i: false only when the pixels of i's
  // intensity bin that are in the same slabs but out of set s's are inked (at least 90% of
  // at least 16), so that a line of set s there only crosses another set's marks.
  bool needed(std::size_t i, int s) const {
    const int r = combo_[i];
    if (r == kNone) return true;
    const int k = bin_[i] * 8 + (r & ~(1 << s));
    return !(count_[k] >= 16 && inked_[k] >= 0.9 * count_[k]);
  }

 private:
  static constexpr int kBins = 32;
  static constexpr std::uint8_t kNone = 255;
  int sets_;
  std::vector<std::uint8_t> combo_, bin_;
  std::vector<int> count_, inked_;
};

}  // namespace

std::vector<Stroke> trace_hatching(const Aov& aov, const TraceOptions& o) {
  std::vector<Stroke> strokes;
  const int W = aov.width, H = aov.height;
  const auto& ink = aov.at("ink");
  const std::vector<float>* id = aov.has("id") ? &aov.at("id") : nullptr;
  const std::vector<float>* lines[3] = {nullptr, nullptr, nullptr};
  const char* line_names[3] = {"line.profile", "line.inner", "line.boundary"};
  for (int k = 0; k < 3; ++k)
    if (aov.has(line_names[k])) lines[k] = &aov.at(line_names[k]);
  const double log_step = std::log(o.width_step);
  const MarkTable marks(aov);

  for (int set = 1; set <= slab_sets(aov); ++set) {
    const auto& d = aov.at("d" + std::to_string(set));
    const auto& g = aov.at("gap" + std::to_string(set));
    const auto& w = aov.at("width" + std::to_string(set));
    auto valid = [&](std::size_t i) {
      return std::isfinite(d[i]) && g[i] > 0 && std::isfinite(g[i]) && (!id || (*id)[i] != 0);
    };
    auto same = [&](std::size_t a, std::size_t b) {
      return valid(a) && valid(b) && (!id || (*id)[a] == (*id)[b]);
    };
    // the slab width on the image, w / |grad d|, in pixels
    std::vector<float> img_width(d.size(), 0.0f);
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        const std::size_t i = aov.index(x, y);
        if (!valid(i)) continue;
        auto diff = [&](std::size_t lo, std::size_t hi, bool has_lo, bool has_hi) -> double {
          const bool l = has_lo && same(lo, i), h = has_hi && same(hi, i);
          if (l && h) return (d[hi] - d[lo]) / 2.0;
          if (h) return d[hi] - d[i];
          if (l) return d[i] - d[lo];
          return 0.0;
        };
        const double gx = diff(i - 1, i + 1, x > 0, x + 1 < W);
        const double gy = diff(i - W, i + W, y > 0, y + 1 < H);
        const double grad = std::hypot(gx, gy);
        img_width[i] = grad > 0 ? static_cast<float>(w[i] / grad) : 0.0f;
      }

    // where a slab plane turns edge-on to the view, |grad d| falls to 0 and w / |grad d|
    // grows without bound over a few pixels: no stroke is wider than 3 times the set's
    // median width on the image
    {
      std::vector<float> widths;
      for (std::size_t i = 0; i < img_width.size(); ++i)
        if (img_width[i] > 0) widths.push_back(img_width[i]);
      if (!widths.empty()) {
        std::nth_element(widths.begin(), widths.begin() + widths.size() / 2, widths.end());
        const float cap = 3 * widths[widths.size() / 2];
        for (float& v : img_width) v = std::min(v, cap);
      }
    }
    std::vector<Segment> segs;
    auto vertex = [&](std::size_t a, std::size_t b, double fa, double fb, double level, Point pa,
                      Point pb) {
      const double t = fb != fa ? std::clamp((level - fa) / (fb - fa), 0.0, 1.0) : 0.5;
      Vertex v;
      v.p = {pa.x + t * (pb.x - pa.x), pa.y + t * (pb.y - pa.y)};
      v.ink = std::max(ink[a], ink[b]);
      v.object = id ? static_cast<int>((*id)[a]) : -1;
      v.width = static_cast<float>((1 - t) * img_width[a] + t * img_width[b]);
      // the set is needed at the vertex when it is at one of its inked pixels
      const bool ia = ink[a] >= o.ink_threshold, ib = ink[b] >= o.ink_threshold;
      v.own = (ia && marks.needed(a, set - 1)) || (ib && marks.needed(b, set - 1)) || (!ia && !ib);
      return v;
    };
    for (int y = 0; y + 1 < H; ++y)
      for (int x = 0; x + 1 < W; ++x) {
        const std::size_t c[4] = {aov.index(x, y), aov.index(x + 1, y), aov.index(x + 1, y + 1),
                                  aov.index(x, y + 1)};
        if (!same(c[0], c[1]) || !same(c[0], c[2]) || !same(c[0], c[3])) continue;
        const Point pc[4] = {{x + 0.5, y + 0.5}, {x + 1.5, y + 0.5}, {x + 1.5, y + 1.5},
                             {x + 0.5, y + 1.5}};
        // edges: 0 top (c0 c1), 1 right (c1 c2), 2 bottom (c3 c2), 3 left (c0 c3)
        const int ea[4] = {0, 1, 3, 0}, eb[4] = {1, 2, 2, 3};
        const std::uint64_t eid[4] = {2 * (std::uint64_t)c[0], 2 * (std::uint64_t)c[1] + 1,
                                      2 * (std::uint64_t)c[3], 2 * (std::uint64_t)c[0] + 1};
        float gaps[4];
        int ngaps = 0;
        for (int k = 0; k < 4; ++k) {
          bool seen = false;
          for (int m = 0; m < ngaps; ++m) seen |= std::fabs(gaps[m] - g[c[k]]) <= 1e-6f * gaps[m];
          if (!seen) gaps[ngaps++] = g[c[k]];
        }
        for (int gi = 0; gi < ngaps; ++gi) {
          const double G = gaps[gi];
          double f[4];
          for (int k = 0; k < 4; ++k) f[k] = d[c[k]] / G;
          const double lo = std::min({f[0], f[1], f[2], f[3]}),
                       hi = std::max({f[0], f[1], f[2], f[3]});
          if (hi - lo > 8) continue;  // a jump of d inside one object: no honest line here
          for (double level = std::ceil(lo); level <= hi; level += 1) {
            int bits = 0;
            for (int k = 0; k < 4; ++k) bits |= (f[k] >= level ? 1 : 0) << k;
            if (bits == 0 || bits == 15) continue;
            int pairs[2][2];
            int npairs = 0;
            auto crossed = [&](int e) { return ((bits >> ea[e]) & 1) != ((bits >> eb[e]) & 1); };
            if (bits == 5 || bits == 10) {
              const bool centre = (f[0] + f[1] + f[2] + f[3]) / 4 >= level;
              // around c1 and c3, or around c0 and c2
              if ((bits == 5) == centre) {
                pairs[0][0] = 0; pairs[0][1] = 1; pairs[1][0] = 2; pairs[1][1] = 3;
              } else {
                pairs[0][0] = 3; pairs[0][1] = 0; pairs[1][0] = 1; pairs[1][1] = 2;
              }
              npairs = 2;
            } else {
              int n = 0;
              for (int e = 0; e < 4; ++e)
                if (crossed(e)) pairs[0][n++] = e;
              npairs = 1;
            }
            for (int pi = 0; pi < npairs; ++pi) {
              Segment s;
              for (int end = 0; end < 2; ++end) {
                const int e = pairs[pi][end];
                s.v[end] = vertex(c[ea[e]], c[eb[e]], f[ea[e]], f[eb[e]], level, pc[ea[e]], pc[eb[e]]);
                s.key[end] = {eid[e], static_cast<std::int64_t>(level), float_bits(gaps[gi])};
              }
              if (ngaps > 1) {  // keep it on its own gap's side of the band boundary
                const Point m = {(s.v[0].p.x + s.v[1].p.x) / 2, (s.v[0].p.y + s.v[1].p.y) / 2};
                int near = 0;
                for (int k = 1; k < 4; ++k)
                  if (distance(m, pc[k]) < distance(m, pc[near])) near = k;
                if (std::fabs(g[c[near]] - gaps[gi]) > 1e-6f * gaps[gi]) continue;
              }
              segs.push_back(s);
            }
          }
        }
      }

    // stitch the segments through the edges they share
    std::unordered_map<EdgeKey, std::uint32_t[2], EdgeKeyHash> ends;
    ends.reserve(segs.size() * 2);
    const std::uint32_t none = std::numeric_limits<std::uint32_t>::max();
    for (std::uint32_t si = 0; si < segs.size(); ++si)
      for (int end = 0; end < 2; ++end) {
        auto [it, fresh] = ends.try_emplace(segs[si].key[end]);
        if (fresh) it->second[0] = it->second[1] = none;
        if (it->second[0] == none) it->second[0] = si;
        else if (it->second[1] == none) it->second[1] = si;
      }
    std::vector<char> used(segs.size(), 0);
    auto other = [&](const EdgeKey& k, std::uint32_t self) {
      const auto& e = ends.at(k);
      for (std::uint32_t s : e)
        if (s != none && s != self && !used[s]) return s;
      return none;
    };
    for (std::uint32_t si = 0; si < segs.size(); ++si) {
      if (used[si]) continue;
      used[si] = 1;
      std::deque<Vertex> line = {segs[si].v[0], segs[si].v[1]};
      EdgeKey tail = segs[si].key[1], head = segs[si].key[0];
      // follows the segments on from the line's end `at` (its back, or its front), adding
      // their far vertices there; true when it comes round to `stop` (the line is closed)
      auto walk = [&](EdgeKey& at, const EdgeKey* stop, bool back) {
        for (std::uint32_t cur = si;;) {
          const std::uint32_t nx = other(at, cur);
          if (nx == none) return false;
          used[nx] = 1;
          const int from = segs[nx].key[0] == at ? 0 : 1;
          if (back)
            line.push_back(segs[nx].v[1 - from]);
          else
            line.push_front(segs[nx].v[1 - from]);
          at = segs[nx].key[1 - from];
          cur = nx;
          if (stop != nullptr && at == *stop) return true;
        }
      };
      const bool closed = walk(tail, &head, true);  // forwards from the second end
      if (!closed) walk(head, nullptr, false);       // backwards from the first end
      if (closed) line.back().p = line.front().p;

      // cut where the ink is out, split where the quantised width changes
      std::vector<Point> run;
      double run_width = 0;
      bool run_own = false;  // a vertex of the run needs its set: else another set's marks
                             // make all its ink, and their strokes draw it
      auto flush = [&] {
        if (run.size() >= 2 && run_own) {
          Stroke s;
          s.kind = Kind::Hatching;
          s.object = line.front().object;
          s.width = run_width;
          s.points = run;
          sample_colour(aov, s, run, [&](std::size_t i) {
            for (const auto* l : lines)
              if (l && (*l)[i] > 0.1f) return 0.0f;  // a line's colour, not the hatching's
            return ink[i];
          });
          simplify(s.points, o.simplify);
          strokes.push_back(std::move(s));
        }
        run.clear();
        run_own = false;
      };
      for (const Vertex& v : line) {
        if (!(v.ink >= o.ink_threshold) || !(v.width > 0)) {
          flush();
          continue;
        }
        const double q = std::pow(o.width_step, std::round(std::log(std::max<double>(v.width, o.min_width)) / log_step));
        if (!run.empty() && q != run_width) {
          const Point last = run.back();
          flush();
          run.push_back(last);
        }
        run_width = q;
        run.push_back(v.p);
        run_own |= v.own;
      }
      flush();
    }
  }
  return strokes;
}

std::vector<Stroke> trace_lines(const Aov& aov, const TraceOptions& o) {
  std::vector<Stroke> strokes;
  const int W = aov.width, H = aov.height;
  const Kind kinds[3] = {Kind::Profile, Kind::Inner, Kind::Boundary};
  const char* names[3] = {"line.profile", "line.inner", "line.boundary"};
  // 8 neighbours, the four sides first
  const int dx[8] = {1, 0, -1, 0, 1, -1, -1, 1}, dy[8] = {0, 1, 0, -1, 1, 1, -1, -1};
  for (int kind = 0; kind < 3; ++kind) {
    if (!aov.has(names[kind])) continue;
    const auto& cov = aov.at(names[kind]);
    // padded by one pixel all round
    const int PW = W + 2, PH = H + 2;
    auto pid = [PW](int x, int y) { return static_cast<std::size_t>(y + 1) * PW + (x + 1); };
    std::vector<std::uint8_t> mask(static_cast<std::size_t>(PW) * PH, 0);
    std::vector<std::size_t> on;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x)
        if (cov[aov.index(x, y)] >= o.line_threshold) {
          mask[pid(x, y)] = 1;
          on.push_back(pid(x, y));
        }
    if (on.empty()) continue;
    const long off[8] = {1, PW, -1, -PW, PW + 1, PW - 1, -PW - 1, -PW + 1};

    // connected lines (8-connected), and the area of each: coverage over it and beside it
    std::vector<int> comp(mask.size(), -1);
    std::vector<double> area;
    std::vector<char> claimed(mask.size(), 0);
    for (std::size_t start : on) {
      if (comp[start] >= 0) continue;
      const int c = static_cast<int>(area.size());
      area.push_back(0);
      std::vector<std::size_t> stack = {start};
      comp[start] = c;
      while (!stack.empty()) {
        const std::size_t p = stack.back();
        stack.pop_back();
        const int px = static_cast<int>(p % PW) - 1, py = static_cast<int>(p / PW) - 1;
        area[c] += cov[aov.index(px, py)];
        for (int k = 0; k < 8; ++k) {
          const std::size_t q = p + off[k];
          const int qx = px + dx[k], qy = py + dy[k];
          if (mask[q]) {
            if (comp[q] < 0) {
              comp[q] = c;
              stack.push_back(q);
            }
          } else if (qx >= 0 && qy >= 0 && qx < W && qy < H && !claimed[q]) {
            claimed[q] = 1;
            const float v = cov[aov.index(qx, qy)];
            if (v > 0) area[c] += v;
          }
        }
      }
    }

    // Zhang-Suen thinning
    std::vector<std::uint8_t> skel = mask;
    std::vector<std::size_t> alive = on, drop;
    for (bool changed = true; changed;) {
      changed = false;
      for (int pass = 0; pass < 2; ++pass) {
        drop.clear();
        for (std::size_t p : alive) {
          if (!skel[p]) continue;
          // P2..P9 clockwise from north
          const std::uint8_t n[8] = {skel[p - PW], skel[p - PW + 1], skel[p + 1], skel[p + PW + 1],
                                     skel[p + PW], skel[p + PW - 1], skel[p - 1], skel[p - PW - 1]};
          int b = 0, a = 0;
          for (int k = 0; k < 8; ++k) {
            b += n[k];
            a += (!n[k] && n[(k + 1) % 8]);
          }
          if (b < 2 || b > 6 || a != 1) continue;
          if (pass == 0 ? (n[0] && n[2] && n[4]) || (n[2] && n[4] && n[6])
                        : (n[0] && n[2] && n[6]) || (n[0] && n[4] && n[6]))
            continue;
          drop.push_back(p);
        }
        for (std::size_t p : drop) skel[p] = 0;
        changed |= !drop.empty();
      }
      alive.erase(std::remove_if(alive.begin(), alive.end(), [&](std::size_t p) { return !skel[p]; }),
                  alive.end());
    }

    // trace the centre lines: from their ends first, then what is left (loops)
    std::vector<std::uint8_t> seen(skel.size(), 0);
    auto neighbours = [&](std::size_t p) {
      int n = 0;
      for (long k : off) n += skel[p + k];
      return n;
    };
    auto centre = [&](std::size_t p) {
      return Point{static_cast<double>(p % PW) - 1 + 0.5, static_cast<double>(p / PW) - 1 + 0.5};
    };
    struct Traced {
      std::vector<Point> pts;
      int comp;
    };
    std::vector<Traced> traced;
    auto walk = [&](std::size_t p) {
      Traced t;
      t.comp = comp[p];
      for (long k : off)  // a branch leaving a line already traced starts on it
        if (skel[p + k] && seen[p + k]) {
          t.pts.push_back(centre(p + k));
          break;
        }
      const std::size_t first = p;
      for (;;) {
        seen[p] = 1;
        t.pts.push_back(centre(p));
        std::size_t next = 0;
        for (long k : off)
          if (skel[p + k] && !seen[p + k]) {
            next = p + k;
            break;
          }
        if (!next) {
          // close a loop, or end on a junction already traced
          for (long k : off) {
            const std::size_t q = p + k;
            if (!skel[q] || !seen[q] || t.pts.size() < 3) continue;
            const Point cq = centre(q);
            if (cq == t.pts[t.pts.size() - 2]) continue;
            if (q == first || neighbours(q) >= 3) {
              t.pts.push_back(cq);
              break;
            }
          }
          break;
        }
        p = next;
      }
      if (t.pts.size() == 1) t.pts.push_back({t.pts[0].x + 0.01, t.pts[0].y});  // a dot
      traced.push_back(std::move(t));
    };
    for (std::size_t p : alive)
      if (skel[p] && !seen[p] && neighbours(p) <= 1) walk(p);
    for (std::size_t p : alive)
      if (skel[p] && !seen[p]) walk(p);

    for (Traced& t : traced) smooth(t.pts);
    // widths: per connected line, (ends/2) W^2 + L W = area (round caps add W/2 at each end)
    std::vector<double> length(area.size(), 0), nends(area.size(), 0);
    for (const Traced& t : traced) {
      double l = 0;
      for (std::size_t i = 1; i < t.pts.size(); ++i) l += distance(t.pts[i - 1], t.pts[i]);
      length[t.comp] += l;
      if (!(t.pts.front() == t.pts.back())) nends[t.comp] += 2;
    }
    for (Traced& t : traced) {
      const double A = area[t.comp], L = length[t.comp], E = nends[t.comp];
      double width = E > 0 ? (-L + std::sqrt(L * L + 2 * E * A)) / E : A / std::max(L, 1.0);
      Stroke s;
      s.kind = kinds[kind];
      s.width = std::max(width, o.min_width);
      s.points = std::move(t.pts);
      sample_colour(aov, s, s.points, [&](std::size_t i) { return cov[i]; });
      simplify(s.points, o.simplify);
      strokes.push_back(std::move(s));
    }
  }
  return strokes;
}

}  // namespace qsvg
