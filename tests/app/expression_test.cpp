// The scene expression language (app/scene/expression.h): values against Python's evaluation
// of thousands of random unit-consistent expressions, and every kind of bad expression a
// located error, never a crash, a hang or NaN.

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "app/scene/expression.h"
#include "support/cli_runner.h"

namespace {

using app::Dims;
using app::Quantity;

const app::UnitSystem kInches = app::UnitSystem::make("in", "lbf");

Quantity eval(const std::string& text, const std::map<std::string, Quantity>& names = {}, const app::UnitSystem& u = kInches) {
  return app::evaluateExpression(text, u, [&](const std::string& n) -> std::optional<Quantity> {
    const auto it = names.find(n);
    if (it == names.end()) return std::nullopt;
    return it->second;
  });
}

std::string errorOf(const std::string& text, const std::map<std::string, Quantity>& names = {}) {
  try {
    const Quantity q = eval(text, names);
    return "no error (value " + std::to_string(q.value) + ")";
  } catch (const app::ExpressionError& e) {
    return e.what();
  }
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string field;
  while (std::getline(ss, field, '\t')) out.push_back(field);
  return out;
}

Dims dimsOf(const std::string& text) {
  Dims d;
  std::sscanf(text.c_str(), "%d,%d,%d", &d.length, &d.force, &d.angle);
  return d;
}

}  // namespace

TEST_CASE("Expressions: the issue's examples, in the scene's own units") {
  const Quantity R{1.5574, Dims::of(app::Dimension::Length)};
  const Quantity l{4.75, Dims::of(app::Dimension::Length)};
  const Quantity n{3, {}};
  // 120 deg is 2 pi / 3 rad; cos of it is -1/2 to within an ulp of the argument's rounding.
  const Quantity x = eval("R * cos(120 deg)", {{"R", R}});
  CHECK(x.dims == Dims::of(app::Dimension::Length));
  CHECK(x.value == Approx(-0.7787).epsilon(1e-15));
  // Units the same as the scene's are exact: 4.75 / 2 + 0.1 is what the hand would write.
  CHECK(eval("l / 2 + 0.1 in", {{"l", l}}).value == 2.375 + 0.1);
  CHECK(eval("2 * pi / n", {{"n", n}}).value == 2 * M_PI / 3);
  CHECK(eval("2 * pi / n", {{"n", n}}).dims.none());
  // Other units convert: 25.4 mm is 1 in, 1 psi is 1 lbf/in^2, 1 lbf*in a moment.
  CHECK(eval("25.4 mm").value == Approx(1.0).epsilon(1e-15));
  CHECK(eval("5 psi").value == 5.0);
  CHECK(eval("5 psi").dims == Dims::of(app::Dimension::Pressure));
  CHECK(eval("2 lbf * 3 in").dims == Dims::of(app::Dimension::Moment));
  CHECK(eval("6.894757293168361 kPa").value == Approx(1.0).epsilon(1e-12));
  CHECK(eval("9.3psi").value == 9.3);
  // Precedence as Python's: ^ before a sign on its left, right-associative, * before +.
  CHECK(eval("-2^2").value == -4.0);
  CHECK(eval("2^3^2").value == 512.0);
  CHECK(eval("1 + 2 * 3 - 4 / 8").value == 6.5);
  CHECK(eval("atan2(1 in, 1 in)").value == Approx(M_PI / 4).epsilon(1e-15));
  CHECK(eval("atan2(1 in, 1 in)").dims == Dims::of(app::Dimension::Angle));
  CHECK(eval("sqrt((3 in)^2 + (4 in)^2)").value == 5.0);
  CHECK(eval("sqrt((3 in)^2 + (4 in)^2)").dims == Dims::of(app::Dimension::Length));
  CHECK(eval("max(1 in, 2 in, 0.5 in)").value == 2.0);
  CHECK(eval("min(3, 2 deg)").dims == Dims::of(app::Dimension::Angle));  // a number is radians beside an angle
  CHECK(eval("abs(-3 lbf)").value == 3.0);
}

TEST_CASE("Expressions: bad ones are errors that name the expression and the term at fault") {
  const Quantity R{1.5, Dims::of(app::Dimension::Length)};
  const Quantity tilt{0.2, Dims::of(app::Dimension::Angle)};
  CHECK_THAT(errorOf("R + tilt", {{"R", R}, {"tilt", tilt}}), Catch::Matchers::Contains("in \"R + tilt\": cannot add R (a length) and tilt (an angle)"));
  CHECK_THAT(errorOf("R / (tilt - 0.2)", {{"R", R}, {"tilt", tilt}}), Catch::Matchers::Contains("division by zero: (tilt - 0.2) is 0"));
  CHECK_THAT(errorOf("Rr * 2", {{"R", R}}), Catch::Matchers::Contains("unknown name 'Rr'"));
  CHECK_THAT(errorOf("2 inch"), Catch::Matchers::Contains("unknown unit 'inch'"));
  CHECK_THAT(errorOf("sqrt(-4)"), Catch::Matchers::Contains("sqrt of a negative number"));
  CHECK_THAT(errorOf("asin(2)"), Catch::Matchers::Contains("asin takes a number from -1 to 1"));
  CHECK_THAT(errorOf("sqrt(2 in)"), Catch::Matchers::Contains("has no unit"));
  CHECK_THAT(errorOf("sin(2 in)"), Catch::Matchers::Contains("sin takes an angle or a plain number"));
  CHECK_THAT(errorOf("(2 in)^0.5"), Catch::Matchers::Contains("takes only a whole exponent"));
  CHECK_THAT(errorOf("2^(1 in)"), Catch::Matchers::Contains("must be a plain number"));
  CHECK_THAT(errorOf("1e300 * 1e300"), Catch::Matchers::Contains("is not a finite number"));
  CHECK_THAT(errorOf("10^400"), Catch::Matchers::Contains("is not a finite number"));
  CHECK_THAT(errorOf("(1 + 2"), Catch::Matchers::Contains("is not closed"));
  CHECK_THAT(errorOf("1 +"), Catch::Matchers::Contains("ends where a value was expected"));
  CHECK_THAT(errorOf("cos 3"), Catch::Matchers::Contains("needs its arguments in parentheses"));
  CHECK_THAT(errorOf("atan2(1)"), Catch::Matchers::Contains("atan2 takes 2 arguments, not 1"));
  CHECK_THAT(errorOf("1 2"), Catch::Matchers::Contains("unexpected '2'"));
  CHECK_THAT(errorOf(""), Catch::Matchers::Contains("empty"));
  CHECK_THAT(errorOf("1e999"), Catch::Matchers::Contains("out of range"));
  // Deep nesting is refused before it can exhaust the stack, whatever the nesting is made of.
  for (const std::string open : {"(", "-", "sin(", "+"}) {
    std::string deep;
    for (int k = 0; k < 100000; ++k) deep += open;
    deep += "1";
    for (int k = 0; k < 100000 && open.back() == '('; ++k) deep += ")";
    CHECK_THAT(errorOf(deep), Catch::Matchers::Contains("nests deeper than 64 levels") || Catch::Matchers::Contains("longer than 4096"));
    CHECK_THAT(errorOf(deep.substr(deep.size() / 2 - 2000, 4000)), !Catch::Matchers::Contains("no error"));
  }
  std::string nested;
  for (int k = 0; k < 70; ++k) nested += "(";
  nested += "1";
  for (int k = 0; k < 70; ++k) nested += ")";
  CHECK_THAT(errorOf(nested), Catch::Matchers::Contains("nests deeper than 64 levels"));
}

TEST_CASE("Expressions: plain quantities are kept as written, names a parameter may not take") {
  CHECK(app::isPlainQuantity("0.5298"));
  CHECK(app::isPlainQuantity("316 kPa"));
  CHECK(app::isPlainQuantity("-3.5e-2 in"));
  CHECK(app::isPlainQuantity("2 lbf*in"));
  CHECK_FALSE(app::isPlainQuantity("2 * 3"));
  CHECK_FALSE(app::isPlainQuantity("R"));
  CHECK_FALSE(app::isPlainQuantity("leg1 at 5 psi"));
  for (const char* n : {"pi", "sin", "in", "deg", "mm", "true", "No", "null", "i", "angle"}) CHECK(app::reservedName(n));
  for (const char* n : {"INF", "NaN", "True"}) CHECK(app::reservedName(n));
  for (const char* n : {"R", "leg_length", "n", "tilt2", "E", "G"}) CHECK_FALSE(app::reservedName(n));
}

// Python builds random trees whose units agree and evaluates them as it builds them, in the
// parser's coherent units (tests/app/random_expressions.py); the parser must agree to 1e-15
// relative on every one, and refuse every tree made inconsistent on purpose, naming its terms.
TEST_CASE("Expressions: thousands of random ones agree with Python's evaluation", "[repetition]") {
  for (const int seed : {1, 2}) {
    const std::string cmd = "/usr/bin/python3 " + testing::source("tests/app/random_expressions.py") + " 3000 " + std::to_string(seed);
    FILE* pipe = popen(cmd.c_str(), "r");
    REQUIRE(pipe);
    std::string all;
    char buf[1 << 16];
    while (const std::size_t n = std::fread(buf, 1, sizeof buf, pipe)) all.append(buf, n);
    REQUIRE(pclose(pipe) == 0);
    std::map<std::string, Quantity> params;
    int agreed = 0, refused = 0;
    double worst = 0;
    std::stringstream lines(all);
    std::string line;
    while (std::getline(lines, line)) {
      const auto f = split(line);
      REQUIRE(f.size() == 4);
      if (f[0] == "P") {
        params[f[1]] = {std::stod(f[2]), dimsOf(f[3])};
      } else if (f[0] == "E") {
        INFO(f[1]);
        const Quantity q = eval(f[1], params);
        const double want = std::stod(f[2]);
        CHECK(q.dims == dimsOf(f[3]));
        const double rel = std::abs(q.value - want) / std::max(std::abs(want), 1e-300);
        worst = std::max(worst, rel);
        CHECK(rel <= 1e-15);
        ++agreed;
      } else {
        INFO(f[1]);
        const std::string e = errorOf(f[1], params);
        CHECK_THAT(e, Catch::Matchers::Contains("cannot add"));
        ++refused;
      }
    }
    CHECK(agreed == 2700);
    CHECK(refused == 300);
    WARN("seed " << seed << ": " << agreed << " expressions agree with Python to " << worst << " relative; " << refused << " inconsistent ones refused");
  }
}
