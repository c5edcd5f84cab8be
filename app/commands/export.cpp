// factstudio export: a view's 3D figure, or a scene animation, as glTF.

#include <filesystem>
#include <iostream>
#include <memory>

#include "app/commands/command.h"
#include "app/commands/table.h"
#include "app/output/export.h"
#include "app/output/figures.h"
#include "app/scene/units.h"
#include "fact/analysis.h"

namespace app::commands {

Command exportCommand() {
  return {"export",
          "write the 3D figure of a view, or a scene animation, as glTF (.glb or .gltf) for Blender and three.js",
          {{"factstudio export scenes/fig10-tca-robot.yaml --view fig11a-twists -o fig11a.glb", "Fig. 11(a) as a binary glTF"}},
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
            cli.add_option("-o,--output", o->out, "FIG.glb (binary) or FIG.gltf (JSON)")->required();
            cli.add_flag("-q,--quiet", o->quiet, "no progress on stderr");
            return [o]() {
              const std::filesystem::path out(o->out);
              if (out.extension() != ".glb" && out.extension() != ".gltf") throw UnitError("--output: " + o->out + ": a glTF file ends in .glb or .gltf");
              const Scene scene = o->scene.load();
              const fact::Analysis a = fact::analyze(scene.mechanism);
              if (!o->animation.empty()) exportAnimation(scene, a, o->animation, o->out);
              else exportView(scene, a, o->view.empty() ? viewsOf(scene).front() : findView(scene, o->view), o->out);
              if (!o->quiet) std::cerr << "wrote " << o->out << "\n";
              return 0;
            };
          }};
}

}  // namespace app::commands
