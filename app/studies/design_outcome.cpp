#include "app/studies/design_outcome.h"

#include "app/model/motions.h"
#include "app/model/workspace.h"
#include "app/model/unit_json.h"
#include "app/output/workspace_report.h"
#include "fact/analysis.h"
#include "fact/mechanism.h"

namespace app {

namespace {

std::optional<fact::Vec3> vec3Of(const Json& j) {
  if (!j.is_array()) return std::nullopt;
  return fact::Vec3(j[0].get<double>(), j[1].get<double>(), j[2].get<double>());
}

MotionOutcome outcomeOf(const Motion& m, const Scene& scene, double lengthScale) {
  MotionOutcome o;
  o.name = m.name;
  o.twist = o.screw = m.twist;
  double tolerance = 1e-12;
  if (m.large) {
    if (!m.large->converged) o.failure = m.large->message;
    o.twist = m.large->threePoint;
    o.screw = m.large->screw;
    tolerance = 1e-9;
  }
  // The same reduction the reports make (screwJson), so a study row reads like `analyze`.
  const Json s = screwJson(o.twist, scene.units, scene.mechanism.referencePoint, scene.axisPlane, lengthScale, tolerance);
  o.dtheta = s.value("dtheta", 0.0);
  o.c = vec3Of(s["c"]);
  o.v = s["kind"] == "translation" ? std::nullopt : vec3Of(s["v"]);
  if (s["p"].is_number()) o.p = s["p"].get<double>();
  o.translation = *vec3Of(s["at_reference"]["translation"]);
  return o;
}

}  // namespace

std::vector<std::string> analyticalMotionNames(const Scene& scene) {
  std::vector<std::string> names;
  for (const ActuationSpec& a : scene.actuation) names.push_back(a.name);
  return names;
}

namespace {

// The design's workspace, one thread, summarised from its rows as `workspace` does.
WorkspaceOutcome workspaceOf(const Scene& scene, const fact::Analysis& a, const ModelOptions& options, const WorkspaceRequest& request) {
  WorkspaceOptions wo;
  wo.axes = workspaceAxes(scene, request.actuate);
  wo.samples = request.samples;
  wo.point = scene.mechanism.referencePoint;
  const Workspace w(scene, a, options, wo);
  const Json j = summariseWorkspace(scene, w, workspaceRun(scene, w, options, "csv")).finish(std::nullopt);
  WorkspaceOutcome out;
  out.convergedFraction = j.at("converged_fraction").get<double>();
  out.hullVolume = j.at("convex_hull").at("volume").get<double>();
  out.alphaVolume = j.at("alpha_shape").at("volume").get<double>();
  const Json& r = j.at("ranges");
  if (!r.at("x").is_null()) {
    out.box = std::array<double, 6>{r.at("x")[0].get<double>(), r.at("x")[1].get<double>(), r.at("y")[0].get<double>(),
                                    r.at("y")[1].get<double>(), r.at("z")[0].get<double>(), r.at("z")[1].get<double>()};
    out.maxTilt = r.at("tilt")[1].get<double>();
  }
  out.rank = j.at("rank").get<int>();
  if (!j.at("worst_condition").is_null()) out.worstCondition = j.at("worst_condition").at("condition").get<double>();
  return out;
}

}  // namespace

DesignOutcome evaluateDesign(const Scene& scene, const ModelOptions& options, const WorkspaceRequest* workspace) {
  DesignOutcome out;
  try {
    const fact::Analysis a = fact::analyze(scene.mechanism);
    out.dof = a.dof();
    out.pfsType = a.pfsType.name;
    out.afsType = a.afsType.name;
    const SceneMotions sm = computeMotions(scene, a, options);
    for (const std::string& name : analyticalMotionNames(scene)) {
      const Motion* m = sm.find(name);
      if (!m) throw std::logic_error("the motion of actuation entry '" + name + "' was not computed");
      out.motions.push_back(outcomeOf(*m, scene, a.lengthScale));
    }
    if (workspace && workspace->samples > 0) out.workspace = workspaceOf(scene, a, options, *workspace);
  } catch (const UnitError& e) {  // the workspace's actuators, as this design has them
    out = DesignOutcome{};
    out.error = std::string("workspace: ") + e.what();
  } catch (const fact::MechanismError& e) {
    out = DesignOutcome{};
    out.error = e.what();
  } catch (const SceneError& e) {
    out = DesignOutcome{};
    out.error = e.what();
  }
  return out;
}

}  // namespace app
