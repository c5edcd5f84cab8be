#pragma once
// A linear-light RGBA image, the renderers' common output, and its 8-bit sRGB encoding.

#include <cstdint>
#include <vector>

namespace render {

struct Rgba {
  float r = 0, g = 0, b = 0, a = 1;
};

class Image {
 public:
  Image(int width, int height);  ///< throws std::invalid_argument for a size <= 0
  int width() const { return width_; }
  int height() const { return height_; }
  Rgba& at(int x, int y) { return pixels_[static_cast<std::size_t>(y) * width_ + x]; }
  const Rgba& at(int x, int y) const { return pixels_[static_cast<std::size_t>(y) * width_ + x]; }
  /// Row-major 8-bit sRGB RGBA bytes, as a PNG encoder wants them.
  std::vector<std::uint8_t> toSrgb8() const;

 private:
  int width_, height_;
  std::vector<Rgba> pixels_;
};

/// The sRGB transfer function (IEC 61966-2-1) of a linear value, clamped to [0, 1].
float linearToSrgb(float linear);
/// The 8-bit code of linearToSrgb(linear), by table (the same bytes, without a pow).
std::uint8_t linearToSrgb8(float linear);

}  // namespace render
