#include "app/model/motions.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <tuple>

#include "fact/point_twist.h"
#include "fact/screw.h"

namespace app {
namespace {

AppliedLoad applied(std::size_t constraint, std::optional<std::size_t> load, double magnitude, bool moment = false) {
  AppliedLoad l;
  l.constraint = constraint;
  l.load = load;
  l.magnitude = magnitude;
  l.moment = moment;
  return l;
}

// The AFS columns of constraint i, in load order.
std::vector<const fact::LoadTwist*> columnsOf(const fact::Analysis& a, std::size_t i) {
  std::vector<const fact::LoadTwist*> out;
  for (const auto& lt : a.afs.loads)
    if (lt.constraint == i) out.push_back(&lt);
  return out;
}

std::string whyNoMotion(const fact::Analysis& a, const fact::Constraint& c, std::size_t i) {
  for (const auto& is : a.afs.issues)
    if (is.constraint == i) return is.message;
  return "the load of constraint '" + c.name + "' has no defined motion";
}

const CalibrationSpec& calibrationSpec(const Scene& scene, const std::string& name) {
  for (const auto& c : scene.calibrations)
    if (c.name == name) return c;
  throw SceneError({scene.path, 0, 0}, "calibrations", "no calibration named '" + name + "'");
}

// The first TCA driven by calibration `name`.
std::optional<std::size_t> firstUser(const Scene& scene, const std::string& name) {
  for (std::size_t i = 0; i < scene.tcas.size(); ++i)
    if (scene.tcas[i].calibration == name) return i;
  return std::nullopt;
}

fact::PressureCalibration makeCalibration(const CalibrationSpec& spec, std::vector<double> forces) {
  std::vector<double> p;
  for (const auto& pt : spec.points) p.push_back(pt.pressure);
  for (double& f : forces) f *= spec.scale;
  try {
    return fact::PressureCalibration(p, forces, spec.outside);
  } catch (const fact::CalibrationError& e) {
    throw SceneError(spec.where, "calibrations." + spec.name, e.what());
  }
}

}  // namespace

const Motion* SceneMotions::find(const std::string& name) const {
  for (const Motion& m : motions)
    if (m.name == name) return &m;
  return nullptr;
}

std::vector<std::string> SceneMotions::failures() const {
  std::vector<std::string> out;
  for (const Motion& m : motions)
    if (m.large && !m.large->converged) out.push_back("'" + m.name + "': " + m.large->message);
  return out;
}

std::optional<fact::Twist> axialTwistPerForce(const Scene& scene, const fact::Analysis& a, std::size_t i) {
  const auto cols = columnsOf(a, i);
  if (cols.empty()) return std::nullopt;
  if (!scene.tcas[i].hasChambers) return cols.front()->twist;
  // Three unit chamber forces on lines symmetric about the axis sum to three times a unit
  // axial force, so the axial twist is their mean.
  fact::Twist sum;
  for (const auto* c : cols) sum += c->twist;
  return sum * (1.0 / static_cast<double>(cols.size()));
}

fact::PressureCalibration resolveCalibration(const Scene& scene, const fact::Analysis& a, const std::string& name) {
  const CalibrationSpec& spec = calibrationSpec(scene, name);
  std::vector<double> f;
  for (const auto& pt : spec.points) {
    if (!pt.matchRotation) {
      f.push_back(pt.force);
      continue;
    }
    // The force that gives this rotation on the first constraint driven by the calibration.
    const std::optional<std::size_t> user = firstUser(scene, name);
    const std::optional<fact::Twist> perForce = user ? axialTwistPerForce(scene, a, *user) : std::nullopt;
    if (!perForce || perForce->angular().norm() == 0.0)
      throw SceneError(spec.where, "calibrations." + name, "match_rotation needs a TCA using this calibration whose axial force rotates the stage");
    f.push_back(pt.rotation / perForce->angular().norm());
  }
  return makeCalibration(spec, f);
}

std::pair<double, double> chamberForceRange(const fact::PressureCalibration& cal, std::optional<double> maxPressure) {
  const double pmax = maxPressure ? std::min(*maxPressure, cal.maxPressure()) : cal.maxPressure();
  // A chamber carries a third of the TCA's force; below the table's first pressure the
  // calibration says nothing, so no force is asked of it there.
  return {cal.force(cal.minPressure()) / 3.0, cal.force(std::max(pmax, cal.minPressure())) / 3.0};
}

ChamberSolve solveChambers(const Scene& scene, const fact::Analysis& a, const fact::Twist& desired, std::optional<double> maxPressure) {
  const auto n = static_cast<Eigen::Index>(a.afs.loads.size());
  Eigen::VectorXd lo = Eigen::VectorXd::Constant(n, -INFINITY), hi = Eigen::VectorXd::Constant(n, INFINITY);
  std::vector<std::optional<fact::PressureCalibration>> cals(scene.mechanism.constraints.size());
  bool anyChambers = false;
  for (std::size_t i = 0; i < scene.tcas.size(); ++i)
    if (scene.tcas[i].hasChambers && !scene.tcas[i].calibration.empty()) {
      cals[i] = resolveCalibration(scene, a, scene.tcas[i].calibration);
      anyChambers = true;
    }
  if (!anyChambers) throw SceneError({scene.path, 0, 0}, "constraints", "no TCA has chambers: and a calibration:, so there are no pressures to solve for");
  // At an operating point each chamber already pushes with its force there: the unknowns
  // are the changes from it, which may be negative (a chamber let down), within what the
  // calibration allows on either side.
  Eigen::VectorXd base = Eigen::VectorXd::Zero(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const std::size_t i = a.afs.loads[static_cast<std::size_t>(k)].constraint;
    const auto& cal = cals[i];
    if (!cal) continue;
    const TcaSpec& tca = scene.tcas[i];
    const std::size_t chamber = a.afs.loads[static_cast<std::size_t>(k)].load;
    std::tie(lo[k], hi[k]) = chamberForceRange(*cal, maxPressure);
    lo[k] *= tca.forceScale[chamber];
    hi[k] *= tca.forceScale[chamber];
    if (tca.operatingPressure) base[k] = tca.chamberForce(chamber, cal->force(*tca.operatingPressure));
    lo[k] -= base[k];
    hi[k] -= base[k];
  }
  ChamberSolve out{fact::solveBoundedLoads(a.afs, desired, lo, hi), {}};
  const fact::BoundedLoadSolution& s = out.solution;
  for (Eigen::Index k = 0; k < n; ++k) {
    const fact::LoadTwist& lt = a.afs.loads[static_cast<std::size_t>(k)];
    AppliedLoad l = applied(lt.constraint, lt.load, base[k] + s.magnitudes[k]);
    l.atBound = std::find(s.atBound.begin(), s.atBound.end(), static_cast<std::size_t>(k)) != s.atBound.end();
    if (const auto& cal = cals[lt.constraint])
      l.pressure = cal->pressure(3.0 * (base[k] + std::clamp(s.magnitudes[k], lo[k], hi[k])) / scene.tcas[lt.constraint].forceScale[lt.load]);
    if (const auto& p0 = scene.tcas[lt.constraint].operatingPressure) {
      l.operatingPressure = *p0;
      l.change = s.magnitudes[k];
    }
    out.loads.push_back(l);
  }
  return out;
}

// ---------------------------------------------------------------------------------------
// The large-deflection model of a scene.

struct LargeDeflectionModel::Solvers {
  // One solver per set of ideal-actuator legs (they change the unknowns).
  std::map<std::vector<bool>, fact::LargeDeflectionSolver> byLegs;
  // Under gravity, the robot at rest sagging under its weight, per set of legs.
  std::map<std::vector<bool>, fact::RobotSolveReport> sagReport;
  std::map<std::vector<bool>, fact::RigidTransform> sag;
};

LargeDeflectionModel::LargeDeflectionModel(const Scene& scene, const fact::Analysis& a, const ModelOptions& options)
    : scene_(scene), analysis_(a), options_(options), rods_(fact::robotRods(scene.mechanism, options.segments)), solvers_(std::make_unique<Solvers>()) {}

LargeDeflectionModel::~LargeDeflectionModel() = default;

bool LargeDeflectionModel::legIsRod(std::size_t i) const {
  switch (options_.activeLegs) {
    case ActiveLegModel::Rod: return true;
    case ActiveLegModel::Actuator: return false;
    case ActiveLegModel::Auto: break;
  }
  return scene_.mechanism.constraints[i].kind == fact::ConstraintKind::Tca;
}

std::string LargeDeflectionModel::describe(const ModelOptions& options) {
  return fmt::format("large deflection: every leg a Kirchhoff rod (extensible, unshearable, large rotations; RK4 shooting with {} steps per rod), "
                     "solved with the rigid stage by Newton's method and load continuation",
                     options.segments);
}

LargeDeflectionModel::Setup LargeDeflectionModel::setupFor(const std::vector<Term>& terms) {
  Setup s;
  s.idealActuator.assign(rods_.rods.size(), false);
  for (const Term& t : terms) s.idealActuator[t.constraint] = !legIsRod(t.constraint);
  s.rods = rods_;
  s.rods.idealActuator = s.idealActuator;
  auto it = solvers_->byLegs.find(s.idealActuator);
  if (it == solvers_->byLegs.end()) {
    fact::RobotSolverOptions o;
    o.followSnapThrough = options_.followSnapThrough;
    it = solvers_->byLegs.emplace(s.idealActuator, fact::LargeDeflectionSolver(s.rods, o)).first;
  }
  s.solver = &it->second;
  return s;
}

fact::RobotLoading LargeDeflectionModel::loadingOf(const std::vector<Term>& terms, const fact::RobotRods& rods) const {
  fact::RobotLoading loading = fact::RobotLoading::none(rods.rods.size());
  for (const Term& t : terms) fact::addLoad(loading, scene_.mechanism, rods, t.constraint, t.load, t.magnitude);
  return loading;
}

std::vector<LargeDeflectionModel::Term> LargeDeflectionModel::operatingTerms() {
  std::vector<Term> out;
  for (std::size_t i = 0; i < scene_.tcas.size(); ++i)
    if (scene_.tcas[i].operatingPressure) {
      const double f = calibrationFor(i).force(*scene_.tcas[i].operatingPressure);
      for (std::size_t k = 0; k < 3; ++k) out.push_back({i, k, scene_.tcas[i].chamberForce(k, f)});
    }
  return out;
}

std::optional<fact::RobotLoading> LargeDeflectionModel::baseLoading(const fact::RobotRods& rods) {
  const bool heavy = !scene_.mechanism.gravity.isZero(0.0);
  const std::vector<Term> operating = operatingTerms();
  if (!heavy && operating.empty()) return std::nullopt;
  fact::RobotLoading base = heavy ? fact::gravityLoading(scene_.mechanism) : fact::RobotLoading::none(rods.rods.size());
  if (!operating.empty()) base = fact::sumOf(base, loadingOf(operating, rods));
  return base;
}

LargeMotion LargeDeflectionModel::solve(const std::vector<Term>& terms, bool warm) {
  // The legs an operating point drives are set up as driven, whatever this motion drives.
  std::vector<Term> all = operatingTerms();
  const bool operating = !all.empty();
  all.insert(all.end(), terms.begin(), terms.end());
  const Setup setup = setupFor(all);
  const std::vector<bool>& ideal = setup.idealActuator;
  fact::LargeDeflectionSolver& solver = *setup.solver;
  // Gravity: motions are measured from the robot sagging under its own weight, as an
  // experiment measures them from the unpressurised robot; at an operating point, from the
  // pose the robot holds there.
  const bool heavy = !scene_.mechanism.gravity.isZero(0.0);
  const std::optional<fact::RobotLoading> base = baseLoading(setup.rods);
  if (base && !solvers_->sag.count(ideal)) {
    solver.reset();
    const fact::RobotSolveReport sr = solver.solve(*base);
    solvers_->sagReport[ideal] = sr;
    solvers_->sag[ideal] = solver.equilibrium().stage;
    warm = false;
  }
  if (!warm) solver.reset();
  fact::RobotLoading loading = loadingOf(terms, setup.rods);
  if (base) loading = fact::sumOf(*base, loading);
  fact::RobotSolveReport r = solver.solve(loading);
  if (base && !solvers_->sagReport[ideal].converged) {
    r.converged = false;
    r.message = std::string(operating ? "at the operating point alone: " : "under its own weight alone: ") + solvers_->sagReport[ideal].message;
  }

  LargeMotion out;
  out.converged = r.converged;
  out.message = r.message;
  out.loadReached = r.loadReached;
  out.iterations = r.iterations;
  out.loadSteps = r.loadSteps;
  out.residual = r.residual;
  out.stable = r.stable;
  out.lowestStiffness = r.lowestStiffness;
  if (r.limitPoint >= 0.0) out.limitPoint = r.limitPoint;
  out.equilibrium = solver.equilibrium();
  out.idealActuator = ideal;
  const fact::RigidTransform rest = base ? solvers_->sag[ideal] : fact::RigidTransform();
  if (operating) out.operatingPose = rest;
  else if (heavy) out.sag = rest;
  out.screw = fact::log(out.equilibrium.stage * rest.inverse());
  // The paper's script on the scene's own measured points (the FEA posts), so that the
  // large-deflection motion is read exactly as the measurement was; else a frame at the
  // reference point, whose translation is then that point's displacement.
  if (!scene_.measured.empty()) {
    out.points = scene_.measured.front().before;
  } else {
    const fact::Vec3 c = scene_.mechanism.referencePoint;
    const double l = 0.5 * scene_.mechanism.lengthScale();
    out.points = {c, c + l * fact::Vec3::UnitX(), c + l * fact::Vec3::UnitY()};
  }
  fact::StagePoints before, moved;
  for (std::size_t k = 0; k < 3; ++k) {
    before[k] = rest.applyToPoint(out.points[k]);
    moved[k] = out.equilibrium.stage.applyToPoint(out.points[k]);
  }
  out.threePoint = fact::displacementTwist(before, moved);
  return out;
}

LargeDeflectionModel::Start LargeDeflectionModel::startFor(const std::vector<Term>& units) {
  std::vector<Term> all = operatingTerms();
  all.insert(all.end(), units.begin(), units.end());
  const Setup setup = setupFor(all);
  Start s{*setup.solver, {}, true, ""};
  s.solver.reset();
  const std::optional<fact::RobotLoading> base = baseLoading(setup.rods);
  s.basis.base = base ? *base : fact::RobotLoading::none(setup.rods.rods.size());
  if (base) {
    const fact::RobotSolveReport r = s.solver.solve(*base);
    s.converged = r.converged;
    if (!r.converged) s.message = std::string(operatingTerms().empty() ? "under its own weight alone: " : "at the operating point alone: ") + r.message;
  }
  for (const Term& t : units) s.basis.directions.push_back(loadingOf({t}, setup.rods));
  return s;
}

LargeMotion LargeDeflectionModel::matchRotation(const std::vector<Term>& unit, double dtheta, double guess, double& magnitude) {
  // Solve once at the guess to get the solver for these legs, then match from there.
  std::vector<Term> scaled = unit;
  for (Term& t : scaled) t.magnitude *= guess;
  LargeMotion first = solve(scaled);
  if (!first.converged) return first;
  std::vector<Term> all = operatingTerms();
  all.insert(all.end(), unit.begin(), unit.end());
  const Setup setup = setupFor(all);  // the solver `first` left at its equilibrium
  const std::optional<fact::RobotLoading> base = baseLoading(setup.rods);
  const fact::RotationMatch m = fact::matchRotation(*setup.solver, loadingOf(unit, setup.rods), dtheta, guess, base ? &*base : nullptr, first.base());
  magnitude = m.magnitude;
  // Re-solve from rest at the matched load, so the result does not depend on the path.
  scaled = unit;
  for (Term& t : scaled) t.magnitude *= m.magnitude;
  LargeMotion out = solve(scaled);
  out.iterations += first.iterations + m.report.iterations;
  if (!m.converged) {
    out.converged = false;
    out.message = m.message;
  }
  return out;
}

const fact::PressureCalibration& LargeDeflectionModel::calibrationFor(std::size_t i) {
  const std::string& name = scene_.tcas[i].calibration;
  const bool rod = legIsRod(i);
  const std::string key = name + (rod ? "#rod" : "#actuator");
  if (auto it = calibrations_.find(key); it != calibrations_.end()) return it->second;
  if (!rod) return calibrations_.emplace(key, resolveCalibration(scene_, analysis_, name)).first->second;
  // A TCA kept as a rod is driven from inside by its chambers: the calibration must give
  // their blocked force (the TCA held at its rest length), or match a rotation on this model.
  const CalibrationSpec& spec = calibrationSpec(scene_, name);
  std::vector<double> forces;
  for (std::size_t k = 0; k < spec.points.size(); ++k) {
    const CalibrationSpec::Point& pt = spec.points[k];
    if (pt.blockedForce) {
      forces.push_back(*pt.blockedForce);
      continue;
    }
    if (!pt.matchRotation)
      throw SceneError(spec.where, fmt::format("calibrations.{}.points[{}].blocked_force", name, k),
                       "a TCA modelled as a rod (large deflection) is driven by its chambers' blocked force: give blocked_force or match_rotation for "
                       "this point, or model the actuated legs as ideal actuators (--active-legs actuator)");
    const std::size_t user = *firstUser(scene_, name);
    const std::optional<fact::Twist> perForce = axialTwistPerForce(scene_, analysis_, user);
    if (!perForce || perForce->angular().norm() == 0.0)
      throw SceneError(spec.where, "calibrations." + name, "match_rotation needs a TCA using this calibration whose axial force rotates the stage");
    std::vector<Term> unit;
    for (std::size_t j = 0; j < 3; ++j) unit.push_back({user, j, 1.0 / 3.0});
    double f = 0.0;
    const LargeMotion m = matchRotation(unit, pt.rotation, pt.rotation / perForce->angular().norm(), f);
    if (!m.converged)
      throw SceneError(spec.where, fmt::format("calibrations.{}.points[{}].match_rotation", name, k),
                       "the large-deflection model finds no chamber force that rotates the stage by this angle: " + m.message);
    forces.push_back(f);
  }
  return calibrations_.emplace(key, makeCalibration(spec, forces)).first->second;
}

LargeDeflectionModel::TwistSolve LargeDeflectionModel::solveForTwist(const fact::Twist& desired, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi) {
  // This model's twist per unit load at rest: a rod leg's own stiffness resists its load.
  fact::ActiveFreedomSpace afs = analysis_.afs;
  for (fact::LoadTwist& lt : afs.loads)
    if (legIsRod(lt.constraint))
      if (const auto t = analysis_.stiffness.solve(scene_.mechanism.constraints[lt.constraint].loadWrench(lt.load))) lt.twist = *t;
  const double s = afs.span.lengthScale;
  const double size = fact::scaled(desired, s).norm();
  TwistSolve out;
  fact::Twist target = desired;
  for (int it = 0; it < 12; ++it) {
    const fact::BoundedLoadSolution b = fact::solveBoundedLoads(afs, target, lo, hi);
    out.terms.clear();
    for (std::size_t k = 0; k < afs.loads.size(); ++k) out.terms.push_back({afs.loads[k].constraint, afs.loads[k].load, b.magnitudes[static_cast<Eigen::Index>(k)]});
    out.motion = solve(out.terms);
    out.corrections = it;
    const fact::Twist error = desired - out.motion.screw;
    out.relativeResidual = size > 0 ? fact::scaled(error, s).norm() / size : 0.0;
    if (!out.motion.converged || out.relativeResidual <= 1e-6) break;
    // Where the bounds hold a load back, the correction cannot help; stop once it stalls.
    if (it > 0 && b.relativeResidual > 1e-6 && !b.atBound.empty()) break;
    target = target + error;
  }
  out.reachable = out.motion.converged && out.relativeResidual <= 1e-6;
  return out;
}

std::vector<LargeDeflectionModel::Term> LargeDeflectionModel::chamberTerms(std::size_t i, const std::array<double, 3>& pressures) {
  const fact::PressureCalibration& cal = calibrationFor(i);
  const std::optional<double> p0 = scene_.tcas[i].operatingPressure;
  std::vector<Term> out;
  for (std::size_t k = 0; k < 3; ++k) out.push_back({i, k, scene_.tcas[i].chamberForce(k, cal.force(pressures[k]) - (p0 ? cal.force(*p0) : 0.0))});
  return out;
}

// ---------------------------------------------------------------------------------------

namespace {

// What the large model's loads mean for a leg, for reports.
std::string largeLoadMeaning(const LargeDeflectionModel& model, std::size_t i) {
  return model.legIsRod(i) ? "internal actuation of the leg as a rod (a blocked force: the leg held at its rest length)"
                           : "the load of an ideal actuator (Eq. (10)), following the stage";
}

// The angle between two twists, in degrees, lengths scaled by `scale` (180 for no motion
// at all: nothing of the one asked for is made).
double angleBetween(const fact::Twist& wanted, const fact::Twist& got, double scale) {
  const fact::Vec6 w = fact::scaled(wanted, scale), g = fact::scaled(got, scale);
  if (!(w.norm() > 0 && g.norm() > 0)) return 180.0;
  return std::acos(std::clamp(w.dot(g) / (w.norm() * g.norm()), -1.0, 1.0)) * 180.0 / M_PI;
}

// The operating pressure the scene's TCAs share, if they do (a report's one line).
std::optional<double> operatingPressureOf(const Scene& scene) {
  std::optional<double> p;
  for (const TcaSpec& t : scene.tcas)
    if (t.operatingPressure) {
      if (p && *p != *t.operatingPressure) return std::nullopt;
      p = t.operatingPressure;
    }
  return p;
}

// The measured motion taken at the same pressures as a pressure entry, if any.
std::string measuredAtPressures(const Scene& scene, const std::array<double, 3>& p) {
  if (!(p[0] > 0) || p[0] != p[1] || p[1] != p[2]) return "";
  for (const MeasuredMotion& m : scene.measured)
    if (m.pressure && std::abs(*m.pressure - p[0]) <= 1e-9 * p[0]) return m.name;
  return "";
}

}  // namespace

namespace {

using Term = LargeDeflectionModel::Term;

SceneError calibrationError(const ActuationSpec& s, std::size_t k, const fact::CalibrationError& e) {
  return SceneError(s.where, "actuation", "'" + s.name + "': chamber " + std::to_string(k + 1) + ": " + e.what());
}

bool isMoment(const Scene& scene, std::size_t constraint, std::size_t load) {
  return scene.mechanism.constraints[constraint].loads[load].kind == fact::LoadSpec::Kind::Moment;
}

// The large model's solve for the twist `desired` as the motion's large-deflection result,
// with `loads` (the loads it found) and how near it came.
void keepTwistSolve(Motion& m, const LargeDeflectionModel::TwistSolve& ts, MotionLoads loads, const fact::Twist& desired) {
  loads.desired = desired;
  loads.reached = ts.reachable;
  loads.relativeResidual = ts.relativeResidual;
  loads.corrections = ts.corrections;
  m.large = ts.motion;
  m.large->loads = std::move(loads);
}

// `solve_pressures`: the bounded Eq. (16) over every chamber (solveChambers), and on the
// large model the same bounds as that model reads its calibrations.
Motion solvedPressuresMotion(const Scene& scene, const fact::Analysis& a, const ActuationSpec& s, LargeDeflectionModel* large) {
  Motion m{s.name, "analytical", fact::Twist(), MotionLoads{}, std::nullopt, "", std::nullopt};
  const ChamberSolve cs = solveChambers(scene, a, s.desired, std::nullopt);
  m.twist = cs.solution.achieved;
  MotionLoads& ml = *m.loads;
  ml.choice = MotionLoads::Choice::SolvedPressures;
  ml.loads = cs.loads;
  ml.desired = s.desired;
  ml.reached = cs.solution.reachable;
  ml.relativeResidual = cs.solution.relativeResidual;
  ml.operatingPressure = operatingPressureOf(scene);
  if (!cs.solution.reachable) m.missedByDegrees = angleBetween(s.desired, m.twist, a.lengthScale);
  if (!large) return m;
  // The pressures solved again on this model, chambers pushing only, up to the top of the
  // calibration as this model reads it.
  const auto n = static_cast<Eigen::Index>(a.afs.loads.size());
  Eigen::VectorXd lo = Eigen::VectorXd::Constant(n, -INFINITY), hi = Eigen::VectorXd::Constant(n, INFINITY);
  Eigen::VectorXd base = Eigen::VectorXd::Zero(n);  // the chamber forces at the operating point
  for (Eigen::Index k = 0; k < n; ++k) {
    const std::size_t i = a.afs.loads[static_cast<std::size_t>(k)].constraint;
    if (!scene.tcas[i].hasChambers || scene.tcas[i].calibration.empty()) continue;
    const std::size_t chamber = a.afs.loads[static_cast<std::size_t>(k)].load;
    std::tie(lo[k], hi[k]) = chamberForceRange(large->calibrationFor(i));
    lo[k] *= scene.tcas[i].forceScale[chamber];
    hi[k] *= scene.tcas[i].forceScale[chamber];
    if (scene.tcas[i].operatingPressure) base[k] = scene.tcas[i].chamberForce(chamber, large->calibrationFor(i).force(*scene.tcas[i].operatingPressure));
    lo[k] -= base[k];
    hi[k] -= base[k];
  }
  const LargeDeflectionModel::TwistSolve ts = large->solveForTwist(s.desired, lo, hi);
  MotionLoads ll;
  ll.choice = MotionLoads::Choice::SolvedPressures;
  for (std::size_t k = 0; k < ts.terms.size(); ++k) {
    const Term& t = ts.terms[k];
    const auto kk = static_cast<Eigen::Index>(k);
    AppliedLoad l = applied(t.constraint, t.load, base[kk] + t.magnitude);
    if (std::isfinite(hi[kk]))
      l.pressure = large->calibrationFor(t.constraint).pressure(3.0 * (base[kk] + std::clamp(t.magnitude, lo[kk], hi[kk])) / scene.tcas[t.constraint].forceScale[t.load]);
    ll.loads.push_back(l);
  }
  keepTwistSolve(m, ts, std::move(ll), s.desired);
  return m;
}

// `solve_twist`: Eq. (16)'s loads over every active load, unbounded.
Motion solvedLoadsMotion(const Scene& scene, const fact::Analysis& a, const ActuationSpec& s, LargeDeflectionModel* large) {
  if (a.afs.loads.empty()) throw SceneError(s.where, "actuation", "'" + s.name + "': the scene has no active load with a defined motion to solve for");
  Motion m{s.name, "analytical", fact::Twist(), MotionLoads{}, std::nullopt, "", std::nullopt};
  const fact::LoadSolution ls = fact::solveLoads(a.afs, s.desired);
  MotionLoads& ml = *m.loads;
  ml.choice = MotionLoads::Choice::SolvedLoads;
  for (std::size_t k = 0; k < a.afs.loads.size(); ++k) {
    const fact::LoadTwist& lt = a.afs.loads[k];
    ml.loads.push_back(applied(lt.constraint, lt.load, ls.magnitudes[static_cast<Eigen::Index>(k)], isMoment(scene, lt.constraint, lt.load)));
  }
  ml.desired = s.desired;
  ml.reached = ls.inSpace;
  ml.relativeResidual = ls.relativeResidual;
  m.twist = ls.achieved;
  if (!ls.inSpace) m.missedByDegrees = angleBetween(s.desired, m.twist, a.lengthScale);
  if (!large) return m;
  const auto n = static_cast<Eigen::Index>(a.afs.loads.size());
  const LargeDeflectionModel::TwistSolve ts = large->solveForTwist(s.desired, Eigen::VectorXd::Constant(n, -INFINITY), Eigen::VectorXd::Constant(n, INFINITY));
  MotionLoads ll;
  ll.choice = MotionLoads::Choice::SolvedLoads;
  for (const Term& t : ts.terms) ll.loads.push_back(applied(t.constraint, t.load, t.magnitude, isMoment(scene, t.constraint, t.load)));
  keepTwistSolve(m, ts, std::move(ll), s.desired);
  return m;
}

// `pressures`: one TCA's chambers through its calibration, each carrying a third of the
// calibrated force (Eq. (10) per chamber); at an operating point, the change from it.
Motion pressuresMotion(const Scene& scene, const fact::Analysis& a, const ActuationSpec& s, const std::vector<const fact::LoadTwist*>& cols,
                       LargeDeflectionModel* large) {
  Motion m{s.name, "analytical", fact::Twist(), MotionLoads{}, std::nullopt, "", std::nullopt};
  const TcaSpec& tca = scene.tcas[s.constraint];
  const fact::PressureCalibration cal = resolveCalibration(scene, a, tca.calibration);
  MotionLoads& ml = *m.loads;
  ml.choice = MotionLoads::Choice::Pressures;
  ml.calibration = tca.calibration;
  ml.pressures = s.pressures;
  for (std::size_t k = 0; k < 3; ++k) {
    double force = 0.0;
    try {
      force = tca.chamberForce(k, cal.force(s.pressures[k]) - (tca.operatingPressure ? cal.force(*tca.operatingPressure) : 0.0));
    } catch (const fact::CalibrationError& e) {
      throw calibrationError(s, k, e);
    }
    m.twist += cols[k]->twist * force;
    ml.loads.push_back(applied(s.constraint, k, force));
  }
  m.measured = measuredAtPressures(scene, s.pressures);
  if (!large) return m;
  std::vector<Term> terms;
  try {
    terms = large->chamberTerms(s.constraint, s.pressures);
  } catch (const fact::CalibrationError& e) {
    throw calibrationError(s, 0, e);
  }
  m.large = large->solve(terms);
  MotionLoads ll = ml;
  ll.loads.clear();
  for (const Term& t : terms) ll.loads.push_back(applied(t.constraint, t.load, t.magnitude));
  ll.legModel = largeLoadMeaning(*large, s.constraint);
  m.large->loads = ll;
  return m;
}

// A given magnitude, or the one that matches a rotation (the paper's choice of f: Eq. (10)
// is linear in f, so one solve for a unit load gives it).
Motion loadMotion(const Scene& scene, const fact::Analysis& a, const ActuationSpec& s, const std::vector<const fact::LoadTwist*>& cols,
                  LargeDeflectionModel* large) {
  Motion m{s.name, "analytical", fact::Twist(), MotionLoads{}, std::nullopt, "", std::nullopt};
  std::vector<Term> unit;
  fact::Twist unitTwist;
  if (s.allChambers) {
    unitTwist = *axialTwistPerForce(scene, a, s.constraint);
    for (std::size_t j = 0; j < 3; ++j) unit.push_back({s.constraint, j, 1.0 / 3.0});
  } else {
    for (const auto* col : cols)
      if (col->load == s.load) unitTwist = col->twist;
    unit.push_back({s.constraint, s.load, 1.0});
  }
  MotionLoads& ml = *m.loads;
  double f = s.value;
  if (s.mode == ActuationSpec::Mode::MatchMotion) {
    ml.choice = MotionLoads::Choice::MatchMotion;
    ml.motion = s.motion;
    ml.rotation = s.value;
    for (const MeasuredMotion& mm : scene.measured)
      if (mm.name == s.motion) ml.rotation = fact::displacementTwist(mm.before, mm.after).angular().norm();
    m.measured = s.motion;
  } else if (s.mode == ActuationSpec::Mode::MatchRotation) {
    ml.choice = MotionLoads::Choice::MatchRotation;
    ml.rotation = s.value;
  }
  if (ml.choice != MotionLoads::Choice::Given) {
    const double perForce = unitTwist.angular().norm();
    if (perForce == 0.0) throw SceneError(s.where, "actuation", "'" + s.name + "': the load produces no rotation, so it cannot match one");
    f = ml.rotation / perForce;
  }
  const bool moment = !s.allChambers && isMoment(scene, s.constraint, s.load);
  m.twist = unitTwist * f;
  const std::optional<std::size_t> which = s.allChambers ? std::nullopt : std::optional<std::size_t>(s.load);
  ml.loads.push_back(applied(s.constraint, which, f, moment));
  if (!large) return m;
  double fl = f;
  if (ml.choice == MotionLoads::Choice::Given) {
    std::vector<Term> terms = unit;
    for (Term& t : terms) t.magnitude *= f;
    m.large = large->solve(terms);
  } else {
    m.large = large->matchRotation(unit, ml.rotation, f, fl);
  }
  MotionLoads ll = ml;
  ll.loads = {applied(s.constraint, which, fl, moment)};
  ll.legModel = largeLoadMeaning(*large, s.constraint);
  m.large->loads = ll;
  return m;
}

// A measured motion, as its small-motion twist and as its exact finite screw.
std::array<Motion, 2> measuredMotions(const MeasuredMotion& mm) {
  return {Motion{mm.name, "measured (small-motion twist)", fact::displacementTwist(mm.before, mm.after), std::nullopt, std::nullopt, "", std::nullopt},
          Motion{mm.name + " [exact finite screw]", "measured (exact finite screw)", fact::finiteScrewTwist(mm.before, mm.after), std::nullopt, std::nullopt, "",
                 std::nullopt}};
}

}  // namespace

SceneMotions computeMotions(const Scene& scene, const fact::Analysis& a, const ModelOptions& options) {
  SceneMotions result;
  result.options = options;
  std::unique_ptr<LargeDeflectionModel> large;
  if (options.model == MotionModel::Large) large = std::make_unique<LargeDeflectionModel>(scene, a, options);
  for (const ActuationSpec& s : scene.actuation) {
    if (s.mode == ActuationSpec::Mode::SolvePressures) {
      result.motions.push_back(solvedPressuresMotion(scene, a, s, large.get()));
    } else if (s.mode == ActuationSpec::Mode::SolveLoads) {
      result.motions.push_back(solvedLoadsMotion(scene, a, s, large.get()));
    } else {
      const auto cols = columnsOf(a, s.constraint);
      if (cols.empty()) throw SceneError(s.where, "actuation", "'" + s.name + "': " + whyNoMotion(a, scene.mechanism.constraints[s.constraint], s.constraint));
      result.motions.push_back(s.mode == ActuationSpec::Mode::Pressures ? pressuresMotion(scene, a, s, cols, large.get())
                                                                        : loadMotion(scene, a, s, cols, large.get()));
    }
  }
  for (const MeasuredMotion& mm : scene.measured)
    for (Motion& m : measuredMotions(mm)) result.motions.push_back(std::move(m));
  return result;
}

}  // namespace app
