#include "app/output/synthesis_report.h"

#include <fmt/format.h>

#include <cmath>

#include "app/output/report.h"

namespace app {

Json synthesisJson(const fact::Synthesis& s, const SynthesisRequest& r, const fact::SynthesisCandidate* chosen) {
  const UnitSystem& u = r.units;
  const double L = u.metresPerLength;
  Json desired = Json::array();
  for (const DesiredMotion& m : r.motions)
    desired.push_back(Json{{"name", m.name}, {"description", m.description}, {"twist", Json::array({m.twist.angular().x(), m.twist.angular().y(), m.twist.angular().z(),
                                                                                                   m.twist.linear().x() / L, m.twist.linear().y() / L, m.twist.linear().z() / L})}});
  Json cands = Json::array();
  for (std::size_t k = 0; k < s.candidates.size(); ++k) {
    const fact::SynthesisCandidate& c = s.candidates[k];
    Json j{{"rank", k + 1}, {"pfs", c.pfsName}, {"dof", c.dof}, {"status", fact::statusName(c.status)}, {"viable", c.viable()},
           {"constraint_space", c.constraintSpace}, {"notes", c.notes}};
    if (!c.mechanism.constraints.empty()) {
      Json angles = Json::array();
      for (double a : c.motionAngles) angles.push_back(a * 180.0 / M_PI);
      j["residual_angle_deg"] = c.residualAngle * 180.0 / M_PI;
      j["motion_angles_deg"] = angles;
      j["conditioning"] = c.conditioning;
      j["tuning"] = c.tuning;
      j["achieved_pfs"] = c.achievedPfs;
      j["achieved_afs"] = c.achievedAfs;
      Json wires = Json::array();
      for (const fact::Constraint& w : c.mechanism.constraints)
        wires.push_back(Json{{"name", w.name}, {"from", vec(w.groundEnd / L)}, {"to", vec(w.stageEnd / L)}, {"length", w.length() / L},
                             {"diameter", std::sqrt(4.0 * w.section.EA / (M_PI * r.options.youngsModulus)) / L}});
      j["wires"] = wires;
    }
    cands.push_back(j);
  }
  Json out{{"schema_version", kReportSchemaVersion},
           {"units", {{"length", u.length}, {"force", u.force}, {"angle", "deg"}}},
           {"size", r.options.size / L},
           {"material", {{"E_GPa", r.options.youngsModulus / 1e9}, {"G_GPa", r.options.shearModulus / 1e9}}},
           {"angle_tolerance_deg", r.options.angleTolerance * 180.0 / M_PI},
           {"desired", desired},
           {"afs", {{"type", s.afsType.name}, {"summary", s.afsType.summary}, {"m", s.m()}, {"center", vec(s.center / L)}}},
           {"candidates", cands},
           {"possible", s.best() != nullptr}};
  out["chosen"] = chosen ? Json(chosen->pfsName) : Json();
  if (!s.impossible.empty()) out["impossible"] = s.impossible;
  return out;
}

std::string synthesisText(const Json& r) {
  std::string out;
  const auto line = [&](const std::string& s) { out += s + "\n"; };
  const std::string L = r["units"]["length"];
  line(fmt::format("Synthesis of an active-constraint system (paper Sec. 4); lengths in {}, design size {:.6g} {}", L, r["size"].get<double>(), L));
  line("Step 1  desired motions:");
  for (const Json& m : r["desired"]) line("  " + m["name"].get<std::string>() + ": " + m["description"].get<std::string>());
  const Json& afs = r["afs"];
  line(fmt::format("Step 2  AFS: {} (m = {}): {}", afs["type"].get<std::string>(), afs["m"].get<int>(), afs["summary"].get<std::string>()));
  line(fmt::format("Step 3-6  PFS types with n = {} from the FACT library, ranked:", 6 - afs["m"].get<int>()));
  for (const Json& c : r["candidates"]) {
    std::string head = fmt::format("  {}. {}: {}", c["rank"].get<int>(), c["pfs"].get<std::string>(), c["status"].get<std::string>());
    if (c.contains("residual_angle_deg"))
      head += fmt::format(" (worst desired motion {:.3g} deg from the AFS; actuation conditioning {:.3f})", c["residual_angle_deg"].get<double>(), c["conditioning"].get<double>());
    line(head);
    for (const Json& n : c["notes"]) line("       " + n.get<std::string>());
  }
  if (r["chosen"].is_string()) {
    for (const Json& c : r["candidates"])
      if (c["pfs"] == r["chosen"]) {
        line(fmt::format("Chosen: {} with {} wires (E = {:.4g} GPa, G = {:.4g} GPa):", c["pfs"].get<std::string>(), c["wires"].size(),
                         r["material"]["E_GPa"].get<double>(), r["material"]["G_GPa"].get<double>()));
        for (const Json& w : c["wires"]) {
          const auto v = [](const Json& x) { return fmt::format("({:.4g}, {:.4g}, {:.4g})", x[0].get<double>(), x[1].get<double>(), x[2].get<double>()); };
          line(fmt::format("  {}: {} -> {} {}, length {:.4g}, diameter {:.4g}", w["name"].get<std::string>(), v(w["from"]), v(w["to"]), L,
                           w["length"].get<double>(), w["diameter"].get<double>()));
        }
      }
  } else if (r.contains("impossible")) {
    line("IMPOSSIBLE: " + r["impossible"].get<std::string>());
  }
  return out;
}

}  // namespace app
