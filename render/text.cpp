#include "render/text.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <vector>

#include "render/ray_tracer.h"

namespace render {

namespace {
// UTF-8 to code points (invalid bytes become U+FFFD).
std::vector<char32_t> decode(const std::string& s) {
  std::vector<char32_t> out;
  for (std::size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    int extra = c < 0x80 ? 0 : (c >> 5) == 6 ? 1 : (c >> 4) == 14 ? 2 : (c >> 3) == 30 ? 3 : -1;
    if (extra < 0 || i + static_cast<std::size_t>(extra) >= s.size() + (extra == 0 ? 1 : 0)) {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    char32_t cp = extra == 0 ? c : c & (0x3F >> extra);
    for (int k = 1; k <= extra; ++k) cp = (cp << 6) | (static_cast<unsigned char>(s[i + static_cast<std::size_t>(k)]) & 0x3F);
    out.push_back(cp);
    i += static_cast<std::size_t>(extra) + 1;
  }
  return out;
}
}  // namespace

struct Font::Impl {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  mutable std::mutex mutex;  // FreeType faces are not thread-safe
};

std::string Font::defaultPath() {
  if (const char* env = std::getenv("FACT_FONT")) return env;
  for (const char* p : {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf", "/usr/share/fonts/TTF/DejaVuSans.ttf"})
    if (std::filesystem::exists(p)) return p;
  return "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
}

Font::Font(const std::string& path) : impl_(std::make_unique<Impl>()) {
  const std::string file = path.empty() ? defaultPath() : path;
  if (FT_Init_FreeType(&impl_->library)) throw RenderError("cannot start FreeType");
  if (FT_New_Face(impl_->library, file.c_str(), 0, &impl_->face)) {
    FT_Done_FreeType(impl_->library);
    throw RenderError(file + ": cannot load the font (install fonts-dejavu-core, or set FACT_FONT to a TrueType file)");
  }
}

Font::~Font() {
  if (impl_->face) FT_Done_Face(impl_->face);
  if (impl_->library) FT_Done_FreeType(impl_->library);
}

int Font::width(const std::string& text, int size) const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  FT_Set_Pixel_Sizes(impl_->face, 0, static_cast<FT_UInt>(size));
  long w = 0;
  for (char32_t cp : decode(text))
    if (!FT_Load_Char(impl_->face, cp, FT_LOAD_DEFAULT)) w += impl_->face->glyph->advance.x >> 6;
  return static_cast<int>(w);
}

void Font::draw(Image& image, const std::string& text, int x, int y, int size, const Rgba& color) const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  FT_Set_Pixel_Sizes(impl_->face, 0, static_cast<FT_UInt>(size));
  int penX = x;
  for (char32_t cp : decode(text)) {
    if (FT_Load_Char(impl_->face, cp, FT_LOAD_RENDER)) continue;
    const FT_GlyphSlot g = impl_->face->glyph;
    for (unsigned row = 0; row < g->bitmap.rows; ++row)
      for (unsigned col = 0; col < g->bitmap.width; ++col) {
        const int px = penX + g->bitmap_left + static_cast<int>(col), py = y - g->bitmap_top + static_cast<int>(row);
        if (px < 0 || py < 0 || px >= image.width() || py >= image.height()) continue;
        const float a = color.a * g->bitmap.buffer[row * static_cast<unsigned>(g->bitmap.pitch) + col] / 255.0f;
        Rgba& dst = image.at(px, py);
        dst.r += (color.r - dst.r) * a;
        dst.g += (color.g - dst.g) * a;
        dst.b += (color.b - dst.b) * a;
        dst.a = std::max(dst.a, a);
      }
    penX += static_cast<int>(g->advance.x >> 6);
  }
}

}  // namespace render
