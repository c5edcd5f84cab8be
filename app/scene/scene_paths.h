#pragma once
// Paths into a scene file's tree, for the commands that change scene values without
// editing the file: `--set` (every command that reads a scene), and the parameters that
// `sweep`, `tolerance` and `fit` vary. A path is keys and list indices,
// `constraints[0].diameter`, `materials.silicone.E`; `[*]` stands for every entry of a
// list and `*` for every key of a mapping, so `constraints[*].from` is every leg's base.

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "app/scene/scene.h"

namespace app {

/// Whether `path` names the scene file as written rather than the literal scene it expands
/// to (the one `factstudio expand` prints, which every other path names): true for the keys
/// the expansion consumes, `parameters.R`, `defaults.tca.diameter`, and any path through an
/// `include`, a `pattern` or a pattern's `entries`, e.g. `constraints[0].pattern.polar.count`.
/// So `constraints[1].diameter` is the second leg whether the file lists it or a pattern
/// makes it. Throws UnitError for a malformed path.
bool namesWrittenScene(const std::string& path);

/// The concrete paths that `pattern` names in `root` (no wildcards in them), in file order.
/// A branch of a wildcard that lacks the rest of the path is left out; with `mayAddLastKey`
/// the last key need not exist yet (a `--set` adds it). Throws UnitError naming `file` and
/// the step that matched nothing, when no path is found.
std::vector<std::string> expandScenePath(const YAML::Node& root, const std::string& pattern, const std::string& file, bool mayAddLastKey = false);

/// A number written in a scene file, in its own unit: `0.5298` (the scene's unit for the
/// field, `unit` empty), `316 kPa`.
struct SceneNumber {
  std::string path;  ///< concrete, e.g. "constraints[0].from[2]"
  double value = 0.0;
  std::string unit;  ///< as written after the number; empty: the scene's unit
  /// Where its text starts in the file (bytes); npos: not in the file (a default, or a
  /// value a --set gave).
  std::size_t offset = std::string::npos;
  /// Its line and column (from 1) in the tree it was found in; 0 when it has none.
  int line = 0, column = 0;
  /// The YAML text of `v` in the same unit, exact to the last bit (shortest round trip).
  std::string textOf(double v) const;
};

/// "0.5298" -> (0.5298, ""), "316 kPa" -> (316, "kPa"); false for text that is not a number.
bool splitSceneNumber(const std::string& text, double& value, std::string& unit);

/// Every number that `pattern` names: a point or vector ([x, y, z]) gives one per
/// coordinate. Throws UnitError naming the path when a value found is not a number.
std::vector<SceneNumber> sceneNumbers(const YAML::Node& root, const std::string& pattern, const std::string& file);

/// The numbers a study varies: sceneNumbers(), with the shorthand `calibration` for every
/// calibration's `scale`.
std::vector<SceneNumber> studyNumbers(const YAML::Node& root, const std::string& pattern, const std::string& file);
/// The keys a study of `pattern` needs that the file leaves to their defaults (a
/// calibration's `scale: 1`, a TCA's `chambers.force_scale: [1, 1, 1]`), as overrides that
/// write them in, so that they can be varied like the file's own numbers.
std::vector<SceneOverride> studyDefaults(const YAML::Node& root, const std::string& pattern, const std::string& file);

/// The YAML tree of a scene file's text. Throws SceneError for text that is not YAML.
YAML::Node sceneTree(const std::string& text, const std::string& path);

/// Reads a scene from its (already parsed) tree; the overrides are applied to the tree
/// itself, so give each reading a tree of its own.
Scene parseScene(YAML::Node tree, const std::string& path, const std::vector<SceneOverride>& overrides = {});

/// `x` as the shortest decimal text that reads back as the very same double.
std::string exactText(double x);

}  // namespace app
