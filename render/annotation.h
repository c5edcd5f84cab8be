#pragma once
// The text a figure carries, laid out on its image: a label beside each thing it names
// (T₁ by its axis, W₁ by its constraint line, "AFS" on the plane) and a colour key. Labels
// never touch each other, the key or the image's edge; a label pushed away from what it
// names gets a leader line, and one that finds no place is listed in the key instead.
// Text scales with the image, so a thumbnail's key stays legible.

#include <string>
#include <utility>
#include <vector>

#include "geometry/figure.h"
#include "render/camera.h"
#include "render/image.h"
#include "render/text.h"  // Font

namespace render {

/// A rectangle of pixels, [x0, x1) x [y0, y1).
struct PixelBox {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool overlaps(const PixelBox& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
  /// Inside a width x height image with `margin` pixels to spare on every side.
  bool inside(int width, int height, int margin) const { return x0 >= margin && y0 >= margin && x1 <= width - margin && y1 <= height - margin; }
  /// Pixels from (x, y) to the nearest point of the box (0 inside it).
  double distanceTo(double x, double y) const;
};

struct PlacedLabel {
  std::string text;
  PixelBox box;
  double anchorX = 0, anchorY = 0;  ///< where what it names lands in the image
  bool leader = false;               ///< drawn with a line back to its anchor
  geometry::Appearance look;
  int textX = 0, baseline = 0;       ///< where its text starts, inside the box's halo
};

/// One line of the key as laid out: its swatch and its caption.
struct KeyRow {
  geometry::Swatch swatch = geometry::Swatch::kSolid;
  geometry::Appearance look;
  PixelBox swatchBox;
  std::string mark;  ///< kMark: the text drawn as the swatch
  std::string text;
  int textX = 0, baseline = 0;
};

/// What annotate() drew, for tests and for whoever places more on the image.
struct Annotations {
  int textSize = 0;                 ///< pixels
  double maxLabelDistance = 0;      ///< no label is farther (pixels) from its anchor
  int margin = 0;                   ///< pixels kept free at the image's edge
  PixelBox key;                     ///< empty (x0 == x1) when there is no key
  std::vector<PlacedLabel> labels;
  std::vector<std::string> listed;  ///< labels that found no place, listed in the key
  int labelHalo = 0;                ///< pixels of paper around each label's letters
  int keyTextSize = 0;              ///< the key's text may be smaller than the labels'
  std::vector<KeyRow> keyRows;
};

/// The paper colour of the page and of the key's card (drawn at kKeyCardOpacity), the
/// key's frame, and the ink of its captions: the vector figure uses the same.
constexpr Rgba kAnnotationPaper{1.0f, 1.0f, 1.0f, 1.0f};
constexpr Rgba kAnnotationInk{0.02f, 0.02f, 0.02f, 1.0f};
constexpr Rgba kKeyFrame{0.55f, 0.55f, 0.55f, 1.0f};
constexpr float kKeyCardOpacity = 0.88f;

/// The text size for an image: about a 26th of its smaller side, never under 11 px.
int textSizeFor(int width, int height);

/// The size in pixels (width, height) of the key annotate() draws for `legend` on a
/// width x height image, so that a camera can leave room for it.
std::pair<int, int> keySize(const std::vector<geometry::LegendEntry>& legend, const Font& font, int width, int height);

/// Lays out the figure's labels and key on `image` (rendered through `camera`), and draws
/// them on it unless `draw` is false (a vector figure sets them as text instead). Places
/// avoid the drawing where they can: a label's place is chosen among many around its
/// anchor for the least ink under it, and the key takes the emptiest corner.
///
/// With `previous` (the frame before, in an animation), a label whose anchor moved less than
/// kLabelHold text sizes keeps its place beside the anchor where that place is still free,
/// and a key of the same size keeps its corner: labels do not jump between the frames of a
/// still camera as the ink under them changes.
Annotations annotate(Image& image, const geometry::Figure& figure, const Camera& camera, const Font& font, bool draw = true,
                     const Annotations* previous = nullptr);

/// How far (in text sizes) an anchor may move between frames with its label kept beside it.
constexpr double kLabelHold = 0.5;

/// annotate() for the frames of an animation, in order: each frame's layout starts from the
/// one before.
class FrameAnnotator {
 public:
  Annotations operator()(Image& image, const geometry::Figure& figure, const Camera& camera, const Font& font) {
    last_ = annotate(image, figure, camera, font, true, started_ ? &last_ : nullptr);
    started_ = true;
    return last_;
  }

 private:
  Annotations last_;
  bool started_ = false;
};

}  // namespace render
