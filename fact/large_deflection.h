#pragma once
// Large deflection of a parallel robot: every leg a geometrically exact rod (fact/rod.h),
// clamped to the ground and rigidly attached to a rigid stage, solved together for static
// equilibrium. It is the exact counterpart of the linear model of Sec. 2-3: at small loads
// the stage twist tends to K_TW^-1 W (Eq. (9)) for loads carried by the rods, and to
// Eq. (10)'s (K_TW - K_(i))^-1 W for a leg modelled as an ideal actuator.
//
// Unknowns: the stage pose and, for each rod, the force and moment it exerts on its ground
// clamp (shooting). Residuals: each rod's tip must meet its attachment on the stage in
// position and orientation, and the stage must be in equilibrium under the rods' tip
// wrenches and the loads on it. Newton's method with an exact Jacobian (automatic
// differentiation of the rod integration, closed forms for the stage), a backtracking line
// search, and continuation in the load from the current equilibrium (from rest, the first
// Newton step is the linear FACT solve), halving the step where Newton fails.

#include <optional>
#include <string>
#include <vector>

#include "fact/rigid_transform.h"
#include "fact/rod.h"

namespace fact {

/// How the legs are modelled. Every leg is a rod; a leg that is an ideal actuator (Eq.
/// (10)'s idealisation of an active constraint) is drawn as a rod bent to meet the stage
/// but adds nothing to the stage's equilibrium: its load alone acts there.
struct RobotRods {
  std::vector<Rod> rods;               ///< one per leg
  std::vector<bool> idealActuator;     ///< per leg; default false
  double lengthScale = 1.0;            ///< sizes position residuals (m)
  double forceScale = 1.0;             ///< sizes force residuals (N); moments use forceScale * lengthScale
};

/// The loads on the robot. Linear in its parts, so continuation moves along a straight
/// path between two loadings.
struct RobotLoading {
  std::vector<RodActuation> actuation;  ///< per leg: internal actuation (chambers, axial drive)
  std::vector<Vec3> weightPerLength;    ///< per leg: distributed dead load (N/m); may be empty
  /// A wrench on the stage given at rest about the world origin, carried with the stage
  /// (a follower load: a leg pushing along its own axis at the stage end).
  Wrench follower;
  Vec3 deadForce = Vec3::Zero();  ///< a dead force (stage weight) ...
  Vec3 deadPoint = Vec3::Zero();  ///< ... through this stage point (at rest)

  static RobotLoading none(std::size_t legs);
  /// (1 - t) a + t b, for continuation.
  static RobotLoading between(const RobotLoading& a, const RobotLoading& b, double t);
};

struct RobotSolverOptions {
  int maxNewtonIterations = 30;
  double tolerance = 1e-12;        ///< on the scaled residual (infinity norm)
  double minLoadStep = 1.0 / 4096;  ///< continuation gives up below this fraction of the step asked for
};

/// One solved leg.
struct LegEquilibrium {
  std::vector<RodNode> nodes;  ///< centre line and frames from ground to stage
  /// The wrench the ground exerts on the leg, about the world origin. Empty for an ideal
  /// actuator leg, whose load the stage equilibrium does not see through the rod.
  std::optional<Wrench> groundReaction;
  /// False when an ideal actuator leg's shape could not be solved: `nodes` is then the
  /// straight line from its base to its attachment.
  bool shapeSolved = true;
};

struct RobotEquilibrium {
  RigidTransform stage;            ///< rest -> solved pose
  std::vector<Vec3> baseForce, baseMoment;  ///< per leg: what the rod exerts on its clamp (about its base)
  std::vector<LegEquilibrium> legs;
};

struct RobotSolveReport {
  bool converged = false;
  /// Fraction of the asked change in load that was reached (1 when converged).
  double loadReached = 0.0;
  int iterations = 0;   ///< Newton iterations in all
  int loadSteps = 0;    ///< continuation steps accepted
  double residual = 0.0;  ///< scaled residual at the last accepted equilibrium
  std::string message;  ///< why it stopped, when it did not converge
};

/// Equilibria of one robot under changing loads. Each solve continues from the last
/// equilibrium reached (at first: rest, unloaded), so a sweep is warm-started step by step.
class LargeDeflectionSolver {
 public:
  explicit LargeDeflectionSolver(RobotRods robot, RobotSolverOptions options = {});

  /// Moves to the equilibrium under `target`. On failure the solver stays at the last
  /// equilibrium it reached on the way, which equilibrium() returns.
  RobotSolveReport solve(const RobotLoading& target);

  const RobotEquilibrium& equilibrium() const { return state_; }
  const RobotLoading& loading() const { return loading_; }
  const RobotRods& robot() const { return robot_; }
  /// Back to rest, unloaded.
  void reset();

 private:
  struct Newton {
    bool converged = false;
    bool singular = false;  ///< the equilibrium equations have no unique solution here
    int iterations = 0;
    double residual = 0.0;
  };
  Newton newton(const RobotLoading& load);
  void finishLegs();

  RobotRods robot_;
  RobotSolverOptions options_;
  RobotEquilibrium state_;
  RobotLoading loading_;
};

}  // namespace fact

namespace fact {

struct Mechanism;

/// Every constraint of `m` as a rod (its section, clamped at its ground end), with length
/// and force scales from the mechanism. No leg is an ideal actuator until marked so.
RobotRods robotRods(const Mechanism& m, int segments = 24);

/// Adds load j of constraint i with magnitude f (the linear model's Eq. (11)/(15) load) to
/// `loading`. A leg that is a rod carries an axial force, a force parallel to its axis
/// (a chamber) or a moment as internal actuation, which lengthens or bends the rod itself;
/// any other load, and every load of an ideal actuator leg, is a follower wrench on the
/// stage at the leg's attachment.
void addLoad(RobotLoading& loading, const Mechanism& m, const RobotRods& rods, std::size_t i, std::size_t j, double f);

/// The weight of the legs and the stage under the mechanism's gravity (none when it is zero).
RobotLoading gravityLoading(const Mechanism& m);

/// `a + b`, part by part. At most one of them may carry a dead force (or both through the
/// same point).
RobotLoading sumOf(const RobotLoading& a, const RobotLoading& b);

/// `unit` scaled by `s` (every part of a loading is linear in its magnitude).
RobotLoading scaledLoading(const RobotLoading& unit, double s);

/// The paper picked each load so that the stage's rotation matched the FEA's (Sec. 6);
/// this does the same on the large-deflection model: the magnitude s for which `unit * s`
/// rotates the stage by `dtheta` rad, by secant steps from `guess` (the linear model's
/// answer), each solve continuing from the last. The solver is left at that equilibrium.
struct RotationMatch {
  bool converged = false;
  double magnitude = 0.0;
  RobotSolveReport report;  ///< of the last solve (iterations summed over all)
  std::string message;
};
/// `base` (e.g. the robot's weight) acts throughout, and the rotation is measured from the
/// pose `from` (where `base` alone leaves the stage).
RotationMatch matchRotation(LargeDeflectionSolver& solver, const RobotLoading& unit, double dtheta, double guess, const RobotLoading* base = nullptr,
                            const RigidTransform& from = RigidTransform());

}  // namespace fact
