// factstudio analyze: the FACT analysis of a scene and every motion it asks for.

#include <iostream>
#include <memory>

#include "app/commands/command.h"
#include "app/commands/table.h"
#include "app/model/motions.h"
#include "app/output/report.h"
#include "app/output/report_csv.h"
#include "fact/analysis.h"

namespace app::commands {

Command analyzeCommand() {
  return {"analyze",
          "FACT analysis of a scene: stiffness, PFS, constraint space, AFS, motions",
          {{"factstudio analyze scenes/fig10-tca-robot.yaml", "the readable report, in the scene's units"},
           {"factstudio analyze scenes/fig10-tca-robot.yaml --json", "the same as one JSON object"},
           {"factstudio analyze scenes/fig10-tca-robot.yaml --csv fig10-tables", "and its tables as CSV files in fig10-tables/, for pandas"},
           {"factstudio analyze scenes/fig10-tca-robot.yaml --set constraints[0].diameter=0.6", "with the first leg thicker, the file unchanged"}},
          "a large-deflection solve stopped short of a motion (--model large)",
          [](CLI::App& cli) {
            struct Options {
              SceneArgument scene;
              std::string csv;
              bool json = false, quiet = false;
            };
            auto o = std::make_shared<Options>();
            addSceneArgument(cli, o->scene);
            cli.add_flag("--json", o->json, "print one JSON object instead of the text report");
            cli.add_option("--csv", o->csv, "also write the tables as CSV files into this folder: constraints, stiffness, freedom_space, afs, motions");
            cli.add_flag("-q,--quiet", o->quiet, "no progress messages on stderr");
            return [o]() {
              const Scene scene = o->scene.load();
              const fact::Analysis a = fact::analyze(scene.mechanism);
              const SceneMotions motions = computeMotions(scene, a);
              const Json r = analysisJson(scene, a, motions);
              if (!o->csv.empty()) writeAnalysisCsv(r, o->csv);
              printReport(r, o->json, o->json ? "" : analysisText(r));
              // A large-deflection solve that stopped short is reported in full, and is a failure.
              for (const std::string& f : motions.failures()) std::cerr << "factstudio: " << scene.path << ": large deflection: " << f << "\n";
              return motions.failures().empty() ? 0 : kExitNotReachable;
            };
          }};
}

}  // namespace app::commands
