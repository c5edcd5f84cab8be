// factstudio render: one view of a scene, ray-traced (or rasterized), to an image file.

#include <filesystem>
#include <memory>

#include "app/commands/command.h"
#include "app/commands/table.h"
#include "app/figures.h"
#include "app/render_jobs.h"
#include "app/units.h"
#include "fact/analysis.h"

namespace app::commands {

Command renderCommand() {
  return {"render",
          "ray-trace one view of a scene to an image",
          {{"factstudio render scenes/fig3-three-wires.yaml --view fig5b-afs -o afs.png", "Fig. 5(b): the AFS of three wires"},
           {"factstudio render scenes/fig10-tca-robot.yaml --size 320x240 --spp 4 -o robot.png", "a quick, small image"}},
          "",
          [](CLI::App& cli) {
            struct Options {
              SceneArgument scene;
              std::string view, out;
              RenderOptions ro;
            };
            auto o = std::make_shared<Options>();
            addSceneArgument(cli, o->scene);
            cli.add_option("--view", o->view, "view name (default: the scene's first view)");
            cli.add_option("-o,--output", o->out, "output PNG image, ending in .png (default SCENE-VIEW.png)");
            addRenderOptions(cli, o->ro);
            addRendererOption(cli, o->ro);
            return [o]() {
              const Scene scene = o->scene.load();
              const fact::Analysis a = fact::analyze(scene.mechanism);
              const ViewSpec view = o->view.empty() ? viewsOf(scene).front() : findView(scene, o->view);
              const std::string out =
                  o->out.empty() ? std::filesystem::path(o->scene.path == "-" ? "scene" : o->scene.path).stem().string() + "-" + view.name + ".png" : o->out;
              // The format follows the extension; PNG is the one written so far, so any
              // other name is refused rather than given PNG bytes.
              if (std::filesystem::path(out).extension() != ".png")
                throw UnitError("--output: " + out + ": render writes PNG images, so the file must end in .png (export writes .glb/.gltf)");
              renderView(scene, a, view, o->ro, out);
              return 0;
            };
          }};
}

}  // namespace app::commands
