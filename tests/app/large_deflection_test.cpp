// End-to-end: the large-deflection model through the factstudio binary (analyze, render,
// animate) on the shipped scenes, on a robot driven past its limit point, and on bad input.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>

#include "support/arch_scene.h"
#include "support/cli_runner.h"
#include "support/report_json.h"
#include "support/temp_dir.h"

using Catch::Matchers::Contains;
using Json = nlohmann::json;
using testing::motionNamed;
using testing::factstudio;
using testing::Run;
using testing::source;

namespace {

// Every number in the document is finite (a NaN would be written as null, silently).
void checkFinite(const Json& j, const std::string& where = "") {
  if (j.is_number_float()) {
    INFO(where);
    CHECK(std::isfinite(j.get<double>()));
  }
  if (j.is_object())
    for (const auto& [k, v] : j.items()) checkFinite(v, where + "." + k);
  if (j.is_array())
    for (std::size_t i = 0; i < j.size(); ++i) checkFinite(j[i], where + "[" + std::to_string(i) + "]");
}

// A shallow arch of three wires with a fourth, vertical and active, pushing its crown
// down: it snaps through near 36 N (see the fact tests), so 100 N has no nearby equilibrium.
const char* const kArch = testing::kShallowArch;

}  // namespace

TEST_CASE("analyze --model large: the Fig. 10 robot beside the linear model and the FEA", "[large]") {
  const Run r = factstudio("analyze " + source("scenes/fig10-tca-robot.yaml") + " --model large --json");
  REQUIRE(r.exitCode == 0);
  const Json j = Json::parse(r.out);
  checkFinite(j);
  CHECK(j["model"]["name"] == "large");
  const Json& m = motionNamed(j, "leg1 at 9.3 psi");
  // The linear column is the paper's, unchanged: X' -0.9252, Z' 0.2904 (Table 2).
  CHECK(m["at_reference"]["translation"][0].get<double>() == Approx(-0.9252).margin(2e-4));
  CHECK(m["at_reference"]["translation"][2].get<double>() == Approx(0.2904).margin(2e-4));
  // Beside it, the rods: rotation matched to the FEA's 0.3693 rad by the calibration, and
  // the translation within 10 % of the FEA's X' -0.9817, Z' 0.1530 (Table 2).
  const Json& g = m["large"];
  CHECK(g["converged"].get<bool>());
  CHECK(g["dtheta"].get<double>() == Approx(0.3693).margin(1e-6));
  CHECK(g["three_point"]["at_reference"]["translation"][0].get<double>() == Approx(-0.9817).epsilon(0.10));
  CHECK(g["three_point"]["at_reference"]["translation"][2].get<double>() == Approx(0.1530).epsilon(0.10));
  CHECK(m["vs_measured"]["motion"] == "FEA 9.3 psi (Table 3)");
  CHECK(std::abs(m["vs_measured"]["large"]["translation_relative"][2].get<double>()) < 0.10);
  CHECK(m["vs_measured"]["linear"]["translation_relative"][2].get<double>() == Approx(0.898).margin(0.001));
  // Every leg as solved: a centre line from its ground end to the moved stage, and the
  // ground's reaction. The three reactions and the chamber-free stage balance: they sum to zero.
  REQUIRE(g["legs"].size() == 3);
  Json sum = Json::array({0, 0, 0, 0, 0, 0});
  for (const Json& leg : g["legs"]) {
    CHECK(leg["model"] == "rod");
    CHECK(leg["centre_line"].size() == 25);
    CHECK(leg["centre_line"][0][2].get<double>() == Approx(0.0).margin(1e-12));
    for (std::size_t k = 0; k < 6; ++k) sum[k] = sum[k].get<double>() + leg["ground_reaction"][k].get<double>();
  }
  for (std::size_t k = 0; k < 6; ++k) CHECK(std::abs(sum[k].get<double>()) < 1e-9);
  // The text report says the same, beside the measurement.
  const Run t = factstudio("analyze " + source("scenes/fig10-tca-robot.yaml"));
  CHECK(t.exitCode == 0);
  CHECK_THAT(t.out, Contains("large deflection (leg1 rod, leg2 rod, leg3 rod)") && Contains("against 'FEA 9.3 psi (Table 3)'"));
}

TEST_CASE("analyze --model large is deterministic", "[large]") {
  // The hexapod from rest, chambers pushing only.
  testing::TempDir tmp;
  std::string text = testing::shippedScene("scenes/fig9-tca-hexapod.yaml");
  text.erase(text.find("operating_point: {pressure: 7 psi}\n"), std::string("operating_point: {pressure: 7 psi}\n").size());
  const std::string args = "analyze " + tmp.write("hexapod.yaml", text) + " --model large --json";
  const Run a = factstudio(args), b = factstudio(args);
  REQUIRE(a.exitCode == 0);
  CHECK(a.out == b.out);
  checkFinite(Json::parse(a.out));
}

TEST_CASE("A load past a limit point: its load, exit 1, and the equilibrium reached on the path from rest", "[large]") {
  testing::TempDir tmp;
  const std::string scene = tmp.write("arch.yaml", kArch);
  const Run linear = factstudio("analyze " + scene);
  CHECK(linear.exitCode == 0);  // the linear model knows no limit point
  const Run r = factstudio("analyze " + scene + " --model large --json");
  CHECK(r.exitCode == 1);
  CHECK_THAT(r.err, Contains("push 100 N") && Contains("a limit point at"));
  const Json j = Json::parse(r.out);
  checkFinite(j);
  const Json& g = motionNamed(j, "push 100 N")["large"];
  CHECK_FALSE(g["converged"].get<bool>());
  // The limit of the path from rest is 20.79 N (an independent solver, displacement
  // control, the load dead at the crown; the pusher's follower load differs by 0.2 %).
  // Once 36.3 N: an equilibrium of a branch not connected to rest.
  CHECK(g["limit_point"].get<double>() * 100 == Approx(20.79).epsilon(0.005));
  CHECK(g["load_reached"].get<double>() <= g["limit_point"].get<double>());
  CHECK(g["load_reached"].get<double>() * 100 == Approx(20.79).epsilon(0.01));
  CHECK(g["stability"].contains("stable"));
  const Run text = factstudio("analyze " + scene + " --model large");
  CHECK(text.exitCode == 1);
  CHECK_THAT(text.out, Contains("LARGE DEFLECTION: a limit point at"));
}

TEST_CASE("Past limit points, follow: the snap-through followed to the asked load, and said", "[large]") {
  testing::TempDir tmp;
  std::string arch = kArch;
  arch.replace(arch.find("push 100 N, constraint: pusher, force: 100 N"), 44, "push 25 N, constraint: pusher, force: 25 N");
  const std::string scene = tmp.write("arch.yaml", arch);
  const Run r = factstudio("analyze " + scene + " --model large --past-limit-points follow --json");
  INFO(r.err);
  CHECK(r.exitCode == 0);
  const Json j = Json::parse(r.out);
  checkFinite(j);
  const Json& g = motionNamed(j, "push 25 N")["large"];
  CHECK(g["converged"].get<bool>());
  CHECK(g["limit_point"].get<double>() * 25 == Approx(20.79).epsilon(0.005));
  CHECK_THAT(g["message"].get<std::string>(), Contains("snapped through"));
  // The scene file says it too; a misspelt choice is a located error.
  const Run stop = factstudio("analyze " + tmp.write("stop.yaml", arch + "large_deflection: {past_limit_points: stop}\nmodel: large\n"));
  CHECK(stop.exitCode == 1);
  CHECK_THAT(stop.out, Contains("LARGE DEFLECTION: a limit point at"));
  const Run bad = factstudio("analyze " + tmp.write("bad.yaml", arch + "large_deflection: {past_limit_points: jump}\n"));
  CHECK(bad.exitCode == 2);
  CHECK_THAT(bad.err, Contains("bad.yaml:") && Contains("large_deflection.past_limit_points: expected stop or follow"));
  CHECK(factstudio("analyze " + scene + " --model large --past-limit-points jump").exitCode == 2);
}

TEST_CASE("Bad model choices fail with exit 2 and name the field", "[large]") {
  testing::TempDir tmp;
  const std::string fig10 = source("scenes/fig10-tca-robot.yaml");
  const Run r = factstudio("analyze " + fig10 + " --model huge");
  CHECK(r.exitCode == 2);
  CHECK_THAT(r.err, Contains("--model") && Contains("huge"));
  const Run legs = factstudio("analyze " + fig10 + " --active-legs springs");
  CHECK(legs.exitCode == 2);
  CHECK_THAT(legs.err, Contains("--active-legs"));
  const Run seg = factstudio("analyze " + fig10 + " --model large --segments 1");
  CHECK(seg.exitCode == 2);
  CHECK_THAT(seg.err, Contains("--segments"));

  const std::string base = testing::shippedScene("scenes/fig10-tca-robot.yaml");
  std::string huge = base;
  huge.replace(huge.find("model: large"), std::string("model: large").size(), "model: huge");
  const Run s = factstudio("analyze " + tmp.write("bad.yaml", huge));
  CHECK(s.exitCode == 2);
  const auto modelLine = 1 + std::count(huge.begin(), huge.begin() + static_cast<std::ptrdiff_t>(huge.find("model: huge")), '\n');
  CHECK_THAT(s.err, Contains("bad.yaml:" + std::to_string(modelLine) + ":8: model: expected linear or large"));
  const std::string seg1 = tmp.write("seg.yaml", "large_deflection: {segments: 1}\n" + base);
  CHECK_THAT(factstudio("analyze " + seg1).err, Contains("seg.yaml:1:") && Contains("large_deflection.segments"));
  // A TCA kept as a rod needs the chambers' blocked force: a plain force point says which point.
  std::string noBlocked = base;
  noBlocked.replace(noBlocked.find("match_rotation: 0.3693}"), std::string("match_rotation: 0.3693}").size(), "force: 0.0118 lbf}");
  const Run nb = factstudio("analyze " + tmp.write("noblocked.yaml", noBlocked));
  CHECK(nb.exitCode == 2);
  CHECK(nb.out.empty());
  CHECK_THAT(nb.err, Contains("calibrations.fea.points[2].blocked_force"));
  // ...which the ideal-actuator model does not need.
  CHECK(factstudio("analyze " + tmp.file("noblocked.yaml") + " --active-legs actuator").exitCode == 0);
}

TEST_CASE("animate --model large: solved poses, both models in the plot", "[large][animate]") {
  testing::TempDir tmp;
  const Run r = factstudio("animate " + source("scenes/fig10-tca-robot.yaml") +
                           " --model large --actuation leg1 --sweep 0:9.3psi --frames 4 --size 48x36 --spp 1 -q -o " + tmp.file("a"));
  REQUIRE(r.exitCode == 0);
  const std::string svg = testing::slurp(tmp.file("a/plot.svg"));
  CHECK_THAT(svg, Contains("large deflection") && Contains("stroke-dasharray") && Contains("X' large") && Contains("Z' linear"));
  // The linear sweep's plot has no large-deflection curve.
  REQUIRE(factstudio("animate " + source("scenes/fig10-tca-robot.yaml") +
                     " --model linear --actuation leg1 --sweep 0:9.3psi --frames 4 --size 48x36 --spp 1 -q -o " + tmp.file("b"))
              .exitCode == 0);
  CHECK_THAT(testing::slurp(tmp.file("b/plot.svg")), !Contains("large deflection"));
  // Frames differ between the models at 9.3 psi: the legs are drawn as solved.
  CHECK(factstudio("diff " + tmp.file("a/frame-0003.png") + " " + tmp.file("b/frame-0003.png")).exitCode == 1);
}

TEST_CASE("Gravity: the legs' and the stage's weight in the large model, motions measured from the sag", "[large]") {
  testing::TempDir tmp;
  std::string scene = testing::shippedScene("scenes/fig10-tca-robot.yaml");
  scene.replace(scene.find("silicone: {E: 316 kPa, G: 117.55 kPa}"), std::string("silicone: {E: 316 kPa, G: 117.55 kPa}").size(),
                "silicone: {E: 316 kPa, G: 117.55 kPa, density: 1070 kg/m^3}");
  scene.replace(scene.find("stage:\n"), std::string("stage:\n").size(), "gravity: [0, 0, -1 g0]\nstage:\n  mass: 20 g\n");
  const Run r = factstudio("analyze " + tmp.write("heavy.yaml", scene) + " --json");
  REQUIRE(r.exitCode == 0);
  const Json j = Json::parse(r.out);
  checkFinite(j);
  CHECK(j["model"]["gravity"][2].get<double>() == Approx(-9.80665 / 0.0254).epsilon(1e-12));  // in/s^2
  const Json& g = motionNamed(j, "leg1 at 9.3 psi")["large"];
  REQUIRE(g.contains("sag"));
  CHECK(g["sag"]["reference_displacement"][2].get<double>() < -1e-3);  // the robot sinks under its weight
  // The calibration still matches the FEA rotation, measured from the sagging robot.
  CHECK(g["dtheta"].get<double>() == Approx(0.3693).margin(1e-6));
  // The linear model knows no gravity: its motions are the same as without.
  const Json plain = Json::parse(factstudio("analyze " + source("scenes/fig10-tca-robot.yaml") + " --json").out);
  CHECK(motionNamed(j, "leg1 at 9.3 psi")["twist"] == motionNamed(plain, "leg1 at 9.3 psi")["twist"]);

  // Densities and masses must say their unit.
  std::string bare = scene;
  bare.replace(bare.find("density: 1070 kg/m^3"), std::string("density: 1070 kg/m^3").size(), "density: 1070");
  const Run b = factstudio("analyze " + tmp.write("bare.yaml", bare));
  CHECK(b.exitCode == 2);
  CHECK_THAT(b.err, Contains("materials.silicone.density") && Contains("needs a unit"));
}
