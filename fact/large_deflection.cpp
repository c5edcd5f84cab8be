#include "fact/large_deflection.h"

#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <sstream>

#include "fact/mechanism.h"

namespace fact {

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

// One Newton solve at a fixed load, from the current state. The unknowns are the stage's
// rotation and translation increments (world axes; R <- exp(dphi) R, t <- t + dt), then per
// carrying rod the base force and moment.
LargeDeflectionSolver::Newton LargeDeflectionSolver::newton(const RobotLoading& load) {
  std::vector<std::size_t> carrying;
  for (std::size_t i = 0; i < robot_.rods.size(); ++i)
    if (!robot_.idealActuator[i]) carrying.push_back(i);
  const auto n = static_cast<Eigen::Index>(6 + 6 * carrying.size());
  const double L = robot_.lengthScale, F = robot_.forceScale;

  // Unknowns and residuals in units of L, F and F L, so that one tolerance fits all rows.
  Eigen::VectorXd unknownScale(n), residualScale(n);
  unknownScale.head<6>() << 1, 1, 1, L, L, L;
  residualScale.head<6>() << 1 / F, 1 / F, 1 / F, 1 / (F * L), 1 / (F * L), 1 / (F * L);
  for (std::size_t k = 0; k < carrying.size(); ++k) {
    const auto o = static_cast<Eigen::Index>(6 + 6 * k);
    unknownScale.segment<6>(o) << F, F, F, F * L, F * L, F * L;
    residualScale.segment<6>(o) << 1 / L, 1 / L, 1 / L, 1, 1, 1;
  }

  const auto evaluate = [&](const RobotEquilibrium& s, Eigen::VectorXd& r, Eigen::MatrixXd* J) {
    r.setZero(n);
    if (J) J->setZero(n, n);
    const Mat3& Rs = s.stage.rotation();
    const Vec3& ts = s.stage.translation();
    Vec3 f = Vec3::Zero(), tau = Vec3::Zero();  // net wrench on the stage, about the origin
    for (std::size_t k = 0; k < carrying.size(); ++k) {
      const std::size_t i = carrying[k];
      const Rod rod = loadedRod(robot_.rods[i], load, i);
      const RodActuation& a = load.actuation[i];
      // The tip's derivatives only when the Jacobian is wanted: a line-search trial needs the
      // residual alone (the same tip, bit for bit, at a fifth of the cost).
      RodTipJacobian tj;
      if (J)
        tj = integrateRodWithJacobian(rod, a, s.baseForce[i], s.baseMoment[i]);
      else
        tj.tip = integrateRod(rod, a, s.baseForce[i], s.baseMoment[i]);
      const RodNode& tip = tj.tip;
      const Vec3 attach = Rs * (rod.tipAtRest() - Vec3::Zero()) + ts;
      const Mat3 targetFrame = Rs * rod.frame;
      const auto o = static_cast<Eigen::Index>(6 + 6 * k);
      r.segment<3>(o) = tip.position - attach;
      r.segment<3>(o + 3) = frameError(tip.frame, targetFrame);
      // The rod pushes on the stage with -n(l), and -m(l) about its tip.
      f -= tip.force;
      tau -= tip.moment + tip.position.cross(tip.force);
      if (!J) continue;
      const Mat3 A = tip.frame * targetFrame.transpose();
      J->block<3, 6>(o, o) = tj.d.topRows<3>();
      J->block<3, 6>(o + 3, o) = 0.5 * traceMinus(A) * tj.d.middleRows<3>(3);
      J->block<3, 3>(o, 0) = skew(Rs * rod.tipAtRest());
      J->block<3, 3>(o, 3) = -Mat3::Identity();
      J->block<3, 3>(o + 3, 0) = -0.5 * traceMinus(A.transpose());
      const Eigen::Matrix<double, 3, 6> dp = tj.d.topRows<3>(), dn = tj.d.middleRows<3>(6), dm = tj.d.bottomRows<3>();
      J->block<3, 6>(0, o) = -dn;
      J->block<3, 6>(3, o) = -dm + skew(tip.force) * dp - skew(tip.position) * dn;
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
    if (J) {
      J->block<3, 3>(0, 0) += -skew(ff);
      J->block<3, 3>(3, 0) += -skew(fm) - skew(ts) * skew(ff) + skew(load.deadForce) * skew(Rs * load.deadPoint);
      J->block<3, 3>(3, 3) += -skew(ff) - skew(load.deadForce);
    }
  };

  const auto scaledNorm = [&](const Eigen::VectorXd& r) {
    // A NaN would slip through a max-norm; a non-finite residual is no equilibrium.
    return r.allFinite() ? r.cwiseProduct(residualScale).lpNorm<Eigen::Infinity>() : std::numeric_limits<double>::infinity();
  };
  const auto step = [&](const RobotEquilibrium& s, const Eigen::VectorXd& dx, double alpha) {
    RobotEquilibrium t = s;
    const Vec3 dphi = alpha * dx.head<3>();
    t.stage = RigidTransform(exp(Twist(dphi, Vec3::Zero())).rotation() * s.stage.rotation(), s.stage.translation() + alpha * dx.segment<3>(3));
    for (std::size_t k = 0; k < carrying.size(); ++k) {
      const auto o = static_cast<Eigen::Index>(6 + 6 * k);
      t.baseForce[carrying[k]] += alpha * dx.segment<3>(o);
      t.baseMoment[carrying[k]] += alpha * dx.segment<3>(o + 3);
    }
    return t;
  };

  Newton out;
  Eigen::VectorXd r;
  Eigen::MatrixXd J;
  RobotEquilibrium s = state_;
  evaluate(s, r, &J);
  double norm = scaledNorm(r);
  int polish = 0;
  double lastNorm = std::numeric_limits<double>::infinity();
  for (int it = 0; it < options_.maxNewtonIterations; ++it) {
    if (!std::isfinite(norm)) break;
    if (norm <= options_.tolerance) {
      out.converged = true;
      // Within tolerance; go on while Newton still gains (quadratically, one step or two
      // reach round-off), so that a tiny load's motion is as exact as a large one's.
      if (polish++ >= 3 || norm > 0.25 * lastNorm || norm == 0.0) break;
    }
    lastNorm = norm;
    const Eigen::MatrixXd Js = residualScale.asDiagonal() * J * unknownScale.asDiagonal();
    Eigen::PartialPivLU<Eigen::MatrixXd> lu(Js);
    // A stage that the rods leave free in some direction (every leg an ideal actuator,
    // say) makes the scaled Jacobian singular: no Newton step exists.
    const Eigen::VectorXd pivots = lu.matrixLU().diagonal().cwiseAbs();
    if (!(pivots.minCoeff() > 1e-13 * pivots.maxCoeff())) {
      out.singular = true;
      break;
    }
    const Eigen::VectorXd dx = unknownScale.cwiseProduct(lu.solve(Eigen::VectorXd(-residualScale.cwiseProduct(r))));
    if (!dx.allFinite()) break;
    ++out.iterations;
    // Backtrack until the scaled residual drops (the first trial is the full Newton step).
    double alpha = 1.0, trialNorm = 0.0;
    RobotEquilibrium trial;
    Eigen::VectorXd tr;
    for (int back = 0; back < 12; ++back, alpha *= 0.5) {
      trial = step(s, dx, alpha);
      evaluate(trial, tr, nullptr);
      trialNorm = scaledNorm(tr);
      if (std::isfinite(trialNorm) && trialNorm < norm) break;
    }
    if (!(std::isfinite(trialNorm) && trialNorm < norm)) {
      // No decrease: at round-off already, or a direction that leads nowhere.
      out.converged = out.converged || norm <= 1e3 * options_.tolerance;
      break;
    }
    s = trial;
    evaluate(s, r, &J);
    norm = scaledNorm(r);
  }
  if (!out.converged && std::isfinite(norm) && norm <= options_.tolerance) out.converged = true;
  out.residual = norm;
  if (out.converged) state_ = s;
  return out;
}

RobotSolveReport LargeDeflectionSolver::solve(const RobotLoading& target) {
  RobotSolveReport report;
  const RobotLoading start = loading_;
  double reached = 0.0, h = 1.0;
  RobotEquilibrium previous = state_;
  bool havePrevious = false;
  double previousStep = 0.0;
  while (reached < 1.0) {
    const double next = std::min(1.0, reached + h);
    const RobotLoading load = RobotLoading::between(start, target, next);
    const RobotEquilibrium before = state_;
    // Secant predictor along the load path once two equilibria are known.
    if (havePrevious && previousStep > 0.0) {
      const double ratio = (next - reached) / previousStep;
      RobotEquilibrium guess = state_;
      const Vec3 dphi = rotationLog(state_.stage.rotation() * previous.stage.rotation().transpose());
      guess.stage = RigidTransform(exp(Twist(ratio * dphi, Vec3::Zero())).rotation() * state_.stage.rotation(),
                                   state_.stage.translation() + ratio * (state_.stage.translation() - previous.stage.translation()));
      for (std::size_t i = 0; i < guess.baseForce.size(); ++i) {
        guess.baseForce[i] += ratio * (state_.baseForce[i] - previous.baseForce[i]);
        guess.baseMoment[i] += ratio * (state_.baseMoment[i] - previous.baseMoment[i]);
      }
      state_ = guess;
    }
    const Newton nw = newton(load);
    report.iterations += nw.iterations;
    if (nw.converged) {
      previous = before;
      havePrevious = true;
      previousStep = next - reached;
      reached = next;
      loading_ = load;
      report.residual = nw.residual;
      ++report.loadSteps;
      if (nw.iterations <= 4) h = std::min(1.0, 2.0 * h);
      continue;
    }
    state_ = before;
    // Singular where the solve starts, before any step: the stage is free there.
    if (nw.singular && nw.iterations == 0 && reached == 0.0) {
      report.message = "the rods that are not ideal actuators leave the stage free in some direction, so these loads have no equilibrium "
                       "(Eq. (10)'s ideal actuators add no stiffness; model the driven legs as rods)";
      break;
    }
    h *= 0.5;
    if (h < options_.minLoadStep) {
      std::ostringstream why;
      why.precision(4);
      why << "did not converge at " << 100.0 * next << " % of the load step (equilibrium reached up to " << 100.0 * reached
          << " %): the load may be past a limit point or a buckling load, where no nearby equilibrium exists";
      report.message = why.str();
      break;
    }
  }
  report.converged = reached >= 1.0;
  report.loadReached = reached;
  finishLegs();
  return report;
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
