#pragma once
// Parametric scene files (docs/scene-files.md, "Parameters, patterns, defaults, includes"):
// `include:` merges other YAML files, `parameters:` names values with units, expressions
// use them, `pattern:` repeats a list entry (a leg, a point) by a rotation or a translation,
// and `defaults:` fills in what each kind of constraint leaves out. Expanding a scene turns
// all of that into the literal scene the analysis reads, as YAML text (`factstudio expand`
// prints it), with a map from every value of that text back to the line that made it.

#include <yaml-cpp/yaml.h>

#include <memory>
#include <string>
#include <vector>

#include "app/scene/scene.h"
#include "app/scene/yaml_reader.h"

namespace app {

struct ExpandedScene {
  /// False when the scene uses none of the above: the file is its own literal scene, and
  /// `text` is empty.
  bool expanded = false;
  std::string text;                            ///< the literal scene, YAML
  std::shared_ptr<const detail::SourceMap> sources;  ///< where each value of `text` came from
  std::vector<std::string> included;           ///< the files read by `include:`, in the order read
};

/// Expands `root`, the tree of the scene file `path` (with any --set already applied).
/// Includes are found relative to the file that names them, must lie in the folder tree of
/// the scene's own folder (links resolved), and are read by the rules of
/// geometry/file_access.h. Throws SceneError at the line of the include, parameter,
/// pattern or expression at fault.
/// With `always`, a scene that uses none of it is written out too (`factstudio expand --set`).
ExpandedScene expandScene(const YAML::Node& root, const std::string& path, bool always = false);

/// The literal scene of `tree` (the file `path`) with `overrides` applied, as the analysis
/// reads it: those that name the written scene (namesWrittenScene) change `tree` before it is
/// expanded, the others change the expanded tree, so `constraints[1].diameter` is the second
/// leg however the file makes it. A value set on the expanded scene is literal: an
/// expression there is a UnitError asking for a parameter instead.
struct LiteralScene {
  YAML::Node tree;     ///< `tree` itself when the scene needs no expansion
  ExpandedScene expansion;
  bool changedAfterExpansion = false;  ///< overrides were applied to the expanded tree
};
LiteralScene literalScene(YAML::Node tree, const std::string& path, const std::vector<SceneOverride>& overrides, bool always = false);

/// Applies `o`, a path of the literal scene (not namesWrittenScene), to `literal`, a tree
/// literalScene made from `written`; a UnitError when its value is an expression.
void applyToLiteral(YAML::Node& literal, const YAML::Node& written, const SceneOverride& o, const std::string& path);

/// Reads the scene from a literal tree that `expansion` made (or, when it expanded nothing,
/// the file's own tree); errors name the lines of the file through `expansion.sources`.
Scene readLiteralScene(const YAML::Node& tree, const std::string& path, const ExpandedScene& expansion);

}  // namespace app
