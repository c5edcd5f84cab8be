#include "render/image_diff.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

namespace render {

namespace {
void requireSameSize(const Png& a, const Png& b) {
  if (a.width != b.width || a.height != b.height)
    throw ImageError("image sizes differ: " + std::to_string(a.width) + "x" + std::to_string(a.height) + " and " + std::to_string(b.width) + "x" +
                     std::to_string(b.height));
}
}  // namespace

DiffStats compare(const Png& a, const Png& b, int threshold) {
  requireSameSize(a, b);
  DiffStats s;
  double sumSq = 0, sum = 0;
  std::size_t differing = 0;
  const std::size_t pixels = static_cast<std::size_t>(a.width) * a.height;
  for (std::size_t p = 0; p < pixels; ++p) {
    int worst = 0;
    for (int c = 0; c < 4; ++c) {
      const int d = std::abs(int(a.rgba[4 * p + c]) - int(b.rgba[4 * p + c]));
      worst = std::max(worst, d);
      sum += d;
      sumSq += double(d) * d;
    }
    s.maxAbs = std::max(s.maxAbs, worst);
    if (worst > threshold) ++differing;
  }
  const double n = 4.0 * static_cast<double>(pixels);
  s.meanAbs = sum / n;
  s.rmse = std::sqrt(sumSq / n);
  s.psnr = s.rmse > 0 ? 20.0 * std::log10(255.0 / s.rmse) : INFINITY;
  s.fractionDiffering = pixels ? static_cast<double>(differing) / static_cast<double>(pixels) : 0.0;
  s.ssim = s.maxAbs == 0 ? 1.0 : ssim(a, b);
  return s;
}

namespace {
// Rec. 601 luminance of each pixel over white, 0..255.
std::vector<double> luminance(const Png& p) {
  std::vector<double> y(static_cast<std::size_t>(p.width) * p.height);
  for (std::size_t k = 0; k < y.size(); ++k) {
    const double alpha = p.rgba[4 * k + 3] / 255.0;
    const auto over = [&](int c) { return alpha * p.rgba[4 * k + c] + (1.0 - alpha) * 255.0; };
    y[k] = 0.299 * over(0) + 0.587 * over(1) + 0.114 * over(2);
  }
  return y;
}

// `v` (w x h) filtered by the separable window `g`, over the positions where it fits:
// (w - n + 1) x (h - n + 1) values.
std::vector<double> filtered(const std::vector<double>& v, int w, int h, const std::vector<double>& g) {
  const int n = static_cast<int>(g.size()), ow = w - n + 1, oh = h - n + 1;
  std::vector<double> rows(static_cast<std::size_t>(ow) * h), out(static_cast<std::size_t>(ow) * oh);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < ow; ++x) {
      double s = 0;
      for (int k = 0; k < n; ++k) s += g[k] * v[static_cast<std::size_t>(y) * w + x + k];
      rows[static_cast<std::size_t>(y) * ow + x] = s;
    }
  for (int y = 0; y < oh; ++y)
    for (int x = 0; x < ow; ++x) {
      double s = 0;
      for (int k = 0; k < n; ++k) s += g[k] * rows[static_cast<std::size_t>(y + k) * ow + x];
      out[static_cast<std::size_t>(y) * ow + x] = s;
    }
  return out;
}
}  // namespace

double ssim(const Png& a, const Png& b) {
  requireSameSize(a, b);
  if (a.width == 0 || a.height == 0) return 1.0;
  const int n = std::min({11, a.width, a.height});
  std::vector<double> g(static_cast<std::size_t>(n));
  double total = 0;
  for (int k = 0; k < n; ++k) total += g[k] = std::exp(-0.5 * std::pow((k - (n - 1) / 2.0) / 1.5, 2));
  for (double& x : g) x /= total;
  const std::vector<double> x = luminance(a), y = luminance(b);
  std::vector<double> xx(x.size()), yy(x.size()), xy(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) {
    xx[k] = x[k] * x[k];
    yy[k] = y[k] * y[k];
    xy[k] = x[k] * y[k];
  }
  const int w = a.width, h = a.height;
  const std::vector<double> mx = filtered(x, w, h, g), my = filtered(y, w, h, g), sxx = filtered(xx, w, h, g), syy = filtered(yy, w, h, g),
                            sxy = filtered(xy, w, h, g);
  const double c1 = std::pow(0.01 * 255, 2), c2 = std::pow(0.03 * 255, 2);
  double sum = 0;
  for (std::size_t k = 0; k < mx.size(); ++k) {
    const double vx = sxx[k] - mx[k] * mx[k], vy = syy[k] - my[k] * my[k], cxy = sxy[k] - mx[k] * my[k];
    sum += ((2 * mx[k] * my[k] + c1) * (2 * cxy + c2)) / ((mx[k] * mx[k] + my[k] * my[k] + c1) * (vx + vy + c2));
  }
  return sum / static_cast<double>(mx.size());
}

Png heatMap(const Png& a, const Png& b, int saturateAt) {
  requireSameSize(a, b);
  Png out{a.width, a.height, std::vector<std::uint8_t>(a.rgba.size())};
  for (std::size_t p = 0; p < a.rgba.size() / 4; ++p) {
    int worst = 0;
    for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(int(a.rgba[4 * p + c]) - int(b.rgba[4 * p + c])));
    const double t = std::min(1.0, double(worst) / saturateAt);
    out.rgba[4 * p + 0] = static_cast<std::uint8_t>(std::lround(255 * std::min(1.0, 2 * t)));
    out.rgba[4 * p + 1] = static_cast<std::uint8_t>(std::lround(255 * std::max(0.0, 2 * t - 1)));
    out.rgba[4 * p + 2] = 0;
    out.rgba[4 * p + 3] = 255;
  }
  return out;
}

}  // namespace render
