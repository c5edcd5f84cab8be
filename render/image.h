#pragma once
// A linear-light RGBA image, the renderers' common output, and its 8-bit sRGB encoding.

#include <cstdint>
#include <vector>

namespace render {

struct Rgba {
  float r = 0, g = 0, b = 0, a = 1;
};

/// Memory for large pixel buffers in transparent huge pages where the kernel offers them
/// (madvise): a 1280x720 image is then eight page faults instead of some 3,600, which
/// matter where faults are slow (virtual machines). Small buffers come from operator new.
void* allocatePixels(std::size_t bytes);
void freePixels(void* p, std::size_t bytes) noexcept;

template <typename T>
struct PixelAllocator {
  using value_type = T;
  PixelAllocator() = default;
  template <typename U>
  PixelAllocator(const PixelAllocator<U>&) {}
  T* allocate(std::size_t n) { return static_cast<T*>(allocatePixels(n * sizeof(T))); }
  void deallocate(T* p, std::size_t n) noexcept { freePixels(p, n * sizeof(T)); }
  template <typename U>
  bool operator==(const PixelAllocator<U>&) const { return true; }
  template <typename U>
  bool operator!=(const PixelAllocator<U>&) const { return false; }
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
  std::vector<Rgba, PixelAllocator<Rgba>> pixels_;
};

/// The sRGB transfer function (IEC 61966-2-1) of a linear value, clamped to [0, 1].
float linearToSrgb(float linear);
/// The 8-bit code of linearToSrgb(linear), by table (the same bytes, without a pow).
std::uint8_t linearToSrgb8(float linear);

}  // namespace render
