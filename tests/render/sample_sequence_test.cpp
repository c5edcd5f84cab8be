// The tracer's sample sequences: stratified per pass and per render, decorrelated between
// pairs of dimensions, and a function of pixel, seed, index and dimension alone.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <set>
#include <vector>

#include "render/sample_sequence.h"

using render::sampling::sequencePoint;
using render::sampling::UnitPair;

namespace {

// Whether points first..first+n-1 (n = 2^m) put one point in every elementary interval of
// every shape 2^a x 2^(m-a) of the unit square: a (0,m,2)-net.
bool isNet(std::uint32_t key, std::uint32_t dimension, std::uint32_t first, int m) {
  const int n = 1 << m;
  for (int a = 0; a <= m; ++a) {
    const int across = 1 << a, up = 1 << (m - a);
    std::vector<int> count(static_cast<std::size_t>(n), 0);
    for (int k = 0; k < n; ++k) {
      const UnitPair p = sequencePoint(key, first + static_cast<std::uint32_t>(k), dimension);
      if (!(p.u >= 0.0f && p.u < 1.0f && p.v >= 0.0f && p.v < 1.0f)) return false;
      ++count[static_cast<std::size_t>(int(p.u * float(across)) * up + int(p.v * float(up)))];
    }
    for (int c : count)
      if (c != 1) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("Sample sequences: each pass of four, and the first 16 and 256 samples, are stratified nets", "[render][sampling]") {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const std::uint32_t key = static_cast<std::uint32_t>(rng()), dimension = static_cast<std::uint32_t>(rng() % 17);
    INFO("key " << key << ", dimension " << dimension);
    for (std::uint32_t pass = 0; pass < 8; ++pass) CHECK(isNet(key, dimension, 4 * pass, 2));
    CHECK(isNet(key, dimension, 0, 4));
    CHECK(isNet(key, dimension, 16, 4));
    if (trial < 20) CHECK(isNet(key, dimension, 0, 8));
  }
}

TEST_CASE("Sample sequences: the pairs of one sample are uncorrelated, and pixels differ", "[render][sampling]") {
  // Over 40,000 pixels x 16 samples the correlation of any two coordinates of different
  // pairs is at the level of chance (1/sqrt(640,000) ~ 0.00125): below 0.01.
  const int pixels = 40000, samples = 16;
  for (std::uint32_t d1 : {0u, 1u, 2u})
    for (std::uint32_t d2 : {1u, 2u, 3u}) {
      if (d2 <= d1) continue;
      double su = 0, sv = 0, suu = 0, svv = 0, suv = 0, n = 0;
      for (int p = 0; p < pixels; ++p)
        for (int k = 0; k < samples; ++k) {
          const std::uint32_t key = render::sampling::pixelKey(static_cast<std::uint32_t>(p), 1);
          const double a = sequencePoint(key, static_cast<std::uint32_t>(k), d1).u, b = sequencePoint(key, static_cast<std::uint32_t>(k), d2).u;
          su += a, sv += b, suu += a * a, svv += b * b, suv += a * b, ++n;
        }
      const double cov = suv / n - su / n * sv / n, corr = cov / std::sqrt((suu / n - su / n * su / n) * (svv / n - sv / n * sv / n));
      INFO("pairs " << d1 << " and " << d2);
      CHECK(std::abs(corr) < 0.01);
      CHECK(su / n == Approx(0.5).margin(0.002));
    }
  // Neighbouring pixels and other seeds draw other points.
  std::set<float> firsts;
  for (std::uint32_t p = 0; p < 1000; ++p) firsts.insert(sequencePoint(render::sampling::pixelKey(p, 1), 0, 0).u);
  for (std::uint32_t seed = 2; seed < 100; ++seed) firsts.insert(sequencePoint(render::sampling::pixelKey(0, seed), 0, 0).u);
  CHECK(firsts.size() > 1090);
}

TEST_CASE("Sobol's second dimension by bytes equals the bit-by-bit definition", "[render][sampling]") {
  const auto bitByBit = [](std::uint32_t k) {
    std::uint32_t r = 0;
    for (std::uint32_t v = 1u << 31; k; k >>= 1, v ^= v >> 1)
      if (k & 1) r ^= v;
    return r;
  };
  std::mt19937 rng(3);
  for (int i = 0; i < 10000; ++i) {
    const std::uint32_t k = i < 5000 ? static_cast<std::uint32_t>(i) : static_cast<std::uint32_t>(rng());
    REQUIRE(render::sampling::sobol2(k) == bitByBit(k));
  }
  // Its first points, as tables of the sequence list them: 0, 1/2, 3/4, 1/4, 5/8...
  CHECK(render::sampling::sobol2(1) == 0x80000000u);
  CHECK(render::sampling::sobol2(2) == 0xC0000000u);
  CHECK(render::sampling::sobol2(3) == 0x40000000u);
  CHECK(render::sampling::sobol2(4) == 0xA0000000u);
}
