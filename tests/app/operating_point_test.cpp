// The hexapod of Fig. 9 at its operating point (every chamber at 7 psi): each of the six
// motions, and each reversed, is reached with pressures inside the calibration, and its
// figure draws the solved axis under the motion's name. Without the operating point, push-
// only chambers cannot make five of them: those figures draw the nearest reachable motion
// and say so.
#include <catch2/catch.hpp>

#include <fstream>

#include "app/output/figures.h"
#include "app/output/gallery.h"
#include "app/model/motions.h"
#include "app/output/report.h"
#include "app/scene/scene.h"
#include "fact/analysis.h"
#include "fact/screw.h"
#include "support/cli_runner.h"

using Catch::Matchers::Contains;

namespace {

const char* kMotions[] = {"rotation about x", "rotation about y", "rotation about z", "translation along x", "translation along y", "translation along z"};

// The largest distance of `part`'s vertices from the screw axis of `t` (a line through its
// point along its direction).
double distanceFromAxis(const geometry::Part& part, const fact::Twist& t, double scale) {
  const fact::ScrewParameters sp = fact::decompose(t, scale, 1e-6);
  double far = 0;
  for (const auto& q : part.mesh.positions) {
    const fact::Vec3 d = q.cast<double>() - sp.point;
    far = std::max(far, (d - sp.direction * d.dot(sp.direction)).norm());
  }
  return far;
}

const geometry::Part* partNamed(const geometry::Figure& f, const std::string& name) {
  for (const geometry::Part& p : f.parts)
    if (p.name == name) return &p;
  return nullptr;
}

std::string withoutOperatingPoint(const std::string& scene) {
  std::string text = testing::shippedScene(scene);
  const auto at = text.find("operating_point: {pressure: 7 psi}\n");
  REQUIRE(at != std::string::npos);
  return text.erase(at, std::string("operating_point: {pressure: 7 psi}\n").size());
}

}  // namespace

TEST_CASE("Fig. 9 hexapod at its operating point: all six motions, both ways, within the calibration", "[tca][operating]") {
  const app::Scene scene = app::loadScene(testing::source("scenes/fig9-tca-hexapod.yaml"));
  const fact::Analysis a = fact::analyze(scene.mechanism);
  for (const app::ActuationSpec& spec : scene.actuation) {
    double lowest = 1e9, highest = -1e9;
    for (double sign : {1.0, -1.0}) {
      INFO(spec.name << (sign > 0 ? "" : ", reversed"));
      const app::ChamberSolve cs = app::solveChambers(scene, a, spec.desired * sign, std::nullopt);
      CHECK(cs.solution.reachable);
      CHECK(cs.solution.relativeResidual <= 1e-6);
      const auto psi = [&](const std::optional<double>& p) { return scene.units.fromSi(p.value(), app::Dimension::Pressure); };
      for (const auto& ch : cs.loads) lowest = std::min(lowest, psi(ch.pressure)), highest = std::max(highest, psi(ch.pressure));
      CHECK(psi(cs.loads[0].operatingPressure) == Approx(7.0));
    }
    INFO(spec.name);
    CHECK(lowest >= 0.0);  // inside the calibration, 0 to 9.3 psi
    CHECK(highest <= 9.3);
    CHECK(lowest < 7.0);  // chambers let down as well as pumped up
    CHECK(highest > 7.0);
  }
  // Each view draws the solved axis under its own name; the gallery caption names it plainly.
  const app::SceneMotions motions = app::computeMotions(scene, a);
  const app::Json report = app::analysisJson(scene, a);
  for (std::size_t k = 0; k < 6; ++k) {
    const std::string name = kMotions[k];
    INFO(name);
    const app::Motion* m = motions.find(name);
    REQUIRE(m);
    CHECK_FALSE(m->missedByDegrees);
    REQUIRE(scene.actuation[k].name == name);
    CHECK(fact::scaled(m->twist - scene.actuation[k].desired, a.lengthScale).norm() <=
          1e-6 * fact::scaled(m->twist, a.lengthScale).norm());
    for (const app::ViewSpec& view : app::viewsOf(scene)) {
      if (view.motions.size() != 1 || view.motions[0] != name) continue;
      const geometry::Figure f = app::figureFor(scene, a, view);
      bool keyed = false;
      for (const auto& e : f.legend) keyed = keyed || e.text == name;
      CHECK(keyed);
      const geometry::Part* axis = partNamed(f, name + " axis");
      REQUIRE(axis);
      if (fact::decompose(m->twist, a.lengthScale, 1e-6).isScrew()) CHECK(distanceFromAxis(*axis, m->twist, a.lengthScale) < 0.1 * 0.0254);  // within the tube
      CHECK_THAT(app::viewCaption(scene, view, report), !Contains("nearest reachable"));
    }
  }
}

TEST_CASE("Fig. 9 hexapod from rest: a motion out of reach is drawn as the nearest reachable one, titled and captioned so", "[tca][operating]") {
  testing::TempDir tmp;
  const std::string path = tmp.write("hexapod.yaml", withoutOperatingPoint("scenes/fig9-tca-hexapod.yaml"));
  const app::Scene scene = app::loadScene(path);
  const fact::Analysis a = fact::analyze(scene.mechanism);
  const app::SceneMotions motions = app::computeMotions(scene, a);
  const app::Json report = app::analysisJson(scene, a);
  int missed = 0;
  for (const char* name : kMotions) {
    const app::Motion* m = motions.find(name);
    REQUIRE(m);
    if (!m->missedByDegrees) continue;
    ++missed;
    INFO(name << ": " << *m->missedByDegrees << " deg away");
    CHECK(*m->missedByDegrees > 0.1);
    for (const app::ViewSpec& view : app::viewsOf(scene)) {
      if (view.motions.size() != 1 || view.motions[0] != name) continue;
      const geometry::Figure f = app::figureFor(scene, a, view);
      std::string keyed;
      for (const auto& e : f.legend)
        if (e.swatch == geometry::Swatch::kMark) keyed = e.text;
      CHECK_THAT(keyed, Contains("nearest reachable to '" + std::string(name) + "'") && Contains("\xC2\xB0 away"));
      CHECK(keyed != name);
      // What is drawn is the motion solved, not the one asked for: its axis, or where that
      // misses the figure (fig9d's once lay 43 in away and drew nothing), a note in the key.
      const std::string shown = keyed.substr(0, keyed.find(" (its axis lies outside the figure)"));
      const geometry::Part* axis = partNamed(f, shown + " axis");
      if (axis && fact::decompose(m->twist, a.lengthScale, 1e-6).isScrew()) CHECK(distanceFromAxis(*axis, m->twist, a.lengthScale) < 0.1 * 0.0254);
      if (!axis) CHECK_THAT(keyed, Contains("its axis lies outside the figure"));
      CHECK(partNamed(f, shown + " moved stage"));
      CHECK_THAT(app::viewCaption(scene, view, report), Contains("the nearest reachable motion to '" + std::string(name) + "'") && Contains("cannot make"));
    }
  }
  CHECK(missed == 5);  // all but the lift along z, as push-only chambers from rest
  CHECK_THAT(app::analysisText(report), Contains("OUT OF REACH: the nearest reachable twist is shown") && Contains("deg from the one asked for"));
}

TEST_CASE("operating_point: checked where it is read", "[tca][operating][robust]") {
  testing::TempDir tmp;
  const std::string shipped = testing::shippedScene("scenes/fig9-tca-hexapod.yaml");
  std::string outside = shipped;
  outside.replace(outside.find("{pressure: 7 psi}"), 17, "{pressure: 12 psi}");
  const testing::Run r = testing::factstudio("analyze " + tmp.write("outside.yaml", outside));
  CHECK(r.exitCode == 2);
  CHECK_THAT(r.err, Contains("outside.yaml:") && Contains("operating_point.pressure") && Contains("within calibration 'tca' (0 to 9.3 psi)"));
  std::string perLeg = shipped;
  perLeg.replace(perLeg.find("calibration: tca,"), 17, "calibration: tca, operating_pressure: 10 psi,");
  const testing::Run r2 = testing::factstudio("analyze " + tmp.write("leg.yaml", perLeg));
  CHECK(r2.exitCode == 2);
  CHECK_THAT(r2.err, Contains("constraints[0].operating_pressure"));
  std::string wires = testing::shippedScene("scenes/fig3-three-wires.yaml");
  wires.replace(wires.find("stage:"), 6, "operating_point: {pressure: 3 psi}\nstage:");
  const testing::Run r4 = testing::factstudio("analyze " + tmp.write("wires.yaml", wires));
  CHECK(r4.exitCode == 2);
  CHECK_THAT(r4.err, Contains("operating_point") && Contains("no TCA"));
}

TEST_CASE("Fig. 9 hexapod at its operating point in the large-deflection model: the rods hold the operating pose, and the six motions are reached from it", "[tca][operating][large]") {
  const testing::Run r = testing::factstudio("analyze --json --model large " + testing::source("scenes/fig9-tca-hexapod.yaml"));
  REQUIRE(r.exitCode == 0);
  const app::Json j = app::Json::parse(r.out);
  int motions = 0;
  for (const app::Json& m : j["motions"]) {
    if (!m.contains("large")) continue;
    ++motions;
    INFO(m["name"].get<std::string>());
    const app::Json& g = m["large"];
    CHECK(g["converged"].get<bool>());
    CHECK(g["load"]["reachable"].get<bool>());
    CHECK(g["load"]["relative_residual"].get<double>() <= 1e-6);
    for (const app::Json& ch : g["load"]["chambers"]) {
      CHECK(ch["pressure"].get<double>() >= 0.0);
      CHECK(ch["pressure"].get<double>() <= 9.3);
    }
    // Every chamber at 7 psi lifts the stage: the motion is measured from there, not from rest.
    CHECK(g["operating_pose"]["translation"][2].get<double>() > 0.01);
    // The solved finite screw is the motion asked for, from the operating pose.
    for (int k = 0; k < 6; ++k)
      CHECK_THAT(g["finite_screw"]["twist"][k].get<double>(), Catch::Matchers::WithinAbs(g["load"]["desired"][k].get<double>(), 1e-7));
  }
  CHECK(motions == 6);
}
