// factstudio loads: Eq. (16), the load magnitudes (or TCA chamber pressures) that drive a
// desired twist.

#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "app/commands/command.h"
#include "app/commands/table.h"
#include "app/output/report.h"
#include "app/scene/units.h"
#include "fact/analysis.h"

namespace app::commands {

namespace {

// "w1 w2 w3 v1 v2 v3" in rad and the scene's length unit (commas, brackets allowed).
fact::Twist parseTwist(const std::string& text, const UnitSystem& u) {
  std::string t = text;
  for (char& ch : t)
    if (ch == ',' || ch == ';' || ch == '[' || ch == ']') ch = ' ';
  std::istringstream in(t);
  std::vector<double> x;
  std::string item;
  while (in >> item) {
    try {
      std::size_t used = 0;
      x.push_back(std::stod(item, &used));
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw UnitError("--twist: \"" + (item.size() > 40 ? item.substr(0, 40) + "..." : item) + "\" is not a number");
    }
    if (!std::isfinite(x.back())) throw UnitError("--twist: \"" + item + "\" is not a finite number");
    // Far beyond any motion a robot makes, and where the products of the solve overflow.
    if (std::abs(x.back()) > 1e6) throw UnitError("--twist: \"" + item + "\" is out of range (each component at most 1e6 rad or scene lengths)");
  }
  if (x.size() != 6) throw UnitError("--twist: expected six numbers \"w1 w2 w3 v1 v2 v3\" (rad and " + u.length + "), got " + std::to_string(x.size()));
  return fact::Twist(fact::Vec3(x[0], x[1], x[2]), fact::Vec3(x[3], x[4], x[5]) * u.metresPerLength);
}

}  // namespace

Command loadsCommand() {
  return {"loads",
          "Eq. (16): load magnitudes, or TCA chamber pressures, that drive a desired twist",
          {{"factstudio loads scenes/fig3-three-wires.yaml --twist \"0 0 0 0 0 1\"", "the wire forces that translate the stage along z"},
           {"factstudio loads scenes/fig10-tca-robot.yaml --twist \"0 0 0 0 0 0.01\" --pressures", "chamber pressures that lift the stage 0.01 in"}},
          "the twist is not in the AFS, or the chambers cannot reach it",
          [](CLI::App& cli) {
            struct Options {
              SceneArgument scene;
              std::string twist, maxPressure;
              bool pressures = false, json = false, quiet = false;
            };
            auto o = std::make_shared<Options>();
            addSceneArgument(cli, o->scene);
            cli.add_option("--twist", o->twist, "desired twist \"w1 w2 w3 v1 v2 v3\" in rad and the scene's length unit")->required();
            cli.add_flag("--pressures", o->pressures, "solve for TCA chamber pressures (chambers push only) instead of free loads");
            cli.add_option("--max-pressure", o->maxPressure, "largest chamber pressure (default: the top of each calibration), e.g. \"10 psi\"");
            cli.add_flag("--json", o->json, "print JSON");
            cli.add_flag("-q,--quiet", o->quiet, "no progress messages on stderr");
            return [o]() {
              const Scene scene = o->scene.load();
              const fact::Analysis a = fact::analyze(scene.mechanism);
              const fact::Twist desired = parseTwist(o->twist, scene.units);
              if (a.afs.loads.empty()) {
                std::cerr << "factstudio: " << scene.path << ": the scene has no active loads with a defined motion, so no twist can be driven\n";
                for (const auto& is : a.afs.issues) std::cerr << "  " << is.message << "\n";
                return kExitBadInput;
              }
              const bool large = scene.model.model == MotionModel::Large;
              if (o->pressures) {
                std::optional<double> pmax;
                if (!o->maxPressure.empty()) {
                  pmax = parseQuantity(o->maxPressure, Dimension::Pressure, scene.units);
                  if (!(pmax > 0)) throw UnitError("--max-pressure " + o->maxPressure + ": the largest chamber pressure must be positive");
                }
                Json r = pressuresJson(scene, a, desired, pmax);
                if (large) r["large"] = largeLoadsJson(scene, a, desired, true, pmax);
                printReport(r, o->json, o->json ? "" : pressuresText(r) + (large ? largeLoadsText(r["large"]) : ""));
                if (large && !r["large"]["reachable"].get<bool>()) {
                  std::cerr << "factstudio: the desired twist is out of reach of the chamber pressures at large deflection\n";
                  return kExitNotReachable;
                }
                if (!r["reachable"].get<bool>()) {
                  std::cerr << "factstudio: the desired twist is out of reach of the chamber pressures\n";
                  return kExitNotReachable;
                }
                return 0;
              }
              const fact::LoadSolution s = fact::solveLoads(a.afs, desired);
              Json r = loadsJson(scene, a, desired, s);
              if (large) r["large"] = largeLoadsJson(scene, a, desired, false, std::nullopt);
              printReport(r, o->json, o->json ? "" : loadsText(r) + (large ? largeLoadsText(r["large"]) : ""));
              if (large && !r["large"]["reachable"].get<bool>()) {
                std::cerr << "factstudio: the large-deflection model does not reach the desired twist\n";
                return kExitNotReachable;
              }
              if (!s.inSpace) {
                std::cerr << "factstudio: the desired twist is not in the scene's AFS (relative residual " << s.relativeResidual
                          << "); the loads shown give the nearest reachable twist\n";
                return kExitNotReachable;
              }
              return 0;
            };
          }};
}

}  // namespace app::commands
