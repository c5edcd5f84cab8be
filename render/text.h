#pragma once
// Text on images (labels and legends) with a real font through FreeType. The default font
// is DejaVu Sans from Debian's fonts-dejavu-core; FACT_FONT may name another TrueType file.

#include <memory>
#include <string>

#include "render/image.h"

namespace render {

class Font {
 public:
  /// Loads `path`, or the default font when empty. Throws RenderError when not found.
  explicit Font(const std::string& path = "");
  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  /// Draws UTF-8 `text` with its baseline starting at pixel (x, y), `size` pixels high.
  void draw(Image& image, const std::string& text, int x, int y, int size, const Rgba& color) const;
  /// Width in pixels of `text` at `size`.
  int width(const std::string& text, int size) const;

  /// The default font file: FACT_FONT, else DejaVu Sans where Debian installs it.
  static std::string defaultPath();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace render
