// The scene's expression language: a recursive-descent parser that evaluates as it reads.
//
//   sum     := product (("+" | "-") product)*
//   product := unary (("*" | "/") unary)*
//   unary   := ("-" | "+") unary | power
//   power   := atom ("^" unary)?               right-associative, binds tighter than a sign on its left
//   atom    := NUMBER [UNIT] | NAME | NAME "(" sum ("," sum)* ")" | "(" sum ")"
//
// as Python reads the same text with ** for ^, which the property test relies on.

#include "app/scene/expression.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <set>
#include <vector>

namespace app {

namespace {

bool identStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool identChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

const std::set<std::string>& functionNames() {
  static const std::set<std::string> names{"sin", "cos", "tan", "asin", "acos", "atan", "atan2", "sqrt", "abs", "min", "max"};
  return names;
}

// The SI size of one coherent unit of `d` in the scene: its length unit to the power of the
// length exponent, times its force unit to the force exponent.
double coherentSi(const Dims& d, const UnitSystem& u) {
  double s = 1.0;
  for (int k = 0; k < std::abs(d.length); ++k) s = d.length > 0 ? s * u.metresPerLength : s / u.metresPerLength;
  for (int k = 0; k < std::abs(d.force); ++k) s = d.force > 0 ? s * u.newtonsPerForce : s / u.newtonsPerForce;
  return s;
}

// A ratio of two SI sizes that should be 1 when a unit is the scene's own (psi against
// lbf/in^2) is made exactly 1: the two were computed in different orders.
double snapped(double ratio) { return std::abs(ratio - 1.0) <= 8 * std::numeric_limits<double>::epsilon() ? 1.0 : ratio; }

Dims operator*(const Dims& a, int k) { return {a.length * k, a.force * k, a.angle * k, a.time * k, a.mass * k}; }
Dims operator+(const Dims& a, const Dims& b) {
  return {a.length + b.length, a.force + b.force, a.angle + b.angle, a.time + b.time, a.mass + b.mass};
}

// "a length", "an angle".
std::string article(const std::string& noun) { return (std::string("aeiou").find(noun.front()) != std::string::npos ? "an " : "a ") + noun; }

bool isAngle(const Dims& d) { return d == Dims::of(Dimension::Angle); }

// One compound or plain unit name matched at text[at]: the longest that ends where a name
// could not go on.
std::size_t matchUnit(const std::string& text, std::size_t at, std::string& unit) {
  static const std::vector<std::string> candidates = [] {
    std::vector<std::string> all = unitNames();
    std::vector<std::string> forces, lengths;
    for (const std::string& n : unitNames()) {
      Dimension d;
      double si;
      unitScale(n, d, si);
      if (d == Dimension::Force) forces.push_back(n);
      if (d == Dimension::Length) lengths.push_back(n);
    }
    for (const auto& f : forces)
      for (const auto& l : lengths) all.push_back(f + "*" + l);
    return all;
  }();
  std::size_t best = 0;
  for (const std::string& c : candidates) {
    if (c.size() <= best || text.compare(at, c.size(), c) != 0) continue;
    const std::size_t end = at + c.size();
    if (end < text.size() && identChar(text[end])) continue;
    best = c.size();
    unit = c;
  }
  return best;
}

class Parser {
 public:
  Parser(const std::string& text, const UnitSystem& units, const NameLookup& lookup) : s_(text), u_(units), lookup_(lookup) {}

  Quantity parse() {
    if (s_.size() > kMaxExpressionLength) fail(fmt::format("the expression is longer than {} characters", kMaxExpressionLength));
    skip();
    if (at_ == s_.size()) fail("the expression is empty");
    const Term t = sum();
    skip();
    if (at_ != s_.size()) fail(fmt::format("unexpected '{}' at character {}", s_.substr(at_, 12), at_ + 1));
    return t.q;
  }

 private:
  struct Term {
    Quantity q;
    std::size_t begin = 0, end = 0;
  };

  const std::string& s_;
  const UnitSystem& u_;
  const NameLookup& lookup_;
  std::size_t at_ = 0;
  int depth_ = 0;

  [[noreturn]] void fail(const std::string& why) const {
    const std::string shown = s_.size() > 80 ? s_.substr(0, 80) + "..." : s_;
    throw ExpressionError("in \"" + shown + "\": " + why);
  }
  std::string text(const Term& t) const {
    const std::string x = s_.substr(t.begin, t.end - t.begin);
    return x.size() > 40 ? x.substr(0, 40) + "..." : x;
  }
  std::string described(const Term& t) const { return text(t) + " (" + (t.q.dims.none() ? std::string("a plain number") : article(t.q.dims.name())) + ")"; }

  void skip() {
    while (at_ < s_.size() && (s_[at_] == ' ' || s_[at_] == '\t')) ++at_;
  }
  bool eat(char c) {
    skip();
    if (at_ < s_.size() && s_[at_] == c) {
      ++at_;
      return true;
    }
    return false;
  }
  struct Deeper {
    Parser& p;
    explicit Deeper(Parser& parser) : p(parser) {
      if (++p.depth_ > kMaxExpressionDepth) p.fail(fmt::format("the expression nests deeper than {} levels", kMaxExpressionDepth));
    }
    ~Deeper() { --p.depth_; }
  };

  Term checked(Term t) const {
    if (!std::isfinite(t.q.value)) fail(text(t) + " is not a finite number");
    return t;
  }

  // Where addition, subtraction, min and max meet two terms: the same dimensions, or an
  // angle and a plain number (radians).
  Dims common(const Term& a, const Term& b, const char* what) const {
    if (a.q.dims == b.q.dims) return a.q.dims;
    if ((isAngle(a.q.dims) && b.q.dims.none()) || (a.q.dims.none() && isAngle(b.q.dims))) return Dims::of(Dimension::Angle);
    const bool bare = a.q.dims.none() || b.q.dims.none();
    fail(std::string("cannot ") + what + " " + described(a) + " and " + described(b) + (bare ? " (write the number with its unit)" : ""));
  }

  Term sum() {
    Term a = product();
    for (;;) {
      skip();
      if (at_ >= s_.size() || (s_[at_] != '+' && s_[at_] != '-')) return a;
      const char op = s_[at_++];
      const Term b = product();
      const Dims d = common(a, b, op == '+' ? "add" : "subtract");
      a = checked({{op == '+' ? a.q.value + b.q.value : a.q.value - b.q.value, d}, a.begin, b.end});
    }
  }

  Term product() {
    Term a = unary();
    for (;;) {
      skip();
      if (at_ >= s_.size() || (s_[at_] != '*' && s_[at_] != '/')) return a;
      const char op = s_[at_++];
      const Term b = unary();
      if (op == '/' && b.q.value == 0.0) fail("division by zero: " + text(b) + " is 0");
      a = checked({{op == '*' ? a.q.value * b.q.value : a.q.value / b.q.value, op == '*' ? a.q.dims + b.q.dims : a.q.dims + b.q.dims * -1}, a.begin, b.end});
    }
  }

  Term unary() {
    Deeper guard(*this);
    skip();
    const std::size_t begin = at_;
    if (at_ < s_.size() && (s_[at_] == '-' || s_[at_] == '+')) {
      const char op = s_[at_++];
      Term t = unary();
      if (op == '-') t.q.value = -t.q.value;
      t.begin = begin;
      return t;
    }
    return power();
  }

  Term power() {
    Term base = atom();
    skip();
    if (at_ >= s_.size() || s_[at_] != '^') return base;
    ++at_;
    const Term e = unary();
    if (!e.q.dims.none()) fail("the exponent " + described(e) + " must be a plain number");
    Dims d;
    if (!base.q.dims.none()) {
      if (e.q.value != std::round(e.q.value) || std::abs(e.q.value) > 12)
        fail("a quantity with a unit, " + described(base) + ", takes only a whole exponent from -12 to 12, not " + text(e));
      d = base.q.dims * static_cast<int>(e.q.value);
    }
    return checked({{std::pow(base.q.value, e.q.value), d}, base.begin, e.end});
  }

  Term number() {
    const std::size_t begin = at_;
    while (at_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[at_]))) ++at_;
    if (at_ < s_.size() && s_[at_] == '.') {
      ++at_;
      while (at_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[at_]))) ++at_;
    }
    if (at_ == begin + 1 && s_[begin] == '.') fail(fmt::format("a lone '.' at character {}", begin + 1));
    if (at_ < s_.size() && (s_[at_] == 'e' || s_[at_] == 'E')) {
      std::size_t k = at_ + 1;
      if (k < s_.size() && (s_[k] == '+' || s_[k] == '-')) ++k;
      if (k < s_.size() && std::isdigit(static_cast<unsigned char>(s_[k]))) {
        at_ = k;
        while (at_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[at_]))) ++at_;
      }
    }
    const std::string digits = s_.substr(begin, at_ - begin);
    const double v = std::strtod(digits.c_str(), nullptr);
    if (!std::isfinite(v)) fail(fmt::format("the number {} is out of range", digits.substr(0, 40)));
    Term t{{v, {}}, begin, at_};
    // A unit right after its number, with or without a space: "120 deg", "9.3psi".
    std::size_t k = at_;
    while (k < s_.size() && (s_[k] == ' ' || s_[k] == '\t')) ++k;
    std::string unit;
    if (const std::size_t n = matchUnit(s_, k, unit)) {
      Quantity one;
      unitInScene(unit, u_, one);
      at_ = k + n;
      return checked({{v * one.value, one.dims}, begin, at_});
    }
    if (k < s_.size() && identStart(s_[k])) {
      std::size_t e = k;
      while (e < s_.size() && identChar(s_[e])) ++e;
      const std::string name = s_.substr(k, e - k);
      if (!lookup_(name) && !functionNames().count(name) && name != "pi")
        fail("unknown unit '" + name.substr(0, 40) + "' after " + digits.substr(0, 40) + " (units: " + [] {
          std::string list;
          for (const auto& n : unitNames()) list += (list.empty() ? "" : " ") + n;
          return list;
        }() + ")");
    }
    return t;
  }

  Term atom() {
    skip();
    if (at_ >= s_.size()) fail("the expression ends where a value was expected");
    const std::size_t begin = at_;
    const char c = s_[at_];
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') return number();
    if (c == '(') {
      Deeper guard(*this);
      ++at_;
      Term t = sum();
      if (!eat(')')) fail(fmt::format("a '(' at character {} is not closed", begin + 1));
      return {t.q, begin, at_};
    }
    if (!identStart(c)) fail(fmt::format("unexpected '{}' at character {}", s_.substr(at_, 1), at_ + 1));
    while (at_ < s_.size() && identChar(s_[at_])) ++at_;
    const std::string name = s_.substr(begin, at_ - begin);
    if (functionNames().count(name)) {
      Deeper guard(*this);
      if (!eat('(')) fail("the function " + name + " needs its arguments in parentheses: " + name + "(...)");
      std::vector<Term> args{sum()};
      while (eat(',')) args.push_back(sum());
      if (!eat(')')) fail("the call of " + name + " is not closed with ')'");
      return call(name, args, begin);
    }
    if (name == "pi") return {{M_PI, {}}, begin, at_};
    const std::optional<Quantity> q = lookup_(name);
    if (!q) {
      const std::string shown = s_.size() > 80 ? s_.substr(0, 80) + "..." : s_;
      throw ExpressionError("in \"" + shown + "\": unknown name '" + name.substr(0, 40) + "' (not a parameter, a function or pi)", name);
    }
    return {*q, begin, at_};
  }

  Term call(const std::string& f, const std::vector<Term>& a, std::size_t begin) {
    const auto arity = [&](std::size_t n) {
      if (a.size() != n) fail(fmt::format("{} takes {} argument{}, not {}", f, n, n == 1 ? "" : "s", a.size()));
    };
    const auto angleArg = [&](const Term& t) {
      if (!t.q.dims.none() && !isAngle(t.q.dims)) fail(f + " takes an angle or a plain number (radians), not " + described(t));
    };
    const auto plainArg = [&](const Term& t) {
      if (!t.q.dims.none()) fail(f + " takes a plain number, not " + described(t));
    };
    const Dims angle = Dims::of(Dimension::Angle);
    Term out{{0.0, {}}, begin, at_};
    if (f == "sin" || f == "cos" || f == "tan") {
      arity(1);
      angleArg(a[0]);
      const double x = a[0].q.value;
      out.q.value = f == "sin" ? std::sin(x) : f == "cos" ? std::cos(x) : std::tan(x);
    } else if (f == "asin" || f == "acos") {
      arity(1);
      plainArg(a[0]);
      if (!(std::abs(a[0].q.value) <= 1.0)) fail(f + " takes a number from -1 to 1, and " + text(a[0]) + " is " + fmt::format("{:.6g}", a[0].q.value));
      out.q = {f == "asin" ? std::asin(a[0].q.value) : std::acos(a[0].q.value), angle};
    } else if (f == "atan") {
      arity(1);
      plainArg(a[0]);
      out.q = {std::atan(a[0].q.value), angle};
    } else if (f == "atan2") {
      arity(2);
      common(a[0], a[1], "take atan2 of");
      out.q = {std::atan2(a[0].q.value, a[1].q.value), angle};
    } else if (f == "sqrt") {
      arity(1);
      const Dims& d = a[0].q.dims;
      if (d.length % 2 || d.force % 2 || d.angle % 2 || d.time % 2 || d.mass % 2) fail("sqrt of " + described(a[0]) + " has no unit");
      if (a[0].q.value < 0) fail("sqrt of a negative number: " + text(a[0]) + " is " + fmt::format("{:.6g}", a[0].q.value));
      out.q = {std::sqrt(a[0].q.value), {d.length / 2, d.force / 2, d.angle / 2, d.time / 2, d.mass / 2}};
    } else if (f == "abs") {
      arity(1);
      out.q = {std::abs(a[0].q.value), a[0].q.dims};
    } else {  // min, max
      if (a.size() < 2) fail(f + " takes two or more arguments");
      out.q = a[0].q;
      for (std::size_t k = 1; k < a.size(); ++k) {
        out.q.dims = common(a[0], a[k], f == "min" ? "take the smaller of" : "take the larger of");
        out.q.value = f == "min" ? std::min(out.q.value, a[k].q.value) : std::max(out.q.value, a[k].q.value);
      }
    }
    return checked(out);
  }
};

}  // namespace

Dims Dims::of(Dimension d) {
  switch (d) {
    case Dimension::Length: return {1, 0, 0, 0, 0};
    case Dimension::Force: return {0, 1, 0, 0, 0};
    case Dimension::Pressure: return {-2, 1, 0, 0, 0};
    case Dimension::Angle: return {0, 0, 1, 0, 0};
    case Dimension::Moment: return {1, 1, 0, 0, 0};
    case Dimension::Number: return {};
    case Dimension::Acceleration: return {1, 0, 0, -2, 0};
    case Dimension::Density: return {-3, 0, 0, 0, 1};
    case Dimension::Mass: return {0, 0, 0, 0, 1};
  }
  return {};
}

std::optional<Dimension> Dims::field() const {
  for (Dimension d : {Dimension::Length, Dimension::Force, Dimension::Pressure, Dimension::Angle, Dimension::Moment, Dimension::Number,
                      Dimension::Acceleration, Dimension::Density, Dimension::Mass})
    if (of(d) == *this) return d;
  return std::nullopt;
}

std::string Dims::name() const {
  if (const auto d = field()) return d == Dimension::Pressure ? "pressure" : dimensionName(*d);
  std::string out;
  const std::array<std::pair<const char*, int>, 5> parts{{{"length", length}, {"force", force}, {"angle", angle}, {"time", time}, {"mass", mass}}};
  for (const auto& [n, e] : parts) {
    if (e == 0) continue;
    out += (out.empty() ? "" : "*") + std::string(n) + (e == 1 ? "" : "^" + std::to_string(e));
  }
  return out;
}

bool unitInScene(const std::string& name, const UnitSystem& units, Quantity& out) {
  Dimension dim;
  double si = 0;
  const auto star = name.find('*');
  if (star != std::string::npos) {
    Dimension fd, ld;
    double fs, ls;
    if (!unitScale(name.substr(0, star), fd, fs) || !unitScale(name.substr(star + 1), ld, ls) || fd != Dimension::Force || ld != Dimension::Length) return false;
    dim = Dimension::Moment;
    si = fs * ls;
  } else if (!unitScale(name, dim, si)) {
    return false;
  }
  out.dims = Dims::of(dim);
  out.value = snapped(si / coherentSi(out.dims, units));
  return true;
}

Quantity evaluateExpression(const std::string& text, const UnitSystem& units, const NameLookup& lookup) {
  return Parser(text, units, lookup).parse();
}

bool isPlainQuantity(const std::string& text) {
  const char* begin = text.c_str();
  char* end = nullptr;
  (void)std::strtod(begin, &end);
  if (end == begin) return false;
  std::string rest(end);
  const auto first = rest.find_first_not_of(" \t");
  if (first == std::string::npos) return true;
  rest = rest.substr(first, rest.find_last_not_of(" \t") - first + 1);
  Quantity q;
  return unitInScene(rest, UnitSystem{}, q);
}

std::optional<std::vector<std::string>> expressionNames(const std::string& text) {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < text.size();) {
    const char c = text[i];
    if (identStart(c)) {
      std::size_t e = i;
      while (e < text.size() && identChar(text[e])) ++e;
      const std::string n = text.substr(i, e - i);
      std::string unit;
      const bool isUnit = matchUnit(text, i, unit) > 0;
      if (!isUnit && !functionNames().count(n) && n != "pi" && std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
      i = isUnit ? i + unit.size() : e;
    } else if (std::isdigit(static_cast<unsigned char>(c)) || std::string(" \t.+-*/^(),").find(c) != std::string::npos) {
      ++i;
    } else {
      return std::nullopt;
    }
  }
  return names;
}

bool reservedName(const std::string& name) {
  // Words YAML or strtod read as values, in any case ("True", "NULL", "INF"), and the
  // expression language's own names.
  static const std::set<std::string> valueWords{"true", "false", "yes", "no", "on", "off", "null", "inf", "infinity", "nan"};
  static const std::set<std::string> ownNames{"i", "angle", "pi", "e"};
  if (ownNames.count(name) || functionNames().count(name)) return true;
  std::string lower;
  for (char c : name) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (valueWords.count(lower)) return true;
  Quantity q;
  return unitInScene(name, UnitSystem{}, q);
}

std::string quantityText(const Quantity& q, const UnitSystem& u) {
  const std::optional<Dimension> d = q.dims.field();
  if (!d) throw ExpressionError("the value is " + article(q.dims.name()) + ", which no scene field takes");
  const auto with = [&](double v, const std::string& unit) { return unit.empty() ? fmt::format("{}", v) : fmt::format("{} {}", v, unit); };
  switch (*d) {
    case Dimension::Number: return with(q.value, "");
    case Dimension::Length: return with(q.value, u.length);
    case Dimension::Force: return with(q.value, u.force);
    case Dimension::Angle: return with(q.value, "rad");
    case Dimension::Moment: return with(q.value, u.force + "*" + u.length);
    case Dimension::Pressure: return with(q.value * snapped(coherentSi(q.dims, u) / u.pascalsPerPressure), u.pressure);
    case Dimension::Acceleration: {
      Quantity one;
      if (unitInScene(u.length + "/s^2", u, one)) return with(q.value, u.length + "/s^2");
      return with(q.value * u.metresPerLength, "m/s^2");
    }
    case Dimension::Density: return with(q.value / (u.metresPerLength * u.metresPerLength * u.metresPerLength), "kg/m^3");
    case Dimension::Mass: return with(q.value, "kg");
  }
  return with(q.value, "");
}

}  // namespace app
