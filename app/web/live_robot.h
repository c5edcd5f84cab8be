#pragma once
// The robot under the hand: every chamber and wire actuator at a value a slider sets, the
// stage solved again on each change, warm-started from the last equilibrium, by the same
// model code the command line's solves use (app/model/motions.h). The browser's Actuation
// panel runs it compiled to WebAssembly (live_module.cpp); native tests run it as it is.
// Requests and results are JSON in the scene's own units, as `analyze --json` reports them;
// poses and centre lines, which only a drawing reads, are in metres (the glTF's unit).
// May include: fact, geometry, app/scene, app/model

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/model/motions.h"
#include "app/scene/scene.h"
#include "fact/analysis.h"

namespace app {

/// One slider: a TCA chamber's pressure, or a wire actuator's force.
struct LiveActuator {
  std::string name;             ///< "leg1.chamber2", "wire1"
  std::size_t constraint = 0;
  std::optional<std::size_t> chamber;  ///< 0-based; empty: a wire actuator's axial force
  double lo = 0.0, hi = 0.0;    ///< SI (Pa, N)
  double start = 0.0;           ///< SI: the operating point (else 0)
};

class LiveRobot {
 public:
  /// Throws SceneError for a scene the models cannot take (as analyze would).
  explicit LiveRobot(Scene scene);
  ~LiveRobot();

  const std::vector<LiveActuator>& actuators() const { return actuators_; }
  /// What the panel shows before any solve: the actuators with their ranges and starts, the
  /// units, the reference point, and the rest geometry of each leg (metres).
  nlohmann::json describe() const;

  /// Solves the robot with actuator k at `values[k]` (SI) on the model asked for. A large
  /// solve that stops at a limit point keeps the last equilibrium it reached (`kept`), says
  /// where the path turned back, and the next solve starts from there.
  nlohmann::json solve(const std::vector<double>& values, MotionModel model);
  /// The same, from a request {"values": [...] (scene units), "model": "large" | "linear"}.
  /// Throws UnitError naming the field for a request that is not one.
  nlohmann::json solve(const nlohmann::json& request);

 private:
  struct Setting {
    std::vector<std::pair<std::size_t, std::array<double, 3>>> tcas;  ///< constraint, chamber pressures (Pa)
    std::vector<std::pair<std::size_t, double>> wires;                ///< constraint, axial force (N)
  };
  Setting settingOf(const std::vector<double>& values, bool movedOnly) const;
  std::vector<LargeDeflectionModel::Term> termsAt(const std::vector<double>& values);
  nlohmann::json largeSolve(const std::vector<double>& values);
  nlohmann::json linearSolve(const std::vector<double>& values);

  Scene scene_;
  fact::Analysis analysis_;
  std::vector<LiveActuator> actuators_;
  std::unique_ptr<LargeDeflectionModel> large_;
  std::optional<nlohmann::json> lastLarge_;  ///< the last converged large result
};

}  // namespace app
