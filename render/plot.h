#pragma once
// Line plots for reports (the pressure sweep's rotation and displacement), drawn once and
// written two ways: SVG for papers, PNG for anything that shows images; the data behind
// them goes out as CSV. Ticks fall on round values, 1, 2 or 5 times a power of ten, and
// an axis whose data is zero to rounding is drawn as a flat zero line rather than noise
// blown up to fill it.

#include <string>
#include <utility>
#include <vector>

#include "render/image.h"
#include "render/text.h"

namespace render {

struct PlotSeries {
  std::string label;   ///< beside the curve's end (empty: none)
  std::string colour;  ///< "#rrggbb"
  bool dashed = false, dots = false;  ///< dots: points only (measurements)
  std::vector<std::pair<double, double>> points;
};

struct PlotPanel {
  std::string title, xLabel;  ///< with their units
  std::vector<PlotSeries> series;
  /// |y| below this is zero: the panel's rounding (a rotation of 1e-22 rad is no rotation).
  double zeroBelow = 0.0;
  /// The x axis starts at zero (a sweep from rest); false: it spans the data alone (a histogram).
  bool xFromZero = true;
};

struct Plot {
  std::vector<PlotPanel> panels;  ///< stacked top to bottom, sharing nothing but the width
  std::vector<std::pair<std::string, std::string>> key;  ///< text and colour, along the bottom
  int width = 760, panelHeight = 300;
};

/// Round tick values covering [lo, hi]: multiples of a step of 1, 2 or 5 x 10^n, about
/// `count` of them.
std::vector<double> niceTicks(double lo, double hi, int count = 4);

/// A tick value as printed: the shortest of %g that tells the ticks apart.
std::string tickText(double value, double step);

std::string plotSvg(const Plot& plot, const Font& font);
Image plotImage(const Plot& plot, const Font& font);

}  // namespace render
