#include "app/model/synthesized_scene.h"

#include <fmt/format.h>

#include <cmath>
#include <sstream>

namespace app {

namespace {

// Ten significant digits: the scene must reproduce the tuned AFS far inside Eq. (16)'s
// tolerance, so the coordinates cannot be rounded to what a report prints.
std::string num(double v) {
  if (std::abs(v) < 1e-14) v = 0.0;
  return fmt::format("{:.10g}", v);
}
std::string list(const fact::Vec3& v) { return "[" + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + "]"; }
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) out += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
  return out + "\"";
}

}  // namespace

std::vector<std::pair<std::string, std::string>> synthesisPanelViews(int pfsDof) {
  return {{"a-afs", "(a) desired motions and their AFS"},
          {"b-pfs", pfsDof == 0 ? "(b) PFS 0DOF: the wires hold the stage" : "(b) PFS that completes the AFS"},
          {"c-constraint-space", "(c) its constraint space"},
          {"d-topology", "(d) wires chosen from it"},
          {"e-tuned", "(e) tuned system and its AFS"}};
}

std::string synthesizedScene(const fact::Synthesis& s, const fact::SynthesisCandidate& c, const SynthesisRequest& r) {
  const UnitSystem& u = r.units;
  const double L = u.metresPerLength;
  std::ostringstream y;
  y << "# Synthesized with `factstudio synthesize` (paper Sec. 4).\n";
  for (const DesiredMotion& m : r.motions) y << "#   wanted: " << m.name << ": " << m.description << "\n";
  y << "# AFS " << s.afsType.name << " (m = " << s.m() << "); PFS " << c.pfsName << " (n = " << c.dof << "); the worst desired motion lies "
    << fmt::format("{:.3g}", c.residualAngle * 180.0 / M_PI) << " deg from the tuned AFS.\n";
  y << "name: " << quoted("Synthesized " + c.pfsName + " system") << "\n";
  y << "description: " << quoted("Wires along the constraint lines of a " + c.pfsName + " PFS, tuned so that the AFS holds the desired motions") << "\n";
  y << "units: {length: " << u.length << ", force: " << u.force << ", pressure: GPa}  # moduli of metal wires read best in GPa\n";
  y << "materials:\n  wire: {E: " << num(r.options.youngsModulus / 1e9) << " GPa, G: " << num(r.options.shearModulus / 1e9) << " GPa}\n";
  y << "stage:\n  reference_point: " << list(s.center / L) << "\n";
  y << "constraints:\n";
  for (const fact::Constraint& w : c.mechanism.constraints) {
    const double d = std::sqrt(4.0 * w.section.EA / (M_PI * r.options.youngsModulus));
    y << "  - {name: " << w.name << ", from: " << list(w.groundEnd / L) << ", to: " << list(w.stageEnd / L) << ", diameter: " << num(d / L) << ", material: wire}\n";
  }
  // Each desired motion, scaled to a small one (0.02 in scaled units) so that its loads
  // and its drawing are of a sensible size.
  y << "actuation:\n";
  std::vector<std::string> names;
  for (const DesiredMotion& m : r.motions) {
    const double size = fact::scaled(m.twist, r.options.size).norm();
    const fact::Twist t = m.twist * (0.02 * r.options.size / size);
    y << "  - {name: " << quoted(m.name) << ", solve_twist: [" << num(t.angular().x()) << ", " << num(t.angular().y()) << ", " << num(t.angular().z()) << ", "
      << num(t.linear().x() / L) << ", " << num(t.linear().y() / L) << ", " << num(t.linear().z() / L) << "]}\n";
    names.push_back(quoted(m.name));
  }
  std::string motionList;
  for (const std::string& n : names) motionList += (motionList.empty() ? "" : ", ") + n;
  y << "views:\n";
  const auto views = synthesisPanelViews(c.dof);
  // A 0DOF PFS has no freedoms to draw: its panel shows the stage held by the wires.
  const char* shows[] = {"[afs]", c.dof == 0 ? "[mechanism, freedom_space]" : "[afs, freedom_space]", "[constraint_space]", "[mechanism, constraint_space]",
                         "[mechanism, afs]"};
  for (std::size_t k = 0; k < views.size(); ++k) {
    y << "  # " << views[k].second << "\n";
    y << "  - {name: " << views[k].first << ", show: " << shows[k];
    if (k == 0 || k == 4) y << ", motions: [" << motionList << "]";
    y << "}\n";
  }
  return y.str();
}

}  // namespace app
