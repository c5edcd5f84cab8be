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
#include "app/scene/scene_expand.h"
#include "app/scene/scene_paths.h"

namespace app {

class Study {
 public:
  /// Reads `path` ("-": standard input) and applies `fixed` (the plain `--set`s) to it;
  /// keys that the `studied` paths need and the file leaves to their defaults are written
  /// in (studyDefaults). Throws SceneError for a scene that cannot be read as it stands.
  Study(const std::string& path, const std::vector<SceneOverride>& fixed, const ModelOverride& model, const std::vector<std::string>& studied = {});

  const std::string& path() const { return path_; }
  /// The tree, with the fixed overrides, in which `pattern` is found (not for reading): the
  /// file as written for a path namesWrittenScene() says names it, else the literal scene.
  const YAML::Node& treeFor(const std::string& pattern) const;
  /// The numbers `pattern` names (studyNumbers), each with its offset in the file's text
  /// where the file writes that very number, for `fit --write-scene`; npos where the
  /// expansion computed it (an expression, a pattern's copy, an included part).
  std::vector<SceneNumber> numbers(const std::string& pattern) const;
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
  /// A tree of the text as written, for one reading (a parse keeps the lines that errors
  /// name, which yaml-cpp's copies lose).
  YAML::Node freshTree() const;
  /// The fixed overrides, then `overrides`.
  std::vector<SceneOverride> withFixed(const std::vector<SceneOverride>& overrides) const;
  /// Whether every override names the literal scene (so an expanded tree can take them).
  static bool literalOnly(const std::vector<SceneOverride>& overrides);
  /// The design from copies (of the file's tree and of its literal scene with the fixed
  /// overrides, which `expansion` made), which its overrides change, analysed.
  DesignOutcome evaluateCopy(YAML::Node written, YAML::Node literal, const ExpandedScene& expansion, const std::vector<SceneOverride>& overrides) const;
  /// The design from a fresh parse of the text: slower than a copy, with lines.
  DesignOutcome evaluateParsed(const std::vector<SceneOverride>& overrides) const;
  /// The design `read` gives, analysed; a reading error is its outcome.
  DesignOutcome evaluateRead(const std::function<Scene()>& read) const;
  mutable std::mutex treeLock_;  // tree_ is copied from any thread
  std::string path_, text_, identity_;
  std::vector<SceneOverride> fixed_;
  YAML::Node raw_;      // the text's tree, as written
  YAML::Node written_;  // raw_ with the fixed overrides that name the written scene
  LiteralScene literal_;  // the literal scene with every fixed override
  Scene nominal_;
  ModelOptions model_;
  std::optional<WorkspaceRequest> workspace_;
};

/// "sweep: 40 of 100 designs" on stderr, about ten times in a run; nothing when quiet.
std::function<void(std::size_t)> progressLine(const std::string& what, std::size_t count, bool quiet);

}  // namespace app
