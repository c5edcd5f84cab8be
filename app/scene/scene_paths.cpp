// Scene paths: `--set PATH=VALUE` (scene values replaced from the command line before the
// scene is read, as OpenSCAD's -D sets a variable) and the wildcard paths of the numbers a
// sweep, a tolerance study or a fit varies.

#include "app/scene/scene_paths.h"

#include <fmt/format.h>

#include <cerrno>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <variant>
#include <vector>

#include "app/scene/units.h"
#include "app/scene/yaml_reader.h"

namespace app {

namespace {

struct AnyIndex {};  // [*]
struct AnyKey {};    // *
using Step = std::variant<std::string, std::size_t, AnyIndex, AnyKey>;

std::vector<Step> parsePath(const std::string& path, const std::string& what) {
  const auto bad = [&](const std::string& why) { return UnitError(what + " " + path + ": " + why); };
  std::vector<Step> steps;
  std::size_t i = 0;
  const auto afterStep = [&] {
    if (i < path.size() && path[i] == '.') {
      ++i;
      if (i == path.size()) throw bad("the path ends in a dot");
    }
  };
  while (i < path.size()) {
    if (path[i] == '[') {
      const std::size_t close = path.find(']', i);
      if (close == std::string::npos) throw bad("an index opened with [ is not closed");
      const std::string digits = path.substr(i + 1, close - i - 1);
      if (digits == "*") {
        steps.emplace_back(AnyIndex{});
      } else {
        if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos)
          throw bad("[" + digits + "] is not a list index (0, 1, 2, ..., or * for every entry)");
        steps.emplace_back(static_cast<std::size_t>(std::stoul(digits)));
      }
      i = close + 1;
      afterStep();
      continue;
    }
    const std::size_t end = path.find_first_of(".[", i);
    const std::string key = path.substr(i, end == std::string::npos ? std::string::npos : end - i);
    if (key.empty()) throw bad("an empty key");
    if (key == "*") steps.emplace_back(AnyKey{});
    else steps.emplace_back(key);
    i = end == std::string::npos ? path.size() : end;
    afterStep();
  }
  if (steps.empty()) throw bad("no path");
  return steps;
}

std::string describe(const std::vector<Step>& steps) {
  std::string s;
  for (const Step& st : steps) {
    if (const auto* key = std::get_if<std::string>(&st)) s += (s.empty() ? "" : ".") + *key;
    else if (const auto* index = std::get_if<std::size_t>(&st)) s += "[" + std::to_string(*index) + "]";
    else if (std::holds_alternative<AnyIndex>(st)) s += "[*]";
    else s += (s.empty() ? "" : ".") + std::string("*");
  }
  return s.empty() ? "the scene" : s;
}

// A copy of `n` without marks: a value from the command line has no line in the scene.
YAML::Node unmarked(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Scalar: {
      YAML::Node s(n.Scalar());
      if (n.Tag() == "!") s.SetTag("!");  // quoted: stays a string
      return s;
    }
    case YAML::NodeType::Sequence: {
      YAML::Node s(YAML::NodeType::Sequence);
      for (const auto& e : n) s.push_back(unmarked(e));
      return s;
    }
    case YAML::NodeType::Map: {
      YAML::Node m(YAML::NodeType::Map);
      for (const auto& kv : n) m[unmarked(kv.first)] = unmarked(kv.second);
      return m;
    }
    default:
      return YAML::Node(YAML::NodeType::Null);
  }
}

// Walks `steps` from `at`, collecting every concrete path that exists (the last key may be
// new with `mayAdd`). `miss` keeps why the first branch that ended early did.
struct Walk {
  const std::vector<Step>& steps;
  const std::string& pattern;
  const std::string& file;
  const std::string& what;
  bool mayAdd;
  std::vector<std::vector<Step>> found;
  std::string miss;

  void note(const std::string& why) {
    if (miss.empty()) miss = what + " " + pattern + ": " + why;
  }

  void from(const YAML::Node& at, std::size_t k, std::vector<Step>& prefix) {
    if (k == steps.size()) {
      found.push_back(prefix);
      return;
    }
    const bool last = k + 1 == steps.size();
    const auto step = [&](const Step& s, const YAML::Node& next) {
      prefix.push_back(s);
      from(next, k + 1, prefix);
      prefix.pop_back();
    };
    const Step& s = steps[k];
    if (std::holds_alternative<std::size_t>(s) || std::holds_alternative<AnyIndex>(s)) {
      if (!at.IsSequence()) return note(describe(prefix) + " in " + file + " is not a list");
      if (const auto* index = std::get_if<std::size_t>(&s)) {
        if (*index >= at.size())
          return note(describe(prefix) + " in " + file + " has " + std::to_string(at.size()) + " entries, so [" + std::to_string(*index) +
                      "] is not one of them");
        return step(s, at[*index]);
      }
      if (at.size() == 0) return note(describe(prefix) + " in " + file + " is an empty list");
      for (std::size_t i = 0; i < at.size(); ++i) step(Step{i}, at[i]);
      return;
    }
    if (!at.IsMap()) return note(describe(prefix) + " in " + file + " is not a mapping of keys");
    if (std::holds_alternative<AnyKey>(s)) {
      if (at.size() == 0) return note(describe(prefix) + " in " + file + " has no keys");
      for (const auto& kv : at)
        if (kv.first.IsScalar()) step(Step{kv.first.Scalar()}, kv.second);
      return;
    }
    const std::string& key = std::get<std::string>(s);
    const YAML::Node next = at[key];
    if (next) return step(s, next);
    if (last && mayAdd) {
      prefix.push_back(s);
      found.push_back(prefix);
      prefix.pop_back();
      return;
    }
    prefix.push_back(s);
    note(file + " has no " + describe(prefix));
    prefix.pop_back();
  }
};

std::vector<std::vector<Step>> expand(const YAML::Node& root, const std::string& pattern, const std::string& file, bool mayAdd, const std::string& what) {
  const std::vector<Step> steps = parsePath(pattern, what);
  Walk w{steps, pattern, file, what, mayAdd, {}, {}};
  std::vector<Step> prefix;
  w.from(root, 0, prefix);
  if (w.found.empty()) throw UnitError(w.miss.empty() ? what + " " + pattern + ": " + file + " has nothing there" : w.miss);
  return w.found;
}

// The node at a concrete path (which exists, up to its last key).
void assign(YAML::Node root, const std::vector<Step>& steps, const YAML::Node& value) {
  // yaml-cpp nodes are handles: walking copies of them walks the tree itself.
  YAML::Node at = root;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const bool last = k + 1 == steps.size();
    if (const auto* index = std::get_if<std::size_t>(&steps[k])) {
      if (last) at[*index] = value;
      else at.reset(at[*index]);
    } else {
      const std::string& key = std::get<std::string>(steps[k]);
      if (last) at[key] = value;  // a new key is checked as the scene's own would be, when it is read
      else at.reset(at[key]);
    }
  }
}

YAML::Node nodeAt(const YAML::Node& root, const std::vector<Step>& steps) {
  YAML::Node at = root;
  for (const Step& s : steps) {
    if (const auto* index = std::get_if<std::size_t>(&s)) at.reset(at[*index]);
    else at.reset(at[std::get<std::string>(s)]);
  }
  return at;
}

}  // namespace

// "0.5298" -> (0.5298, ""), "316 kPa" -> (316, "kPa"); false for text that is not a number.
bool splitSceneNumber(const std::string& text, double& value, std::string& unit) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  value = std::strtod(begin, &end);
  if (end == begin || errno == ERANGE || !std::isfinite(value)) return false;
  unit = end;
  const auto first = unit.find_first_not_of(" \t");
  unit = first == std::string::npos ? "" : unit.substr(first, unit.find_last_not_of(" \t") - first + 1);
  return true;
}


std::string exactText(double x) { return fmt::format("{}", x); }

std::string SceneNumber::textOf(double v) const { return unit.empty() ? exactText(v) : exactText(v) + " " + unit; }

bool namesWrittenScene(const std::string& path) {
  const std::vector<Step> steps = parsePath(path, "the path");
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const auto* key = std::get_if<std::string>(&steps[k]);
    if (!key) continue;
    if (k == 0 && (*key == "parameters" || *key == "defaults")) return true;
    if (*key == "include" || *key == "pattern" || *key == "entries") return true;
  }
  return false;
}

std::vector<std::string> expandScenePath(const YAML::Node& root, const std::string& pattern, const std::string& file, bool mayAddLastKey) {
  std::vector<std::string> out;
  for (const auto& steps : expand(root, pattern, file, mayAddLastKey, "the path")) out.push_back(describe(steps));
  return out;
}

std::vector<SceneNumber> sceneNumbers(const YAML::Node& root, const std::string& pattern, const std::string& file) {
  std::vector<SceneNumber> out;
  for (const auto& steps : expand(root, pattern, file, false, "the path")) {
    const YAML::Node n = nodeAt(root, steps);
    const auto add = [&](const YAML::Node& scalar, const std::string& path) {
      SceneNumber number{path, 0.0, "", std::string::npos};
      if (!scalar.Mark().is_null()) {
        number.offset = static_cast<std::size_t>(scalar.Mark().pos);
        number.line = scalar.Mark().line + 1;
        number.column = scalar.Mark().column + 1;
      }
      if (!scalar.IsScalar() || !splitSceneNumber(scalar.Scalar(), number.value, number.unit))
        throw UnitError("the path " + pattern + ": " + path + " in " + file + " is not a number" +
                        (scalar.IsScalar() ? " (it is \"" + scalar.Scalar().substr(0, 40) + "\")" : ""));
      out.push_back(number);
    };
    if (n.IsSequence()) {
      for (std::size_t i = 0; i < n.size(); ++i) add(n[i], describe(steps) + "[" + std::to_string(i) + "]");
    } else {
      add(n, describe(steps));
    }
  }
  return out;
}

std::string studyPattern(const std::string& pattern) { return pattern == "calibration" ? "calibrations.*.scale" : pattern; }

std::vector<SceneNumber> studyNumbers(const YAML::Node& root, const std::string& pattern, const std::string& file) {
  return sceneNumbers(root, studyPattern(pattern), file);
}

std::vector<SceneOverride> studyDefaults(const YAML::Node& root, const std::string& pattern, const std::string& file) {
  // Keys a file may leave out, with the value they then have.
  static const std::vector<std::pair<std::string, std::string>> kDefaults{{"scale", "1"}, {"force_scale", "[1, 1, 1]"}};
  const std::string full = studyPattern(pattern);
  const std::size_t dot = full.rfind('.');
  if (dot == std::string::npos) return {};
  const std::string parent = full.substr(0, dot), key = full.substr(dot + 1);
  const auto d = std::find_if(kDefaults.begin(), kDefaults.end(), [&](const auto& kv) { return kv.first == key; });
  if (d == kDefaults.end()) return {};
  std::vector<SceneOverride> out;
  try {
    for (const auto& steps : expand(root, parent, file, false, "the path"))
      if (nodeAt(root, steps).IsMap() && !nodeAt(root, steps)[key]) out.push_back({describe(steps) + "." + key, d->second});
  } catch (const UnitError&) {
    return {};  // the path is wrong before its last key: sceneNumbers says how
  }
  return out;
}

SceneOverride parseSceneOverride(const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) throw UnitError("--set " + text + ": expected PATH=VALUE, e.g. constraints[0].diameter=0.6");
  SceneOverride o{text.substr(0, eq), text.substr(eq + 1)};
  parsePath(o.path, "--set");  // a malformed path fails here, before any scene is read
  return o;
}

YAML::Node sceneTree(const std::string& text, const std::string& path) { return detail::parseYaml(text, path, "scene file"); }

namespace detail {

void applyOverride(YAML::Node& root, const SceneOverride& o, const std::string& file) {
  YAML::Node value;
  try {
    const YAML::Node parsed = YAML::Load(o.value);
    // yaml-cpp stops at the end of a flow collection and drops what follows ("[0,0,50]x").
    const auto last = o.value.find_last_not_of(" \t");
    if (parsed.IsSequence() && parsed.Style() == YAML::EmitterStyle::Flow && last != std::string::npos && o.value[last] != ']')
      throw UnitError("--set " + o.path + ": the value \"" + o.value + "\" has text after its closing ]");
    if (parsed.IsMap() && parsed.Style() == YAML::EmitterStyle::Flow && last != std::string::npos && o.value[last] != '}')
      throw UnitError("--set " + o.path + ": the value \"" + o.value + "\" has text after its closing }");
    // Before it is copied: a value of aliases of aliases expands to billions of values.
    if (!detail::withinExpandedSize(parsed, 10'000))
      throw UnitError("--set " + o.path + ": the value expands to more than 10000 values through its aliases (*name)");
    value = unmarked(parsed);
  } catch (const YAML::Exception& e) {
    throw UnitError("--set " + o.path + ": the value \"" + o.value + "\" is not YAML (" + e.msg + ")");
  }
  // Every place the path names gets its own copy of the value.
  for (const auto& steps : expand(root, o.path, file, true, "--set")) assign(root, steps, unmarked(value));
}

}  // namespace detail
}  // namespace app
