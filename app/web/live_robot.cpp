#include "app/web/live_robot.h"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "app/model/unit_json.h"
#include "geometry/part_frames.h"

namespace app {

namespace {

bool chambered(const Scene& scene, std::size_t i) {
  return i < scene.tcas.size() && scene.tcas[i].hasChambers && scene.mechanism.constraints[i].kind == fact::ConstraintKind::Tca;
}

std::optional<std::pair<double, double>> pressureRange(const Scene& scene, std::size_t i) {
  for (const CalibrationSpec& c : scene.calibrations)
    if (c.name == scene.tcas[i].calibration && !c.points.empty()) return std::make_pair(c.points.front().pressure, c.points.back().pressure);
  return std::nullopt;
}

std::optional<std::size_t> axialLoad(const fact::Constraint& c) {
  for (std::size_t j = 0; j < c.loads.size(); ++j)
    if (c.loads[j].kind == fact::LoadSpec::Kind::Axial) return j;
  return std::nullopt;
}

// A wire actuator's slider: twice the largest force the scene's own entries give it, each
// way; with none, the force that stretches it by a thousandth.
double wireForceRange(const Scene& scene, std::size_t i) {
  double most = 0.0;
  for (const ActuationSpec& s : scene.actuation)
    if (s.constraint == i && s.mode == ActuationSpec::Mode::Magnitude) most = std::max(most, std::abs(s.value));
  return most > 0.0 ? 2.0 * most : 1e-3 * scene.mechanism.constraints[i].section.EA;
}

Json pointJson(const fact::Vec3& p) { return vec(p); }

Json poseJson(const fact::RigidTransform& X) {
  const fact::Mat3& R = X.rotation();
  Json r = Json::array();
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) r.push_back(R(a, b));
  return Json{{"rotation", r}, {"translation", vec(X.translation())}};
}

// A centre line as [s, x, y, z, qx, qy, qz, qw] per node, metres: what the viewer bends a
// leg's mesh along (geometry::bentAlong's rule).
Json centreLineJson(const std::vector<fact::RodNode>& nodes) {
  Json line = Json::array();
  for (const fact::RodNode& n : nodes) {
    const Eigen::Quaterniond q(n.frame);
    line.push_back(Json::array({n.s, n.position.x(), n.position.y(), n.position.z(), q.x(), q.y(), q.z(), q.w()}));
  }
  return line;
}

// YAML's double-quoted scalar: JSON's string syntax is one.
std::string yamlString(const std::string& s) { return Json(s).dump(); }

}  // namespace

LiveRobot::LiveRobot(Scene scene) : scene_(std::move(scene)), analysis_(fact::analyze(scene_.mechanism)) {
  const auto& cs = scene_.mechanism.constraints;
  for (std::size_t i = 0; i < cs.size(); ++i) {
    if (chambered(scene_, i)) {
      const auto r = pressureRange(scene_, i);
      if (!r) continue;  // no calibration: no pressure turns into a force
      for (std::size_t k = 0; k < 3; ++k)
        actuators_.push_back({fmt::format("{}.chamber{}", cs[i].name, k + 1), i, k, r->first, r->second, scene_.tcas[i].operatingPressure.value_or(0.0)});
    } else if (cs[i].active && cs[i].kind == fact::ConstraintKind::Wire && axialLoad(cs[i])) {
      const double f = wireForceRange(scene_, i);
      actuators_.push_back({cs[i].name, i, std::nullopt, -f, f, 0.0});
    }
  }
  ModelOptions large = scene_.model;
  large.model = MotionModel::Large;
  large_ = std::make_unique<LargeDeflectionModel>(scene_, analysis_, large);
}

LiveRobot::~LiveRobot() = default;

Json LiveRobot::describe() const {
  const UnitSystem& u = scene_.units;
  Json acts = Json::array();
  for (const LiveActuator& a : actuators_) {
    const Dimension d = a.chamber ? Dimension::Pressure : Dimension::Force;
    acts.push_back(Json{{"name", a.name},
                        {"constraint", scene_.mechanism.constraints[a.constraint].name},
                        {"chamber", a.chamber ? Json(*a.chamber + 1) : Json()},
                        {"lo", u.fromSi(a.lo, d)},
                        {"hi", u.fromSi(a.hi, d)},
                        {"start", u.fromSi(a.start, d)},
                        {"unit", u.label(d)}});
  }
  Json legs = Json::array();
  for (const fact::Constraint& c : scene_.mechanism.constraints)
    legs.push_back(Json{{"name", c.name}, {"ground", pointJson(c.groundEnd)}, {"stage", pointJson(c.stageEnd)}});
  return Json{{"actuators", acts},
              {"model", scene_.model.model == MotionModel::Large ? "large" : "linear"},
              {"units", Json{{"length", u.label(Dimension::Length)}, {"force", u.label(Dimension::Force)}, {"pressure", u.label(Dimension::Pressure)}}},
              {"reference_point", vec(scene_.mechanism.referencePoint / u.metresPerLength)},
              {"metres_per_length", u.metresPerLength},
              {"length_scale", analysis_.lengthScale},
              {"legs", legs}};
}

// The values per leg: each TCA's three chamber pressures, each wire actuator's force; with
// `movedOnly`, only the TCAs whose chambers are not all at their start and the wires under a
// force (the others are left as the scene has them, as a `pressures:` entry of one leg
// leaves the rest).
LiveRobot::Setting LiveRobot::settingOf(const std::vector<double>& values, bool movedOnly) const {
  Setting out;
  for (std::size_t k = 0; k < actuators_.size();) {
    const LiveActuator& a = actuators_[k];
    if (a.chamber) {
      const std::array<double, 3> p{values[k], values[k + 1], values[k + 2]};
      bool moved = false;
      for (std::size_t c = 0; c < 3; ++c) moved = moved || p[c] != actuators_[k + c].start;
      if (moved || !movedOnly) out.tcas.push_back({a.constraint, p});
      k += 3;
    } else {
      if (values[k] != 0.0 || !movedOnly) out.wires.push_back({a.constraint, values[k]});
      ++k;
    }
  }
  return out;
}

std::vector<LargeDeflectionModel::Term> LiveRobot::termsAt(const std::vector<double>& values) {
  const Setting set = settingOf(values, true);
  std::vector<LargeDeflectionModel::Term> terms;
  for (const auto& [leg, p] : set.tcas)
    for (const LargeDeflectionModel::Term& t : large_->chamberTerms(leg, p)) terms.push_back(t);
  for (const auto& [leg, f] : set.wires) terms.push_back({leg, *axialLoad(scene_.mechanism.constraints[leg]), f});
  return terms;
}

Json LiveRobot::largeSolve(const std::vector<double>& values) {
  const UnitSystem& u = scene_.units;
  const std::vector<LargeDeflectionModel::Term> terms = termsAt(values);
  LargeMotion m = large_->solve(terms, true);
  if (!m.converged) {
    // A limit point, or a path that failed: once more from rest, as analyze solves it.
    LargeMotion cold = large_->solve(terms, false);
    if (cold.converged) m = std::move(cold);
  }
  if (!m.converged) {
    Json out = lastLarge_ ? *lastLarge_ : Json{{"motion", Json()}, {"stage", poseJson(m.base())}, {"legs", Json::array()}};
    out["converged"] = false;
    out["kept"] = true;
    out["limit_point"] = m.limitPoint ? Json(*m.limitPoint) : Json();
    out["message"] = m.message;
    return out;
  }
  Json legs = Json::array();
  for (std::size_t i = 0; i < m.equilibrium.legs.size(); ++i)
    legs.push_back(Json{{"name", scene_.mechanism.constraints[i].name}, {"centre_line", centreLineJson(m.equilibrium.legs[i].nodes)}});
  Json out{{"converged", true},
           {"kept", false},
           {"model", "large"},
           {"motion", screwJson(m.threePoint, u, scene_.mechanism.referencePoint, scene_.axisPlane, analysis_.lengthScale, 1e-9)},
           {"stage", poseJson(m.equilibrium.stage)},
           {"legs", legs},
           {"stable", m.stable},
           {"iterations", m.iterations},
           {"load_steps", m.loadSteps}};
  lastLarge_ = out;
  return out;
}

Json LiveRobot::linearSolve(const std::vector<double>& values) {
  // Each moved TCA as a `pressures:` entry and each wire as a load, the linear model's
  // motions summed (Eq. (10)-(17) are linear in the loads).
  Scene s = scene_;
  s.actuation.clear();
  s.measured.clear();
  const Setting set = settingOf(values, true);
  for (const auto& [leg, p] : set.tcas) {
    ActuationSpec e;
    e.name = scene_.mechanism.constraints[leg].name, e.constraint = leg, e.mode = ActuationSpec::Mode::Pressures, e.pressures = p;
    s.actuation.push_back(e);
  }
  for (const auto& [leg, f] : set.wires) {
    ActuationSpec e;
    e.name = scene_.mechanism.constraints[leg].name, e.constraint = leg, e.mode = ActuationSpec::Mode::Magnitude;
    e.load = *axialLoad(scene_.mechanism.constraints[leg]), e.value = f;
    s.actuation.push_back(e);
  }
  ModelOptions linear = scene_.model;
  linear.model = MotionModel::Linear;
  fact::Twist twist;
  for (const Motion& m : computeMotions(s, analysis_, linear).motions) twist += m.twist;
  const fact::RigidTransform X = fact::exp(twist);
  Json legs = Json::array();
  for (const fact::Constraint& c : scene_.mechanism.constraints) {
    const fact::Vec3 tipMove = X.applyToPoint(c.stageEnd) - c.stageEnd;
    legs.push_back(Json{{"name", c.name}, {"centre_line", centreLineJson(geometry::beamCentreLine(c.groundEnd, c.stageEnd, tipMove, twist.angular(), 24))}});
  }
  return Json{{"converged", true},
              {"kept", false},
              {"model", "linear"},
              {"motion", screwJson(twist, scene_.units, scene_.mechanism.referencePoint, scene_.axisPlane, analysis_.lengthScale, 1e-12)},
              {"stage", poseJson(X)},
              {"legs", legs}};
}

Json LiveRobot::solve(const std::vector<double>& asked, MotionModel model) {
  if (asked.size() != actuators_.size()) throw UnitError(fmt::format("values: expected {} (one per actuator), got {}", actuators_.size(), asked.size()));
  std::vector<double> v = asked;
  for (std::size_t k = 0; k < v.size(); ++k) {
    // A slider at its end, read back from the scene's units, may be a rounding past it.
    const LiveActuator& a = actuators_[k];
    const double slack = 1e-9 * std::max(std::abs(a.lo), std::abs(a.hi));
    if (!(v[k] >= a.lo - slack && v[k] <= a.hi + slack))
      throw UnitError(fmt::format("values[{}]: {} must be within its range", k, a.name));
    v[k] = std::clamp(v[k], a.lo, a.hi);
  }
  const std::vector<double>& values = v;
  Json out = model == MotionModel::Large ? largeSolve(values) : linearSolve(values);
  // The pressures as a scene entry per TCA (and a force per wire actuator under one), to
  // paste under `actuation:`.
  const UnitSystem& u = scene_.units;
  const Setting set = settingOf(values, false);
  std::string entry;
  const std::string pu = u.label(Dimension::Pressure);
  for (const auto& [leg, p] : set.tcas) {
    const std::string& name = scene_.mechanism.constraints[leg].name;
    entry += fmt::format("- {{name: {}, constraint: {}, pressures: [{:.6g} {}, {:.6g} {}, {:.6g} {}]}}\n", yamlString(name + " live"), yamlString(name),
                         u.fromSi(p[0], Dimension::Pressure), pu, u.fromSi(p[1], Dimension::Pressure), pu, u.fromSi(p[2], Dimension::Pressure), pu);
  }
  for (const auto& [leg, f] : set.wires) {
    if (f == 0.0) continue;
    const std::string& name = scene_.mechanism.constraints[leg].name;
    entry += fmt::format("- {{name: {}, constraint: {}, load: {}, force: {:.6g} {}}}\n", yamlString(name + " live"), yamlString(name),
                         *axialLoad(scene_.mechanism.constraints[leg]) + 1, u.fromSi(f, Dimension::Force), u.label(Dimension::Force));
  }
  out["scene_entry"] = entry;
  return out;
}

Json LiveRobot::solve(const Json& request) {
  if (!request.is_object()) throw UnitError("request: expected an object");
  const auto vs = request.find("values");
  if (vs == request.end() || !vs->is_array()) throw UnitError("request.values: expected an array of numbers");
  std::vector<double> values;
  for (std::size_t k = 0; k < vs->size(); ++k) {
    if (!(*vs)[k].is_number()) throw UnitError(fmt::format("request.values[{}]: expected a number", k));
    if (k < actuators_.size()) {
      const Dimension d = actuators_[k].chamber ? Dimension::Pressure : Dimension::Force;
      values.push_back(scene_.units.toSi((*vs)[k].get<double>(), d));
    }
  }
  if (vs->size() != actuators_.size()) throw UnitError(fmt::format("request.values: expected {} (one per actuator), got {}", actuators_.size(), vs->size()));
  MotionModel model = scene_.model.model;
  if (const auto m = request.find("model"); m != request.end()) {
    if (*m == "large") model = MotionModel::Large;
    else if (*m == "linear") model = MotionModel::Linear;
    else throw UnitError("request.model: expected \"large\" or \"linear\"");
  }
  return solve(values, model);
}

}  // namespace app
