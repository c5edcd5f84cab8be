#pragma once
// PNG files. Writes go to a temporary file beside the target and are renamed into place,
// so a failed or interrupted run never leaves a broken PNG.

#include <stdexcept>
#include <cstdint>
#include <string>
#include <vector>

#include "render/image.h"

namespace render {

class ImageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// How hard zlib works: kSmall (its default, for files that are kept) or kFast (level 1,
/// for images redrawn often and read once, like the studio loop's preview).
enum class PngEffort { kSmall, kFast };

/// 8-bit sRGB RGB bytes of `image` composited on white, row-major: what writePng stores.
std::vector<std::uint8_t> srgbOverWhite(const Image& image);

/// 8-bit sRGB RGBA (alpha kept when `withAlpha`, else RGB on white). Throws ImageError.
/// With `dpi` > 0 the file says its physical size (a pHYs chunk of that many pixels per
/// inch), so that a journal's or a word processor's import places it at that size.
void writePng(const Image& image, const std::string& path, bool withAlpha = false, PngEffort effort = PngEffort::kSmall, double dpi = 0);

/// 8-bit RGBA pixels of a PNG file, as stored (no colour conversion).
/// The same PNG file's bytes, in memory (for an image embedded in an SVG figure).
std::string encodePng(const Image& image, bool withAlpha = false);

struct Png {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;
};
/// The largest PNG readPng decodes: as large a side as a render may have, and at most this
/// many pixels (1 GiB of RGBA).
inline constexpr std::uint32_t kMaxPngSide = 16384;
inline constexpr std::uint64_t kMaxPngPixels = 268'435'456;
/// Throws ImageError naming the file for a missing, unreadable or corrupt file, or one
/// whose header claims more pixels than the limits above (checked before decoding).
Png readPng(const std::string& path);
/// Writes raw 8-bit RGBA pixels (used for heat maps).
void writePng(const Png& png, const std::string& path);

}  // namespace render
