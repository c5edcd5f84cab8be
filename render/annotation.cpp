#include "render/annotation.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace render {

double PixelBox::distanceTo(double x, double y) const {
  const double dx = std::max({double(x0) - x, 0.0, x - double(x1)});
  const double dy = std::max({double(y0) - y, 0.0, y - double(y1)});
  return std::hypot(dx, dy);
}

int textSizeFor(int width, int height) { return std::max(11, std::min(width, height) / 26); }

namespace {

Rgba rgba(const geometry::Appearance& a, float alpha = 1.0f) { return {a.r, a.g, a.b, alpha}; }
constexpr Rgba kInk = kAnnotationInk;
constexpr Rgba kPaper = kAnnotationPaper;

void blend(Image& image, int x, int y, const Rgba& c, float a) {
  if (x < 0 || y < 0 || x >= image.width() || y >= image.height()) return;
  Rgba& d = image.at(x, y);
  d.r += (c.r - d.r) * a;
  d.g += (c.g - d.g) * a;
  d.b += (c.b - d.b) * a;
  d.a = std::max(d.a, a);
}

void fill(Image& image, const PixelBox& b, const Rgba& c, float a) {
  for (int y = b.y0; y < b.y1; ++y)
    for (int x = b.x0; x < b.x1; ++x) blend(image, x, y, c, a);
}

void frame(Image& image, const PixelBox& b, const Rgba& c) {
  for (int x = b.x0; x < b.x1; ++x) blend(image, x, b.y0, c, 1), blend(image, x, b.y1 - 1, c, 1);
  for (int y = b.y0; y < b.y1; ++y) blend(image, b.x0, y, c, 1), blend(image, b.x1 - 1, y, c, 1);
}

// How much of a box the drawing already covers: a summed-area table of "ink" (pixels that
// are neither background nor transparent), so each candidate place costs four lookups.
class InkMap {
 public:
  explicit InkMap(const Image& image) : w_(image.width()), h_(image.height()), sum_(std::size_t(w_ + 1) * std::size_t(h_ + 1), 0) {
    for (int y = 0; y < h_; ++y)
      for (int x = 0; x < w_; ++x) {
        const Rgba& p = image.at(x, y);
        const int ink = p.a > 0.5f && std::min({p.r, p.g, p.b}) < 0.8f ? 1 : 0;
        at(x + 1, y + 1) = ink + at(x, y + 1) + at(x + 1, y) - at(x, y);
      }
  }
  double fraction(const PixelBox& b) const {
    const int x0 = std::clamp(b.x0, 0, w_), x1 = std::clamp(b.x1, 0, w_), y0 = std::clamp(b.y0, 0, h_), y1 = std::clamp(b.y1, 0, h_);
    const long area = long(b.x1 - b.x0) * long(b.y1 - b.y0);
    if (area <= 0) return 0.0;
    return double(at(x1, y1) - at(x0, y1) - at(x1, y0) + at(x0, y0)) / double(area);
  }

 private:
  long& at(int x, int y) { return sum_[std::size_t(y) * std::size_t(w_ + 1) + std::size_t(x)]; }
  long at(int x, int y) const { return sum_[std::size_t(y) * std::size_t(w_ + 1) + std::size_t(x)]; }
  int w_, h_;
  std::vector<long, PixelAllocator<long>> sum_;  // image-sized: huge pages where there are
};

// Text metrics, from the font's size: where the glyphs of a line reach above and below
// its baseline (subscript digits included), and the halo drawn around them.
struct Metrics {
  int size, ascent, descent, halo;
  explicit Metrics(int s) : size(s), ascent(s), descent(std::max(2, s * 3 / 10)), halo(std::max(1, s / 14)) {}
  int height() const { return ascent + descent + 2 * halo; }
};

// A label's text with a paper-coloured halo, so it reads over the lines it crosses.
void drawText(Image& image, const Font& font, const std::string& text, int x, int baseline, const Metrics& m, const Rgba& colour) {
  for (int dy = -m.halo; dy <= m.halo; ++dy)
    for (int dx = -m.halo; dx <= m.halo; ++dx)
      if (dx || dy) font.draw(image, text, x + dx, baseline + dy, m.size, kPaper);
  font.draw(image, text, x, baseline, m.size, colour);
}

void drawLine(Image& image, double x0, double y0, double x1, double y1, const Rgba& c, int width) {
  const int steps = int(std::ceil(std::hypot(x1 - x0, y1 - y0))) + 1;
  for (int i = 0; i <= steps; ++i) {
    const double t = double(i) / steps, x = x0 + (x1 - x0) * t, y = y0 + (y1 - y0) * t;
    for (int dy = -(width / 2); dy <= width / 2; ++dy)
      for (int dx = -(width / 2); dx <= width / 2; ++dx) blend(image, int(std::lround(x)) + dx, int(std::lround(y)) + dy, c, 0.85f);
  }
}

// The key: headings, then a swatch and a caption per entry, on a pale card.
struct KeyLayout {
  std::vector<geometry::LegendEntry> entries;
  Metrics m{11};
  int padding = 0, line = 0, swatchColumn = 0, width = 0, height = 0;
};

KeyLayout layoutKey(const std::vector<geometry::LegendEntry>& entries, const Font& font, int size, int maxWidth, int maxHeight) {
  KeyLayout k;
  k.entries = entries;
  // Shrink the key's text until the card fits the image (a long list on a small image).
  for (int s = size;; --s) {
    k.m = Metrics(s);
    k.padding = std::max(3, s * 2 / 5);
    k.line = s * 27 / 20;
    k.swatchColumn = s;
    for (const auto& e : entries)
      if (e.swatch == geometry::Swatch::kMark) k.swatchColumn = std::max(k.swatchColumn, font.width(e.mark, s));
    int text = 0;
    for (const auto& e : entries) text = std::max(text, font.width(e.text, s) + (e.swatch == geometry::Swatch::kNone ? 0 : k.swatchColumn + s / 2));
    k.width = 2 * k.padding + text;
    k.height = 2 * k.padding + int(entries.size()) * k.line;
    if ((k.width <= maxWidth && k.height <= maxHeight) || s <= 8) break;
  }
  // Still too wide at the smallest size: captions are cut short, with an ellipsis.
  for (auto& e : k.entries) {
    const int room = maxWidth - 2 * k.padding - (e.swatch == geometry::Swatch::kNone ? 0 : k.swatchColumn + k.m.size / 2);
    if (font.width(e.text, k.m.size) <= room) continue;
    std::string cut = e.text;
    while (!cut.empty() && font.width(cut + "\xE2\x80\xA6", k.m.size) > room) {
      unsigned char last = 0;
      do {  // a whole UTF-8 character: its continuation bytes, then its lead byte
        last = static_cast<unsigned char>(cut.back());
        cut.pop_back();
      } while (!cut.empty() && (last & 0xC0) == 0x80);
    }
    e.text = cut + "\xE2\x80\xA6";
  }
  k.width = std::min(k.width, maxWidth);
  k.height = std::min(k.height, maxHeight);
  return k;
}

// Where each swatch and caption of the key goes in the card `at`.
std::vector<KeyRow> keyRows(const KeyLayout& k, const PixelBox& at) {
  std::vector<KeyRow> rows;
  const int s = k.m.size;
  for (std::size_t i = 0; i < k.entries.size(); ++i) {
    const geometry::LegendEntry& e = k.entries[i];
    const int top = at.y0 + k.padding + int(i) * k.line, baseline = top + (k.line + s * 7 / 10) / 2;
    KeyRow r;
    r.swatch = e.swatch;
    r.look = e.look;
    r.mark = e.mark;
    r.text = e.text;
    r.baseline = baseline;
    r.textX = e.swatch == geometry::Swatch::kNone ? at.x0 + k.padding : at.x0 + k.padding + k.swatchColumn + s / 2;
    r.swatchBox = {at.x0 + k.padding, baseline - s * 3 / 4, at.x0 + k.padding + s, baseline + s / 8};
    rows.push_back(r);
  }
  return rows;
}

void drawKey(Image& image, const std::vector<KeyRow>& rows, const PixelBox& at, int s, const Font& font) {
  fill(image, at, kPaper, kKeyCardOpacity);
  frame(image, at, kKeyFrame);
  for (const KeyRow& r : rows) {
    const PixelBox& sw = r.swatchBox;
    switch (r.swatch) {
      case geometry::Swatch::kSolid: fill(image, sw, rgba(r.look), 1); break;
      case geometry::Swatch::kStriped:
        for (int y = sw.y0; y < sw.y1; ++y)
          for (int x = sw.x0; x < sw.x1; ++x) blend(image, x, y, ((x + y) / std::max(2, s / 5)) % 2 ? rgba(geometry::style::kScrewStripe) : rgba(r.look), 1);
        break;
      case geometry::Swatch::kPlane:
        fill(image, sw, rgba(r.look), 0.45f);
        frame(image, sw, rgba(r.look));
        break;
      case geometry::Swatch::kMark: font.draw(image, r.mark, sw.x0, r.baseline, s, rgba(r.look)); break;
      case geometry::Swatch::kNone: break;
    }
    font.draw(image, r.text, r.textX, r.baseline, s, kInk);
  }
}

}  // namespace

std::pair<int, int> keySize(const std::vector<geometry::LegendEntry>& legend, const Font& font, int width, int height) {
  if (legend.empty()) return {0, 0};
  const int size = textSizeFor(width, height), margin = std::max(2, size / 4);
  const KeyLayout k = layoutKey(legend, font, size, width - 2 * margin, height - 2 * margin);
  return {k.width, k.height};
}

Annotations annotate(Image& image, const geometry::Figure& figure, const Camera& camera, const Font& font, bool draw, const Annotations* previous) {
  const int W = image.width(), H = image.height();
  Annotations out;
  out.textSize = textSizeFor(W, H);
  const Metrics m(out.textSize);
  out.margin = std::max(2, out.textSize / 4);
  out.maxLabelDistance = 5.0 * out.textSize;
  const InkMap ink(image);
  const int gap = std::max(2, out.textSize / 5);

  struct Wanted {
    const geometry::Label* label;
    double x, y;
    bool visible;
  };
  std::vector<Wanted> wanted;
  for (const geometry::Label& l : figure.labels) {
    const fact::Vec3 p = camera.project(l.anchor, W, H);
    const bool visible = p.z() > 0 && std::isfinite(p.x()) && std::isfinite(p.y()) && p.x() >= 0 && p.y() >= 0 && p.x() < W && p.y() < H;
    wanted.push_back({&l, p.x(), p.y(), visible});
  }

  // Labels that find no place join the key, which changes its size: lay out twice.
  std::vector<geometry::LegendEntry> keyEntries = figure.legend;
  for (int pass = 0; pass < 2; ++pass) {
    out.labels.clear();
    out.listed.clear();
    std::vector<geometry::LegendEntry> entries = keyEntries;
    KeyLayout key;
    out.key = {};
    if (!entries.empty()) {
      key = layoutKey(entries, font, out.textSize, W - 2 * out.margin, H - 2 * out.margin);
      // The emptiest corner (top left when they tie).
      const PixelBox corners[] = {{out.margin, out.margin, out.margin + key.width, out.margin + key.height},
                                  {W - out.margin - key.width, out.margin, W - out.margin, out.margin + key.height},
                                  {out.margin, H - out.margin - key.height, out.margin + key.width, H - out.margin},
                                  {W - out.margin - key.width, H - out.margin - key.height, W - out.margin, H - out.margin}};
      double best = std::numeric_limits<double>::infinity();
      for (int c = 0; c < 4; ++c) {
        const double score = ink.fraction(corners[c]) + 0.01 * c;
        if (score < best) best = score, out.key = corners[c];
      }
      // The frame before put a key of this size in a corner: it stays there.
      if (previous && previous->key.x1 - previous->key.x0 == key.width && previous->key.y1 - previous->key.y0 == key.height)
        for (const PixelBox& c : corners)
          if (c.x0 == previous->key.x0 && c.y0 == previous->key.y0) out.key = c;
    }
    std::vector<PixelBox> taken;
    if (out.key.x1 > out.key.x0) taken.push_back(out.key);
    std::vector<geometry::LegendEntry> unplaced;
    // Labels the frame before placed (their anchors barely moved) go first, so that a label
    // new in this frame finds its place around them rather than taking theirs.
    const auto held = [&](const Wanted& w) {
      return previous && w.visible && std::any_of(previous->labels.begin(), previous->labels.end(), [&](const PlacedLabel& p) {
               return p.text == w.label->text && std::hypot(w.x - p.anchorX, w.y - p.anchorY) <= kLabelHold * m.size;
             });
    };
    std::vector<std::size_t> order;
    for (int pick = 0; pick < 2; ++pick)
      for (std::size_t i = 0; i < wanted.size(); ++i)
        if (held(wanted[i]) == (pick == 0)) order.push_back(i);
    for (const std::size_t i : order) {
      const Wanted& w = wanted[i];
      const int tw = font.width(w.label->text, m.size) + 2 * m.halo, th = m.height();
      PixelBox chosen;
      double bestScore = std::numeric_limits<double>::infinity(), bestDistance = 0;
      // Free for a label: inside the image, near enough its anchor, clear of what is
      // placed, and hiding no other label's anchor.
      const auto freeFor = [&](const PixelBox& b) {
        if (!b.inside(W, H, out.margin) || b.distanceTo(w.x, w.y) > out.maxLabelDistance) return false;
        const PixelBox padded{b.x0 - gap, b.y0 - gap, b.x1 + gap, b.y1 + gap};
        if (std::any_of(taken.begin(), taken.end(), [&](const PixelBox& t) { return t.overlaps(padded); })) return false;
        for (std::size_t j = 0; j < wanted.size(); ++j)
          if (j != i && wanted[j].visible && padded.distanceTo(wanted[j].x, wanted[j].y) < 0.5) return false;
        return true;
      };
      if (w.visible && previous) {
        // Where the frame before put it, moved with its anchor, if the anchor moved little.
        for (const PlacedLabel& p : previous->labels) {
          if (p.text != w.label->text || std::hypot(w.x - p.anchorX, w.y - p.anchorY) > kLabelHold * m.size) continue;
          const int dx = int(std::lround(w.x - p.anchorX)), dy = int(std::lround(w.y - p.anchorY));
          const PixelBox b{p.box.x0 + dx, p.box.y0 + dy, p.box.x1 + dx, p.box.y1 + dy};
          if (b.x1 - b.x0 == tw && b.y1 - b.y0 == th && freeFor(b)) {
            chosen = b;
            bestScore = 0;
            bestDistance = p.leader ? 2.0 * m.size : 0.0;
          }
          break;
        }
      }
      if (w.visible && bestScore == std::numeric_limits<double>::infinity()) {
        for (int ring = 0; ring < 6; ++ring) {
          const double d = 0.3 * m.size + ring * 0.75 * m.size;
          const int directions = ring == 0 ? 8 : 16;
          for (int k = 0; k < directions; ++k) {
            const double angle = -M_PI / 4 + 2 * M_PI * k / directions;  // up and to the right first
            const double c = std::cos(angle), s = std::sin(angle);
            const double cx = w.x + c * (d + 0.5 * tw), cy = w.y + s * (d + 0.5 * th);
            const PixelBox b{int(std::lround(cx - 0.5 * tw)), int(std::lround(cy - 0.5 * th)), int(std::lround(cx - 0.5 * tw)) + tw, int(std::lround(cy - 0.5 * th)) + th};
            if (!freeFor(b)) continue;
            const double score = d / m.size + 4.0 * ink.fraction(b) + 0.02 * k;
            if (score < bestScore) bestScore = score, chosen = b, bestDistance = d;
          }
        }
      }
      if (bestScore == std::numeric_limits<double>::infinity()) {
        out.listed.push_back(w.label->text);
        unplaced.push_back({w.visible ? "has no room beside what it names" : "names something outside the image", w.label->look, geometry::Swatch::kMark, w.label->text});
        continue;
      }
      taken.push_back(chosen);
      out.labels.push_back({w.label->text, chosen, w.x, w.y, bestDistance > 1.2 * m.size, w.label->look, chosen.x0 + m.halo, chosen.y0 + m.halo + m.ascent});
    }
    if (pass == 1 || unplaced.empty()) {
      if (out.key.x1 > out.key.x0) {
        out.keyRows = keyRows(key, out.key);
        out.keyTextSize = key.m.size;
        if (draw) drawKey(image, out.keyRows, out.key, key.m.size, font);
      }
      break;
    }
    keyEntries = figure.legend;
    keyEntries.insert(keyEntries.end(), unplaced.begin(), unplaced.end());
  }
  out.labelHalo = m.halo;
  if (!draw) return out;
  for (const PlacedLabel& p : out.labels) {
    const Rgba colour = rgba(p.look);
    if (p.leader) {
      const double tx = std::clamp(p.anchorX, double(p.box.x0), double(p.box.x1)), ty = std::clamp(p.anchorY, double(p.box.y0), double(p.box.y1));
      drawLine(image, p.anchorX, p.anchorY, tx, ty, colour, std::max(1, m.size / 16));
    }
    drawText(image, font, p.text, p.textX, p.baseline, m, colour);
  }
  return out;
}

}  // namespace render
