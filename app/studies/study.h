#pragma once
// A study: one scene evaluated many times with some of its values changed (the designs of
// a sweep, the samples of a tolerance study, the iterations of a fit). The scene file is
// read once; each design is its tree with `--set`-style overrides, read and analysed on
// its own, so a changed value gets every check the file's own would. Designs run on every
// core and come back in order: the output does not depend on the thread count.
//
// app/studies/ runs a scene many times: study, sweep, tolerance, fit, and the shards a
// cluster splits them into.
// May include: fact, geometry, render, app/scene, app/model, app/output

#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "app/studies/design_outcome.h"
#include "app/scene/scene.h"

namespace app {

class Study {
 public:
  /// Reads `path` ("-": standard input) and applies `fixed` (the plain `--set`s) to it;
  /// keys that the `studied` paths need and the file leaves to their defaults are written
  /// in (studyDefaults). Throws SceneError for a scene that cannot be read as it stands.
  Study(const std::string& path, const std::vector<SceneOverride>& fixed, const ModelOverride& model, const std::vector<std::string>& studied = {});

  const std::string& path() const { return path_; }
  /// The scene's tree with the fixed overrides, for finding paths in (not for reading).
  const YAML::Node& tree() const { return tree_; }
  const Scene& nominal() const { return nominal_; }
  const ModelOptions& model() const { return model_; }
  /// The scene file's text, as it is.
  const std::string& text() const { return text_; }
  /// The text and the fixed overrides: what a part's digest starts from.
  const std::string& identity() const { return identity_; }

  /// Every design's workspace too (`--workspace N`), as `request` says.
  /// Its actuators are checked against the nominal design (UnitError names one it lacks).
  void setWorkspace(WorkspaceRequest request);
  const std::optional<WorkspaceRequest>& workspace() const { return workspace_; }

  /// The scene with `overrides` applied (throws SceneError, UnitError).
  Scene scene(const std::vector<SceneOverride>& overrides) const;
  /// The design with `overrides` analysed; a design the reader rejects gets its message
  /// (with its line) in `error`, as one the analysis rejects does.
  DesignOutcome evaluate(const std::vector<SceneOverride>& overrides) const;

  /// `evaluate` for each of `count` designs, `overridesOf(i)` giving design i's values, on
  /// `threads` threads (0: every core). `progress(done)` is called from one thread at a time.
  std::vector<DesignOutcome> evaluateAll(std::size_t count, const std::function<std::vector<SceneOverride>(std::size_t)>& overridesOf, int threads,
                                         const std::function<void(std::size_t)>& progress = {}) const;

 private:
  /// A tree of the text with the fixed overrides, for one reading (a parse keeps the lines
  /// that errors name, which yaml-cpp's copies lose).
  YAML::Node freshTree() const;
  /// The design read from `tree` (which its overrides change) and analysed.
  DesignOutcome evaluateTree(YAML::Node tree, const std::vector<SceneOverride>& overrides) const;
  /// The design read from a fresh parse of the text: slower than a copy, with lines.
  DesignOutcome evaluateParsed(const std::vector<SceneOverride>& overrides) const;
  mutable std::mutex treeLock_;  // tree_ is copied from any thread
  std::string path_, text_, identity_;
  std::vector<SceneOverride> fixed_;
  YAML::Node tree_;
  Scene nominal_;
  ModelOptions model_;
  std::optional<WorkspaceRequest> workspace_;
};

/// "sweep: 40 of 100 designs" on stderr, about ten times in a run; nothing when quiet.
std::function<void(std::size_t)> progressLine(const std::string& what, std::size_t count, bool quiet);

}  // namespace app
