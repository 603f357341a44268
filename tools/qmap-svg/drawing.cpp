#include "drawing.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <numeric>
#include <utility>

namespace qsvg {

bool parse_paper(const std::string& text, Paper& paper) {
  std::string t;
  for (char c : text) t += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  struct Named {
    const char* name;
    double w, h;
  };
  static const Named named[] = {{"a3", 297, 420}, {"a4", 210, 297}, {"a5", 148, 210},
                                {"letter", 215.9, 279.4}};
  for (const Named& n : named)
    if (t == n.name) {
      paper = {n.w, n.h, n.name};
      return true;
    }
  // WxHmm
  if (t.size() < 5 || t.compare(t.size() - 2, 2, "mm") != 0) return false;
  const std::string body = t.substr(0, t.size() - 2);
  const auto x = body.find('x');
  if (x == std::string::npos) return false;
  const std::string ws = body.substr(0, x), hs = body.substr(x + 1);
  char *e1 = nullptr, *e2 = nullptr;
  const double w = std::strtod(ws.c_str(), &e1), h = std::strtod(hs.c_str(), &e2);
  if (ws.empty() || hs.empty() || *e1 || *e2 || !(w > 0) || !(h > 0) || !std::isfinite(w) ||
      !std::isfinite(h) || std::isspace(static_cast<unsigned char>(ws[0])) ||
      std::isspace(static_cast<unsigned char>(hs[0])))
    return false;
  paper = {w, h, text};
  return true;
}

std::optional<Placement> place(const Paper& paper, Orientation orientation, double margin_mm,
                               int width, int height, std::string& error) {
  Placement p;
  const double lo = std::min(paper.width_mm, paper.height_mm),
               hi = std::max(paper.width_mm, paper.height_mm);
  bool landscape;
  if (orientation == Orientation::Auto) landscape = width > height;
  else landscape = orientation == Orientation::Landscape;
  if (paper.width_mm == paper.height_mm) landscape = false;
  // a sheet given as WxHmm lies as given unless an orientation is asked for
  if (orientation == Orientation::Auto && paper.name.find("mm") != std::string::npos) {
    p.sheet_w = paper.width_mm;
    p.sheet_h = paper.height_mm;
    landscape = p.sheet_w > p.sheet_h;
  } else {
    p.sheet_w = landscape ? hi : lo;
    p.sheet_h = landscape ? lo : hi;
  }
  p.landscape = landscape;
  const double aw = p.sheet_w - 2 * margin_mm, ah = p.sheet_h - 2 * margin_mm;
  if (!(aw > 0) || !(ah > 0)) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "a margin of %g mm leaves nothing of a %g x %g mm sheet",
                  margin_mm, p.sheet_w, p.sheet_h);
    error = buf;
    return std::nullopt;
  }
  p.scale = std::min(aw / width, ah / height);
  p.ox = (p.sheet_w - width * p.scale) / 2;
  p.oy = (p.sheet_h - height * p.scale) / 2;
  return p;
}

bool parse_colour(const std::string& text, Rgb& rgb) {
  if (text.size() != 4 && text.size() != 7) return false;
  if (text[0] != '#') return false;
  for (std::size_t i = 1; i < text.size(); ++i)
    if (!std::isxdigit(static_cast<unsigned char>(text[i]))) return false;
  for (int c = 0; c < 3; ++c) {
    const std::string digits =
        text.size() == 4 ? std::string(2, text[1 + c]) : text.substr(1 + 2 * c, 2);
    rgb[c] = static_cast<float>(std::strtol(digits.c_str(), nullptr, 16) / 255.0);
  }
  return true;
}

std::string hex(const Rgb& rgb) {
  char buf[8];
  auto byte = [](float v) { return static_cast<int>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255)); };
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", byte(rgb[0]), byte(rgb[1]), byte(rgb[2]));
  return buf;
}

namespace {
double luminance(const Rgb& c) { return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]; }
double colour_distance(const Rgb& a, const Rgb& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}
}  // namespace

std::vector<Pen> assign_pens(std::vector<Stroke>& strokes,
                             const std::array<std::optional<Rgb>, kKinds>& fixed,
                             double tolerance) {
  std::vector<double> len(strokes.size());
  for (std::size_t i = 0; i < strokes.size(); ++i) len[i] = std::max(strokes[i].length(), 1e-3);

  // One ink colour per kind and object: the length-weighted median, channel by channel, of its
  // strokes' colours (a Q-map's in colour, or a line's, seen through the light where the ink
  // is not opaque).
  struct Group {
    int kind = 0;
    double length = 0;
    std::vector<std::pair<float, double>> channel[3];  // (value, length)
    Rgb rgb{0, 0, 0};
    bool coloured = false;
    int cluster = -1;
  };
  std::map<std::pair<int, int>, Group> groups;
  std::vector<Group*> group_of(strokes.size(), nullptr);
  for (std::size_t i = 0; i < strokes.size(); ++i) {
    const int kind = static_cast<int>(strokes[i].kind);
    if (fixed[kind]) continue;
    Group& g = groups[{kind, strokes[i].object}];
    g.kind = kind;
    g.length += len[i];
    group_of[i] = &g;
    if (std::isnan(strokes[i].rgb[0])) continue;
    for (int c = 0; c < 3; ++c) g.channel[c].push_back({strokes[i].rgb[c], len[i]});
  }
  for (auto& [key, g] : groups) {
    if (g.channel[0].empty()) continue;
    for (int c = 0; c < 3; ++c) {
      auto& v = g.channel[c];
      std::sort(v.begin(), v.end());
      double total = 0, half = 0;
      for (const auto& [value, w] : v) total += w;
      for (const auto& [value, w] : v) {
        half += w;
        if (half >= total / 2) {
          g.rgb[c] = value;
          break;
        }
      }
    }
    g.coloured = true;
  }

  struct Cluster {
    Rgb key;
    double sum[3] = {0, 0, 0};
    double weight = 0;
    bool fixed = false;
  };
  std::vector<Cluster> clusters;
  std::vector<int> of(strokes.size(), -1);
  // fixed colours first: one pen each, shared by kinds of the same colour
  for (std::size_t i = 0; i < strokes.size(); ++i) {
    const auto& f = fixed[static_cast<int>(strokes[i].kind)];
    if (!f) continue;
    int found = -1;
    for (std::size_t c = 0; c < clusters.size(); ++c)
      if (clusters[c].fixed && clusters[c].key == *f) found = static_cast<int>(c);
    if (found < 0) {
      Cluster c;
      c.key = *f;
      c.fixed = true;
      clusters.push_back(c);
      found = static_cast<int>(clusters.size()) - 1;
    }
    of[i] = found;
  }
  // the groups' colours, the longest first: colours within `tolerance` of a pen's share it
  std::vector<Group*> by_length;
  for (auto& [key, g] : groups) by_length.push_back(&g);
  std::stable_sort(by_length.begin(), by_length.end(),
                   [](const Group* a, const Group* b) { return a->length > b->length; });
  for (Group* g : by_length) {
    if (!g->coloured) continue;
    int best = -1;
    double best_d = tolerance;
    for (std::size_t k = 0; k < clusters.size(); ++k) {
      if (clusters[k].fixed) continue;
      const double dist = colour_distance(g->rgb, clusters[k].key);
      if (dist <= best_d) {
        best_d = dist;
        best = static_cast<int>(k);
      }
    }
    if (best < 0) {
      Cluster cl;
      cl.key = g->rgb;
      clusters.push_back(cl);
      best = static_cast<int>(clusters.size()) - 1;
    }
    g->cluster = best;
    for (int ch = 0; ch < 3; ++ch) clusters[best].sum[ch] += g->length * g->rgb[ch];
    clusters[best].weight += g->length;
  }
  // groups without a colour of their own (their ink is covered by lines everywhere): the pen
  // that draws most of their kind, else a black one
  for (Group* g : by_length) {
    if (g->coloured) continue;
    std::vector<double> kind_len(clusters.size(), 0);
    for (const Group* h : by_length)
      if (h->coloured && h->kind == g->kind) kind_len[h->cluster] += h->length;
    int best = -1;
    for (std::size_t k = 0; k < clusters.size(); ++k)
      if (kind_len[k] > 0 && (best < 0 || kind_len[k] > kind_len[best])) best = static_cast<int>(k);
    if (best < 0) {
      for (std::size_t k = 0; k < clusters.size(); ++k)
        if (clusters[k].key == Rgb{0, 0, 0}) best = static_cast<int>(k);
      if (best < 0) {
        Cluster cl;
        cl.key = {0, 0, 0};
        cl.fixed = true;
        clusters.push_back(cl);
        best = static_cast<int>(clusters.size()) - 1;
      }
    }
    g->cluster = best;
  }
  for (std::size_t i = 0; i < strokes.size(); ++i)
    if (of[i] < 0) of[i] = group_of[i]->cluster;

  std::vector<Pen> pens(clusters.size());
  for (std::size_t k = 0; k < clusters.size(); ++k) {
    if (clusters[k].fixed || clusters[k].weight <= 0) pens[k].rgb = clusters[k].key;
    else
      for (int ch = 0; ch < 3; ++ch)
        pens[k].rgb[ch] = static_cast<float>(clusters[k].sum[ch] / clusters[k].weight);
  }
  // lightest first
  std::vector<int> rank(pens.size());
  std::iota(rank.begin(), rank.end(), 0);
  std::stable_sort(rank.begin(), rank.end(), [&](int a, int b) {
    return luminance(pens[a].rgb) > luminance(pens[b].rgb);
  });
  std::vector<int> new_index(pens.size());
  std::vector<Pen> sorted;
  for (std::size_t r = 0; r < rank.size(); ++r) {
    new_index[rank[r]] = static_cast<int>(r);
    sorted.push_back(pens[rank[r]]);
  }
  for (std::size_t i = 0; i < strokes.size(); ++i) {
    Stroke& s = strokes[i];
    s.layer = new_index[of[i]];
    Pen& p = sorted[s.layer];
    ++p.strokes;
    p.length_px += len[i];
    if (std::find(p.kinds.begin(), p.kinds.end(), s.kind) == p.kinds.end()) p.kinds.push_back(s.kind);
  }
  // a pen that draws nothing (a fixed colour of a kind without strokes cannot be one)
  for (Pen& p : sorted) std::sort(p.kinds.begin(), p.kinds.end());
  return sorted;
}

namespace {
void num(std::string& out, double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  // trim trailing zeros: 12.500 -> 12.5, 3.000 -> 3
  std::string s = buf;
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  out += s;
}
std::string xml_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '&') o += "&amp;";
    else if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '"') o += "&quot;";
    else o += c;
  }
  return o;
}
}  // namespace

std::string svg_document(const std::vector<Stroke>& strokes, const std::vector<Pen>& pens,
                         const Placement& pl, double pen_width_mm, const std::string& comment) {
  std::string o;
  o.reserve(strokes.size() * 120 + 1024);
  o += "<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"no\"?>\n";
  std::string c = comment;  // "--" may not appear in an XML comment
  for (std::size_t at; (at = c.find("--")) != std::string::npos;) c.replace(at, 2, "- -");
  o += "<!-- " + c + " -->\n";
  o += "<svg xmlns=\"http://www.w3.org/2000/svg\" "
       "xmlns:inkscape=\"http://www.inkscape.org/namespaces/inkscape\" width=\"";
  num(o, pl.sheet_w);
  o += "mm\" height=\"";
  num(o, pl.sheet_h);
  o += "mm\" viewBox=\"0 0 ";
  num(o, pl.sheet_w);
  o += " ";
  num(o, pl.sheet_h);
  o += "\">\n";
  for (std::size_t l = 0; l < pens.size(); ++l) {
    const Pen& pen = pens[l];
    std::string kinds;
    for (Kind k : pen.kinds) kinds += std::string(kinds.empty() ? "" : " ") + kind_name(k);
    const std::string colour = hex(pen.rgb);
    o += "<g id=\"layer" + std::to_string(l + 1) + "\" inkscape:groupmode=\"layer\" inkscape:label=\"" +
         std::to_string(l + 1) + " " + colour + " " + xml_escape(kinds) + "\" fill=\"none\" stroke=\"" +
         colour + "\" stroke-linecap=\"round\" stroke-linejoin=\"round\"";
    if (pen_width_mm > 0) {
      o += " stroke-width=\"";
      num(o, pen_width_mm);
      o += "\"";
    }
    o += ">\n";
    for (const Stroke& s : strokes) {
      if (s.layer != static_cast<int>(l)) continue;
      o += "<polyline";
      if (pen_width_mm <= 0) {
        o += " stroke-width=\"";
        num(o, s.width * pl.scale);
        o += "\"";
      }
      o += " points=\"";
      for (std::size_t i = 0; i < s.points.size(); ++i) {
        const Point p = pl.to_mm(s.points[i]);
        if (i) o += ' ';
        num(o, p.x);
        o += ',';
        num(o, p.y);
      }
      o += "\"/>\n";
    }
    o += "</g>\n";
  }
  o += "</svg>\n";
  return o;
}

}  // namespace qsvg
