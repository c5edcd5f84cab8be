#pragma once
// A figure for papers: the rendered image, and over it the labels and the key as real
// text and shapes, laid out exactly where annotate() would have drawn them. SVG is written
// here; PDF is that SVG converted by librsvg (rsvg-convert), which embeds the font.

#include <string>

#include "render/annotation.h"
#include "render/image.h"

namespace render {

/// The SVG document: `plain` (rendered without annotations) embedded as a PNG, then the
/// key's card, swatches and captions, and each label with its paper halo and leader line,
/// in DejaVu Sans at the sizes annotate() chose. `title` becomes the document's title.
/// With `dpi` > 0 its width and height are physical (inches: pixels / dpi), and so is the
/// PDF page made from it.
std::string svgFigure(const Image& plain, const Annotations& annotations, const std::string& title, bool alpha = false, double dpi = 0);

/// svgFigure written to `path` (atomically).
void writeSvgFigure(const Image& plain, const Annotations& annotations, const std::string& title, const std::string& path, bool alpha = false, double dpi = 0);

/// The same figure as PDF, through rsvg-convert (Debian's librsvg2-bin). Throws
/// RenderError when rsvg-convert is missing or fails, ImageError when the file cannot be
/// written.
void writePdfFigure(const Image& plain, const Annotations& annotations, const std::string& title, const std::string& path, bool alpha = false, double dpi = 0);

}  // namespace render
