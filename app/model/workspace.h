#pragma once
// The workspace of a scene's robot: the stage poses over a box of actuation values (chamber
// pressures, wire forces), sampled evenly, each sample solved by the large-deflection model
// warm-started from its neighbour along a path through the box, or by the linear model
// (the large model's tangent at rest: the box's image under a linear map, a zonotope). Per sample: the pose, a
// stage point's position, tilt and twist, and the actuation Jacobian d(pose)/d(actuation)
// whose singular values measure how well the stage is steered there (docs/workspace.md).
//
// The samples are ordered along a Hilbert curve (a grid: a serpentine) and cut into blocks
// of kWorkspaceBlock; each block starts from the robot at rest (or at its operating point)
// and walks its samples in order, so that a block's results are the same whichever thread
// or shard computes it.

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "app/model/motions.h"
#include "app/scene/scene.h"
#include "fact/analysis.h"

namespace app {

/// One axis of the actuation box.
struct WorkspaceAxis {
  enum class Kind {
    Chambers,  ///< a TCA's chambers at pressures `weight` times the value (Pa): alike (1, 1, 1) or one (e_k)
    Pattern,   ///< an actuation entry's pressures `weight` (Pa) scaled by the value (a number)
    Force,     ///< load `load` of a constraint (a wire's axial force), the value in N
  };
  std::string name;  ///< as it is named on the command line and in the output
  Kind kind = Kind::Chambers;
  std::size_t constraint = 0;
  std::array<double, 3> weight{};  ///< Chambers, Pattern: per chamber
  std::size_t load = 0;            ///< Force
  double lo = 0.0, hi = 0.0;       ///< SI (Pa, N) or a number
  Dimension dimension() const { return kind == Kind::Chambers ? Dimension::Pressure : kind == Kind::Force ? Dimension::Force : Dimension::Number; }
};

/// The actuators of a scene that --actuate may name, one line each ("leg1: its three
/// chambers alike, 0 to 9.3 psi"), for `--actuate help` and error messages.
std::vector<std::string> workspaceActuators(const Scene& scene);

/// The axes `--actuate NAME=a:b` asks for (empty: every chamber of every TCA with a
/// calibration, each over its calibration's range, or at an operating point over the
/// pressures around it that the table holds on both sides). NAME is a TCA (its chambers alike), a
/// TCA's chamber (`leg1.chamber2`), an actuation entry with pressures (its pattern scaled
/// by a number), or a constraint whose load an actuation entry drives (a wire's force); a
/// pressure range must lie in the calibration. Throws UnitError naming the option.
std::vector<WorkspaceAxis> workspaceAxes(const Scene& scene, const std::vector<std::string>& actuate);

struct WorkspaceOptions {
  std::vector<WorkspaceAxis> axes;
  std::size_t samples = 0;  ///< > 0: this many samples: the box's corners, then the Kronecker sequence
  /// With `samples`: the first 2^d samples are the box's corners when there are at most half
  /// as many corners as samples (the extremes of a workspace are where the actuators are at
  /// their bounds: the linear model's are exactly those); false: the sequence alone.
  bool corners = true;
  int grid = 0;             ///< > 0: this many levels per axis instead
  fact::Vec3 point = fact::Vec3::Zero();  ///< a stage point at rest (SI)
};

/// One solved sample.
struct WorkspaceSample {
  std::size_t index = 0;            ///< in the sample sequence (or the grid)
  Eigen::VectorXd actuation;        ///< per axis (SI)
  bool converged = false;
  bool warm = false;                ///< reached in one step from the sample before it
  bool limitPoint = false;          ///< a limit point ended its solve: the pose is where the path turned back
  bool stable = true;               ///< the stage's tangent stiffness is positive there
  double residual = 0.0;            ///< scaled equilibrium residual
  fact::RigidTransform pose;        ///< of the stage, from rest
  fact::Vec3 point = fact::Vec3::Zero();  ///< where the chosen point is (SI)
  double tilt = 0.0;   ///< rad: the stage's z axis from the world's
  double twist = 0.0;  ///< rad: the stage's turn about the world z axis (swing-twist)
  /// Singular values of d[L rotation; point]/d(axis values), largest first (L the robot's
  /// length scale), in the scene's length unit per its unit of each axis (in/psi); empty
  /// where not converged.
  Eigen::VectorXd singularValues;
  /// The Jacobian's rank to kSteeredDirection: how many independent directions the
  /// actuators steer the stage in here. Fig. 10's nine chambers steer three (two tilts and a
  /// rise; its twist about the axis is 1e-7 of them at most).
  int rank = 0;
  /// sigma_1 / sigma_rank: how unevenly those directions are steered (1: evenly). Empty
  /// where not converged or nothing moves.
  std::optional<double> condition;
};

inline constexpr std::size_t kWorkspaceBlock = 256;

/// A singular value below this fraction of the largest is a direction steered a million
/// times more weakly than the best: none a designer can use, and not counted in the rank.
inline constexpr double kSteeredDirection = 1e-6;

class Workspace {
 public:
  /// Checks the options (UnitError: no axis, no samples, a grid too large).
  Workspace(const Scene& scene, const fact::Analysis& a, const ModelOptions& model, WorkspaceOptions options);
  ~Workspace();
  std::size_t size() const { return order_.size(); }
  std::size_t blocks() const { return (size() + kWorkspaceBlock - 1) / kWorkspaceBlock; }
  /// The samples of block b, in path order. Independent of the other blocks: blocks may be
  /// solved on several threads at once (each thread with its own Workspace::Solver). A
  /// solver throws UnitError when the robot finds no equilibrium to start from (under its
  /// weight, or at its operating point).
  class Solver;
  std::unique_ptr<Solver> solver() const;
  std::vector<WorkspaceSample> block(Solver& solver, std::size_t b) const;
  /// The samples of block b in the order they are solved.
  std::vector<std::size_t> walk(std::size_t b) const;
  /// Sample i in the unit box.
  Eigen::VectorXd unitPoint(std::size_t i) const;
  /// How many of the samples are the box's corners (the first ones).
  std::size_t corners() const { return corners_; }
  /// Sample i's values per axis (SI).
  Eigen::VectorXd values(std::size_t i) const;
  const WorkspaceOptions& options() const { return options_; }
  double lengthScale() const { return lengthScale_; }
  /// The robot at these axis values (SI), solved alone from the start of every block: the
  /// stage pose and, with the large model, its legs' shapes (for figures).
  struct Pose {
    bool converged = false;
    fact::RigidTransform stage;
    std::vector<fact::LegEquilibrium> legs;  ///< empty for the linear model
  };
  Pose poseAt(const Eigen::VectorXd& values) const;

 private:
  const Scene& scene_;
  const fact::Analysis& analysis_;
  ModelOptions model_;
  WorkspaceOptions options_;
  std::vector<std::size_t> order_;  ///< sample indices along the path
  std::size_t corners_ = 0;
  double lengthScale_ = 1.0;
};

/// The solver state one thread walks blocks with.
class Workspace::Solver {
 public:
  friend class Workspace;
  explicit Solver(const Workspace& w);
  ~Solver();
  WorkspaceSample solve(std::size_t index, bool firstOfBlock);

 private:
  struct Chamber {  ///< one basis direction: a chamber's force, or an axis's load
    std::size_t constraint = 0, load = 0;
  };
  /// The basis coordinates (chamber forces, loads) at these axis values, and their derivative.
  Eigen::VectorXd coordinates(const Eigen::VectorXd& values, Eigen::MatrixXd* perValue) const;
  const Workspace& w_;
  std::unique_ptr<LargeDeflectionModel> model_;
  std::vector<Chamber> directions_;
  std::vector<const fact::PressureCalibration*> calibrations_;  ///< per constraint (null: none)
  std::vector<double> operatingForce_;  ///< per constraint: the TCA's force at its operating pressure
  std::optional<fact::LargeDeflectionSolver> start_;  ///< at the base equilibrium
  fact::ActuationBasis basis_;
  std::unique_ptr<fact::ActuatedRobot> robot_;
  Eigen::Matrix<double, 6, Eigen::Dynamic> linear_;  ///< linear model: the twist per unit of each direction (else empty)
};

}  // namespace app
