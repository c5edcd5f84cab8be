// factstudio expand: the literal scene that the analysis reads from a parametric one, every
// include merged, parameter and expression evaluated, pattern unrolled and default filled in
// (docs/scene-files.md), so that nothing a scene computes is hidden.

#include <iostream>
#include <memory>

#include "app/commands/command.h"
#include "app/commands/table.h"
#include "app/scene/scene.h"
#include "app/scene/scene_expand.h"
#include "app/scene/scene_paths.h"
#include "app/scene/yaml_reader.h"
#include "render/output_file.h"

namespace app::commands {

namespace {

struct ExpandOptions {
  std::string scene, output;
  std::vector<std::string> sets;
};

int expand(const ExpandOptions& o) {
  const bool stdinScene = o.scene == "-";
  const std::string path = stdinScene ? "<stdin>" : o.scene;
  const std::string text = stdinScene ? detail::readStandardInput("scene") : detail::readTextFile(o.scene, "scene file");
  std::vector<SceneOverride> overrides;
  for (const std::string& s : o.sets) overrides.push_back(parseSceneOverride(s));
  // The whole scene is read first: a scene with an error prints nothing but the error.
  (void)parseScene(sceneTree(text, path), path, overrides);
  const LiteralScene literal = literalScene(sceneTree(text, path), path, overrides, !overrides.empty());
  std::string out = text;
  if (literal.expansion.expanded) {
    out = "# The literal scene FACT Studio reads from " + path + " (factstudio expand).\n";
    if (literal.changedAfterExpansion) {
      // Values set on the expanded scene: the tree the analysis reads, written out again.
      YAML::Emitter e;
      e << literal.tree;
      out += std::string(e.c_str()) + "\n";
    } else {
      out += literal.expansion.text;
    }
  }
  if (o.output.empty()) {
    std::cout << out << std::flush;
    if (!std::cout) throw std::runtime_error("could not write the scene to standard output");
  } else {
    render::writeFileAtomically(o.output, out);
  }
  return 0;
}

}  // namespace

Command expandCommand() {
  return {"expand",
          "print the literal scene a parametric one stands for: parameters, expressions, patterns, defaults and includes written out",
          {{"factstudio expand scenes/parametric/fig10-parametric.yaml", "the three legs of the Fig. 10 robot as the analysis reads them"},
           {"factstudio expand scenes/parametric/fig10-parametric.yaml --set parameters.R=1.6in", "the same with the legs on a circle of radius 1.6 in"}},
          "",
          [](CLI::App& cli) {
            auto o = std::make_shared<ExpandOptions>();
            cli.add_option("scene", o->scene, "scene file (YAML); - reads it from standard input")->required();
            cli.add_option("--set", o->sets, "PATH=VALUE: replace a scene value, e.g. --set parameters.R=1.6in (before the expansion) or --set constraints[1].diameter=0.6 (the expanded scene's second leg) (repeatable)");
            cli.add_option("-o,--output", o->output, "write the literal scene here instead of standard output (mesh paths stay relative to the scene's folder)");
            return [o]() { return expand(*o); };
          }};
}

}  // namespace app::commands
