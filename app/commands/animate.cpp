// factstudio animate: a TCA's chamber pressures swept, each frame the predicted motion.

#include <iostream>
#include <memory>

#include "app/commands/command.h"
#include "app/commands/table.h"
#include "app/output/render_jobs.h"
#include "app/scene/units.h"
#include "fact/analysis.h"

namespace app::commands {

Command animateCommand() {
  return {"animate",
          "sweep a TCA's chamber pressures and animate the predicted motion (linear, or large deflection with --model large)",
          {{"factstudio animate scenes/fig10-tca-robot.yaml --actuation leg1 --sweep 0:5psi --frames 6 --size 160x120 -o sweep",
            "six frames in sweep/, and the plot sweep.svg"}},
          "a large-deflection solve stopped short (the frames before it are written)",
          [](CLI::App& cli) {
            struct Options {
              SceneArgument scene;
              std::string actuation, sweep, view, out;
              int frames = 72;
              double exaggeration = 0.0;
              RenderOptions ro;
            };
            auto o = std::make_shared<Options>();
            addSceneArgument(cli, o->scene);
            cli.add_option("--actuation", o->actuation, "an actuation entry with pressures, or a TCA (all chambers alike)")->required();
            cli.add_option("--sweep", o->sweep, "pressure range FROM:TO, e.g. 0:5psi")->required();
            cli.add_option("--frames", o->frames, "number of frames (default 72)");
            cli.add_option("--view", o->view, "view name (default: the scene's first view)");
            cli.add_option("--exaggeration", o->exaggeration, "scale the motion for display (default: the view's)");
            cli.add_option("-o,--output", o->out, "OUT.mp4, OUT.gif or a folder for PNG frames; the plot goes beside it as SVG")->required();
            addRenderOptions(cli, o->ro);
            addRendererOption(cli, o->ro);
            return [o, &cli]() {
              const Scene scene = o->scene.load();
              const fact::Analysis a = fact::analyze(scene.mechanism);
              if (cli.count("--spp") == 0) o->ro.spp = 4;
              const bool exaggerated = cli.count("--exaggeration") > 0;
              if (exaggerated && !(o->exaggeration > 0 && o->exaggeration <= 1e6))
                throw UnitError("--exaggeration must be a positive number, at most 1e6 (an infinite one once drew empty frames)");
              const SweepOutputs outs = animateSweep(scene, a, o->view, o->actuation, o->sweep, o->frames, exaggerated ? o->exaggeration : 0.0, o->ro, o->out);
              if (outs.stopped.empty()) return 0;
              std::cerr << "factstudio: " << scene.path << ": " << outs.stopped << " (the frames below it are written)\n";
              return kExitNotReachable;
            };
          }};
}

}  // namespace app::commands
