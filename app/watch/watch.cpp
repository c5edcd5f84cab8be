#include "app/watch/watch.h"

#include "app/output/export.h"

#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <iostream>
#include <map>
#include <optional>
#include <thread>

#include "app/output/figures.h"
#include "app/output/gallery.h"
#include "app/output/report.h"
#include "geometry/file_access.h"
#include "render/png.h"
#include "render/output_file.h"

namespace app {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// What a file looks like on disk: enough to notice a save, a replace or a removal. The
// scene file (the first) is small, so its content is compared too: two quick saves of the
// same length can share a timestamp on coarse file systems.
struct Stamp {
  bool exists = false;
  fs::file_time_type time{};
  std::uintmax_t size = 0;
  std::size_t content = 0;
  bool operator==(const Stamp& o) const { return exists == o.exists && time == o.time && size == o.size && content == o.content; }
  bool operator!=(const Stamp& o) const { return !(*this == o); }
};

std::vector<Stamp> stampsOf(const std::vector<std::string>& files) {
  std::vector<Stamp> out;
  for (std::size_t k = 0; k < files.size(); ++k) {
    const std::string& f = files[k];
    std::error_code ec;
    Stamp s;
    const auto st = fs::status(f, ec);
    s.exists = !ec && fs::is_regular_file(st);
    if (s.exists) {
      s.time = fs::last_write_time(f, ec);
      s.size = fs::file_size(f, ec);
      if (k == 0) {
        try {
          s.content = std::hash<std::string>{}(geometry::readFileChecked(f, "scene file"));
        } catch (const geometry::ReadRefused&) {
          s.content = 0;  // the pass that reads it says why
        }
      }
    }
    out.push_back(s);
  }
  return out;
}

std::string clockTime() {
  const std::time_t t = std::time(nullptr);
  char buf[16];
  std::strftime(buf, sizeof buf, "%H:%M:%S", std::localtime(&t));
  return buf;
}

class Loop {
 public:
  Loop(const WatchOptions& o, const std::atomic<bool>& stop) : o_(o), stop_(stop), files_(watchedFiles(o.scenePath, nullptr)) {
    render::makeOutputFolder(o_.outDir);
    section_.id = "scene";
    section_.title = fs::path(o_.scenePath).filename().string();
    section_.links = {{"scene file", fs::relative(fs::absolute(o_.scenePath), fs::absolute(o_.outDir)).string()}};
  }

  int run() {
    int passes = 0;
    std::optional<std::vector<Stamp>> seen;
    while (!stop_) {
      const std::vector<Stamp> now = stampsOf(files_);
      std::error_code ec;
      if (!fs::exists(o_.outDir, ec)) seen.reset();  // the output folder was removed: draw it all again
      if (!seen || now != *seen) {
        seen = now;
        baseline_ = now;
        passSurviving();
        ++passes;
        // The pass may have learnt of new mesh files: watch them from their present state,
        // unless the scene changed again while drawing. One snapshot for both the test and
        // the update, so a save landing between two looks cannot be lost.
        const std::vector<Stamp> after = stampsOf(files_);
        if (after.front() == seen->front()) seen = after;
        continue;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(o_.pollMilliseconds));
    }
    if (!quiet()) std::cerr << "watch: stopped after " << passes << (passes == 1 ? " pass" : " passes") << "\n";
    return passes;
  }

 private:
  bool quiet() const { return o_.render.quiet; }
  std::string out(const std::string& name) const { return (fs::path(o_.outDir) / name).string(); }
  void log(const std::string& line) const {
    if (!quiet()) std::cerr << "[" << clockTime() << "] " << line << "\n";
  }

  // True once the scene (or a mesh) differs from what this pass started from, or on Ctrl-C:
  // whatever is being drawn is stale.
  bool superseded() {
    if (stop_) return true;
    const auto t = Clock::now();
    if (t - lastCheck_ < std::chrono::milliseconds(o_.pollMilliseconds)) return false;
    lastCheck_ = t;
    return stampsOf(files_) != baseline_;
  }

  void publish() {
    ++version_;
    PageOptions page;
    page.title = "FACT Studio watch: " + fs::path(o_.scenePath).filename().string();
    page.intro = "Live view of " + o_.scenePath + ": this page reloads itself when the scene is saved and new output is written.";
    page.live = true;
    page.version = version_;
    page.viewer = viewer_;
    writeFileAtomically(out("index.html"), pageHtml({section_}, page));
    writeFileAtomically(out("status.js"), fmt::format("window.factWatch = {{version: {}, ok: {}}};\n", version_, section_.error.empty() ? "true" : "false"));
  }

  // Preview first, then the files of the ray-traced views that exist (possibly from the
  // last good pass until redrawn), then animations.
  void listItems(const Scene& scene, const Json& report) {
    std::vector<GalleryItem> items;
    // An image this pass has not written yet is the last pass's: say so until it is redrawn.
    const auto item = [&](const std::string& file, const std::string& title, const std::string& caption, GalleryItem::Kind kind) {
      GalleryItem it{file, title, caption, kind};
      const auto drawn = drawnIn_.find(file);
      it.stale = drawn == drawnIn_.end() || drawn->second != pass_;
      return it;
    };
    const std::vector<ViewSpec> views = viewsOf(scene);
    items.push_back(item("preview.png", "preview: " + views.front().name + " (raster)", viewCaption(scene, views.front(), report), GalleryItem::Kind::Image));
    for (const ViewSpec& v : views)
      if (fs::exists(out("view-" + v.name + ".png"))) {
        items.push_back(item("view-" + v.name + ".png", v.name, viewCaption(scene, v, report), GalleryItem::Kind::Image));
        if (fs::exists(out("view-" + v.name + ".glb.js"))) items.back().model = "view-" + v.name + ".glb";
      }
    for (const Scene::AnimationSpec& an : scene.animations)
      for (const char* ext : {".gif", ".mp4"})
        if (fs::exists(out("anim-" + an.name + ext))) {
          items.push_back(item("anim-" + an.name + ext, an.name, "Chamber pressures of '" + an.actuation + "' swept over " + an.sweep + ".", GalleryItem::Kind::Animation));
          if (fs::exists(out("anim-" + an.name + "-plot.svg")))
            items.push_back(item("anim-" + an.name + "-plot.svg", an.name + " (plot)", "Rotation and displacement against pressure.", GalleryItem::Kind::Plot));
        }
    for (const Scene::TurntableSpec& tt : scene.turntables)
      for (const char* ext : {".gif", ".mp4"})
        if (fs::exists(out("turntable-" + tt.name + ext)))
          items.push_back(item("turntable-" + tt.name + ext, tt.name, fmt::format("The camera orbits the view once in {} frames.", tt.frames), GalleryItem::Kind::Animation));
    section_.items = items;
  }

  // A pass never ends the loop: the output folder is made again if it was removed, and
  // whatever still goes wrong (a full disk, say) is said, and the next save tries again.
  void passSurviving() {
    try {
      std::error_code ec;
      render::makeOutputFolder(o_.outDir);
      if (!viewerMissing_ && !fs::exists(out("factstudio-viewer.js"), ec)) {  // again if the folder was removed
        viewer_ = installViewer(o_.outDir);
        viewerMissing_ = !viewer_;
      }
      pass();
    } catch (const std::exception& e) {
      std::cerr << "factstudio watch: " << e.what() << "\n";
    }
  }

  void pass() {
    const auto t0 = Clock::now();
    ++pass_;
    Scene scene;
    fact::Analysis a;
    Json report;
    try {
      try {
        scene = loadScene(o_.scenePath);
      } catch (const SceneError&) {
        // Perhaps caught half way through a save (an editor truncates, then writes): once
        // the file has been left alone a moment, it is read again.
        std::this_thread::sleep_for(std::chrono::milliseconds(o_.settleMilliseconds));
        scene = loadScene(o_.scenePath);
      }
      o_.model.applyTo(scene.model);
      a = fact::analyze(scene.mechanism);
      report = analysisJson(scene, a);
    } catch (const std::exception& e) {
      // SceneError, MechanismError, UnitError or a mesh that will not load: say so, keep
      // the last good output, and wait for the next save.
      section_.error = e.what();
      section_.note = section_.analysis.is_null() ? "No good version of the scene yet." : "The figures and tables below are from the last good version.";
      std::cerr << "factstudio watch: " << e.what() << "\n";
      publish();
      return;
    }
    // The scene may name mesh files this pass has not watched yet: they join the baseline as
    // they are now, beside the scene as this pass read it (a save since then still counts).
    const Stamp sceneRead = baseline_.front();
    files_ = watchedFiles(o_.scenePath, &scene);
    baseline_ = stampsOf(files_);
    baseline_.front() = sceneRead;
    section_.error.clear();
    section_.title = scene.name;
    section_.description = scene.description;
    section_.analysis = report;
    writeFileAtomically(out("analysis.json"), jsonText(report) + "\n");
    writeFileAtomically(out("analysis.txt"), analysisText(report));
    section_.links = {{"scene file", fs::relative(fs::absolute(o_.scenePath), fs::absolute(o_.outDir)).string()},
                      {"analysis (JSON)", "analysis.json"},
                      {"analysis (text)", "analysis.txt"}};
    const std::vector<ViewSpec> views = viewsOf(scene);
    try {
      RenderOptions pr = o_.render;
      pr.size = o_.previewSize;
      pr.spp = 1;
      render::writePng(renderFigure(scene, a, views.front(), settingsFor(views.front(), pr), true), out("preview.png"), false,
                       render::PngEffort::kFast);  // redrawn on every save, read once by the page
      drawnIn_["preview.png"] = pass_;
      const double previewSeconds = secondsSince(t0);
      listItems(scene, report);
      section_.note = fmt::format("Preview drawn {:.0f} ms after the change was seen{}", previewSeconds * 1e3, o_.rayTrace ? "; ray tracing the views..." : ".");
      publish();
      log(fmt::format("{}: {} DOF ({}), AFS {}; preview in {:.0f} ms", fs::path(o_.scenePath).filename().string(), a.dof(), a.pfsType.name, a.afsType.name,
                      previewSeconds * 1e3));
      if (o_.rayTrace) {
        RenderOptions ro = o_.render;
        if (ro.size.empty()) ro.size = "640x480";
        ro.cancelled = [this] { return superseded(); };
        for (std::size_t k = 0; k < views.size(); ++k) {
          if (superseded()) return;
          const geometry::Figure figure = figureFor(scene, a, views[k]);
          render::writePng(renderFigure(scene, views[k], figure, settingsFor(views[k], ro), false), out("view-" + views[k].name + ".png"), ro.alpha);
          if (viewer_) exportViewForGallery(scene, views[k], figure, o_.outDir, "view-" + views[k].name + ".glb");
          drawnIn_["view-" + views[k].name + ".png"] = pass_;
          listItems(scene, report);
          section_.note = fmt::format("Ray-traced {} of {} views.", k + 1, views.size());
          publish();
        }
      }
      if (o_.animations) {
        // Sweeps and turntables: many frames each, so smaller and with fewer samples.
        RenderOptions mo = o_.render;
        mo.quiet = true;
        mo.cancelled = [this] { return superseded(); };
        if (mo.size.empty()) mo.size = "480x360";
        mo.spp = std::min(mo.spp, 4);
        const auto target = [&](const std::string& base, const std::string& format) { return out(base) + (format == "frames" ? "" : "." + format); };
        for (const Scene::AnimationSpec& an : scene.animations) {
          if (superseded()) return;
          Scene own = scene;
          own.model = scene.model.with(an.model);
          const SweepOutputs made = animateSweep(own, a, an.view, an.actuation, an.sweep, an.frames, an.exaggeration, mo, target("anim-" + an.name, an.format));
          drawnIn_[fs::path(made.animation).filename().string()] = drawnIn_[fs::path(made.plot).filename().string()] = pass_;
          listItems(scene, report);
          publish();
        }
        for (const Scene::TurntableSpec& tt : scene.turntables) {
          if (superseded()) return;
          const std::string made = renderSceneTurntable(scene, a, tt.view.empty() ? views.front() : findView(scene, tt.view), tt.frames, mo, target("turntable-" + tt.name, tt.format));
          drawnIn_[fs::path(made).filename().string()] = pass_;
          listItems(scene, report);
          publish();
        }
      }
      section_.note = fmt::format("Up to date: everything drawn {:.1f} s after the change was seen.", secondsSince(t0));
      publish();
      log(fmt::format("up to date in {:.1f} s", secondsSince(t0)));
    } catch (const render::RenderCancelled&) {
      log("the scene changed while drawing; starting again");
    } catch (const std::exception& e) {
      section_.error = e.what();
      std::cerr << "factstudio watch: " << e.what() << "\n";
      publish();
    }
  }

  const WatchOptions& o_;
  const std::atomic<bool>& stop_;
  std::vector<std::string> files_;
  std::vector<Stamp> baseline_;
  Clock::time_point lastCheck_{};
  GallerySection section_;
  bool viewer_ = false;         ///< the 3D viewer's script is beside the page
  bool viewerMissing_ = false;  ///< this installation has none (said once)
  long version_ = 0;
  long pass_ = 0;                      ///< the pass drawing now: one per version of the scene read
  std::map<std::string, long> drawnIn_;  ///< output file -> the pass that wrote it
};

}  // namespace

std::vector<std::string> watchedFiles(const std::string& scenePath, const Scene* scene) {
  std::vector<std::string> files{scenePath};
  if (!scene) return files;
  const auto add = [&](const MeshRef& m) {
    if (m.empty()) return;
    const std::string file = m.spec.substr(0, m.spec.rfind('#') == std::string::npos ? m.spec.size() : m.spec.rfind('#'));
    if (std::find(files.begin(), files.end(), file) == files.end()) files.push_back(file);
  };
  for (const std::string& f : scene->includes)  // an edited part redraws the scene that includes it
    if (std::find(files.begin(), files.end(), f) == files.end()) files.push_back(f);
  add(scene->stageMesh);
  add(scene->groundMesh);
  for (const MeshRef& m : scene->constraintMeshes) add(m);
  return files;
}

int watchScene(const WatchOptions& options, const std::atomic<bool>& stop) { return Loop(options, stop).run(); }

}  // namespace app
