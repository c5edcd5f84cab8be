// factstudio workspace: what the stage reaches over a box of chamber pressures (or wire
// forces), and how well it is steered there.

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

#include "app/commands/command.h"
#include "app/commands/table.h"
#include "app/model/model_json.h"
#include "app/model/workspace.h"
#include "app/output/render_jobs.h"
#include "app/output/workspace_report.h"
#include "app/studies/shards.h"
#include "fact/analysis.h"
#include "render/output_file.h"

namespace app::commands {

namespace {

fact::Vec3 parsePoint(const std::string& text, const UnitSystem& units) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (;;) {
    const std::size_t c = text.find(',', start);
    parts.push_back(text.substr(start, c == std::string::npos ? std::string::npos : c - start));
    if (c == std::string::npos) break;
    start = c + 1;
  }
  if (parts.size() != 3) throw UnitError(fmt::format("--point '{}': expected X,Y,Z (a stage point at rest, in {} unless a unit is given)", text, units.label(Dimension::Length)));
  fact::Vec3 p;
  for (int k = 0; k < 3; ++k) {
    try {
      p[k] = parseQuantity(parts[static_cast<std::size_t>(k)], Dimension::Length, units);
    } catch (const UnitError& e) {
      throw UnitError(fmt::format("--point '{}': its {} coordinate: {}", text, "xyz"[k], e.what()));
    }
  }
  return p;
}

struct Options {
  SceneArgument scene;
  std::vector<std::string> actuate;
  long long samples = -1;  // -1: not given
  int grid = 0;
  std::string point, shard, output = "workspace", format = "csv";
  double alpha = 0.0;
  int threads = 0;
  bool quiet = false, json = false, noCorners = false, noFigure = false;
  std::string size = "800x600";
};

int run(const Options& o) {
  const Scene scene = o.scene.load();
  const fact::Analysis a = fact::analyze(scene.mechanism);
  WorkspaceOptions wo;
  wo.axes = workspaceAxes(scene, o.actuate);
  if (o.samples >= 0 && o.grid != 0) throw UnitError("workspace: give --samples N or --grid n, not both");
  if (o.grid == 0 && o.samples == 0) throw UnitError("--samples: at least one sample");
  if (o.grid < 0) throw UnitError("--grid: at least 2 levels per axis (its two bounds)");
  if (o.samples < -1) throw UnitError("--samples: at least one sample");
  wo.grid = o.grid;
  wo.corners = !o.noCorners;
  wo.samples = o.grid > 0 ? 0 : (o.samples > 0 ? static_cast<std::size_t>(o.samples) : 4096);
  wo.point = o.point.empty() ? scene.mechanism.referencePoint : parsePoint(o.point, scene.units);
  render::RenderSettings rs;
  if (!o.noFigure) {  // a bad size fails before anything is solved or written
    std::tie(rs.width, rs.height) = parseSize(o.size);
    rs.threads = o.threads;
    rs.validate();
  }
  const Workspace w(scene, a, scene.model, wo);
  w.solver();  // a robot with no equilibrium to start from fails here, before anything is written
  const Json run = workspaceRun(scene, w, scene.model, o.format);
  const std::optional<double> alpha = o.alpha > 0 ? std::optional<double>(o.alpha) : std::nullopt;

  if (!o.shard.empty()) {
    const Shard shard = parseShard(o.shard);
    if (o.output.empty() || o.output == "-" || o.output == "workspace")
      throw UnitError("workspace --shard: give the part's file with -o FILE (merge joins the parts into a workspace folder)");
    const auto [first, last] = shard.range(w.blocks());
    std::string body;
    solveWorkspaceBlocks(w, first, last, o.threads, o.quiet, [&](const std::vector<WorkspaceSample>& rows) {
      for (const WorkspaceSample& s : rows) body += workspaceRow(run, scene.units, s);
    });
    const PartHeader h{"workspace", shard, digestOf(modelJson(scene) + run.dump() + std::to_string(o.alpha)), Json{{"run", run}, {"alpha", o.alpha}}};
    writeOutput(o.output, partText(h, body));
    return 0;
  }

  render::makeOutputFolder(o.output);
  const std::string samplesPath = (std::filesystem::path(o.output) / workspaceSamplesFile(run)).string();
  render::OutputFile samples(samplesPath);
  const auto write = [&](const std::string& text) {
    if (std::fwrite(text.data(), 1, text.size(), samples.stream()) != text.size()) throw UnitError(samplesPath + ": the write failed");
  };
  write(workspaceHeader(run));
  WorkspaceSummary summary(run);
  solveWorkspaceBlocks(w, 0, w.blocks(), o.threads, o.quiet, [&](const std::vector<WorkspaceSample>& rows) {
    for (const WorkspaceSample& s : rows) {
      const std::string row = workspaceRow(run, scene.units, s);
      write(row);
      summary.add(row);
    }
  });
  const Json s = summary.finish(alpha);
  const std::string text = jsonText(s);
  if (!o.noFigure) {
    if (!o.quiet) std::cerr << "factstudio: workspace: drawing the figure\n";
    writeWorkspaceFigure(scene, a, w, summary, s, rs, (std::filesystem::path(o.output) / "workspace.png").string(),
                         (std::filesystem::path(o.output) / "workspace.glb").string());
  }
  samples.commit();
  render::writeFileAtomically((std::filesystem::path(o.output) / "workspace.json").string(), text + "\n");
  printReport(s, o.json,
              o.json ? "" : workspaceSummaryText(s) + fmt::format("  written: {0}/{1}, {0}/workspace.json{2}\n", o.output, workspaceSamplesFile(run), o.noFigure ? "" : fmt::format(", {0}/workspace.png and {0}/workspace.glb", o.output)));
  return 0;
}

}  // namespace

/// The workspace folder from the parts of a sharded run (merge).
void mergeWorkspace(const std::vector<Part>& parts, const std::string& out) {
  const Json& head = parts.front().header.run;
  const Json& run = head.at("run");
  const std::size_t total = run.at("samples").get<std::size_t>();
  std::size_t rows = 0;
  for (const Part& p : parts) rows += p.lines.size();
  if (rows != total) throw UnitError(fmt::format("merge: the parts hold {} samples, but the run has {}: a part is damaged or cut short", rows, total));
  WorkspaceSummary summary(run);
  std::string body = workspaceHeader(run);
  for (const Part& p : parts)
    for (std::size_t k = 0; k < p.lines.size(); ++k) {
      try {
        summary.add(p.lines[k]);
      } catch (const std::exception& e) {
        throw UnitError(fmt::format("{}:{}: not a row of this workspace run ({})", p.file, k + 2, e.what()));
      }
      body += p.lines[k] + "\n";
    }
  const double alpha = head.at("alpha").get<double>();
  const Json s = summary.finish(alpha > 0 ? std::optional<double>(alpha) : std::nullopt);
  render::makeOutputFolder(out);
  render::writeFileAtomically((std::filesystem::path(out) / workspaceSamplesFile(run)).string(), body);
  render::writeFileAtomically((std::filesystem::path(out) / "workspace.json").string(), jsonText(s) + "\n");
}

Command workspaceCommand() {
  return {"workspace",
          "what the stage reaches over a box of chamber pressures or wire forces, and how well it is steered there (samples, hull, alpha shape)",
          {{"factstudio workspace scenes/fig10-tca-robot.yaml --samples 2000 -o fig10-workspace -q",
            "every chamber of the three TCAs over its calibration, 2,000 samples at large deflection: fig10-workspace/samples.csv and workspace.json"},
           {"factstudio workspace scenes/fig10-tca-robot.yaml --actuate leg1=0:9.3psi --actuate leg2.chamber1=0:5psi --grid 9 -o two-axes -q",
            "leg 1's chambers alike and one chamber of leg 2, on a 9 x 9 grid"},
           {"factstudio workspace scenes/fig10-tca-robot.yaml --model linear --samples 4096 --point 0,0,4.88 -o linear-workspace -q",
            "the linear model's workspace of the stage's top centre (a zonotope)"}},
          "",
          [](CLI::App& cli) {
            auto o = std::make_shared<Options>();
            addSceneArgument(cli, o->scene);
            cli.add_option("--actuate", o->actuate,
                           "NAME=a:b sweeps the actuator NAME from a to b: a TCA (its chambers alike), a chamber (leg1.chamber2), an actuation entry with "
                           "pressures (its pattern scaled by a number), or a wire's load (a force). Repeatable; default: every chamber of every TCA with a "
                           "calibration, over the calibration's range");
            cli.add_option("--samples", o->samples,
                           "this many samples (default 4096): the box's corners (when they are at most half of them), then the Kronecker sequence");
            cli.add_flag("--no-corners", o->noCorners, "--samples: the sequence alone, without the box's corners first");
            cli.add_option("--grid", o->grid, "a grid of this many levels per axis instead (the bounds included)");
            cli.add_option("--point", o->point, "X,Y,Z: the stage point (at rest) whose position is reported (default: the scene's reference point)");
            cli.add_option("--alpha", o->alpha, "the alpha shape's alpha: a squared radius in the scene's length unit (default: the smallest that makes one solid)");
            cli.add_option("--format", o->format, "csv (default) or jsonl")->check(CLI::IsMember({"csv", "jsonl"}));
            cli.add_option("-o,--output", o->output, "the output folder (default: workspace); with --shard, the part's file");
            cli.add_option("--shard", o->shard, "K/N: solve the K-th of N equal blocks of the samples and write them as a part for `factstudio merge`");
            cli.add_option("--threads", o->threads, "blocks of samples solved at once (default: every core; at most 4 per core)")->check(threadCount());
            cli.add_flag("--no-figure", o->noFigure, "no figure: workspace.png and workspace.glb are not drawn");
            cli.add_option("--size", o->size, "the figure's size WIDTHxHEIGHT (default 800x600)");
            cli.add_flag("--json", o->json, "print the summary as JSON instead of text");
            cli.add_flag("-q,--quiet", o->quiet, "no progress on stderr");
            return [o]() { return run(*o); };
          }};
}

}  // namespace app::commands
