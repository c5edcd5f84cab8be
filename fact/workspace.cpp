#include "fact/workspace.h"

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

namespace fact {

Eigen::VectorXd kroneckerPoint(std::uint64_t index, int dims) {
  // phi_d: the positive root of x^(d+1) = x + 1, by fixed-point iteration (it contracts),
  // once per dimension count.
  static const std::array<double, 129> table = [] {
    std::array<double, 129> t{};
    for (int d = 1; d < 129; ++d) {
      double x = 2.0;
      for (int k = 0; k < 200; ++k) x = std::pow(1.0 + x, 1.0 / (d + 1));
      t[static_cast<std::size_t>(d)] = x;
    }
    return t;
  }();
  double phi = 2.0;
  if (dims < 129) {
    phi = table[static_cast<std::size_t>(std::max(dims, 1))];
  } else {
    for (int k = 0; k < 200; ++k) phi = std::pow(1.0 + phi, 1.0 / (dims + 1));
  }
  Eigen::VectorXd x(dims);
  double step = 1.0;
  for (int k = 0; k < dims; ++k) {
    step /= phi;
    // index * step in long double keeps the fractional part exact enough for 2^40 points.
    const long double v = 0.5L + static_cast<long double>(index) * static_cast<long double>(step);
    x[k] = static_cast<double>(v - std::floor(v));
  }
  return x;
}

namespace {

__extension__ typedef unsigned __int128 Key;

// The Hilbert index of cell coordinates `x` (b bits each) in d dimensions: the coordinates
// are turned into the curve's "transposed" index by undoing the curve's reflections and
// exchanges level by level, then Gray-decoded, then their bits interleaved (Skilling,
// "Programming the Hilbert curve", AIP Conf. Proc. 707, 2004).
Key hilbertKey(std::vector<std::uint32_t> x, int bits) {
  const int d = static_cast<int>(x.size());
  for (std::uint32_t q = 1u << (bits - 1); q > 1; q >>= 1) {
    const std::uint32_t lower = q - 1;
    for (int i = 0; i < d; ++i) {
      if (x[i] & q) {
        x[0] ^= lower;
      } else {
        const std::uint32_t swap = (x[0] ^ x[i]) & lower;
        x[0] ^= swap;
        x[i] ^= swap;
      }
    }
  }
  for (int i = 1; i < d; ++i) x[i] ^= x[i - 1];
  std::uint32_t flip = 0;
  for (std::uint32_t q = 1u << (bits - 1); q > 1; q >>= 1)
    if (x[d - 1] & q) flip ^= q - 1;
  for (int i = 0; i < d; ++i) x[i] ^= flip;
  Key key = 0;
  for (int b = bits - 1; b >= 0; --b)
    for (int i = 0; i < d; ++i) key = (key << 1) | ((x[i] >> b) & 1u);
  return key;
}

}  // namespace

std::vector<std::size_t> hilbertOrder(std::size_t n, int d, const std::function<Eigen::VectorXd(std::size_t, int)>& point) {
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  if (d == 0 || n < 2) return order;
  const int bits = std::max(1, std::min(16, 128 / d));
  const double cells = std::ldexp(1.0, bits);
  std::vector<Key> keys(n);
  std::vector<std::uint32_t> x(static_cast<std::size_t>(d));
  for (std::size_t j = 0; j < n; ++j) {
    const Eigen::VectorXd p = point(j, d);
    for (int i = 0; i < d; ++i) {
      const double c = std::floor(std::clamp(p[i], 0.0, 1.0) * cells);
      x[static_cast<std::size_t>(i)] = static_cast<std::uint32_t>(std::min(c, cells - 1));
    }
    keys[j] = hilbertKey(x, bits);
  }
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return keys[a] < keys[b]; });
  return order;
}

std::vector<std::size_t> hilbertOrder(const Eigen::MatrixXd& points) {
  return hilbertOrder(static_cast<std::size_t>(points.cols()), static_cast<int>(points.rows()),
                      [&](std::size_t j, int) -> Eigen::VectorXd { return points.col(static_cast<Eigen::Index>(j)); });
}

std::vector<std::size_t> serpentineOrder(int n, int dims) {
  // The snake through the grid: the last coordinate counts up; below it, the snake of one
  // dimension less runs forward, then backward, as that coordinate steps (so each step
  // joins two neighbours, and where the coordinate steps, the rest stays put).
  const auto levels = static_cast<std::size_t>(n);
  std::vector<std::size_t> below(static_cast<std::size_t>(dims) + 1, 1);
  for (int k = 1; k <= dims; ++k) below[static_cast<std::size_t>(k)] = below[static_cast<std::size_t>(k) - 1] * levels;
  const std::size_t total = below[static_cast<std::size_t>(dims)];
  std::vector<std::size_t> out;
  out.reserve(total);
  for (std::size_t r = 0; r < total; ++r) {
    std::size_t rest = r, index = 0;
    for (int k = dims - 1; k >= 0; --k) {
      const std::size_t span = below[static_cast<std::size_t>(k)];
      const std::size_t digit = rest / span;
      rest %= span;
      if (digit % 2 == 1) rest = span - 1 - rest;
      index += digit * span;
    }
    out.push_back(index);
  }
  return out;
}

double zonotopeVolume(const Eigen::Matrix3Xd& g) {
  const Eigen::Index m = g.cols();
  double v = 0.0;
  for (Eigen::Index i = 0; i < m; ++i)
    for (Eigen::Index j = i + 1; j < m; ++j)
      for (Eigen::Index k = j + 1; k < m; ++k) {
        Eigen::Matrix3d M;
        M << g.col(i), g.col(j), g.col(k);
        v += std::abs(M.determinant());
      }
  return v;
}

}  // namespace fact
