#include "app/studies/study.h"

#include <fmt/format.h>

#include <atomic>
#include <exception>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <sstream>
#include <thread>

#include "app/model/workspace.h"
#include "app/scene/scene_paths.h"
#include "app/scene/units.h"
#include "app/scene/yaml_reader.h"

namespace app {

namespace {
std::string sceneText(const std::string& path) {
  if (path == "-") {
    return detail::readStandardInput("scene");
  }
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw SceneError({path, 0, 0}, "", "this is a folder, not a scene file");
  return detail::readTextFile(path, "scene file");
}
}  // namespace

Study::Study(const std::string& path, const std::vector<SceneOverride>& fixed, const ModelOverride& model, const std::vector<std::string>& studied)
    : path_(path == "-" ? "<stdin>" : path), text_(sceneText(path)), fixed_(fixed) {
  tree_ = freshTree();
  for (const std::string& p : studied)
    for (const SceneOverride& d : studyDefaults(tree_, p, path_)) {
      fixed_.push_back(d);
      detail::applyOverride(tree_, d, path_);
    }
  identity_ = text_;
  for (const SceneOverride& o : fixed_) identity_ += "\n#--set " + o.path + "=" + o.value;
  nominal_ = parseScene(freshTree(), path_);
  model_ = nominal_.model;
  model.applyTo(model_);
  nominal_.model = model_;
}

void Study::setWorkspace(WorkspaceRequest request) {
  if (request.samples == 0) throw UnitError("--workspace: at least one sample");
  workspaceAxes(nominal_, request.actuate);
  workspace_ = std::move(request);
}

YAML::Node Study::freshTree() const {
  YAML::Node tree = sceneTree(text_, path_);
  for (const SceneOverride& o : fixed_) detail::applyOverride(tree, o, path_);
  return tree;
}

Scene Study::scene(const std::vector<SceneOverride>& overrides) const {
  Scene s = parseScene(freshTree(), path_, overrides);
  s.model = model_;
  return s;
}

DesignOutcome Study::evaluate(const std::vector<SceneOverride>& overrides) const {
  // From a copy of the parsed tree, a fraction of a parse; a copy has no lines, so a design
  // that fails is read again from the text, for an error that says where.
  YAML::Node copy;
  {
    const std::lock_guard<std::mutex> g(treeLock_);
    copy = YAML::Clone(tree_);
  }
  DesignOutcome d = evaluateTree(copy, overrides);
  return d.error.empty() ? d : evaluateParsed(overrides);
}

DesignOutcome Study::evaluateParsed(const std::vector<SceneOverride>& overrides) const { return evaluateTree(freshTree(), overrides); }

DesignOutcome Study::evaluateTree(YAML::Node tree, const std::vector<SceneOverride>& overrides) const {
  Scene s;
  try {
    s = parseScene(tree, path_, overrides);
    s.model = model_;
  } catch (const SceneError& e) {
    DesignOutcome out;
    out.error = e.what();
    return out;
  } catch (const UnitError& e) {
    DesignOutcome out;
    out.error = e.what();
    return out;
  }
  return evaluateDesign(s, model_, workspace_ ? &*workspace_ : nullptr);
}

std::vector<DesignOutcome> Study::evaluateAll(std::size_t count, const std::function<std::vector<SceneOverride>(std::size_t)>& overridesOf, int threads,
                                              const std::function<void(std::size_t)>& progress) const {
  std::vector<DesignOutcome> out(count);
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t workers = std::min<std::size_t>(count, threads > 0 ? static_cast<std::size_t>(threads) : cores);
  std::atomic<std::size_t> next{0}, done{0};
  std::mutex lock;
  std::exception_ptr failure;
  const auto work = [&] {
    // Each thread parses the scene once and reads each design from a copy of its own tree,
    // so that threads share no yaml-cpp node (see evaluate()).
    YAML::Node own;
    try {
      own = freshTree();
    } catch (...) {
      const std::lock_guard<std::mutex> g(lock);
      if (!failure) failure = std::current_exception();
      next = count;
      return;
    }
    for (std::size_t i = next++; i < count; i = next++) {
      try {
        const std::vector<SceneOverride> overrides = overridesOf(i);
        out[i] = evaluateTree(YAML::Clone(own), overrides);
        if (!out[i].error.empty()) out[i] = evaluateParsed(overrides);
      } catch (...) {
        const std::lock_guard<std::mutex> g(lock);
        if (!failure) failure = std::current_exception();
        next = count;
        return;
      }
      const std::size_t finished = ++done;
      if (progress) {
        const std::lock_guard<std::mutex> g(lock);
        progress(finished);
      }
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < workers; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  return out;
}

std::function<void(std::size_t)> progressLine(const std::string& what, std::size_t count, bool quiet) {
  if (quiet || count == 0) return {};
  return [what, count, last = std::size_t{0}](std::size_t done) mutable {
    const std::size_t tenth = done * 10 / count;
    if (done != count && tenth == last) return;
    last = tenth;
    std::cerr << fmt::format("factstudio: {}: {} of {}\n", what, done, count) << std::flush;
  };
}

}  // namespace app
