#pragma once
// The motions a scene asks for, computed in one place: its actuation entries (given loads,
// loads matched to a rotation, chamber pressures, solved pressures or loads), its
// calibrations, and its measured motions. Two models stand behind one interface: the
// linear FACT model (Eq. (10)-(16)) always, and the large-deflection model (every leg a
// geometrically exact rod, fact/large_deflection.h) when asked. Reports, figures,
// animations, the gallery and watch only read the result.
//
// app/model/ computes what the robot does, from a Scene: motions by either model,
// calibrations, operating points, chamber solves, and the scene synthesis writes. It is the
// part that builds on Eigen and header-only libraries alone (docs/api.md).
// May include: fact, app/scene

#include <array>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/scene/scene.h"
#include "fact/analysis.h"
#include "fact/large_deflection.h"

namespace app {

/// One load on one leg as a motion applies it, in SI. `load` is the linear model's load j of
/// the constraint (fact::LoadSpec: a chamber of a TCA, a wire's axial force...).
struct AppliedLoad {
  std::size_t constraint = 0;
  std::optional<std::size_t> load;  ///< j, 0-based; empty: a TCA's three chambers alike (an axial force)
  double magnitude = 0.0;           ///< N, or N m when `moment`
  bool moment = false;              ///< a pure moment (else a force)
  /// Solved chamber loads: the pressure that gives this force (Pa), where the leg has a
  /// calibration; whether the bounded solve held it at a bound (linear model); and, at an
  /// operating point, that pressure (Pa) and the change from the force held there (N).
  std::optional<double> pressure;
  bool atBound = false;
  std::optional<double> operatingPressure;
  double change = 0.0;
};

/// How a motion's loads were chosen and what a solve for them gave.
struct MotionLoads {
  enum class Choice {
    Given,            ///< a magnitude from the scene
    MatchRotation,    ///< the magnitude that rotates the stage by `rotation`
    MatchMotion,      ///< the magnitude that rotates the stage as the measured motion `motion` does
    Pressures,        ///< chamber pressures through the calibration `calibration`
    SolvedLoads,      ///< Eq. (16) loads for the twist `desired`
    SolvedPressures,  ///< chamber pressures for the twist `desired`, each chamber pushing only
  };
  Choice choice = Choice::Given;
  /// The loads applied: one for a given or matched load (one per chamber when a TCA's
  /// chambers act alike in the large model), one per chamber for pressures, one per AFS
  /// column for a solve.
  std::vector<AppliedLoad> loads;
  double rotation = 0.0;               ///< MatchRotation, MatchMotion: rad
  std::string motion;                  ///< MatchMotion
  std::string calibration;             ///< Pressures
  std::array<double, 3> pressures{};   ///< Pressures: Pa
  fact::Twist desired;                 ///< Solved*: SI
  bool reached = false;                ///< Solved*: in the AFS (linear), or reached by the large model
  double relativeResidual = 0.0;       ///< Solved*
  int corrections = 0;                 ///< Solved*, large model: residual corrections made
  std::optional<double> operatingPressure;  ///< SolvedPressures, linear: the pressure every TCA shares at its operating point (Pa)
  /// Large model: how it takes the actuated leg (a rod's internal actuation, or an ideal
  /// actuator's load). Empty for the linear model's loads and for solves.
  std::string legModel;
  bool solved() const { return choice == Choice::SolvedLoads || choice == Choice::SolvedPressures; }
};

/// A motion solved by the large-deflection model.
struct LargeMotion {
  bool converged = false;
  std::string message;     ///< why not, when it did not converge
  double loadReached = 1.0;  ///< fraction of the load at which the kept equilibrium stands
  fact::RobotEquilibrium equilibrium;  ///< stage pose, each leg's centre line and ground reaction
  std::vector<bool> idealActuator;     ///< per leg: modelled as an ideal actuator (else a rod)
  /// Under gravity: the stage's pose sagging under the robot's weight alone, from which
  /// the motion is measured. Empty without gravity.
  std::optional<fact::RigidTransform> sag;
  /// At an operating point: the stage's pose with every chamber at its operating pressure
  /// (and the robot's weight), from which the motion is measured instead.
  std::optional<fact::RigidTransform> operatingPose;
  fact::Twist screw;       ///< exact finite screw from rest, or from the sag or operating pose (exp() of it times that pose is the pose)
  /// The pose the motion is measured from (identity: rest).
  fact::RigidTransform base() const { return operatingPose ? *operatingPose : sag ? *sag : fact::RigidTransform(); }
  fact::StagePoints points;  ///< stage points (at rest) for the paper's three-point script...
  fact::Twist threePoint;    ///< ...and the twist it gives for the solved pose
  int iterations = 0, loadSteps = 0;
  double residual = 0.0;
  /// The equilibrium's stability: the lowest eigenvalue of the stage's tangent stiffness, in
  /// the robot's force and length scales (fact::RobotSolveReport::lowestStiffness).
  bool stable = false;
  double lowestStiffness = 0.0;
  std::optional<double> limitPoint;  ///< fraction of the load where a limit point ended the solve
  std::optional<MotionLoads> loads;  ///< the large model's loads (a matched load differs from the linear model's)
};

/// One motion of the scene: the linear model's (or a measurement's) twist, and beside it
/// the large-deflection solution when that model was asked for.
struct Motion {
  std::string name;
  std::string source;  ///< "analytical", "measured (small-motion twist)", "measured (exact finite screw)"
  fact::Twist twist;   ///< SI
  std::optional<MotionLoads> loads;  ///< analytical motions: which loads, how chosen (empty: a measured motion)
  std::optional<LargeMotion> large;
  std::string measured;  ///< the measured motion this one is compared with (empty: none)
  /// A solved motion the legs cannot make: `twist` is the nearest they can, this many
  /// degrees from the one asked for (the angle between the two, lengths scaled). Empty:
  /// reached, or not a solve.
  std::optional<double> missedByDegrees;
};

struct SceneMotions {
  ModelOptions options;
  std::vector<Motion> motions;
  const Motion* find(const std::string& name) const;
  /// The large-deflection motions that did not converge, as "name: message" lines.
  std::vector<std::string> failures() const;
};

/// Every motion of the scene under `options`. Throws SceneError for an entry the models
/// cannot honour (a load with no defined motion, a pressure outside its calibration...).
SceneMotions computeMotions(const Scene& scene, const fact::Analysis& a, const ModelOptions& options);
/// The same with the scene's own model choice.
inline SceneMotions computeMotions(const Scene& scene, const fact::Analysis& a) { return computeMotions(scene, a, scene.model); }

/// The stage twist per unit axial force of constraint `i` (all chambers alike for a TCA
/// with chambers) in the linear model, or nothing when its load has no defined motion.
std::optional<fact::Twist> axialTwistPerForce(const Scene& scene, const fact::Analysis& a, std::size_t i);

/// The calibration named `name` for the linear model: matched points take the force whose
/// Eq. (10) rotation is the one asked for, on the first TCA that uses the calibration.
/// Throws SceneError with the calibration's line for a table that is not monotonic.
fact::PressureCalibration resolveCalibration(const Scene& scene, const fact::Analysis& a, const std::string& name);

/// The force one chamber can carry under `cal`: from the table's lowest pressure (0 for a
/// table that starts at 0) up to its force at `maxPressure` (default: the top of the table).
std::pair<double, double> chamberForceRange(const fact::PressureCalibration& cal, std::optional<double> maxPressure = std::nullopt);

/// Chamber pressures for a desired twist, bounded: each chamber pushes between 0 and its
/// force at `maxPressure` (default: the top of its calibration). `loads` lists, per AFS
/// column, the load with its force and (for chambers) pressure.
struct ChamberSolve {
  fact::BoundedLoadSolution solution;
  std::vector<AppliedLoad> loads;
};
ChamberSolve solveChambers(const Scene& scene, const fact::Analysis& a, const fact::Twist& desired, std::optional<double> maxPressure);

/// The scene's robot in the large-deflection model, with its calibrations resolved for
/// that model. Solves start from rest unless `warm` (then each continues from the last
/// equilibrium with the same legs actuated: a sweep).
class LargeDeflectionModel {
 public:
  LargeDeflectionModel(const Scene& scene, const fact::Analysis& a, const ModelOptions& options);
  ~LargeDeflectionModel();

  /// One load of one constraint (the linear model's load j) with its magnitude (SI).
  struct Term {
    std::size_t constraint = 0, load = 0;
    double magnitude = 0.0;
  };

  LargeMotion solve(const std::vector<Term>& terms, bool warm = false);
  /// The magnitude s for which `unit` scaled by s rotates the stage by `dtheta` (the
  /// paper's way of choosing a load), from the linear model's `guess`.
  LargeMotion matchRotation(const std::vector<Term>& unit, double dtheta, double guess, double& magnitude);

  /// Loads for a desired twist on this model, each AFS column's load within [lo, hi]: the
  /// bounded Eq. (16) on this model's own twists per unit load at rest (a rod leg keeps its
  /// stiffness: K_TW^-1 W), then corrected by the large-deflection residual until the
  /// solved finite screw is the desired twist, or the bounds or a failed solve stop it.
  struct TwistSolve {
    std::vector<Term> terms;  ///< one per AFS column
    LargeMotion motion;
    double relativeResidual = 0.0;  ///< |desired - solved screw| / |desired| (scaled)
    bool reachable = false;
    int corrections = 0;
  };
  TwistSolve solveForTwist(const fact::Twist& desired, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi);

  /// Whether the actuated leg `i` is an elastic rod (true) or an ideal actuator.
  bool legIsRod(std::size_t i) const;
  /// The chamber loads of TCA `i` at these chamber pressures, through its calibration as this
  /// model reads it (rod legs: the chambers' blocked force; ideal actuators: the linear force),
  /// as changes from its operating point when it has one.
  std::vector<Term> chamberTerms(std::size_t i, const std::array<double, 3>& pressures);
  /// The calibration of TCA `i` as this model reads it.
  const fact::PressureCalibration& calibrationFor(std::size_t i);
  /// What the model is, for reports.
  static std::string describe(const ModelOptions& options);

  /// The robot with the legs of `units` driven, at the equilibrium every solve starts from
  /// (its weight and its operating point, where it has them; else rest), and the actuation
  /// basis whose direction k is `units[k]` (a workspace's coordinates). `converged` false:
  /// that equilibrium was not found, and `message` says why.
  struct Start {
    fact::LargeDeflectionSolver solver;
    fact::ActuationBasis basis;
    bool converged = true;
    std::string message;
  };
  Start startFor(const std::vector<Term>& units);

 private:
  struct Solvers;
  /// The legs these terms drive, as this model takes them, and the solver for that set.
  struct Setup {
    std::vector<bool> idealActuator;
    fact::RobotRods rods;
    fact::LargeDeflectionSolver* solver = nullptr;
  };
  Setup setupFor(const std::vector<Term>& terms);
  /// Every chamber at its operating pressure (empty: no operating point).
  std::vector<Term> operatingTerms();
  /// What every solve starts from: the weight and the operating point, when there are.
  std::optional<fact::RobotLoading> baseLoading(const fact::RobotRods& rods);
  fact::RobotLoading loadingOf(const std::vector<Term>& terms, const fact::RobotRods& rods) const;
  const Scene& scene_;
  const fact::Analysis& analysis_;
  ModelOptions options_;
  fact::RobotRods rods_;
  std::unique_ptr<Solvers> solvers_;
  std::map<std::string, fact::PressureCalibration> calibrations_;
};

}  // namespace app
