// Parametric scenes (app/scene/scene_expand.h): parameters, expressions, patterns, defaults
// and includes, against the literal scenes they stand for, and their errors at the line of
// the expression, pattern or include that made them.

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <Eigen/Geometry>

#include <cmath>
#include <filesystem>
#include <random>
#include <string>

#include "app/scene/scene.h"
#include "app/scene/scene_expand.h"
#include "app/scene/scene_paths.h"
#include "app/studies/study.h"
#include "geometry/file_access.h"
#include "support/cli_runner.h"
#include "support/paper_mechanisms.h"
#include "support/report_json.h"

namespace {

using testing::factstudio;
using testing::rejected;
using testing::source;
using testing::TempDir;

// A scene's JSON report with the field that names its file taken out.
std::string reportOf(const std::string& args) {
  const testing::Run r = factstudio("analyze " + args + " --json -q");
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  auto j = nlohmann::json::parse(r.out);
  j.erase("scene");
  j.erase("name");
  return j.dump();
}

std::string expanded(const std::string& text, const std::string& path) {
  const app::ExpandedScene e = app::expandScene(app::sceneTree(text, path), path);
  REQUIRE(e.expanded);
  return e.text;
}

// The largest difference between two reports' K_TW entries, as a fraction of b's largest entry.
double stiffnessDifference(const nlohmann::json& a, const nlohmann::json& b) {
  const auto &ka = a.at("stiffness").at("K_TW"), &kb = b.at("stiffness").at("K_TW");
  double scale = 0, worst = 0;
  for (std::size_t i = 0; i < 6; ++i)
    for (std::size_t j = 0; j < 6; ++j) scale = std::max(scale, std::abs(kb[i][j].get<double>()));
  for (std::size_t i = 0; i < 6; ++i)
    for (std::size_t j = 0; j < 6; ++j) worst = std::max(worst, std::abs(ka[i][j].get<double>() - kb[i][j].get<double>()) / scale);
  return worst;
}

// The literal scene of scenes/parametric/, written elsewhere: its mesh paths, relative to
// scenes/parametric/, made absolute.
std::string meshesFromSource(std::string text) {
  const std::string from = "../../assets/", to = source("assets/");
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) text.replace(at, from.size(), to);
  return text;
}

// `text` from the first `from` up to the next `until` replaced by `with`.
void replaceBetween(std::string& text, const std::string& from, const std::string& until, const std::string& with) {
  const auto a = text.find(from), b = text.find(until, a);
  REQUIRE(a != std::string::npos);
  REQUIRE(b != std::string::npos);
  text.replace(a, b - a, with);
}

// The shipped Fig. 10 as it was written before its legs became a pattern: the three legs
// listed, legs 2 and 3 at coordinates rounded by hand to 1e-6 in.
std::string literalFig10() {
  std::string text = testing::shippedScene("scenes/fig10-tca-robot.yaml");
  const auto cut = [&](const std::string& from, const std::string& until, const std::string& with) { replaceBetween(text, from, until, with); };
  cut("parameters:\n", "materials:", "");
  const std::string leg = "diameter: 0.5298, material: silicone,\n     chambers: {offset: 0.13, phase: 0 deg, diameter: 0.125, length: 4.4}, calibration: fea, mesh: " +
                          source("assets/tca/leg.stl") + ", mesh_units: mm}\n";
  cut("defaults:\n", "measured_motions:",
      "constraints:\n"
      "  - {name: leg1, kind: tca, from: [1.5574, 0, 0], to: [1.5574, 0, 4.75], " + leg +
      "  - {name: leg2, kind: tca, from: [-0.7787, 1.348748, 0], to: [-0.7787, 1.348748, 4.75], " + leg +
      "  - {name: leg3, kind: tca, from: [-0.7787, -1.348748, 0], to: [-0.7787, -1.348748, 4.75], " + leg);
  cut("at: [R, 0, 2.0]", "}", "at: [1.5574, 0, 2.0]");
  return text;
}

app::SceneError errorOf(const std::string& text, const std::string& path) {
  try {
    (void)app::parseScene(text, path);
  } catch (const app::SceneError& e) {
    return e;
  }
  FAIL("the scene was read without an error");
  throw;
}

// The diameter of a steel wire (E = 200 GPa) from its axial stiffness, EA = E pi d^2 / 4.
double steelDiameter(const fact::Constraint& c) { return std::sqrt(4 * c.section.EA / (M_PI * 200e9)); }

const char* kWires = R"(name: wires
units: {length: mm, force: N}
materials: {steel: {E: 200 GPa, G: 80 GPa}}
)";

}  // namespace

TEST_CASE("Parametric scenes: parameters, defaults and an include that change no number give a byte-identical report") {
  // The shipped Fig. 10, with its material in an included part, its sections and chambers
  // as defaults, and leg 1 and the stage's height written through parameters: no number changes.
  TempDir tmp;
  const std::string literal = tmp.write("literal/fig10.yaml", literalFig10());
  std::string text = literalFig10();
  const auto cut = [&](const std::string& what, const std::string& with) {
    const auto at = text.find(what);
    REQUIRE(at != std::string::npos);
    text.replace(at, what.size(), with);
  };
  cut("materials:\n  silicone: {E: 316 kPa, G: 117.55 kPa}      # Mold Star 16 FAST, measured in Sec. 5.3\n",
      "include: parts/silicone.yaml\nparameters: {R: 1.5574 in, L: \"4 in + 0.75 in\", d: 0.5298}\n"
      "defaults:\n  tca: {diameter: d, material: silicone, chambers: {offset: 0.13, phase: 0 deg, diameter: 0.125, length: 4.4}}\n");
  cut("reference_point: [0, 0, 4.88]", "reference_point: [0, 0, \"L + 0.13 in\"]");
  cut("from: [1.5574, 0, 0], to: [1.5574, 0, 4.75], diameter: 0.5298, material: silicone,\n     chambers: {offset: 0.13, phase: 0 deg, diameter: 0.125, length: 4.4},",
      "from: [R, 0, 0], to: [R, 0, L],");
  for (int k = 0; k < 2; ++k)
    cut("diameter: 0.5298, material: silicone,\n     chambers: {offset: 0.13, phase: 0 deg, diameter: 0.125, length: 4.4}, calibration", "calibration");
  tmp.write("parts/silicone.yaml", "materials:\n  silicone: {E: 316 kPa, G: 117.55 kPa}\n");
  const std::string scene = tmp.write("fig10.yaml", text);
  INFO(expanded(text, scene));
  CHECK(reportOf(scene + " --model linear") == reportOf(literal + " --model linear"));
}

TEST_CASE("Parametric scenes: the parametric Fig. 10 analyses as the literal one, to the rounding of its coordinates") {
  // scenes/fig10-tca-robot.yaml puts legs 2 and 3 at R (cos 120 deg, sin 120 deg); it once
  // wrote them rounded to 1e-6 in (1.348748 for 1.34874796...).
  TempDir tmp;
  const std::string literal = tmp.write("fig10.yaml", literalFig10());
  const auto a = nlohmann::json::parse(factstudio("analyze " + source("scenes/fig10-tca-robot.yaml") + " --json -q --model linear").out);
  const auto b = nlohmann::json::parse(factstudio("analyze " + literal + " --json -q --model linear").out);
  // The parametric scene of scenes/parametric/ (its TCA an included part) is the shipped one.
  CHECK(reportOf(source("scenes/parametric/fig10-parametric.yaml") + " --model linear") == reportOf(source("scenes/fig10-tca-robot.yaml") + " --model linear"));
  const double worst = stiffnessDifference(a, b);
  CHECK(worst > 0);      // the rounding shows
  CHECK(worst < 1e-6);   // and is no more than the rounding: 4e-8 of 1.35 in
  REQUIRE(a.at("motions").size() == b.at("motions").size());
  for (std::size_t m = 0; m < b.at("motions").size(); ++m) {
    const auto &ta = a["motions"][m]["twist"], &tb = b["motions"][m]["twist"];
    double size = 0;
    for (std::size_t k = 0; k < 6; ++k) size = std::max(size, std::abs(tb[k].get<double>()));
    for (std::size_t k = 0; k < 6; ++k) CHECK(std::abs(ta[k].get<double>() - tb[k].get<double>()) <= 1e-6 * size);
  }
  CHECK(a.at("constraint_space").at("description") == b.at("constraint_space").at("description"));
  CHECK(a.at("freedom_space").at("type") == b.at("freedom_space").at("type"));
}

TEST_CASE("Parametric scenes: the Stewart platform as a pattern of a pair analyses as its literal six wires") {
  // scenes/fig7-stewart-platform.yaml writes one pair of wires turned three times; before, it
  // listed the six wires with coordinates rounded to 1e-4 mm.
  std::string literal = testing::shippedScene("scenes/fig7-stewart-platform.yaml");
  const std::string wire = "diameter: 1, material: wire}\n";
  const auto begin = literal.find("  - pattern:"), end = literal.find("actuation:");
  REQUIRE(begin != std::string::npos);
  literal.replace(begin, end - begin,
                  "  - {name: wire1, from: [38.6370, -10.3528, 0.0000], to: [17.6777, -17.6777, 45.0000], " + wire +
                  "  - {name: wire2, from: [38.6370, 10.3528, 0.0000], to: [17.6777, 17.6777, 45.0000], " + wire +
                  "  - {name: wire3, from: [-10.3528, 38.6370, 0.0000], to: [6.4705, 24.1481, 45.0000], " + wire +
                  "  - {name: wire4, from: [-28.2843, 28.2843, 0.0000], to: [-24.1481, 6.4705, 45.0000], " + wire +
                  "  - {name: wire5, from: [-28.2843, -28.2843, 0.0000], to: [-24.1481, -6.4705, 45.0000], " + wire +
                  "  - {name: wire6, from: [-10.3528, -38.6370, 0.0000], to: [6.4705, -24.1481, 45.0000], " + wire);
  literal.replace(literal.find("defaults:"), literal.find("constraints:") - literal.find("defaults:"), "");
  TempDir tmp;
  const app::Scene a = app::loadScene(source("scenes/fig7-stewart-platform.yaml")), b = app::loadScene(tmp.write("fig7.yaml", literal));
  REQUIRE(a.mechanism.constraints.size() == 6);
  for (std::size_t k = 0; k < 6; ++k) {
    CHECK(a.mechanism.constraints[k].name == b.mechanism.constraints[k].name);
    CHECK((a.mechanism.constraints[k].groundEnd - b.mechanism.constraints[k].groundEnd).norm() < 1e-7);  // 0.1 um: the rounding
    CHECK((a.mechanism.constraints[k].stageEnd - b.mechanism.constraints[k].stageEnd).norm() < 1e-7);
  }
  const auto ja = nlohmann::json::parse(factstudio("analyze " + source("scenes/fig7-stewart-platform.yaml") + " --json -q").out);
  const auto jb = nlohmann::json::parse(factstudio("analyze " + tmp.file("fig7.yaml") + " --json -q").out);
  CHECK(ja.at("freedom_space").at("type") == jb.at("freedom_space").at("type"));
  CHECK(ja.at("afs").at("type") == jb.at("afs").at("type"));
  CHECK(stiffnessDifference(ja, jb) < 1e-5);
}

TEST_CASE("Parametric scenes: the hexapod as a pattern of a pair has the legs its literal table rounded") {
  // scenes/fig9-tca-hexapod.yaml writes one pair of TCAs turned three times; the paper's
  // hexapod of tests/support/paper_mechanisms.h lists the six legs to 1e-4 in.
  const app::Scene s = app::loadScene(source("scenes/fig9-tca-hexapod.yaml"));
  const fact::Mechanism table = testing::hexapod();
  REQUIRE(s.mechanism.constraints.size() == 6);
  for (std::size_t k = 0; k < 6; ++k) {
    const auto &a = s.mechanism.constraints[k], &b = table.constraints[k];
    CHECK(a.name == b.name);
    CHECK(a.kind == fact::ConstraintKind::Tca);
    CHECK((a.groundEnd - b.groundEnd).norm() < 0.00008 * 0.0254);  // within the table's rounding, on each of two coordinates
    CHECK((a.stageEnd - b.stageEnd).norm() < 0.00008 * 0.0254);
    CHECK(s.tcas[k].hasChambers);
  }
  CHECK(s.mechanism.referencePoint.z() == Approx(4.75 * 0.0254).epsilon(1e-15));
}

TEST_CASE("Parametric scenes: expand prints the literal scene, which analyses as the parametric one") {
  TempDir tmp;
  const std::string scene = source("scenes/parametric/fig10-parametric.yaml");
  const testing::Run e = factstudio("expand " + scene);
  INFO(e.err);
  REQUIRE(e.exitCode == 0);
  CHECK_THAT(e.out, Catch::Matchers::Contains("name: \"leg3\""));
  CHECK_THAT(e.out, !Catch::Matchers::Contains("parameters:"));
  CHECK_THAT(e.out, !Catch::Matchers::Contains("pattern:"));
  // Its mesh paths are relative to the scene's folder.
  const testing::Run w = factstudio("expand " + scene + " --set parameters.R=1.7in -o " + tmp.file("written.yaml"));
  REQUIRE(w.exitCode == 0);
  const std::string literal = tmp.write("literal.yaml", meshesFromSource(testing::slurp(tmp.file("written.yaml"))));
  CHECK(reportOf(literal + " --model linear") == reportOf(scene + " --set parameters.R=1.7in --model linear"));
  // A literal scene is printed as it is.
  const std::string fig3 = tmp.write("fig3-literal.yaml", testing::literalScene("scenes/fig3-three-wires.yaml"));
  CHECK(factstudio("expand " + fig3).out == testing::slurp(fig3));
  // A broken scene prints nothing but its error.
  const std::string bad = tmp.write("bad.yaml", std::string(kWires) + "parameters: {a: \"1 in + 1 deg\"}\nconstraints: []\n");
  rejected(factstudio("expand " + bad), "bad.yaml:4:17: parameters.a: in \"1 in + 1 deg\": cannot add 1 in (a length) and 1 deg (an angle)");
}

TEST_CASE("Parametric scenes: a polar pattern places each leg as the rotation it names, about any axis and centre") {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector3d axis = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    const Eigen::Vector3d centre(10 * u(rng), 10 * u(rng), 10 * u(rng)), from(30 + 5 * u(rng), 5 * u(rng), 5 * u(rng));
    const int count = 2 + trial % 5;
    const double start = 0.3 * u(rng);
    const std::string text = std::string(kWires) + fmt::format(
        "parameters: {{x: {} mm, y: {} mm, z: {} mm}}\n"
        "constraints:\n"
        "  - {{name: \"w{{i}}\", from: [x, y, z], to: [\"x\", y, \"z + 40 mm\"], diameter: 0.5, material: steel,\n"
        "     pattern: {{polar: {{count: {}, axis: [{}, {}, {}], centre: [{}, {}, {}], start: {} rad}}}}}}\n",
        from.x(), from.y(), from.z(), count, axis.x(), axis.y(), axis.z(), centre.x(), centre.y(), centre.z(), start);
    const app::Scene s = app::parseScene(text, "polar.yaml");
    REQUIRE(s.mechanism.constraints.size() == static_cast<std::size_t>(count));
    for (int k = 0; k < count; ++k) {
      const auto& c = s.mechanism.constraints[static_cast<std::size_t>(k)];
      CHECK(c.name == "w" + std::to_string(k + 1));
      const Eigen::Matrix3d R = Eigen::AngleAxisd(start + 2 * M_PI * k / count, axis).toRotationMatrix();
      const Eigen::Vector3d want = 1e-3 * (centre + R * (from - centre));
      CHECK((c.groundEnd - want).norm() < 1e-14);
      CHECK((c.stageEnd - c.groundEnd - R * Eigen::Vector3d(0, 0, 0.04)).norm() < 1e-14);
    }
  }
}

TEST_CASE("Parametric scenes: linear patterns, {i} and i, overrides, point patterns and turned loads") {
  const std::string text = std::string(kWires) +
                           "parameters: {pitch: 12 mm, l: 50 mm}\n"
                           "constraints:\n"
                           "  - {name: \"row{i}\", from: [0, 0, 0], to: [0, 0, l], diameter: \"0.4 mm + i * 0.1 mm\", material: steel,\n"
                           "     pattern: {linear: {count: 3, step: [pitch, 0, 0]}, overrides: {2: {diameter: 0.9}}}}\n"
                           "  - {name: \"turned{i}\", from: [20, 0, 0], to: [20, 0, l], diameter: 0.5, material: steel, active: true,\n"
                           "     loads: [{force: [1, 0, 0], q: 10}], pattern: {polar: {count: 4, step: 90 deg}}}\n"
                           "measured_motions:\n"
                           "  - {name: posts, before: [{pattern: {polar: {count: 3, start: 30 deg}}, point: [15, 0, 60]}],\n"
                           "     after: [[13, 7.5, 60], [-13, 7.5, 60], [0, -15, 60]]}\n"
                           "views:\n"
                           "  - {name: v, markers: [{pattern: {polar: {count: 2, start: 90 deg}}, point: [7, 0, 1]}, [1, 2, 3]]}\n";
  const app::Scene s = app::parseScene(text, "linear.yaml");
  REQUIRE(s.mechanism.constraints.size() == 7);
  const auto& c = s.mechanism.constraints;
  CHECK(c[0].name == "row1");
  CHECK(c[2].groundEnd.x() == Approx(0.024).epsilon(1e-15));
  CHECK(steelDiameter(c[0]) == Approx(0.5e-3).epsilon(1e-12));
  CHECK(steelDiameter(c[1]) == Approx(0.9e-3).epsilon(1e-12));  // the override
  CHECK(steelDiameter(c[2]) == Approx(0.7e-3).epsilon(1e-12));
  // The fourth turned leg is at 270 deg, and its load's direction turned with it.
  CHECK((c[6].groundEnd - Eigen::Vector3d(0, -0.02, 0)).norm() < 1e-15);
  CHECK((c[6].loads.at(0).direction - Eigen::Vector3d(0, -1, 0)).norm() < 1e-15);
  // Measured posts 120 deg apart from 30 deg.
  REQUIRE(s.measured.size() == 1);
  for (int k = 0; k < 3; ++k) {
    const double a = (30 + 120 * k) * M_PI / 180;
    CHECK((s.measured[0].before[static_cast<std::size_t>(k)] - 1e-3 * Eigen::Vector3d(15 * std::cos(a), 15 * std::sin(a), 60)).norm() < 1e-15);
  }
  REQUIRE(s.views.at(0).markers.size() == 3);
  CHECK((s.views[0].markers[0] - Eigen::Vector3d(0, 0.007, 0.001)).norm() < 1e-15);
  CHECK((s.views[0].markers[1] - Eigen::Vector3d(0, -0.007, 0.001)).norm() < 1e-15);
  CHECK((s.views[0].markers[2] - Eigen::Vector3d(0.001, 0.002, 0.003)).norm() < 1e-15);
}

TEST_CASE("Parametric scenes: includes are found beside the file that names them, and their errors are theirs") {
  TempDir tmp;
  tmp.write("parts/legs/wire.yaml", "kind: wire\nmaterial: steel\ndiameter: \"2 * r\"\nmesh: ../../meshes/wire.obj\n");
  std::filesystem::create_directories(tmp.file("meshes"));
  std::filesystem::copy_file(source("assets/wire-flexure/wire.obj"), tmp.file("meshes/wire.obj"));
  tmp.write("parts/steel.yaml", "include: legs/wire.yaml\n");  // nested, relative to parts/
  tmp.write("parts/materials.yaml", "materials: {steel: {E: 200 GPa, G: 80 GPa}}\n");
  const std::string head = "name: inc\nunits: {length: mm, force: N}\nmaterials: {steel: {E: 200 GPa, G: 80 GPa}}\nparameters: {r: 0.25 mm}\n";
  const std::string scene = tmp.write("robot.yaml", "name: inc\nunits: {length: mm, force: N}\ninclude: parts/materials.yaml\nparameters: {r: 0.25 mm}\n" + std::string("constraints:\n  - {include: parts/steel.yaml, name: a, from: [0, 0, 0], to: [0, 0, 30]}\n"));
  const app::Scene s = app::loadScene(scene);
  REQUIRE(s.mechanism.constraints.size() == 1);
  CHECK(steelDiameter(s.mechanism.constraints[0]) == Approx(0.5e-3).epsilon(1e-12));
  // A mesh named in a file two includes down is found beside that file.
  CHECK(std::filesystem::path(s.constraintMeshes.at(0).spec).lexically_normal() == std::filesystem::path(tmp.file("meshes/wire.obj")));

  // An error in an included value names the included file and its line.
  tmp.write("parts/legs/wire.yaml", "kind: wire\nmaterial: steel\ndiameter: \"2 * r + 1 deg\"\n");
  auto e = errorOf(testing::slurp(scene), scene);
  CHECK(e.where().file == tmp.file("parts/legs/wire.yaml"));
  CHECK(e.where().line == 3);
  CHECK_THAT(e.message(), Catch::Matchers::Contains("cannot add 2 * r (a length) and 1 deg (an angle)"));

  // A missing file, a cycle and a file that is not YAML are errors at the include.
  const std::string missing = tmp.write("missing.yaml", head + "constraints:\n  - {include: parts/nothing.yaml, name: a}\n");
  e = errorOf(testing::slurp(missing), missing);
  CHECK(e.where().line == 6);
  CHECK(e.field() == "constraints[0].include");
  CHECK_THAT(e.message(), Catch::Matchers::Contains("cannot include"));
  tmp.write("parts/loop-a.yaml", "include: loop-b.yaml\n");
  tmp.write("parts/loop-b.yaml", "include: loop-a.yaml\n");
  const std::string cyclic = tmp.write("cyclic.yaml", head + "include: parts/loop-a.yaml\nconstraints: []\n");
  CHECK_THAT(errorOf(testing::slurp(cyclic), cyclic).message(), Catch::Matchers::Contains("an include cycle: loop-a.yaml -> loop-b.yaml -> loop-a.yaml"));
  const std::string notYaml = tmp.write("not-yaml.yaml", head + "include: /etc/passwd\nconstraints: []\n");
  CHECK_THAT(errorOf(testing::slurp(notYaml), notYaml).message(), Catch::Matchers::Contains("an include names a .yaml or .yml file"));
  const std::string self = tmp.write("self.yaml", head + "include: self.yaml\nconstraints: []\n");
  CHECK_THAT(errorOf(testing::slurp(self), self).message(), Catch::Matchers::Contains("an include cycle: self.yaml -> self.yaml"));

  // An include outside the scene's folder tree is refused, named directly or through a link,
  // and so is one outside --confine.
  TempDir outside;
  outside.write("m.yaml", "materials: {steel: {E: 200 GPa, G: 80 GPa}}\n");
  const std::string escaping = tmp.write("escaping.yaml", "name: x\ninclude: " + outside.file("m.yaml") + "\nconstraints: []\n");
  CHECK_THAT(errorOf(testing::slurp(escaping), escaping).message(), Catch::Matchers::Contains("a file it names must lie inside"));
  std::filesystem::create_symlink(outside.file("m.yaml"), tmp.file("parts/linked.yaml"));
  const std::string linked = tmp.write("linked.yaml", "name: x\ninclude: parts/linked.yaml\nconstraints: []\n");
  CHECK_THAT(errorOf(testing::slurp(linked), linked).message(), Catch::Matchers::Contains("a file it names must lie inside"));
  rejected(factstudio("analyze " + scene + " --confine " + tmp.file("parts")), "lies outside");
  // Editing an included part is editing the scene: `watch` watches it.
  CHECK(s.includes == std::vector<std::string>{tmp.file("parts/steel.yaml"), tmp.file("parts/legs/wire.yaml"), tmp.file("parts/materials.yaml")});
}

TEST_CASE("Parametric scenes: located errors for parameters, patterns and defaults") {
  const auto message = [](const std::string& body) {
    const app::SceneError e = errorOf(std::string(kWires) + body, "e.yaml");
    return std::to_string(e.where().line) + ": " + e.field() + ": " + e.message();
  };
  CHECK_THAT(message("parameters: {a: \"b + 1\", b: \"a * 2\"}\nconstraints: []\n"), Catch::Matchers::Contains("refer to one another in a circle"));
  CHECK_THAT(message("parameters: {radius: 3 mm, r2: \"2 * raduis\"}\nconstraints: []\n"),
             Catch::Matchers::Contains("unknown name 'raduis' (not a parameter, a function or pi); did you mean radius?"));
  CHECK_THAT(message("parameters: {deep: \"" + std::string(1000, '(') + "1" + std::string(1000, ')') + "\"}\nconstraints: []\n"),
             Catch::Matchers::Contains("4: parameters.deep: in \"") && Catch::Matchers::Contains("nests deeper than 64 levels"));
  CHECK_THAT(message("parameters: {z: \"1 / (2 - 2)\"}\nconstraints: []\n"), Catch::Matchers::Contains("division by zero"));
  CHECK_THAT(message("parameters: {pi: 3}\nconstraints: []\n"), Catch::Matchers::Contains("parameters.pi: 'pi' is a function, a constant"));
  CHECK_THAT(message("parameters: {mm: 3}\nconstraints: []\n"), Catch::Matchers::Contains("'mm' is a function, a constant, a unit"));
  CHECK_THAT(message("parameters: {p: [1, 2]}\nconstraints: []\n"), Catch::Matchers::Contains("a parameter is one number"));
  CHECK_THAT(message("parameters: {n: 3.5}\nconstraints:\n  - {name: a, from: [0,0,0], to: [0,0,1], diameter: 1, material: steel,\n"
                     "     pattern: {polar: {count: n}}}\n"),
             Catch::Matchers::Contains("7: constraints[0].pattern.polar.count: a pattern's count is a whole number"));
  CHECK_THAT(message("constraints:\n  - {name: a, pattern: {polar: {count: 1000000}}}\n"), Catch::Matchers::Contains("a pattern's count is a whole number from 1 to 20000"));
  CHECK_THAT(message("constraints:\n  - {name: a, pattern: {spiral: {count: 2}}}\n"), Catch::Matchers::Contains("unknown field (expected one of: linear, overrides, polar)"));
  CHECK_THAT(message("constraints:\n  - {name: a, from: [\"1 deg\", 0, 0], pattern: {polar: {count: 2}}}\n"),
             Catch::Matchers::Contains("a pattern moves this point, so it must be a length, not angle"));
  CHECK_THAT(message("constraints:\n  - {name: a, pattern: {polar: {count: 2}, overrides: {3: {diameter: 1}}}}\n"),
             Catch::Matchers::Contains("an override is keyed by an instance number from 1 to 2"));
  // An expression's error inside a pattern is at the template's line, naming the instance.
  CHECK_THAT(message("constraints:\n  - {name: \"a{i}\", from: [0,0,0], to: [0,0,1], material: steel,\n     diameter: \"1 / (i - 2)\", pattern: {linear: {count: 3, step: [1, 0, 0]}}}\n"),
             Catch::Matchers::Contains("6: constraints[0](i=2).diameter: in \"1 / (i - 2)\": division by zero"));
  CHECK_THAT(message("constraints:\n  - {pattern: {polar: {count: 2}, overrides: {1: {diameter: 1}}}, entries: [{name: a}]}\n"),
             Catch::Matchers::Contains("a pattern of entries takes no overrides"));
  CHECK_THAT(message("constraints:\n  - {pattern: {polar: {count: 2}}, entries: [{name: a}], name: b}\n"),
             Catch::Matchers::Contains("a pattern of entries holds only pattern: and entries:"));
  CHECK_THAT(message("constraints:\n  - {name: \"a{i * 1 mm}\", pattern: {polar: {count: 2}}}\n"),
             Catch::Matchers::Contains("5: constraints[0](i=1).name: {i * 1 mm} in a name must be a plain number, not length"));
  CHECK_THAT(message("defaults: {hose: {diameter: 1}}\nconstraints: []\n"), Catch::Matchers::Contains("defaults.hose: unknown kind (expected wire or tca)"));
  CHECK_THAT(message("defaults: {wire: {from: [0, 0, 0]}}\nconstraints: []\n"), Catch::Matchers::Contains("a default cannot give a constraint's from"));
  // A value the reader refuses after expansion is at the line of the expression that made it.
  CHECK_THAT(message("parameters: {d: -1}\nconstraints:\n  - {name: a, from: [0,0,0], to: [0,0,1], material: steel,\n\n     diameter: \"d * 2\"}\n"),
             Catch::Matchers::Contains("8: constraints[0].diameter: the diameter must be at least 1 nm"));
  // A pattern that would expand past the bound on values is refused before it is made.
  std::string many = "constraints:\n  - {name: \"a{i}\", from: [0,0,0], to: [0,0,1], diameter: 1, material: steel, loads: [";
  for (int k = 0; k < 200; ++k) many += "{force: [1, 0, 0]}, ";
  many += "axial], pattern: {linear: {count: 20000, step: [1, 0, 0]}}}\n";
  CHECK_THAT(message(many), Catch::Matchers::Contains("expands to more than 1000000 values"));
}

TEST_CASE("Parametric scenes: text is never evaluated, whatever the parameters are called") {
  const std::string text = std::string(kWires) +
                           "parameters: {steel: 2, large: 3, a: 1 mm}\n"
                           "model: large\n"
                           "constraints:\n"
                           "  - {name: steel, from: [0, 0, 0], to: [0, 0, \"30 * a\"], diameter: a, material: steel}\n"
                           "views:\n  - {name: v, labels: [{text: \"(1 + 1)\", at: [0, 0, a]}]}\n";
  const app::Scene s = app::parseScene(text, "t.yaml");
  CHECK(s.mechanism.constraints.at(0).name == "steel");
  CHECK(s.model.model == app::MotionModel::Large);
  CHECK(s.views.at(0).labels.at(0).first == "(1 + 1)");
  CHECK(s.mechanism.constraints[0].stageEnd.z() == Approx(0.03).epsilon(1e-15));
}

TEST_CASE("Parametric scenes: --set, sweep, tolerance and fit address a parameter") {
  TempDir tmp;
  const std::string scene = source("scenes/parametric/fig10-parametric.yaml");
  // --set a parameter moves every leg it places.
  const app::Scene s = app::loadScene(scene, {app::parseSceneOverride("parameters.R=40 mm")});
  for (const auto& c : s.mechanism.constraints) CHECK(c.groundEnd.head<2>().norm() == Approx(0.04).epsilon(1e-14));

  // A sweep over a parameter is the sweep over what it expands to: the diameter every TCA takes
  // from its defaults, against the literal scene's diameters.
  const std::string literal = tmp.write("literal.yaml", meshesFromSource(factstudio("expand " + scene).out));
  const testing::Run a = factstudio("sweep " + scene + " --model linear --set 'parameters.d=0.45in:0.6in:4' --format jsonl -q");
  const testing::Run b = factstudio("sweep " + literal + " --model linear --set 'constraints[*].diameter=0.45in:0.6in:4' --format jsonl -q");
  INFO(a.err << b.err);
  REQUIRE(a.exitCode == 0);
  REQUIRE(b.exitCode == 0);
  const auto rows = [](const std::string& out) {
    std::vector<nlohmann::json> r;
    std::stringstream ss(out);
    std::string line;
    while (std::getline(ss, line)) {
      auto j = nlohmann::json::parse(line);
      j.erase("inputs");
      r.push_back(j);
    }
    return r;
  };
  const auto ra = rows(a.out), rb = rows(b.out);
  REQUIRE(ra.size() == 4);
  REQUIRE(rb.size() == 4);
  for (std::size_t k = 0; k < 4; ++k) CHECK(ra[k].dump() == rb[k].dump());

  // A sweep over the radius R is, design by design, the sweep of the literal scene it expands
  // to (a one-value factor, so that each is one design): the six leg coordinates R places.
  const testing::Run r = factstudio("sweep " + scene + " --model linear --set 'parameters.R=1.4in:1.8in:3' --format jsonl -q");
  REQUIRE(r.exitCode == 0);
  std::stringstream lines(r.out);
  std::string jsonLine;
  int designs = 0;
  while (std::getline(lines, jsonLine)) {
    auto row = nlohmann::json::parse(jsonLine);
    const std::string R = row.at("inputs").at("parameters.R").get<std::string>();
    const std::string at = tmp.write("at-R.yaml", meshesFromSource(factstudio("expand " + scene + " --set 'parameters.R=" + R + "'").out));
    const testing::Run one = factstudio("sweep " + at + " --model linear --set 'constraints[0].diameter=0.5298in:0.5298in:1' --format jsonl -q");
    REQUIRE(one.exitCode == 0);
    auto literalRow = nlohmann::json::parse(one.out);
    for (auto* j : {&row, &literalRow}) {
      j->erase("inputs");
      j->erase("design");
    }
    INFO("R = " << R);
    CHECK(row.dump() == literalRow.dump());
    ++designs;
  }
  CHECK(designs == 3);

  // A tolerance study varies the parameter, and a fit writes the fitted parameter into the file,
  // in place of the old value, with the rest of the file as it was.
  const testing::Run t = factstudio("tolerance " + scene + " --model linear --tolerance 'parameters.R=±0.01 in' --samples 20 --seed 1 --json -q");
  REQUIRE(t.exitCode == 0);
  CHECK_THAT(t.out, Catch::Matchers::Contains("\"parameters.R\""));
  const std::string copy = tmp.write("fit/fig10-parametric.yaml", meshesFromSource(testing::slurp(scene)));
  std::string part = testing::slurp(source("scenes/parametric/parts/fig10-tca.yaml"));
  part.replace(part.find("../../../assets/"), 16, source("assets/"));
  tmp.write("fit/parts/fig10-tca.yaml", part);
  const std::string fitted = tmp.file("fit/fitted.yaml");
  const testing::Run f = factstudio("fit " + copy + " --model linear --measured 'FEA 9.3 psi (Table 3)' --free parameters.R --write-scene " + fitted + " -q");
  INFO(f.err);
  REQUIRE(f.exitCode == 0);
  const std::string before = testing::slurp(copy), after = testing::slurp(fitted);
  const auto line = [](const std::string& text, const std::string& start) { return text.substr(text.find(start), text.find('\n', text.find(start)) - text.find(start)); };
  CHECK(line(before, "  R: ") == "  R: 1.5574 in                  # the circle the TCAs stand on");
  CHECK(line(after, "  R: ") != line(before, "  R: "));
  CHECK_THAT(line(after, "  R: "), Catch::Matchers::EndsWith(" in                  # the circle the TCAs stand on"));
  CHECK(after.substr(after.find("  L: ")) == before.substr(before.find("  L: ")));
}

TEST_CASE("Parametric scenes: a path names the expanded scene, so one leg a pattern made can be changed alone") {
  TempDir tmp;
  const std::string scene = source("scenes/fig7-stewart-platform.yaml");
  // The fourth wire, made by the pattern's second copy: only it changes, and the report is
  // that of the expanded scene with that one wire edited.
  const app::Scene s = app::loadScene(scene, {app::parseSceneOverride("constraints[3].diameter=1.5")});
  REQUIRE(s.mechanism.constraints.size() == 6);
  for (std::size_t k = 0; k < 6; ++k) CHECK(steelDiameter(s.mechanism.constraints[k]) * std::sqrt(200.0 / 68.0) == Approx(k == 3 ? 1.5e-3 : 1e-3).epsilon(1e-12));
  std::string literal = factstudio("expand " + scene).out;
  for (std::size_t at = literal.find("../assets/"); at != std::string::npos; at = literal.find("../assets/", at + 1)) literal.replace(at, 10, source("assets/"));
  std::size_t wire4 = literal.find("name: \"wire4\"");
  if (wire4 == std::string::npos) wire4 = literal.find("name: wire4");
  REQUIRE(wire4 != std::string::npos);
  const std::size_t d = literal.find("diameter: 1\n", wire4);
  REQUIRE(d != std::string::npos);
  literal.replace(d, 12, "diameter: 1.5\n");
  const std::string edited = tmp.write("edited.yaml", literal);
  CHECK(reportOf(scene + " --set 'constraints[3].diameter=1.5'") == reportOf(edited));
  // expand --set shows the change it makes.
  CHECK_THAT(factstudio("expand " + scene + " --set 'constraints[3].diameter=1.5'").out, Catch::Matchers::Contains("diameter: 1.5"));

  // A sweep over one copy's coordinate is the sweep over the literal scene's.
  const std::string expandedScene = tmp.write("literal.yaml", [&] {
    std::string t = factstudio("expand " + scene).out;
    for (std::size_t at = t.find("../assets/"); at != std::string::npos; at = t.find("../assets/", at + 1)) t.replace(at, 10, source("assets/"));
    return t;
  }());
  const auto sweepRows = [](const std::string& args) {
    const testing::Run r = factstudio("sweep " + args + " --set 'constraints[2].from[0]=-12:-8:3' --format jsonl -q");
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    return r.out;
  };
  CHECK(sweepRows(scene) == sweepRows(expandedScene));

  // The keys the expansion consumes are named as written: the pattern's count makes legs.
  CHECK(app::loadScene(scene, {app::parseSceneOverride("constraints[0].pattern.polar.count=4")}).mechanism.constraints.size() == 8);
  CHECK(app::namesWrittenScene("parameters.R"));
  CHECK(app::namesWrittenScene("defaults.tca.diameter"));
  CHECK(app::namesWrittenScene("constraints[0].entries[1].from"));
  CHECK_FALSE(app::namesWrittenScene("constraints[3].diameter"));
  CHECK_FALSE(app::namesWrittenScene("stage.reference_point"));

  // A value set on the expanded scene is literal: an expression there asks for a parameter.
  rejected(factstudio("analyze " + scene + " --set 'constraints[3].diameter=top / 20'"),
           "--set constraints[3].diameter: \"top / 20\" is an expression, but this path names the expanded scene");
}

TEST_CASE("Parametric scenes: a fit writes back only the numbers the file itself writes") {
  TempDir tmp;
  // wire1 is written out; wire2 and wire3 are a pattern's copies of one template.
  const std::string text = std::string(kWires) +
                           "parameters: {h: 40 mm}\n"
                           "stage: {reference_point: [0, 0, h]}\n"
                           "constraints:\n"
                           "  - {name: wire1, from: [10, 0, 0], to: [10, 0, h], diameter: 0.8, material: steel}\n"
                           "  - {name: \"wire{i + 1}\", from: [0, 10, 0], to: [0, 10, h], diameter: 0.8, material: steel, pattern: {polar: {count: 2, axis: z, start: 45 deg, step: 90 deg}}}\n";
  const std::string scene = tmp.write("wires.yaml", text);
  const app::Study study(scene, {}, app::ModelOverride{"linear", "", 0, ""});
  const auto d1 = study.numbers("constraints[0].diameter");
  REQUIRE(d1.size() == 1);
  REQUIRE(d1[0].offset != std::string::npos);
  CHECK(text.substr(d1[0].offset, 3) == "0.8");
  CHECK(text.compare(d1[0].offset - 10, 10, "diameter: ") == 0);
  const auto d2 = study.numbers("constraints[1].diameter");
  REQUIRE(d2.size() == 1);
  CHECK(d2[0].value == 0.8);
  CHECK(d2[0].offset == std::string::npos);  // the template makes two wires
  const auto top = study.numbers("constraints[0].to");
  REQUIRE(top.size() == 3);
  CHECK(top[0].offset != std::string::npos);
  CHECK(top[2].value == 40.0);
  CHECK(top[2].offset == std::string::npos);  // the parameter h, not a number written there
  // The written parameter itself is found as written.
  const auto h = study.numbers("parameters.h");
  REQUIRE(h.size() == 1);
  CHECK(text.compare(h[0].offset, 5, "40 mm") == 0);
}

TEST_CASE("Parametric scenes: Figs. 3 and 6 written with parameters analyse as their literal wires") {
  TempDir tmp;
  const auto literalOf = [&](const std::string& rel, const std::string& wires, const std::string& height) {
    // The scene as it was written before: its wires listed, no parameters or defaults.
    std::string text = testing::shippedScene(rel);
    const auto cut = [&](const std::string& from, const std::string& until, const std::string& with) { replaceBetween(text, from, until, with); };
    cut("parameters:\n", "materials:", "");
    cut("defaults:\n", "actuation:", "constraints:\n" + wires);
    cut("reference_point: [0, 0, h]", "\n", "reference_point: [0, 0, " + height + "]");
    return text;
  };
  const std::string wire = ", material: wire, mesh: " + source("assets/wire-flexure/wire.obj") + "}\n";
  // Fig. 6: the pattern puts the wires at +-15 mm exactly, as the literal file did: the same
  // report to the bit.
  const std::string fig6 = tmp.write("fig6.yaml", literalOf("scenes/fig6-two-wires.yaml",
                                                            "  - {name: wire1, from: [15, 0, 0], to: [15, 0, 40], diameter: 0.8" + wire +
                                                                "  - {name: wire2, from: [-15, 0, 0], to: [-15, 0, 40], diameter: 0.8" + wire,
                                                            "40"));
  for (const char* model : {"linear", "large"})
    CHECK(reportOf(fig6 + " --model " + model) == reportOf(source("scenes/fig6-two-wires.yaml") + " --model " + model));
  // Fig. 3: wires 2 and 3 were written to 1e-6 mm (21.650635 for 21.65063509...).
  const std::string fig3 = tmp.write("fig3.yaml", literalOf("scenes/fig3-three-wires.yaml",
                                                            "  - {name: wire1, from: [25, 0, 0], to: [25, 0, 50], diameter: 1" + wire +
                                                                "  - {name: wire2, from: [-12.5, 21.650635, 0], to: [-12.5, 21.650635, 50], diameter: 1" + wire +
                                                                "  - {name: wire3, from: [-12.5, -21.650635, 0], to: [-12.5, -21.650635, 50], diameter: 1" + wire,
                                                            "50"));
  const auto a = nlohmann::json::parse(factstudio("analyze " + source("scenes/fig3-three-wires.yaml") + " --json -q --model linear").out);
  const auto b = nlohmann::json::parse(factstudio("analyze " + fig3 + " --json -q --model linear").out);
  const double worst = stiffnessDifference(a, b);
  CHECK(worst > 0);     // the rounding shows
  CHECK(worst < 2e-8);  // and is no more than it: 9.5e-8 mm in 21.65 mm
  CHECK(a.at("freedom_space").at("description") == b.at("freedom_space").at("description"));
  CHECK(a.at("afs").at("description") == b.at("afs").at("description"));
}
