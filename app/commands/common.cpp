// Options several commands share, and the helpers every command's report goes through.

#include <thread>
#include <cerrno>
#include <cstring>
#include <iostream>
#include <stdexcept>

#include "app/commands/command.h"
#include "app/scene/spelling.h"
#include "app/scene/units.h"
#include "fact/mechanism.h"
#include "render/png.h"
#include "render/ray_tracer.h"
#include "geometry/file_access.h"

#include <filesystem>

namespace app::commands {

namespace {
std::string gLoadedScene;  // the last scene read, to name a mechanism the analysis rejects
}

Scene SceneArgument::load() const {
  std::vector<SceneOverride> overrides;
  for (const std::string& s : sets) overrides.push_back(parseSceneOverride(s));
  Scene scene = loadScene(path, overrides);
  gLoadedScene = scene.path;
  model.applyTo(scene.model);
  return scene;
}

void addModelOptions(CLI::App& cli, ModelOverride& model) {
  cli.add_option("--model", model.model, "linear (FACT, small motions; default) or large (every leg a geometrically exact rod, beside the linear model)");
  cli.add_option("--active-legs", model.activeLegs, "large model: auto (TCAs as rods, wires as ideal actuators; default), rod or actuator");
  cli.add_option("--past-limit-points", model.pastLimitPoints,
                 "large model: stop (report the limit point and its load; default) or follow (by arc length, the snap-through to the far branch)");
  cli.add_option("--segments", model.segments, "large model: RK4 steps per rod (default: the scene's, else 24)");
}

void addSceneArgument(CLI::App& cli, SceneArgument& scene) {
  cli.add_option("scene", scene.path, "scene file (YAML); - reads it from standard input")->required();
  cli.add_option("--set", scene.sets,
                 "PATH=VALUE: replace a scene value before it is read, e.g. --set constraints[0].diameter=0.6 "
                 "or --set 'materials.silicone.E=70 kPa' (repeatable)");
  addModelOptions(cli, scene.model);
}

void addRenderOptions(CLI::App& cli, RenderOptions& ro) {
  cli.add_option("--size", ro.size, "image size WIDTHxHEIGHT (default: the view's, else 960x720)");
  cli.add_option("--spp", ro.spp, "the most samples a pixel takes (default 16)");
  cli.add_option("--noise", ro.noise,
                 "adaptive sampling: a pixel stops once the standard error of its brightness (0..1) is below this, and its neighbours' too "
                 "(default " + std::to_string(render::RenderSettings::kDefaultNoiseThreshold).substr(0, 5) + "; 0: every pixel takes --spp)");
  cli.add_option("--threads", ro.threads, "rendering threads (default: every core; at most " + std::to_string(maxThreads()) + ", 4 per core)")->check(threadCount());
  cli.add_option("--seed", ro.seed, "sampling seed (default 1)");
  cli.add_flag("--alpha", ro.alpha, "keep a transparent background (RGBA PNG)");
  cli.add_option("--dpi", ro.dpi, "pixels per inch of a figure on paper: an SVG's size, a PDF's page, a PNG's stated resolution (default 300)")
      ->check(CLI::Range(1.0, 10000.0));
  cli.add_flag("-q,--quiet", ro.quiet, "no progress on stderr");
}

void addRendererOption(CLI::App& cli, RenderOptions& ro) {
  cli.add_option("--renderer", ro.renderer, "ray (Embree ray tracer, default) or raster (OSMesa preview)")->check(CLI::IsMember({"ray", "raster"}));
}

void printReport(const Json& j, bool json, const std::string& text) {
  const std::string checked = jsonText(j);  // every number checked before anything is written
  std::cout << (json ? checked + "\n" : text) << std::flush;
  if (!std::cout) throw std::runtime_error("could not write the report to standard output (" + std::string(std::strerror(errno)) + ")");
}

int maxThreads() { return 4 * static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); }

CLI::Validator threadCount() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        int n = 0;
        try {
          std::size_t used = 0;
          n = std::stoi(text, &used);
          if (used != text.size()) return "expected a whole number of threads";
        } catch (const std::exception&) {
          return "expected a whole number of threads";
        }
        if (n < 0 || n > maxThreads())
          return "at most " + std::to_string(maxThreads()) + " threads (4 per core), or 0 for every core; got " + text;
        return "";
      },
      "0.." + std::to_string(maxThreads()));
}

std::optional<std::string> userError(const std::exception& e) {
  if (dynamic_cast<const fact::MechanismError*>(&e)) return (gLoadedScene.empty() ? "" : gLoadedScene + ": ") + e.what();
  if (dynamic_cast<const SceneError*>(&e) || dynamic_cast<const UnitError*>(&e) || dynamic_cast<const std::invalid_argument*>(&e) ||
      dynamic_cast<const render::ImageError*>(&e) || dynamic_cast<const render::RenderError*>(&e) ||
      dynamic_cast<const std::filesystem::filesystem_error*>(&e) || dynamic_cast<const geometry::ReadRefused*>(&e))
    return std::string(e.what());
  return std::nullopt;
}

std::string closest(const std::string& typed, const std::vector<std::string>& candidates) { return closestName(typed, candidates); }

}  // namespace app::commands
