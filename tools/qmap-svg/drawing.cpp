#include "drawing.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <numeric>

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
  // the image's colours, by length: the long strokes set the pens
  std::vector<std::size_t> by_length(strokes.size());
  std::iota(by_length.begin(), by_length.end(), 0);
  std::vector<double> len(strokes.size());
  for (std::size_t i = 0; i < strokes.size(); ++i) len[i] = strokes[i].length();
  std::stable_sort(by_length.begin(), by_length.end(),
                   [&](std::size_t a, std::size_t b) { return len[a] > len[b]; });
  for (std::size_t i : by_length) {
    if (of[i] >= 0 || std::isnan(strokes[i].rgb[0])) continue;
    const Rgb c{strokes[i].rgb[0], strokes[i].rgb[1], strokes[i].rgb[2]};
    int best = -1;
    double best_d = tolerance;
    for (std::size_t k = 0; k < clusters.size(); ++k) {
      if (clusters[k].fixed) continue;
      const double dist = colour_distance(c, clusters[k].key);
      if (dist <= best_d) {
        best_d = dist;
        best = static_cast<int>(k);
      }
    }
    if (best < 0) {
      Cluster cl;
      cl.key = c;
      clusters.push_back(cl);
      best = static_cast<int>(clusters.size()) - 1;
    }
    of[i] = best;
    const double w = std::max(len[i], 1e-3);
    for (int ch = 0; ch < 3; ++ch) clusters[best].sum[ch] += w * c[ch];
    clusters[best].weight += w;
  }
  // a colour that draws less than 3% of the image's own colours is the mixing of an ink with
  // the paper (or another ink) at pixels the marks only partly cover: its strokes go to the
  // pen that draws most of their kind, as those without a colour
  double total = 0;
  for (const Cluster& cl : clusters)
    if (!cl.fixed) total += cl.weight;
  {
    std::vector<Cluster> kept;
    std::vector<int> new_id(clusters.size(), -1);
    for (std::size_t k = 0; k < clusters.size(); ++k)
      if (clusters[k].fixed || clusters[k].weight >= 0.03 * total) {
        new_id[k] = static_cast<int>(kept.size());
        kept.push_back(clusters[k]);
      }
    for (int& o : of)
      if (o >= 0) o = new_id[o];
    clusters = std::move(kept);
  }
  // strokes without a colour of their own: the pen that draws most of their kind
  {
    std::vector<std::vector<double>> kind_len(kKinds, std::vector<double>(clusters.size(), 0));
    for (std::size_t i = 0; i < strokes.size(); ++i)
      if (of[i] >= 0) kind_len[static_cast<int>(strokes[i].kind)][of[i]] += len[i];
    for (std::size_t i = 0; i < strokes.size(); ++i) {
      if (of[i] >= 0) continue;
      const auto& kl = kind_len[static_cast<int>(strokes[i].kind)];
      int best = -1;
      for (std::size_t k = 0; k < clusters.size(); ++k)
        if (kl[k] > 0 && (best < 0 || kl[k] > kl[best])) best = static_cast<int>(k);
      if (best < 0) {  // the only ones of their kind: one more pen, black
        Cluster cl;
        cl.key = {0, 0, 0};
        cl.fixed = true;
        clusters.push_back(cl);
        best = static_cast<int>(clusters.size()) - 1;
        for (auto& v : kind_len) v.push_back(0);
      }
      kind_len[static_cast<int>(strokes[i].kind)][best] += std::max(len[i], 1e-3);
      of[i] = best;
    }
  }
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
