#include "tone_plot.h"

#include <OpenImageIO/imagebufalgo.h>

#include <cstdio>
#include <utility>

namespace qcmp {

const char* const kPlotFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

namespace IBA = OIIO::ImageBufAlgo;

namespace {

const float kBlack[3] = {0, 0, 0};
const float kGrid[3] = {0.88f, 0.88f, 0.88f};
const float kDiagonal[3] = {0.6f, 0.6f, 0.6f};
const float kLumColour[3] = {0.1f, 0.3f, 0.85f};
const float kInkColour[3] = {0.85f, 0.15f, 0.1f};

std::string pick_font() {
  for (const char* name : {kPlotFontPath, "DejaVuSans"})
    if (IBA::text_size("0", 12, name).defined()) return name;
  return "";
}

void thick_line(OIIO::ImageBuf& img, int x0, int y0, int x1, int y1, const float* c) {
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      if (dx == 0 || dy == 0) IBA::render_line(img, x0 + dx, y0 + dy, x1 + dx, y1 + dy, {c, 3});
}

void marker(OIIO::ImageBuf& img, int x, int y, const float* c) {
  IBA::render_box(img, x - 4, y - 4, x + 4, y + 4, {c, 3}, true);
}

bool text(OIIO::ImageBuf& img, int x, int y, const std::string& s, int size, const std::string& font,
          IBA::TextAlignX ax, IBA::TextAlignY ay, const float* colour = kBlack) {
  return IBA::render_text(img, x, y, s, size, font, {colour, 3}, ax, ay);
}

// Text turned 90 degrees anticlockwise, centred on (cx, cy).
bool vertical_text(OIIO::ImageBuf& img, int cx, int cy, const std::string& s, int size,
                   const std::string& font) {
  const OIIO::ROI box = IBA::text_size(s, size, font);
  if (!box.defined()) return false;
  const int w = box.width() + 4, h = box.height() + 4;
  OIIO::ImageBuf strip(OIIO::ImageSpec(w, h, 3, OIIO::TypeDesc::FLOAT));
  const float white[3] = {1, 1, 1};
  IBA::fill(strip, {white, 3});
  if (!IBA::render_text(strip, 2 - box.xbegin, 2 - box.ybegin, s, size, font, {kBlack, 3}))
    return false;
  OIIO::ImageBuf turned = IBA::rotate270(strip);
  return IBA::paste(img, cx - turned.spec().width / 2, cy - turned.spec().height / 2, 0, 0, turned);
}

}  // namespace

PlotFrame plot_frame(int width, int height) {
  return PlotFrame{90, 50, width - 30, height - 70};
}

Plot plot_tone_curve(const std::vector<ToneBin>& curve, double ink_threshold, int width,
                     int height) {
  Plot plot;
  plot.image.reset(OIIO::ImageSpec(width, height, 3, OIIO::TypeDesc::FLOAT));
  const float white[3] = {1, 1, 1};
  IBA::fill(plot.image, {white, 3});
  OIIO::ImageBuf& img = plot.image;
  const PlotFrame f = plot_frame(width, height);

  for (int i = 1; i < 4; ++i) {  // grid at 0.25, 0.5, 0.75
    IBA::render_line(img, f.x_of(i / 4.0), f.top, f.x_of(i / 4.0), f.bottom, {kGrid, 3});
    IBA::render_line(img, f.left, f.y_of(i / 4.0), f.right, f.y_of(i / 4.0), {kGrid, 3});
  }
  IBA::render_line(img, f.x_of(0), f.y_of(0), f.x_of(1), f.y_of(1), {kDiagonal, 3});
  IBA::render_box(img, f.left, f.top, f.right, f.bottom, {kBlack, 3}, false);
  for (int i = 0; i <= 4; ++i) {  // ticks
    IBA::render_line(img, f.x_of(i / 4.0), f.bottom, f.x_of(i / 4.0), f.bottom + 6, {kBlack, 3});
    IBA::render_line(img, f.left - 6, f.y_of(i / 4.0), f.left, f.y_of(i / 4.0), {kBlack, 3});
  }

  // Curves: a line joins consecutive non-empty bins, a marker sits on each.
  const int n = static_cast<int>(curve.size());
  auto centre = [&](int b) { return (curve[b].lo + curve[b].hi) / 2; };
  int prev = -1;
  for (int b = 0; b < n; ++b) {
    if (curve[b].count == 0) continue;
    if (prev >= 0) {
      thick_line(img, f.x_of(centre(prev)), f.y_of(curve[prev].mean_luminance), f.x_of(centre(b)),
                 f.y_of(curve[b].mean_luminance), kLumColour);
      thick_line(img, f.x_of(centre(prev)), f.y_of(curve[prev].ink_coverage), f.x_of(centre(b)),
                 f.y_of(curve[b].ink_coverage), kInkColour);
    }
    prev = b;
  }
  for (int b = 0; b < n; ++b) {
    if (curve[b].count == 0) continue;
    marker(img, f.x_of(centre(b)), f.y_of(curve[b].mean_luminance), kLumColour);
    marker(img, f.x_of(centre(b)), f.y_of(curve[b].ink_coverage), kInkColour);
  }

  const std::string font = pick_font();
  if (font.empty()) return plot;
  using AX = IBA::TextAlignX;
  using AY = IBA::TextAlignY;
  bool ok = true;
  char buf[16];
  for (int i = 0; i <= 4; ++i) {
    std::snprintf(buf, sizeof buf, "%.2g", i / 4.0);
    ok &= text(img, f.x_of(i / 4.0), f.bottom + 10, buf, 15, font, AX::Center, AY::Top);
    ok &= text(img, f.left - 10, f.y_of(i / 4.0), buf, 15, font, AX::Right, AY::Center);
  }
  ok &= text(img, (f.left + f.right) / 2, height - 12, "reference intensity (max of R, G, B)", 17,
             font, AX::Center, AY::Bottom);
  ok &= vertical_text(img, 22, (f.top + f.bottom) / 2, "test luminance  /  ink coverage", 17, font);
  ok &= text(img, f.left, 30, "Tone curve", 20, font, AX::Left, AY::Baseline);
  // Legend, top right: swatch + label for each curve, laid out by measured width.
  char ink_label[64];
  std::snprintf(ink_label, sizeof ink_label, "ink coverage (luminance < %.3g)", ink_threshold);
  const std::pair<const char*, const float*> entries[] = {{"mean test luminance", kLumColour},
                                                          {ink_label, kInkColour}};
  int lx = f.right;
  for (int i = 1; i >= 0; --i) {
    const OIIO::ROI size = IBA::text_size(entries[i].first, 15, font);
    lx -= (size.defined() ? size.width() : 0) + 20;
    IBA::render_box(img, lx, 19, lx + 12, 31, {entries[i].second, 3}, true);
    ok &= text(img, lx + 17, 30, entries[i].first, 15, font, AX::Left, AY::Baseline,
               entries[i].second);
    lx -= 16;
  }
  plot.labelled = ok;
  return plot;
}

}  // namespace qcmp
