// factstudio sweep: a grid or a random design of experiments over scene values.

#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "app/commands/command.h"
#include "app/commands/table.h"
#include "app/output/figures.h"
#include "app/output/render_jobs.h"
#include "app/studies/shards.h"
#include "app/studies/sweep.h"

namespace app::commands {

Command sweepCommand() {
  return {"sweep",
          "run a grid or a random design of experiments over scene values: one row per design (CSV or JSON lines)",
          {{"factstudio sweep scenes/fig3-three-wires.yaml --set 'constraints[*].diameter=0.8:1.2:3' -o diameters.csv",
            "three wire diameters, every leg alike: DOF, FACT types and each motion's twist per design"},
           {"factstudio sweep scenes/fig3-three-wires.yaml --set 'constraints[0].from[0]=20 mm:30 mm' --random 8 --seed 3 --format jsonl",
            "eight random designs, as JSON lines"},
           {"factstudio sweep scenes/fig3-three-wires.yaml --set 'constraints[0].from[0]=15:35:4' -o moved.csv --figures moved --view fig5a-wire1",
            "and a figure of each design, in a gallery (moved/index.html)"},
           {"factstudio sweep scenes/fig10-tca-robot.yaml --set 'constraints[*].chambers.offset=0.09:0.17:3' --workspace 600 -o offsets.csv -q",
            "three chamber offsets compared by what each robot reaches: workspace volume, box, tilt and conditioning per design"},
           {"factstudio sweep scenes/fig3-three-wires.yaml --set 'constraints[*].diameter=0.8:1.2:6' --shard 1/2 -o part-1.csv",
            "the first of two parts of a sweep (for a cluster), for `factstudio merge`"},
           {"factstudio sweep scenes/fig3-three-wires.yaml --set 'constraints[*].diameter=0.8:1.2:6' --shard 2/2 -o part-2.csv", "and the second"}},
          "some designs could not be analysed (their rows say why)",
          [](CLI::App& cli) {
            struct Options {
              SceneArgument scene;
              SweepOptions sweep;
              std::string output, shard, figures, view, size = "320x240";
              WorkspaceRequest workspace;
            };
            auto o = std::make_shared<Options>();
            cli.add_option("scene", o->scene.path, "scene file (YAML); - reads it from standard input")->required();
            cli.add_option("--set", o->scene.sets,
                           "PATH=a:b:n sweeps the value at PATH over n values from a to b (a:b with --random); PATH=VALUE sets it for every design. "
                           "PATH may use [*] and * for every entry, e.g. 'constraints[*].diameter=0.4 in:0.6 in:5' (repeatable)")
                ->required();
            addModelOptions(cli, o->scene.model);
            cli.add_option("--random", o->sweep.random, "this many designs drawn uniformly from the ranges, instead of the grid");
            cli.add_option("--seed", o->sweep.seed, "random designs: the seed (default 1)");
            cli.add_option("--format", o->sweep.format, "csv (default) or jsonl")->check(CLI::IsMember({"csv", "jsonl"}));
            cli.add_option("-o,--output", o->output, "write the rows here (default: standard output)");
            cli.add_option("--shard", o->shard, "K/N: compute the K-th of N equal blocks of designs and write it as a part for `factstudio merge`");
            cli.add_option("--figures", o->figures,
                           "also draw each design into this folder (design-NNNNNN.png, and an index.html when not sharded)");
            cli.add_option("--view", o->view, "--figures: the view to draw (default: the scene's first)");
            cli.add_option("--size", o->size, "--figures: image size WIDTHxHEIGHT (default 320x240)");
            cli.add_option("--workspace", o->workspace.samples,
                           "also each design's workspace from this many samples (docs/workspace.md): its hull and alpha-shape volumes, the "
                           "box it spans, its largest tilt, rank and worst condition");
            cli.add_option("--actuate", o->workspace.actuate, "--workspace: NAME=a:b, as `workspace --actuate` (default: every chamber over its calibration)");
            cli.add_option("--threads", o->sweep.threads, "designs solved at once (default: every core; at most 4 per core)")->check(threadCount());
            cli.add_flag("-q,--quiet", o->sweep.quiet, "no progress on stderr");
            return [o]() {
              const Shard shard = o->shard.empty() ? Shard{} : parseShard(o->shard);
              std::vector<SceneOverride> fixed;
              for (const std::string& s : o->scene.sets)
                if (isRange(parseSceneOverride(s).value)) o->sweep.factors.push_back(parseSweepFactor(s, o->sweep.random > 0));
                else fixed.push_back(parseSceneOverride(s));
              if (!o->workspace.actuate.empty() && o->workspace.samples == 0) throw UnitError("sweep --actuate: give --workspace N, the samples of each design's workspace");
              Study study(o->scene.path, fixed, o->scene.model);
              if (o->workspace.samples > 0) study.setWorkspace(o->workspace);
              const Sweep sweep(study, o->sweep);
              if (!o->figures.empty()) {
                parseSize(o->size);  // a bad size or view fails before anything is written
                if (!o->view.empty()) findView(study.nominal(), o->view);
              }
              const auto [first, last] = shard.range(sweep.size());
              // A run holds its rows in memory until they are written whole.
              constexpr std::size_t kMostPerRun = 5000000;
              if (last - first > kMostPerRun)
                throw UnitError(fmt::format("sweep: this run would hold {} designs, and one run holds at most {}: cut it into parts with --shard K/N", last - first,
                                            kMostPerRun));
              std::size_t failed = 0;
              const std::string rows = sweep.rows(first, last, &failed);
              if (shard.given) {
                const Json run = sweep.describe();
                const PartHeader h{"sweep", shard, digestOf(study.identity() + run.dump() + o->scene.model.model + o->scene.model.activeLegs +
                                                            std::to_string(o->scene.model.segments) + o->scene.model.pastLimitPoints),
                                   run};
                writeOutput(o->output, partText(h, rows));
              } else {
                writeOutput(o->output, sweep.header() + rows);
              }
              if (!o->figures.empty()) {
                RenderOptions ro;
                ro.size = o->size;
                ro.spp = 4;
                ro.threads = o->sweep.threads;
                ro.quiet = true;
                writeSweepFigures(study, sweep, first, last, o->view, ro, o->figures, !shard.given);
              }
              if (failed > 0) std::cerr << fmt::format("factstudio: sweep: {} of {} designs could not be analysed; their rows say why\n", failed, last - first);
              return failed > 0 ? kExitNotReachable : 0;
            };
          }};
}

}  // namespace app::commands
