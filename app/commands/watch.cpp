// factstudio watch: the studio loop. The scene is analysed and drawn again on every save;
// DIR/index.html shows the result live.

#include <atomic>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <memory>

#include "app/commands/command.h"
#include "app/commands/table.h"
#include "app/watch/watch.h"

namespace app::commands {

namespace {
// Ctrl-C (or a kill) ends `watch` cleanly after the step it is in.
std::atomic<bool> gStopRequested{false};
extern "C" void requestStop(int) { gStopRequested = true; }
}  // namespace

Command watchCommand() {
  return {"watch",
          "re-analyse and redraw a scene on every save; DIR/index.html shows the result live",
          {{"factstudio watch my-robot.yaml -o live", "open live/index.html, edit the scene, save"}},
          "",
          [](CLI::App& cli) {
            struct Options {
              std::string scene;
              ModelOverride model;
              WatchOptions watch;
              RenderOptions ro;
              bool noRay = false, noAnimations = false;
            };
            auto o = std::make_shared<Options>();
            addModelOptions(cli, o->model);
            cli.add_option("scene", o->scene, "scene file (YAML)")->required();
            cli.add_option("-o,--output", o->watch.outDir, "output folder (default watch)");
            cli.add_option("--preview-size", o->watch.previewSize, "raster preview size WIDTHxHEIGHT (default 640x480)");
            cli.add_option("--interval", o->watch.pollMilliseconds, "how often to look for changes, in ms (default 100)")->check(CLI::Range(10, 10000));
            cli.add_flag("--no-ray", o->noRay, "previews only: no ray-traced views");
            cli.add_flag("--no-animations", o->noAnimations, "skip the scene's animations");
            addRenderOptions(cli, o->ro);
            return [o]() {
              // A scene that is not there fails now: waiting for it to appear would look like a hang.
              std::error_code ec;
              if (!std::filesystem::is_regular_file(o->scene, ec))
                throw SceneError({o->scene, 0, 0}, "",
                                 std::filesystem::is_directory(o->scene, ec) ? "this is a folder, not a scene file"
                                 : std::filesystem::exists(o->scene, ec)     ? "not a file"
                                                                             : "no such scene file");
              WatchOptions w = o->watch;
              w.scenePath = o->scene;
              w.model = o->model;
              ModelOptions check;
              o->model.applyTo(check);  // a bad --model fails now, not on the first save
              w.render = o->ro;
              w.rayTrace = !o->noRay;
              w.animations = !o->noAnimations;
              parseSize(w.previewSize);  // bad sizes fail now, not on the first save
              if (!o->ro.size.empty()) parseSize(o->ro.size);
              std::signal(SIGINT, requestStop);
              std::signal(SIGTERM, requestStop);
              if (!o->ro.quiet) std::cerr << "watch: " << o->scene << " -> " << (std::filesystem::path(w.outDir) / "index.html").string() << " (Ctrl-C stops)\n";
              watchScene(w, gStopRequested);
              return 0;
            };
          }};
}

}  // namespace app::commands
