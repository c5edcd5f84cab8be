// Image comparison: SSIM against its definition computed window by window (a second, direct
// method) and against a closed form, and the properties a regression test relies on.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include "render/image_diff.h"

namespace {

render::Png noiseImage(int w, int h, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> u(0, 255);
  render::Png p{w, h, std::vector<std::uint8_t>(static_cast<std::size_t>(w) * h * 4)};
  for (std::size_t k = 0; k < p.rgba.size(); ++k) p.rgba[k] = static_cast<std::uint8_t>(k % 4 == 3 ? 255 : u(rng));
  return p;
}

double lum(const render::Png& p, int x, int y) {
  const std::size_t k = 4 * (static_cast<std::size_t>(y) * p.width + x);
  return 0.299 * p.rgba[k] + 0.587 * p.rgba[k + 1] + 0.114 * p.rgba[k + 2];  // opaque
}

// Eq. (13) and (15) of Wang et al. 2004, each window's weighted moments summed directly.
double directSsim(const render::Png& a, const render::Png& b) {
  const int n = 11;
  double w[11][11], total = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) total += w[i][j] = std::exp(-((i - 5) * (i - 5) + (j - 5) * (j - 5)) / (2 * 1.5 * 1.5));
  const double c1 = 6.5025, c2 = 58.5225;
  double sum = 0;
  int windows = 0;
  for (int y0 = 0; y0 + n <= a.height; ++y0)
    for (int x0 = 0; x0 + n <= a.width; ++x0) {
      double mx = 0, my = 0;
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          mx += w[i][j] / total * lum(a, x0 + j, y0 + i);
          my += w[i][j] / total * lum(b, x0 + j, y0 + i);
        }
      double vx = 0, vy = 0, cxy = 0;
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          const double dx = lum(a, x0 + j, y0 + i) - mx, dy = lum(b, x0 + j, y0 + i) - my;
          vx += w[i][j] / total * dx * dx;
          vy += w[i][j] / total * dy * dy;
          cxy += w[i][j] / total * dx * dy;
        }
      sum += (2 * mx * my + c1) * (2 * cxy + c2) / ((mx * mx + my * my + c1) * (vx + vy + c2));
      ++windows;
    }
  return sum / windows;
}

}  // namespace

TEST_CASE("SSIM equals its definition summed window by window", "[image][diff]") {
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const render::Png a = noiseImage(23, 17, seed);
    render::Png b = a;
    std::mt19937 rng(seed + 100);
    std::normal_distribution<double> n(0, 20.0 * seed);
    for (std::size_t k = 0; k < b.rgba.size(); ++k)
      if (k % 4 != 3) b.rgba[k] = static_cast<std::uint8_t>(std::clamp(b.rgba[k] + std::lround(n(rng)), 0L, 255L));
    const double s = render::ssim(a, b);
    CAPTURE(seed, s);
    CHECK(s == Approx(directSsim(a, b)).epsilon(1e-12));
    CHECK(s < 1.0);
  }
}

TEST_CASE("SSIM of flat images has its closed form, and 1 only for equal ones", "[image][diff]") {
  // Flat windows have no variance, so SSIM = (2 a b + C1) / (a^2 + b^2 + C1).
  render::Png a{16, 16, std::vector<std::uint8_t>(16 * 16 * 4, 255)}, b = a;
  for (std::size_t k = 0; k < a.rgba.size(); ++k)
    if (k % 4 != 3) {
      a.rgba[k] = 100;
      b.rgba[k] = 140;
    }
  const double c1 = std::pow(0.01 * 255, 2), ya = 100.0, yb = 140.0;  // the luminance of grey is its level
  CHECK(render::ssim(a, b) == Approx((2 * ya * yb + c1) / (ya * ya + yb * yb + c1)).epsilon(1e-12));
  CHECK(render::ssim(a, a) == 1.0);
  CHECK(render::compare(a, a).ssim == 1.0);
  CHECK(render::compare(a, b).ssim < 0.95);
  // A small image takes a window as large as it is.
  const render::Png tiny = noiseImage(5, 4, 9);
  CHECK(render::ssim(tiny, tiny) == Approx(1.0).epsilon(1e-12));
  CHECK_THROWS_AS(render::ssim(tiny, a), render::ImageError);
}
