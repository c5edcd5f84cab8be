#include "render/image.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <cmath>
#include <stdexcept>
#include <string>

namespace render {

Image::Image(int width, int height) : width_(width), height_(height) {
  if (width <= 0 || height <= 0 || width > 32768 || height > 32768)
    throw std::invalid_argument("image size " + std::to_string(width) + "x" + std::to_string(height) +
                                " is out of range (1..32768 on each side)");
  pixels_.resize(static_cast<std::size_t>(width) * height);
}

float linearToSrgb(float x) {
  x = std::clamp(x, 0.0f, 1.0f);
  return x <= 0.0031308f ? 12.92f * x : 1.055f * std::pow(x, 1.0f / 2.4f) - 0.055f;
}

namespace {

std::uint8_t byteOf(float v) { return static_cast<std::uint8_t>(std::lround(v * 255.0f)); }

// The 8-bit sRGB code of a linear value without a pow per channel: the code rises with the
// value, so it is the number of thresholds at or below it, where threshold k - 1 is the
// smallest float whose code is k, found once by bisection over the float bit patterns
// (ordered as the values are for floats >= 0). The same bytes as byteOf(linearToSrgb(x)).
class SrgbTable {
 public:
  SrgbTable() {
    const auto bits = [](float f) {
      std::uint32_t u;
      std::memcpy(&u, &f, sizeof u);
      return u;
    };
    const auto value = [](std::uint32_t u) {
      float f;
      std::memcpy(&f, &u, sizeof f);
      return f;
    };
    for (int k = 1; k <= 255; ++k) {
      std::uint32_t lo = bits(0.0f), hi = bits(1.0f);  // code(lo) < k <= code(hi)
      while (hi - lo > 1) {
        const std::uint32_t mid = lo + (hi - lo) / 2;
        (byteOf(linearToSrgb(value(mid))) >= k ? hi : lo) = mid;
      }
      thresholds_[static_cast<std::size_t>(k - 1)] = value(hi);
    }
  }
  std::uint8_t operator()(float x) const {
    if (!(x > 0.0f)) return 0;  // and NaN, as the formula gives
    return static_cast<std::uint8_t>(std::upper_bound(thresholds_.begin(), thresholds_.end(), x) - thresholds_.begin());
  }

 private:
  std::array<float, 255> thresholds_{};
};

}  // namespace

std::uint8_t linearToSrgb8(float x) {
  static const SrgbTable table;
  return table(x);
}

std::vector<std::uint8_t> Image::toSrgb8() const {
  std::vector<std::uint8_t> out(pixels_.size() * 4);
  std::uint8_t* o = out.data();
  for (const Rgba& p : pixels_) {
    *o++ = linearToSrgb8(p.r);
    *o++ = linearToSrgb8(p.g);
    *o++ = linearToSrgb8(p.b);
    *o++ = byteOf(std::clamp(p.a, 0.0f, 1.0f));
  }
  return out;
}

}  // namespace render
