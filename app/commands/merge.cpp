// factstudio merge: the parts of a sharded sweep or tolerance study joined into the output
// the whole run writes.

#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>

#include "app/commands/command.h"
#include "app/commands/table.h"
#include "app/output/gallery.h"
#include "app/scene/scene.h"
#include "app/scene/yaml_reader.h"
#include "app/studies/shards.h"
#include "app/studies/study.h"
#include "app/studies/sweep.h"
#include "app/studies/tolerance.h"
#include "render/output_file.h"

namespace app::commands {

namespace {

namespace fs = std::filesystem;

// The folders of a sharded `figures` run into one, and the gallery page of the whole batch.
void mergeFigures(const std::vector<Part>& parts, const std::string& out) {
  std::vector<GallerySection> sections;
  int drawn = 0;
  bool incomplete = false;
  for (const Part& p : parts) {
    if (p.lines.size() != 1) throw UnitError(p.file + ": the part is damaged (expected one line after its header)");
    const Json j = Json::parse(p.lines.front());
    for (const Json& s : j.at("sections")) sections.push_back(sectionFromJson(s));
    drawn += j.at("scenes_drawn").get<int>();
    incomplete = incomplete || j.at("incomplete").get<bool>();
  }
  render::makeOutputFolder(out);
  for (const Part& p : parts) {
    const fs::path dir = fs::path(p.file).parent_path();
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
      const fs::path rel = fs::relative(e.path(), dir), target = fs::path(out) / rel;
      // A part holds only what a figures run wrote: a link or a FIFO there is not read.
      if (e.is_symlink() || (!e.is_directory() && !e.is_regular_file()))
        throw UnitError(e.path().string() + ": not a regular file or folder; a part of a figures run holds only what that run wrote");
      if (e.is_directory()) {
        render::makeOutputFolder(target.string());
        continue;
      }
      if (rel == kFiguresPartFile || rel == "index.html") continue;
      const std::string bytes = detail::readTextFile(e.path().string(), "figure");
      if (fs::exists(target) && detail::readTextFile(target.string(), "figure") == bytes) continue;
      writeFileAtomically(target.string(), bytes);
    }
  }
  const Json& run = parts.front().header.run;
  writeFileAtomically((fs::path(out) / "index.html").string(), figuresPageHtml(sections, drawn, failedScenes(sections), run.at("spp").get<int>(), run.at("viewer").get<bool>()));
  if (incomplete) std::cerr << "factstudio: merge: a large-deflection solve stopped short in one of the parts (its log says where)\n";
}

struct MergeOptions {
  std::vector<std::string> parts;
  std::string output, figures;
  bool quiet = false;
};

int merge(const std::vector<Part>& parts, const MergeOptions& o) {
  const std::string& command = parts.front().header.command;
  if (command == "sweep") {
    if (!o.figures.empty()) throw UnitError("merge --figures: a sweep's parts have no figures");
    const bool csv = parts.front().header.run.at("format") == "csv";
    for (const Part& p : parts)
      checkPartRows(p, p.header.run.at("designs").get<std::size_t>(), [&](const std::string& line) -> std::size_t {
        if (!csv) return Json::parse(line).at("design").get<std::size_t>();
        std::size_t used = 0;
        const unsigned long long i = std::stoull(line.substr(0, line.find(',')), &used);
        if (used != line.find(',')) throw std::invalid_argument("not an index");
        return i;
      });
    writeOutput(o.output, mergeSweep(parts));
    return 0;
  }
  if (command == "figures") {
    if (o.output.empty() || o.output == "-") throw UnitError("merge: the parts of `figures` are folders: give the merged folder with -o DIR");
    mergeFigures(parts, o.output);
    return 0;
  }
  if (command == "workspace") {
    if (!o.figures.empty()) throw UnitError("merge --figures: a workspace's parts have no figures");
    if (o.output.empty() || o.output == "-") throw UnitError("merge: the parts of `workspace` make a folder: give it with -o DIR");
    mergeWorkspace(parts, o.output);
    return 0;
  }
  if (command != "tolerance") throw UnitError(parts.front().file + ":1: a part of '" + command + "', which merge does not know");
  const Json& run = parts.front().header.run;
  for (const Part& p : parts)
    checkPartRows(p, run.at("samples").get<std::size_t>(), [](const std::string& line) { return Json::parse(line).at(0).get<std::size_t>(); });
  std::vector<std::string> lines;
  for (const Part& p : parts) lines.insert(lines.end(), p.lines.begin(), p.lines.end());
  if (lines.size() != run.at("samples").get<std::size_t>())
    throw UnitError(fmt::format("merge: the parts hold {} samples, but the run has {}: a part is damaged or cut short", lines.size(), run.at("samples").get<std::size_t>()));
  const Json report = toleranceReport(run.at("description"), lines);
  const std::string checked = jsonText(report);
  writeOutput(o.output, run.at("format") == "json" ? checked + "\n" : toleranceText(report));
  if (!o.figures.empty()) {
    // The figures need the scene: read again as the run read it.
    std::vector<SceneOverride> sets;
    std::vector<std::string> studied;
    for (const Json& j : run.at("sets")) {
      const std::string s = j.get<std::string>();
      if (s.rfind("#studied ", 0) == 0) studied.push_back(s.substr(9));
      else sets.push_back(parseSceneOverride(s));
    }
    const Json& m = run.at("model_override");
    const Study study(run.at("scene").get<std::string>(), sets, ModelOverride{m.at(0).get<std::string>(), m.at(1).get<std::string>(), m.at(2).get<int>(), m.size() > 3 ? m.at(3).get<std::string>() : ""},
                      studied);
    writeToleranceFigures(report, lines, study, o.figures, o.quiet);
  }
  return toleranceIncomplete(report) ? kExitNotReachable : 0;
}

}  // namespace

Command mergeCommand() {
  return {"merge",
          "join the parts of a sharded sweep, tolerance study, workspace or figures batch (--shard K/N) into the output of the whole run",
          {{"factstudio merge part-2.csv part-1.csv -o six-diameters.csv", "the two parts of sweep's examples, in any order, into the table the whole sweep writes"}},
          "a merged tolerance study has samples that could not be analysed, as the unsharded run would say",
          [](CLI::App& cli) {
            auto o = std::make_shared<MergeOptions>();
            cli.add_option("parts", o->parts, "the part files (for figures, the part folders), in any order, each shard once")->required();
            cli.add_option("-o,--output", o->output, "write the merged output here instead of standard output (figures: the merged folder)");
            cli.add_option("--figures", o->figures, "tolerance studies: also write the figures and gallery into this folder");
            cli.add_flag("-q,--quiet", o->quiet, "no progress on stderr");
            return [o]() {
              // A shard of `figures` is a folder, with its part file inside.
              std::vector<std::string> files;
              for (const std::string& p : o->parts) {
                if (!fs::is_directory(p)) {
                  files.push_back(p);
                  continue;
                }
                const fs::path f = fs::path(p) / kFiguresPartFile;
                if (!fs::exists(f)) throw UnitError(p + ": a folder without " + std::string(kFiguresPartFile) + ", so not the output of `figures --shard K/N`");
                files.push_back(f.string());
              }
              const std::vector<Part> parts = readParts(files);
              try {
                return merge(parts, *o);
              } catch (const Json::exception& e) {
                // A part whose header reads but whose body does not: cut short, or edited.
                throw UnitError("merge: a part is damaged (" + std::string(e.what()) + "); write it again with its --shard");
              }
            };
          }};
}

}  // namespace app::commands
