#include "app/output/report.h"
#include "app/output/number_text.h"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <tuple>

#include "app/model/unit_json.h"
#include "fact/screw.h"

namespace app {
namespace {

std::string fmtVec(const Json& v, int digits = 4) {
  if (v.is_null()) return "-";
  return vectorText(v.get<std::vector<double>>(), digits);
}

std::string fmtNum(const Json& x, int digits = 4) {
  if (x.is_null()) return "-";
  if (x.is_string()) return x.get<std::string>();
  return decimalText(x.get<double>(), digits);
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

}  // namespace

Json unitsJson(const UnitSystem& u) {
  return Json{{"length", u.length},
              {"force", u.force},
              {"angle", "rad"},
              {"moment", u.label(Dimension::Moment)},
              {"pressure", u.label(Dimension::Pressure)},
              {"modulus", u.label(Dimension::Pressure)},
              {"twist", "[rad, rad, rad, " + u.length + ", " + u.length + ", " + u.length + "]"},
              {"wrench", "[" + u.force + " x3, " + u.label(Dimension::Moment) + " x3]"}};
}

namespace {

// Relative error of each component of `model` against `measured`, or null for components
// the measurement shows as next to nothing (below 2 % of its largest, like the FEA's Y'
// 0.0045 in beside X' 0.98 in), where a percentage says nothing.
Json relativeErrors(const fact::Vec3& model, const fact::Vec3& measured) {
  Json out = Json::array();
  const double big = measured.cwiseAbs().maxCoeff();
  for (int k = 0; k < 3; ++k)
    out.push_back(std::abs(measured[k]) > 2e-2 * big && big > 0 ? Json((model[k] - measured[k]) / std::abs(measured[k])) : Json());
  return out;
}

Json comparisonJson(const fact::Twist& model, const fact::Twist& measured, const fact::Vec3& reference, double L) {
  const fact::Vec3 tm = model.displacementAt(reference) / L, tr = measured.displacementAt(reference) / L;
  return Json{{"rotation_error", vec(model.angular() - measured.angular())},
              {"translation_error", vec(tm - tr)},
              {"rotation_relative", relativeErrors(model.angular(), measured.angular())},
              {"translation_relative", relativeErrors(tm, tr)}};
}

// One chamber of a pressure solve: its force and, where it has a calibration, its pressure;
// the linear model's bounded solve also says whether it was held at a bound, and at an
// operating point the change from the force held there.
Json chamberLoadJson(const AppliedLoad& l, const Scene& scene, bool linear) {
  const UnitSystem& u = scene.units;
  const fact::Constraint& c = scene.mechanism.constraints[l.constraint];
  Json e{{"constraint", c.name}, {"load", *l.load + 1}, {"kind", loadName(c, *l.load)}, {"force", u.fromSi(l.magnitude, Dimension::Force)}, {"force_unit", u.force}};
  if (linear) e["at_bound"] = l.atBound;
  if (l.pressure) e["pressure"] = u.fromSi(*l.pressure, Dimension::Pressure);
  if (linear && l.operatingPressure) {
    e["operating_pressure"] = u.fromSi(*l.operatingPressure, Dimension::Pressure);
    e["force_change"] = u.fromSi(l.change, Dimension::Force);
  }
  return e;
}

// A motion's loads as the reports write them, for the linear model or the large one.
Json motionLoadsJson(const MotionLoads& ml, const Scene& scene, bool linear, const std::optional<double>& missedByDegrees) {
  const UnitSystem& u = scene.units;
  const auto unitOf = [](const AppliedLoad& l) { return l.moment ? Dimension::Moment : Dimension::Force; };
  const auto loadJson = [&](const AppliedLoad& l) {
    const fact::Constraint& c = scene.mechanism.constraints[l.constraint];
    return Json{{"constraint", c.name}, {"load", l.load ? Json(*l.load + 1) : Json("all chambers")},
                {"kind", l.load ? loadName(c, *l.load) : std::string("axial force (all chambers alike)")},
                {"magnitude", u.fromSi(l.magnitude, unitOf(l))}, {"unit", u.label(unitOf(l))}};
  };
  using Choice = MotionLoads::Choice;
  Json j;
  switch (ml.choice) {
    case Choice::Given:
    case Choice::MatchRotation:
    case Choice::MatchMotion:
      j = loadJson(ml.loads.front());
      j["chosen"] = ml.choice == Choice::Given           ? std::string("given")
                    : ml.choice == Choice::MatchMotion ? "matches the rotation of '" + ml.motion + "'"
                                                       : fmt::format("matches a rotation of {:.6g} rad", ml.rotation);
      break;
    case Choice::Pressures: {
      Json ps = Json::array();
      for (double p : ml.pressures) ps.push_back(u.fromSi(p, Dimension::Pressure));
      j = Json{{"kind", "chamber pressures"}, {"pressures", ps}, {"unit", u.label(Dimension::Pressure)}};
      if (linear) {
        j["constraint"] = scene.mechanism.constraints[ml.loads.front().constraint].name;
        j["chosen"] = "calibration '" + ml.calibration + "'";
      } else {
        Json forces = Json::array();
        for (const AppliedLoad& l : ml.loads) forces.push_back(u.fromSi(l.magnitude, Dimension::Force));
        j["chamber_forces"] = forces;
        j["force_unit"] = u.force;
      }
      break;
    }
    case Choice::SolvedLoads: {
      Json loads = Json::array();
      for (const AppliedLoad& l : ml.loads) loads.push_back(loadJson(l));
      j = Json{{"kind", linear ? "solved loads (Eq. 16)" : "loads solved on the large-deflection model"}, {"loads", loads}};
      j[linear ? "in_afs" : "reachable"] = ml.reached;
      break;
    }
    case Choice::SolvedPressures: {
      Json chambers = Json::array();
      for (const AppliedLoad& l : ml.loads) chambers.push_back(chamberLoadJson(l, scene, linear));
      j = Json{{"kind", linear ? "solved chamber pressures" : "chamber pressures solved on the large-deflection model"},
               {"chambers", chambers},
               {"unit", u.label(Dimension::Pressure)},
               {"reachable", ml.reached}};
      if (linear && ml.operatingPressure) j["operating_pressure"] = u.fromSi(*ml.operatingPressure, Dimension::Pressure);
      break;
    }
  }
  if (ml.solved()) {
    j["relative_residual"] = ml.relativeResidual;
    j["desired"] = twistJson(ml.desired, u);
    if (linear && missedByDegrees) j["nearest_angle_deg"] = *missedByDegrees;
    if (!linear) j["corrections"] = ml.corrections;
  }
  if (!ml.legModel.empty()) j["as"] = ml.legModel;
  return j;
}

Json largeJson(const LargeMotion& lm, const fact::Twist& linear, const Scene& scene, double lengthScale, int segments) {
  const UnitSystem& u = scene.units;
  const double L = u.metresPerLength;
  const fact::Vec3 ref = scene.mechanism.referencePoint;
  Json legs = Json::array();
  for (std::size_t i = 0; i < lm.equilibrium.legs.size(); ++i) {
    const fact::LegEquilibrium& leg = lm.equilibrium.legs[i];
    Json line = Json::array();
    for (const fact::RodNode& n : leg.nodes) line.push_back(vec(n.position / L));
    legs.push_back(Json{{"name", scene.mechanism.constraints[i].name},
                        {"model", lm.idealActuator[i] ? "ideal actuator" : "rod"},
                        {"shape_solved", leg.shapeSolved},
                        {"ground_reaction", leg.groundReaction ? wrenchJson(*leg.groundReaction, u) : Json()},
                        {"centre_line", line}});
  }
  Json points = Json::array();
  for (const fact::Vec3& p : lm.points) points.push_back(vec(p / L));
  Json three = screwJson(lm.threePoint, u, ref, scene.axisPlane, lengthScale, 1e-9);
  three["points"] = points;
  const fact::Vec3 moved = lm.equilibrium.stage.applyToPoint(ref);
  Json j{{"converged", lm.converged},
         {"load_reached", lm.loadReached},
         {"load", lm.loads ? motionLoadsJson(*lm.loads, scene, false, std::nullopt) : Json()},
         {"legs", legs},
         {"pose", Json{{"rotation_vector", vec(fact::rotationLog(lm.equilibrium.stage.rotation()))}, {"translation", vec(lm.equilibrium.stage.translation() / L)}}},
         {"finite_screw", screwJson(lm.screw, u, ref, scene.axisPlane, lengthScale, 1e-9)},
         {"three_point", three},
         {"dtheta", lm.threePoint.angular().norm()},
         {"reference_displacement", vec((moved - ref) / L)},
         {"minus_linear", Json{{"rotation", vec(lm.threePoint.angular() - linear.angular())},
                               {"translation", vec((lm.threePoint.displacementAt(ref) - linear.displacementAt(ref)) / L)}}},
         {"solver", Json{{"iterations", lm.iterations}, {"load_steps", lm.loadSteps}, {"residual", lm.residual}, {"segments_per_rod", segments}}},
         {"stability", Json{{"stable", lm.stable}, {"lowest_stiffness", lm.lowestStiffness}}}};
  if (lm.limitPoint) j["limit_point"] = *lm.limitPoint;
  if (lm.sag) {
    // Under gravity the motion is measured from here, as an experiment would measure it.
    j["sag"] = Json{{"rotation_vector", vec(fact::rotationLog(lm.sag->rotation()))},
                    {"translation", vec(lm.sag->translation() / L)},
                    {"reference_displacement", vec((lm.sag->applyToPoint(ref) - ref) / L)}};
  }
  if (lm.operatingPose) {
    // At an operating point the motion is measured from the pose held there.
    j["operating_pose"] = Json{{"rotation_vector", vec(fact::rotationLog(lm.operatingPose->rotation()))},
                               {"translation", vec(lm.operatingPose->translation() / L)},
                               {"reference_displacement", vec((lm.operatingPose->applyToPoint(ref) - ref) / L)}};
  }
  if (!lm.message.empty()) j["message"] = lm.message;
  return j;
}

}  // namespace

Json motionJson(const Motion& m, const SceneMotions& all, const Scene& scene, double lengthScale) {
  const UnitSystem& u = scene.units;
  const fact::Vec3 ref = scene.mechanism.referencePoint;
  // Solved motions carry round-off of the solver's tolerance in their rotation.
  const bool solved = m.loads && m.loads->solved();
  Json j = screwJson(m.twist, u, ref, scene.axisPlane, lengthScale, solved ? 1e-6 : 1e-12);
  j["name"] = m.name;
  j["source"] = m.source;
  if (m.loads) j["load"] = motionLoadsJson(*m.loads, scene, true, m.missedByDegrees);
  if (m.large) j["large"] = largeJson(*m.large, m.twist, scene, lengthScale, all.options.segments);
  if (const Motion* meas = m.measured.empty() ? nullptr : all.find(m.measured)) {
    Json c{{"motion", meas->name},
           {"rotation", vec(meas->twist.angular())},
           {"translation", vec(meas->twist.displacementAt(ref) / u.metresPerLength)},
           {"linear", comparisonJson(m.twist, meas->twist, ref, u.metresPerLength)}};
    if (m.large) c["large"] = comparisonJson(m.large->threePoint, meas->twist, ref, u.metresPerLength);
    j["vs_measured"] = c;
  }
  return j;
}

Json analysisJson(const Scene& scene, const fact::Analysis& a) { return analysisJson(scene, a, computeMotions(scene, a)); }

Json analysisJson(const Scene& scene, const fact::Analysis& a, const SceneMotions& sm) {
  const UnitSystem& u = scene.units;
  const fact::Mechanism& mech = scene.mechanism;
  Json r;
  r["schema_version"] = kReportSchemaVersion;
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
  for (const Motion& motion : sm.motions) motions.push_back(motionJson(motion, sm, scene, a.lengthScale));
  r["motions"] = motions;
  if (sm.options.model == MotionModel::Large) {
    r["model"] = Json{{"name", "large"}, {"description", LargeDeflectionModel::describe(sm.options)},
                      {"gravity", vec(mech.gravity / u.metresPerLength)}, {"gravity_unit", u.label(Dimension::Acceleration)},
                      {"active_legs", sm.options.activeLegs == ActiveLegModel::Rod ? "rod" : sm.options.activeLegs == ActiveLegModel::Actuator ? "actuator" : "auto"},
                      {"segments_per_rod", sm.options.segments}};
  } else {
    r["model"] = Json{{"name", "linear"}, {"description", "linear FACT: small motions, Eq. (10)-(16)"}};
  }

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
  const double cond = fact::conditionNumber(a.stiffness, a.lengthScale);
  r["stiffness"] = Json{{"K_TW", K},
                        {"units", fmt::format("rows [f ({0}) x3; tau ({1}) x3], columns [w (rad) x3; v ({2}) x3]", u.force, u.label(Dimension::Moment), u.length)},
                        {"condition_number", std::isfinite(cond) ? Json(cond) : Json("infinite")},
                        {"ill_conditioned", !(cond <= fact::kIllConditioned)}};
  return r;
}

namespace {

template <class Line>
void largeText(const Json& g, const std::string& L, const Line& line) {
  if (!g["converged"].get<bool>()) {
    line("    LARGE DEFLECTION: " + g["message"].get<std::string>());
    line(fmt::format("      shown: the equilibrium reached at {:.1f} % of the load", 100.0 * g["load_reached"].get<double>()));
  }

  const Json& t = g["three_point"];
  std::string legs;
  for (const Json& leg : g["legs"]) legs += (legs.empty() ? "" : ", ") + leg["name"].get<std::string>() + " " + leg["model"].get<std::string>();
  line("    large deflection (" + legs + "):");
  const Json& load = g["load"];
  if (load.contains("magnitude"))
    line(fmt::format("      load {} = {} {} ({}; {})", load["kind"].get<std::string>(), fmtNum(load["magnitude"]), load["unit"].get<std::string>(),
                     load["chosen"].get<std::string>(), load["as"].get<std::string>()));
  else if (load.contains("chamber_forces"))
    line(fmt::format("      chamber forces {} {} ({})", fmtVec(load["chamber_forces"]), load["force_unit"].get<std::string>(), load["as"].get<std::string>()));
  else if (load.contains("chambers")) {
    std::string list;
    for (const Json& ch : load["chambers"])
      if (ch.contains("pressure") && ch["pressure"].get<double>() > 1e-9)
        list += fmt::format("{}{} ch{} {:.3g}", list.empty() ? "" : ", ", ch["constraint"].get<std::string>(), ch["load"].get<std::size_t>(), ch["pressure"].get<double>());
    line(fmt::format("      {} ({}): {}", load["kind"].get<std::string>(), load["unit"].get<std::string>(), list.empty() ? "none" : list));
    line(fmt::format("      {} (relative residual {:.3g} after {} corrections)", load["reachable"].get<bool>() ? "reachable" : "OUT OF REACH: the nearest solved motion is shown",
                     load["relative_residual"].get<double>(), load["corrections"].get<int>()));
  } else if (load.contains("loads")) {
    std::string list;
    for (const Json& l : load["loads"])
      list += fmt::format("{}{} {} {}", list.empty() ? "" : ", ", l["constraint"].get<std::string>(), fmtNum(l["magnitude"]), l["unit"].get<std::string>());
    line("      " + load["kind"].get<std::string>() + ": " + list);
    line(fmt::format("      {} (relative residual {:.3g} after {} corrections)", load["reachable"].get<bool>() ? "reached" : "NOT REACHED: the nearest solved motion is shown",
                     load["relative_residual"].get<double>(), load["corrections"].get<int>()));
  }
  if (t["kind"] == "rotation" || t["kind"] == "screw") {
    line(fmt::format("      three-point script: c = {} {}, v = {}, p = {} {}/rad, dtheta = {} rad", fmtVec(t["c"]), L, fmtVec(t["v"]), fmtNum(t["p"]), L,
                     fmtNum(t["dtheta"])));
    const Json& e = g["finite_screw"];
    if (e["kind"] == "rotation" || e["kind"] == "screw")
      line(fmt::format("      exact finite screw: c = {} {}, p = {} {}/rad", fmtVec(e["c"]), L, fmtNum(e["p"]), L));
  } else if (t["kind"] == "translation") {
    line(fmt::format("      pure translation of {} {} along v = {}", fmtNum(t["distance"]), L, fmtVec(t["v"])));
  } else {
    line("      no motion");
  }
  line(fmt::format("      X'Y'Z' rotation {} rad   translation {} {}", fmtVec(t["at_reference"]["rotation"]), fmtVec(t["at_reference"]["translation"]), L));
  line(fmt::format("      minus linear: rotation {} rad   translation {} {}", fmtVec(g["minus_linear"]["rotation"]), fmtVec(g["minus_linear"]["translation"]), L));
  if (g.contains("sag"))
    line(fmt::format("      measured from the sag under gravity (reference point moved {} {} by the robot's weight alone)", fmtVec(g["sag"]["reference_displacement"]), L));
  const Json& sv = g["solver"];
  line(fmt::format("      solver: {} Newton iterations, {} load steps, residual {:.2g}", sv["iterations"].get<int>(), sv["load_steps"].get<int>(),
                   sv["residual"].get<double>()));
  if (g["converged"].get<bool>() && g.contains("message")) line("      " + g["message"].get<std::string>());  // a snap-through followed
  if (g.contains("stability") && !g["stability"]["stable"].get<bool>())
    line(fmt::format("      UNSTABLE equilibrium: the stage's tangent stiffness has a negative eigenvalue ({:.4g} in the robot's stiffness scale); a "
                     "disturbance moves the stage away from it",
                     g["stability"]["lowest_stiffness"].get<double>()));
}

std::string percentages(const Json& rel) {
  std::string out;
  const char* axis[] = {"X'", "Y'", "Z'"};
  for (std::size_t k = 0; k < 3; ++k)
    if (!rel[k].is_null()) out += fmt::format("{}{} {:+.1f} %", out.empty() ? "" : ", ", axis[k], 100.0 * rel[k].get<double>());
  return out.empty() ? "-" : out;
}

template <class Line>
void comparisonText(const Json& c, bool large, const Line& line) {
  line("    against '" + c["motion"].get<std::string>() + "': translation errors " + std::string("linear ") + percentages(c["linear"]["translation_relative"]) +
       (large ? "; large deflection " + percentages(c["large"]["translation_relative"]) : std::string()));
}

}  // namespace

std::string analysisText(const Json& r) {
  const Json& U = r["units"];
  const std::string L = U["length"], F = U["force"];
  std::string out;
  const auto line = [&](const std::string& s) { out += s + "\n"; };
  line("FACT analysis: " + r["name"].get<std::string>());
  line("Scene: " + r["scene"].get<std::string>());
  if (r.contains("model") && r["model"]["name"] == "large") line("Model: linear FACT and, beside it, " + r["model"]["description"].get<std::string>());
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
        if (m["load"].contains("operating_pressure"))
          line(fmt::format("    from the operating point: every chamber at {:.3g} {}", m["load"]["operating_pressure"].get<double>(), m["load"]["unit"].get<std::string>()));
        line(fmt::format("    {} (relative residual {:.3g})",
                         m["load"]["reachable"].get<bool>()
                             ? std::string("reachable")
                             : fmt::format("OUT OF REACH: the nearest reachable twist is shown, {:.3g} deg from the one asked for", m["load"]["nearest_angle_deg"].get<double>()),
                         m["load"]["relative_residual"].get<double>()));
      } else if (m.contains("load") && m["load"].contains("in_afs")) {
        std::string list;
        for (const Json& l : m["load"]["loads"])
          list += fmt::format("{}{} {} {}", list.empty() ? "" : ", ", l["constraint"].get<std::string>(), fmtNum(l["magnitude"]), l["unit"].get<std::string>());
        line("    solved loads (Eq. (16)): " + list);
        line(fmt::format("    {} (relative residual {:.3g})",
                         m["load"]["in_afs"].get<bool>()
                             ? std::string("in the AFS")
                             : fmt::format("NOT in the AFS: the nearest reachable twist is shown, {:.3g} deg from the one asked for", m["load"]["nearest_angle_deg"].get<double>()),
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
      if (m.contains("large")) largeText(m["large"], L, line);
      if (m.contains("vs_measured")) comparisonText(m["vs_measured"], m.contains("large"), line);
    }
  }
  line("");
  line("Stiffness K_TW (" + r["stiffness"]["units"].get<std::string>() + ")");
  if (r["stiffness"].contains("ill_conditioned") && r["stiffness"]["ill_conditioned"].get<bool>())
    line(fmt::format("  ! K_TW is ill-conditioned (condition number {}, past {:g}): the stage is far stiffer in some directions than in others, "
                     "and the motions above may have lost most of their digits",
                     r["stiffness"]["condition_number"].is_number() ? fmt::format("{:.3g}", r["stiffness"]["condition_number"].get<double>()) : "infinite",
                     fact::kIllConditioned));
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
  return Json{{"schema_version", kReportSchemaVersion},
              {"scene", scene.path},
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
  Json loads = Json::array();
  for (const AppliedLoad& l : cs.loads) loads.push_back(chamberLoadJson(l, scene, true));
  std::string verdict = s.reachable ? "reachable: these chamber pressures produce the twist"
                                    : fmt::format("OUT OF REACH with chambers that can only push up to their maximum pressure (relative residual {:.3g}); "
                                                  "the pressures shown give the nearest reachable twist",
                                                  s.relativeResidual);
  return Json{{"schema_version", kReportSchemaVersion}, {"scene", scene.path}, {"name", scene.name}, {"units", unitsJson(u)}, {"pressure_unit", u.label(Dimension::Pressure)},
              {"desired", twistJson(desired, u)}, {"loads", loads}, {"achieved", twistJson(s.achieved, u)},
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

Json largeLoadsJson(const Scene& scene, const fact::Analysis& a, const fact::Twist& desired, bool pressures, std::optional<double> maxPressure) {
  const UnitSystem& u = scene.units;
  LargeDeflectionModel model(scene, a, scene.model);
  const auto n = static_cast<Eigen::Index>(a.afs.loads.size());
  Eigen::VectorXd lo = Eigen::VectorXd::Constant(n, -INFINITY), hi = Eigen::VectorXd::Constant(n, INFINITY);
  for (Eigen::Index k = 0; pressures && k < n; ++k) {
    const std::size_t i = a.afs.loads[static_cast<std::size_t>(k)].constraint;
    if (!scene.tcas[i].hasChambers || scene.tcas[i].calibration.empty()) continue;
    std::tie(lo[k], hi[k]) = chamberForceRange(model.calibrationFor(i), maxPressure);
  }
  const LargeDeflectionModel::TwistSolve ts = model.solveForTwist(desired, lo, hi);
  Json loads = Json::array();
  for (std::size_t k = 0; k < ts.terms.size(); ++k) {
    const fact::Constraint& c = scene.mechanism.constraints[ts.terms[k].constraint];
    const Dimension dim = c.loads[ts.terms[k].load].kind == fact::LoadSpec::Kind::Moment ? Dimension::Moment : Dimension::Force;
    Json e{{"constraint", c.name}, {"load", ts.terms[k].load + 1}, {"kind", loadName(c, ts.terms[k].load)}, {"magnitude", u.fromSi(ts.terms[k].magnitude, dim)},
           {"unit", u.label(dim)}, {"leg_model", model.legIsRod(ts.terms[k].constraint) ? "rod" : "ideal actuator"}};
    if (std::isfinite(hi[static_cast<Eigen::Index>(k)]))
      e["pressure"] = u.fromSi(model.calibrationFor(ts.terms[k].constraint)
                                   .pressure(3.0 * std::clamp(ts.terms[k].magnitude, lo[static_cast<Eigen::Index>(k)], hi[static_cast<Eigen::Index>(k)])),
                               Dimension::Pressure);
    loads.push_back(e);
  }
  const double L = u.metresPerLength;
  Json j{{"model", LargeDeflectionModel::describe(scene.model)},
         {"loads", loads},
         {"pressure_unit", u.label(Dimension::Pressure)},
         {"converged", ts.motion.converged},
         {"reachable", ts.reachable},
         {"relative_residual", ts.relativeResidual},
         {"corrections", ts.corrections},
         {"achieved", twistJson(ts.motion.screw, u)},
         {"finite_screw", screwJson(ts.motion.screw, u, scene.mechanism.referencePoint, scene.axisPlane, a.lengthScale, 1e-9)},
         {"reference_displacement", vec((ts.motion.equilibrium.stage.applyToPoint(scene.mechanism.referencePoint) - scene.mechanism.referencePoint) / L)}};
  if (!ts.motion.converged) j["message"] = ts.motion.message;
  return j;
}

std::string largeLoadsText(const Json& g) {
  std::string out = "Large deflection (" + g["model"].get<std::string>() + "):\n";
  for (const Json& l : g["loads"])
    out += fmt::format("  {:<10} {:<4} {:<14} {:>10.6g} {:<4} {}{}\n", l["constraint"].get<std::string>(), l["load"].get<std::size_t>(), l["kind"].get<std::string>(),
                       l["magnitude"].get<double>(), l["unit"].get<std::string>(), l.contains("pressure") ? fmt::format("at {:.3g} {} ", l["pressure"].get<double>(), g["pressure_unit"].get<std::string>()) : "",
                       "(" + l["leg_model"].get<std::string>() + ")");
  const std::string verdict = !g["converged"].get<bool>() ? "DID NOT CONVERGE: " + g["message"].get<std::string>()
                              : g["reachable"].get<bool>() ? "the solved motion is the desired twist (its exact finite screw)"
                                                           : "NOT REACHED: the nearest solved motion is shown";
  out += fmt::format("  relative residual {:.3g} after {} corrections: {}\n", g["relative_residual"].get<double>(), g["corrections"].get<int>(), verdict);
  return out;
}

Json pointsTwistJson(const fact::StagePoints& before, const fact::StagePoints& after, const UnitSystem& u,
                     const fact::Vec3& reference, const std::optional<fact::Plane>& plane) {
  double scale = reference.norm();
  for (const auto* set : {&before, &after})
    for (const fact::Vec3& p : *set) scale = std::max(scale, p.norm());
  if (!(scale > 0)) scale = 1.0;
  Json small = screwJson(fact::displacementTwist(before, after), u, reference, plane, scale);
  small["name"] = "displacement twist";
  small["source"] = "measured (small-motion twist)";
  Json exact = screwJson(fact::finiteScrewTwist(before, after), u, reference, plane, scale);
  exact["name"] = "exact finite screw";
  exact["source"] = "measured (exact finite screw)";
  return Json{{"schema_version", kReportSchemaVersion}, {"units", unitsJson(u)}, {"twist", small}, {"exact_finite_screw", exact}};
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

namespace {
void requireFinite(const Json& j, const std::string& where) {
  if (j.is_number_float() && !std::isfinite(j.get<double>()))
    throw std::logic_error("internal error: the report holds a non-finite number at " + (where.empty() ? std::string("its top") : where) + "; please report this");
  if (j.is_object())
    for (const auto& [k, v] : j.items()) requireFinite(v, where.empty() ? k : where + "." + k);
  if (j.is_array())
    for (std::size_t i = 0; i < j.size(); ++i) requireFinite(j[i], where + "[" + std::to_string(i) + "]");
}
}  // namespace

std::string jsonText(const Json& report) {
  requireFinite(report, "");
  return report.dump(2, ' ', false, Json::error_handler_t::replace);
}

std::string jsonLine(const Json& record) {
  requireFinite(record, "");
  return record.dump(-1, ' ', false, Json::error_handler_t::replace);
}

}  // namespace app
