#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>

#include "render/image.h"

TEST_CASE("linearToSrgb: the IEC 61966-2-1 curve at its known points", "[image]") {
  using Catch::Matchers::WithinAbs;
  CHECK_THAT(render::linearToSrgb(0.0f), WithinAbs(0.0, 1e-7));
  CHECK_THAT(render::linearToSrgb(1.0f), WithinAbs(1.0, 1e-6));
  CHECK_THAT(render::linearToSrgb(0.18f), WithinAbs(0.4614, 1e-3));  // 18% grey encodes to ~118/255
  CHECK_THAT(render::linearToSrgb(2.0f), WithinAbs(1.0, 1e-6));     // clamped
}

TEST_CASE("Image: encodes to sRGB bytes and refuses absurd sizes", "[image]") {
  render::Image img(2, 1);
  img.at(1, 0) = {1.0f, 0.18f, 0.0f, 0.5f};
  const auto bytes = img.toSrgb8();
  REQUIRE(bytes.size() == 8);
  CHECK(bytes[4] == 255);
  CHECK(bytes[5] == 118);
  CHECK(bytes[7] == 128);
  CHECK_THROWS_AS(render::Image(0, 10), std::invalid_argument);
  CHECK_THROWS_AS(render::Image(100000, 10), std::invalid_argument);
}

TEST_CASE("linearToSrgb8: the table gives the formula's bytes, at every threshold and across [0, 1]", "[image]") {
  const auto formula = [](float x) { return static_cast<std::uint8_t>(std::lround(render::linearToSrgb(x) * 255.0f)); };
  const auto value = [](std::uint32_t u) {
    float f;
    std::memcpy(&f, &u, sizeof f);
    return f;
  };
  std::uint32_t one;
  const float f1 = 1.0f;
  std::memcpy(&one, &f1, sizeof one);
  int mismatches = 0, checked = 0;
  // Every 101st float from 0 to 1 (about ten million), and each one just past the end.
  for (std::uint32_t u = 0; u <= one; u += 101, ++checked) mismatches += render::linearToSrgb8(value(u)) != formula(value(u));
  CHECK(checked > 10'000'000);
  CHECK(mismatches == 0);
  // Around each code's first float, where a table would go wrong if anywhere.
  for (int k = 1; k <= 255; ++k) {
    std::uint32_t lo = 0, hi = one;
    while (hi - lo > 1) {
      const std::uint32_t mid = lo + (hi - lo) / 2;
      (formula(value(mid)) >= k ? hi : lo) = mid;
    }
    for (std::uint32_t u = hi - 2; u <= hi + 2; ++u) CHECK(render::linearToSrgb8(value(u)) == formula(value(u)));
  }
  CHECK(render::linearToSrgb8(-1.0f) == 0);
  CHECK(render::linearToSrgb8(3.0f) == 255);
  CHECK(render::linearToSrgb8(std::nanf("")) == formula(std::nanf("")));
}
