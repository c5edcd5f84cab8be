#pragma once
// What one design of a study comes to: the scene read with a study's values, analysed, and
// its motions reduced to the numbers a table holds (Table 2's c, v, p and dtheta, and the
// translation of X'Y'Z'), in the scene's units. `sweep`, `tolerance` and `fit` all go
// through here, so they agree with `analyze` to the last digit.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "app/scene/scene.h"
#include "fact/twist.h"

namespace app {

struct MotionOutcome {
  std::string name;
  std::string failure;  ///< why the model gave no motion (a large-deflection solve that stopped short); empty: solved
  fact::Twist twist;    ///< SI: the linear twist, or the large model's three-point twist
  /// SI: the rigid motion exp(screw) takes the stage from where the motion starts to where
  /// it ends (the linear twist itself, or the large model's exact finite screw).
  fact::Twist screw;
  double dtheta = 0.0;  ///< rad
  std::optional<fact::Vec3> c, v;  ///< the axis point (on the report plane, if any) and direction; empty: no rotation
  std::optional<double> p;         ///< pitch (length/rad); empty: no rotation
  fact::Vec3 translation = fact::Vec3::Zero();  ///< of the reference point X'Y'Z'
};

/// A study's request for each design's workspace (`--workspace N`): its samples (the box's
/// corners first, then the Kronecker sequence) over `actuate` (as --actuate takes them;
/// empty: every chamber over its calibration), of the scene's reference point.
struct WorkspaceRequest {
  std::size_t samples = 0;
  std::vector<std::string> actuate;
};

/// A design's workspace, in the scene's units (docs/workspace.md).
struct WorkspaceOutcome {
  double convergedFraction = 0.0;
  double hullVolume = 0.0, alphaVolume = 0.0;
  std::optional<std::array<double, 6>> box;  ///< x, y, z: min then max of each; empty: nothing converged
  double maxTilt = 0.0;                      ///< deg
  int rank = 0;
  std::optional<double> worstCondition;
};

struct DesignOutcome {
  std::string error;  ///< the design cannot be analysed (a leg of zero length...); empty: it was
  int dof = 0;
  std::string pfsType, afsType;
  std::vector<MotionOutcome> motions;  ///< the scene's analytical motions, in file order
  std::optional<WorkspaceOutcome> workspace;  ///< when the study asked for it
  const MotionOutcome* find(const std::string& name) const {
    for (const MotionOutcome& m : motions)
      if (m.name == name) return &m;
    return nullptr;
  }
};

/// The scene analysed under `options`. A design the scene reader or the analysis rejects
/// gets its message in `error`; failures of FACT Studio itself still throw.
/// With `workspace`, its workspace too; an actuator the design lacks is its error.
DesignOutcome evaluateDesign(const Scene& scene, const ModelOptions& options, const WorkspaceRequest* workspace = nullptr);

/// The names of the motions evaluateDesign reports for `scene` (its actuation entries).
std::vector<std::string> analyticalMotionNames(const Scene& scene);

}  // namespace app
