// factstudio fit: scene parameters identified from the scene's measured motions.

#include <cmath>
#include <memory>

#include "app/commands/command.h"
#include "app/commands/table.h"
#include "app/studies/fit.h"
#include "app/studies/shards.h"

namespace app::commands {

Command fitCommand() {
  return {"fit",
          "identify scene parameters from measured motions (three stage points each) by nonlinear least squares, with standard errors",
          {{"factstudio fit scenes/fig10-tca-robot.yaml --model linear --measured 'FEA 5 psi (Table 3)' --measured 'FEA 9.3 psi (Table 3)' --free 'constraints[0].from[0]' "
            "--free 'constraints[0].from[1]'",
            "where the FEA's points say leg 1 stands"},
           {"factstudio fit scenes/fig10-tca-robot.yaml --model linear --measured 'FEA 5 psi (Table 3)' --free materials.silicone.E --free materials.silicone.G "
            "--free calibration  # exit 1",
            "the moduli cannot be told from these points (the calibration matches the FEA's rotations), and the report says so"}},
          "a free parameter is not identifiable from the measured motions (the report names it), or the solver did not converge",
          [](CLI::App& cli) {
            struct Options {
              SceneArgument scene;
              FitOptions fit;
              double noise = 0;
              std::string output, writeScene;
              bool json = false;
            };
            auto o = std::make_shared<Options>();
            addSceneArgument(cli, o->scene);
            cli.add_option("--measured", o->fit.measured, "a measured motion of the scene to fit to (repeatable)");
            cli.add_option("--free", o->fit.free,
                           "a scene number to identify: a path (wildcards allowed; a point gives its three coordinates), or calibration for every "
                           "calibration's scale (repeatable)");
            cli.add_option("--noise", o->noise, "the measurement noise of a point coordinate, in the scene's length unit (default: estimated from the residuals)");
            cli.add_flag("--json", o->json, "print the report as one JSON object");
            cli.add_option("-o,--output", o->output, "write the report here instead of standard output");
            cli.add_option("--write-scene", o->writeScene, "write the scene with the fitted values here (the file's comments and layout kept)");
            cli.add_flag("-q,--quiet", o->fit.quiet, "no notes on stderr");
            return [o, &cli]() {
              if (cli.count("--noise")) {
                if (!(std::isfinite(o->noise) && o->noise > 0)) throw UnitError("--noise: the measurement noise must be a positive number (in the scene's length unit)");
                o->fit.noise = o->noise;
              }
              std::vector<SceneOverride> fixed;
              for (const std::string& s : o->scene.sets) fixed.push_back(parseSceneOverride(s));
              const Study study(o->scene.path, fixed, o->scene.model, o->fit.free);
              const SceneFit fit(study, o->fit);
              std::string scene;
              const Json report = fit.run(o->writeScene.empty() ? nullptr : &scene);
              const std::string checked = jsonText(report);
              writeOutput(o->output, o->json ? checked + "\n" : fitText(report));
              if (!o->writeScene.empty()) writeOutput(o->writeScene, scene);
              return report["identifiable"].get<bool>() && report["solver"]["converged"].get<bool>() ? 0 : kExitNotReachable;
            };
          }};
}

}  // namespace app::commands
