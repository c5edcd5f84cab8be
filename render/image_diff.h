#pragma once
// Image comparison for golden-image regression tests and `factstudio diff`.

#include <string>

#include "render/png.h"

namespace render {

struct DiffStats {
  double rmse = 0.0;               ///< root mean square difference over RGBA channels, 0..255
  double psnr = 0.0;               ///< peak signal-to-noise ratio in dB (infinite when identical)
  int maxAbs = 0;                  ///< largest channel difference, 0..255
  double meanAbs = 0.0;            ///< mean channel difference, 0..255
  double fractionDiffering = 0.0;  ///< pixels with any channel differing by more than `threshold`
  double ssim = 1.0;               ///< structural similarity of the luminances (ssim()), 1 when identical
};

/// Throws ImageError when the sizes differ.
DiffStats compare(const Png& a, const Png& b, int threshold = 2);

/// The mean structural similarity (SSIM) of two images' luminances, by its published
/// definition (Wang, Bovik, Sheikh & Simoncelli, IEEE Trans. Image Processing 13(4), 2004):
/// an 11x11 Gaussian window of sigma 1.5, K1 = 0.01, K2 = 0.03, L = 255, averaged over every
/// window that fits the image (a smaller window for images under 11 pixels a side). The
/// luminance is Rec. 601's, of each pixel composited over white. 1 for identical images.
/// Throws ImageError when the sizes differ.
double ssim(const Png& a, const Png& b);

/// A heat map of the per-pixel largest channel difference: black (equal) through red to
/// yellow (differences of `saturateAt` or more).
Png heatMap(const Png& a, const Png& b, int saturateAt = 64);

}  // namespace render
