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

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "fact/arrowhead.h"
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
  double minLoadStep = 1.0 / 4096;  ///< load control hands over to arc length below this fraction of the step asked for
  /// The most one load step may move the stage: radians, and lengths of the robot's size.
  double maxStepMotion = 0.5;
  /// The most one load step may change a rod's base force and moment, in the robot's force
  /// scale (EI / l^2) and F L: the steps that trace the path from rest, so that it is the
  /// path that is followed and not an equilibrium of another branch that a long step from
  /// rest lands on with the same Newton convergence (the shallow arch's far branch).
  double maxStepWrench = 10.0;
  /// The most the path's tangent may turn in one load step (rad): a path that bends more
  /// is followed in shorter steps, and a step that lands on another branch (whose tangent
  /// points elsewhere) is taken again shorter.
  double maxTangentTurn = 0.2;
  /// Past a limit point, follow the equilibrium path by arc length to the asked load on the
  /// far branch (the snap-through); otherwise stop at the limit point and report it.
  bool followSnapThrough = false;
  int maxArcSteps = 4000;  ///< arc-length steps before it gives up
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
  /// The load (fraction of the step asked for) of the limit point that ended load control,
  /// when one was found by arc length; negative when none.
  double limitPoint = -1.0;
  bool snappedThrough = false;  ///< followSnapThrough: the equilibrium is on the far branch
  /// The lowest eigenvalue of the stage's tangent stiffness at the equilibrium kept, in units
  /// of the robot's force and length scales (F L, translations in L); negative: unstable.
  double lowestStiffness = 0.0;
  bool stable = false;  ///< lowestStiffness > 0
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
  friend class ActuatedRobot;
  struct System;  // unknowns, residuals and their scales (large_deflection.cpp)
  struct Newton {
    bool converged = false;
    bool singular = false;  ///< the equilibrium equations have no unique solution here
    int iterations = 0;
    double residual = 0.0;
    RobotEquilibrium state;  ///< where it ended
    /// When converged: the signs of the Jacobian's blocks there (ArrowheadLu::blockSigns), then
    /// the number of the stage's negative tangent stiffnesses: what changes only at a singular point.
    std::vector<int> blockSigns;
    double lowestStiffness = 0.0;
    std::shared_ptr<const ArrowheadLu> jacobian;  ///< factorized at `state`, when converged
  };
  struct ArcPoint {  // a point of the equilibrium path, with its unit tangent
    bool converged = false;
    RobotEquilibrium state;
    double lambda = 0.0;
    Eigen::VectorXd tangent;
    int iterations = 0;
    std::vector<int> blockSigns;
    double lowestStiffness = 0.0, residual = 0.0;
  };
  struct PathEnd {
    bool reached = false;  ///< the asked load, at `end`
    Newton end;
    double limit = -1.0;   ///< the first limit point's load, when one was passed
    ArcPoint beforeLimit;
    int iterations = 0;
  };
  Newton newton(const System& sys, RobotEquilibrium from, const RobotLoading& load, bool polishing = true) const;
  double lowestStiffness(const Mat6& schurScaled, const System& sys, int* negative = nullptr) const;
  ArcPoint arcStep(const System& sys, const RobotLoading& start, const RobotLoading& target, const ArcPoint& from, double ds) const;
  PathEnd followPath(const System& sys, const RobotLoading& start, const RobotLoading& target, double lambda, const Eigen::VectorXd& dzdl,
                     const std::vector<int>& signs, bool pastFolds) const;
  void finishLegs();

  RobotRods robot_;
  RobotSolverOptions options_;
  RobotEquilibrium state_;
  RobotLoading loading_;
};

/// Actuation as coordinates: the loading `base` + sum_k alpha_k `directions[k]`, each
/// direction one actuator's unit load (a chamber's force, a wire's axial force). A workspace
/// is the set of stage poses over a box of alpha.
struct ActuationBasis {
  RobotLoading base;
  std::vector<RobotLoading> directions;
  RobotLoading at(const Eigen::VectorXd& alpha) const;
};

/// An equilibrium at one actuation, and how the stage moves as the actuation changes there.
struct ActuatedEquilibrium {
  RobotSolveReport report;
  /// Reached by one step from the last equilibrium (the predictor d(unknowns)/d(alpha),
  /// Newton-corrected); else in several such steps, or by continuation in the load (solve()).
  bool warm = false;
  /// Where the kept equilibrium stands: alpha when converged, else the way there that
  /// continuation reached (a limit point ended it).
  Eigen::VectorXd alphaReached;
  /// d(pose)/d(alpha) at the kept equilibrium: column k is the stage's motion per unit
  /// alpha_k, [rotation; translation] in world axes (R <- exp(dphi) R, t <- t + dt), from the
  /// implicit function theorem on the equilibrium equations: -J^-1 dR/dalpha_k. Empty
  /// where the Jacobian is singular.
  Eigen::Matrix<double, 6, Eigen::Dynamic> poseSensitivity;
};

/// A robot moved through its actuation space, each equilibrium warm-started from the last:
/// the tangent predictor (the exact derivative of every unknown with respect to alpha, a
/// by-product of the Newton solve's factorised Jacobian) takes it to the next actuation,
/// and Newton corrects. The step is kept only under solve()'s checks that it stayed on the
/// branch it started on (Newton converged, no block of the Jacobian changed sign, the
/// corrector ended near the predictor, the tangent turned little); a step that fails them
/// is taken by solve()'s continuation instead, which finds and reports limit points; where
/// it meets one, the sample is solved from alpha = 0 along the straight line to it, as a
/// motion is, so that a sample does not depend on the way the walk came to it unless that
/// path too turns back. Leg shapes are integrated only when asked for (equilibrium()).
class ActuatedRobot {
 public:
  /// `solver` stands at an equilibrium of `basis.base` (alpha = 0).
  ActuatedRobot(LargeDeflectionSolver solver, ActuationBasis basis);
  ActuatedEquilibrium solve(const Eigen::VectorXd& alpha);
  /// The current equilibrium, with its legs' shapes.
  const RobotEquilibrium& equilibrium();
  /// The current stage pose.
  const RigidTransform& stage() const { return solver_.state_.stage; }
  const ActuationBasis& basis() const { return basis_; }

 private:
  /// d(scaled unknowns)/d(alpha) at the solver's state, from its factorised Jacobian.
  Eigen::MatrixXd unknownsPerAlpha(const LargeDeflectionSolver::System& sys, const ArrowheadLu& lu) const;
  bool step(const LargeDeflectionSolver::System& sys, const Eigen::VectorXd& alpha, LargeDeflectionSolver::Newton& kept);
  /// Newton-chord corrector from a predicted state (large_deflection.cpp).
  LargeDeflectionSolver::Newton correct(const LargeDeflectionSolver::System& sys, RobotEquilibrium s, const RobotLoading& load) const;
  /// The converged Newton solve at the current state, for its Jacobian.
  bool refresh(const LargeDeflectionSolver::System& sys);
  Eigen::Matrix<double, 6, Eigen::Dynamic> poseOf(const LargeDeflectionSolver::System& sys) const;

  LargeDeflectionSolver solver_;
  LargeDeflectionSolver start_;  ///< at alpha = 0, where a sample past a limit point is solved from
  ActuationBasis basis_;
  Eigen::VectorXd alpha_;  ///< where the solver stands
  Eigen::MatrixXd dzda_;   ///< at alpha_; empty: not known (singular, or not yet computed)
  std::vector<int> signs_;
  bool legsCurrent_ = false;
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
