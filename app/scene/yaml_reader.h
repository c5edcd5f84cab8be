#pragma once
// Internal to the app library: reading YAML with a file name and a field path, so every
// error can name the file, line, column and field (SceneError).

#include <cctype>
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <tuple>

#include "app/scene/scene.h"
#include "geometry/file_access.h"
#include "render/escape.h"

namespace app::detail {

/// Applies one `--set PATH=VALUE` to a scene's YAML tree (scene_paths.cpp). The new value
/// carries no line: errors about it name the file and the field. Throws UnitError for a
/// path the scene does not have.
void applyOverride(YAML::Node& root, const SceneOverride& o, const std::string& file);

/// Where each value of an expanded scene's text came from (app/scene/scene_expand.h): by
/// line, column (1-based) and node type, since a block mapping and its first key share a
/// position.
struct SourceMap {
  std::map<std::tuple<int, int, int>, SceneLocation> at;
  void add(int line, int column, YAML::NodeType::value type, const SceneLocation& where) { at[{line, column, static_cast<int>(type)}] = where; }
  const SceneLocation* find(int line, int column, YAML::NodeType::value type) const {
    const auto it = at.find({line, column, static_cast<int>(type)});
    return it == at.end() ? nullptr : &it->second;
  }
  /// How many scalars of the expanded text came from the scalar at `where` (a pattern's
  /// template makes one per copy).
  std::size_t uses(const SceneLocation& where) const {
    std::size_t n = 0;
    for (const auto& [key, w] : at)
      if (std::get<2>(key) == static_cast<int>(YAML::NodeType::Scalar) && w.line == where.line && w.column == where.column && w.file == where.file) ++n;
    return n;
  }
};

/// The offset in `text` of line `line`, column `column` (both from 1); npos past its end.
inline std::size_t offsetOf(const std::string& text, int line, int column) {
  if (line < 1 || column < 1) return std::string::npos;
  std::size_t at = 0;
  for (int l = 1; l < line; ++l) {
    at = text.find('\n', at);
    if (at == std::string::npos) return std::string::npos;
    ++at;
  }
  const std::size_t eol = text.find('\n', at);
  const std::size_t pos = at + static_cast<std::size_t>(column - 1);
  return pos < (eol == std::string::npos ? text.size() : eol) ? pos : std::string::npos;
}

// Walks the YAML tree with the file name and a field path, so every error can say where.
class Reader {
 public:
  explicit Reader(std::string file, std::shared_ptr<const SourceMap> sources = nullptr) : file_(std::move(file)), sources_(std::move(sources)) {}

  SceneLocation at(const YAML::Node& n) const {
    const YAML::Mark m = n.Mark();
    if (m.is_null()) return {file_, 0, 0};
    if (sources_) {
      // A value of an expanded scene: the line of the file that made it.
      if (const SceneLocation* w = sources_->find(m.line + 1, m.column + 1, n.Type())) return *w;
      return {file_, 0, 0};
    }
    return {file_, m.line + 1, m.column + 1};
  }
  [[noreturn]] void fail(const YAML::Node& n, const std::string& field, const std::string& msg) const {
    throw SceneError(at(n), field, msg);
  }

  // A mapping's key: plain text (a complex key such as `? {k: v}` is an error at its line).
  std::string key(const YAML::Node& k, const std::string& field) const {
    if (!k.IsScalar()) fail(k, field, "a key must be plain text");
    plainText(k, field);
    return k.Scalar();
  }

  // Keys of a mapping, each once: a repeated key is an error (YAML says keys are unique;
  // silently keeping one of two values would hide a typo).
  void uniqueKeys(const YAML::Node& map, const std::string& field) const {
    std::set<std::string> seen;
    for (const auto& kv : map)
      if (!seen.insert(key(kv.first, field)).second) fail(kv.first, join(field, kv.first.Scalar()), "this key appears twice");
  }

  // Checks that `map` is a mapping holding only `allowed` keys, each once.
  void expectMap(const YAML::Node& map, const std::string& field, const std::set<std::string>& allowed) const {
    if (!map.IsMap()) fail(map, field, "expected a mapping of keys to values");
    uniqueKeys(map, field);
    for (const auto& kv : map) {
      const std::string key = kv.first.Scalar();
      if (!allowed.count(key)) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(kv.first, join(field, key), "unknown field (expected one of: " + list + ")");
      }
    }
  }

  YAML::Node require(const YAML::Node& map, const std::string& key, const std::string& field) const {
    const YAML::Node n = map[key];
    if (!n || n.IsNull()) fail(map, join(field, key), "missing required field");
    return n;
  }

  std::string string(const YAML::Node& n, const std::string& field) const {
    if (!n.IsScalar()) fail(n, field, "expected a text value");
    plainText(n, field);
    return n.Scalar();
  }

  /// A name that names output files (views, animations, turntables): ASCII letters, digits
  /// and - _ . +, starting with a letter or digit, at most 64 characters. Other names are
  /// any text without control characters; each output escapes them as it needs (render/escape.h).
  std::string fileName(const YAML::Node& n, const std::string& field, const std::string& what) const {
    const std::string v = string(n, field);
    bool ok = !v.empty() && v.size() <= 64 && std::isalnum(static_cast<unsigned char>(v[0]));
    for (char c : v) ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.' || c == '+');
    if (!ok)
      fail(n, field, "a " + what + " name names its output files: use 1 to 64 ASCII letters, digits and - _ . +, starting with a letter or digit");
    return v;
  }

  // Text in a scene holds no control characters but newline and tab: a name or a
  // description that could rewrite a terminal line or break an SVG is refused where it is.
  void plainText(const YAML::Node& n, const std::string& field) const {
    if (const std::size_t at = render::firstControlCharacter(n.Scalar()); at != std::string::npos)
      fail(n, field, "the text holds a control character (byte " + std::to_string(at) + "); text in a scene may hold newlines and tabs, no other control characters");
  }

  double quantity(const YAML::Node& n, const std::string& field, Dimension dim, const UnitSystem& u) const {
    if (!n.IsScalar()) fail(n, field, "expected a " + dimensionName(dim) + " (a number, optionally with a unit)");
    try {
      return parseQuantity(n.Scalar(), dim, u);
    } catch (const UnitError& e) {
      fail(n, field, e.what());
    }
  }

  fact::Vec3 vec3(const YAML::Node& n, const std::string& field, Dimension dim, const UnitSystem& u) const {
    if (!n.IsSequence() || n.size() != 3) fail(n, field, "expected a list of three numbers [x, y, z]");
    fact::Vec3 v;
    for (std::size_t i = 0; i < 3; ++i) v[static_cast<Eigen::Index>(i)] = quantity(n[i], field + "[" + std::to_string(i) + "]", dim, u);
    return v;
  }

  bool boolean(const YAML::Node& n, const std::string& field) const {
    bool b = false;
    if (!n.IsScalar() || !YAML::convert<bool>::decode(n, b)) fail(n, field, "expected true or false");
    return b;
  }

  int integer(const YAML::Node& n, const std::string& field) const {
    int i = 0;
    if (!n.IsScalar() || !YAML::convert<int>::decode(n, i)) fail(n, field, "expected a whole number");
    return i;
  }

  static std::string join(const std::string& a, const std::string& b) { return a.empty() ? b : a + "." + b; }
  static std::string index(const std::string& a, std::size_t i) { return a + "[" + std::to_string(i) + "]"; }

 private:
  std::string file_;
  std::shared_ptr<const SourceMap> sources_;
};

/// The text of `path`, by the rules of geometry/file_access.h (a regular file, inside the
/// confinement, at most 64 MiB); SceneError naming the file and why when it cannot be read.
inline std::string readTextFile(const std::string& path, const std::string& what, std::uintmax_t maxBytes = geometry::kMaxTextFileBytes) {
  try {
    return geometry::readFileChecked(path, what, maxBytes);
  } catch (const geometry::ReadRefused& e) {
    throw SceneError({path, 0, 0}, "", e.reason());
  }
}

/// Standard input as text, up to the same cap (a scene piped from /dev/zero ends here).
inline std::string readStandardInput(const std::string& what, std::uintmax_t maxBytes = geometry::kMaxTextFileBytes) {
  std::string text;
  char buf[1 << 16];
  while (std::cin.read(buf, sizeof buf) || std::cin.gcount() > 0) {
    text.append(buf, static_cast<std::size_t>(std::cin.gcount()));
    if (text.size() > maxBytes)
      throw SceneError({"<stdin>", 0, 0}, "", "the " + what + " on standard input is over the limit of " + std::to_string(maxBytes >> 20) + " MiB");
  }
  if (std::cin.bad()) throw SceneError({"<stdin>", 0, 0}, "", "cannot read the " + what + " from standard input");
  return text;
}

/// The YAML document in `text`; syntax errors and an empty document become SceneErrors at
/// their line.
/// Where the first byte that is not UTF-8 lies in `text` (line and column, 1-based), if any.
inline std::optional<std::pair<int, int>> firstNonUtf8(const std::string& text) {
  int line = 1, column = 1;
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    std::size_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
    if (n == 0 || i + n > text.size()) return std::make_pair(line, column);
    for (std::size_t k = 1; k < n; ++k)
      if ((static_cast<unsigned char>(text[i + k]) >> 6) != 0x2) return std::make_pair(line, column);
    if (c == '\n') ++line, column = 1;
    else ++column;
    i += n;
  }
  return std::nullopt;
}

/// The most values a YAML document may hold once its aliases are expanded. A few lines of
/// aliases of aliases ("billion laughs") expand to billions, and studies copy the tree.
inline constexpr std::size_t kMaxExpandedNodes = 1'000'000;

/// True when `n` expands to at most `budget` values; stops counting once past it.
inline bool withinExpandedSize(const YAML::Node& n, std::size_t budget = kMaxExpandedNodes) {
  std::size_t left = budget;
  const std::function<bool(const YAML::Node&)> count = [&](const YAML::Node& at) {
    if (left == 0) return false;
    --left;
    if (at.IsSequence())
      for (const auto& e : at)
        if (!count(e)) return false;
    if (at.IsMap())
      for (const auto& kv : at)
        if (!count(kv.first) || !count(kv.second)) return false;
    return true;
  };
  return count(n);
}

inline YAML::Node parseYaml(const std::string& text, const std::string& path, const std::string& what) {
  // Reports and pages are UTF-8: refuse other encodings here, where the line is known.
  if (const auto bad = firstNonUtf8(text))
    throw SceneError({path, bad->first, bad->second}, "", "the " + what + " is not UTF-8 text (save it as UTF-8)");
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw SceneError({path, e.mark.line + 1, e.mark.column + 1}, "", "YAML syntax error: " + e.msg);
  }
  if (!root || root.IsNull()) throw SceneError({path, 1, 1}, "", "the " + what + " is empty");
  if (!withinExpandedSize(root))
    throw SceneError({path, 1, 1}, "", "the " + what + " expands to more than " + std::to_string(kMaxExpandedNodes) + " values through its aliases (*name)");
  return root;
}

}  // namespace app::detail
