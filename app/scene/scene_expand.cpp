// Expanding a parametric scene into the literal one the analysis reads: includes merged,
// parameters evaluated, patterns unrolled, defaults filled in, expressions evaluated. The
// work is done on a tree of our own that keeps each value's file and line, and the result
// is written as YAML with a map from its positions back to those lines, so an error in an
// expanded value names the expression that made it.

#include "app/scene/scene_expand.h"

#include <fmt/format.h>

#include <Eigen/Geometry>

#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <vector>

#include "app/scene/expression.h"
#include "app/scene/scene_paths.h"
#include "app/scene/spelling.h"

namespace app {

namespace {

namespace fs = std::filesystem;

// A YAML value with the place it was written.
struct Item {
  enum class Kind { Null, Scalar, Seq, Map } kind = Kind::Null;
  std::string scalar;
  bool quoted = false;
  std::vector<Item> seq;
  std::vector<std::pair<Item, Item>> map;  // keys are scalars
  SceneLocation where;

  const Item* find(const std::string& key) const {
    for (const auto& kv : map)
      if (kv.first.scalar == key) return &kv.second;
    return nullptr;
  }
  Item* find(const std::string& key) { return const_cast<Item*>(static_cast<const Item*>(this)->find(key)); }
  void erase(const std::string& key) {
    for (auto it = map.begin(); it != map.end(); ++it)
      if (it->first.scalar == key) {
        map.erase(it);
        return;
      }
  }
  bool isScalar() const { return kind == Kind::Scalar; }
};

std::string join(const std::string& a, const std::string& b) { return a.empty() ? b : a + "." + b; }
std::string index(const std::string& a, std::size_t i) { return a + "[" + std::to_string(i) + "]"; }

[[noreturn]] void fail(const Item& at, const std::string& field, const std::string& why) { throw SceneError(at.where, field, why); }

// Counts the values made, against the same bound as a file's aliases.
struct Budget {
  std::size_t left = detail::kMaxExpandedNodes;
  void take(const Item& at, std::size_t n = 1) {
    if (n > left) fail(at, "", "the scene expands to more than " + std::to_string(detail::kMaxExpandedNodes) + " values (patterns, includes)");
    left -= n;
  }
};

std::size_t size(const Item& it) {
  std::size_t n = 1;
  for (const auto& e : it.seq) n += size(e);
  for (const auto& kv : it.map) n += 1 + size(kv.second);
  return n;
}

Item fromYaml(const YAML::Node& n, const std::string& file, Budget& budget) {
  Item it;
  const YAML::Mark m = n.Mark();
  it.where = m.is_null() ? SceneLocation{file, 0, 0} : SceneLocation{file, m.line + 1, m.column + 1};
  budget.take(it);
  switch (n.Type()) {
    case YAML::NodeType::Scalar:
      it.kind = Item::Kind::Scalar;
      it.scalar = n.Scalar();
      it.quoted = n.Tag() == "!";
      break;
    case YAML::NodeType::Sequence:
      it.kind = Item::Kind::Seq;
      for (const auto& e : n) it.seq.push_back(fromYaml(e, file, budget));
      break;
    case YAML::NodeType::Map: {
      it.kind = Item::Kind::Map;
      std::set<std::string> seen;
      for (const auto& kv : n) {
        Item k = fromYaml(kv.first, file, budget);
        if (!k.isScalar()) fail(k, "", "a key must be plain text");
        if (!seen.insert(k.scalar).second) fail(k, k.scalar, "this key appears twice");
        it.map.emplace_back(std::move(k), fromYaml(kv.second, file, budget));
      }
      break;
    }
    default:
      break;
  }
  return it;
}

// `over` on top of `base`: mappings merge key by key, anything else is replaced.
Item merged(const Item& base, const Item& over) {
  if (base.kind != Item::Kind::Map || over.kind != Item::Kind::Map) return over;
  Item out = base;
  out.where = over.where;
  for (const auto& kv : over.map) {
    if (Item* mine = out.find(kv.first.scalar)) *mine = merged(*mine, kv.second);
    else out.map.push_back(kv);
  }
  return out;
}

// `own` with what `base` gives and `own` leaves out (a constraint over its kind's defaults):
// own keys first, in their order.
Item filledIn(const Item& own, const Item& base) {
  if (own.kind != Item::Kind::Map || base.kind != Item::Kind::Map) return own;
  Item out = own;
  for (const auto& kv : base.map) {
    if (Item* mine = out.find(kv.first.scalar)) *mine = filledIn(*mine, kv.second);
    else out.map.push_back(kv);
  }
  return out;
}

// ---- includes ----------------------------------------------------------------------------

struct Includes {
  const std::string& top;
  Budget& budget;
  std::vector<std::string> stack;  // real paths of the files being read, outermost first
  std::vector<std::string> read_;  // every file read, as named

  // A mesh path written in an included file is relative to that file: rewritten relative to
  // the scene's folder, where the reader looks.
  void rebaseMeshes(Item& it, const std::string& file) const {
    for (auto& kv : it.map) {
      if (kv.first.scalar == "mesh" && kv.second.isScalar() && !kv.second.scalar.empty()) {
        std::string spec = kv.second.scalar;
        const auto hash = spec.rfind('#');
        fs::path p = hash == std::string::npos ? spec : spec.substr(0, hash);
        if (p.is_relative()) {
          const fs::path topDir = fs::path(top).parent_path();
          p = (fs::path(file).parent_path() / p).lexically_normal().lexically_relative(topDir.empty() ? fs::path(".") : topDir);
          kv.second.scalar = p.string() + (hash == std::string::npos ? "" : spec.substr(hash));
        }
      } else {
        rebaseMeshes(kv.second, file);
      }
    }
    for (auto& e : it.seq) rebaseMeshes(e, file);
  }

  // Replaces every `include:` of the mappings in `it` (written in `file`) by what it names.
  void resolve(Item& it, const std::string& file, const std::string& field) {
    for (std::size_t k = 0; k < it.seq.size(); ++k) resolve(it.seq[k], file, index(field, k));
    if (it.kind != Item::Kind::Map) return;
    for (auto& kv : it.map)
      if (kv.first.scalar != "include") resolve(kv.second, file, join(field, kv.first.scalar));
    const Item* inc = it.find("include");
    if (!inc) return;
    const std::string f = join(field, "include");
    std::vector<const Item*> names;
    if (inc->isScalar()) names.push_back(inc);
    else if (inc->kind == Item::Kind::Seq && !inc->seq.empty())
      for (const Item& e : inc->seq) names.push_back(&e);
    else fail(*inc, f, "expected a file name, or a list of them");
    Item base;
    base.kind = Item::Kind::Map;
    for (const Item* n : names) {
      if (!n->isScalar() || n->scalar.empty()) fail(*n, f, "expected the name of a YAML file");
      base = merged(base, read(*n, file, f));
    }
    Item own = it;
    own.erase("include");
    it = filledIn(own, base);  // the file's own keys win, and keep their order
  }

  Item read(const Item& name, const std::string& from, const std::string& field) {
    const fs::path p(name.scalar);
    const std::string ext = p.extension().string();
    if (ext != ".yaml" && ext != ".yml") fail(name, field, "an include names a .yaml or .yml file, not '" + name.scalar.substr(0, 80) + "'");
    const std::string path = p.is_relative() ? (fs::path(from).parent_path() / p).string() : p.string();
    if (stack.size() >= 16) fail(name, field, "includes nest deeper than 16 files");
    std::string text, real;
    // A scene's parts lie in its own folder's tree: a stranger's scene reads nothing else
    // through an include, links resolved (and only inside --confine, when given).
    const fs::path topDir = fs::path(top).parent_path();
    const std::string within = topDir.empty() ? "." : topDir.string();
    try {
      real = geometry::checkedReadPath(path, "included file", geometry::kMaxTextFileBytes, within);
      text = geometry::readFileChecked(path, "included file", geometry::kMaxTextFileBytes, within);
    } catch (const geometry::ReadRefused& e) {
      fail(name, field, "cannot include '" + path + "': " + e.reason());
    }
    for (std::size_t k = 0; k < stack.size(); ++k)
      if (stack[k] == real) {
        std::string cycle;
        for (std::size_t j = k; j < stack.size(); ++j) cycle += fs::path(stack[j]).filename().string() + " -> ";
        fail(name, field, "an include cycle: " + cycle + fs::path(real).filename().string());
      }
    read_.push_back(path);
    const YAML::Node tree = detail::parseYaml(text, path, "included file");
    Item inc = fromYaml(tree, path, budget);
    if (inc.kind != Item::Kind::Map) fail(inc, "", "an included file holds a mapping of keys, to merge into the one that includes it");
    // Its own meshes first: what its includes bring is rebased when they are read.
    rebaseMeshes(inc, path);
    stack.push_back(real);
    resolve(inc, path, "");
    stack.pop_back();
    return inc;
  }
};

// ---- parameters and expressions ----------------------------------------------------------

// Keys whose values are text (names, kinds, file names), never evaluated.
const std::set<std::string>& textKeys() {
  static const std::set<std::string> keys{"name", "description", "kind", "material", "calibration", "motions", "view", "actuation", "sweep", "format",
                                          "model", "show", "text", "mesh", "mesh_units", "axis_plane", "active_legs", "past_limit_points", "outside",
                                          "constraint", "match_motion", "label", "actuate"};
  return keys;
}

// Whether a scalar is an expression to evaluate, `defined` saying which names are
// parameters (or a pattern's i and angle). Text such as `large` or `leg1 at 5 psi` names
// nothing defined; "2 * pi / 3" names nothing at all but is arithmetic. A plain quantity
// ("316 kPa") stays as written.
bool readsAsExpression(const std::string& s, const std::function<bool(const std::string&)>& defined) {
  if (s.empty() || isPlainQuantity(s)) return false;
  const auto names = expressionNames(s);
  if (!names) return false;  // not an expression's characters: text
  bool refers = false, unknown = false;
  for (const std::string& n : *names) (defined(n) ? refers : unknown) = true;
  if (refers) return true;
  return !unknown && (s.find_first_of("+-*/^(") != std::string::npos || s == "pi");
}

class Evaluator {
 public:
  Evaluator(const UnitSystem& units) : units_(units) {}

  struct Parameter {
    Item value;
    std::string field;
    std::optional<Quantity> q;
    bool busy = false;
  };

  void define(const Item& key, const Item& value) {
    const std::string& n = key.scalar;
    const std::string field = "parameters." + n;
    bool ok = !n.empty() && n.size() <= 64 && (std::isalpha(static_cast<unsigned char>(n[0])) || n[0] == '_');
    for (char c : n) ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
    if (!ok) fail(key, field, "a parameter's name is a letter or _ followed by letters, digits and _ (at most 64)");
    if (reservedName(n)) fail(key, field, "'" + n + "' is a function, a constant, a unit or a word YAML reads as a value: give the parameter another name");
    if (!value.isScalar()) fail(value, field, "a parameter is one number or quantity, or an expression (\"R * cos(120 deg)\")");
    order_.push_back(n);
    params_[n] = Parameter{value, field, std::nullopt, false};
  }

  // Every parameter evaluated, so that one never used still has its errors found.
  void evaluateAll() {
    for (const std::string& n : order_) (void)parameter(n);
  }

  bool isParameter(const std::string& n) const { return params_.count(n) > 0; }

  using Scope = std::map<std::string, Quantity>;

  Quantity evaluate(const Item& it, const std::string& field, const Scope& scope) {
    try {
      return evaluateExpression(it.scalar, units_, lookup(scope));
    } catch (const ExpressionError& e) {
      if (e.unknown.empty()) fail(it, field, e.what());
      std::vector<std::string> names = order_;
      for (const auto& kv : scope) names.push_back(kv.first);
      const std::string near = closestName(e.unknown, names);
      fail(it, field, std::string(e.what()) + (near.empty() ? "" : "; did you mean " + near + "?"));
    }
  }

  // Replaces `it` by the literal text of its value when it is an expression; true when it was.
  bool evaluateScalar(Item& it, const std::string& field, const Scope& scope) {
    if (!readsAsExpression(it.scalar, [&](const std::string& n) { return params_.count(n) || scope.count(n); })) return false;
    const Quantity q = evaluate(it, field, scope);
    try {
      it.scalar = quantityText(q, units_);
    } catch (const ExpressionError& e) {
      fail(it, field, std::string(e.what()) + " (in \"" + it.scalar.substr(0, 80) + "\")");
    }
    it.quoted = false;
    return true;
  }

  // Every expression in `it` (not in text fields), with `scope` for a pattern's i and angle.
  bool evaluateTree(Item& it, const std::string& field, const Scope& scope) {
    bool any = false;
    if (it.isScalar()) return evaluateScalar(it, field, scope);
    for (std::size_t k = 0; k < it.seq.size(); ++k) any = evaluateTree(it.seq[k], index(field, k), scope) || any;
    for (auto& kv : it.map) {
      if (textKeys().count(kv.first.scalar)) continue;
      if (field.empty() && kv.first.scalar == "units") continue;
      any = evaluateTree(kv.second, join(field, kv.first.scalar), scope) || any;
    }
    return any;
  }

  const UnitSystem& units() const { return units_; }

 private:
  UnitSystem units_;
  std::map<std::string, Parameter> params_;
  std::vector<std::string> order_;

  NameLookup lookup(const Scope& scope) {
    return [this, &scope](const std::string& n) -> std::optional<Quantity> {
      if (const auto s = scope.find(n); s != scope.end()) return s->second;
      if (!params_.count(n)) return std::nullopt;
      return parameter(n);
    };
  }

  Quantity parameter(const std::string& n) {
    Parameter& p = params_.at(n);
    if (p.q) return *p.q;
    if (p.busy) {
      std::string cycle;
      for (const std::string& o : order_)
        if (params_.at(o).busy) cycle += o + " -> ";
      fail(p.value, p.field, "the parameters refer to one another in a circle (" + cycle + n + ")");
    }
    p.busy = true;
    static const Scope none;
    // Its own errors are at its own line: SceneError passes through the expression that used it.
    p.q = evaluate(p.value, p.field, none);
    p.busy = false;
    return *p.q;
  }
};

// ---- patterns ------------------------------------------------------------------------------

struct Placement {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d centre = Eigen::Vector3d::Zero(), shift = Eigen::Vector3d::Zero();  // scene lengths
  bool identity = true;
};

struct Patterns {
  Evaluator& ev;
  Budget& budget;
  bool used = false;

  double number(const Item& it, const std::string& field, Dimension want) {
    if (!it.isScalar()) fail(it, field, "expected a " + dimensionName(want));
    const Quantity q = ev.evaluate(it, field, {});
    const bool ok = q.dims == Dims::of(want) || q.dims.none();
    if (!ok) fail(it, field, "expected a " + dimensionName(want) + ", got " + q.dims.name());
    return q.value;
  }
  Eigen::Vector3d vec(const Item& it, const std::string& field, Dimension want) {
    if (it.kind != Item::Kind::Seq || it.seq.size() != 3) fail(it, field, "expected a list of three numbers [x, y, z]");
    return {number(it.seq[0], index(field, 0), want), number(it.seq[1], index(field, 1), want), number(it.seq[2], index(field, 2), want)};
  }

  // A 3-list of `it` moved by `p`: a point (rotated about the centre and shifted) or a
  // direction (rotated). Its text is rewritten only when it moves.
  void place(Item& it, const std::string& field, const Placement& p, bool point) {
    if (p.identity || it.kind != Item::Kind::Seq || it.seq.size() != 3) return;
    Eigen::Vector3d v;
    bool bare = true;
    for (int k = 0; k < 3; ++k) {
      const Item& c = it.seq[static_cast<std::size_t>(k)];
      if (!c.isScalar()) fail(c, index(field, static_cast<std::size_t>(k)), "expected a number");
      const Quantity q = ev.evaluate(c, index(field, static_cast<std::size_t>(k)), {});
      const Dims want = point ? Dims::of(Dimension::Length) : Dims{};
      if (!q.dims.none() && q.dims != want)
        fail(c, index(field, static_cast<std::size_t>(k)), "a pattern moves this " + std::string(point ? "point" : "direction") + ", so it must be a " +
                                                                 (point ? "length" : "plain number") + ", not " + q.dims.name());
      bare = bare && q.dims.none();
      v[k] = q.value;
    }
    const Eigen::Vector3d out = point ? Eigen::Vector3d(p.centre + p.rotation * (v - p.centre) + p.shift) : Eigen::Vector3d(p.rotation * v);
    for (int k = 0; k < 3; ++k) {
      Item& c = it.seq[static_cast<std::size_t>(k)];
      c.scalar = bare ? fmt::format("{}", out[k]) : quantityText({out[k], point ? Dims::of(Dimension::Length) : Dims{}}, ev.units());
      c.quoted = false;
    }
  }

  // The geometry of one entry: its ends and label anchors are points, its loads' directions
  // turn with it.
  void placeEntry(Item& e, const std::string& field, const Placement& p) {
    for (auto& kv : e.map) {
      const std::string& k = kv.first.scalar;
      if (k == "from" || k == "to" || k == "at") place(kv.second, join(field, k), p, true);
      if (k == "loads")
        for (std::size_t j = 0; j < kv.second.seq.size(); ++j)
          for (auto& lk : kv.second.seq[j].map)
            if (lk.first.scalar == "force" || lk.first.scalar == "moment") place(lk.second, index(join(field, k), j) + "." + lk.first.scalar, p, false);
    }
  }

  // `{i}` in a copy's text becomes its number, and `{EXPR}` the value of an expression of i,
  // angle and the parameters (`wire{2 * i - 1}`); other braces are left as they are.
  void substitute(Item& it, const std::string& field, const Evaluator::Scope& scope) {
    for (auto& e : it.seq) substitute(e, field, scope);
    for (auto& kv : it.map) substitute(kv.second, join(field, kv.first.scalar), scope);
    if (!it.isScalar()) return;
    std::string& s = it.scalar;
    for (std::size_t open = s.find('{'); open != std::string::npos; open = s.find('{', open + 1)) {
      const std::size_t close = s.find('}', open);
      if (close == std::string::npos) return;
      const std::string inside = s.substr(open + 1, close - open - 1);
      const auto names = expressionNames(inside);
      bool ours = false;
      for (const std::string& n : names ? *names : std::vector<std::string>{}) ours = ours || scope.count(n) || ev.isParameter(n);
      if (!ours) continue;
      Item expr = it;
      expr.scalar = inside;
      const Quantity q = ev.evaluate(expr, field, scope);
      if (!q.dims.none()) fail(it, field, "{" + inside + "} in a name must be a plain number, not " + q.dims.name());
      const std::string text = fmt::format("{}", q.value);
      s.replace(open, close - open + 1, text);
      open += text.empty() ? 0 : text.size() - 1;
    }
  }

  // One copy of `body` (an entry without its pattern): numbered, evaluated and moved.
  Item copyOf(const Item& body, const Item* override, const std::string& field, const Evaluator::Scope& scope, const Placement& p) {
    Item inst = override ? merged(body, *override) : body;
    substitute(inst, field, scope);
    ev.evaluateTree(inst, field, scope);
    placeEntry(inst, field, p);
    return inst;
  }

  // The instances of a list entry that holds `pattern:`.
  std::vector<Item> unroll(const Item& entry, const std::string& field) {
    used = true;
    const Item& spec = *entry.find("pattern");
    const std::string pf = join(field, "pattern");
    if (spec.kind != Item::Kind::Map) fail(spec, pf, "expected {polar: {...}} or {linear: {...}}, and optionally overrides:");
    for (const auto& kv : spec.map)
      if (kv.first.scalar != "polar" && kv.first.scalar != "linear" && kv.first.scalar != "overrides")
        fail(kv.first, join(pf, kv.first.scalar), "unknown field (expected one of: linear, overrides, polar)");
    const Item* polar = spec.find("polar");
    const Item* linear = spec.find("linear");
    if (!polar == !linear) fail(spec, pf, "give one of polar: or linear:");
    const Item& how = polar ? *polar : *linear;
    const std::string hf = join(pf, polar ? "polar" : "linear");
    if (how.kind != Item::Kind::Map) fail(how, hf, "expected a mapping");
    const std::set<std::string> allowed = polar ? std::set<std::string>{"count", "axis", "centre", "start", "step"} : std::set<std::string>{"count", "step"};
    for (const auto& kv : how.map)
      if (!allowed.count(kv.first.scalar)) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(kv.first, join(hf, kv.first.scalar), "unknown field (expected one of: " + list + ")");
      }
    const Item* countItem = how.find("count");
    if (!countItem) fail(how, join(hf, "count"), "missing required field");
    const double c = number(*countItem, join(hf, "count"), Dimension::Number);
    if (!(c >= 1 && c <= static_cast<double>(kMaxConstraints)) || c != std::floor(c))
      fail(*countItem, join(hf, "count"), "a pattern's count is a whole number from 1 to " + std::to_string(kMaxConstraints));
    const auto count = static_cast<std::size_t>(c);

    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ(), centre = Eigen::Vector3d::Zero(), step3 = Eigen::Vector3d::Zero();
    double start = 0, step = 2 * M_PI / static_cast<double>(count);
    if (polar) {
      if (const Item* a = how.find("axis")) {
        if (a->isScalar() && (a->scalar == "x" || a->scalar == "y" || a->scalar == "z"))
          axis = a->scalar == "x" ? Eigen::Vector3d::UnitX() : a->scalar == "y" ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitZ();
        else if (a->kind == Item::Kind::Seq)
          axis = vec(*a, join(hf, "axis"), Dimension::Number);
        else
          fail(*a, join(hf, "axis"), "expected x, y, z or a direction [x, y, z]");
        if (!(axis.norm() > 0)) fail(*a, join(hf, "axis"), "the axis must not be the zero vector");
        axis.normalize();
      }
      if (const Item* ce = how.find("centre")) centre = vec(*ce, join(hf, "centre"), Dimension::Length);
      if (const Item* s = how.find("start")) start = number(*s, join(hf, "start"), Dimension::Angle);
      if (const Item* s = how.find("step")) step = number(*s, join(hf, "step"), Dimension::Angle);
    } else {
      const Item* s = how.find("step");
      if (!s) fail(how, join(hf, "step"), "missing required field");
      step3 = vec(*s, join(hf, "step"), Dimension::Length);
    }
    std::map<std::size_t, const Item*> overrides;
    if (const Item* o = spec.find("overrides")) {
      if (o->kind != Item::Kind::Map) fail(*o, join(pf, "overrides"), "expected a mapping of instance numbers (1, 2, ...) to the fields they change");
      for (const auto& kv : o->map) {
        const std::string& k = kv.first.scalar;
        const std::string of = join(join(pf, "overrides"), k);
        if (k.empty() || k.size() > 6 || k.find_first_not_of("0123456789") != std::string::npos || std::stoul(k) < 1 || std::stoul(k) > count)
          fail(kv.first, of, "an override is keyed by an instance number from 1 to " + std::to_string(count));
        if (kv.second.kind != Item::Kind::Map) fail(kv.second, of, "expected a mapping of the fields this instance changes");
        overrides[std::stoul(k)] = &kv.second;
      }
    }

    Item body = entry;
    body.erase("pattern");
    const Item* point = body.find("point");
    const bool points = point && body.map.size() == 1;  // {pattern: ..., point: [x, y, z]}
    // {pattern: ..., entries: [A, B]}: a group repeated, A1, B1, A2, B2...
    const Item* group = body.find("entries");
    if (group) {
      if (body.map.size() != 1) fail(*group, join(field, "entries"), "a pattern of entries holds only pattern: and entries:");
      if (group->kind != Item::Kind::Seq || group->seq.empty()) fail(*group, join(field, "entries"), "expected a list of the entries each copy holds");
      if (!overrides.empty()) fail(spec, join(pf, "overrides"), "a pattern of entries takes no overrides: give each entry its own fields");
      for (std::size_t k = 0; k < group->seq.size(); ++k)
        if (group->seq[k].kind != Item::Kind::Map) fail(group->seq[k], index(join(field, "entries"), k), "expected a mapping");
    }
    budget.take(entry, count * size(body));
    std::vector<Item> out;
    for (std::size_t i = 1; i <= count; ++i) {
      const double angle = start + static_cast<double>(i - 1) * step;
      Placement p;
      if (polar && angle != 0.0) {
        p.identity = false;
        p.centre = centre;
        if (axis == Eigen::Vector3d::UnitZ() || axis == Eigen::Vector3d::UnitX() || axis == Eigen::Vector3d::UnitY()) {
          // About a coordinate axis: the plain 2-D rotation, so the axial coordinate is kept exactly.
          const int a = axis.x() == 1 ? 0 : axis.y() == 1 ? 1 : 2, u = (a + 1) % 3, w = (a + 2) % 3;
          p.rotation.setIdentity();
          p.rotation(u, u) = std::cos(angle), p.rotation(u, w) = -std::sin(angle);
          p.rotation(w, u) = std::sin(angle), p.rotation(w, w) = std::cos(angle);
        } else {
          p.rotation = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
        }
      }
      if (linear && i > 1) {
        p.identity = false;
        p.shift = static_cast<double>(i - 1) * step3;
      }
      const std::string instField = field + "(i=" + std::to_string(i) + ")";
      Evaluator::Scope scope{{"i", {static_cast<double>(i), {}}}};
      if (polar) scope["angle"] = {angle, Dims::of(Dimension::Angle)};
      if (points) {
        Item inst = *point;
        ev.evaluateTree(inst, instField, scope);
        place(inst, instField, p, true);
        out.push_back(std::move(inst));
      } else if (group) {
        for (std::size_t k = 0; k < group->seq.size(); ++k)
          out.push_back(copyOf(group->seq[k], nullptr, index(join(instField, "entries"), k), scope, p));
      } else {
        const auto o = overrides.find(i);
        out.push_back(copyOf(body, o == overrides.end() ? nullptr : o->second, instField, scope, p));
      }
    }
    return out;
  }

  // Unrolls every pattern in the lists of `it`.
  void expand(Item& it, const std::string& field) {
    if (it.kind == Item::Kind::Seq) {
      std::vector<Item> out;
      for (std::size_t k = 0; k < it.seq.size(); ++k) {
        Item& e = it.seq[k];
        if (e.kind == Item::Kind::Map && e.find("pattern")) {
          for (Item& inst : unroll(e, index(field, k))) out.push_back(std::move(inst));
        } else {
          expand(e, index(field, k));
          out.push_back(std::move(e));
        }
      }
      it.seq = std::move(out);
    }
    for (auto& kv : it.map) expand(kv.second, join(field, kv.first.scalar));
  }
};

// ---- writing the literal scene -------------------------------------------------------------

// A scalar as YAML: plain when it reads back as the same text, else double-quoted.
std::string scalarText(const Item& it, bool flow) {
  const std::string& s = it.scalar;
  bool plain = !it.quoted && !s.empty() && s.size() < 200;
  if (plain) {
    const std::string indicators = "-?:,[]{}#&*!|>'\"%@`";
    plain = indicators.find(s.front()) == std::string::npos || (s.front() == '-' && s.size() > 1 && s[1] != ' ');
    plain = plain && s.back() != ' ' && s.back() != ':' && s.find(": ") == std::string::npos && s.find(" #") == std::string::npos;
    for (unsigned char c : s) plain = plain && c >= 0x20 && c != 0x7f;
    if (flow) plain = plain && s.find_first_of(",[]{}") == std::string::npos;
    if (s == "~" || s == "null" || s == "Null" || s == "NULL") plain = false;
  }
  if (plain) return s;
  std::string out = "\"";
  for (unsigned char c : s) {
    if (c == '"') out += "\\\"";
    else if (c == '\\') out += "\\\\";
    else if (c == '\n') out += "\\n";
    else if (c == '\t') out += "\\t";
    else if (c < 0x20 || c == 0x7f) out += fmt::format("\\x{:02x}", c);
    else out += static_cast<char>(c);
  }
  return out + "\"";
}

class Writer {
 public:
  std::string text;
  std::shared_ptr<detail::SourceMap> map = std::make_shared<detail::SourceMap>();

  void document(const Item& root) {
    if (root.kind == Item::Kind::Map && !root.map.empty()) {
      mapBlock(root, 0);
    } else {
      record(root);
      inlineValue(root);
      newline();
    }
  }

 private:
  int line_ = 1;
  int column() const {
    const auto nl = text.rfind('\n');
    return static_cast<int>(nl == std::string::npos ? text.size() : text.size() - nl - 1) + 1;
  }
  void newline() {
    text += '\n';
    ++line_;
  }
  static YAML::NodeType::value type(const Item& it) {
    switch (it.kind) {
      case Item::Kind::Scalar: return YAML::NodeType::Scalar;
      case Item::Kind::Seq: return YAML::NodeType::Sequence;
      case Item::Kind::Map: return YAML::NodeType::Map;
      default: return YAML::NodeType::Null;
    }
  }
  void record(const Item& it) { map->add(line_, column(), type(it), it.where); }

  static bool flowable(const Item& it) {
    if (it.kind == Item::Kind::Scalar || it.kind == Item::Kind::Null) return true;
    if (it.kind == Item::Kind::Seq) {
      for (const Item& e : it.seq)
        if (!(e.isScalar() || e.kind == Item::Kind::Null || (e.kind == Item::Kind::Seq && flowable(e)))) return false;
      return true;
    }
    return it.map.empty();
  }
  // A scalar, an empty collection or a list of scalars (and lists of them) on one line.
  void inlineValue(const Item& it) {
    switch (it.kind) {
      case Item::Kind::Scalar: text += scalarText(it, true); break;
      case Item::Kind::Null: text += "null"; break;
      case Item::Kind::Map: text += "{}"; break;
      case Item::Kind::Seq:
        text += "[";
        for (std::size_t k = 0; k < it.seq.size(); ++k) {
          if (k) text += ", ";
          record(it.seq[k]);
          inlineValue(it.seq[k]);
        }
        text += "]";
        break;
    }
  }
  void value(const Item& v, int indent) {
    if (flowable(v)) {
      text += " ";
      record(v);
      inlineValue(v);
      newline();
    } else if (v.kind == Item::Kind::Map) {
      newline();
      text += std::string(static_cast<std::size_t>(indent + 2), ' ');
      mapBlock(v, indent + 2);
    } else {
      newline();
      text += std::string(static_cast<std::size_t>(indent + 2), ' ');
      seqBlock(v, indent + 2);
    }
  }
  // The block mapping `m`, whose first key goes where the text now ends.
  void mapBlock(const Item& m, int indent) {
    record(m);
    for (std::size_t k = 0; k < m.map.size(); ++k) {
      if (k) text += std::string(static_cast<std::size_t>(indent), ' ');
      record(m.map[k].first);
      text += scalarText(m.map[k].first, true) + ":";
      value(m.map[k].second, indent);
    }
  }
  void seqBlock(const Item& s, int indent) {
    record(s);
    for (std::size_t k = 0; k < s.seq.size(); ++k) {
      if (k) text += std::string(static_cast<std::size_t>(indent), ' ');
      text += "- ";
      const Item& e = s.seq[k];
      if (e.kind == Item::Kind::Map && !e.map.empty()) {
        mapBlock(e, indent + 2);
      } else if (flowable(e)) {
        record(e);
        inlineValue(e);
        newline();
      } else {
        seqBlock(e, indent + 2);
      }
    }
  }
};

bool hasKey(const Item& it, const std::string& key) {
  if (it.kind == Item::Kind::Map && it.find(key)) return true;
  for (const auto& e : it.seq)
    if (hasKey(e, key)) return true;
  for (const auto& kv : it.map)
    if (hasKey(kv.second, key)) return true;
  return false;
}

// Whether `n` could need expanding: a key of the parametric syntax, or a value outside the
// text fields that is not a plain number. A quick look, so that a literal scene (and every
// design of a study of one) is read as it is without being copied.
bool mayNeedExpansion(const YAML::Node& n, bool top) {
  switch (n.Type()) {
    case YAML::NodeType::Scalar: {
      // Without parameters (their key returns first), no name is defined.
      return readsAsExpression(n.Scalar(), [](const std::string&) { return false; });
    }
    case YAML::NodeType::Sequence:
      for (const auto& e : n)
        if (mayNeedExpansion(e, false)) return true;
      return false;
    case YAML::NodeType::Map:
      for (const auto& kv : n) {
        if (!kv.first.IsScalar()) continue;
        const std::string& k = kv.first.Scalar();
        if (k == "include" || k == "pattern" || (top && (k == "parameters" || k == "defaults"))) return true;
        if (textKeys().count(k) || (top && k == "units")) continue;
        if (mayNeedExpansion(kv.second, false)) return true;
      }
      return false;
    default:
      return false;
  }
}

}  // namespace

ExpandedScene expandScene(const YAML::Node& tree, const std::string& path, bool always) {
  if (!always && !mayNeedExpansion(tree, true)) return {};
  Budget budget;
  Item root = fromYaml(tree, path, budget);
  if (root.kind != Item::Kind::Map) return {};  // the reader says what a scene is
  bool expanded = false;

  std::vector<std::string> included;
  if (hasKey(root, "include")) {
    Includes inc{path, budget, {}, {}};
    std::error_code ec;
    const fs::path real = fs::weakly_canonical(path, ec);
    if (!ec) inc.stack.push_back(real.string());
    inc.resolve(root, path, "");
    included = inc.read_;
    expanded = true;
  }

  // The units every expression is read in; a unit the reader will refuse is its error to report.
  UnitSystem units;
  if (const Item* u = root.find("units"); u && u->kind == Item::Kind::Map) {
    const auto text = [&](const char* k, const char* d) {
      const Item* v = u->find(k);
      return v && v->isScalar() ? v->scalar : std::string(d);
    };
    try {
      units = UnitSystem::make(text("length", "m"), text("force", "N"), text("pressure", ""));
    } catch (const UnitError&) {
    }
  }
  Evaluator ev(units);
  if (const Item* p = root.find("parameters")) {
    if (p->kind != Item::Kind::Map) fail(*p, "parameters", "expected a mapping of names to values (R: 1.5574 in)");
    for (const auto& kv : p->map) ev.define(kv.first, kv.second);
    ev.evaluateAll();
    root.erase("parameters");
    expanded = true;
  }
  Item defaults;
  if (const Item* d = root.find("defaults")) {
    if (d->kind != Item::Kind::Map) fail(*d, "defaults", "expected a mapping of constraint kinds (wire, tca) to the fields they default");
    for (const auto& kv : d->map) {
      if (kv.first.scalar != "wire" && kv.first.scalar != "tca") fail(kv.first, "defaults." + kv.first.scalar, "unknown kind (expected wire or tca)");
      if (kv.second.kind != Item::Kind::Map) fail(kv.second, "defaults." + kv.first.scalar, "expected a mapping of constraint fields");
      for (const auto& f : kv.second.map)
        if (f.first.scalar == "name" || f.first.scalar == "from" || f.first.scalar == "to" || f.first.scalar == "kind")
          fail(f.first, "defaults." + kv.first.scalar + "." + f.first.scalar, "a default cannot give a constraint's " + f.first.scalar);
    }
    defaults = *d;
    root.erase("defaults");
    expanded = true;
  }

  Patterns patterns{ev, budget};
  patterns.expand(root, "");
  expanded = expanded || patterns.used;

  if (defaults.kind == Item::Kind::Map)
    if (Item* cs = root.find("constraints"); cs && cs->kind == Item::Kind::Seq)
      for (Item& c : cs->seq) {
        if (c.kind != Item::Kind::Map) continue;
        const Item* kind = c.find("kind");
        const std::string k = kind && kind->isScalar() ? kind->scalar : "wire";
        if (const Item* d = defaults.find(k)) c = filledIn(c, *d);
      }

  expanded = ev.evaluateTree(root, "", {}) || expanded;
  if (!expanded && !always) return {};
  Writer w;
  w.document(root);
  return {true, w.text, w.map, included};
}

}  // namespace app

namespace app {

namespace {
// A value given to the expanded scene must be literal: no parameter is in scope there.
void checkLiteral(const YAML::Node& value, const YAML::Node& parameters, const SceneOverride& o) {
  if (value.IsScalar()) {
    const auto isParameter = [&](const std::string& n) { return parameters.IsMap() && parameters[n]; };
    if (readsAsExpression(value.Scalar(), isParameter))
      throw UnitError("--set " + o.path + ": \"" + value.Scalar() +
                      "\" is an expression, but this path names the expanded scene, whose values are literal: give a number, or set a parameter (--set parameters.NAME=...)");
  }
  if (value.IsSequence() || value.IsMap())
    for (const auto& e : value) checkLiteral(value.IsMap() ? e.second : e, parameters, o);
}
}  // namespace

LiteralScene literalScene(YAML::Node tree, const std::string& path, const std::vector<SceneOverride>& overrides, bool always) {
  std::vector<const SceneOverride*> after;
  for (const SceneOverride& o : overrides) {
    if (namesWrittenScene(o.path)) detail::applyOverride(tree, o, path);
    else after.push_back(&o);
  }
  LiteralScene out;
  out.expansion = expandScene(tree, path, always);
  out.tree = out.expansion.expanded ? detail::parseYaml(out.expansion.text, path, "expanded scene") : tree;
  for (const SceneOverride* o : after) applyToLiteral(out.tree, tree, *o, path);
  out.changedAfterExpansion = out.expansion.expanded && !after.empty();
  return out;
}

void applyToLiteral(YAML::Node& literal, const YAML::Node& written, const SceneOverride& o, const std::string& path) {
  const YAML::Node parameters = written.IsMap() ? written["parameters"] : YAML::Node();
  try {
    checkLiteral(YAML::Load(o.value), parameters, o);
  } catch (const YAML::Exception&) {
    // applyOverride says what is wrong with the value
  }
  detail::applyOverride(literal, o, path);
}

}  // namespace app
