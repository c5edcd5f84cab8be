#include "render/image.h"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <cstring>
#include <new>
#include <sys/mman.h>
#include <cmath>
#include <stdexcept>
#include <string>

namespace render {

namespace {
constexpr std::size_t kHugePage = 2u << 20;
}

void* allocatePixels(std::size_t bytes) {
  if (bytes < 2 * kHugePage) return ::operator new(bytes);
  const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
  void* p = std::aligned_alloc(kHugePage, rounded);
  if (!p) throw std::bad_alloc();
  ::madvise(p, rounded, MADV_HUGEPAGE);  // a hint: without huge pages it is ordinary memory
  return p;
}

void freePixels(void* p, std::size_t bytes) noexcept {
  if (bytes < 2 * kHugePage)
    ::operator delete(p);
  else
    std::free(p);
}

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
// A value's top 16 bits (its exponent and 7 bits of mantissa) pick a bucket that knows the
// first threshold at or above its start; no bucket holds more than one, so one or two
// comparisons finish the count.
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
    for (std::uint32_t b = 0; b < kBuckets; ++b)
      first_[b] = static_cast<std::uint8_t>(std::lower_bound(thresholds_.begin(), thresholds_.end(), value(b << 16)) - thresholds_.begin());
  }
  std::uint8_t operator()(float x) const {
    if (!(x > 0.0f)) return 0;  // and NaN, as the formula gives
    if (x >= 1.0f) return 255;
    std::uint32_t u;
    std::memcpy(&u, &x, sizeof u);
    std::size_t code = first_[u >> 16];
    while (code < thresholds_.size() && thresholds_[code] <= x) ++code;
    return static_cast<std::uint8_t>(code);
  }

 private:
  static constexpr std::uint32_t kBuckets = (0x3f800000u >> 16) + 1;  // up to the bucket of 1.0f
  std::array<float, 255> thresholds_{};
  std::array<std::uint8_t, kBuckets> first_{};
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
