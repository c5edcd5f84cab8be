// `--set PATH=VALUE`: scene values replaced from the command line before the scene is read,
// as OpenSCAD's -D sets a variable, so that a sweep needs no edited copies of a scene.

#include <yaml-cpp/yaml.h>

#include <string>
#include <variant>
#include <vector>

#include "app/scene.h"
#include "app/units.h"
#include "app/yaml_reader.h"

namespace app {

namespace {

using Step = std::variant<std::string, std::size_t>;  // a key, or an index into a list

std::vector<Step> parsePath(const std::string& path) {
  const auto bad = [&](const std::string& why) { return UnitError("--set " + path + ": " + why); };
  std::vector<Step> steps;
  std::size_t i = 0;
  while (i < path.size()) {
    if (path[i] == '[') {
      const std::size_t close = path.find(']', i);
      if (close == std::string::npos) throw bad("an index opened with [ is not closed");
      const std::string digits = path.substr(i + 1, close - i - 1);
      if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos)
        throw bad("[" + digits + "] is not a list index (0, 1, 2, ...)");
      steps.emplace_back(static_cast<std::size_t>(std::stoul(digits)));
      i = close + 1;
      if (i < path.size() && path[i] == '.') {
        ++i;
        if (i == path.size()) throw bad("the path ends in a dot");
      }
      continue;
    }
    const std::size_t end = path.find_first_of(".[", i);
    const std::string key = path.substr(i, end == std::string::npos ? std::string::npos : end - i);
    if (key.empty()) throw bad("an empty key");
    steps.emplace_back(key);
    i = end == std::string::npos ? path.size() : end;
    if (i < path.size() && path[i] == '.') {
      ++i;
      if (i == path.size()) throw bad("the path ends in a dot");
    }
  }
  if (steps.empty()) throw bad("no path");
  return steps;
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

std::string describe(const std::vector<Step>& steps, std::size_t upTo) {
  std::string s;
  for (std::size_t k = 0; k < upTo; ++k) {
    if (const auto* key = std::get_if<std::string>(&steps[k])) s += (s.empty() ? "" : ".") + *key;
    else s += "[" + std::to_string(std::get<std::size_t>(steps[k])) + "]";
  }
  return s.empty() ? "the scene" : s;
}

}  // namespace

SceneOverride parseSceneOverride(const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) throw UnitError("--set " + text + ": expected PATH=VALUE, e.g. constraints[0].diameter=0.6");
  SceneOverride o{text.substr(0, eq), text.substr(eq + 1)};
  parsePath(o.path);  // a malformed path fails here, before any scene is read
  return o;
}

namespace detail {

void applyOverride(YAML::Node& root, const SceneOverride& o, const std::string& file) {
  const std::vector<Step> steps = parsePath(o.path);
  YAML::Node value;
  try {
    value = unmarked(YAML::Load(o.value));
  } catch (const YAML::Exception& e) {
    throw UnitError("--set " + o.path + ": the value \"" + o.value + "\" is not YAML (" + e.msg + ")");
  }
  // yaml-cpp nodes are handles: walking copies of them walks the tree itself.
  YAML::Node at = root;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const bool last = k + 1 == steps.size();
    if (const auto* index = std::get_if<std::size_t>(&steps[k])) {
      if (!at.IsSequence())
        throw UnitError("--set " + o.path + ": " + describe(steps, k) + " in " + file + " is not a list");
      if (*index >= at.size())
        throw UnitError("--set " + o.path + ": " + describe(steps, k) + " in " + file + " has " + std::to_string(at.size()) +
                        " entries, so [" + std::to_string(*index) + "] is not one of them");
      if (last) at[*index] = value;
      else at.reset(at[*index]);
      continue;
    }
    const std::string& key = std::get<std::string>(steps[k]);
    if (!at.IsMap()) throw UnitError("--set " + o.path + ": " + describe(steps, k) + " in " + file + " is not a mapping of keys");
    const YAML::Node& constAt = at;
    if (last) {
      at[key] = value;  // a new key is checked as the scene's own would be, when it is read
    } else {
      if (!constAt[key]) throw UnitError("--set " + o.path + ": " + file + " has no " + describe(steps, k + 1));
      at.reset(at[key]);
    }
  }
}

}  // namespace detail
}  // namespace app
