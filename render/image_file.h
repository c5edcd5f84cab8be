#pragma once
// Image files by their extension: PNG (8-bit sRGB), JPEG (8-bit sRGB, for the web and
// slides), PFM (32-bit float linear RGB, for compositing and measurement), and the vector
// figures SVG and PDF (render/vector_figure.h), whose labels and key are real text.

#include <optional>
#include <string>

#include "render/image.h"

namespace render {

enum class ImageFormat { kPng, kJpeg, kPfm, kSvg, kPdf };

/// The format a file name asks for (.png, .jpg/.jpeg, .pfm, .svg, .pdf; any case), or
/// nothing for another extension.
std::optional<ImageFormat> imageFormatOf(const std::string& path);

/// "png, jpg, pfm, svg, pdf", for error messages.
std::string imageFormatList();

/// Whether the format is a vector figure (the image with the labels as text).
inline bool isVector(ImageFormat f) { return f == ImageFormat::kSvg || f == ImageFormat::kPdf; }

/// Baseline JPEG at quality 95, composited over white. Atomic (output_file.h).
void writeJpeg(const Image& image, const std::string& path, int quality = 95);

/// Portable float map: linear RGB composited over white, little-endian, rows bottom to top
/// as the format has them. Atomic.
void writePfm(const Image& image, const std::string& path);

}  // namespace render
