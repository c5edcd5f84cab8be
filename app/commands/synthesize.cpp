// factstudio synthesize: the paper's synthesis (Sec. 4), from desired motions to a ranked
// list of wire topologies, and the chosen one written as a scene with its panel.

#include <filesystem>
#include <iostream>
#include <memory>

#include "app/commands/command.h"
#include "app/commands/table.h"
#include "app/output/figures.h"
#include "app/output/gallery.h"
#include "app/output/render_jobs.h"
#include "app/model/synthesized_scene.h"
#include "app/output/synthesis_report.h"
#include "app/scene/desired_motions.h"
#include "app/scene/units.h"
#include "fact/analysis.h"
#include "render/png.h"

namespace app::commands {

Command synthesizeCommand() {
  return {"synthesize",
          "Sec. 4: wire topologies whose AFS holds the desired motions, ranked; writes the chosen one as a scene",
          {{"factstudio synthesize --rotation 'axis=1,0,0;point=0,0,25' --translation 0,0,1 --units mm -o robot.yaml",
            "a robot that rotates about a line 25 mm up and translates along z"}},
          "no topology reaches the desired motions, or --pick names one that does not",
          [](CLI::App& cli) {
            struct Options {
              std::vector<std::string> rotations, translations, screws;
              bool all = false, noPanel = false, json = false;
              std::string motions, units = "m", size, modulus, shear, pick, out, panel;
              int extra = 0;
              RenderOptions ro;
            };
            auto o = std::make_shared<Options>();
            cli.add_option("--rotation", o->rotations, "desired rotation 'axis=X,Y,Z;point=X,Y,Z' (repeatable)");
            cli.add_option("--translation", o->translations, "desired translation along X,Y,Z (repeatable)");
            cli.add_option("--screw", o->screws, "desired screw 'axis=X,Y,Z;point=X,Y,Z;pitch=P' (pitch in length per rad; repeatable)");
            cli.add_flag("--all", o->all, "all six motions: rotations about and translations along x, y and z");
            cli.add_option("--motions", o->motions, "a YAML file of desired motions instead (see docs/synthesis.md)");
            cli.add_option("--units", o->units, "length unit of the command-line motions and of the written scene (default m)");
            cli.add_option("--design-size", o->size, "leg length before tuning (default: twice the AFS's distance from the origin, else 50 mm)");
            cli.add_option("--extra", o->extra, "constraints beyond m, for redundant actuation (default 0)");
            cli.add_option("--E", o->modulus, "Young's modulus of the wires (default 68 GPa, as in Sec. 4.1)");
            cli.add_option("--G", o->shear, "shear modulus of the wires (default 25 GPa)");
            cli.add_option("--pick", o->pick, "write this viable PFS type instead of the top-ranked one");
            cli.add_option("-o,--output", o->out, "write the chosen system as a scene file (YAML)");
            cli.add_option("--panel", o->panel, "Fig. 6-style panel PNG (default: beside the scene, SCENE-panel.png)");
            cli.add_flag("--no-panel", o->noPanel, "do not render the panel");
            cli.add_flag("--json", o->json, "print JSON");
            addRenderOptions(cli, o->ro);
            addRendererOption(cli, o->ro);
            return [o, &cli]() {
              SynthesisRequest req;
              const bool onCommandLine = !o->rotations.empty() || !o->translations.empty() || !o->screws.empty() || o->all;
              if (!o->motions.empty()) {
                if (onCommandLine) throw std::invalid_argument("give the desired motions either on the command line or with --motions, not both");
                req = loadMotionsFile(o->motions);
              } else {
                req.units = UnitSystem::make(o->units, "N");
                if (o->all) req.motions = allSixMotions(req.units);
                for (const std::string& t : o->rotations) req.motions.push_back(parseRotationOption(t, req.units));
                for (const std::string& t : o->screws) req.motions.push_back(parseScrewOption(t, req.units));
                for (const std::string& t : o->translations) req.motions.push_back(parseTranslationOption(t, req.units));
              }
              if (!o->size.empty()) {
                req.options.size = parseQuantity(o->size, Dimension::Length, req.units);
                if (!(req.options.size > 0.0)) throw std::invalid_argument("--design-size must be positive");
                req.sizeGiven = true;
              }
              const UnitSystem si = UnitSystem::make("m", "N");
              if (!o->modulus.empty()) req.options.youngsModulus = parseQuantity(o->modulus, Dimension::Pressure, si);
              if (!o->shear.empty()) req.options.shearModulus = parseQuantity(o->shear, Dimension::Pressure, si);
              if (cli.count("--extra")) {
                if (o->extra < 0 || o->extra > 6) throw std::invalid_argument("--extra must be between 0 and 6");
                req.options.extraConstraints = o->extra;
              }
              finishRequest(req);
              std::vector<fact::Twist> desired;
              for (const DesiredMotion& m : req.motions) desired.push_back(m.twist);
              const fact::Synthesis syn = fact::synthesize(desired, req.options);
              const fact::SynthesisCandidate* chosen = syn.best();
              if (!o->pick.empty()) {
                chosen = nullptr;
                std::string names;
                for (const auto& c : syn.candidates) {
                  if (c.pfsName == o->pick) chosen = &c;
                  names += (names.empty() ? "" : ", ") + c.pfsName;
                }
                if (!chosen) throw std::invalid_argument("--pick: no candidate named '" + o->pick + "' (candidates: " + names + ")");
                if (!chosen->viable()) {
                  const Json r = synthesisJson(syn, req, nullptr);
                  printReport(r, o->json, o->json ? "" : synthesisText(r));
                  std::cerr << "factstudio: --pick " << o->pick << ": that candidate is " << fact::statusName(chosen->status) << ", so no scene is written\n";
                  return kExitNotReachable;
                }
              }
              const Json report = synthesisJson(syn, req, chosen);
              printReport(report, o->json, o->json ? "" : synthesisText(report));
              if (!chosen) {
                std::cerr << "factstudio: " << syn.impossible << "\n";
                return kExitNotReachable;
              }
              if (o->out.empty()) return 0;
              writeFileAtomically(o->out, synthesizedScene(syn, *chosen, req));
              if (!o->ro.quiet) std::cerr << "wrote " << o->out << "\n";
              if (o->noPanel) return 0;
              // The written scene, read back as any user's would be, draws the panel.
              const Scene scene = loadScene(o->out);
              const fact::Analysis a = fact::analyze(scene.mechanism);
              const std::filesystem::path out(o->out);
              const std::string panelPath = o->panel.empty() ? (out.parent_path() / out.stem()).string() + "-panel.png" : o->panel;
              RenderOptions ro = o->ro;
              if (ro.size.empty()) ro.size = "320x240";
              std::vector<render::Image> images;
              std::vector<std::string> captions;
              for (const auto& [name, caption] : synthesisPanelViews(chosen->dof)) {
                const ViewSpec view = findView(scene, name);
                images.push_back(renderFigure(scene, a, view, settingsFor(view, ro), ro.renderer == "raster", progressPrinter("panel " + name, ro.quiet)));
                captions.push_back(caption);
              }
              render::writePng(panel(images, captions), panelPath);
              if (!ro.quiet) std::cerr << "wrote " << panelPath << "\n";
              return 0;
            };
          }};
}

}  // namespace app::commands
