#pragma once
// Expressions in scene files: `"R * cos(120 deg)"`, `"l / 2 + 0.1 in"`, `"2 * pi / n"`.
// A small recursive-descent parser (grammar in docs/scene-files.md) with units checked
// dimensionally: each value carries the exponents of length, force, angle, time and mass,
// so a length plus an angle is an error that names both terms.
//
// Values are held in the scene's own coherent units (its length and force units; radians,
// seconds, kilograms), not in SI, so that `l / 2` with l = 4.75 in is 2.375 exactly, as the
// same number written by hand would be.

#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/scene/units.h"

namespace app {

/// Exponents of the base dimensions of a quantity.
struct Dims {
  int length = 0, force = 0, angle = 0, time = 0, mass = 0;
  bool operator==(const Dims& o) const {
    return length == o.length && force == o.force && angle == o.angle && time == o.time && mass == o.mass;
  }
  bool operator!=(const Dims& o) const { return !(*this == o); }
  bool none() const { return *this == Dims{}; }
  /// The kind of scene field that takes a quantity of these dimensions, if any.
  std::optional<Dimension> field() const;
  /// "length", "angle", "length^2/force"...: how errors name it.
  std::string name() const;
  static Dims of(Dimension d);
};

/// A value in the scene's coherent units, with its dimensions.
struct Quantity {
  double value = 0.0;
  Dims dims;
};

/// A problem in an expression; what() names the expression and the offending term.
class ExpressionError : public std::runtime_error {
 public:
  explicit ExpressionError(const std::string& what, std::string unknownName = "") : std::runtime_error(what), unknown(std::move(unknownName)) {}
  std::string unknown;  ///< the name that is not defined, when that is the error
};

/// The deepest an expression may nest (parentheses, operators, calls): deeper text is an
/// error, not a stack overflow.
inline constexpr int kMaxExpressionDepth = 64;
/// The longest expression text read.
inline constexpr std::size_t kMaxExpressionLength = 4096;

/// Looks a name up: a parameter, or a pattern's `i` and `angle`. Empty: not defined.
using NameLookup = std::function<std::optional<Quantity>(const std::string& name)>;

/// Evaluates `text` in `units`. Throws ExpressionError for a syntax error, an unknown name,
/// a unit mismatch, a division by zero, a result that is not finite, or nesting too deep.
Quantity evaluateExpression(const std::string& text, const UnitSystem& units, const NameLookup& lookup);

/// True when `text` is a number with an optional unit ("0.5298", "316 kPa", "1e-3"), which a
/// scene keeps as written rather than evaluating.
bool isPlainQuantity(const std::string& text);

/// The names `text` uses (identifiers that are not functions, constants or units), in
/// order, each once; empty when `text` does not read as an expression's tokens at all.
std::optional<std::vector<std::string>> expressionNames(const std::string& text);

/// True for a name the expression language keeps for itself (functions, pi, units, i, angle)
/// or that YAML reads as a value (true, null...), which a parameter may not take.
bool reservedName(const std::string& name);

/// A quantity as the text a scene file would hold for it, in the scene's units: "-0.7787 in",
/// "2.0943951023931957" (a plain number), "316 kPa". Throws ExpressionError for dimensions
/// that no scene field takes (length^2).
std::string quantityText(const Quantity& q, const UnitSystem& units);

/// The coherent value of one unit `name` of the scene (1 for its own length unit); false for a
/// name that is not a unit.
bool unitInScene(const std::string& name, const UnitSystem& units, Quantity& out);

}  // namespace app
