// factstudio render: one view of a scene, ray-traced (or rasterized), to an image file.

#include <filesystem>
#include <memory>

#include "app/commands/command.h"
#include "app/commands/table.h"
#include "app/output/figures.h"
#include "app/output/render_jobs.h"
#include "app/scene/units.h"
#include "render/image_file.h"
#include "fact/analysis.h"

namespace app::commands {

Command renderCommand() {
  return {"render",
          "ray-trace one view of a scene to an image",
          {{"factstudio render scenes/fig3-three-wires.yaml --view fig5b-afs -o afs.png", "Fig. 5(b): the AFS of three wires"},
           {"factstudio render scenes/fig10-tca-robot.yaml --size 320x240 --spp 4 -o robot.png", "a quick, small image"},
           {"factstudio render scenes/fig10-tca-robot.yaml --view fig11a-twists --size 640x480 -o fig11a.pdf", "Fig. 11(a) for a paper: the labels and key as real text"}},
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
            cli.add_option("-o,--output", o->out, "output file; its extension chooses the format: .png, .jpg, .pfm (linear float), .svg or .pdf (the image with its labels and key as text) (default SCENE-VIEW.png)");
            addRenderOptions(cli, o->ro);
            addRendererOption(cli, o->ro);
            return [o]() {
              const Scene scene = o->scene.load();
              const fact::Analysis a = fact::analyze(scene.mechanism);
              const ViewSpec view = o->view.empty() ? viewsOf(scene).front() : findView(scene, o->view);
              const std::string out =
                  o->out.empty() ? std::filesystem::path(o->scene.path == "-" ? "scene" : o->scene.path).stem().string() + "-" + view.name + ".png" : o->out;
              if (!render::imageFormatOf(out))  // before the render, not after it
                throw UnitError("--output: " + out + ": the extension chooses the format: " + render::imageFormatList() + " (export writes .glb/.gltf)");
              renderView(scene, a, view, o->ro, out);
              return 0;
            };
          }};
}

}  // namespace app::commands
