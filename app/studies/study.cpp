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
#include "app/scene/scene_expand.h"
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
  raw_ = sceneTree(text_, path_);
  written_ = sceneTree(text_, path_);
  literal_ = literalScene(written_, path_, fixed_);
  std::vector<SceneOverride> added;
  for (const std::string& p : studied)
    for (const SceneOverride& d : studyDefaults(treeFor(p), p, path_)) added.push_back(d);
  if (!added.empty()) {
    fixed_.insert(fixed_.end(), added.begin(), added.end());
    written_ = sceneTree(text_, path_);
    literal_ = literalScene(written_, path_, fixed_);
  }
  identity_ = text_;
  for (const SceneOverride& o : fixed_) identity_ += "\n#--set " + o.path + "=" + o.value;
  nominal_ = readLiteralScene(literal_.tree, path_, literal_.expansion);
  model_ = nominal_.model;
  model.applyTo(model_);
  nominal_.model = model_;
}

void Study::setWorkspace(WorkspaceRequest request) {
  if (request.samples == 0) throw UnitError("--workspace: at least one sample");
  workspaceAxes(nominal_, request.actuate);
  workspace_ = std::move(request);
}

const YAML::Node& Study::treeFor(const std::string& pattern) const { return namesWrittenScene(pattern) ? written_ : literal_.tree; }

std::vector<SceneNumber> Study::numbers(const std::string& pattern) const {
  if (namesWrittenScene(pattern) || !literal_.expansion.expanded) return studyNumbers(treeFor(pattern), pattern, path_);
  // Found in the expanded scene, whose text is not the file's: a number can be written
  // back in place only where the file itself writes it, once, as that very number (not an
  // expression, a pattern's template or an included part's).
  std::vector<SceneNumber> out = studyNumbers(literal_.tree, pattern, path_);
  const detail::SourceMap* sources = literal_.expansion.sources.get();
  for (SceneNumber& n : out) {
    const std::size_t inExpansion = n.offset;
    n.offset = std::string::npos;
    if (!sources || inExpansion == std::string::npos) continue;
    const SceneLocation* w = sources->find(n.line, n.column, YAML::NodeType::Scalar);
    if (!w || w->file != path_ || sources->uses(*w) != 1) continue;
    const std::size_t at = detail::offsetOf(text_, w->line, w->column);
    if (at == std::string::npos) continue;
    double value = 0.0;
    std::string unit;
    const std::size_t end = text_.find_first_of(",]}#\n", at);
    std::string token = text_.substr(at, end == std::string::npos ? std::string::npos : end - at);
    token.erase(token.find_last_not_of(" \t\r") + 1);
    if (splitSceneNumber(token, value, unit) && value == n.value && unit == n.unit) n.offset = at;
  }
  return out;
}

YAML::Node Study::freshTree() const { return sceneTree(text_, path_); }

std::vector<SceneOverride> Study::withFixed(const std::vector<SceneOverride>& overrides) const {
  std::vector<SceneOverride> all = fixed_;
  all.insert(all.end(), overrides.begin(), overrides.end());
  return all;
}

bool Study::literalOnly(const std::vector<SceneOverride>& overrides) {
  return std::none_of(overrides.begin(), overrides.end(), [](const SceneOverride& o) { return namesWrittenScene(o.path); });
}

Scene Study::scene(const std::vector<SceneOverride>& overrides) const {
  Scene s = parseScene(freshTree(), path_, withFixed(overrides));
  s.model = model_;
  return s;
}

DesignOutcome Study::evaluate(const std::vector<SceneOverride>& overrides) const {
  // From a copy of the parsed (and expanded) tree, a fraction of a parse; a copy has no
  // lines, so a design that fails is read again from the text, for an error that says where.
  YAML::Node written, literal;
  {
    const std::lock_guard<std::mutex> g(treeLock_);
    written = YAML::Clone(raw_);
    literal = YAML::Clone(literal_.tree);
  }
  DesignOutcome d = evaluateCopy(written, literal, literal_.expansion, overrides);
  return d.error.empty() ? d : evaluateParsed(overrides);
}

DesignOutcome Study::evaluateParsed(const std::vector<SceneOverride>& overrides) const {
  return evaluateRead([&] { return parseScene(freshTree(), path_, withFixed(overrides)); });
}

DesignOutcome Study::evaluateCopy(YAML::Node written, YAML::Node literal, const ExpandedScene& expansion, const std::vector<SceneOverride>& overrides) const {
  // A design that changes only values of the literal scene (a sweep of leg coordinates)
  // changes the expanded tree, which then need not be expanded again.
  if (literalOnly(overrides) && !overrides.empty())
    return evaluateRead([&] {
      for (const SceneOverride& o : overrides) applyToLiteral(literal, raw_, o, path_);
      return readLiteralScene(literal, path_, expansion);
    });
  return evaluateRead([&] { return parseScene(written, path_, withFixed(overrides)); });
}

DesignOutcome Study::evaluateRead(const std::function<Scene()>& read) const {
  Scene s;
  try {
    s = read();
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
    LiteralScene ownLiteral;
    try {
      own = freshTree();
      ownLiteral = literalScene(freshTree(), path_, fixed_);
    } catch (...) {
      const std::lock_guard<std::mutex> g(lock);
      if (!failure) failure = std::current_exception();
      next = count;
      return;
    }
    for (std::size_t i = next++; i < count; i = next++) {
      try {
        const std::vector<SceneOverride> overrides = overridesOf(i);
        out[i] = evaluateCopy(YAML::Clone(own), YAML::Clone(ownLiteral.tree), ownLiteral.expansion, overrides);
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
