#include "app/report.h"

#include <fmt/format.h>

#include <array>
#include <cmath>

#include "fact/screw.h"

namespace app {
namespace {

Json vec(const fact::Vec3& v) { return Json::array({v.x(), v.y(), v.z()}); }

// Twists in the scene's units: [rad, rad, rad, length, length, length].
Json twistJson(const fact::Twist& t, const UnitSystem& u, double perUnitLoad = 1.0) {
  const fact::Vec3 w = t.angular() * perUnitLoad, v = t.linear() * perUnitLoad / u.metresPerLength;
  return Json::array({w.x(), w.y(), w.z(), v.x(), v.y(), v.z()});
}
// Wrenches in the scene's units: [force x3, force*length x3].
Json wrenchJson(const fact::Wrench& w, const UnitSystem& u) {
  const fact::Vec3 f = w.force() / u.newtonsPerForce, m = w.moment() / (u.newtonsPerForce * u.metresPerLength);
  return Json::array({f.x(), f.y(), f.z(), m.x(), m.y(), m.z()});
}

std::string fmtVec(const Json& v, int digits = 4) {
  if (v.is_null()) return "-";
  std::string out = "(";
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double x = v[i].get<double>();
    out += fmt::format("{}{:.{}f}", i ? ", " : "", std::abs(x) < 0.5 * std::pow(10.0, -digits) ? 0.0 : x, digits);
  }
  return out + ")";
}

std::string fmtNum(const Json& x, int digits = 4) {
  if (x.is_null()) return "-";
  if (x.is_string()) return x.get<std::string>();
  const double v = x.get<double>();
  return fmt::format("{:.{}f}", std::abs(v) < 0.5 * std::pow(10.0, -digits) ? 0.0 : v, digits);
}

Json typeJson(const fact::FactType& t, const UnitSystem& u) {
  const double L = u.metresPerLength;
  Json g = Json::object();
  Json trans = Json::array(), rots = Json::array();
  for (const auto& d : t.geometry.translationDirections) trans.push_back(vec(d));
  for (const auto& d : t.geometry.rotationDirections) rots.push_back(vec(d));
  g["translation_directions"] = trans;
  g["rotation_directions"] = rots;
  g["point"] = t.geometry.point ? vec(*t.geometry.point / L) : Json();
  g["line_direction"] = t.geometry.lineDirection ? vec(*t.geometry.lineDirection) : Json();
  g["plane_normal"] = t.geometry.planeNormal ? vec(*t.geometry.planeNormal) : Json();
  Json pitches = Json::array();
  for (double p : t.principalPitches) pitches.push_back(p / L);

  std::string where;
  const auto add = [&](const std::string& s) { where += (where.empty() ? "" : "; ") + s; };
  if (t.geometry.lineDirection) add("rotation lines parallel to " + fmtVec(g["line_direction"]));
  if (t.geometry.planeNormal) add("plane normal " + fmtVec(g["plane_normal"]));
  if (t.geometry.point && t.dof > 0 && t.dof < 6 && t.rotationDirections > 0)
    add("through the point " + fmtVec(g["point"]) + " " + u.length);
  if (!trans.empty() && t.dof < 6) {
    std::string list;
    for (const auto& d : trans) list += (list.empty() ? "" : ", ") + fmtVec(d);
    add("translations along " + list);
  }
  if (!pitches.empty() && t.dof < 6) {
    std::string list;
    for (const auto& p : pitches) list += (list.empty() ? "" : ", ") + fmtNum(p);
    add("principal pitches " + list + " " + u.length + "/rad");
  }
  return Json{{"type", t.name},
              {"paper_name", t.paperName},
              {"description", t.summary + (where.empty() ? "" : " (" + where + ")")},
              {"constraint_space_description", t.constraintSummary},
              {"translations", t.translations},
              {"rotation_directions", t.rotationDirections},
              {"free_pitch_directions", t.freePitchDirections},
              {"principal_pitches", pitches},
              {"geometry", g}};
}

std::string loadName(const fact::Constraint& c, std::size_t j) {
  const fact::LoadSpec& l = c.loads[j];
  if (!l.label.empty()) return l.label;
  switch (l.kind) {
    case fact::LoadSpec::Kind::Axial: return "axial force";
    case fact::LoadSpec::Kind::Force: return "force";
    case fact::LoadSpec::Kind::Moment: return "pure moment";
  }
  return "load";
}

}  // namespace

Json unitsJson(const UnitSystem& u) {
  return Json{{"length", u.length},
              {"force", u.force},
              {"angle", "rad"},
              {"moment", u.label(Dimension::Moment)},
              {"modulus", u.label(Dimension::Pressure)},
              {"twist", "[rad, rad, rad, " + u.length + ", " + u.length + ", " + u.length + "]"},
              {"wrench", "[" + u.force + " x3, " + u.label(Dimension::Moment) + " x3]"}};
}

namespace {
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
}  // namespace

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
  const CalibrationSpec* spec = nullptr;
  for (const auto& c : scene.calibrations)
    if (c.name == name) spec = &c;
  if (!spec) throw SceneError({scene.path, 0, 0}, "calibrations", "no calibration named '" + name + "'");
  std::vector<double> p, f;
  for (const auto& pt : spec->points) {
    p.push_back(pt.pressure);
    if (!pt.matchRotation) {
      f.push_back(pt.force);
      continue;
    }
    // The force that gives this rotation on the first constraint driven by the calibration.
    std::optional<fact::Twist> perForce;
    for (std::size_t i = 0; i < scene.tcas.size() && !perForce; ++i)
      if (scene.tcas[i].calibration == name) perForce = axialTwistPerForce(scene, a, i);
    if (!perForce || perForce->angular().norm() == 0.0)
      throw SceneError(spec->where, "calibrations." + name, "match_rotation needs a TCA using this calibration whose axial force rotates the stage");
    f.push_back(pt.rotation / perForce->angular().norm());
  }
  try {
    return fact::PressureCalibration(p, f, spec->outside);
  } catch (const fact::CalibrationError& e) {
    throw SceneError(spec->where, "calibrations." + name, e.what());
  }
}

namespace {
struct ChamberSolve {
  fact::BoundedLoadSolution solution;
  Json loads;
};

ChamberSolve solveChambers(const Scene& scene, const fact::Analysis& a, const fact::Twist& desired, std::optional<double> maxPressure) {
  const UnitSystem& u = scene.units;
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
  for (Eigen::Index k = 0; k < n; ++k) {
    const auto& cal = cals[a.afs.loads[static_cast<std::size_t>(k)].constraint];
    if (!cal) continue;
    const double pmax = maxPressure ? std::min(*maxPressure, cal->maxPressure()) : cal->maxPressure();
    lo[k] = 0.0;
    hi[k] = cal->force(std::max(pmax, cal->minPressure())) / 3.0;  // a chamber carries a third of the TCA's force
  }
  ChamberSolve out{fact::solveBoundedLoads(a.afs, desired, lo, hi), Json::array()};
  const fact::BoundedLoadSolution& s = out.solution;
  for (Eigen::Index k = 0; k < n; ++k) {
    const fact::LoadTwist& lt = a.afs.loads[static_cast<std::size_t>(k)];
    const fact::Constraint& c = scene.mechanism.constraints[lt.constraint];
    const auto& cal = cals[lt.constraint];
    const bool bound = std::find(s.atBound.begin(), s.atBound.end(), static_cast<std::size_t>(k)) != s.atBound.end();
    Json e{{"constraint", c.name}, {"load", lt.load + 1}, {"kind", loadName(c, lt.load)}, {"force", u.fromSi(s.magnitudes[k], Dimension::Force)},
           {"force_unit", u.force}, {"at_bound", bound}};
    if (cal) e["pressure"] = u.fromSi(cal->pressure(3.0 * std::clamp(s.magnitudes[k], lo[k], hi[k])), Dimension::Pressure);
    out.loads.push_back(e);
  }
  return out;
}
}  // namespace

std::vector<NamedMotion> sceneMotions(const Scene& scene, const fact::Analysis& a) {
  const UnitSystem& u = scene.units;
  std::vector<NamedMotion> out;
  for (const ActuationSpec& s : scene.actuation) {
    if (s.mode == ActuationSpec::Mode::SolvePressures) {
      const ChamberSolve cs = solveChambers(scene, a, s.desired, std::nullopt);
      NamedMotion nm{s.name, "analytical", cs.solution.achieved, Json::object()};
      nm.load = Json{{"kind", "solved chamber pressures"}, {"chambers", cs.loads}, {"unit", u.label(Dimension::Pressure)},
                     {"reachable", cs.solution.reachable}, {"relative_residual", cs.solution.relativeResidual}, {"desired", twistJson(s.desired, u)}};
      out.push_back(nm);
      continue;
    }
    if (s.mode == ActuationSpec::Mode::SolveLoads) {
      if (a.afs.loads.empty()) throw SceneError(s.where, "actuation", "'" + s.name + "': the scene has no active load with a defined motion to solve for");
      const fact::LoadSolution ls = fact::solveLoads(a.afs, s.desired);
      Json loads = Json::array();
      for (std::size_t k = 0; k < a.afs.loads.size(); ++k) {
        const fact::LoadTwist& lt = a.afs.loads[k];
        const fact::Constraint& c = scene.mechanism.constraints[lt.constraint];
        const Dimension dim = c.loads[lt.load].kind == fact::LoadSpec::Kind::Moment ? Dimension::Moment : Dimension::Force;
        loads.push_back(Json{{"constraint", c.name}, {"load", lt.load + 1}, {"kind", loadName(c, lt.load)},
                             {"magnitude", u.fromSi(ls.magnitudes[static_cast<Eigen::Index>(k)], dim)}, {"unit", u.label(dim)}});
      }
      NamedMotion nm{s.name, "analytical", ls.achieved, Json::object()};
      nm.load = Json{{"kind", "solved loads (Eq. 16)"}, {"loads", loads}, {"in_afs", ls.inSpace},
                     {"relative_residual", ls.relativeResidual}, {"desired", twistJson(s.desired, u)}};
      out.push_back(nm);
      continue;
    }
    const fact::Constraint& c = scene.mechanism.constraints[s.constraint];
    const auto cols = columnsOf(a, s.constraint);
    if (cols.empty()) throw SceneError(s.where, "actuation", "'" + s.name + "': " + whyNoMotion(a, c, s.constraint));
    if (s.mode == ActuationSpec::Mode::Pressures) {
      const fact::PressureCalibration cal = resolveCalibration(scene, a, scene.tcas[s.constraint].calibration);
      fact::Twist T;
      Json ps = Json::array();
      for (std::size_t k = 0; k < 3; ++k) {
        double f = 0.0;
        try {
          f = cal.force(s.pressures[k]) / 3.0;  // each chamber carries a third of the calibrated force
        } catch (const fact::CalibrationError& e) {
          throw SceneError(s.where, "actuation", "'" + s.name + "': chamber " + std::to_string(k + 1) + ": " + e.what());
        }
        T += cols[k]->twist * f;
        ps.push_back(u.fromSi(s.pressures[k], Dimension::Pressure));
      }
      NamedMotion nm{s.name, "analytical", T, Json::object()};
      nm.load = Json{{"constraint", c.name}, {"kind", "chamber pressures"}, {"pressures", ps}, {"unit", u.label(Dimension::Pressure)},
                     {"chosen", "calibration '" + scene.tcas[s.constraint].calibration + "'"}};
      out.push_back(nm);
      continue;
    }
    const std::optional<fact::Twist> perUnit = s.allChambers ? axialTwistPerForce(scene, a, s.constraint) : std::optional<fact::Twist>();
    const fact::LoadTwist* lt = nullptr;
    for (const auto* col : cols)
      if (col->load == s.load) lt = col;
    const fact::Twist unitTwist = s.allChambers ? *perUnit : lt->twist;
    double f = s.value;
    std::string how = "given";
    if (s.mode != ActuationSpec::Mode::Magnitude) {
      double target = s.value;
      if (s.mode == ActuationSpec::Mode::MatchMotion) {
        for (const MeasuredMotion& m : scene.measured)
          if (m.name == s.motion) target = fact::displacementTwist(m.before, m.after).angular().norm();
        how = "matches the rotation of '" + s.motion + "'";
      } else {
        how = fmt::format("matches a rotation of {:.6g} rad", target);
      }
      const double perForce = unitTwist.angular().norm();
      if (perForce == 0.0) throw SceneError(s.where, "actuation", "'" + s.name + "': the load produces no rotation, so it cannot match one");
      f = target / perForce;  // Eq. (10) is linear in f
    }
    const bool moment = !s.allChambers && c.loads[s.load].kind == fact::LoadSpec::Kind::Moment;
    const Dimension dim = moment ? Dimension::Moment : Dimension::Force;
    NamedMotion nm{s.name, "analytical", unitTwist * f, Json::object()};
    nm.load = Json{{"constraint", c.name}, {"load", s.allChambers ? Json("all chambers") : Json(s.load + 1)},
                   {"kind", s.allChambers ? std::string("axial force (all chambers alike)") : loadName(c, s.load)},
                   {"magnitude", u.fromSi(f, dim)}, {"unit", u.label(dim)}, {"chosen", how}};
    out.push_back(nm);
  }
  for (const MeasuredMotion& m : scene.measured) {
    out.push_back({m.name, "measured (small-motion twist)", fact::displacementTwist(m.before, m.after), Json()});
    out.push_back({m.name + " [exact finite screw]", "measured (exact finite screw)", fact::finiteScrewTwist(m.before, m.after), Json()});
  }
  return out;
}

Json motionJson(const NamedMotion& m, const UnitSystem& u, const fact::Vec3& reference,
                const std::optional<fact::Plane>& plane, double lengthScale) {
  const double L = u.metresPerLength;
  // Solved motions carry round-off of the solver's tolerance in their rotation.
  const bool solved = m.load.is_object() && (m.load.contains("chambers") || m.load.contains("in_afs"));
  const fact::ScrewParameters s = fact::decompose(m.twist, lengthScale, solved ? 1e-6 : 1e-12);
  Json j{{"name", m.name}, {"source", m.source}, {"twist", twistJson(m.twist, u)}};
  if (!m.load.is_null()) j["load"] = m.load;
  switch (s.kind) {
    case fact::ScrewParameters::Kind::Zero:
      j["kind"] = "zero";
      j["dtheta"] = 0.0;
      j["v"] = j["c"] = j["c_nearest"] = j["p"] = Json();
      break;
    case fact::ScrewParameters::Kind::Translation:
      j["kind"] = "translation";
      j["dtheta"] = 0.0;
      j["distance"] = s.magnitude / L;
      j["v"] = vec(s.direction);
      j["c"] = j["c_nearest"] = Json();
      j["p"] = "infinite";
      break;
    case fact::ScrewParameters::Kind::Screw: {
      j["kind"] = std::abs(s.pitch) <= 1e-9 * lengthScale ? "rotation" : "screw";
      j["dtheta"] = s.magnitude;
      j["v"] = vec(s.direction);
      j["p"] = s.pitch / L;
      j["c_nearest"] = vec(s.point / L);
      const std::optional<fact::Vec3> onPlane = plane ? s.pointOnPlane(*plane) : std::nullopt;
      j["c"] = onPlane ? vec(*onPlane / L) : vec(s.point / L);
      j["c_convention"] = onPlane ? "where the axis crosses the report plane" : "the axis point nearest the origin";
      break;
    }
  }
  j["at_reference"] = Json{{"point", vec(reference / L)},
                           {"rotation", vec(m.twist.angular())},
                           {"translation", vec(m.twist.displacementAt(reference) / L)}};
  return j;
}

Json analysisJson(const Scene& scene, const fact::Analysis& a) {
  const UnitSystem& u = scene.units;
  const fact::Mechanism& mech = scene.mechanism;
  Json r;
  r["scene"] = scene.path;
  r["name"] = scene.name;
  r["units"] = unitsJson(u);

  Json cons = Json::array();
  for (const fact::Constraint& c : mech.constraints)
    cons.push_back(Json{{"name", c.name},
                        {"kind", c.kind == fact::ConstraintKind::Tca ? "tca" : "wire"},
                        {"from", vec(c.groundEnd / u.metresPerLength)},
                        {"to", vec(c.stageEnd / u.metresPerLength)},
                        {"length", c.length() / u.metresPerLength},
                        {"active", c.active},
                        {"loads", c.active ? c.loads.size() : 0}});
  r["constraints"] = cons;

  Json pfs = typeJson(a.pfsType, u);
  pfs["dof"] = a.dof();
  Json basis = Json::array();
  for (const auto& t : a.pfs.basis) basis.push_back(twistJson(t, u));
  pfs["basis"] = basis;
  r["freedom_space"] = pfs;

  Json cs;
  cs["dimension"] = a.independentConstraints();
  cs["redundant"] = a.redundancy.redundant.size();
  Json red = Json::array();
  for (std::size_t k = 0; k < a.redundancy.redundant.size(); ++k) {
    Json deps = Json::array();
    for (std::size_t d : a.redundancy.dependsOn[k]) deps.push_back(mech.constraints[d].name);
    red.push_back(Json{{"constraint", mech.constraints[a.redundancy.redundant[k]].name}, {"depends_on", deps}});
  }
  cs["redundant_constraints"] = red;
  cs["description"] = a.pfsType.constraintSummary;
  Json cb = Json::array();
  for (const auto& w : a.constraintSpace.basis) cb.push_back(wrenchJson(w, u));
  cs["basis"] = cb;
  r["constraint_space"] = cs;

  const int n = a.dof(), m = a.independentConstraints();
  std::string status = a.overConstrained()
                           ? fmt::format("over-constrained: {} redundant constraint{}", a.redundancy.redundant.size(), a.redundancy.redundant.size() == 1 ? "" : "s")
                           : "exactly constrained (no redundant constraints)";
  status += n == 0 ? "; fully constrained (no passive DOF)" : fmt::format("; under-constrained: {} passive DOF", n);
  r["constraint_status"] = Json{{"n", n}, {"m", m}, {"eq1_holds", n + m == 6}, {"over_constrained", a.overConstrained()},
                                {"under_constrained", a.underConstrained()}, {"summary", status}};

  Json afs = typeJson(a.afsType, u);
  afs["dimension"] = a.afs.dimension();
  Json tw = Json::array();
  for (const fact::LoadTwist& lt : a.afs.loads) {
    const fact::Constraint& c = mech.constraints[lt.constraint];
    const bool moment = c.loads[lt.load].kind == fact::LoadSpec::Kind::Moment;
    const double perUnit = moment ? u.newtonsPerForce * u.metresPerLength : u.newtonsPerForce;
    tw.push_back(Json{{"constraint", c.name},
                      {"load", lt.load + 1},
                      {"kind", loadName(c, lt.load)},
                      {"wrench", wrenchJson(lt.wrench, u)},
                      {"per", "1 " + u.label(moment ? Dimension::Moment : Dimension::Force)},
                      {"twist", twistJson(lt.twist, u, perUnit)}});
  }
  afs["twists"] = tw;
  Json issues = Json::array();
  for (const auto& is : a.afs.issues) issues.push_back(Json{{"constraint", mech.constraints[is.constraint].name}, {"message", is.message}});
  afs["issues"] = issues;
  Json ab = Json::array();
  for (const auto& t : a.afs.span.basis) ab.push_back(twistJson(t, u));
  afs["basis"] = ab;
  r["afs"] = afs;

  Json motions = Json::array();
  for (const NamedMotion& nm : sceneMotions(scene, a))
    motions.push_back(motionJson(nm, u, mech.referencePoint, scene.axisPlane, a.lengthScale));
  r["motions"] = motions;

  // K_TW in scene units: blocks [f<-w, f<-v; tau<-w, tau<-v].
  const double F = u.newtonsPerForce, L = u.metresPerLength;
  Json K = Json::array();
  for (int i = 0; i < 6; ++i) {
    Json row = Json::array();
    for (int k = 0; k < 6; ++k) {
      const double scale = (i < 3 ? 1.0 / F : 1.0 / (F * L)) * (k < 3 ? 1.0 : L);
      row.push_back(a.stiffness.matrix()(i, k) * scale);
    }
    K.push_back(row);
  }
  r["stiffness"] = Json{{"K_TW", K},
                        {"units", fmt::format("rows [f ({0}) x3; tau ({1}) x3], columns [w (rad) x3; v ({2}) x3]", u.force, u.label(Dimension::Moment), u.length)}};
  return r;
}

std::string analysisText(const Json& r) {
  const Json& U = r["units"];
  const std::string L = U["length"], F = U["force"];
  std::string out;
  const auto line = [&](const std::string& s) { out += s + "\n"; };
  line("FACT analysis: " + r["name"].get<std::string>());
  line("Scene: " + r["scene"].get<std::string>());
  line(fmt::format("Units: length {}, force {}, angle rad (moduli {}); twists [w; v] = {}", L, F, U["modulus"].get<std::string>(), U["twist"].get<std::string>()));
  line("");
  line(fmt::format("Constraints ({})", r["constraints"].size()));
  line(fmt::format("  {:<10} {:<5} {:<30} {:<30} {:>9}  {}", "name", "kind", "ground end (" + L + ")", "stage end (" + L + ")", "length", "active"));
  for (const Json& c : r["constraints"])
    line(fmt::format("  {:<10} {:<5} {:<30} {:<30} {:>9}  {}", c["name"].get<std::string>(), c["kind"].get<std::string>(), fmtVec(c["from"]),
                     fmtVec(c["to"]), fmtNum(c["length"]), c["active"].get<bool>() ? "yes" : "no"));
  line("");
  const Json& st = r["constraint_status"];
  const Json& pfs = r["freedom_space"];
  line("Passive freedom space (PFS)");
  line(fmt::format("  n = {} DOF, m = {} independent constraints (n + m = {}, Eq. (1))", st["n"].get<int>(), st["m"].get<int>(), st["n"].get<int>() + st["m"].get<int>()));
  line("  " + st["summary"].get<std::string>());
  line("  FACT type: " + pfs["type"].get<std::string>());
  line("  " + pfs["description"].get<std::string>());
  line("");
  const Json& cs = r["constraint_space"];
  line(fmt::format("Constraint space: dimension {}", cs["dimension"].get<int>()));
  line("  " + cs["description"].get<std::string>());
  for (const Json& rc : cs["redundant_constraints"]) {
    std::string deps;
    for (const Json& d : rc["depends_on"]) deps += (deps.empty() ? "" : ", ") + d.get<std::string>();
    line("  redundant: " + rc["constraint"].get<std::string>() + (deps.empty() ? "" : " (a combination of " + deps + ")"));
  }
  line("");
  const Json& afs = r["afs"];
  line(fmt::format("Active freedom space (AFS): dimension {}", afs["dimension"].get<int>()));
  line("  FACT type: " + afs["type"].get<std::string>());
  line("  " + afs["description"].get<std::string>());
  for (const Json& is : afs["issues"]) line("  ! " + is["message"].get<std::string>());
  if (!afs["twists"].empty()) {
    line(fmt::format("  {:<10} {:<4} {:<14} {}", "constraint", "j", "load", "twist per unit load [w (rad); v (" + L + ")]"));
    for (const Json& t : afs["twists"]) {
      const Json& T = t["twist"];
      line(fmt::format("  {:<10} {:<4} {:<14} [{:.5g}, {:.5g}, {:.5g}; {:.5g}, {:.5g}, {:.5g}] per {}", t["constraint"].get<std::string>(),
                       t["load"].get<std::size_t>(), t["kind"].get<std::string>(), T[0].get<double>(), T[1].get<double>(), T[2].get<double>(),
                       T[3].get<double>(), T[4].get<double>(), T[5].get<double>(), t["per"].get<std::string>()));
    }
  }
  const Json& ms = r["motions"];
  if (!ms.empty()) {
    line("");
    line("Stage motions (Eq. (17); rotations and translations at X'Y'Z' origin " + fmtVec(ms[0]["at_reference"]["point"]) + " " + L + ")");
    for (const Json& m : ms) {
      line("  " + m["name"].get<std::string>() + "  [" + m["source"].get<std::string>() + "]");
      if (m.contains("load") && m["load"].contains("chambers")) {
        std::string list;
        for (const Json& ch : m["load"]["chambers"])
          if (ch.contains("pressure") && ch["pressure"].get<double>() > 1e-9)
            list += fmt::format("{}{} ch{} {:.3g}", list.empty() ? "" : ", ", ch["constraint"].get<std::string>(), ch["load"].get<std::size_t>(), ch["pressure"].get<double>());
        line(fmt::format("    solved chamber pressures ({}): {}", m["load"]["unit"].get<std::string>(), list.empty() ? "none" : list));
        line(fmt::format("    {} (relative residual {:.3g})", m["load"]["reachable"].get<bool>() ? "reachable" : "OUT OF REACH: the nearest reachable twist is shown",
                         m["load"]["relative_residual"].get<double>()));
      } else if (m.contains("load") && m["load"].contains("in_afs")) {
        std::string list;
        for (const Json& l : m["load"]["loads"])
          list += fmt::format("{}{} {} {}", list.empty() ? "" : ", ", l["constraint"].get<std::string>(), fmtNum(l["magnitude"]), l["unit"].get<std::string>());
        line("    solved loads (Eq. (16)): " + list);
        line(fmt::format("    {} (relative residual {:.3g})", m["load"]["in_afs"].get<bool>() ? "in the AFS" : "NOT in the AFS: the nearest reachable twist is shown",
                         m["load"]["relative_residual"].get<double>()));
      } else if (m.contains("load") && m["load"].contains("pressures"))
        line(fmt::format("    chamber pressures of {}: {} {} ({})", m["load"]["constraint"].get<std::string>(), fmtVec(m["load"]["pressures"], 2),
                         m["load"]["unit"].get<std::string>(), m["load"]["chosen"].get<std::string>()));
      else if (m.contains("load"))
        line(fmt::format("    load: {} of {} = {} {} ({:.6g}; {})", m["load"]["kind"].get<std::string>(), m["load"]["constraint"].get<std::string>(),
                         fmtNum(m["load"]["magnitude"]), m["load"]["unit"].get<std::string>(), m["load"]["magnitude"].get<double>(),
                         m["load"]["chosen"].get<std::string>()));
      const std::string kind = m["kind"];
      if (kind == "zero") {
        line("    no motion");
      } else if (kind == "translation") {
        line(fmt::format("    pure translation of {} {} along v = {}", fmtNum(m["distance"]), L, fmtVec(m["v"])));
      } else {
        line(fmt::format("    c = {} {} ({})", fmtVec(m["c"]), L, m["c_convention"].get<std::string>()));
        line(fmt::format("    v = {}   p = {} {}/rad   dtheta = {} rad", fmtVec(m["v"]), fmtNum(m["p"]), L, fmtNum(m["dtheta"])));
      }
      line(fmt::format("    X'Y'Z' rotation {} rad   translation {} {}", fmtVec(m["at_reference"]["rotation"]), fmtVec(m["at_reference"]["translation"]), L));
    }
  }
  line("");
  line("Stiffness K_TW (" + r["stiffness"]["units"].get<std::string>() + ")");
  for (const Json& row : r["stiffness"]["K_TW"]) {
    std::string s = " ";
    for (const Json& x : row) s += fmt::format(" {:>12.5g}", x.get<double>());
    line(s);
  }
  return out;
}

Json loadsJson(const Scene& scene, const fact::Analysis& a, const fact::Twist& desired, const fact::LoadSolution& s) {
  const UnitSystem& u = scene.units;
  Json loads = Json::array();
  for (std::size_t k = 0; k < a.afs.loads.size(); ++k) {
    const fact::LoadTwist& lt = a.afs.loads[k];
    const fact::Constraint& c = scene.mechanism.constraints[lt.constraint];
    const bool moment = c.loads[lt.load].kind == fact::LoadSpec::Kind::Moment;
    const Dimension dim = moment ? Dimension::Moment : Dimension::Force;
    loads.push_back(Json{{"constraint", c.name}, {"load", lt.load + 1}, {"kind", loadName(c, lt.load)},
                         {"magnitude", u.fromSi(s.magnitudes[static_cast<Eigen::Index>(k)], dim)}, {"unit", u.label(dim)}});
  }
  Json ratio = Json::array();
  double largest = 0.0;
  for (Eigen::Index k = 0; k < s.magnitudes.size(); ++k) largest = std::max(largest, std::abs(s.magnitudes[k]));
  for (Eigen::Index k = 0; k < s.magnitudes.size(); ++k) ratio.push_back(largest > 0 ? s.magnitudes[k] / largest : 0.0);
  std::string verdict = s.inSpace ? "the twist lies in the AFS: these loads produce it exactly (Eq. (16))"
                                  : fmt::format("the twist does NOT lie in the AFS (relative residual {:.3g}): the loads give the nearest reachable twist", s.relativeResidual);
  if (s.minimumNorm) verdict += "; the loads are redundant (dependent AFS twists), so the smallest such loads are given";
  return Json{{"scene", scene.path},
              {"name", scene.name},
              {"units", unitsJson(u)},
              {"desired", twistJson(desired, u)},
              {"loads", loads},
              {"ratio", ratio},
              {"achieved", twistJson(s.achieved, u)},
              {"residual", twistJson(s.residual, u)},
              {"relative_residual", s.relativeResidual},
              {"in_afs", s.inSpace},
              {"redundant_actuation", s.minimumNorm},
              {"afs_dimension", a.afs.dimension()},
              {"verdict", verdict}};
}

std::string loadsText(const Json& r) {
  std::string out;
  const auto line = [&](const std::string& s) { out += s + "\n"; };
  const std::string L = r["units"]["length"];
  // Round-off far below the desired twist's size prints as 0, not as 3.5e-18.
  double size = 0.0;
  for (const Json& x : r["desired"]) size = std::max(size, std::abs(x.get<double>()));
  const auto tw = [size](const Json& t) {
    std::array<double, 6> v{};
    for (std::size_t k = 0; k < 6; ++k) v[k] = std::abs(t[k].get<double>()) <= 1e-12 * size ? 0.0 : t[k].get<double>();
    return fmt::format("[{:.6g}, {:.6g}, {:.6g}; {:.6g}, {:.6g}, {:.6g}]", v[0], v[1], v[2], v[3], v[4], v[5]);
  };
  line("Load magnitudes for a desired twist (Eq. (16)): " + r["name"].get<std::string>());
  line("  desired twist [w (rad); v (" + L + ")] = " + tw(r["desired"]));
  line(fmt::format("  {:<10} {:<4} {:<14} {:>14}  {:>8}", "constraint", "j", "load", "magnitude", "ratio"));
  for (std::size_t k = 0; k < r["loads"].size(); ++k) {
    const Json& l = r["loads"][k];
    line(fmt::format("  {:<10} {:<4} {:<14} {:>10.6g} {:<4} {:>8.4f}", l["constraint"].get<std::string>(), l["load"].get<std::size_t>(),
                     l["kind"].get<std::string>(), l["magnitude"].get<double>(), l["unit"].get<std::string>(), r["ratio"][k].get<double>()));
  }
  line("  achieved twist = " + tw(r["achieved"]));
  line(fmt::format("  relative residual = {:.3g}", r["relative_residual"].get<double>()));
  line("  " + r["verdict"].get<std::string>());
  return out;
}

Json pressuresJson(const Scene& scene, const fact::Analysis& a, const fact::Twist& desired, std::optional<double> maxPressure) {
  const UnitSystem& u = scene.units;
  const ChamberSolve cs = solveChambers(scene, a, desired, maxPressure);
  const fact::BoundedLoadSolution& s = cs.solution;
  std::string verdict = s.reachable ? "reachable: these chamber pressures produce the twist"
                                    : fmt::format("OUT OF REACH with chambers that can only push up to their maximum pressure (relative residual {:.3g}); "
                                                  "the pressures shown give the nearest reachable twist",
                                                  s.relativeResidual);
  return Json{{"scene", scene.path}, {"name", scene.name}, {"units", unitsJson(u)}, {"pressure_unit", u.label(Dimension::Pressure)},
              {"desired", twistJson(desired, u)}, {"loads", cs.loads}, {"achieved", twistJson(s.achieved, u)},
              {"residual", twistJson(s.residual, u)}, {"relative_residual", s.relativeResidual}, {"reachable", s.reachable}, {"verdict", verdict}};
}

std::string pressuresText(const Json& r) {
  std::string out = "Chamber pressures for a desired twist (Eq. (16), chambers push only): " + r["name"].get<std::string>() + "\n";
  out += fmt::format("  {:<10} {:<4} {:<12} {:>12} {:>14}\n", "constraint", "j", "load", "pressure", "force");
  for (const Json& l : r["loads"])
    out += fmt::format("  {:<10} {:<4} {:<12} {:>8} {:<3} {:>10.4g} {}{}\n", l["constraint"].get<std::string>(), l["load"].get<std::size_t>(),
                       l["kind"].get<std::string>(), l.contains("pressure") ? fmtNum(l["pressure"], 3) : std::string("-"),
                       l.contains("pressure") ? r["pressure_unit"].get<std::string>() : std::string(""), l["force"].get<double>(),
                       l["force_unit"].get<std::string>(), l["at_bound"].get<bool>() ? "  (at a bound)" : "");
  out += fmt::format("  relative residual = {:.3g}\n  {}\n", r["relative_residual"].get<double>(), r["verdict"].get<std::string>());
  return out;
}

Json pointsTwistJson(const fact::StagePoints& before, const fact::StagePoints& after, const UnitSystem& u,
                     const fact::Vec3& reference, const std::optional<fact::Plane>& plane) {
  double scale = reference.norm();
  for (const auto* set : {&before, &after})
    for (const fact::Vec3& p : *set) scale = std::max(scale, p.norm());
  if (!(scale > 0)) scale = 1.0;
  const NamedMotion small{"displacement twist", "measured (small-motion twist)", fact::displacementTwist(before, after), Json()};
  const NamedMotion exact{"exact finite screw", "measured (exact finite screw)", fact::finiteScrewTwist(before, after), Json()};
  return Json{{"units", unitsJson(u)},
              {"twist", motionJson(small, u, reference, plane, scale)},
              {"exact_finite_screw", motionJson(exact, u, reference, plane, scale)}};
}

std::string pointsTwistText(const Json& r) {
  std::string out;
  const std::string L = r["units"]["length"];
  for (const char* key : {"twist", "exact_finite_screw"}) {
    const Json& m = r[key];
    out += (std::string(key) == "twist" ? "Displacement twist (the paper's small-motion script: v from the first point)\n"
                                        : "Exact finite screw (Chasles axis of the same motion; labelled, not the paper's method)\n");
    if (m["kind"] == "zero") {
      out += "  no motion: the points did not move\n";
    } else if (m["kind"] == "translation") {
      out += fmt::format("  pure translation of {} {} along v = {}\n", fmtNum(m["distance"]), L, fmtVec(m["v"]));
    } else {
      out += fmt::format("  c = {} {} ({})\n", fmtVec(m["c"]), L, m["c_convention"].get<std::string>());
      out += fmt::format("  v = {}   p = {} {}/rad   dtheta = {} rad\n", fmtVec(m["v"]), fmtNum(m["p"]), L, fmtNum(m["dtheta"]));
    }
    out += fmt::format("  at {} {}: rotation {} rad, translation {} {}\n", fmtVec(m["at_reference"]["point"]), L, fmtVec(m["at_reference"]["rotation"]),
                       fmtVec(m["at_reference"]["translation"], 5), L);
  }
  return out;
}

}  // namespace app
