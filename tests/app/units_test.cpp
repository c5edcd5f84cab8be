#include <catch2/catch.hpp>

#include "app/output/number_text.h"
#include "app/scene/units.h"

using app::Dimension;
using app::parseQuantity;
using app::UnitSystem;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinRel;

TEST_CASE("parseQuantity: explicit units convert to SI", "[units]") {
  const UnitSystem si;
  CHECK_THAT(parseQuantity("316 kPa", Dimension::Pressure, si), WithinRel(316e3, 1e-15));
  CHECK_THAT(parseQuantity("1 psi", Dimension::Pressure, si), WithinRel(6894.757293168, 1e-12));
  CHECK_THAT(parseQuantity("2 in", Dimension::Length, si), WithinRel(0.0508, 1e-15));
  CHECK_THAT(parseQuantity("0.0118 lbf", Dimension::Force, si), WithinRel(0.0118 * 4.4482216152605, 1e-15));
  CHECK_THAT(parseQuantity("90 deg", Dimension::Angle, si), WithinRel(M_PI / 2, 1e-15));
  CHECK_THAT(parseQuantity("68 GPa", Dimension::Pressure, si), WithinRel(68e9, 1e-15));
  CHECK_THAT(parseQuantity("3 lbf*in", Dimension::Moment, si), WithinRel(3 * 4.4482216152605 * 0.0254, 1e-15));
}

TEST_CASE("parseQuantity: a bare number takes the scene's unit, moduli derive from it", "[units]") {
  const UnitSystem paper = UnitSystem::make("in", "lbf");
  CHECK_THAT(parseQuantity("4.75", Dimension::Length, paper), WithinRel(4.75 * 0.0254, 1e-15));
  CHECK_THAT(parseQuantity("1", Dimension::Pressure, paper), WithinRel(6894.757293168, 1e-12));  // lbf/in^2 = psi
  CHECK(paper.label(Dimension::Pressure) == "psi");
  CHECK_THAT(paper.fromSi(0.0254, Dimension::Length), WithinRel(1.0, 1e-15));
}

TEST_CASE("parseQuantity: wrong or unknown units and non-numbers are explained", "[units]") {
  const UnitSystem si;
  CHECK_THROWS_WITH(parseQuantity("3 furlongs", Dimension::Length, si), Contains("unknown unit 'furlongs'") && Contains("in, ft"));
  CHECK_THROWS_WITH(parseQuantity("3 kPa", Dimension::Length, si), Contains("expected a length") && Contains("pressure"));
  CHECK_THROWS_WITH(parseQuantity("abc", Dimension::Force, si), Contains("not a number"));
  CHECK_THROWS_WITH(parseQuantity("1 in", Dimension::Number, si), Contains("plain number"));
  CHECK_THROWS_AS(UnitSystem::make("parsec", "N"), app::UnitError);
}

TEST_CASE("Reports keep small values: four decimals, or four significant digits below 0.001, round-off is 0", "[units][text]") {
  CHECK(app::decimalText(0.3693) == "0.3693");
  CHECK(app::decimalText(-0.0299) == "-0.0299");
  CHECK(app::decimalText(2.87e-5) == "2.870e-05");
  CHECK(app::decimalText(-9.55624e-4) == "-9.556e-04");
  CHECK(app::decimalText(1e-17) == "0.0000");
  CHECK(app::decimalText(0.0) == "0.0000");
  // In a vector, a component a billion times smaller than the largest is round-off.
  CHECK(app::vectorText({3.612e-4, -1.0, 2.87e-4}) == "(3.612e-04, -1.0000, 2.870e-04)");
  CHECK(app::vectorText({1.0, 2e-12, 0.5}) == "(1.0000, 0.0000, 0.5000)");
  CHECK(app::vectorText({1e-6, 0.0, 2e-16}) == "(1.000e-06, 0.0000, 0.0000)");
}

TEST_CASE("Pressures and moduli are in the scene's pressure unit: psi for lbf, kPa for N, or as the scene says", "[units]") {
  const app::UnitSystem inch = app::UnitSystem::make("in", "lbf"), mm = app::UnitSystem::make("mm", "N"), metre = app::UnitSystem::make("m", "N");
  CHECK(inch.label(app::Dimension::Pressure) == "psi");
  CHECK(mm.label(app::Dimension::Pressure) == "kPa");
  CHECK(metre.label(app::Dimension::Pressure) == "kPa");
  // 1 psi = 6894.757 Pa (NIST); 60 kPa in an SI scene is 60, not 0.06 N/mm^2.
  CHECK_THAT(inch.toSi(1.0, app::Dimension::Pressure), Catch::Matchers::WithinRel(6894.757293168, 1e-12));
  CHECK_THAT(mm.fromSi(60e3, app::Dimension::Pressure), Catch::Matchers::WithinRel(60.0, 1e-15));
  CHECK_THAT(app::parseQuantity("60", app::Dimension::Pressure, mm), Catch::Matchers::WithinRel(60e3, 1e-15));
  const app::UnitSystem giga = app::UnitSystem::make("mm", "N", "GPa");
  CHECK(giga.label(app::Dimension::Pressure) == "GPa");
  CHECK_THAT(giga.fromSi(68e9, app::Dimension::Pressure), Catch::Matchers::WithinRel(68.0, 1e-15));
  CHECK_THROWS_AS(app::UnitSystem::make("mm", "N", "bar"), app::UnitError);
  CHECK_THROWS_AS(app::UnitSystem::make("mm", "N", "mm"), app::UnitError);
}
