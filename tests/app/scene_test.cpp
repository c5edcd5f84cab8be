// Scene files: parsing, units, and errors that name file, line and field.
#include <catch2/catch.hpp>

#include <algorithm>

#include "app/scene/scene.h"

using Catch::Matchers::Contains;
using Catch::Matchers::WithinRel;

namespace {
const char* kGood = R"(name: test robot
units: {length: mm, force: N}
materials:
  steel: {E: 200 GPa, nu: 0.3}
stage: {reference_point: [0, 0, 50]}
constraints:
  - {name: a, from: [10, 0, 0], to: [10, 0, 50], diameter: 1, material: steel}
  - {name: b, from: [-10, 0, 0], to: [-10, 0, 50], diameter: "0.04 in", material: steel, loads: [axial, {moment: [0, 0, 1]}]}
actuation:
  - {name: push, constraint: a, force: 2}
  - {name: twist b, constraint: b, load: 2, moment: "1 N*mm"}
)";

// The error for `text`, which must fail.
app::SceneError errorOf(const std::string& text) {
  try {
    app::parseScene(text, "robot.yaml");
  } catch (const app::SceneError& e) {
    return e;
  }
  FAIL("the scene was accepted");
  throw;
}
}  // namespace

TEST_CASE("parseScene: a valid scene in mm and N becomes an SI mechanism", "[scene]") {
  const app::Scene s = app::parseScene(kGood, "robot.yaml");
  REQUIRE(s.mechanism.constraints.size() == 2);
  CHECK_THAT(s.mechanism.constraints[0].length(), WithinRel(0.05, 1e-12));
  CHECK_THAT(s.mechanism.referencePoint.z(), WithinRel(0.05, 1e-12));
  const double d = 0.04 * 0.0254, E = 200e9, I = M_PI * d * d * d * d / 64;
  CHECK_THAT(s.mechanism.constraints[1].section.EI1, WithinRel(E * I, 1e-12));
  CHECK_THAT(s.mechanism.constraints[1].section.GJ, WithinRel(E / 2.6 * 2 * I, 1e-12));  // G from nu
  REQUIRE(s.actuation.size() == 2);
  CHECK_THAT(s.actuation[0].value, WithinRel(2.0, 1e-15));
  CHECK(s.actuation[1].load == 1);
  CHECK_THAT(s.actuation[1].value, WithinRel(1e-3, 1e-12));
}

TEST_CASE("parseScene: errors name the file, the line and the field", "[scene]") {
  SECTION("missing field") {
    const auto e = errorOf("name: x\nmaterials: {m: {E: 1 GPa, G: 1 GPa}}\nconstraints:\n  - {name: a, from: [0,0,0], diameter: 1, material: m}\n");
    CHECK(e.where().line == 4);
    CHECK(e.field() == "constraints[0].to");
    CHECK_THAT(std::string(e.what()), Contains("robot.yaml:4:") && Contains("missing required field"));
  }
  SECTION("unknown unit") {
    const auto e = errorOf("name: x\nmaterials:\n  m: {E: 68 GPascal, G: 1 GPa}\nconstraints:\n  - {name: a, from: [0,0,0], to: [0,0,1], diameter: 1, material: m}\n");
    CHECK(e.where().line == 3);
    CHECK(e.field() == "materials.m.E");
    CHECK_THAT(e.message(), Contains("unknown unit 'GPascal'"));
  }
  SECTION("non-numeric value") {
    const auto e = errorOf("name: x\nmaterials: {m: {E: 1 GPa, G: 1 GPa}}\nconstraints:\n  - {name: a, from: [0,0,0], to: [0,zero,1], diameter: 1, material: m}\n");
    CHECK(e.where().line == 4);
    CHECK(e.field() == "constraints[0].to[1]");
    CHECK_THAT(e.message(), Contains("not a number"));
  }
  SECTION("zero-length leg") {
    const auto e = errorOf("name: x\nmaterials: {m: {E: 1 GPa, G: 1 GPa}}\nconstraints:\n  - {name: a, from: [0,0,1], to: [0,0,1], diameter: 1, material: m}\n");
    CHECK(e.where().line == 4);
    CHECK(e.field() == "constraints[0]");
    CHECK_THAT(e.message(), Contains("zero length"));
  }
  SECTION("unknown scene unit") {
    const auto e = errorOf("name: x\nunits: {length: cubit}\nconstraints: []\n");
    CHECK(e.where().line == 2);
    CHECK(e.field() == "units.length");
  }
  SECTION("misspelt key") {
    const auto e = errorOf("name: x\nmaterials: {m: {E: 1 GPa, G: 1 GPa}}\nconstraints:\n  - {name: a, form: [0,0,0], to: [0,0,1], diameter: 1, material: m}\n");
    CHECK(e.field() == "constraints[0].form");
    CHECK_THAT(e.message(), Contains("unknown field"));
  }
  SECTION("actuation of a passive constraint") {
    const auto e = errorOf("name: x\nmaterials: {m: {E: 1 GPa, G: 1 GPa}}\nconstraints:\n  - {name: a, from: [0,0,0], to: [0,0,1], diameter: 1, material: m, active: false}\nactuation:\n  - {name: go, constraint: a, force: 1}\n");
    CHECK(e.where().line == 6);
    CHECK_THAT(e.message(), Contains("passive"));
  }
  SECTION("YAML syntax") {
    const auto e = errorOf("name: x\nconstraints: [\n");
    CHECK(e.where().line >= 2);
    CHECK_THAT(e.message(), Contains("YAML syntax error"));
  }
}

TEST_CASE("loadScene: a missing file is a clear error", "[scene]") {
  CHECK_THROWS_WITH(app::loadScene("no/such/scene.yaml"), Contains("no/such/scene.yaml") && Contains("cannot open"));
}

TEST_CASE("parsePlane: y=0 and friends", "[scene]") {
  const app::UnitSystem in = app::UnitSystem::make("in", "lbf");
  const fact::Plane p = app::parsePlane("z = 2", in);
  CHECK(p.normal.z() == 1.0);
  CHECK_THAT(p.offset, WithinRel(0.0508, 1e-12));
  CHECK_THROWS_AS(app::parsePlane("w=1", in), app::UnitError);
}

TEST_CASE("parseScene: turntables and solve_twist entries", "[scene]") {
  const std::string base = std::string(kGood) + "views:\n  - {name: front, show: [mechanism]}\n";
  SECTION("a turntable of a known view, with defaults") {
    const app::Scene s = app::parseScene(base + "turntables:\n  - {name: spin, view: front}\n", "robot.yaml");
    REQUIRE(s.turntables.size() == 1);
    CHECK(s.turntables[0].frames == 36);
    CHECK(s.turntables[0].format == "gif");
  }
  SECTION("an unknown view, a bad frame count and a bad format name their line and field") {
    const int line = static_cast<int>(std::count(base.begin(), base.end(), '\n')) + 2;
    auto e = errorOf(base + "turntables:\n  - {name: spin, view: back}\n");
    CHECK(e.where().line == line);
    CHECK(e.field() == "turntables[0].view");
    CHECK_THAT(e.message(), Contains("no view named 'back'"));
    e = errorOf(base + "turntables:\n  - {name: spin, frames: 0}\n");
    CHECK(e.field() == "turntables[0].frames");
    e = errorOf(base + "turntables:\n  - {name: spin, format: avi}\n");
    CHECK(e.field() == "turntables[0].format");
  }
  SECTION("solve_twist in a wire scene solves the wires' loads (Eq. 16); a zero twist is refused") {
    const app::Scene s = app::parseScene(std::string(kGood) + "  - {name: lift, solve_twist: [0, 0, 0, 0, 0, 1]}\n", "robot.yaml");
    CHECK(s.actuation.back().mode == app::ActuationSpec::Mode::SolveLoads);
    const auto e = errorOf(std::string(kGood) + "  - {name: lift, solve_twist: [0, 0, 0, 0, 0, 0]}\n");
    CHECK(e.field() == "actuation[2].solve_twist");
  }
}
