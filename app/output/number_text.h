#pragma once
// Numbers as the reports print them: four decimals, as the paper's tables do, except that a
// value too small for them is not shown as zero. Only round-off (below 1e-12 of the
// scene's unit, or a component far below the rest of its vector) prints as 0.

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace app {

/// `v` with `digits` decimals; when that would show fewer than two significant digits of a
/// value that is not round-off, four significant digits in exponent form ("3.142e-05").
inline std::string decimalText(double v, int digits = 4, double scale = 0.0) {
  const double a = std::abs(v);
  if (a < 1e-12 || (scale > 0.0 && a < 1e-9 * scale)) return fmt::format("{:.{}f}", 0.0, digits);
  if (a < std::pow(10.0, 1 - digits)) return fmt::format("{:.3e}", v);
  return fmt::format("{:.{}f}", v, digits);
}

/// "(x, y, z)": each component by decimalText, round-off judged against the largest.
inline std::string vectorText(const std::vector<double>& v, int digits = 4) {
  double scale = 0.0;
  for (double x : v) scale = std::max(scale, std::abs(x));
  std::string out = "(";
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + decimalText(v[i], digits, scale);
  return out + ")";
}

}  // namespace app
