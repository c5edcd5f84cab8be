// End to end: `factstudio synthesize` writes a scene that `analyze` and `render` accept,
// and whose own analysis confirms the desired motions.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <limits>

#include "app/output/figures.h"
#include "app/scene/scene.h"
#include "fact/analysis.h"
#include "render/png.h"
#include "support/cli_runner.h"
#include "support/report_json.h"

using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Json = nlohmann::json;
using testing::motionNamed;
using testing::factstudio;
using testing::Run;

TEST_CASE("factstudio synthesize: Example 1 in mm writes two wires whose analysis holds both motions, and a five-panel figure", "[cli][synthesis][paper]") {
  testing::TempDir tmp;
  const std::string scene = tmp.file("robot.yaml");
  const Run r = factstudio("synthesize --rotation 'axis=1,0,0;point=0,0,25' --translation 0,0,1 --units mm -o " + scene + " --size 64x48 --spp 1 -q");
  INFO(r.out << r.err);
  REQUIRE(r.exitCode == 0);
  CHECK_THAT(r.out, Contains("Step 2  AFS: 2DOF Type 2 (m = 2)") && Contains("1. 4DOF Type 2: viable") && Contains("Chosen: 4DOF Type 2 with 2 wires"));

  const Run a = factstudio("analyze --json " + scene);
  REQUIRE(a.exitCode == 0);
  const Json j = Json::parse(a.out);
  CHECK(j["units"]["length"] == "mm");
  CHECK(j["constraints"].size() == 2);
  CHECK(j["freedom_space"]["type"] == "4DOF Type 2");
  CHECK(j["afs"]["type"] == "2DOF Type 2");
  for (const char* name : {"T1 (rotation)", "T2 (translation)"}) {
    INFO(name);
    const Json& m = motionNamed(j, name);
    CHECK(m["load"]["in_afs"] == true);
    CHECK(m["load"]["relative_residual"].get<double>() < 1e-9);
  }
  // The rotation axis, as analysed from the written scene, is where it was asked for, and
  // half way down the 50 mm wires (twice the axis height, the default design size).
  const Json& rot = motionNamed(j, "T1 (rotation)");
  CHECK_THAT(rot["c_nearest"][2].get<double>(), WithinAbs(25.0, 1e-6));
  for (const Json& w : j["constraints"]) {
    CHECK_THAT(0.5 * (w["from"][2].get<double>() + w["to"][2].get<double>()), WithinAbs(25.0, 1e-6));
    CHECK_THAT(w["length"].get<double>(), WithinAbs(50.0, 1e-6));
  }

  const render::Png panel = render::readPng(tmp.file("robot-panel.png"));
  CHECK(panel.width > 5 * 64);
  CHECK(factstudio("render " + scene + " --view e-tuned --size 48x36 --spp 1 -q -o " + tmp.file("e.png")).exitCode == 0);
  CHECK(std::filesystem::exists(tmp.file("e.png")));
}

TEST_CASE("factstudio synthesize --all: a Stewart platform with a 6-dimensional AFS", "[cli][synthesis][paper]") {
  testing::TempDir tmp;
  const std::string scene = tmp.file("stewart.yaml");
  const Run r = factstudio("synthesize --all -o " + scene + " --no-panel -q");
  INFO(r.out << r.err);
  REQUIRE(r.exitCode == 0);
  const Run a = factstudio("analyze --json " + scene);
  REQUIRE(a.exitCode == 0);
  const Json j = Json::parse(a.out);
  CHECK(j["constraints"].size() == 6);
  CHECK(j["freedom_space"]["dof"] == 0);
  CHECK(j["afs"]["dimension"] == 6);
  CHECK_FALSE(std::filesystem::exists(tmp.file("stewart-panel.png")));
}

TEST_CASE("factstudio synthesize: impossible and bad requests", "[cli][synthesis]") {
  testing::TempDir tmp;
  SECTION("one motion cannot be driven by a lone wire: exit 1, nothing written") {
    const Run r = factstudio("synthesize --rotation 'axis=0,0,1' -o " + tmp.file("one.yaml") + " -q");
    CHECK(r.exitCode == 1);
    CHECK_THAT(r.out, Contains("IMPOSSIBLE"));
    CHECK_THAT(r.err, Contains("no wire topology"));
    CHECK_FALSE(std::filesystem::exists(tmp.file("one.yaml")));
  }
  SECTION("command-line mistakes exit 2 and name the option") {
    const Run zero = factstudio("synthesize --translation 0,0,0");
    CHECK(zero.exitCode == 2);
    CHECK_THAT(zero.err, Contains("--translation: the direction is zero"));
    const Run key = factstudio("synthesize --rotation 'axis=1,0,0;piont=0,0,1'");
    CHECK(key.exitCode == 2);
    CHECK_THAT(key.err, Contains("unknown key 'piont'"));
    const Run none = factstudio("synthesize");
    CHECK(none.exitCode == 2);
    CHECK_THAT(none.err, Contains("no desired motions"));
  }
  SECTION("a motions file: read with its units; a bad one names file, line and field") {
    const std::string good = tmp.write("motions.yaml",
                                       "units: {length: mm}\n"
                                       "motions:\n"
                                       "  - {name: tilt, rotation: {axis: [1, 0, 0], point: [0, 0, 25]}}\n"
                                       "  - {name: lift, translation: [0, 0, 1]}\n");
    const Run ok = factstudio("synthesize --motions " + good + " --json -q");
    REQUIRE(ok.exitCode == 0);
    const Json j = Json::parse(ok.out);
    CHECK(j["afs"]["type"] == "2DOF Type 2");
    CHECK(j["desired"][0]["name"] == "tilt");
    CHECK_THAT(j["size"].get<double>(), WithinAbs(50.0, 1e-9));
    const std::string bad = tmp.write("bad.yaml",
                                      "motions:\n"
                                      "  - {rotation: {axis: [1, 0, 0], point: [0, 0, zero]}}\n");
    const Run b = factstudio("synthesize --motions " + bad);
    CHECK(b.exitCode == 2);
    CHECK_THAT(b.err, Contains("bad.yaml:2:") && Contains("motions[0].rotation.point[2]"));
    const Run both = factstudio("synthesize --motions " + good + " --all");
    CHECK(both.exitCode == 2);
  }
}

TEST_CASE("factstudio synthesize: the shipped motions files of the paper's examples", "[cli][synthesis][paper]") {
  const std::pair<const char*, int> files[] = {{"scenes/motions/example1.yaml", 2}, {"scenes/motions/example2.yaml", 6}};
  for (const auto& [file, wires] : files) {
    INFO(file);
    const Run r = factstudio("synthesize --json -q --motions " + testing::source(file));
    REQUIRE(r.exitCode == 0);
    const Json j = Json::parse(r.out);
    CHECK(j["possible"] == true);
    for (const Json& c : j["candidates"])
      if (c["pfs"] == j["chosen"]) CHECK(c["wires"].size() == static_cast<std::size_t>(wires));
  }
}

namespace {

// Distance along the ray to the nearest triangle of `mesh` it hits (Moller-Trumbore), or
// infinity.
double firstHit(const geometry::TriangleMesh& mesh, const fact::Vec3& origin, const fact::Vec3& dir) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : mesh.triangles) {
    const fact::Vec3 a = mesh.positions[t[0]].cast<double>(), b = mesh.positions[t[1]].cast<double>(), c = mesh.positions[t[2]].cast<double>();
    const fact::Vec3 e1 = b - a, e2 = c - a, p = dir.cross(e2);
    const double det = e1.dot(p);
    if (std::abs(det) < 1e-18) continue;
    const fact::Vec3 s = origin - a;
    const double u = s.dot(p) / det;
    if (u < 0 || u > 1) continue;
    const fact::Vec3 q = s.cross(e1);
    const double v = dir.dot(q) / det, d = e2.dot(q) / det;
    if (v >= 0 && u + v <= 1 && d > 0) best = std::min(best, d);
  }
  return best;
}

// The fraction of points along the wires that the stage and ground plates hide from the
// camera of `view`.
double wiresHidden(const std::string& scenePath, const std::string& viewName) {
  const app::Scene scene = app::loadScene(scenePath);
  const fact::Analysis a = fact::analyze(scene.mechanism);
  const app::ViewSpec view = app::findView(scene, viewName);
  const geometry::Figure figure = app::figureFor(scene, a, view);
  const render::Camera camera = app::framedCamera(scene, view, figure, 320, 240);
  geometry::TriangleMesh plates;
  for (const geometry::Part& p : figure.parts)
    if (p.name == "stage" || p.name == "ground") plates.append(p.mesh);
  int hidden = 0, samples = 0;
  for (const fact::Constraint& c : scene.mechanism.constraints)
    for (int k = 1; k < 10; ++k, ++samples) {
      const fact::Vec3 p = c.groundEnd + (c.stageEnd - c.groundEnd) * (k / 10.0);
      const fact::Vec3 d = (p - camera.eye).normalized();
      hidden += firstHit(plates, camera.eye, d) < (p - camera.eye).norm() - 1e-9;
    }
  return double(hidden) / samples;
}

}  // namespace

TEST_CASE("Synthesized robots are drawn stage up, with plates that hide no wire, and a panel (b) that draws what it says", "[cli][synthesis][figures]") {
  testing::TempDir tmp;
  // Once the ground disc stood between the camera and the six wires of --all: 0 of them showed.
  REQUIRE(factstudio("synthesize --all -o " + tmp.file("all.yaml") + " --size 64x48 --spp 1 -q").exitCode == 0);
  CHECK(wiresHidden(tmp.file("all.yaml"), "d-topology") < 0.3);
  CHECK(wiresHidden(tmp.file("all.yaml"), "e-tuned") < 0.3);
  REQUIRE(factstudio("synthesize --rotation 'axis=1,0,0;point=0,0,25' --translation 0,0,1 --units mm -o " + tmp.file("ex1.yaml") + " --size 64x48 --spp 1 -q").exitCode == 0);
  CHECK(wiresHidden(tmp.file("ex1.yaml"), "d-topology") < 0.3);
  // A 0DOF PFS has nothing of its own to draw: its panel shows the stage the wires hold.
  const std::string text = testing::slurp(tmp.file("all.yaml"));
  CHECK_THAT(text, Contains("# (b) PFS 0DOF: the wires hold the stage") && Contains("{name: b-pfs, show: [mechanism, freedom_space]}"));
}
