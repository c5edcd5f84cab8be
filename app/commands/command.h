#pragma once
// FACT Studio's commands: each lives in its own file here and is listed once in the table
// (table.cpp) that main dispatches from, `help` lists, and the man page and shell
// completions are written from.
//
// Exit codes, the same for every command: 0 success; 1 a result the user asked about does
// not hold (what that is, each command says); 2 bad input (usage, scene, points, image or
// mesh file); 3 an internal failure of FACT Studio.
//
// May include: fact, geometry, render, app/scene, app/model, app/output, app/studies, app/watch

#include <CLI/CLI.hpp>

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "app/output/render_jobs.h"
#include "app/output/report.h"
#include "app/scene/scene.h"

namespace app::commands {

constexpr int kExitNotReachable = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitInternal = 3;

struct Example {
  std::string line;  ///< a whole command line, starting with "factstudio"
  std::string what;  ///< what it does, one line
};

struct Command {
  std::string name;
  std::string summary;            ///< one line, for `help` and the man page
  std::vector<Example> examples;  ///< run by the tests, from the source folder
  std::string exitOne;            ///< when the command exits 1 ("" when it never does)
  /// Adds the command's options to `cli`, and returns what runs once they are parsed; it
  /// returns the exit code, and throws the library's errors for bad input.
  std::function<std::function<int()>(CLI::App& cli)> define;
};

/// The most threads a --threads option takes: four per core. More only adds memory (each
/// rendering thread keeps its tiles) and waiting; 100,000 once took 50 s and 1.3 GB.
int maxThreads();
/// The check of a --threads value: 0 (every core) to maxThreads().
CLI::Validator threadCount();

/// "factstudio 0.2.0" and the libraries it was built with, one per line.
std::string versionText();

/// The footer of a command's --help: its examples and exit codes.
std::string helpFooter(const Command& c);

/// Every command, in the order `help` lists them.
const std::vector<Command>& table();

// Options that several commands share.

/// A scene file argument with `--set` and the model options, and the scene it names.
struct SceneArgument {
  std::string path;
  std::vector<std::string> sets;
  ModelOverride model;
  /// Reads the scene ("-": standard input), applies the --set values and the model options.
  Scene load() const;
};
void addSceneArgument(CLI::App& cli, SceneArgument& scene);
/// --model, --active-legs, --segments.
void addModelOptions(CLI::App& cli, ModelOverride& model);
/// --size, --spp, --noise, --threads, --seed, --alpha, -q.
void addRenderOptions(CLI::App& cli, RenderOptions& ro);
/// --renderer ray|raster.
void addRendererOption(CLI::App& cli, RenderOptions& ro);

/// A report on stdout, whole or not at all: its numbers are checked before anything is
/// written, and a write that fails (a full disk, a closed pipe) is an error.
void printReport(const Json& j, bool json, const std::string& text);

/// The message of an error that is the user's (bad input, exit 2), or nullopt for a failure
/// of FACT Studio itself (exit 3). A degenerate mechanism is named by its scene file.
std::optional<std::string> userError(const std::exception& e);

/// Strings the user typed, for "did you mean": the closest of `candidates` to `typed`
/// (by edit distance, at most a third of its length), or "" when none is close.
std::string closest(const std::string& typed, const std::vector<std::string>& candidates);

}  // namespace app::commands
