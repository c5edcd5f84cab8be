// factstudio export: a view's 3D figure, or a scene animation, as glTF; or the scene's
// model description (app/model/model_json.h) as JSON.

#include <filesystem>
#include <iostream>
#include <memory>

#include "app/commands/command.h"
#include "app/commands/table.h"
#include "app/model/model_json.h"
#include "app/output/export.h"
#include "app/output/figures.h"
#include "app/scene/units.h"
#include "fact/analysis.h"
#include "render/output_file.h"

namespace app::commands {

Command exportCommand() {
  return {"export",
          "write the 3D figure of a view, or a scene animation, as glTF (.glb or .gltf) for Blender and three.js; or the robot's model description (.json)",
          {{"factstudio export scenes/fig10-tca-robot.yaml --view fig11a-twists -o fig11a.glb", "Fig. 11(a) as a binary glTF, and the robot as fig11a.robot.json"},
           {"factstudio export scenes/fig10-tca-robot.yaml -o fig10.json", "the robot in SI as JSON, for a program on the model library (docs/api.md)"}},
          "",
          [](CLI::App& cli) {
            struct Options {
              SceneArgument scene;
              std::string view, animation, out;
              bool quiet = false;
            };
            auto o = std::make_shared<Options>();
            addSceneArgument(cli, o->scene);
            auto* view = cli.add_option("--view", o->view, "view name (default: the scene's first view)");
            cli.add_option("--animation", o->animation, "an entry of the scene's animations: the stage's motion and the legs' bending as glTF animation")
                ->excludes(view);
            cli.add_option("-o,--output", o->out, "FIG.glb (binary) or FIG.gltf (JSON) glTF, or MODEL.json: the model description")->required();
            cli.add_flag("-q,--quiet", o->quiet, "no progress on stderr");
            return [o]() {
              const std::filesystem::path out(o->out);
              const bool model = out.extension() == ".json";
              if (out.extension() != ".glb" && out.extension() != ".gltf" && !model)
                throw UnitError("--output: " + o->out + ": a glTF file ends in .glb or .gltf, a model description in .json");
              if (model && !(o->view.empty() && o->animation.empty())) throw UnitError("--view and --animation choose a glTF figure; a model description has none");
              const Scene scene = o->scene.load();
              if (model) {
                render::writeFileAtomically(o->out, modelJson(scene));
                if (!o->quiet) std::cerr << "wrote " << o->out << "\n";
                return 0;
              }
              const fact::Analysis a = fact::analyze(scene.mechanism);
              if (!o->animation.empty()) exportAnimation(scene, a, o->animation, o->out);
              else exportView(scene, a, o->view.empty() ? viewsOf(scene).front() : findView(scene, o->view), o->out);
              // Beside the figure, the robot it shows, for a page's live solver (factstudio-live.js).
              const std::string robot = std::filesystem::path(out).replace_extension(".robot.json").string();
              render::writeFileAtomically(robot, modelJson(scene));
              if (!o->quiet) std::cerr << "wrote " << o->out << " and " << robot << "\n";
              return 0;
            };
          }};
}

}  // namespace app::commands
