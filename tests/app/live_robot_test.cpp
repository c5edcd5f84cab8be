// The live robot (app/web/live_robot.h), which the browser's Actuation panel runs compiled to
// WebAssembly, against `factstudio analyze`: read from the model description the page is
// given, a slider's pressures solve to the motion analyze reports for the same pressures.

#include <catch2/catch.hpp>

#include "app/model/model_json.h"
#include "app/scene/scene.h"
#include "app/web/live_robot.h"
#include "support/arch_scene.h"
#include "support/cli_runner.h"
#include "support/temp_dir.h"

using Json = nlohmann::json;
using testing::factstudio;
using testing::Run;
using testing::source;

namespace {

const Json& motionNamed(const Json& report, const std::string& name) {
  for (const Json& m : report["motions"])
    if (m["name"] == name) return m;
  FAIL("no motion " << name);
  return report;
}

// The page's readouts against analyze's: dtheta, v, c and the X'Y'Z' translation, to 1e-9
// of the largest of each.
void checkSameMotion(const Json& live, const Json& reported) {
  CHECK(live["dtheta"].get<double>() == Approx(reported["dtheta"].get<double>()).epsilon(1e-9));
  for (const char* key : {"v", "c"})
    for (std::size_t k = 0; k < 3; ++k) {
      INFO(key << "[" << k << "]");
      double scale = 0.0;
      for (const Json& x : reported[key]) scale = std::max(scale, std::abs(x.get<double>()));
      CHECK(std::abs(live[key][k].get<double>() - reported[key][k].get<double>()) <= 1e-9 * scale);
    }
  const Json& a = live["at_reference"]["translation"];
  const Json& b = reported["at_reference"]["translation"];
  double scale = 0.0;
  for (const Json& x : b) scale = std::max(scale, std::abs(x.get<double>()));
  for (std::size_t k = 0; k < 3; ++k) CHECK(std::abs(a[k].get<double>() - b[k].get<double>()) <= 1e-9 * scale);
}

app::LiveRobot fromDescription(const std::string& scenePath) {
  return app::LiveRobot(app::sceneFromModelJson(app::modelJson(app::loadScene(scenePath)), "robot.json"));
}

}  // namespace

TEST_CASE("LiveRobot: Fig. 10's leg 1 at 5 and 9.3 psi, warm from the slider's last place, is analyze --model large", "[live]") {
  const Run r = factstudio("analyze " + source("scenes/fig10-tca-robot.yaml") + " --model large --json");
  REQUIRE(r.exitCode == 0);
  const Json report = Json::parse(r.out);
  app::LiveRobot live = fromDescription(source("scenes/fig10-tca-robot.yaml"));
  const Json d = live.describe();
  REQUIRE(d["actuators"].size() == 9);
  CHECK(d["actuators"][0]["name"] == "leg1.chamber1");
  CHECK(d["actuators"][0]["unit"] == "psi");
  CHECK(d["actuators"][0]["hi"].get<double>() == Approx(9.3).epsilon(1e-12));
  // Up the slider in steps, as a hand drags it: each solve continues from the last.
  for (double p : {1.0, 2.5, 5.0}) live.solve(Json{{"values", {p, p, p, 0, 0, 0, 0, 0, 0}}, {"model", "large"}});
  const Json at5 = live.solve(Json{{"values", {5.0, 5.0, 5.0, 0, 0, 0, 0, 0, 0}}, {"model", "large"}});
  CHECK(at5["converged"].get<bool>());
  checkSameMotion(at5["motion"], motionNamed(report, "leg1 at 5 psi")["large"]["three_point"]);
  const Json at93 = live.solve(Json{{"values", {9.3, 9.3, 9.3, 0, 0, 0, 0, 0, 0}}, {"model", "large"}});
  checkSameMotion(at93["motion"], motionNamed(report, "leg1 at 9.3 psi")["large"]["three_point"]);
  // The stage pose the drawing moves to, metres: the analyze pose in the scene's inches.
  const Json& pose = motionNamed(report, "leg1 at 9.3 psi")["large"]["pose"];
  for (std::size_t k = 0; k < 3; ++k) CHECK(at93["stage"]["translation"][k].get<double>() / 0.0254 == Approx(pose["translation"][k].get<double>()).margin(1e-9));
  REQUIRE(at93["legs"].size() == 3);
  CHECK(at93["legs"][0]["centre_line"].size() == 25);
  CHECK_THAT(at93["scene_entry"].get<std::string>(), Catch::Contains("- {name: \"leg1 live\", constraint: \"leg1\", pressures: [9.3 psi, 9.3 psi, 9.3 psi]}"));
  // The linear model: Table 2's X' and Z' at 9.3 psi.
  const Json lin = live.solve(Json{{"values", {9.3, 9.3, 9.3, 0, 0, 0, 0, 0, 0}}, {"model", "linear"}});
  CHECK(lin["motion"]["at_reference"]["translation"][0].get<double>() == Approx(-0.9252).margin(2e-4));
  CHECK(lin["motion"]["at_reference"]["translation"][2].get<double>() == Approx(0.2904).margin(2e-4));
}

TEST_CASE("LiveRobot: the hexapod off its operating point is analyze with that leg's pressures set", "[live]") {
  const Run r = factstudio("analyze " + source("scenes/fig9-tca-hexapod.yaml") +
                           " --model large --json --set 'actuation[0]={name: rotation about x, constraint: leg1, pressures: [8 psi, 6 psi, 7.5 psi]}'");
  REQUIRE(r.exitCode == 0);
  const Json report = Json::parse(r.out);
  app::LiveRobot live = fromDescription(source("scenes/fig9-tca-hexapod.yaml"));
  const Json d = live.describe();
  REQUIRE(d["actuators"].size() == 18);
  CHECK(d["actuators"][0]["start"].get<double>() == Approx(7.0));
  std::vector<double> values(18, 7.0);
  REQUIRE(d["actuators"][0]["constraint"] == "leg1");
  values[0] = 8.0, values[1] = 6.0, values[2] = 7.5;
  const Json out = live.solve(Json{{"values", values}, {"model", "large"}});
  CHECK(out["converged"].get<bool>());
  checkSameMotion(out["motion"], report["motions"][0]["large"]["three_point"]);
}

TEST_CASE("LiveRobot: past a limit point the last equilibrium is kept, and coming back recovers", "[live]") {
  testing::TempDir tmp;
  const std::string scene = tmp.write("arch.yaml", testing::kShallowArch);
  app::LiveRobot live = fromDescription(scene);
  REQUIRE(live.actuators().size() == 1);
  CHECK(live.actuators()[0].name == "pusher");
  const Json at10 = live.solve(Json{{"values", {10.0}}, {"model", "large"}});
  REQUIRE(at10["converged"].get<bool>());
  // The path from rest turns back at 20.79 N (tests/app/large_deflection_test.cpp).
  const Json at30 = live.solve(Json{{"values", {30.0}}, {"model", "large"}});
  CHECK_FALSE(at30["converged"].get<bool>());
  CHECK(at30["kept"].get<bool>());
  CHECK(at30["limit_point"].is_number());
  CHECK(at30["stage"] == at10["stage"]);
  // The entry to paste reads back as the same motion.
  const std::string entry = at10["scene_entry"].get<std::string>();
  CHECK(entry == "- {name: \"pusher live\", constraint: \"pusher\", load: 1, force: 10 N}\n");
  std::string pasted = testing::kShallowArch;
  pasted.replace(pasted.find("  - {name: push 100 N"), std::string::npos, "  " + entry);
  const Run again = factstudio("analyze " + tmp.write("pasted.yaml", pasted) + " --model large --json");
  REQUIRE(again.exitCode == 0);
  CHECK(Json::parse(again.out)["motions"][0]["large"]["three_point"]["dtheta"].get<double>() == Approx(at10["motion"]["dtheta"].get<double>()).epsilon(1e-9));
  const Json back = live.solve(Json{{"values", {10.0}}, {"model", "large"}});
  CHECK(back["converged"].get<bool>());
  CHECK(back["motion"]["dtheta"].get<double>() == Approx(at10["motion"]["dtheta"].get<double>()).margin(1e-12));
  // A request that is not one names its field.
  CHECK_THROWS_WITH(live.solve(Json{{"values", {1.0, 2.0}}}), Catch::Contains("request.values: expected 1"));
  CHECK_THROWS_WITH(live.solve(Json{{"values", {1e9}}}), Catch::Contains("values[0]: pusher must be within its range"));
  CHECK_THROWS_WITH(live.solve(Json{{"values", {1.0}}, {"model", "big"}}), Catch::Contains("request.model"));
}
