// The model description (app/model/model_json.h): a scene read back from its description
// is the same robot, so both models' motions come out the same to the last bit; and a
// description that is not one is an error naming its field.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "app/model/model_json.h"
#include "app/model/motions.h"
#include "app/output/report.h"
#include "app/scene/scene.h"
#include "fact/analysis.h"
#include "support/cli_runner.h"

using Catch::Matchers::Contains;

namespace {

// The report's motions, by the given model: every twist, load and pose of the scene.
nlohmann::json motionsByModel(const app::Scene& scene, app::MotionModel model) {
  const fact::Analysis a = fact::analyze(scene.mechanism);
  app::ModelOptions options = scene.model;
  options.model = model;
  return app::analysisJson(scene, a, app::computeMotions(scene, a, options))["motions"];
}

std::string edited(const std::string& text, const std::string& from, const std::string& to) {
  std::string out = text;
  const auto at = out.find(from);
  REQUIRE(at != std::string::npos);
  return out.replace(at, from.size(), to);
}

}  // namespace

TEST_CASE("A scene read back from its model description computes the same motions, by both models", "[model-json]") {
  const auto scene = GENERATE(as<std::string>{}, "scenes/fig3-three-wires.yaml", "scenes/fig6-two-wires.yaml", "scenes/fig7-stewart-platform.yaml",
                              "scenes/fig9-tca-hexapod.yaml", "scenes/fig10-tca-robot.yaml");
  INFO(scene);
  const app::Scene original = app::loadScene(testing::source(scene));
  const std::string description = app::modelJson(original);
  const app::Scene back = app::sceneFromModelJson(description, "robot.json");
  CHECK(app::modelJson(back) == description);  // doubles survive the text exactly
  CHECK(motionsByModel(back, app::MotionModel::Linear) == motionsByModel(original, app::MotionModel::Linear));
  CHECK(motionsByModel(back, app::MotionModel::Large) == motionsByModel(original, app::MotionModel::Large));
}

TEST_CASE("An operating point, gravity and force scales survive the model description", "[model-json]") {
  std::string text = testing::shippedScene("scenes/fig9-tca-hexapod.yaml");
  text = edited(text, "operating_point: {pressure: 7 psi}\n", "operating_point: {pressure: 6 psi}\ngravity: [0, 0, -9.81]\n");
  testing::TempDir tmp;
  const app::Scene original =
      app::loadScene(tmp.write("hexapod.yaml", text), {app::parseSceneOverride("defaults.tca.chambers.force_scale=[1, 0.9, 1.1]"),
                                                         app::parseSceneOverride("materials.silicone.density=1100 kg/m^3")});
  REQUIRE(original.mechanism.gravity.norm() > 0);
  const app::Scene back = app::sceneFromModelJson(app::modelJson(original), "robot.json");
  CHECK(back.tcas[0].forceScale[1] == 0.9);
  CHECK(back.tcas[0].operatingPressure == original.tcas[0].operatingPressure);
  CHECK(motionsByModel(back, app::MotionModel::Large) == motionsByModel(original, app::MotionModel::Large));
}

TEST_CASE("A model description that is not one is an error naming its field", "[model-json][robust]") {
  const std::string good = app::modelJson(app::loadScene(testing::source("scenes/fig10-tca-robot.yaml")));
  const auto refused = [](const std::string& text, const std::string& expected) {
    CHECK_THROWS_WITH(app::sceneFromModelJson(text, "robot.json"), Contains("robot.json: ") && Contains(expected));
  };
  refused("{\"format\": ", "not JSON");
  refused("{\"format\": \"glTF\"}", "not a model description");
  refused(edited(good, "\"version\": 1", "\"version\": 7"), "version 1 model description is read here, not version 7");
  refused(edited(good, "\"EA\": ", "\"EA\": \"stiff\", \"x\": "), "constraints[0].section.EA: expected a finite number");
  refused(edited(good, "\"mass_per_length\"", "\"mass\""), "constraints[0].mass_per_length: missing");
  refused(edited(good, "\"kind\": \"tca\"", "\"kind\": \"spring\""), "constraints[0].kind: expected one of wire, tca, got 'spring'");
  refused(edited(good, "\"constraint\": 0", "\"constraint\": 3"), "actuation[0].constraint: expected an index below 3");
  refused(edited(good, "\"motion\": \"FEA 5 psi (Table 3)\"", "\"motion\": \"FEA 6 psi\""), "actuation[0].motion: no measured motion named 'FEA 6 psi'");
  refused(edited(good, "\"calibration\": \"fea\"", "\"calibration\": \"cad\""), "tcas[0].calibration: no calibration named 'cad'");
  refused(edited(good, "\"segments\": 24", "\"segments\": 1"), "model.segments");
  // A chamber pressure below zero, and pressures on a leg without chambers.
  nlohmann::json j = nlohmann::json::parse(good);
  j["actuation"][3]["pressures"][1] = -1.0;
  refused(j.dump(), "actuation[3].pressures: chambers only push");
  j = nlohmann::json::parse(good);
  j["tcas"][0]["chambers"] = nullptr;
  refused(j.dump(), "actuation[0]: all_chambers and pressures drive a TCA with chambers");
  // A mechanism the analysis cannot accept is its error, as from a scene file.
  j = nlohmann::json::parse(good);
  j["constraints"][1]["to"] = j["constraints"][1]["from"];
  CHECK_THROWS_AS(app::sceneFromModelJson(j.dump(), "robot.json"), fact::MechanismError);
}

TEST_CASE("export writes the model description of a scene", "[model-json][cli]") {
  testing::TempDir tmp;
  const std::string out = tmp.file("fig10.json");
  const testing::Run r = testing::factstudio("export " + testing::source("scenes/fig10-tca-robot.yaml") + " -o " + out + " --quiet");
  REQUIRE(r.exitCode == 0);
  const app::Scene back = app::sceneFromModelJson(testing::slurp(out), out);
  CHECK(back.mechanism.constraints.size() == 3);
  CHECK(back.actuation.size() == 6);
  testing::rejected(testing::factstudio("export " + testing::source("scenes/fig10-tca-robot.yaml") + " --view fig10-robot -o " + tmp.file("x.json")),
                    "a model description has none");
  CHECK_FALSE(std::filesystem::exists(tmp.file("x.json")));
}
