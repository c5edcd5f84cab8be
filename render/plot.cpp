#include "render/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

#include "render/image.h"
#include "render/escape.h"

namespace render {

std::vector<double> niceTicks(double lo, double hi, int count) {
  if (!(hi > lo)) hi = lo + 1.0;
  const double raw = (hi - lo) / std::max(1, count), mag = std::pow(10.0, std::floor(std::log10(raw))), r = raw / mag;
  const double step = (r < 1.5 ? 1.0 : r < 3.5 ? 2.0 : r < 7.5 ? 5.0 : 10.0) * mag;
  std::vector<double> ticks;
  for (double k = std::ceil(lo / step - 1e-9); k * step <= hi + 1e-9 * step; k += 1.0) ticks.push_back(std::abs(k) < 0.5 ? 0.0 : k * step);
  return ticks;
}

std::string tickText(double value, double step) {
  char buffer[32];
  // Whole ticks (counts, 10 to a million) as whole numbers: %g would write 10 as 1e+01.
  if (step >= 1 && std::abs(value) < 1e7 && std::abs(value - std::round(value)) <= 1e-9 * step) {
    std::snprintf(buffer, sizeof buffer, "%.0f", value == 0 ? 0.0 : value);
    return buffer;
  }
  // Enough significant digits for the step to show: 0.25 with a step of 0.05, not 0.2.
  const int digits = std::clamp(int(std::ceil(std::log10(std::max(std::abs(value), step) / step))) + 1, 1, 12);
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
  return buffer;
}

namespace {

// What a plot is made of, for either back end.
struct Canvas {
  std::function<void(double, double, double, double, const std::string&, double, bool)> line;  // x1 y1 x2 y2 colour width dashed
  std::function<void(const std::vector<std::pair<double, double>>&, const std::string&, bool)> path;
  std::function<void(double, double, double, const std::string&)> dot;
  std::function<void(double, double, const std::string&, const std::string&, int)> text;  // x y text colour anchor(-1 left, 0 middle, 1 right)
  std::function<void(bool)> panel;  // a panel begins (true) or ends
};

constexpr int kFontSize = 12;

void drawPlot(const Plot& plot, const Font& font, const Canvas& c) {
  const int W = plot.width, H = plot.panelHeight;
  for (std::size_t i = 0; i < plot.panels.size(); ++i) {
    const PlotPanel& panel = plot.panels[i];
    const int top = static_cast<int>(i) * H;
    if (c.panel) c.panel(true);
    // The data's range, with zero to rounding made zero.
    const auto clean = [&](double y) { return std::abs(y) < panel.zeroBelow ? 0.0 : y; };
    double xmin = 0, xmax = 0, ymin = 0, ymax = 0;
    bool first = true;
    for (const PlotSeries& s : panel.series)
      for (const auto& [x, y0] : s.points) {
        const double y = clean(y0);
        if (first) xmin = xmax = x, first = false;
        xmin = std::min(xmin, x), xmax = std::max(xmax, x), ymin = std::min(ymin, y), ymax = std::max(ymax, y);
      }
    if (panel.xFromZero) xmin = std::min(xmin, 0.0);
    if (!(xmax > xmin)) xmax = xmin + 1;
    const bool flat = !(ymax > ymin);
    if (flat) ymin = -1, ymax = 1;  // a zero line in the middle, ticks -1, 0, 1
    const std::vector<double> xt = niceTicks(xmin, xmax), yt = niceTicks(ymin, ymax);
    const double xlo = std::min(xt.front(), xmin), xhi = std::max(xt.back(), xmax), ylo = std::min(yt.front(), ymin), yhi = std::max(yt.back(), ymax);
    const double ystep = yt.size() > 1 ? yt[1] - yt[0] : 1.0, xstep = xt.size() > 1 ? xt[1] - xt[0] : 1.0;
    // Room on the left for the widest tick label, on the right for the curves' labels.
    int left = 0, right = 16;
    for (double y : yt) left = std::max(left, font.width(tickText(y, ystep), kFontSize));
    for (const PlotSeries& s : panel.series)
      if (!s.label.empty()) right = std::max(right, font.width(s.label, kFontSize) + 14);
    const int pad = left + 16, bottom = 46, topPad = 34;
    const auto X = [&](double x) { return pad + (W - pad - right) * (x - xlo) / (xhi - xlo); };
    const auto Y = [&](double y) { return top + H - bottom - (H - bottom - topPad) * (clean(y) - ylo) / (yhi - ylo); };
    for (double y : yt) {
      c.line(pad, Y(y), W - right, Y(y), "#dddddd", 1, false);
      c.text(pad - 6, Y(y) + 4, tickText(y, ystep), "#000000", 1);
    }
    c.line(pad, Y(0), W - right, Y(0), "#000000", 1, false);
    c.line(pad, top + topPad, pad, top + H - bottom, "#000000", 1, false);
    for (double x : xt) {
      c.line(X(x), top + H - bottom, X(x), top + H - bottom + 4, "#000000", 1, false);
      c.text(X(x), top + H - bottom + 18, tickText(x, xstep), "#000000", 0);
    }
    c.text((W - right + pad) / 2.0, top + H - 10, panel.xLabel, "#000000", 0);
    c.text(pad, top + topPad - 14, panel.title, "#000000", -1);
    for (const PlotSeries& s : panel.series) {
      if (s.points.empty()) continue;
      std::vector<std::pair<double, double>> px;
      for (const auto& [x, y] : s.points) px.emplace_back(X(x), Y(y));
      if (s.dots) {
        for (const auto& [x, y] : px) c.dot(x, y, 5, s.colour);
        continue;
      }
      c.path(px, s.colour, s.dashed);
      if (!s.label.empty()) c.text(px.back().first + 6, px.back().second + 4, s.label, s.colour, -1);
    }
    if (c.panel) c.panel(false);
  }
  double x = 56;
  for (const auto& [text, colour] : plot.key) {
    c.text(x, double(plot.panels.size()) * H + 14, text, colour, -1);
    x += font.width(text, kFontSize) + 28;
  }
}

int plotHeight(const Plot& plot) { return static_cast<int>(plot.panels.size()) * plot.panelHeight + 24; }

Rgba fromHex(const std::string& hex) {
  unsigned r = 0, g = 0, b = 0;
  std::sscanf(hex.c_str(), "#%02x%02x%02x", &r, &g, &b);
  const auto lin = [](unsigned v) {
    const double s = v / 255.0;
    return float(s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4));
  };
  return {lin(r), lin(g), lin(b), 1};
}

}  // namespace

std::string plotSvg(const Plot& plot, const Font& font) {
  std::string svg;
  char buf[512];
  std::snprintf(buf, sizeof buf, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" font-family=\"DejaVu Sans, sans-serif\" font-size=\"%d\">\n",
                plot.width, plotHeight(plot), kFontSize);
  svg += buf;
  svg += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  Canvas c;
  c.line = [&](double x1, double y1, double x2, double y2, const std::string& colour, double width, bool dashed) {
    std::snprintf(buf, sizeof buf, "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" stroke=\"%s\" stroke-width=\"%g\"%s/>\n", x1, y1, x2, y2, colour.c_str(), width,
                  dashed ? " stroke-dasharray=\"7 4\"" : "");
    svg += buf;
  };
  c.path = [&](const std::vector<std::pair<double, double>>& pts, const std::string& colour, bool dashed) {
    std::string d;
    for (const auto& [x, y] : pts) {
      std::snprintf(buf, sizeof buf, "%s%.2f,%.2f", d.empty() ? "M" : " L", x, y);
      d += buf;
    }
    svg += "<path d=\"" + d + "\" fill=\"none\" stroke=\"" + colour + "\" stroke-width=\"2\"" + (dashed ? " stroke-dasharray=\"7 4\"" : "") + "/>\n";
  };
  c.dot = [&](double x, double y, double r, const std::string& colour) {
    std::snprintf(buf, sizeof buf, "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"%g\" fill=\"%s\"/>\n", x, y, r, colour.c_str());
    svg += buf;
  };
  c.text = [&](double x, double y, const std::string& text, const std::string& colour, int anchor) {
    std::snprintf(buf, sizeof buf, "<text x=\"%.2f\" y=\"%.2f\" fill=\"%s\"%s>", x, y, colour.c_str(),
                  anchor < 0 ? "" : anchor == 0 ? " text-anchor=\"middle\"" : " text-anchor=\"end\"");
    svg += buf + xmlEscape(text) + "</text>\n";
  };
  c.panel = [&](bool begin) { svg += begin ? "<g class=\"panel\">\n" : "</g>\n"; };
  drawPlot(plot, font, c);
  return svg + "</svg>\n";
}

Image plotImage(const Plot& plot, const Font& font) {
  Image img(plot.width, plotHeight(plot));
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) img.at(x, y) = {1, 1, 1, 1};
  const auto stamp = [&](double x, double y, const Rgba& colour, double radius) {
    const int r = int(std::ceil(radius));
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx) {
        const int px = int(std::lround(x)) + dx, py = int(std::lround(y)) + dy;
        if (px < 0 || py < 0 || px >= img.width() || py >= img.height() || dx * dx + dy * dy > radius * radius + 0.25) continue;
        img.at(px, py) = colour;
      }
  };
  const auto segment = [&](double x1, double y1, double x2, double y2, const Rgba& colour, double width, bool dashed) {
    const double length = std::hypot(x2 - x1, y2 - y1);
    const int steps = std::max(1, int(std::ceil(length * 2)));
    for (int i = 0; i <= steps; ++i) {
      const double t = double(i) / steps, along = t * length;
      if (dashed && std::fmod(along, 11.0) > 7.0) continue;
      stamp(x1 + (x2 - x1) * t, y1 + (y2 - y1) * t, colour, 0.5 * width);
    }
  };
  Canvas c;
  c.line = [&](double x1, double y1, double x2, double y2, const std::string& colour, double width, bool dashed) { segment(x1, y1, x2, y2, fromHex(colour), width, dashed); };
  c.path = [&](const std::vector<std::pair<double, double>>& pts, const std::string& colour, bool dashed) {
    for (std::size_t i = 1; i < pts.size(); ++i) segment(pts[i - 1].first, pts[i - 1].second, pts[i].first, pts[i].second, fromHex(colour), 2, dashed);
  };
  c.dot = [&](double x, double y, double r, const std::string& colour) { stamp(x, y, fromHex(colour), r); };
  c.text = [&](double x, double y, const std::string& text, const std::string& colour, int anchor) {
    const int w = font.width(text, kFontSize);
    const double x0 = anchor < 0 ? x : anchor == 0 ? x - 0.5 * w : x - w;
    font.draw(img, text, int(std::lround(x0)), int(std::lround(y)), kFontSize, fromHex(colour));
  };
  drawPlot(plot, font, c);
  return img;
}

}  // namespace render
