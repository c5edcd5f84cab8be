#include "app/output/export.h"

#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "app/model/model_json.h"
#include "app/output/animate.h"
#include "app/output/figures.h"
#include "geometry/module.h"
#include "render/gltf.h"
#include "render/escape.h"
#include "render/output_file.h"

namespace app {

void exportView(const Scene& scene, const fact::Analysis& a, const ViewSpec& view, const std::string& path) {
  const render::Camera camera = cameraFor(scene, view);
  render::writeGltf(figureFor(scene, a, view), scene.name + ": " + view.name, nullptr, path, &camera);
}

void exportAnimation(const Scene& scene, const fact::Analysis& a, const std::string& name, const std::string& path) {
  const Scene::AnimationSpec* spec = nullptr;
  std::string names;
  for (const Scene::AnimationSpec& an : scene.animations) {
    if (an.name == name) spec = &an;
    names += (names.empty() ? "" : ", ") + an.name;
  }
  if (!spec) throw SceneError({scene.path, 0, 0}, "animations", "no animation named '" + name + "' (the scene has: " + (names.empty() ? "none" : names) + ")");
  Scene own = scene;
  own.model = scene.model.with(spec->model);
  const ViewSpec view = spec->view.empty() ? viewsOf(own).front() : findView(own, spec->view);
  const auto [p0, p1] = parseSweep(spec->sweep, own.units);
  const PressureSweep sweep = sweepPressures(own, a, spec->actuation, p0, p1, spec->frames);
  render::FigureAnimation anim;
  anim.name = spec->name;
  for (std::size_t k = 0; k < sweep.frames.size(); ++k) {
    const FrameState state = sweepFrame(own, sweep, k, spec->exaggeration > 0 ? spec->exaggeration : view.exaggeration);
    anim.frames.push_back(figureFor(own, a, view, &state));
    anim.stagePoses.push_back(fact::exp(state.stageMotion * state.exaggeration));
  }
  render::writeGltf(anim.frames.front(), scene.name + ": " + spec->name, &anim, path);
}

void exportViewForGallery(const Scene& scene, const ViewSpec& view, const geometry::Figure& figure, const std::string& dir, const std::string& file) {
  const render::Camera camera = cameraFor(scene, view);
  const std::string bytes = render::gltfBytes(figure, scene.name + ": " + view.name, nullptr, true, &camera);
  const std::filesystem::path at = std::filesystem::path(dir) / file;
  render::writeFileAtomically(at.string(), bytes);
  // The name is data: a JavaScript string literal, whatever the scene's file is called.
  render::writeFileAtomically(at.string() + ".js", "factModel(" + render::jsString(file) + ", \"" + render::base64(bytes) + "\");\n");
  // The robot's model description, for the view's Actuation panel: what the page's solver
  // reads is what the command line's solves read (model_json.h).
  render::writeFileAtomically(at.string() + ".robot.js", "factRobot(" + render::jsString(file) + ", " + render::jsString(modelJson(scene)) + ");\n");
}

bool installViewer(const std::string& dir) {
  // Beside the modules: share/factstudio next to bin/, installed or in the build tree.
  std::vector<std::filesystem::path> places;
  if (const char* env = std::getenv("FACTSTUDIO_SHARE_DIR"); env && *env) places.emplace_back(env);
  if (const std::filesystem::path prefix = geometry::installPrefix(); !prefix.empty()) places.push_back(prefix / "share" / "factstudio");
  std::error_code ec;
  std::string tried;
  for (const std::filesystem::path& p : places) {
    if (std::filesystem::is_regular_file(p / "viewer.js", ec)) {
      render::copyFileAtomically((p / "viewer.js").string(), (std::filesystem::path(dir) / "factstudio-viewer.js").string());
      // The Actuation panel's solver, where this installation was built with Emscripten;
      // without it the page says so and keeps the rest of each 3D view.
      if (std::filesystem::is_regular_file(p / "factstudio-live.js", ec))
        render::copyFileAtomically((p / "factstudio-live.js").string(), (std::filesystem::path(dir) / "factstudio-live.js").string());
      return true;
    }
    tried += (tried.empty() ? "" : ", ") + p.string();
  }
  std::cerr << "warning: the 3D viewer (viewer.js) is not in " << tried << " (FACTSTUDIO_SHARE_DIR names its folder): the page has no 3D views\n";
  return false;
}

}  // namespace app
