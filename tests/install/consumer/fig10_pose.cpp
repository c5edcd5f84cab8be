// The Fig. 10 robot built in code, without a scene file (or read from the model description
// `factstudio export` writes, given as the argument), and its pose at 9.3 psi in all three
// chambers of leg 1 by the large-deflection model: what `factstudio analyze
// scenes/fig10-tca-robot.yaml --model large` reports for "leg1 at 9.3 psi". Prints the
// stage's rotation vector (rad) and translation (in), one number per line.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "app/model/model_json.h"
#include "app/model/motions.h"
#include "fact/analysis.h"
#include "fact/tca.h"

namespace {

app::Scene builtInCode() {
  app::Scene scene;
  scene.name = "Three-legged TCA robot (Fig. 10), built in code";
  scene.units = app::UnitSystem::make("in", "lbf", "psi");
  const app::UnitSystem& u = scene.units;
  const auto in = [&](double x, double y, double z) { return fact::Vec3(u.toSi(x, app::Dimension::Length), u.toSi(y, app::Dimension::Length), u.toSi(z, app::Dimension::Length)); };
  const double E = app::parseQuantity("316 kPa", app::Dimension::Pressure, u), G = app::parseQuantity("117.55 kPa", app::Dimension::Pressure, u);

  // A pressure table whose 5 and 9.3 psi forces rotate the stage by the FEA's angles.
  app::CalibrationSpec fea;
  fea.name = "fea";
  fea.points = {{0.0, 0.0, false, 0.0, 0.0}, {u.toSi(5, app::Dimension::Pressure), 0.0, true, 0.0299, std::nullopt},
                {u.toSi(9.3, app::Dimension::Pressure), 0.0, true, 0.3693, std::nullopt}};
  scene.calibrations.push_back(fea);

  scene.mechanism.referencePoint = in(0, 0, 4.88);
  // Legs on a circle of radius 1.5574 in, at 0, 120 and 240 deg (the scene's polar pattern).
  const double R = 1.5574, turn = 120.0 * M_PI / 180.0;
  const fact::Vec3 feet[3] = {in(R, 0, 0), in(R * std::cos(turn), R * std::sin(turn), 0), in(R * std::cos(2 * turn), R * std::sin(2 * turn), 0)};
  for (int i = 0; i < 3; ++i) {
    fact::Constraint leg;
    leg.name = "leg" + std::to_string(i + 1);
    leg.kind = fact::ConstraintKind::Tca;
    leg.groundEnd = feet[i];
    leg.stageEnd = feet[i] + in(0, 0, 4.75);
    leg.section = fact::BeamSection::roundRod(u.toSi(0.5298, app::Dimension::Length), E, G);
    app::TcaSpec tca;
    tca.hasChambers = true;
    tca.chambers.radialOffset = u.toSi(0.13, app::Dimension::Length);
    tca.chambers.diameter = u.toSi(0.125, app::Dimension::Length);
    tca.chambers.effectiveLength = u.toSi(4.4, app::Dimension::Length);
    tca.calibration = "fea";
    leg.loads = fact::chamberLoads(leg, tca.chambers);
    scene.mechanism.constraints.push_back(leg);
    scene.tcas.push_back(tca);
  }

  app::ActuationSpec at93;
  at93.name = "leg1 at 9.3 psi";
  at93.constraint = 0;
  at93.mode = app::ActuationSpec::Mode::Pressures;
  at93.allChambers = true;
  at93.pressures.fill(u.toSi(9.3, app::Dimension::Pressure));
  scene.actuation.push_back(at93);
  return scene;
}

}  // namespace

int main(int argc, char** argv) {
  app::Scene scene;
  if (argc > 1) {
    std::ifstream in(argv[1]);
    std::stringstream text;
    text << in.rdbuf();
    scene = app::sceneFromModelJson(text.str(), argv[1]);
  } else {
    scene = builtInCode();
  }
  const app::UnitSystem& u = scene.units;
  app::ModelOptions large;
  large.model = app::MotionModel::Large;
  const fact::Analysis analysis = fact::analyze(scene.mechanism);
  const app::SceneMotions motions = app::computeMotions(scene, analysis, large);
  const app::LargeMotion& m = *motions.find("leg1 at 9.3 psi")->large;
  if (!m.converged) {
    std::fprintf(stderr, "did not converge: %s\n", m.message.c_str());
    return 1;
  }
  const fact::Vec3 r = fact::rotationLog(m.equilibrium.stage.rotation()), t = m.equilibrium.stage.translation() / u.metresPerLength;
  for (double x : {r.x(), r.y(), r.z(), t.x(), t.y(), t.z()}) std::printf("%.17g\n", x);
  return 0;
}
