#include "app/model/workspace.h"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>

#include "fact/workspace.h"

namespace app {

namespace {

bool chambered(const Scene& scene, std::size_t i) {
  return i < scene.tcas.size() && scene.tcas[i].hasChambers && scene.mechanism.constraints[i].kind == fact::ConstraintKind::Tca;
}

// The range a chamber's pressure may take: its calibration's table (a TCA without one has none).
std::optional<std::pair<double, double>> pressureRange(const Scene& scene, std::size_t i) {
  const std::string& name = scene.tcas[i].calibration;
  for (const CalibrationSpec& c : scene.calibrations)
    if (c.name == name && !c.points.empty()) return std::make_pair(c.points.front().pressure, c.points.back().pressure);
  return std::nullopt;
}

std::string rangeText(const Scene& scene, Dimension d, double lo, double hi) {
  const std::string unit = scene.units.label(d);
  return fmt::format("{:.6g} to {:.6g} {}", scene.units.fromSi(lo, d), scene.units.fromSi(hi, d), unit);
}

}  // namespace

std::vector<std::string> workspaceActuators(const Scene& scene) {
  std::vector<std::string> out;
  const auto& cs = scene.mechanism.constraints;
  for (std::size_t i = 0; i < cs.size(); ++i) {
    if (chambered(scene, i)) {
      const auto r = pressureRange(scene, i);
      const std::string range = r ? rangeText(scene, Dimension::Pressure, r->first, r->second) : "no calibration";
      out.push_back(fmt::format("{}: its three chambers alike ({})", cs[i].name, range));
      for (int k = 1; k <= 3; ++k) out.push_back(fmt::format("{}.chamber{}: one chamber ({})", cs[i].name, k, range));
    } else if (cs[i].active) {
      out.push_back(fmt::format("{}: its load (a force, {})", cs[i].name, scene.units.label(Dimension::Force)));
    }
  }
  for (const ActuationSpec& s : scene.actuation)
    if (s.mode == ActuationSpec::Mode::Pressures) out.push_back(fmt::format("{}: the entry's pressures scaled by a number (1: as written)", s.name));
  return out;
}

namespace {

std::string actuatorList(const Scene& scene) {
  std::string s;
  for (const std::string& a : workspaceActuators(scene)) s += "\n  " + a;
  return s;
}

// "NAME=a:b" split at the last '=' (a name may hold one; a range holds none).
WorkspaceAxis parseAxis(const Scene& scene, const std::string& text) {
  const std::size_t eq = text.rfind('=');
  if (eq == std::string::npos || eq == 0)
    throw UnitError(fmt::format("--actuate '{}': expected NAME=a:b (a range of the actuator NAME); this scene's actuators:{}", text, actuatorList(scene)));
  const std::string name = text.substr(0, eq), range = text.substr(eq + 1);
  const std::size_t colon = range.find(':');
  if (colon == std::string::npos || range.find(':', colon + 1) != std::string::npos)
    throw UnitError(fmt::format("--actuate {}: '{}' is not a range a:b", name, range));
  WorkspaceAxis axis;
  axis.name = name;
  const auto& cs = scene.mechanism.constraints;
  bool found = false;
  for (std::size_t i = 0; i < cs.size() && !found; ++i) {
    if (chambered(scene, i)) {
      if (name == cs[i].name) {
        axis.kind = WorkspaceAxis::Kind::Chambers;
        axis.weight = {1.0, 1.0, 1.0};
        found = true;
      }
      for (std::size_t k = 0; k < 3 && !found; ++k)
        if (name == fmt::format("{}.chamber{}", cs[i].name, k + 1)) {
          axis.kind = WorkspaceAxis::Kind::Chambers;
          axis.weight = {0.0, 0.0, 0.0};
          axis.weight[k] = 1.0;
          found = true;
        }
    } else if (cs[i].active && name == cs[i].name) {
      axis.kind = WorkspaceAxis::Kind::Force;
      axis.load = 0;
      found = true;
    }
    if (found) axis.constraint = i;
  }
  for (std::size_t e = 0; e < scene.actuation.size() && !found; ++e)
    if (scene.actuation[e].mode == ActuationSpec::Mode::Pressures && scene.actuation[e].name == name) {
      axis.kind = WorkspaceAxis::Kind::Pattern;
      axis.constraint = scene.actuation[e].constraint;
      axis.weight = scene.actuation[e].pressures;
      found = true;
    }
  if (!found) throw UnitError(fmt::format("--actuate {}: this scene has no actuator '{}'; its actuators:{}", text, name, actuatorList(scene)));
  const Dimension d = axis.dimension();
  const auto quantity = [&](const std::string& q, const char* which) {
    try {
      return parseQuantity(q, d, scene.units);
    } catch (const UnitError& err) {
      throw UnitError(fmt::format("--actuate {}: the range's {} bound: {}", name, which, err.what()));
    }
  };
  axis.lo = quantity(range.substr(0, colon), "lower");
  axis.hi = quantity(range.substr(colon + 1), "upper");
  if (!(axis.lo <= axis.hi)) throw UnitError(fmt::format("--actuate {}: the range {} runs backwards (give it low:high)", name, range));
  if (axis.kind != WorkspaceAxis::Kind::Force) {
    const auto r = pressureRange(scene, axis.constraint);
    if (!r) throw UnitError(fmt::format("--actuate {}: the TCA '{}' has no calibration to turn pressures into forces", name, cs[axis.constraint].name));
    for (double v : {axis.lo, axis.hi})
      for (double w : axis.weight) {
        const double p = w * v;
        if (p < r->first - 1e-12 * std::abs(r->second) || p > r->second + 1e-12 * std::abs(r->second))
          throw UnitError(fmt::format("--actuate {}: a chamber's pressure would be {:.6g} {}, outside the calibration '{}' ({})", name,
                                      scene.units.fromSi(p, Dimension::Pressure), scene.units.label(Dimension::Pressure), scene.tcas[axis.constraint].calibration,
                                      rangeText(scene, Dimension::Pressure, r->first, r->second)));
      }
  }
  return axis;
}

}  // namespace

std::vector<WorkspaceAxis> workspaceAxes(const Scene& scene, const std::vector<std::string>& actuate) {
  std::vector<WorkspaceAxis> axes;
  if (actuate.empty()) {
    const auto& cs = scene.mechanism.constraints;
    for (std::size_t i = 0; i < cs.size(); ++i) {
      if (!chambered(scene, i)) continue;
      const auto r = pressureRange(scene, i);
      if (!r) continue;
      // At an operating point, the pressures around it that the table holds on both sides.
      double lo = r->first, hi = r->second;
      if (const auto p0 = scene.tcas[i].operatingPressure) {
        const double half = std::min(*p0 - lo, hi - *p0);
        lo = *p0 - half;
        hi = *p0 + half;
      }
      for (std::size_t k = 0; k < 3; ++k) {
        WorkspaceAxis a;
        a.name = fmt::format("{}.chamber{}", cs[i].name, k + 1);
        a.constraint = i;
        a.weight[k] = 1.0;
        a.lo = lo;
        a.hi = hi;
        axes.push_back(a);
      }
    }
    if (axes.empty())
      throw UnitError("workspace: the scene has no TCA with chambers and a calibration to sweep by default: name the actuators with --actuate NAME=a:b; its actuators:" +
                      actuatorList(scene));
    return axes;
  }
  for (const std::string& t : actuate) axes.push_back(parseAxis(scene, t));
  // A chamber (or a load) is driven by one axis at most.
  for (std::size_t a = 0; a < axes.size(); ++a)
    for (std::size_t b = 0; b < a; ++b) {
      if (axes[a].constraint != axes[b].constraint) continue;
      bool shared = axes[a].kind == WorkspaceAxis::Kind::Force && axes[b].kind == WorkspaceAxis::Kind::Force;
      for (std::size_t k = 0; k < 3; ++k) shared = shared || (axes[a].weight[k] != 0.0 && axes[b].weight[k] != 0.0);
      if (shared) throw UnitError(fmt::format("--actuate {}: it drives what --actuate {} drives already; name each chamber once", axes[a].name, axes[b].name));
    }
  return axes;
}

Workspace::Workspace(const Scene& scene, const fact::Analysis& a, const ModelOptions& model, WorkspaceOptions options)
    : scene_(scene), analysis_(a), model_(model), options_(std::move(options)), lengthScale_(scene.mechanism.lengthScale()) {
  const int d = static_cast<int>(options_.axes.size());
  if (d == 0) throw UnitError("workspace: no actuator to sweep");
  if (options_.grid > 0) {
    if (options_.grid < 2) throw UnitError("--grid: at least 2 levels per axis (its two bounds)");
    const double n = std::pow(static_cast<double>(options_.grid), d);
    if (n > 1e7) throw UnitError(fmt::format("--grid {}: {} axes make {:.3g} samples, more than 10,000,000; use --samples N", options_.grid, d, n));
    order_ = fact::serpentineOrder(options_.grid, d);
  } else {
    if (options_.samples == 0) throw UnitError("--samples: at least one sample");
    if (options_.samples > 100000000) throw UnitError("--samples: at most 100,000,000 in one run (cut it into parts with --shard K/N)");
    if (options_.corners && d < 40 && (std::size_t{1} << d) <= options_.samples / 2) corners_ = std::size_t{1} << d;
    order_ = fact::hilbertOrder(options_.samples, d, [this](std::size_t i, int) { return unitPoint(i); });
  }
}

Workspace::~Workspace() = default;

Eigen::VectorXd Workspace::unitPoint(std::size_t i) const {
  const auto d = static_cast<Eigen::Index>(options_.axes.size());
  Eigen::VectorXd u(d);
  if (options_.grid > 0) {
    std::size_t rest = i;
    for (Eigen::Index k = 0; k < d; ++k) {
      u[k] = static_cast<double>(rest % static_cast<std::size_t>(options_.grid)) / (options_.grid - 1);
      rest /= static_cast<std::size_t>(options_.grid);
    }
  } else if (i < corners_) {
    for (Eigen::Index k = 0; k < d; ++k) u[k] = static_cast<double>((i >> k) & 1u);
  } else {
    u = fact::kroneckerPoint(i - corners_, static_cast<int>(d));
  }
  return u;
}

Eigen::VectorXd Workspace::values(std::size_t i) const {
  const auto d = static_cast<Eigen::Index>(options_.axes.size());
  const Eigen::VectorXd u = unitPoint(i);
  Eigen::VectorXd v(d);
  for (Eigen::Index k = 0; k < d; ++k) {
    const WorkspaceAxis& a = options_.axes[static_cast<std::size_t>(k)];
    // Exactly the bounds at u = 0 and 1.
    v[k] = u[k] == 1.0 ? a.hi : a.lo + u[k] * (a.hi - a.lo);
  }
  return v;
}

std::vector<std::size_t> Workspace::walk(std::size_t b) const {
  const std::size_t first = b * kWorkspaceBlock, last = std::min(size(), first + kWorkspaceBlock);
  std::vector<std::size_t> left(order_.begin() + static_cast<std::ptrdiff_t>(first), order_.begin() + static_cast<std::ptrdiff_t>(last));
  if (options_.grid > 0) return left;  // a serpentine already steps one level at a time
  // The curve's order, shortened: from the block's first sample, each next one the nearest
  // of those left (in the unit box), so that each warm start moves as little as it can.
  std::vector<Eigen::VectorXd> u;
  u.reserve(left.size());
  for (std::size_t i : left) u.push_back(unitPoint(i));
  std::vector<std::size_t> out{left.front()};
  std::vector<bool> used(left.size(), false);
  used[0] = true;
  std::size_t at = 0;
  for (std::size_t step = 1; step < left.size(); ++step) {
    std::size_t best = 0;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < left.size(); ++j) {
      if (used[j]) continue;
      const double dist = (u[j] - u[at]).squaredNorm();
      if (dist < bestDistance) {
        bestDistance = dist;
        best = j;
      }
    }
    used[best] = true;
    out.push_back(left[best]);
    at = best;
  }
  return out;
}

std::unique_ptr<Workspace::Solver> Workspace::solver() const { return std::make_unique<Solver>(*this); }

std::vector<WorkspaceSample> Workspace::block(Solver& solver, std::size_t b) const {
  std::vector<WorkspaceSample> out;
  const std::size_t first = b * kWorkspaceBlock, last = std::min(size(), first + kWorkspaceBlock);
  out.reserve(last - first);
  for (std::size_t k : walk(b)) out.push_back(solver.solve(k, out.empty()));
  return out;
}

// ---------------------------------------------------------------------------------------

Workspace::Solver::Solver(const Workspace& w) : w_(w) {
  const Scene& scene = w.scene_;
  const std::size_t n = scene.mechanism.constraints.size();
  calibrations_.assign(n, nullptr);
  operatingForce_.assign(n, 0.0);
  // The large model reads the calibrations (and, for a TCA kept as a rod, matches them on
  // itself) for the linear model too: the linear workspace is the large one's tangent at rest.
  model_ = std::make_unique<LargeDeflectionModel>(scene, w.analysis_, w.model_);
  // One direction per chamber an axis drives (its force), and one per force axis.
  for (const WorkspaceAxis& a : w.options_.axes) {
    if (a.kind == WorkspaceAxis::Kind::Force) {
      directions_.push_back({a.constraint, a.load});
      continue;
    }
    for (std::size_t k = 0; k < 3; ++k)
      if (a.weight[k] != 0.0) directions_.push_back({a.constraint, k});
    if (!calibrations_[a.constraint]) {
      calibrations_[a.constraint] = &model_->calibrationFor(a.constraint);
      if (const auto p0 = scene.tcas[a.constraint].operatingPressure) operatingForce_[a.constraint] = calibrations_[a.constraint]->force(*p0);
    }
  }
  if (w.model_.model == MotionModel::Large) {
    std::vector<LargeDeflectionModel::Term> units;
    for (const Chamber& c : directions_) units.push_back({c.constraint, c.load, 1.0});
    LargeDeflectionModel::Start s = model_->startFor(units);
    // Every block starts there: without it no sample has anything to continue from.
    if (!s.converged) throw UnitError(scene.path + ": workspace: the robot finds no equilibrium to start from, " + s.message);
    basis_ = s.basis;
    start_.emplace(std::move(s.solver));
    return;
  }
  // The twist per unit load as the large model takes the leg at rest: a leg kept as a rod
  // keeps its stiffness (K_TW^-1 W), an ideal actuator is Eq. (10)'s (K_TW - K_(i))^-1 W.
  linear_.resize(6, static_cast<Eigen::Index>(directions_.size()));
  for (std::size_t k = 0; k < directions_.size(); ++k) {
    const Chamber& c = directions_[k];
    std::optional<fact::Twist> t;
    if (model_->legIsRod(c.constraint)) {
      t = w.analysis_.stiffness.solve(scene.mechanism.constraints[c.constraint].loadWrench(c.load));
    } else {
      for (const fact::LoadTwist& lt : w.analysis_.afs.loads)
        if (lt.constraint == c.constraint && lt.load == c.load) t = lt.twist;
    }
    if (!t)
      throw UnitError(fmt::format("workspace: the load of '{}' has no defined motion in the linear model (the other legs leave the stage free)",
                                  scene.mechanism.constraints[c.constraint].name));
    linear_.col(static_cast<Eigen::Index>(k)) = t->vector();
  }
}

Workspace::Solver::~Solver() = default;

Eigen::VectorXd Workspace::Solver::coordinates(const Eigen::VectorXd& values, Eigen::MatrixXd* perValue) const {
  const Scene& scene = w_.scene_;
  const auto m = static_cast<Eigen::Index>(directions_.size());
  Eigen::VectorXd alpha(m);
  if (perValue) perValue->setZero(m, values.size());
  Eigen::Index k = 0;
  for (Eigen::Index a = 0; a < values.size(); ++a) {
    const WorkspaceAxis& axis = w_.options_.axes[static_cast<std::size_t>(a)];
    if (axis.kind == WorkspaceAxis::Kind::Force) {
      alpha[k] = values[a];
      if (perValue) (*perValue)(k, a) = 1.0;
      ++k;
      continue;
    }
    const fact::PressureCalibration& cal = *calibrations_[axis.constraint];
    const TcaSpec& tca = scene.tcas[axis.constraint];
    const double span = cal.maxPressure() - cal.minPressure();
    for (std::size_t c = 0; c < 3; ++c) {
      if (axis.weight[c] == 0.0) continue;
      const double p = axis.weight[c] * values[a];
      alpha[k] = tca.chamberForce(c, cal.force(p) - operatingForce_[axis.constraint]);
      if (perValue) {
        // The table's slope, by a central difference inside it (one-sided at its ends).
        const double h = 1e-7 * span;
        const double lo = std::max(cal.minPressure(), p - h), hi = std::min(cal.maxPressure(), p + h);
        const double slope = hi > lo ? (cal.force(hi) - cal.force(lo)) / (hi - lo) : 0.0;
        (*perValue)(k, a) = tca.chamberForce(c, slope) * axis.weight[c];
      }
      ++k;
    }
  }
  return alpha;
}

namespace {

// The stage's turn about the world z axis and the tilt of its z axis: the swing-twist
// split of its rotation (twist about z, then a swing about a horizontal axis).
void tiltAndTwist(const fact::Mat3& R, double& tilt, double& twist) {
  tilt = std::acos(std::clamp(R(2, 2), -1.0, 1.0));
  const Eigen::Quaterniond q(R);
  twist = 2.0 * std::atan2(q.z(), q.w());
  if (twist > M_PI) twist -= 2 * M_PI;
  if (twist < -M_PI) twist += 2 * M_PI;
}

}  // namespace

WorkspaceSample Workspace::Solver::solve(std::size_t index, bool firstOfBlock) {
  WorkspaceSample s;
  s.index = index;
  s.actuation = w_.values(index);
  Eigen::MatrixXd perValue;
  const Eigen::VectorXd alpha = coordinates(s.actuation, &perValue);
  Eigen::Matrix<double, 6, Eigen::Dynamic> dPose;  // d[rotation; stage translation]/d(alpha)
  const bool linear = linear_.cols() > 0;
  if (linear) {
    const Eigen::Matrix<double, 6, 1> t = linear_ * alpha;
    const fact::Vec3 w = t.head<3>(), v = t.tail<3>();
    s.converged = true;
    s.warm = false;
    // The linear model's small motion: the point moves by v + w x p, the stage turns by w.
    s.pose = fact::RigidTransform(fact::exp(fact::Twist(w, fact::Vec3::Zero())).rotation(), v);
    s.point = w_.options_.point + v + w.cross(w_.options_.point);
    s.tilt = w.head<2>().norm();
    s.twist = w.z();
    dPose = linear_;
  } else {
    if (firstOfBlock || !robot_) robot_ = std::make_unique<fact::ActuatedRobot>(*start_, basis_);
    const fact::ActuatedEquilibrium e = robot_->solve(alpha);
    s.converged = e.report.converged;
    s.warm = e.warm;
    s.limitPoint = e.report.limitPoint >= 0.0;
    s.stable = e.report.stable;
    s.residual = e.report.residual;
    s.pose = robot_->stage();
    s.point = s.pose.applyToPoint(w_.options_.point);
    tiltAndTwist(s.pose.rotation(), s.tilt, s.twist);
    if (!s.converged || e.poseSensitivity.cols() == 0) return s;
    dPose = e.poseSensitivity;
    // The chosen point x = R p + t moves by dt + dphi x (x - t) (R <- exp(dphi) R, t <- t + dt).
    const fact::Vec3 arm = s.point - s.pose.translation();
    for (Eigen::Index k = 0; k < dPose.cols(); ++k) dPose.block<3, 1>(3, k) += fact::Vec3(dPose.block<3, 1>(0, k)).cross(arm);
  }
  if (linear)  // the linear model's point moves by v + w x p
    for (Eigen::Index k = 0; k < dPose.cols(); ++k) dPose.block<3, 1>(3, k) += fact::Vec3(dPose.block<3, 1>(0, k)).cross(w_.options_.point);
  // Rotation rows in lengths (times L); in the scene's length unit per its unit of each axis.
  Eigen::Matrix<double, 6, Eigen::Dynamic> J = dPose * perValue;
  J.topRows<3>() *= w_.lengthScale_;
  const UnitSystem& u = w_.scene_.units;
  J /= u.metresPerLength;
  for (Eigen::Index k = 0; k < J.cols(); ++k) {
    const Dimension d = w_.options_.axes[static_cast<std::size_t>(k)].dimension();
    if (d != Dimension::Number) J.col(k) *= u.toSi(1.0, d);
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J);
  s.singularValues = svd.singularValues();
  for (Eigen::Index k = 0; k < s.singularValues.size(); ++k) s.rank += s.singularValues[k] > kSteeredDirection * s.singularValues[0];
  if (s.rank > 0) s.condition = s.singularValues[0] / s.singularValues[s.rank - 1];
  return s;
}

Workspace::Pose Workspace::poseAt(const Eigen::VectorXd& values) const {
  Solver s(*this);
  Pose out;
  if (s.linear_.cols() > 0) {
    const Eigen::Matrix<double, 6, 1> t = s.linear_ * s.coordinates(values, nullptr);
    out.converged = true;
    out.stage = fact::RigidTransform(fact::exp(fact::Twist(fact::Vec3(t.head<3>()), fact::Vec3::Zero())).rotation(), t.tail<3>());
    return out;
  }
  fact::ActuatedRobot robot(*s.start_, s.basis_);
  out.converged = robot.solve(s.coordinates(values, nullptr)).report.converged;
  const fact::RobotEquilibrium& e = robot.equilibrium();
  out.stage = e.stage;
  out.legs = e.legs;
  return out;
}

}  // namespace app
