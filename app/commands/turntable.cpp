// factstudio turntable: the camera orbits a view's target once.

#include <memory>
#include <stdexcept>

#include "app/commands/command.h"
#include "app/commands/table.h"
#include "app/output/figures.h"
#include "app/output/render_jobs.h"
#include "fact/analysis.h"

namespace app::commands {

Command turntableCommand() {
  return {"turntable",
          "orbit the camera around a view: an .mp4/.gif (with ffmpeg) or a folder of PNG frames",
          {{"factstudio turntable scenes/fig10-tca-robot.yaml --frames 12 --size 160x120 -o turn", "twelve PNG frames in turn/"}},
          "",
          [](CLI::App& cli) {
            struct Options {
              SceneArgument scene;
              std::string view, out;
              int frames = 72;
              RenderOptions ro;
            };
            auto o = std::make_shared<Options>();
            addSceneArgument(cli, o->scene);
            cli.add_option("--view", o->view, "view name (default: the scene's first view)");
            cli.add_option("--frames", o->frames, "number of frames for one full turn (default 72)");
            cli.add_option("-o,--output", o->out, "OUT.mp4, OUT.gif or a folder for PNG frames")->required();
            addRenderOptions(cli, o->ro);
            return [o, &cli]() {
              const Scene scene = o->scene.load();
              const fact::Analysis a = fact::analyze(scene.mechanism);
              const ViewSpec view = o->view.empty() ? viewsOf(scene).front() : findView(scene, o->view);
              if (cli.count("--spp") == 0) o->ro.spp = 4;  // turntables trade samples for frames
              if (o->frames < 1 || o->frames > 100000) throw std::invalid_argument("--frames must be between 1 and 100000, got " + std::to_string(o->frames));
              renderSceneTurntable(scene, a, view, o->frames, o->ro, o->out);
              return 0;
            };
          }};
}

}  // namespace app::commands
