// factstudio tolerance: Monte Carlo over stated fabrication tolerances.

#include <memory>

#include "app/commands/command.h"
#include "app/commands/table.h"
#include "app/studies/shards.h"
#include "app/studies/tolerance.h"

namespace app::commands {

Command toleranceCommand() {
  return {"tolerance",
          "Monte Carlo over fabrication tolerances: the spread of each motion's twist axis, first-order sensitivities, what matters most",
          {{"factstudio tolerance scenes/fig10-tca-robot.yaml --model linear --tolerance 'constraints[*].from=±0.02 in' --tolerance 'materials.*.E=±5%' "
            "--samples 200",
            "how far leg placement and the modulus move the Fig. 10 robot's twist axes"},
           {"factstudio tolerance scenes/fig10-tca-robot.yaml --model linear --tolerance 'constraints[*].diameter=±2%' --samples 100 --figures tolerance-fig10",
            "with histograms and the sampled axes drawn as a family, in a gallery"},
           {"factstudio tolerance scenes/fig10-tca-robot.yaml --model linear --tolerance 'constraints[*].diameter=±2%' --samples 100 --shard 1/2 -o part-1.jsonl",
            "the first of two parts of a study, for `factstudio merge`"}},
          "some samples could not be analysed (the report counts them and quotes the first reason)",
          [](CLI::App& cli) {
            struct Options {
              SceneArgument scene;
              std::vector<std::string> tolerances;
              ToleranceOptions tolerance;
              std::string output, shard, figures;
              bool json = false;
              WorkspaceRequest workspace;
            };
            auto o = std::make_shared<Options>();
            addSceneArgument(cli, o->scene);
            cli.add_option("--tolerance", o->tolerances,
                           "PATH=±X: the value at PATH is off by up to X (in its unit, X with a unit such as ±0.02 in, or ±X%); PATH may use [*] and *, "
                           "e.g. 'constraints[*].from=±0.02 in', 'materials.*.E=±5%', 'calibrations.*.scale=±10%' (repeatable)")
                ->required();
            cli.add_option("--samples", o->tolerance.samples, "Monte Carlo samples (default 1000)");
            cli.add_option("--seed", o->tolerance.seed, "the seed (default 1); the same seed gives the same output");
            cli.add_option("--distribution", o->tolerance.distribution, "uniform on [-X, X] (default), or normal with X = 3 sigma")
                ->check(CLI::IsMember({"uniform", "normal"}));
            cli.add_flag("--json", o->json, "print the report as one JSON object");
            cli.add_option("-o,--output", o->output, "write the report (or, with --shard, the part) here instead of standard output");
            cli.add_option("--figures", o->figures, "also write histograms, the sampled axes and an index.html gallery into this folder");
            cli.add_option("--shard", o->shard, "K/N: compute the K-th of N equal blocks of samples and write it as a part for `factstudio merge`");
            cli.add_option("--workspace", o->workspace.samples,
                           "also each sample's workspace from this many samples of its actuation box (docs/workspace.md): the spread of its "
                           "volumes, largest tilt and worst condition");
            cli.add_option("--actuate", o->workspace.actuate, "--workspace: NAME=a:b, as `workspace --actuate` (default: every chamber over its calibration)");
            cli.add_option("--threads", o->tolerance.threads, "samples solved at once (default: every core; at most 4 per core)")->check(threadCount());
            cli.add_flag("-q,--quiet", o->tolerance.quiet, "no progress on stderr");
            return [o]() {
              const Shard shard = o->shard.empty() ? Shard{} : parseShard(o->shard);
              if (shard.given && !o->figures.empty()) throw UnitError("--figures is drawn from the whole study: give it to `factstudio merge` instead");
              std::vector<std::string> studied;
              for (const std::string& t : o->tolerances) {
                o->tolerance.specs.push_back(parseTolerance(t));
                studied.push_back(o->tolerance.specs.back().pattern);
              }
              std::vector<SceneOverride> fixed;
              for (const std::string& s : o->scene.sets) fixed.push_back(parseSceneOverride(s));
              if (!o->workspace.actuate.empty() && o->workspace.samples == 0)
                throw UnitError("tolerance --actuate: give --workspace N, the samples of each design's workspace");
              Study study(o->scene.path, fixed, o->scene.model, studied);
              if (o->workspace.samples > 0) study.setWorkspace(o->workspace);
              const ToleranceStudy tolerance(study, o->tolerance);
              const auto [first, last] = shard.range(o->tolerance.samples);
              // Shard 1 carries the nominal design and the sensitivities; the others only samples.
              Json run = shard.k == 1 ? tolerance.runDescription() : Json();
              const std::vector<std::string> lines = tolerance.sampleLines(first, last);
              if (shard.given) {
                Json spec = Json::array();
                for (const std::string& t : o->tolerances) spec.push_back(t);
                const std::string digest = digestOf(study.identity() + spec.dump() + std::to_string(o->tolerance.samples) + "/" + std::to_string(o->tolerance.seed) + "/" +
                                                    o->tolerance.distribution + "/" + (o->json ? "json/" : "text/") + o->scene.model.model + o->scene.model.activeLegs +
                                                    std::to_string(o->scene.model.segments) + o->scene.model.pastLimitPoints + "/workspace " +
                                                    std::to_string(o->workspace.samples) + Json(o->workspace.actuate).dump());
                Json sets = Json::array();
                for (const std::string& s : o->scene.sets) sets.push_back(s);
                for (const std::string& p : studied) sets.push_back("#studied " + p);
                const Json header{{"scene", study.path()},
                                  {"sets", sets},
                                  {"model_override", Json::array({o->scene.model.model, o->scene.model.activeLegs, o->scene.model.segments, o->scene.model.pastLimitPoints})},
                                  {"format", o->json ? "json" : "text"},
                                  {"samples", o->tolerance.samples},
                                  {"description", run}};
                std::string body;
                for (const std::string& l : lines) body += l + "\n";
                writeOutput(o->output, partText({"tolerance", shard, digest, header}, body));
                return 0;
              }
              const Json report = toleranceReport(run, lines);
              const std::string checked = jsonText(report);
              writeOutput(o->output, o->json ? checked + "\n" : toleranceText(report));
              if (!o->figures.empty()) writeToleranceFigures(report, lines, study, o->figures, o->tolerance.quiet);
              return toleranceIncomplete(report) ? kExitNotReachable : 0;
            };
          }};
}

}  // namespace app::commands
