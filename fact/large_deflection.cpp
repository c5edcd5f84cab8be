#include "fact/large_deflection.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <optional>
#include <sstream>

#include "fact/arrowhead.h"
#include "fact/mechanism.h"

namespace fact {

namespace {
const char* const kFreeStage =
    "the rods that are not ideal actuators leave the stage free in some direction, so these loads have no equilibrium "
    "(Eq. (10)'s ideal actuators add no stiffness; model the driven legs as rods)";
}  // namespace

RobotLoading RobotLoading::none(std::size_t legs) {
  RobotLoading l;
  l.actuation.assign(legs, RodActuation{});
  l.weightPerLength.assign(legs, Vec3::Zero());
  return l;
}

RobotLoading RobotLoading::between(const RobotLoading& a, const RobotLoading& b, double t) {
  RobotLoading l = none(std::max(a.actuation.size(), b.actuation.size()));
  const auto at = [](const auto& v, std::size_t i, auto zero) { return i < v.size() ? v[i] : zero; };
  for (std::size_t i = 0; i < l.actuation.size(); ++i) {
    l.actuation[i] = at(a.actuation, i, RodActuation{}) * (1.0 - t) + at(b.actuation, i, RodActuation{}) * t;
    l.weightPerLength[i] = (1.0 - t) * at(a.weightPerLength, i, Vec3(Vec3::Zero())) + t * at(b.weightPerLength, i, Vec3(Vec3::Zero()));
  }
  l.follower = a.follower * (1.0 - t) + b.follower * t;
  l.deadForce = (1.0 - t) * a.deadForce + t * b.deadForce;
  l.deadPoint = t < 0.5 ? a.deadPoint : b.deadPoint;
  if (a.deadForce.isZero(0.0)) l.deadPoint = b.deadPoint;
  if (b.deadForce.isZero(0.0)) l.deadPoint = a.deadPoint;
  return l;
}

LargeDeflectionSolver::LargeDeflectionSolver(RobotRods robot, RobotSolverOptions options)
    : robot_(std::move(robot)), options_(options) {
  robot_.idealActuator.resize(robot_.rods.size(), false);
  reset();
}

void LargeDeflectionSolver::reset() {
  const std::size_t n = robot_.rods.size();
  state_ = RobotEquilibrium{};
  state_.baseForce.assign(n, Vec3::Zero());
  state_.baseMoment.assign(n, Vec3::Zero());
  loading_ = RobotLoading::none(n);
  finishLegs();
}

namespace {

// (tr A) I - A: d/dx of vee(skew part of [x]x A), the linearisation of frameError.
Mat3 traceMinus(const Mat3& A) { return A.trace() * Mat3::Identity() - A; }

Rod loadedRod(const Rod& r, const RobotLoading& l, std::size_t i) {
  Rod out = r;
  if (i < l.weightPerLength.size()) out.weightPerLength = l.weightPerLength[i];
  return out;
}

}  // namespace

// The unknowns are the stage's rotation and translation increments (world axes;
// R <- exp(dphi) R, t <- t + dt), then per carrying rod the base force and moment. Unknowns
// and residuals are scaled by L, F and F L, so that one tolerance fits all rows.
struct LargeDeflectionSolver::System {
  const LargeDeflectionSolver& solver;
  std::vector<std::size_t> carrying;
  Eigen::VectorXd unknownScale, residualScale;

  explicit System(const LargeDeflectionSolver& s) : solver(s) {
    const RobotRods& robot = s.robot_;
    for (std::size_t i = 0; i < robot.rods.size(); ++i)
      if (!robot.idealActuator[i]) carrying.push_back(i);
    const auto n = static_cast<Eigen::Index>(6 + 6 * carrying.size());
    const double L = robot.lengthScale, F = robot.forceScale;
    unknownScale.resize(n);
    residualScale.resize(n);
    unknownScale.head<6>() << 1, 1, 1, L, L, L;
    residualScale.head<6>() << 1 / F, 1 / F, 1 / F, 1 / (F * L), 1 / (F * L), 1 / (F * L);
    for (std::size_t k = 0; k < carrying.size(); ++k) {
      const auto o = static_cast<Eigen::Index>(6 + 6 * k);
      unknownScale.segment<6>(o) << F, F, F, F * L, F * L, F * L;
      residualScale.segment<6>(o) << 1 / L, 1 / L, 1 / L, 1, 1, 1;
    }
  }

  Eigen::Index size() const { return unknownScale.size(); }

  // The scaled residual at `s` under `load`, and with `J` its scaled Jacobian.
  void evaluate(const RobotEquilibrium& s, const RobotLoading& load, Eigen::VectorXd& r, ArrowheadMatrix* J) const {
    const RobotRods& robot = solver.robot_;
    r.setZero(size());
    if (J) *J = ArrowheadMatrix(carrying.size());
    const Mat3& Rs = s.stage.rotation();
    const Vec3& ts = s.stage.translation();
    Vec3 f = Vec3::Zero(), tau = Vec3::Zero();  // net wrench on the stage, about the origin
    for (std::size_t k = 0; k < carrying.size(); ++k) {
      const std::size_t i = carrying[k];
      const Rod rod = loadedRod(robot.rods[i], load, i);
      const RodActuation& a = load.actuation[i];
      // The tip's derivatives only when the Jacobian is wanted: a line-search trial needs the
      // residual alone (the same tip, bit for bit, at a fifth of the cost).
      RodTipJacobian tj;
      if (J)
        tj = integrateRodWithJacobian(rod, a, s.baseForce[i], s.baseMoment[i]);
      else
        tj.tip = integrateRod(rod, a, s.baseForce[i], s.baseMoment[i]);
      const RodNode& tip = tj.tip;
      const Vec3 attach = Rs * rod.tipAtRest() + ts;
      const Mat3 targetFrame = Rs * rod.frame;
      const auto o = static_cast<Eigen::Index>(6 + 6 * k);
      r.segment<3>(o) = tip.position - attach;
      r.segment<3>(o + 3) = frameError(tip.frame, targetFrame);
      // The rod pushes on the stage with -n(l), and -m(l) about its tip.
      f -= tip.force;
      tau -= tip.moment + tip.position.cross(tip.force);
      if (!J) continue;
      const Mat3 A = tip.frame * targetFrame.transpose();
      Mat6& D = J->rod[k];
      D.topRows<3>() = tj.d.topRows<3>();
      D.bottomRows<3>() = 0.5 * traceMinus(A) * tj.d.middleRows<3>(3);
      Mat6& C = J->rodByStage[k];
      C.block<3, 3>(0, 0) = skew(Rs * rod.tipAtRest());
      C.block<3, 3>(0, 3) = -Mat3::Identity();
      C.block<3, 3>(3, 0) = -0.5 * traceMinus(A.transpose());
      const Eigen::Matrix<double, 3, 6> dp = tj.d.topRows<3>(), dn = tj.d.middleRows<3>(6), dm = tj.d.bottomRows<3>();
      Mat6& B = J->stageByRod[k];
      B.topRows<3>() = -dn;
      B.bottomRows<3>() = -dm + skew(tip.force) * dp - skew(tip.position) * dn;
    }
    // The follower load moves with the stage (co-adjoint of its pose).
    const Vec3 ff = Rs * load.follower.force(), fm = Rs * load.follower.moment();
    f += ff;
    tau += fm + ts.cross(ff);
    const Vec3 deadAt = Rs * load.deadPoint + ts;
    f += load.deadForce;
    tau += deadAt.cross(load.deadForce);
    r.head<3>() = f;
    r.segment<3>(3) = tau;
    r = r.cwiseProduct(residualScale);
    if (J) {
      J->stage.block<3, 3>(0, 0) += -skew(ff);
      J->stage.block<3, 3>(3, 0) += -skew(fm) - skew(ts) * skew(ff) + skew(load.deadForce) * skew(Rs * load.deadPoint);
      J->stage.block<3, 3>(3, 3) += -skew(ff) - skew(load.deadForce);
      J->scale(residualScale, unknownScale);
    }
  }

  static double norm(const Eigen::VectorXd& r) {
    // A NaN would slip through a max-norm; a non-finite residual is no equilibrium.
    return r.allFinite() ? r.lpNorm<Eigen::Infinity>() : std::numeric_limits<double>::infinity();
  }

  // `s` moved by the scaled increment `dz` (times alpha).
  RobotEquilibrium step(const RobotEquilibrium& s, const Eigen::VectorXd& dz, double alpha = 1.0) const {
    const Eigen::VectorXd dx = alpha * unknownScale.cwiseProduct(dz);
    RobotEquilibrium t = s;
    t.stage = RigidTransform(exp(Twist(Vec3(dx.head<3>()), Vec3::Zero())).rotation() * s.stage.rotation(), s.stage.translation() + dx.segment<3>(3));
    for (std::size_t k = 0; k < carrying.size(); ++k) {
      const auto o = static_cast<Eigen::Index>(6 + 6 * k);
      t.baseForce[carrying[k]] += dx.segment<3>(o);
      t.baseMoment[carrying[k]] += dx.segment<3>(o + 3);
    }
    return t;
  }

  // The scaled difference a - b, in the coordinates of `step` (rotation by its log).
  Eigen::VectorXd difference(const RobotEquilibrium& a, const RobotEquilibrium& b) const {
    Eigen::VectorXd d(size());
    d.head<3>() = rotationLog(a.stage.rotation() * b.stage.rotation().transpose());
    d.segment<3>(3) = a.stage.translation() - b.stage.translation();
    for (std::size_t k = 0; k < carrying.size(); ++k) {
      const auto o = static_cast<Eigen::Index>(6 + 6 * k);
      d.segment<3>(o) = a.baseForce[carrying[k]] - b.baseForce[carrying[k]];
      d.segment<3>(o + 3) = a.baseMoment[carrying[k]] - b.baseMoment[carrying[k]];
    }
    return d.cwiseQuotient(unknownScale);
  }

  // dR/dlambda along the load path from `a` to `b`, at lambda: the residual is not linear in
  // the load where rods carry it (their shapes change), so by central differences.
  Eigen::VectorXd loadDerivative(const RobotEquilibrium& s, const RobotLoading& a, const RobotLoading& b, double lambda) const {
    const double h = 1e-6;
    Eigen::VectorXd rp, rm;
    evaluate(s, RobotLoading::between(a, b, lambda + h), rp, nullptr);
    evaluate(s, RobotLoading::between(a, b, lambda - h), rm, nullptr);
    return (rp - rm) / (2 * h);
  }
};

// One Newton solve at a fixed load, from `s`: an exact Jacobian (solved by its Schur
// complement, O(legs)) and a backtracking line search.
LargeDeflectionSolver::Newton LargeDeflectionSolver::newton(const System& sys, RobotEquilibrium s, const RobotLoading& load, bool polishing) const {
  Newton out;
  Eigen::VectorXd r;
  ArrowheadMatrix J;
  sys.evaluate(s, load, r, &J);
  double norm = System::norm(r);
  int polish = 0;
  double lastNorm = std::numeric_limits<double>::infinity();
  // A step on the way gets fewer iterations than the last: from a good predictor Newton
  // converges in a few, and one that does not is cheaper halved.
  const int most = polishing ? options_.maxNewtonIterations : std::min(options_.maxNewtonIterations, 10);
  for (int it = 0; it < most; ++it) {
    if (!std::isfinite(norm)) break;
    if (norm <= options_.tolerance) {
      out.converged = true;
      // Within tolerance; at the load asked for, go on while Newton still gains (quadratically,
      // one step or two reach round-off), so that a tiny load's motion is as exact as a large one's.
      if (!polishing || polish++ >= 3 || norm > 0.25 * lastNorm || norm == 0.0) break;
    }
    lastNorm = norm;
    const ArrowheadLu lu(J);
    // A stage that the rods leave free in some direction (every leg an ideal actuator,
    // say) makes the scaled Jacobian singular: no Newton step exists.
    if (lu.singular()) {
      out.singular = true;
      break;
    }
    const Eigen::VectorXd dz = lu.solve(-r);
    if (!dz.allFinite()) break;
    ++out.iterations;
    // Backtrack until the scaled residual drops. The first trial is the full Newton step,
    // evaluated with its Jacobian: it is nearly always taken, and then needs no second
    // evaluation (the residual is the same bit for bit with or without the Jacobian).
    double alpha = 1.0, trialNorm = 0.0;
    RobotEquilibrium trial;
    Eigen::VectorXd tr;
    ArrowheadMatrix trialJ;
    bool haveJacobian = false;
    for (int back = 0; back < 12; ++back, alpha *= 0.5) {
      trial = sys.step(s, dz, alpha);
      haveJacobian = back == 0;
      sys.evaluate(trial, load, tr, haveJacobian ? &trialJ : nullptr);
      trialNorm = System::norm(tr);
      if (std::isfinite(trialNorm) && trialNorm < norm) break;
    }
    if (!(std::isfinite(trialNorm) && trialNorm < norm)) {
      // No decrease: at round-off already, or a direction that leads nowhere.
      out.converged = out.converged || norm <= 1e3 * options_.tolerance;
      break;
    }
    s = trial;
    if (haveJacobian) {
      r = std::move(tr);
      J = std::move(trialJ);
    } else {
      sys.evaluate(s, load, r, &J);
    }
    norm = System::norm(r);
  }
  if (!out.converged && std::isfinite(norm) && norm <= options_.tolerance) out.converged = true;
  out.residual = norm;
  out.state = s;
  if (out.converged) {
    out.jacobian = std::make_shared<const ArrowheadLu>(J);
    out.blockSigns = out.jacobian->blockSigns();
    int negative = 0;
    out.lowestStiffness = lowestStiffness(out.jacobian->schur(), sys, &negative);
    out.blockSigns.push_back(negative);
  }
  return out;
}

// The stage's tangent stiffness at an equilibrium, as the rods hold it: -S, with S the Schur
// complement of the scaled Jacobian. Its rows are made the wrench [moment; force] conjugate
// to the pose increments [rotation; translation] (so that the work pairing is the identity),
// it is made dimensionless by F L with translations in units of L, and its symmetric part's
// lowest eigenvalue is returned: negative, and the equilibrium is unstable (cf. Till and
// Rucker on the elastic stability of parallel continuum robots).
double LargeDeflectionSolver::lowestStiffness(const Mat6& schurScaled, const System& sys, int* negative) const {
  const Vec6 rs = sys.residualScale.head<6>(), cs = sys.unknownScale.head<6>();
  const Mat6 S = rs.cwiseInverse().asDiagonal() * schurScaled * cs.cwiseInverse().asDiagonal();
  Mat6 K;
  K.topRows<3>() = -S.bottomRows<3>();  // moment rows
  K.bottomRows<3>() = -S.topRows<3>();  // force rows
  const double L = robot_.lengthScale, F = robot_.forceScale;
  Vec6 c;
  c << 1, 1, 1, L, L, L;
  const Mat6 H = c.asDiagonal() * K * c.asDiagonal() / (F * L);
  const Eigen::SelfAdjointEigenSolver<Mat6> eig(0.5 * (H + H.transpose()), Eigen::EigenvaluesOnly);
  if (negative) *negative = static_cast<int>((eig.eigenvalues().array() < 0.0).count());
  return eig.eigenvalues()[0];
}

// Load control, each step from the tangent predictor, accepted only when it stays on the
// branch it started on: Newton converged, the Jacobian's determinant kept its sign (a sign
// change means the path crossed a limit point or a bifurcation), and the corrector ended
// near the predictor (a jump to a far equilibrium of another branch moves far from it).
// Where the steps shrink to nothing, arc-length continuation finds the limit point.
RobotSolveReport LargeDeflectionSolver::solve(const RobotLoading& target) {
  RobotSolveReport report;
  const System sys(*this);
  const RobotLoading start = loading_;
  double reached = 0.0, h = 1.0;
  const Newton here = newton(sys, state_, start, false);
  if (!here.converged) {
    // Not in equilibrium under its own load (a changed robot): nothing to continue from.
    report.message = here.singular ? kFreeStage : "the current state is not an equilibrium of its load";
    report.iterations = here.iterations;
    finishLegs();
    return report;
  }
  state_ = here.state;
  std::vector<int> signs = here.blockSigns;
  report.lowestStiffness = here.lowestStiffness;
  // dz/dlambda at a converged solve, from the Jacobian it ended with.
  const auto tangentAt = [&](const Newton& at, double lambda) -> Eigen::VectorXd {
    if (!at.jacobian || at.jacobian->singular()) return Eigen::VectorXd();
    return -at.jacobian->solve(sys.loadDerivative(at.state, start, target, lambda));
  };
  Eigen::VectorXd dzdl = tangentAt(here, 0.0);
  if (dzdl.size() == 0 || !dzdl.allFinite()) {
    report.message = kFreeStage;
    finishLegs();
    return report;
  }
  // The angle between the path's tangents (scaled unknowns and the load) at two points.
  const auto turn = [](const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    const double dot = a.dot(b) + 1.0, na = std::sqrt(a.squaredNorm() + 1.0), nb = std::sqrt(b.squaredNorm() + 1.0);
    return std::acos(std::clamp(dot / (na * nb), -1.0, 1.0));
  };
  while (reached < 1.0) {
    const double next = std::min(1.0, reached + h);
    const RobotLoading load = RobotLoading::between(start, target, next);
    const Eigen::VectorXd predicted = dzdl * (next - reached);
    const Newton nw = newton(sys, sys.step(state_, predicted), load, next >= 1.0);
    report.iterations += nw.iterations;
    const Eigen::VectorXd change = sys.difference(nw.state, state_);
    const double moved = change.head<6>().lpNorm<Eigen::Infinity>();
    const double carried = change.tail(change.size() - 6).lpNorm<Eigen::Infinity>();
    const double fromPredictor = (change - predicted).lpNorm<Eigen::Infinity>();
    // A singular point crossed (a block's determinant, or the count of the stage's negative
    // stiffnesses, changed), and a large change in a rod's wrench, are believed only from a
    // short step: a long one has as likely landed on another branch, and is taken again in
    // halves until the crossing is pinned down.
    const bool shortStep = next - reached <= options_.minLoadStep;
    const bool onBranch = nw.converged && (nw.blockSigns == signs || shortStep) && (carried <= options_.maxStepWrench || shortStep) &&
                          fromPredictor <= 0.5 * predicted.lpNorm<Eigen::Infinity>() + 1e-6 && moved <= options_.maxStepMotion;
    if (onBranch) {
      const Eigen::VectorXd t = tangentAt(nw, next);
      if (t.size() > 0 && t.allFinite() && turn(dzdl, t) <= options_.maxTangentTurn) {
        state_ = nw.state;
        dzdl = t;
        signs = nw.blockSigns;
        reached = next;
        loading_ = load;
        report.residual = nw.residual;
        report.lowestStiffness = nw.lowestStiffness;
        ++report.loadSteps;
        if (nw.iterations <= 4) h = std::min(1.0, 2.0 * h);
        continue;
      }
    }
    h *= 0.5;
    if (h < options_.minLoadStep) {
      // Load control cannot go on: a limit point, a bifurcation, or a step that only lands
      // on other branches. Arc length follows the path from here.
      const PathEnd path = followPath(sys, start, target, reached, dzdl, signs, options_.followSnapThrough);
      report.iterations += path.iterations;
      report.limitPoint = path.limit;
      std::ostringstream why;
      why.precision(4);
      if (path.reached) {
        state_ = path.end.state;
        loading_ = target;
        reached = 1.0;
        report.residual = path.end.residual;
        report.lowestStiffness = path.end.lowestStiffness;
        report.snappedThrough = path.limit >= 0.0;
        if (report.snappedThrough)
          why << "snapped through: a limit point at " << 100.0 * path.limit
              << " % of the load step, past which the equilibrium path was followed by arc length to the asked load, on the far branch";
      } else if (path.limit >= 0.0) {
        why << "a limit point at " << 100.0 * path.limit << " % of the load step (equilibrium reached up to " << 100.0 * reached
            << " %): past it there is no nearby equilibrium, and the stage snaps through or buckles";
      } else {
        why << "did not converge at " << 100.0 * next << " % of the load step (equilibrium reached up to " << 100.0 * reached
            << " %): the load may be past a limit point or a buckling load, where no nearby equilibrium exists";
      }
      report.message = why.str();
      break;
    }
  }
  report.converged = reached >= 1.0;
  report.loadReached = reached;
  report.stable = report.lowestStiffness > 0.0;
  finishLegs();
  return report;
}

// One step of pseudo-arclength continuation (Keller; Crisfield's arc-length method in
// structural mechanics): from the equilibrium (s0, lambda0) along the unit tangent `tau`
// (scaled unknowns, then lambda) by `ds`, corrected by Newton on the equilibrium equations
// and the plane tau . (X - X0) = ds, bordered: two solves with the Jacobian per iteration.
LargeDeflectionSolver::ArcPoint LargeDeflectionSolver::arcStep(const System& sys, const RobotLoading& start, const RobotLoading& target, const ArcPoint& from,
                                                               double ds) const {
  const Eigen::Index n = sys.size();
  ArcPoint p;
  p.state = sys.step(from.state, ds * from.tangent.head(n));
  p.lambda = from.lambda + ds * from.tangent[n];
  Eigen::VectorXd offset = ds * from.tangent;
  for (int it = 0; it < 20; ++it) {
    Eigen::VectorXd r;
    ArrowheadMatrix J;
    sys.evaluate(p.state, RobotLoading::between(start, target, p.lambda), r, &J);
    const double g = from.tangent.dot(offset) - ds;
    const ArrowheadLu lu(J);
    if (!r.allFinite() || lu.singular()) return p;
    const Eigen::VectorXd rl = sys.loadDerivative(p.state, start, target, p.lambda);
    const Eigen::VectorXd b = lu.solve(rl);
    if (System::norm(r) <= options_.tolerance && std::abs(g) <= 1e-9 * std::max(1.0, ds)) {
      p.converged = true;
      p.blockSigns = lu.blockSigns();
      int negative = 0;
      p.lowestStiffness = lowestStiffness(lu.schur(), sys, &negative);
      p.blockSigns.push_back(negative);
      p.residual = System::norm(r);
      // The new tangent: J dz + R_lambda dlambda = 0, oriented along the old one.
      Eigen::VectorXd t(n + 1);
      t.head(n) = -b;
      t[n] = 1.0;
      t.normalize();
      if (t.dot(from.tangent) < 0) t = -t;
      p.tangent = t;
      return p;
    }
    ++p.iterations;
    const Eigen::VectorXd a = lu.solve(-r);
    const Eigen::VectorXd tz = from.tangent.head(n);
    const double denominator = from.tangent[n] - tz.dot(b);
    if (!(std::abs(denominator) > 1e-300)) return p;
    const double dl = (-g - tz.dot(a)) / denominator;
    const Eigen::VectorXd dz = a - b * dl;
    if (!dz.allFinite()) return p;
    p.state = sys.step(p.state, dz);
    p.lambda += dl;
    offset.head(n) += dz;
    offset[n] += dl;
  }
  return p;
}

// Arc length from the last equilibrium that load control reached, along the equilibrium
// path: through bifurcations (where a block of the Jacobian turns singular but the load
// keeps rising) to the asked load, or to a limit point, where the path turns back in the
// load (dlambda/ds changes sign). Near a fold the step shrinks; the load there comes from
// the tangents either side (dlambda/ds taken linear in s between them). A step whose end
// changed the sign of more than one block of the Jacobian has crossed two singular points
// at once, which a short step on one path does not: it was a jump, and is taken shorter.
// With `pastFolds`, the path is followed on past the limit point until it reaches the
// asked load again: the far branch the stage snaps to.
LargeDeflectionSolver::PathEnd LargeDeflectionSolver::followPath(const System& sys, const RobotLoading& start, const RobotLoading& target, double lambda,
                                                                 const Eigen::VectorXd& dzdl, const std::vector<int>& signs, bool pastFolds) const {
  const Eigen::Index n = sys.size();
  PathEnd out;
  ArcPoint at;
  at.converged = true;
  at.state = state_;
  at.lambda = lambda;
  at.blockSigns = signs;
  at.tangent.resize(n + 1);
  at.tangent << dzdl, 1.0;
  at.tangent.normalize();
  const auto flips = [](const std::vector<int>& a, const std::vector<int>& b) {
    int k = 0;
    for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) k += a[i] != b[i];
    return k;
  };
  double ds = 0.02;
  const double dsMax = 0.5;
  for (int k = 0; k < options_.maxArcSteps; ++k) {
    const ArcPoint next = arcStep(sys, start, target, at, ds);
    out.iterations += next.iterations;
    if (!next.converged || (flips(next.blockSigns, at.blockSigns) > 0 && ds > 1e-4)) {
      ds *= 0.5;
      if (ds < 1e-9) return out;
      continue;
    }
    if (next.tangent[n] < 0.0 && at.tangent[n] > 0.0 && out.limit < 0.0) {
      if (ds > 1e-3) {  // close in on the fold from this side
        ds *= 0.125;
        continue;
      }
      const double t0 = at.tangent[n], t1 = next.tangent[n];
      const double d = ds * t0 / (t0 - t1);
      out.limit = at.lambda + t0 * d + (t1 - t0) * d * d / (2 * ds);
      out.beforeLimit = at;
      if (!pastFolds) return out;
    }
    if (next.lambda >= 1.0 && next.tangent[n] > 0.0) {
      // Between `at` and `next` the path crosses the asked load: Newton at exactly that
      // load from the point interpolated between them.
      const double w = (1.0 - at.lambda) / (next.lambda - at.lambda);
      const Newton nw = newton(sys, sys.step(at.state, w * sys.difference(next.state, at.state)), target);
      out.iterations += nw.iterations;
      if (!nw.converged) return out;
      out.reached = true;
      out.end = nw;
      return out;
    }
    at = next;
    if (next.iterations <= 3) ds = std::min(dsMax, 1.5 * ds);
  }
  return out;
}

RobotLoading ActuationBasis::at(const Eigen::VectorXd& alpha) const {
  RobotLoading l = base;
  for (std::size_t k = 0; k < directions.size(); ++k) l = sumOf(l, scaledLoading(directions[k], alpha[static_cast<Eigen::Index>(k)]));
  return l;
}

ActuatedRobot::ActuatedRobot(LargeDeflectionSolver solver, ActuationBasis basis)
    : solver_(std::move(solver)), start_(solver_), basis_(std::move(basis)), alpha_(Eigen::VectorXd::Zero(static_cast<Eigen::Index>(basis_.directions.size()))) {
  solver_.loading_ = basis_.base;
  start_.loading_ = basis_.base;
}

const RobotEquilibrium& ActuatedRobot::equilibrium() {
  if (!legsCurrent_) solver_.finishLegs();
  legsCurrent_ = true;
  return solver_.state_;
}

// dR/dalpha_k, then -J^-1 of it. A direction's rod actuation enters through the rod's tip
// sensitivity (exact, rod.h); its stage loads (a follower wrench, a dead force), which the
// residual holds linearly, and a leg weight, by central differences of the residual.
Eigen::MatrixXd ActuatedRobot::unknownsPerAlpha(const LargeDeflectionSolver::System& sys, const ArrowheadLu& lu) const {
  const RobotRods& robot = solver_.robot_;
  const RobotEquilibrium& s = solver_.state_;
  const RobotLoading& load = solver_.loading_;
  const Mat3& Rs = s.stage.rotation();
  const auto m = static_cast<Eigen::Index>(basis_.directions.size());
  Eigen::MatrixXd dr = Eigen::MatrixXd::Zero(sys.size(), m);
  std::vector<std::optional<RodTipSensitivity>> tips(sys.carrying.size());
  for (Eigen::Index k = 0; k < m; ++k) {
    const RobotLoading& dir = basis_.directions[static_cast<std::size_t>(k)];
    bool stageLoads = !dir.follower.vector().isZero(0.0) || !dir.deadForce.isZero(0.0);
    for (const Vec3& w : dir.weightPerLength) stageLoads = stageLoads || !w.isZero(0.0);
    for (std::size_t c = 0; c < sys.carrying.size(); ++c) {
      const std::size_t i = sys.carrying[c];
      if (i >= dir.actuation.size() || dir.actuation[i].isZero()) continue;
      const Rod rod = loadedRod(robot.rods[i], load, i);
      if (!tips[c]) tips[c] = integrateRodWithSensitivity(rod, load.actuation[i], s.baseForce[i], s.baseMoment[i]);
      const RodTipSensitivity& t = *tips[c];
      Eigen::Vector4d da;
      da << dir.actuation[i].axialForce, dir.actuation[i].moment;
      const Eigen::Matrix<double, 12, 1> d = t.dActuation * da;
      const Vec3 dp = d.segment<3>(0), dphi = d.segment<3>(3), dn = d.segment<3>(6), dm = d.segment<3>(9);
      const Mat3 A = t.tip.frame * (Rs * rod.frame).transpose();
      const auto o = static_cast<Eigen::Index>(6 + 6 * c);
      dr.block<3, 1>(o, k) += dp;
      dr.block<3, 1>(o + 3, k) += 0.5 * traceMinus(A) * dphi;
      dr.block<3, 1>(0, k) -= dn;
      dr.block<3, 1>(3, k) -= dm + dp.cross(t.tip.force) + t.tip.position.cross(dn);
    }
    dr.col(k) = dr.col(k).cwiseProduct(sys.residualScale);
    if (stageLoads) {
      RobotLoading only = dir;
      for (RodActuation& a : only.actuation) a = RodActuation{};
      const double h = 1e-6;
      Eigen::VectorXd rp, rm;
      sys.evaluate(s, sumOf(load, scaledLoading(only, h)), rp, nullptr);
      sys.evaluate(s, sumOf(load, scaledLoading(only, -h)), rm, nullptr);
      dr.col(k) += (rp - rm) / (2 * h);
    }
  }
  Eigen::MatrixXd dz(sys.size(), m);
  for (Eigen::Index k = 0; k < m; ++k) dz.col(k) = -lu.solve(dr.col(k));
  return dz;
}

// The corrector of a warm step: one Newton step with the Jacobian at the predictor, then
// chord steps with that same factorisation (a residual each, a fifth of the cost of a
// Jacobian) while they converge, and the Jacobian at the equilibrium for its stability, its
// tangent and the next step. Newton with its line search takes over where chord steps stall.
// No polishing past the tolerance: the step from a neighbour is short, and its equilibrium
// as exact as the tolerance asks (a cold solve's agrees to 1e-9).
LargeDeflectionSolver::Newton ActuatedRobot::correct(const LargeDeflectionSolver::System& sys, RobotEquilibrium s, const RobotLoading& load) const {
  const RobotSolverOptions& opt = solver_.options_;
  Eigen::VectorXd r;
  ArrowheadMatrix J;
  sys.evaluate(s, load, r, &J);
  double norm = LargeDeflectionSolver::System::norm(r);
  if (!std::isfinite(norm)) return solver_.newton(sys, s, load, false);
  const ArrowheadLu lu(J);
  if (lu.singular()) return solver_.newton(sys, s, load, false);
  int steps = 0;
  while (norm > opt.tolerance && steps < 12) {
    const Eigen::VectorXd dz = lu.solve(-r);
    const RobotEquilibrium trial = sys.step(s, dz);
    Eigen::VectorXd tr;
    sys.evaluate(trial, load, tr, nullptr);
    const double trialNorm = LargeDeflectionSolver::System::norm(tr);
    ++steps;
    // A chord step must at least halve the residual, or Newton does better.
    if (!(trialNorm < 0.5 * norm)) break;
    s = trial;
    r = std::move(tr);
    norm = trialNorm;
  }
  LargeDeflectionSolver::Newton out = solver_.newton(sys, s, load, false);
  out.iterations += steps;
  return out;
}

Eigen::Matrix<double, 6, Eigen::Dynamic> ActuatedRobot::poseOf(const LargeDeflectionSolver::System& sys) const {
  if (dzda_.size() == 0) return {};
  return sys.unknownScale.head<6>().asDiagonal() * dzda_.topRows<6>();
}

bool ActuatedRobot::refresh(const LargeDeflectionSolver::System& sys) {
  const LargeDeflectionSolver::Newton nw = solver_.newton(sys, solver_.state_, solver_.loading_, false);
  dzda_.resize(0, 0);
  if (!nw.converged || !nw.jacobian || nw.jacobian->singular()) return false;
  solver_.state_ = nw.state;
  signs_ = nw.blockSigns;
  dzda_ = unknownsPerAlpha(sys, *nw.jacobian);
  return dzda_.allFinite();
}

// One predictor-corrector step from the current equilibrium to `alpha`, kept only under
// solve()'s checks for a load step; false leaves the robot where it was.
bool ActuatedRobot::step(const LargeDeflectionSolver::System& sys, const Eigen::VectorXd& alpha, LargeDeflectionSolver::Newton& kept) {
  const RobotSolverOptions& opt = solver_.options_;
  const RobotLoading target = basis_.at(alpha);
  const Eigen::VectorXd change0 = alpha - alpha_;
  const Eigen::VectorXd predicted = dzda_ * change0;
  LargeDeflectionSolver::Newton nw = correct(sys, sys.step(solver_.state_, predicted), target);
  const Eigen::VectorXd change = sys.difference(nw.state, solver_.state_);
  const double moved = change.head<6>().lpNorm<Eigen::Infinity>();
  const double carried = change.tail(change.size() - 6).lpNorm<Eigen::Infinity>();
  const double fromPredictor = (change - predicted).lpNorm<Eigen::Infinity>();
  if (!(nw.converged && nw.jacobian && !nw.jacobian->singular() && nw.blockSigns == signs_ && carried <= opt.maxStepWrench &&
        moved <= opt.maxStepMotion && fromPredictor <= 0.5 * predicted.lpNorm<Eigen::Infinity>() + 1e-6))
    return false;
  const RobotEquilibrium before = solver_.state_;
  const RobotLoading beforeLoading = solver_.loading_;
  solver_.state_ = nw.state;
  solver_.loading_ = target;
  Eigen::MatrixXd next = unknownsPerAlpha(sys, *nw.jacobian);
  // The path's tangent over this step, at its two ends (solve()'s measure of a turn).
  const Eigen::VectorXd t = next * change0;
  const double dot = predicted.dot(t) + 1.0, na = std::sqrt(predicted.squaredNorm() + 1.0), nb = std::sqrt(t.squaredNorm() + 1.0);
  if (!(next.allFinite() && std::acos(std::clamp(dot / (na * nb), -1.0, 1.0)) <= opt.maxTangentTurn)) {
    solver_.state_ = before;
    solver_.loading_ = beforeLoading;
    return false;
  }
  dzda_ = std::move(next);
  signs_ = nw.blockSigns;
  alpha_ = alpha;
  kept = std::move(nw);
  return true;
}

ActuatedEquilibrium ActuatedRobot::solve(const Eigen::VectorXd& alpha) {
  const LargeDeflectionSolver::System sys(solver_);
  ActuatedEquilibrium out;
  legsCurrent_ = false;
  if (dzda_.size() == 0) refresh(sys);
  if (dzda_.size() > 0) {
    // The whole change at once, or in as many equal steps along the straight line in alpha
    // as the predictor says solve()'s limits on a step's motion and change of rod wrench
    // need; where its checks refuse a step, in halves of it, down to a 64th of the whole.
    const Eigen::VectorXd from = alpha_;
    const RobotSolverOptions& opt = solver_.options_;
    const Eigen::VectorXd predicted = dzda_ * (alpha - from);
    const double need = std::max({1.0, predicted.head<6>().lpNorm<Eigen::Infinity>() / opt.maxStepMotion,
                                  predicted.tail(predicted.size() - 6).lpNorm<Eigen::Infinity>() / opt.maxStepWrench});
    double reached = 0.0, h = need <= 64 ? 1.0 / std::ceil(need) : 1.0 / 64;
    int steps = 0, iterations = 0;
    LargeDeflectionSolver::Newton last;
    while (reached < 1.0 && h >= 1.0 / 64) {
      const double next = reached + h >= 1.0 - 1e-12 ? 1.0 : reached + h;
      if (step(sys, next >= 1.0 ? alpha : Eigen::VectorXd(from + next * (alpha - from)), last)) {
        reached = next;
        ++steps;
        iterations += last.iterations;
      } else {
        h *= 0.5;
      }
    }
    if (reached >= 1.0) {
      out.warm = steps == 1;
      out.report.converged = true;
      out.report.loadReached = 1.0;
      out.report.iterations = iterations;
      out.report.loadSteps = steps;
      out.report.residual = last.residual;
      out.report.lowestStiffness = last.lowestStiffness;
      out.report.stable = last.lowestStiffness > 0.0;
      out.alphaReached = alpha_;
      out.poseSensitivity = poseOf(sys);
      return out;
    }
  }
  // Continuation from where the robot stands. Where that path meets a limit point, the
  // sample is solved as a motion is, from the start along the straight line to it: what a
  // sample is does not depend on the way the walk came to it, except where that path too
  // turns back (then the robot stays where it did, and the limit is reported).
  const RobotLoading target = basis_.at(alpha);
  const Eigen::VectorXd from = alpha_;
  out.report = solver_.solve(target);
  alpha_ = from + out.report.loadReached * (alpha - from);
  if (!out.report.converged) {
    LargeDeflectionSolver fresh = start_;
    const int tried = out.report.iterations;
    out.report = fresh.solve(target);
    out.report.iterations += tried;
    solver_ = std::move(fresh);
    alpha_ = out.report.loadReached * alpha;
    if (!out.report.converged) solver_.loading_ = basis_.at(alpha_);
  }
  legsCurrent_ = true;
  refresh(sys);
  out.alphaReached = alpha_;
  out.poseSensitivity = poseOf(sys);
  return out;
}

namespace {

// An ideal actuator leg as drawn: the rod clamped at its base that meets the stage in
// position and orientation, with the length the actuator feeds it, so that it carries no
// axial force of its own. Unknowns: the base force across the rod (along d1, d2), the base
// moment, and the length; Newton with backtracking, moved along the stage's motion in as
// many steps as it needs.
bool bendToMeet(Rod& rod, const RigidTransform& pose, Vec3& n0, Vec3& m0, double L, double tol) {
  const Vec3 d1 = rod.frame.col(0), d2 = rod.frame.col(1);
  const double l0 = rod.length;
  const Twist motion = log(pose);
  using Vec6u = Eigen::Matrix<double, 6, 1>;
  const auto unpack = [&](const Vec6u& x, Rod& r, Vec3& n, Vec3& m) {
    n = x[0] * d1 + x[1] * d2;
    m = x.segment<3>(2);
    r.length = x[5];
  };
  for (int steps = 1; steps <= 64; steps *= 2) {
    Vec6u x;
    x << 0, 0, 0, 0, 0, l0;
    bool ok = true;
    for (int k = 1; k <= steps && ok; ++k) {
      const RigidTransform X = exp(motion * (double(k) / steps));
      Rod base = rod;
      base.length = l0;
      const Vec3 attach = X.applyToPoint(base.tipAtRest());
      const Mat3 target = X.rotation() * rod.frame;
      const auto residual = [&](const Vec6u& at) {
        Rod r = rod;
        Vec3 n, m;
        unpack(at, r, n, m);
        const RodNode tip = integrateRod(r, RodActuation{}, n, m);
        Vec6 res;
        res << (tip.position - attach) / L, frameError(tip.frame, target);
        return res;
      };
      ok = false;
      for (int it = 0; it < 40; ++it) {
        Rod r = rod;
        Vec3 n, m;
        unpack(x, r, n, m);
        const RodTipJacobian tj = integrateRodWithJacobian(r, RodActuation{}, n, m);
        Vec6 res;
        res << (tj.tip.position - attach) / L, frameError(tj.tip.frame, target);
        const double norm = res.lpNorm<Eigen::Infinity>();
        if (!std::isfinite(norm)) break;
        if (norm < tol) {
          ok = true;
          break;
        }
        // Columns: d1 and d2 components of the base force, the base moment, the length.
        Eigen::Matrix<double, 12, 6> d;
        d.col(0) = tj.d.leftCols<3>() * d1;
        d.col(1) = tj.d.leftCols<3>() * d2;
        d.middleCols<3>(2) = tj.d.rightCols<3>();
        Mat6 J;
        J.topRows<3>() = d.topRows<3>() / L;
        J.bottomRows<3>() = 0.5 * traceMinus(tj.tip.frame * target.transpose()) * d.middleRows<3>(3);
        const double h = 1e-7 * x[5];
        Vec6u xh = x;
        xh[5] += h;
        J.col(5) = (residual(xh) - res) / h;
        const Vec6u dx = J.partialPivLu().solve(-res);
        if (!dx.allFinite()) break;
        bool better = false;
        for (double alpha = 1.0; alpha > 1e-4 && !better; alpha *= 0.5) {
          const Vec6u trial = x + alpha * dx;
          if (!(trial[5] > 0.05 * l0)) continue;
          const Vec6 rr = residual(trial);
          if (rr.allFinite() && rr.lpNorm<Eigen::Infinity>() < norm) x = trial, better = true;
        }
        if (!better) {
          ok = norm < 1e3 * tol;
          break;
        }
      }
    }
    if (ok) {
      unpack(x, rod, n0, m0);
      return true;
    }
  }
  return false;
}

}  // namespace

// Shapes and reactions at the current equilibrium.
void LargeDeflectionSolver::finishLegs() {
  state_.legs.assign(robot_.rods.size(), LegEquilibrium{});
  for (std::size_t i = 0; i < robot_.rods.size(); ++i) {
    Rod rod = loadedRod(robot_.rods[i], loading_, i);
    LegEquilibrium& leg = state_.legs[i];
    if (robot_.idealActuator[i]) {
      Vec3 n0, m0;
      if (bendToMeet(rod, state_.stage, n0, m0, robot_.lengthScale, options_.tolerance)) {
        integrateRod(rod, RodActuation{}, n0, m0, &leg.nodes);
        continue;
      }
      // No shape found (a leg folded beyond what this solve follows): drawn straight from
      // its base to where the stage holds its end, and flagged.
      leg.shapeSolved = false;
      const Vec3 tip = state_.stage.applyToPoint(rod.tipAtRest());
      for (int k = 0; k <= rod.segments; ++k) {
        const double t = double(k) / std::max(1, rod.segments);
        leg.nodes.push_back(RodNode{t * rod.length, rod.base + t * (tip - rod.base), rod.frame, Vec3::Zero(), Vec3::Zero()});
      }
      continue;
    }
    const RodActuation a = i < loading_.actuation.size() ? loading_.actuation[i] : RodActuation{};
    integrateRod(rod, a, state_.baseForce[i], state_.baseMoment[i], &leg.nodes);
    // The ground holds the rod with -n(0), -m(0) about the base.
    const Vec3 f = -state_.baseForce[i];
    leg.groundReaction = Wrench(f, -state_.baseMoment[i] + rod.base.cross(f));
  }
}

}  // namespace fact

namespace fact {

RobotRods robotRods(const Mechanism& m, int segments) {
  RobotRods r;
  r.lengthScale = m.lengthScale();
  double force = 0.0;
  for (const Constraint& c : m.constraints) {
    r.rods.push_back(Rod::between(c.groundEnd, c.stageEnd, c.section, segments));
    const double l = c.length();
    force = std::max(force, std::max(c.section.EI1, c.section.EI2) / (l * l));
  }
  r.forceScale = force > 0.0 && std::isfinite(force) ? force : 1.0;
  r.idealActuator.assign(r.rods.size(), false);
  return r;
}

void addLoad(RobotLoading& loading, const Mechanism& m, const RobotRods& rods, std::size_t i, std::size_t j, double f) {
  const Constraint& c = m.constraints.at(i);
  const LoadSpec& spec = c.loads.at(j);
  const Rod& rod = rods.rods.at(i);
  if (loading.actuation.size() < rods.rods.size()) loading.actuation.resize(rods.rods.size());
  if (!rods.idealActuator.at(i)) {
    const Vec3 axis = rod.frame.col(2);
    const Vec3 dir = spec.direction.normalized();
    if (spec.kind == LoadSpec::Kind::Axial) {
      loading.actuation[i].axialForce += f;
      return;
    }
    if (spec.kind == LoadSpec::Kind::Moment) {
      loading.actuation[i].moment += f * (rod.frame.transpose() * dir);
      return;
    }
    if (dir.cross(axis).norm() <= 1e-12 && spec.q == 0.0) {
      // A chamber: its force along the tangent at its offset in the section.
      loading.actuation[i].addChamber(rod.frame.transpose() * spec.offset, f * dir.dot(axis));
      return;
    }
  }
  loading.follower += c.loadWrench(j) * f;
}

RobotLoading gravityLoading(const Mechanism& m) {
  RobotLoading l = RobotLoading::none(m.constraints.size());
  for (std::size_t i = 0; i < m.constraints.size(); ++i) l.weightPerLength[i] = m.constraints[i].massPerLength * m.gravity;
  l.deadForce = m.stageMass * m.gravity;
  l.deadPoint = m.stageCentreOfMass;
  return l;
}

RobotLoading sumOf(const RobotLoading& a, const RobotLoading& b) {
  const auto at = [](const auto& v, std::size_t i, auto zero) { return i < v.size() ? v[i] : zero; };
  RobotLoading l = RobotLoading::none(std::max(a.actuation.size(), b.actuation.size()));
  for (std::size_t i = 0; i < l.actuation.size(); ++i) {
    l.actuation[i] = at(a.actuation, i, RodActuation{}) + at(b.actuation, i, RodActuation{});
    l.weightPerLength[i] = at(a.weightPerLength, i, Vec3(Vec3::Zero())) + at(b.weightPerLength, i, Vec3(Vec3::Zero()));
  }
  l.follower = a.follower + b.follower;
  // One dead force through one point: the stage's weight comes from one of them.
  l.deadForce = a.deadForce + b.deadForce;
  l.deadPoint = a.deadForce.isZero(0.0) ? b.deadPoint : a.deadPoint;
  return l;
}

RobotLoading scaledLoading(const RobotLoading& unit, double s) {
  return RobotLoading::between(RobotLoading::none(unit.actuation.size()), unit, s);
}

RotationMatch matchRotation(LargeDeflectionSolver& solver, const RobotLoading& unit, double dtheta, double guess, const RobotLoading* base,
                            const RigidTransform& from) {
  RotationMatch out;
  int iterations = 0;
  const auto angleAt = [&](double s, bool& ok) {
    out.report = solver.solve(base ? sumOf(*base, scaledLoading(unit, s)) : scaledLoading(unit, s));
    iterations += out.report.iterations;
    ok = out.report.converged;
    return rotationLog(solver.equilibrium().stage.rotation() * from.rotation().transpose()).norm();
  };
  bool ok = false;
  double s0 = guess, a0 = angleAt(s0, ok);
  if (!ok) {
    out.message = out.report.message;
    return out;
  }
  // The rotation grows about linearly with the load at first: start the secant from the
  // proportional guess.
  double s1 = a0 > 0.0 ? guess * dtheta / a0 : 1.1 * guess;
  double a1 = angleAt(s1, ok);
  for (int it = 0; ok && it < 40 && std::abs(a1 - dtheta) > 1e-12 * dtheta; ++it) {
    const double slope = (a1 - a0) / (s1 - s0);
    if (!(std::abs(slope) > 0.0) || !std::isfinite(slope)) break;
    s0 = s1;
    a0 = a1;
    s1 = s1 + (dtheta - a1) / slope;
    a1 = angleAt(s1, ok);
  }
  out.report.iterations = iterations;
  out.magnitude = s1;
  out.converged = ok && std::abs(a1 - dtheta) <= 1e-9 * dtheta;
  if (!ok) out.message = out.report.message;
  else if (!out.converged) out.message = "no load of this kind rotates the stage by the angle asked for";
  return out;
}

}  // namespace fact
