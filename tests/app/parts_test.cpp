// The paper's robots built from the parts in assets/: every scene imports them, the analysis
// does not see them, one leg file lands on every leg, imported legs bend with the large
// model's solved centre lines, and bad meshes are located errors.
#include <catch2/catch.hpp>

#include <filesystem>
#include <algorithm>
#include <regex>

#include "app/output/animate.h"
#include "app/output/figures.h"
#include "app/output/report.h"
#include "fact/rigid_transform.h"
#include "support/cli_runner.h"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using fact::Vec3;

namespace {

std::vector<std::string> paperScenes() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(testing::source("scenes")))
    if (e.path().extension() == ".yaml") names.push_back("scenes/" + e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// The scene with every mesh entry taken out.
std::string withoutMeshes(std::string text) {
  text = std::regex_replace(text, std::regex(R"(, mesh: [^,}]+)"), "");
  text = std::regex_replace(text, std::regex(R"(, mesh_units: [a-z]+)"), "");
  text = std::regex_replace(text, std::regex(R"(\n  mesh(_units)?: [^\n]*)"), "");
  return std::regex_replace(text, std::regex(R"(\nground: \{[^\n]*)"), "");
}

// The line (from 1) of `text` on which `needle` first appears.
int lineOf(const std::string& text, const std::string& needle) {
  const std::size_t at = text.find(needle);
  REQUIRE(at != std::string::npos);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

const geometry::Part& part(const geometry::Figure& f, const std::string& name) {
  for (const geometry::Part& p : f.parts)
    if (p.name == name) return p;
  FAIL("no part named " << name);
  throw;
}

// Distance from p to the polyline through the nodes.
double toCentreLine(const Vec3& p, const std::vector<fact::RodNode>& line) {
  double best = INFINITY;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const Vec3 a = line[i].position, d = line[i + 1].position - a;
    const double t = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (p - a - t * d).norm());
  }
  return best;
}

}  // namespace

TEST_CASE("Every paper scene imports its stage and legs from assets/, and its analysis is the same without them", "[parts][import]") {
  testing::TempDir tmp;
  const std::vector<std::string> scenes = paperScenes();
  REQUIRE(scenes.size() == 5);
  for (const std::string& rel : scenes) {
    INFO(rel);
    const app::Scene scene = app::loadScene(testing::source(rel));
    CHECK_THAT(scene.stageMesh.spec, Contains("/assets/"));
    REQUIRE(scene.constraintMeshes.size() == scene.mechanism.constraints.size());
    for (const app::MeshRef& leg : scene.constraintMeshes) CHECK_THAT(leg.spec, Contains("/assets/"));
    const std::string bare = withoutMeshes(testing::shippedScene(rel));
    REQUIRE(bare.find("mesh") == std::string::npos);
    const testing::Run with = testing::factstudio("analyze --json " + testing::source(rel));
    const testing::Run without = testing::factstudio("analyze --json " + tmp.write(fs::path(rel).filename().string(), bare));
    REQUIRE(with.exitCode == 0);
    REQUIRE(without.exitCode == 0);
    app::Json a = app::Json::parse(with.out), b = app::Json::parse(without.out);
    a.erase("scene"), b.erase("scene");  // the file's path
    CHECK(a == b);
  }
}

TEST_CASE("One leg mesh serves three legs: each drawn leg spans its own leg", "[parts]") {
  const app::Scene scene = app::loadScene(testing::source("scenes/fig10-tca-robot.yaml"));
  REQUIRE(scene.constraintMeshes[0].spec == scene.constraintMeshes[1].spec);
  REQUIRE(scene.constraintMeshes[1].spec == scene.constraintMeshes[2].spec);
  const fact::Analysis a = fact::analyze(scene.mechanism);
  app::ViewSpec view = app::findView(scene, "fig10-robot");
  view.cutaway = false;
  const geometry::Figure f = app::figureFor(scene, a, view);
  for (const fact::Constraint& c : scene.mechanism.constraints) {
    INFO(c.name);
    const Vec3 t = c.axis().normalized();
    const double L = c.length(), r = 0.5 * 0.5298 * 0.0254;
    double lo = INFINITY, hi = -INFINITY, radial = 0.0;
    for (const geometry::Point3& p : part(f, c.name).mesh.positions) {
      const Vec3 d = p.cast<double>() - c.groundEnd;
      lo = std::min(lo, d.dot(t)), hi = std::max(hi, d.dot(t)), radial = std::max(radial, (d - t * d.dot(t)).norm());
    }
    CHECK(std::abs(lo) <= 1e-6 * L);
    CHECK(std::abs(hi - L) <= 1e-6 * L);
    CHECK(std::abs(radial - r) <= 1e-6 * L);
  }
}

TEST_CASE("A leg mesh that does not fit its leg is drawn with a warning naming the file and line", "[parts][cli]") {
  testing::TempDir tmp;
  // The mistake of drawing a leg in world coordinates: a leg at x = 25 mm, given to all three.
  tmp.write("leg1.obj", "v 24.5 -0.5 0\nv 25.5 -0.5 0\nv 25.5 0.5 0\nv 24.5 0.5 0\nv 24.5 -0.5 50\nv 25.5 -0.5 50\nv 25.5 0.5 50\nv 24.5 0.5 50\n"
                        "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n");
  std::string text = withoutMeshes(testing::shippedScene("scenes/fig3-three-wires.yaml"));
  text = std::regex_replace(text, std::regex("material: wire\\}"), "material: wire, mesh: leg1.obj}");
  const std::string scene = tmp.write("robot.yaml", text);
  const testing::Run r = testing::factstudio("render " + scene + " --view fig3c-constraints --size 48x36 --spp 1 -q -o " + tmp.file("r.png"));
  CHECK(r.exitCode == 0);
  // The warning names the line that gave the mesh: the wires' defaults.
  CHECK_THAT(r.err, Contains("warning: " + scene + ":" + std::to_string(lineOf(text, "  wire: {diameter: 1")) + ":") && Contains("constraints[1].mesh") && Contains("does not fit leg 'wire2'") &&
                        Contains("its middle is 25 mm off the leg's axis"));
  CHECK(fs::exists(tmp.file("r.png")));
}

TEST_CASE("An animation frame at large deflection: imported legs lie along their solved centre lines, the stage mesh moves by the pose", "[parts][large]") {
  const app::Scene scene = app::loadScene(testing::source("scenes/fig10-tca-robot.yaml"));
  const fact::Analysis a = fact::analyze(scene.mechanism);
  const app::PressureSweep sweep = app::sweepPressures(scene, a, "leg1", 0.0, 9.3 * 6894.757, 3);
  const std::size_t last = sweep.frames.size() - 1;
  REQUIRE(sweep.frames[last].large);
  const app::FrameState frame = app::sweepFrame(scene, sweep, last, 1.0);
  const app::ViewSpec view = app::findView(scene, "fig11a-twists");
  const geometry::Figure moved = app::figureFor(scene, a, view, &frame), still = app::figureFor(scene, a, view);
  const double r = 0.5 * 0.5298 * 0.0254;
  for (std::size_t i = 0; i < scene.mechanism.constraints.size(); ++i) {
    const std::string name = scene.mechanism.constraints[i].name;
    const std::vector<fact::RodNode>& line = frame.legShapes.at(i);
    double worst = 0.0;
    for (const geometry::Point3& p : part(moved, name).mesh.positions) worst = std::max(worst, toCentreLine(p.cast<double>(), line));
    INFO(name << ": farthest vertex " << worst / 0.0254 << " in from the solved centre line");
    CHECK(worst <= r * 1.01);
  }
  // Leg 1 is bent: its solved tip has moved well off its rest line.
  CHECK((frame.legShapes[0].back().position - scene.mechanism.constraints[0].stageEnd).norm() > 0.2 * 0.0254);
  const fact::RigidTransform X = fact::exp(frame.stageMotion * frame.exaggeration);
  const geometry::Part &s1 = part(moved, "stage"), &s0 = part(still, "stage");
  REQUIRE(s1.mesh.positions.size() == s0.mesh.positions.size());
  double off = 0.0;
  for (std::size_t k = 0; k < s0.mesh.positions.size(); ++k)
    off = std::max(off, (s1.mesh.positions[k].cast<double>() - X.applyToPoint(s0.mesh.positions[k].cast<double>())).norm());
  CHECK(off < 1e-6);
}

TEST_CASE("Bad meshes are errors at the scene's mesh line, and nothing is written", "[parts][import][robust]") {
  testing::TempDir tmp;
  const std::string body = withoutMeshes(testing::shippedScene("scenes/fig3-three-wires.yaml"));
  tmp.write("corrupt.stl", "solid x\n  facet normal 0 0 1\n    outer loop\n      vertex 0 0 zero\n");
  tmp.write("empty.obj", "");
  tmp.write("points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\n");
  const struct {
    std::string stage, expected;
  } cases[] = {
      {"mesh: nowhere.stl", "no such mesh file"},
      {"mesh: corrupt.stl", "corrupt.stl"},
      {"mesh: empty.obj", "empty.obj"},
      {"mesh: " + testing::source("assets/fig10/stage.glb") + "#no-such-node", "no node named 'no-such-node'"},
      {"mesh: points.obj", "no triangles"},
      {"mesh: " + testing::source("assets/wire-flexure/fig3-stage.stl") + ", mesh_origin: {rotation: [[1, 0, 0], [0, 1, 0], [0, 0, -1]]}", "not a rotation"},
      {"mesh: " + testing::source("assets/wire-flexure/fig3-stage.stl") + ", mesh_origin: {rotation: [[2, 0, 0], [0, 2, 0], [0, 0, 2]]}", "not a rotation"},
      {"mesh: " + testing::source("assets/wire-flexure/fig3-stage.stl") + ", mesh_origin: {rpy: [0, 0]}", "mesh_origin.rpy"},
      {"mesh: " + testing::source("assets/wire-flexure/fig3-stage.stl") + ", mesh_units: furlongs", "mesh_units"},
  };
  for (const auto& c : cases) {
    INFO(c.stage);
    const std::string text = std::regex_replace(body, std::regex(R"(stage:\n  reference_point: \[0, 0, h\])"), "stage: {reference_point: [0, 0, h], " + c.stage + "}");
    REQUIRE(text != body);
    const std::string scene = tmp.write("bad.yaml", text);
    fs::remove(tmp.file("out.png"));
    const testing::Run r = testing::factstudio("render " + scene + " --size 48x36 --spp 1 -q -o " + tmp.file("out.png"));
    CHECK(r.exitCode == 2);
    CHECK_THAT(r.err, Contains("bad.yaml:" + std::to_string(lineOf(text, "stage:")) + ":") && Contains(c.expected));
    CHECK_FALSE(fs::exists(tmp.file("out.png")));
  }
}
