// factstudio: the command line of FACT Studio.
//
// Exit codes: 0 success; 1 a result the user asked about does not hold (loads: the twist
// is not in the AFS; diff: images outside tolerance); 2 bad input (usage, scene, points,
// image or mesh file, degenerate mechanism, bad view settings); 3 an internal failure.

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <iostream>
#include <sstream>
#include <unistd.h>

#include "app/animate.h"
#include "app/export.h"
#include "app/figures.h"
#include "app/gallery.h"
#include "app/points_file.h"
#include "app/render_jobs.h"
#include "app/report.h"
#include "app/scene.h"
#include "app/synthesize.h"
#include "app/watch.h"
#include "fact/analysis.h"
#include "render/image_diff.h"
#include "render/png.h"
#include "render/rasterizer.h"
#include "render/ray_tracer.h"
#include "render/text.h"
#include "render/turntable.h"

namespace {

constexpr int kExitNotReachable = 1;

// Ctrl-C (or a kill) ends `watch` cleanly after the step it is in.
std::atomic<bool> gStopRequested{false};
extern "C" void requestStop(int) { gStopRequested = true; }
constexpr int kExitBadInput = 2;

fact::Twist parseTwist(const std::string& text, const app::UnitSystem& u) {
  std::string t = text;
  for (char& ch : t)
    if (ch == ',' || ch == ';' || ch == '[' || ch == ']') ch = ' ';
  std::istringstream in(t);
  std::vector<double> x;
  std::string item;
  while (in >> item) {
    try {
      std::size_t used = 0;
      x.push_back(std::stod(item, &used));
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw app::UnitError("--twist: \"" + (item.size() > 40 ? item.substr(0, 40) + "..." : item) + "\" is not a number");
    }
    if (!std::isfinite(x.back())) throw app::UnitError("--twist: \"" + item + "\" is not a finite number");
  }
  if (x.size() != 6) throw app::UnitError("--twist: expected six numbers \"w1 w2 w3 v1 v2 v3\" (rad and " + u.length + "), got " + std::to_string(x.size()));
  return fact::Twist(fact::Vec3(x[0], x[1], x[2]), fact::Vec3(x[3], x[4], x[5]) * u.metresPerLength);
}

fact::Vec3 parsePoint(const std::string& text, const app::UnitSystem& u) {
  std::string t = text;
  for (char& ch : t)
    if (ch == ',') ch = ' ';
  std::istringstream in(t);
  fact::Vec3 p;
  std::string item;
  int k = 0;
  while (in >> item) {
    if (k == 3) throw app::UnitError("--reference: expected X,Y,Z, got \"" + text + "\"");
    p[k++] = app::parseQuantity(item, app::Dimension::Length, u);
  }
  if (k != 3) throw app::UnitError("--reference: expected X,Y,Z, got \"" + text + "\"");
  return p;
}

// A scene read from its file, with the command line's choice of model over its own.
app::Scene loadSceneWithModel(const std::string& path, const app::ModelOverride& o) {
  app::Scene scene = app::loadScene(path);
  o.applyTo(scene.model);
  return scene;
}

// The report on stdout, whole or not at all: its numbers are checked before anything is
// written, and a write that fails (a full disk, a closed pipe) is an error, not a success.
void print(const app::Json& j, bool json, const std::string& text) {
  const std::string checked = app::jsonText(j);  // every number checked before anything is written
  std::cout << (json ? checked + "\n" : text) << std::flush;
  if (!std::cout) throw std::runtime_error("could not write the report to standard output (" + std::string(std::strerror(errno)) + ")");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"FACT Studio: analysis and synthesis of soft parallel robots made of active constraints"};
  cli.require_subcommand(1);
  cli.set_version_flag("--version", "factstudio 0.1.0");

  bool json = false, quiet = false;
  std::string scenePath, twistText, beforePath, afterPath, planeText, referenceText, lengthUnit = "in";

  app::ModelOverride modelOverride;
  const auto addModelOptions = [&](CLI::App* c) {
    c->add_option("--model", modelOverride.model, "linear (FACT, small motions; default) or large (every leg a geometrically exact rod, beside the linear model)");
    c->add_option("--active-legs", modelOverride.activeLegs, "large model: auto (TCAs as rods, wires as ideal actuators; default), rod or actuator");
    c->add_option("--segments", modelOverride.segments, "large model: RK4 steps per rod (default: the scene's, else 24)");
  };
  CLI::App* analyze = cli.add_subcommand("analyze", "FACT analysis of a scene: stiffness, PFS, constraint space, AFS, motions");
  addModelOptions(analyze);
  analyze->add_option("scene", scenePath, "scene file (YAML)")->required();
  analyze->add_flag("--json", json, "print one JSON object instead of the text report");
  analyze->add_flag("-q,--quiet", quiet, "no progress messages on stderr");

  CLI::App* loads = cli.add_subcommand("loads", "Eq. (16): load magnitudes that drive a desired twist");
  addModelOptions(loads);
  loads->add_option("scene", scenePath, "scene file (YAML)")->required();
  loads->add_option("--twist", twistText, "desired twist \"w1 w2 w3 v1 v2 v3\" in rad and the scene's length unit")->required();
  bool wantPressures = false;
  std::string maxPressureText;
  loads->add_flag("--pressures", wantPressures, "solve for TCA chamber pressures (chambers push only) instead of free loads");
  loads->add_option("--max-pressure", maxPressureText, "largest chamber pressure (default: the top of each calibration), e.g. \"10 psi\"");
  loads->add_flag("--json", json, "print JSON");
  loads->add_flag("-q,--quiet", quiet, "no progress messages on stderr");

  CLI::App* points = cli.add_subcommand("points-twist", "displacement twist of a stage from three points before and after a move");
  points->add_option("--before", beforePath, "CSV file with three rows x,y,z")->required();
  points->add_option("--after", afterPath, "CSV file with the same three points after the move")->required();
  points->add_option("--plane", planeText, "report the axis point where it crosses this plane, e.g. y=0");
  points->add_option("--reference", referenceText, "point X,Y,Z where rotations/translations are reported (default 0,0,0)");
  points->add_option("--units", lengthUnit, "length unit of the files (default in)");
  points->add_flag("--json", json, "print JSON");
  points->add_flag("-q,--quiet", quiet, "no progress messages on stderr");

  app::RenderOptions ro;
  std::string viewName, outPath, scenesDir = "scenes", outDir = "figures";
  const auto renderFlags = [&](CLI::App* c) {
    c->add_option("--size", ro.size, "image size WIDTHxHEIGHT (default: the view's, else 960x720)");
    c->add_option("--spp", ro.spp, "the most samples a pixel takes (default 16)");
    c->add_option("--noise", ro.noise,
                  "adaptive sampling: a pixel stops once the standard error of its brightness (0..1) is below this, and its neighbours' too "
                  "(default " + std::to_string(render::RenderSettings::kDefaultNoiseThreshold).substr(0, 5) + "; 0: every pixel takes --spp)");
    c->add_option("--threads", ro.threads, "rendering threads (default: every core)");
    c->add_option("--seed", ro.seed, "sampling seed (default 1)");
    c->add_flag("--alpha", ro.alpha, "keep a transparent background (RGBA PNG)");
    c->add_flag("-q,--quiet", ro.quiet, "no progress on stderr");
  };
  const auto rendererFlag = [&](CLI::App* c) {
    c->add_option("--renderer", ro.renderer, "ray (Embree ray tracer, default) or raster (OSMesa preview)")
        ->check(CLI::IsMember({"ray", "raster"}));
  };
  CLI::App* renderCmd = cli.add_subcommand("render", "ray-trace one view of a scene to a PNG");
  addModelOptions(renderCmd);
  renderCmd->add_option("scene", scenePath, "scene file (YAML)")->required();
  renderCmd->add_option("--view", viewName, "view name (default: the scene's first view)");
  renderCmd->add_option("-o,--output", outPath, "output PNG (default SCENE-VIEW.png)");
  renderFlags(renderCmd);
  rendererFlag(renderCmd);

  int frames = 72;
  CLI::App* turntableCmd = cli.add_subcommand("turntable", "orbit the camera around a view: an .mp4/.gif (with ffmpeg) or a folder of PNG frames");
  addModelOptions(turntableCmd);
  turntableCmd->add_option("scene", scenePath, "scene file (YAML)")->required();
  turntableCmd->add_option("--view", viewName, "view name (default: the scene's first view)");
  turntableCmd->add_option("--frames", frames, "number of frames for one full turn (default 72)");
  turntableCmd->add_option("-o,--output", outPath, "OUT.mp4, OUT.gif or a folder for PNG frames")->required();
  renderFlags(turntableCmd);

  std::string actuationName, sweepText;
  double exaggeration = 0.0;
  CLI::App* animateCmd = cli.add_subcommand("animate", "sweep a TCA's chamber pressures and animate the predicted motion (linear, or large deflection with --model large)");
  addModelOptions(animateCmd);
  animateCmd->add_option("scene", scenePath, "scene file (YAML)")->required();
  animateCmd->add_option("--actuation", actuationName, "an actuation entry with pressures, or a TCA (all chambers alike)")->required();
  animateCmd->add_option("--sweep", sweepText, "pressure range FROM:TO, e.g. 0:10psi")->required();
  animateCmd->add_option("--frames", frames, "number of frames (default 72)");
  animateCmd->add_option("--view", viewName, "view name (default: the scene's first view)");
  animateCmd->add_option("--exaggeration", exaggeration, "scale the motion for display (default: the view's)");
  animateCmd->add_option("-o,--output", outPath, "OUT.mp4, OUT.gif or a folder for PNG frames; the plot goes beside it as SVG")->required();
  renderFlags(animateCmd);
  rendererFlag(animateCmd);

  std::string animationName;
  CLI::App* exportCmd = cli.add_subcommand("export", "write the 3D figure of a view, or a scene animation, as glTF (.glb or .gltf) for Blender and three.js");
  addModelOptions(exportCmd);
  exportCmd->add_option("scene", scenePath, "scene file (YAML)")->required();
  exportCmd->add_option("--view", viewName, "view name (default: the scene's first view)");
  exportCmd->add_option("--animation", animationName, "an entry of the scene's animations: the stage's motion and the legs' bending as glTF animation");
  exportCmd->add_option("-o,--output", outPath, "FIG.glb (binary) or FIG.gltf (JSON)")->required();
  exportCmd->add_flag("-q,--quiet", quiet, "no progress on stderr");
  exportCmd->get_option("--animation")->excludes(exportCmd->get_option("--view"));

  CLI::App* figuresCmd = cli.add_subcommand("figures", "render every view of every scene in a folder");
  addModelOptions(figuresCmd);
  figuresCmd->add_option("-o,--output", outDir, "output folder (default figures)");
  figuresCmd->add_option("--scenes", scenesDir, "folder of scene files (default scenes)");
  renderFlags(figuresCmd);
  rendererFlag(figuresCmd);

  double maxRmse = 0.5, maxFraction = 0.001;
  int threshold = 2;
  std::string imageA, imageB, heatmapPath;
  CLI::App* diffCmd = cli.add_subcommand("diff", "compare two PNG images (exit 0 within tolerance, 1 outside, 2 on error)");
  diffCmd->add_option("a", imageA, "first PNG")->required();
  diffCmd->add_option("b", imageB, "second PNG")->required();
  diffCmd->add_option("--max-rmse", maxRmse, "largest RMSE (0-255 scale) within tolerance (default 0.5)");
  diffCmd->add_option("--max-pixel-fraction", maxFraction, "largest fraction of differing pixels within tolerance (default 0.001)");
  diffCmd->add_option("--threshold", threshold, "a pixel differs when a channel differs by more than this (default 2)");
  diffCmd->add_option("--heatmap", heatmapPath, "write a heat map of the differences to this PNG");
  diffCmd->add_flag("--json", json, "print JSON");

  std::vector<std::string> rotations, translations, screws;
  bool allMotions = false, noPanel = false;
  std::string motionsPath, synthUnits = "m", sizeText, modulusText, shearText, pickName, panelPath;
  int extra = 0;
  CLI::App* synthCmd = cli.add_subcommand("synthesize", "Sec. 4: wire topologies whose AFS holds the desired motions, ranked; writes the chosen one as a scene");
  synthCmd->add_option("--rotation", rotations, "desired rotation 'axis=X,Y,Z;point=X,Y,Z' (repeatable)");
  synthCmd->add_option("--translation", translations, "desired translation along X,Y,Z (repeatable)");
  synthCmd->add_option("--screw", screws, "desired screw 'axis=X,Y,Z;point=X,Y,Z;pitch=P' (pitch in length per rad; repeatable)");
  synthCmd->add_flag("--all", allMotions, "all six motions: rotations about and translations along x, y and z");
  synthCmd->add_option("--motions", motionsPath, "a YAML file of desired motions instead (see docs/synthesis.md)");
  synthCmd->add_option("--units", synthUnits, "length unit of the command-line motions and of the written scene (default m)");
  synthCmd->add_option("--design-size", sizeText, "leg length before tuning (default: twice the AFS's distance from the origin, else 50 mm)");
  synthCmd->add_option("--extra", extra, "constraints beyond m, for redundant actuation (default 0)");
  synthCmd->add_option("--E", modulusText, "Young's modulus of the wires (default 68 GPa, as in Sec. 4.1)");
  synthCmd->add_option("--G", shearText, "shear modulus of the wires (default 25 GPa)");
  synthCmd->add_option("--pick", pickName, "write this viable PFS type instead of the top-ranked one");
  synthCmd->add_option("-o,--output", outPath, "write the chosen system as a scene file (YAML)");
  synthCmd->add_option("--panel", panelPath, "Fig. 6-style panel PNG (default: beside the scene, SCENE-panel.png)");
  synthCmd->add_flag("--no-panel", noPanel, "do not render the panel");
  synthCmd->add_flag("--json", json, "print JSON");
  renderFlags(synthCmd);
  rendererFlag(synthCmd);

  app::WatchOptions watchOptions;
  bool noRay = false, noAnimations = false;
  CLI::App* watchCmd = cli.add_subcommand("watch", "re-analyse and redraw a scene on every save; DIR/index.html shows the result live");
  addModelOptions(watchCmd);
  watchCmd->add_option("scene", scenePath, "scene file (YAML)")->required();
  watchCmd->add_option("-o,--output", watchOptions.outDir, "output folder (default watch)");
  watchCmd->add_option("--preview-size", watchOptions.previewSize, "raster preview size WIDTHxHEIGHT (default 640x480)");
  watchCmd->add_option("--interval", watchOptions.pollMilliseconds, "how often to look for changes, in ms (default 100)")->check(CLI::Range(10, 10000));
  watchCmd->add_flag("--no-ray", noRay, "previews only: no ray-traced views");
  watchCmd->add_flag("--no-animations", noAnimations, "skip the scene's animations");
  renderFlags(watchCmd);

  try {
    cli.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return cli.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return cli.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return cli.exit(e);
  } catch (const CLI::ParseError& e) {
    cli.exit(e);
    return kExitBadInput;
  }

  try {
    if (*renderCmd) {
      const app::Scene scene = loadSceneWithModel(scenePath, modelOverride);
      const fact::Analysis a = fact::analyze(scene.mechanism);
      const app::ViewSpec view = viewName.empty() ? app::viewsOf(scene).front() : app::findView(scene, viewName);
      if (outPath.empty()) outPath = std::filesystem::path(scenePath).stem().string() + "-" + view.name + ".png";
      app::renderView(scene, a, view, ro, outPath);
      return 0;
    }
    if (*turntableCmd) {
      const app::Scene scene = loadSceneWithModel(scenePath, modelOverride);
      const fact::Analysis a = fact::analyze(scene.mechanism);
      const app::ViewSpec view = viewName.empty() ? app::viewsOf(scene).front() : app::findView(scene, viewName);
      if (turntableCmd->count("--spp") == 0) ro.spp = 4;  // turntables trade samples for frames
      if (frames < 1 || frames > 100000) throw std::invalid_argument("--frames must be between 1 and 100000, got " + std::to_string(frames));
      app::renderSceneTurntable(scene, a, view, frames, ro, outPath);
      return 0;
    }
    if (*animateCmd) {
      const app::Scene scene = loadSceneWithModel(scenePath, modelOverride);
      const fact::Analysis a = fact::analyze(scene.mechanism);
      if (animateCmd->count("--spp") == 0) ro.spp = 4;
      if (animateCmd->count("--exaggeration") && !(exaggeration > 0)) throw app::UnitError("--exaggeration must be positive");
      const app::SweepOutputs outs =
          app::animateSweep(scene, a, viewName, actuationName, sweepText, frames, animateCmd->count("--exaggeration") ? exaggeration : 0.0, ro, outPath);
      if (outs.stopped.empty()) return 0;
      std::cerr << "factstudio: " << scenePath << ": " << outs.stopped << " (the frames below it are written)\n";
      return kExitNotReachable;
    }
    if (*exportCmd) {
      const std::filesystem::path out(outPath);
      if (out.extension() != ".glb" && out.extension() != ".gltf") throw app::UnitError("--output: " + outPath + ": a glTF file ends in .glb or .gltf");
      const app::Scene scene = loadSceneWithModel(scenePath, modelOverride);
      const fact::Analysis a = fact::analyze(scene.mechanism);
      if (!animationName.empty()) app::exportAnimation(scene, a, animationName, outPath);
      else app::exportView(scene, a, viewName.empty() ? app::viewsOf(scene).front() : app::findView(scene, viewName), outPath);
      if (!quiet) std::cerr << "wrote " << outPath << "\n";
      return 0;
    }
    if (*figuresCmd) {
      std::vector<std::filesystem::path> files;
      if (!std::filesystem::is_directory(scenesDir)) throw app::UnitError(scenesDir + ": no such folder of scenes");
      for (const auto& e : std::filesystem::directory_iterator(scenesDir))
        if (e.path().extension() == ".yaml") files.push_back(e.path());
      std::sort(files.begin(), files.end());
      if (files.empty()) throw app::UnitError(scenesDir + ": no .yaml scene files");
      // Check every scene before rendering any, so a bad file costs no time.
      std::vector<app::Scene> scenes;
      for (const auto& f : files) scenes.push_back(loadSceneWithModel(f.string(), modelOverride));
      std::filesystem::create_directories(outDir);
      std::filesystem::create_directories(std::filesystem::path(outDir) / "scenes");
      int count = 0;
      bool incomplete = false;  // a large-deflection solve stopped short somewhere
      const bool viewer = app::installViewer(outDir);
      std::vector<app::GallerySection> sections;
      for (const app::Scene& scene : scenes) {
        const fact::Analysis a = fact::analyze(scene.mechanism);
        const std::string stem = std::filesystem::path(scene.path).stem().string();
        const app::SceneMotions motions = app::computeMotions(scene, a);
        const app::Json report = app::analysisJson(scene, a, motions);
        for (const std::string& f : motions.failures()) {
          std::cerr << "factstudio: " << scene.path << ": large deflection: " << f << "\n";
          incomplete = true;
        }
        app::GallerySection sec;
        sec.id = stem;
        sec.title = scene.name;
        sec.description = scene.description;
        sec.analysis = report;
        // The page links only to files inside the output folder, so the folder can be
        // published or opened from file:// as it is.
        const std::string sceneCopy = "scenes/" + std::filesystem::path(scene.path).filename().string();
        std::filesystem::copy_file(scene.path, std::filesystem::path(outDir) / sceneCopy, std::filesystem::copy_options::overwrite_existing);
        app::writeFileAtomically((std::filesystem::path(outDir) / (stem + "-analysis.json")).string(), app::jsonText(report) + "\n");
        app::writeFileAtomically((std::filesystem::path(outDir) / (stem + "-analysis.txt")).string(), app::analysisText(report));
        sec.links = {{"scene file", sceneCopy}, {"analysis (JSON)", stem + "-analysis.json"}, {"analysis (text)", stem + "-analysis.txt"}};
        for (const app::ViewSpec& view : app::viewsOf(scene)) {
          const std::string file = stem + "-" + view.name + ".png";
          const geometry::Figure drawn = app::renderView(scene, a, view, ro, (std::filesystem::path(outDir) / file).string());
          sec.items.push_back({file, view.name, app::viewCaption(scene, view, report), app::GalleryItem::Kind::Image});
          if (viewer) {
            sec.items.back().model = stem + "-" + view.name + ".glb";
            app::exportViewForGallery(scene, view, drawn, outDir, sec.items.back().model);
          }
          ++count;
        }
        for (const app::Scene::AnimationSpec& an : scene.animations) {
          app::RenderOptions aro = ro;
          if (figuresCmd->count("--spp") == 0) aro.spp = 4;
          const std::string base = stem + "-" + an.name;
          const std::string target = (std::filesystem::path(outDir) / base).string() + (an.format == "frames" ? "" : "." + an.format);
          app::Scene own = scene;  // the animation may ask for its own model
          own.model = scene.model.with(an.model);
          const app::SweepOutputs outs = app::animateSweep(own, a, an.view, an.actuation, an.sweep, an.frames, an.exaggeration, aro, target);
          if (!outs.stopped.empty()) {
            std::cerr << "factstudio: " << scene.path << ": animation " << an.name << ": " << outs.stopped << "\n";
            incomplete = true;
          }
          const auto rel = [&](const std::string& f) { return std::filesystem::relative(f, outDir).string(); };
          sec.items.push_back({rel(outs.animation), an.name, "Chamber pressures of '" + an.actuation + "' swept over " + an.sweep +
                               (own.model.model == app::MotionModel::Large
                                   ? ": the stage and legs stand at each pressure's solved large-deflection pose and shapes (not exaggerated), the swept chambers are tinted by pressure."
                                   : ": the stage moves by the predicted small-motion twist (exaggerated), the swept chambers are tinted by pressure."),
                               app::GalleryItem::Kind::Animation});
          sec.items.push_back({rel(outs.plot), an.name + " (plot)", std::string("Rotation and reference-point displacement against chamber pressure") +
                                   (own.model.model == app::MotionModel::Large ? ", by the linear model (red) and the large-deflection model (blue, dashed)" : "") +
                                   "; dots are the scene's measured points.",
                               app::GalleryItem::Kind::Plot,
                               {{"data (CSV)", rel(std::filesystem::path(outs.plot).replace_extension(".csv").string())},
                                {"PNG", rel(std::filesystem::path(outs.plot).replace_extension(".png").string())}}});
          ++count;
        }
        for (const app::Scene::TurntableSpec& tt : scene.turntables) {
          app::RenderOptions tro = ro;
          if (figuresCmd->count("--spp") == 0) tro.spp = 4;
          const app::ViewSpec view = tt.view.empty() ? app::viewsOf(scene).front() : app::findView(scene, tt.view);
          const std::string target = (std::filesystem::path(outDir) / (stem + "-" + tt.name)).string() + (tt.format == "frames" ? "" : "." + tt.format);
          const std::string written = app::renderSceneTurntable(scene, a, view, tt.frames, tro, target);
          sec.items.push_back({std::filesystem::relative(written, outDir).string(), tt.name,
                               fmt::format("The camera orbits view {} once in {} frames. ", view.name, tt.frames) + app::viewCaption(scene, view, report),
                               app::GalleryItem::Kind::Animation});
          ++count;
        }
        sections.push_back(sec);
      }
      app::PageOptions page;
      page.viewer = viewer;
      page.intro = fmt::format("Figures and FACT analyses of {} scenes: each figure ray-traced with {} samples per pixel; the tables are the analysis of the scene file "
                               "linked beside them.", scenes.size(), ro.spp);
      app::writeFileAtomically((std::filesystem::path(outDir) / "index.html").string(), app::pageHtml(sections, page));
      if (!ro.quiet) std::cerr << "figures: " << count << " images and animations in " << outDir << ", gallery " << (std::filesystem::path(outDir) / "index.html").string() << "\n";
      return incomplete ? kExitNotReachable : 0;
    }
    if (*watchCmd) {
      // A scene that is not there fails now: waiting for it to appear would look like a hang.
      std::error_code ec;
      if (!std::filesystem::is_regular_file(scenePath, ec))
        throw app::SceneError({scenePath, 0, 0}, "", std::filesystem::exists(scenePath, ec) ? "not a file" : "no such scene file");
      watchOptions.scenePath = scenePath;
      watchOptions.model = modelOverride;
      app::ModelOptions check;
      modelOverride.applyTo(check);  // a bad --model fails now, not on the first save
      watchOptions.render = ro;
      watchOptions.rayTrace = !noRay;
      watchOptions.animations = !noAnimations;
      app::parseSize(watchOptions.previewSize);  // bad sizes fail now, not on the first save
      if (!ro.size.empty()) app::parseSize(ro.size);
      std::signal(SIGINT, requestStop);
      std::signal(SIGTERM, requestStop);
      if (!ro.quiet) std::cerr << "watch: " << scenePath << " -> " << (std::filesystem::path(watchOptions.outDir) / "index.html").string() << " (Ctrl-C stops)\n";
      app::watchScene(watchOptions, gStopRequested);
      return 0;
    }
    if (*synthCmd) {
      app::SynthesisRequest req;
      const bool onCommandLine = !rotations.empty() || !translations.empty() || !screws.empty() || allMotions;
      if (!motionsPath.empty()) {
        if (onCommandLine) throw std::invalid_argument("give the desired motions either on the command line or with --motions, not both");
        req = app::loadMotionsFile(motionsPath);
      } else {
        req.units = app::UnitSystem::make(synthUnits, "N");
        if (allMotions) req.motions = app::allSixMotions(req.units);
        for (const std::string& t : rotations) req.motions.push_back(app::parseRotationOption(t, req.units));
        for (const std::string& t : screws) req.motions.push_back(app::parseScrewOption(t, req.units));
        for (const std::string& t : translations) req.motions.push_back(app::parseTranslationOption(t, req.units));
      }
      if (!sizeText.empty()) {
        req.options.size = app::parseQuantity(sizeText, app::Dimension::Length, req.units);
        if (!(req.options.size > 0.0)) throw std::invalid_argument("--design-size must be positive");
        req.sizeGiven = true;
      }
      if (!modulusText.empty()) req.options.youngsModulus = app::parseQuantity(modulusText, app::Dimension::Pressure, app::UnitSystem::make("m", "N"));
      if (!shearText.empty()) req.options.shearModulus = app::parseQuantity(shearText, app::Dimension::Pressure, app::UnitSystem::make("m", "N"));
      if (synthCmd->count("--extra")) {
        if (extra < 0 || extra > 6) throw std::invalid_argument("--extra must be between 0 and 6");
        req.options.extraConstraints = extra;
      }
      app::finishRequest(req);
      std::vector<fact::Twist> desired;
      for (const app::DesiredMotion& m : req.motions) desired.push_back(m.twist);
      const fact::Synthesis syn = fact::synthesize(desired, req.options);
      const fact::SynthesisCandidate* chosen = syn.best();
      if (!pickName.empty()) {
        chosen = nullptr;
        std::string names;
        for (const auto& c : syn.candidates) {
          if (c.pfsName == pickName) chosen = &c;
          names += (names.empty() ? "" : ", ") + c.pfsName;
        }
        if (!chosen) throw std::invalid_argument("--pick: no candidate named '" + pickName + "' (candidates: " + names + ")");
        if (!chosen->viable()) {
          print(app::synthesisJson(syn, req, nullptr), json, json ? "" : app::synthesisText(app::synthesisJson(syn, req, nullptr)));
          std::cerr << "factstudio: --pick " << pickName << ": that candidate is " << fact::statusName(chosen->status) << ", so no scene is written\n";
          return kExitNotReachable;
        }
      }
      const app::Json report = app::synthesisJson(syn, req, chosen);
      print(report, json, json ? "" : app::synthesisText(report));
      if (!chosen) {
        std::cerr << "factstudio: " << syn.impossible << "\n";
        return kExitNotReachable;
      }
      if (outPath.empty()) return 0;
      app::writeFileAtomically(outPath, app::synthesizedScene(syn, *chosen, req));
      if (!ro.quiet) std::cerr << "wrote " << outPath << "\n";
      if (noPanel) return 0;
      // The written scene, read back as any user's would be, draws the panel.
      const app::Scene scene = app::loadScene(outPath);
      const fact::Analysis a = fact::analyze(scene.mechanism);
      if (panelPath.empty()) panelPath = (std::filesystem::path(outPath).parent_path() / std::filesystem::path(outPath).stem()).string() + "-panel.png";
      if (ro.size.empty()) ro.size = "320x240";
      std::vector<render::Image> images;
      std::vector<std::string> captions;
      for (const auto& [name, caption] : app::synthesisPanelViews(chosen->dof)) {
        const app::ViewSpec view = app::findView(scene, name);
        images.push_back(app::renderFigure(scene, a, view, app::settingsFor(view, ro), ro.renderer == "raster", app::progressPrinter("panel " + name, ro.quiet)));
        captions.push_back(caption);
      }
      render::writePng(app::panel(images, captions), panelPath);
      if (!ro.quiet) std::cerr << "wrote " << panelPath << "\n";
      return 0;
    }
    if (*diffCmd) {
      const render::Png a = render::readPng(imageA), b = render::readPng(imageB);
      const render::DiffStats d = render::compare(a, b, threshold);
      if (!heatmapPath.empty()) render::writePng(render::heatMap(a, b), heatmapPath);
      const bool within = d.rmse <= maxRmse && d.fractionDiffering <= maxFraction;
      const app::Json j{{"rmse", d.rmse}, {"psnr", std::isinf(d.psnr) ? app::Json("infinite") : app::Json(d.psnr)},
                        {"max_abs", d.maxAbs}, {"mean_abs", d.meanAbs}, {"fraction_differing", d.fractionDiffering},
                        {"within_tolerance", within}, {"max_rmse", maxRmse}, {"max_pixel_fraction", maxFraction}};
      std::ostringstream text;
      text << "RMSE " << d.rmse << " (max " << maxRmse << "), PSNR " << (std::isinf(d.psnr) ? std::string("inf") : std::to_string(d.psnr))
           << " dB, max abs " << d.maxAbs << ", mean abs " << d.meanAbs << ", differing pixels " << d.fractionDiffering * 100.0 << "% (max "
           << maxFraction * 100.0 << "%): " << (within ? "within tolerance" : "OUTSIDE tolerance") << "\n";
      print(j, json, text.str());
      return within ? 0 : 1;
    }
    if (*analyze || *loads) {
      const app::Scene scene = loadSceneWithModel(scenePath, modelOverride);
      const fact::Analysis a = fact::analyze(scene.mechanism);
      if (*analyze) {
        const app::SceneMotions motions = app::computeMotions(scene, a);
        const app::Json r = app::analysisJson(scene, a, motions);
        print(r, json, json ? "" : app::analysisText(r));
        // A large-deflection solve that stopped short is reported in full, and is a failure.
        for (const std::string& f : motions.failures()) std::cerr << "factstudio: " << scenePath << ": large deflection: " << f << "\n";
        return motions.failures().empty() ? 0 : kExitNotReachable;
      }
      const fact::Twist desired = parseTwist(twistText, scene.units);
      if (a.afs.loads.empty()) {
        std::cerr << "factstudio: " << scenePath << ": the scene has no active loads with a defined motion, so no twist can be driven\n";
        for (const auto& is : a.afs.issues) std::cerr << "  " << is.message << "\n";
        return kExitBadInput;
      }
      if (wantPressures) {
        std::optional<double> pmax;
        if (!maxPressureText.empty()) pmax = app::parseQuantity(maxPressureText, app::Dimension::Pressure, scene.units);
        app::Json r = app::pressuresJson(scene, a, desired, pmax);
        const bool large = scene.model.model == app::MotionModel::Large;
        if (large) r["large"] = app::largeLoadsJson(scene, a, desired, true, pmax);
        print(r, json, json ? "" : app::pressuresText(r) + (large ? app::largeLoadsText(r["large"]) : ""));
        if (large && !r["large"]["reachable"].get<bool>()) {
          std::cerr << "factstudio: the desired twist is out of reach of the chamber pressures at large deflection\n";
          return kExitNotReachable;
        }
        if (!r["reachable"].get<bool>()) {
          std::cerr << "factstudio: the desired twist is out of reach of the chamber pressures\n";
          return kExitNotReachable;
        }
        return 0;
      }
      const fact::LoadSolution s = fact::solveLoads(a.afs, desired);
      app::Json r = app::loadsJson(scene, a, desired, s);
      const bool large = scene.model.model == app::MotionModel::Large;
      if (large) r["large"] = app::largeLoadsJson(scene, a, desired, false, std::nullopt);
      print(r, json, json ? "" : app::loadsText(r) + (large ? app::largeLoadsText(r["large"]) : ""));
      if (large && !r["large"]["reachable"].get<bool>()) {
        std::cerr << "factstudio: the large-deflection model does not reach the desired twist\n";
        return kExitNotReachable;
      }
      if (!s.inSpace) {
        std::cerr << "factstudio: the desired twist is not in the scene's AFS (relative residual " << s.relativeResidual
                  << "); the loads shown give the nearest reachable twist\n";
        return kExitNotReachable;
      }
      return 0;
    }
    const app::UnitSystem units = app::UnitSystem::make(lengthUnit, "N");
    const fact::StagePoints before = app::readStagePoints(beforePath, units);
    const fact::StagePoints after = app::readStagePoints(afterPath, units);
    for (const auto& [pts, path] : {std::pair{&before, &beforePath}, std::pair{&after, &afterPath}}) {
      try {
        fact::frameFromPoints(*pts);
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(*path + ": " + e.what());  // which of the two files
      }
    }
    std::optional<fact::Plane> plane;
    if (!planeText.empty()) plane = app::parsePlane(planeText, units);
    const fact::Vec3 reference = referenceText.empty() ? fact::Vec3::Zero() : parsePoint(referenceText, units);
    const app::Json r = app::pointsTwistJson(before, after, units, reference, plane);
    print(r, json, json ? "" : app::pointsTwistText(r));
    return 0;
  } catch (const app::SceneError& e) {
    std::cerr << "factstudio: " << e.what() << "\n";
  } catch (const app::UnitError& e) {
    std::cerr << "factstudio: " << e.what() << "\n";
  } catch (const fact::MechanismError& e) {
    std::cerr << "factstudio: " << scenePath << ": " << e.what() << "\n";
  } catch (const std::invalid_argument& e) {
    std::cerr << "factstudio: " << e.what() << "\n";
  } catch (const render::ImageError& e) {
    std::cerr << "factstudio: " << e.what() << "\n";
  } catch (const render::RenderError& e) {
    std::cerr << "factstudio: " << e.what() << "\n";
  } catch (const std::filesystem::filesystem_error& e) {
    std::cerr << "factstudio: " << e.what() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "factstudio: " << e.what() << "\n";
    return 3;  // an internal failure, not the user's input
  }
  return kExitBadInput;
}
