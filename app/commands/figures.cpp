// factstudio figures: every view, animation and turntable of every scene in a folder, and
// the gallery page that shows them. A batch keeps going: a file that is not a scene is
// skipped with a note, a scene that fails is reported (file:line) at the end and in the
// gallery, and the others are still drawn.

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "app/commands/command.h"
#include "app/commands/table.h"
#include "app/output/export.h"
#include "app/output/figures.h"
#include "app/output/gallery.h"
#include "app/model/motions.h"
#include "app/output/regression.h"
#include "app/output/render_jobs.h"
#include "app/output/report.h"
#include "app/studies/shards.h"
#include "app/scene/units.h"
#include "app/scene/yaml_reader.h"
#include "fact/analysis.h"
#include "render/escape.h"
#include "render/output_file.h"

namespace app::commands {

namespace {

namespace fs = std::filesystem;

struct Batch {
  fs::path outDir;
  RenderOptions ro;
  bool sppGiven = false, viewer = false;
  int count = 0;
  bool incomplete = false;  // a large-deflection solve stopped short somewhere
};

// One output of a scene: a user error in it (a mesh out of range, an output that cannot be
// written) is that output's failure, said in the section and at the end, and the scene's
// other outputs are still drawn.
template <typename Draw>
void attempt(const Scene& scene, const std::string& what, GallerySection& sec, std::vector<std::string>& failures, Draw draw) {
  try {
    draw();
  } catch (const std::exception& e) {
    const std::optional<std::string> why = userError(e);
    if (!why) throw;
    failures.push_back(scene.path + ": " + what + ": " + *why);
    sec.error += (sec.error.empty() ? "" : "\n") + failures.back();
  }
}

// The scene's figures, animations and turntables into the batch's folder, and its section.
void drawScene(const Scene& scene, Batch& b, GallerySection& sec, std::vector<std::string>& failures) {
  const fact::Analysis a = fact::analyze(scene.mechanism);
  const std::string stem = fs::path(scene.path).stem().string();
  const SceneMotions motions = computeMotions(scene, a);
  const Json report = analysisJson(scene, a, motions);
  for (const std::string& f : motions.failures()) {
    std::cerr << "factstudio: " << scene.path << ": large deflection: " << f << "\n";
    b.incomplete = true;
  }
  sec.analysis = report;
  // The page links only to files inside the output folder, so the folder can be published
  // or opened from file:// as it is.
  const std::string sceneCopy = "scenes/" + fs::path(scene.path).filename().string();
  render::copyFileAtomically(scene.path, (b.outDir / sceneCopy).string());
  writeFileAtomically((b.outDir / (stem + "-analysis.json")).string(), jsonText(report) + "\n");
  writeFileAtomically((b.outDir / (stem + "-analysis.txt")).string(), analysisText(report));
  sec.links = {{"scene file", sceneCopy}, {"analysis (JSON)", stem + "-analysis.json"}, {"analysis (text)", stem + "-analysis.txt"}};
  for (const ViewSpec& view : viewsOf(scene)) {
    attempt(scene, "view " + view.name, sec, failures, [&] {
      const std::string file = stem + "-" + view.name + ".png";
      const geometry::Figure drawn = renderView(scene, a, view, b.ro, (b.outDir / file).string());
      GalleryItem item{file, view.name, viewCaption(scene, view, report), GalleryItem::Kind::Image};
      if (b.viewer) {
        item.model = stem + "-" + view.name + ".glb";
        exportViewForGallery(scene, view, drawn, b.outDir.string(), item.model);
      }
      sec.items.push_back(item);
      ++b.count;
    });
  }
  for (const Scene::PanelSpec& panel : scene.panels) {
    attempt(scene, "panel " + panel.name, sec, failures, [&] {
      const std::string file = stem + "-" + panel.name + ".png";
      renderPanelFile(scene, a, panel, b.ro, (b.outDir / file).string());
      std::string caption = "Panel: ";
      for (std::size_t k = 0; k < panel.views.size(); ++k)
        caption += fmt::format("{}({}) {}", k ? ", " : "", static_cast<char>('a' + k), panel.views[k]);
      sec.items.push_back({file, panel.name, caption + ", drawn with one camera, so at one scale and framing.", GalleryItem::Kind::Image});
      ++b.count;
    });
  }
  const auto rel = [&](const std::string& f) { return fs::relative(f, b.outDir).string(); };
  for (const Scene::AnimationSpec& an : scene.animations) attempt(scene, "animation " + an.name, sec, failures, [&] {
    RenderOptions aro = b.ro;
    if (!b.sppGiven) aro.spp = 4;
    const std::string base = stem + "-" + an.name;
    const std::string target = (b.outDir / base).string() + (an.format == "frames" ? "" : "." + an.format);
    Scene own = scene;  // the animation may ask for its own model
    own.model = scene.model.with(an.model);
    const SweepOutputs outs = animateSweep(own, a, an.view, an.actuation, an.sweep, an.frames, an.exaggeration, aro, target);
    if (!outs.stopped.empty()) {
      std::cerr << "factstudio: " << scene.path << ": animation " << an.name << ": " << outs.stopped << "\n";
      b.incomplete = true;
    }
    const bool large = own.model.model == MotionModel::Large;
    sec.items.push_back({rel(outs.animation), an.name,
                         "Chamber pressures of '" + an.actuation + "' swept over " + an.sweep +
                             (large ? ": the stage and legs stand at each pressure's solved large-deflection pose and shapes (not exaggerated), the swept chambers are tinted by pressure."
                                    : ": the stage moves by the predicted small-motion twist (exaggerated), the swept chambers are tinted by pressure."),
                         GalleryItem::Kind::Animation});
    sec.items.push_back({rel(outs.plot), an.name + " (plot)",
                         std::string("Rotation and reference-point displacement against chamber pressure") +
                             (large ? ", by the linear model (red) and the large-deflection model (blue, dashed)" : "") + "; dots are the scene's measured points.",
                         GalleryItem::Kind::Plot,
                         {{"data (CSV)", rel(fs::path(outs.plot).replace_extension(".csv").string())},
                          {"PNG", rel(fs::path(outs.plot).replace_extension(".png").string())}}});
    ++b.count;
  });
  for (const Scene::TurntableSpec& tt : scene.turntables) attempt(scene, "turntable " + tt.name, sec, failures, [&] {
    RenderOptions tro = b.ro;
    if (!b.sppGiven) tro.spp = 4;
    const ViewSpec view = tt.view.empty() ? viewsOf(scene).front() : findView(scene, tt.view);
    const std::string target = (b.outDir / (stem + "-" + tt.name)).string() + (tt.format == "frames" ? "" : "." + tt.format);
    const std::string written = renderSceneTurntable(scene, a, view, tt.frames, tro, target);
    sec.items.push_back({rel(written), tt.name, fmt::format("The camera orbits view {} once in {} frames. ", view.name, tt.frames) + viewCaption(scene, view, report),
                         GalleryItem::Kind::Animation});
    ++b.count;
  });
}

}  // namespace

Command figuresCommand() {
  return {"figures",
          "render every view of every scene in a folder, and the gallery page that shows them",
          {{"factstudio figures --scenes scenes -o small --size 160x120 --spp 2", "a quick gallery of small images; then open small/index.html"}},
          "a scene failed (each is named, file:line, at the end), a large-deflection solve stopped short (the others are drawn), or with --baseline, a figure or number changed",
          [](CLI::App& cli) {
            struct Options {
              std::string scenes = "scenes", out = "figures";
              ModelOverride model;
              RenderOptions ro;
              std::string shard;
              std::string baseline;
              bool updateBaseline = false;
            };
            auto o = std::make_shared<Options>();
            addModelOptions(cli, o->model);
            cli.add_option("-o,--output", o->out, "output folder (default figures)");
            cli.add_option("--scenes", o->scenes, "folder of scene files (default scenes)");
            addRenderOptions(cli, o->ro);
            addRendererOption(cli, o->ro);
            cli.add_option("--shard", o->shard,
                           "K/N: draw the K-th of N equal blocks of the folder's scenes into the output folder, as a part for `factstudio merge` (no index.html)");
            cli.add_option("--baseline", o->baseline,
                           "DIR: compare every image and analysis report with DIR's (thresholds in DIR/tolerances.yaml); exit 1 when any changed, "
                           "with the changes in OUTPUT/regression/index.html");
            cli.add_flag("--update-baseline", o->updateBaseline, "make the --baseline folder this batch's images and reports instead of comparing");
            return [o, &cli]() {
              if (!fs::is_directory(o->scenes)) throw UnitError(o->scenes + ": no such folder of scenes");
              // The baseline is checked before anything is drawn.
              RegressionTolerances tolerances;
              if (o->updateBaseline && o->baseline.empty()) throw UnitError("--update-baseline: name the baseline folder with --baseline DIR");
              if (!o->baseline.empty()) {
                if (!o->shard.empty()) throw UnitError("--baseline: compare the merged batch (factstudio merge), not a shard");
                std::error_code ec;
                if (fs::exists(o->baseline, ec) && fs::exists(o->out, ec) && fs::equivalent(o->baseline, o->out, ec))
                  throw UnitError("--baseline " + o->baseline + ": is the output folder; keep the baseline in a folder of its own");
                if (!o->updateBaseline) {
                  if (!fs::is_directory(fs::symlink_status(o->baseline, ec)))
                    throw UnitError("--baseline " + o->baseline + ": no such folder (make one from this batch with --update-baseline)");
                  tolerances = readRegressionTolerances((fs::path(o->baseline) / "tolerances.yaml").string());
                }
              }
              std::vector<fs::path> files;
              for (const auto& e : fs::directory_iterator(o->scenes))
                if (e.path().extension() == ".yaml" || e.path().extension() == ".yml") files.push_back(e.path());
              std::sort(files.begin(), files.end());
              if (files.empty()) throw UnitError(o->scenes + ": no .yaml scene files");
              // A shard draws its block of the folder's files; its digest covers every file
              // and option, so only parts of one batch merge.
              const Shard shard = o->shard.empty() ? Shard{} : parseShard(o->shard);
              std::string digest;
              if (shard.given) {
                std::string all = fmt::format("{}|{}|{}|{}|{}|{}|{}|{}|{}|{}|{}", o->ro.size, o->ro.spp, o->ro.noise, o->ro.seed, o->ro.alpha, o->ro.renderer,
                                              o->model.model, o->model.activeLegs, o->model.segments, cli.count("--spp"), o->ro.dpi);
                for (const fs::path& f : files) all += "|" + f.filename().string() + "|" + detail::readTextFile(f.string(), "scene file");
                digest = digestOf(all);
                const auto [first, last] = shard.range(files.size());
                files = std::vector<fs::path>(files.begin() + static_cast<std::ptrdiff_t>(first), files.begin() + static_cast<std::ptrdiff_t>(last));
              }
              ModelOptions check;
              o->model.applyTo(check);  // a bad --model fails now, not once per scene

              Batch b;
              b.outDir = o->out;
              b.ro = o->ro;
              b.sppGiven = cli.count("--spp") > 0;
              render::makeOutputFolder(b.outDir.string());  // first: the folder named is checked, then what is made in it
              render::makeOutputFolder((b.outDir / "scenes").string());
              b.viewer = installViewer(o->out);
              std::vector<GallerySection> sections;
              std::vector<std::string> failures;
              int scenesDrawn = 0;
              for (const fs::path& f : files) {
                if (!looksLikeScene(f.string())) {
                  if (!o->ro.quiet) std::cerr << "figures: skipping " << f.string() << ": not a scene (it has no constraints)\n";
                  continue;
                }
                GallerySection sec;
                sec.id = f.stem().string();
                sec.title = f.filename().string();
                try {
                  Scene scene = loadScene(f.string());
                  o->model.applyTo(scene.model);
                  sec.title = scene.name;
                  sec.description = scene.description;
                  drawScene(scene, b, sec, failures);
                  ++scenesDrawn;
                } catch (const std::exception& e) {
                  const std::optional<std::string> why = userError(e);
                  if (!why) throw;  // a failure of FACT Studio itself ends the batch (exit 3)
                  // A scene's own errors name their file; others get it here.
                  failures.push_back(why->rfind(f.string(), 0) == 0 ? *why : f.string() + ": " + *why);
                  sec.error = failures.back();
                }
                sections.push_back(sec);
              }
              if (shard.given) {
                // A part: its sections for `merge`, which writes the page of the whole batch.
                Json secs = Json::array();
                for (const GallerySection& sec : sections) secs.push_back(sectionJson(sec));
                Json fails = Json::array();
                for (const std::string& f : failures) fails.push_back(f);
                const Json part{{"sections", secs}, {"scenes_drawn", scenesDrawn}, {"failures", fails}, {"incomplete", b.incomplete}};
                writeFileAtomically((b.outDir / kFiguresPartFile).string(),
                                    partText({"figures", shard, digest, Json{{"spp", o->ro.spp}, {"viewer", b.viewer}}}, part.dump() + "\n"));
                if (!o->ro.quiet) std::cerr << "figures: part " << shard.k << "/" << shard.n << ": " << b.count << " images and animations in " << o->out << "\n";
              } else {
                writeFileAtomically((b.outDir / "index.html").string(), figuresPageHtml(sections, scenesDrawn, failedScenes(sections), o->ro.spp, b.viewer));
                if (!o->ro.quiet)
                  std::cerr << "figures: " << b.count << " images and animations in " << o->out << ", gallery " << (b.outDir / "index.html").string() << "\n";
              }
              for (const std::string& f : failures) std::cerr << "factstudio: failed: " << f << "\n";
              bool changed = false;
              if (!o->baseline.empty() && o->updateBaseline) {
                const int n = updateBaseline(o->out, o->baseline);
                if (!o->ro.quiet) std::cerr << "figures: baseline " << render::terminalText(o->baseline) << ": " << n << " images and reports\n";
              } else if (!o->baseline.empty()) {
                const RegressionResult r = compareWithBaseline(o->out, o->baseline, tolerances);
                const std::string page = writeRegressionReport(r, o->out, o->baseline);
                changed = r.changed();
                // The changes are the command's answer: printed even with --quiet.
                std::cerr << render::terminalText(regressionSummary(r));
                std::cerr << fmt::format("figures: {} against the baseline {} ({} views, {} values compared): {}\n", changed ? "CHANGED" : "unchanged",
                                         render::terminalText(o->baseline), r.images.size(), r.valuesCompared, render::terminalText(page));
              }
              return failures.empty() && !b.incomplete && !changed ? 0 : kExitNotReachable;
            };
          }};
}

}  // namespace app::commands
