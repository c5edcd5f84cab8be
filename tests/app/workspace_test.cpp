// factstudio workspace against what is known without it: the linear model's workspace is a
// zonotope (its volume in closed form); one chamber of a free TCA bends it into circular
// arcs (constant curvature r F / EI); Fig. 10's workspace turns into itself by 120 deg; a
// warm-started sample is where a solve from rest lands; parts merge into the whole run.
// The four that solve thousands of samples are [repetition]: the sanitizer build runs the
// warm steps they repeat in tests/fact/workspace_test.cpp's walk instead.

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <filesystem>
#include <random>
#include <sstream>

#include "app/model/workspace.h"
#include "app/output/workspace_report.h"
#include "fact/analysis.h"
#include "fact/workspace.h"
#include "geometry/workspace_shape.h"
#include "support/cli_runner.h"
#include "support/temp_dir.h"

using app::Json;
using fact::Vec3;
using testing::factstudio;
using testing::Run;
using testing::source;

namespace {

// Every sample of `w`, as the command solves them, and the summary of their rows.
struct Solved {
  std::vector<app::WorkspaceSample> samples;
  Json summary;
  std::vector<Vec3> points;  // scene units
};

Solved solveAll(const app::Scene& scene, const app::Workspace& w, std::optional<double> alpha = std::nullopt) {
  Solved out;
  const Json run = app::workspaceRun(scene, w, scene.model, "csv");
  app::WorkspaceSummary summary(run);
  const auto solver = w.solver();
  for (std::size_t b = 0; b < w.blocks(); ++b)
    for (app::WorkspaceSample& s : w.block(*solver, b)) {
      summary.add(app::workspaceRow(run, scene.units, s));
      out.points.push_back(s.point / scene.units.metresPerLength);
      out.samples.push_back(std::move(s));
    }
  out.summary = summary.finish(alpha);
  return out;
}

app::Scene withModel(app::Scene scene, app::MotionModel model) {
  scene.model.model = model;
  return scene;
}

}  // namespace

TEST_CASE("workspace, linear model: Fig. 10's nine chambers reach a zonotope, and the sampled hull converges to its volume from below", "[workspace][repetition]") {
  const app::Scene scene = withModel(app::loadScene(source("scenes/fig10-tca-robot.yaml")), app::MotionModel::Linear);
  const fact::Analysis a = fact::analyze(scene.mechanism);
  app::WorkspaceOptions o;
  o.axes = app::workspaceAxes(scene, {});
  REQUIRE(o.axes.size() == 9);
  o.point = Vec3(0.3, -0.2, 4.88) * 0.0254;  // off the axis: a point the stage's tilts move sideways
  // The generators: each chamber's twist per unit force as the large model takes a TCA at
  // rest (a rod, K_TW^-1 W), times the force its calibration spans, moving the point.
  app::LargeDeflectionModel large(scene, a, scene.model);
  Eigen::Matrix3Xd g(3, 9);
  for (std::size_t i = 0; i < 3; ++i) {
    const fact::PressureCalibration& cal = large.calibrationFor(i);
    const double span = cal.force(cal.maxPressure()) - cal.force(cal.minPressure());
    for (std::size_t k = 0; k < 3; ++k) {
      const fact::Twist t = *a.stiffness.solve(scene.mechanism.constraints[i].loadWrench(k));
      g.col(static_cast<Eigen::Index>(3 * i + k)) = (t.linear() + t.angular().cross(o.point)) * scene.tcas[i].chamberForce(k, span) / 0.0254;
    }
  }
  const double zonotope = fact::zonotopeVolume(g);
  REQUIRE(zonotope > 0.0);

  o.samples = 4096;  // the 512 corners, then the sequence
  const Solved withCorners = solveAll(scene, app::Workspace(scene, a, scene.model, o));
  const double v = withCorners.summary["convex_hull"]["volume"].get<double>();
  CHECK(v <= zonotope * (1 + 1e-9));
  CHECK(v >= 0.99 * zonotope);
  CHECK(v == Approx(zonotope).epsilon(1e-9));  // the corners are the zonotope's vertices

  // The sequence alone: volumes grow towards the zonotope's, never past it.
  o.corners = false;
  double last = 0.0;
  for (std::size_t n : {256u, 1024u, 4096u}) {
    o.samples = n;
    const double vn = solveAll(scene, app::Workspace(scene, a, scene.model, o)).summary["convex_hull"]["volume"].get<double>();
    INFO(n << " samples: " << vn / zonotope << " of the zonotope");
    CHECK(vn > last);
    CHECK(vn < zonotope);
    last = vn;
  }
}

TEST_CASE("workspace, large model over a thousandth of the calibrated range: the linear model's hull, to 1e-2", "[workspace][repetition]") {
  const app::Scene linearScene = withModel(app::loadScene(source("scenes/fig10-tca-robot.yaml")), app::MotionModel::Linear);
  const app::Scene largeScene = withModel(linearScene, app::MotionModel::Large);
  const fact::Analysis a = fact::analyze(linearScene.mechanism);
  std::vector<std::string> actuate;
  for (int leg = 1; leg <= 3; ++leg)
    for (int k = 1; k <= 3; ++k) actuate.push_back(fmt::format("leg{}.chamber{}=0:0.0093 psi", leg, k));
  app::WorkspaceOptions o;
  o.axes = app::workspaceAxes(linearScene, actuate);
  o.samples = 1024;
  o.point = Vec3(0.3, -0.2, 4.88) * 0.0254;
  const Json lin = solveAll(linearScene, app::Workspace(linearScene, a, linearScene.model, o)).summary;
  const Json big = solveAll(largeScene, app::Workspace(largeScene, a, largeScene.model, o)).summary;
  REQUIRE(big["converged"] == 1024);
  const double vl = lin["convex_hull"]["volume"].get<double>(), vb = big["convex_hull"]["volume"].get<double>();
  CHECK(vb == Approx(vl).epsilon(1e-2));
  for (const char* axis : {"x", "y", "z"})
    for (int end = 0; end < 2; ++end)
      CHECK(big["ranges"][axis][end].get<double>() == Approx(lin["ranges"][axis][end].get<double>()).epsilon(1e-2).margin(1e-9));
}

TEST_CASE("workspace: one chamber of a free TCA sweeps its tip along circular arcs of curvature r F / EI", "[workspace]") {
  // A leg away from the origin with a light stage at its top; the calibration gives the
  // chambers' blocked force, 1.8 lbf for the TCA (0.6 lbf a chamber) at 10 psi.
  const std::string text = R"(
name: One free TCA
units: {length: in, force: lbf, pressure: psi}
model: large
materials: {silicone: {E: 316 kPa, G: 117.55 kPa}}
calibrations:
  table: {points: [{pressure: 0 psi, force: 0, blocked_force: 0}, {pressure: 10 psi, force: 0.01 lbf, blocked_force: 1.8 lbf}]}
stage: {reference_point: [0.4, -0.3, 4.75]}
constraints:
  - {name: leg, kind: tca, from: [0.4, -0.3, 0], to: [0.4, -0.3, 4.75], diameter: 0.5298, material: silicone,
     chambers: {offset: 0.13, phase: 30 deg}, calibration: table}
)";
  const app::Scene scene = app::parseScene(text, "one-tca.yaml");
  const fact::Analysis a = fact::analyze(scene.mechanism);
  app::WorkspaceOptions o;
  o.axes = app::workspaceAxes(scene, {"leg.chamber1=0:10 psi"});
  o.grid = 11;
  o.point = scene.mechanism.referencePoint;
  const Solved s = solveAll(scene, app::Workspace(scene, a, scene.model, o));
  const fact::Constraint& leg = scene.mechanism.constraints[0];
  const double l = leg.length(), EI = leg.section.EI1, EA = leg.section.EA;
  REQUIRE(leg.section.EI2 == Approx(EI));
  const Vec3 offset = leg.loads[0].offset.normalized();  // chamber 1, across the section
  const double r = leg.loads[0].offset.norm();
  REQUIRE(r == Approx(0.13 * 0.0254).epsilon(1e-12));
  double largest = 0.0;
  for (const app::WorkspaceSample& w : s.samples) {
    REQUIRE(w.converged);
    const double F = 1.8 * 4.4482216152605 * (w.actuation[0] / (10 * 6894.757293168)) / 3.0;  // the chamber's force, N
    const double kappa = r * F / EI, stretch = 1.0 + F / EA;
    // x = (1 - cos kl) / k away from the chamber, z = sin(kl) / k along the axis, both
    // stretched by 1 + F / EA (the walls carry the chamber force along the centre line).
    const Vec3 expected = kappa > 0 ? Vec3(leg.groundEnd + stretch * (-(1.0 - std::cos(kappa * l)) / kappa * offset + std::sin(kappa * l) / kappa * leg.axis()))
                                    : Vec3(leg.stageEnd);
    INFO("pressure " << w.actuation[0] << " Pa, kappa l = " << kappa * l);
    CHECK((w.point - expected).norm() <= 1e-4 * l);
    largest = std::max(largest, kappa * l);
  }
  CHECK(largest > 1.9);  // a large deflection: the tip turns past 100 deg
}

namespace {

// Fig. 10 with its legs placed exactly 120 deg apart (the shipped scene rounds their
// coordinates to 1e-6 in), and no meshes.
std::string exactFig10() {
  std::string legs;
  for (int i = 0; i < 3; ++i) {
    const double t = 2 * M_PI * i / 3;
    const double x = 1.5574 * std::cos(t), y = 1.5574 * std::sin(t);
    legs += fmt::format("  - {{name: leg{}, kind: tca, from: [{:.17g}, {:.17g}, 0], to: [{:.17g}, {:.17g}, 4.75], diameter: 0.5298, material: silicone,\n"
                        "     chambers: {{offset: 0.13, phase: 0 deg}}, calibration: table}}\n",
                        i + 1, x, y, x, y);
  }
  return "name: Fig. 10, exactly symmetric\nunits: {length: in, force: lbf, pressure: psi}\nmodel: large\nmaterials: {silicone: {E: 316 kPa, G: 117.55 kPa}}\n"
         "calibrations:\n  table: {points: [{pressure: 0 psi, force: 0, blocked_force: 0}, {pressure: 9.3 psi, force: 0.0118 lbf, blocked_force: 1.8704 lbf}]}\n"
         "stage: {reference_point: [0, 0, 4.88]}\nconstraints:\n" +
         legs;
}

}  // namespace

TEST_CASE("workspace: Fig. 10's hull over a sample set closed under 120 deg turns is turned into itself", "[workspace][repetition]") {
  const app::Scene scene = app::parseScene(exactFig10(), "fig10-exact.yaml");
  const fact::Analysis a = fact::analyze(scene.mechanism);
  app::WorkspaceOptions o;
  o.axes = app::workspaceAxes(scene, {});
  o.grid = 2;  // every chamber at 0 or 9.3 psi: closed under any relabelling of the chambers
  o.point = Vec3(0, 0, 4.88) * 0.0254;
  const Solved s = solveAll(scene, app::Workspace(scene, a, scene.model, o));
  REQUIRE(s.summary["converged"] == 512);
  const Eigen::Matrix3d Q = Eigen::AngleAxisd(2 * M_PI / 3, Vec3::UnitZ()).toRotationMatrix();
  std::vector<Vec3> turned;
  for (const Vec3& p : s.points) turned.push_back(Q * p);
  const double size = 4.88;  // in
  const geometry::WorkspaceShape h = geometry::convexHull(s.points), ht = geometry::convexHull(turned);
  CHECK(ht.volume == Approx(h.volume).epsilon(1e-9));
  REQUIRE(h.volume > 0.1);
  // Every vertex of the turned hull is a vertex of the hull.
  const std::vector<Vec3> v = geometry::hullVertices(s.points), vt = geometry::hullVertices(turned);
  REQUIRE(v.size() == vt.size());
  for (const Vec3& p : vt) {
    double nearest = INFINITY;
    for (const Vec3& q : v) nearest = std::min(nearest, (p - q).norm());
    CHECK(nearest <= 1e-9 * size);
  }
}

TEST_CASE("workspace: warm-started samples are where solves from rest land", "[workspace][repetition]") {
  const app::Scene scene = app::loadScene(source("scenes/fig10-tca-robot.yaml"));
  REQUIRE(scene.model.model == app::MotionModel::Large);
  const fact::Analysis a = fact::analyze(scene.mechanism);
  app::WorkspaceOptions o;
  o.axes = app::workspaceAxes(scene, {});
  o.samples = 2048;
  o.point = Vec3(0.3, -0.2, 4.88) * 0.0254;
  const app::Workspace w(scene, a, scene.model, o);
  const Solved s = solveAll(scene, w);
  std::mt19937 rng(17);
  std::uniform_int_distribution<std::size_t> pick(0, s.samples.size() - 1);
  app::LargeDeflectionModel cold(scene, a, scene.model);
  int warm = 0;
  for (int k = 0; k < 100; ++k) {
    const app::WorkspaceSample& x = s.samples[pick(rng)];
    REQUIRE(x.converged);
    warm += x.warm;
    // The chambers' forces through the calibration, solved from rest by continuation.
    std::vector<app::LargeDeflectionModel::Term> terms;
    for (std::size_t axis = 0; axis < 9; ++axis) {
      const std::size_t i = axis / 3, c = axis % 3;
      const double f = cold.calibrationFor(i).force(x.actuation[static_cast<Eigen::Index>(axis)]);
      terms.push_back({i, c, scene.tcas[i].chamberForce(c, f)});
    }
    const app::LargeMotion m = cold.solve(terms);
    REQUIRE(m.converged);
    INFO("sample " << x.index);
    CHECK((m.equilibrium.stage.translation() - x.pose.translation()).norm() <= 1e-9 * 4.88 * 0.0254);
    CHECK(fact::rotationLog(m.equilibrium.stage.rotation() * x.pose.rotation().transpose()).norm() <= 1e-9);
  }
  CHECK(warm >= 90);
}

TEST_CASE("factstudio workspace: parts merge into the whole run byte for byte, on any number of threads", "[workspace][cli]") {
  const testing::TempDir tmp;
  const std::string scene = source("scenes/fig10-tca-robot.yaml");
  const std::string args = "workspace " + scene + " --samples 200 --actuate leg1=0:9.3psi --actuate leg2.chamber2=0:5psi --actuate leg3.chamber1=0:9.3psi -q";
  REQUIRE(factstudio(args + " --threads 1 --size 320x240 -o " + tmp.file("whole")).exitCode == 0);
  REQUIRE(factstudio(args + " --threads 2 --size 320x240 -o " + tmp.file("two")).exitCode == 0);
  REQUIRE(factstudio(args + " --no-figure -o " + tmp.file("nofigure")).exitCode == 0);
  // The figure: a PNG of the size asked for, and a binary glTF.
  const std::string png = testing::slurp(tmp.file("whole/workspace.png"));
  REQUIRE(png.size() > 24);
  CHECK(png.substr(1, 3) == "PNG");
  const auto be32 = [&](std::size_t at) {
    return (std::uint32_t(std::uint8_t(png[at])) << 24) | (std::uint32_t(std::uint8_t(png[at + 1])) << 16) | (std::uint32_t(std::uint8_t(png[at + 2])) << 8) |
           std::uint32_t(std::uint8_t(png[at + 3]));
  };
  CHECK(be32(16) == 320);
  CHECK(be32(20) == 240);
  CHECK(testing::slurp(tmp.file("whole/workspace.glb")).substr(0, 4) == "glTF");
  for (const char* f : {"workspace.png", "workspace.glb"}) CHECK(testing::slurp(tmp.file(std::string("two/") + f)) == testing::slurp(tmp.file(std::string("whole/") + f)));
  CHECK_FALSE(std::filesystem::exists(tmp.file("nofigure/workspace.png")));
  for (int k = 1; k <= 3; ++k) REQUIRE(factstudio(args + fmt::format(" --shard {}/3 -o ", k) + tmp.file(fmt::format("part{}", k))).exitCode == 0);
  const Run m = factstudio("merge " + tmp.file("part3") + " " + tmp.file("part1") + " " + tmp.file("part2") + " -o " + tmp.file("merged"));
  INFO(m.err);
  REQUIRE(m.exitCode == 0);
  for (const char* f : {"samples.csv", "workspace.json"}) {
    const std::string whole = testing::slurp(tmp.file(std::string("whole/") + f));
    CHECK(whole.size() > 1000);
    CHECK(testing::slurp(tmp.file(std::string("two/") + f)) == whole);
    CHECK(testing::slurp(tmp.file(std::string("nofigure/") + f)) == whole);
    CHECK(testing::slurp(tmp.file(std::string("merged/") + f)) == whole);
  }
  const Json j = Json::parse(testing::slurp(tmp.file("whole/workspace.json")));
  CHECK(j["samples"] == 200);
  CHECK(j["run"]["axes"][1]["name"] == "leg2.chamber2");
  CHECK(j["run"]["axes"][1]["to"] == 5.0);
}

TEST_CASE("factstudio workspace: bad input names the option and writes nothing", "[workspace][cli]") {
  const testing::TempDir tmp;
  const std::string scene = source("scenes/fig10-tca-robot.yaml");
  const std::string out = tmp.file("out");
  const auto bad = [&](const std::string& args, const std::string& expected) {
    const Run r = factstudio("workspace " + scene + " " + args + " --no-figure -o " + out);
    testing::rejected(r, expected);
    CHECK_FALSE(std::filesystem::exists(out));
  };
  bad("--actuate leg4=0:5psi", "--actuate leg4=0:5psi: this scene has no actuator 'leg4'");
  bad("--actuate leg1=0:12psi", "outside the calibration 'fea'");
  bad("--actuate leg1=5:1psi", "runs backwards");
  bad("--actuate leg1=0:5kg", "--actuate leg1: the range's upper bound");
  bad("--actuate leg1=0:5psi --actuate leg1.chamber2=0:5psi", "drives what --actuate leg1 drives already");
  bad("--samples 0", "--samples: at least one sample");
  bad("--grid 1", "--grid: at least 2 levels");
  bad("--point '1 psi,0,0'", "--point '1 psi,0,0': its x coordinate");
  bad("--point 1,2", "expected X,Y,Z");
  bad("--samples 10 --grid 3", "not both");
  // A robot that cannot stand under its own weight has nothing to start its samples from.
  std::string heavy = exactFig10();
  const auto swap = [&](const std::string& from, const std::string& to) { heavy.replace(heavy.find(from), from.size(), to); };
  swap("model: large", "model: large\ngravity: [0, 0, -1 g0]");
  swap("stage: {reference_point: [0, 0, 4.88]}", "stage: {reference_point: [0, 0, 4.88], mass: 50 kg}");
  const std::string heavyScene = tmp.write("heavy.yaml", heavy);
  const Run h = factstudio("workspace " + heavyScene + " --samples 10 --no-figure -o " + out);
  testing::rejected(h, "heavy.yaml: workspace: the robot finds no equilibrium to start from, under its own weight alone");
  CHECK_FALSE(std::filesystem::exists(out));
  const Run r = factstudio("workspace " + scene + " --size 0x10 -o " + out);
  testing::rejected(r, "0x10");
  CHECK_FALSE(std::filesystem::exists(out));
}

TEST_CASE("A view may draw the workspace, and its mistakes are located in the scene", "[workspace][cli]") {
  const testing::TempDir tmp;
  const std::string base = testing::slurp(source("scenes/fig10-tca-robot.yaml"));
  const auto withView = [&](const std::string& name, const std::string& workspace) {
    std::string text = base;
    const std::string at = "animations:";
    text.replace(text.find(at), at.size(), "  - {name: ws, show: [mechanism], workspace: " + workspace + "}\n" + at);
    // The meshes beside the shipped scene, from the temporary folder.
    for (std::size_t k = text.find("../assets/"); k != std::string::npos; k = text.find("../assets/", k + 1)) text.replace(k, 10, source("assets/"));
    return tmp.write(name + ".yaml", text);
  };
  const std::string good = withView("good", "{actuate: [leg1=0:9.3psi, leg2.chamber1=0:5psi], samples: 100}");
  const Run r = factstudio("render " + good + " --view ws --size 160x120 --spp 2 -q -o " + tmp.file("ws.png"));
  INFO(r.err);
  CHECK(r.exitCode == 0);
  CHECK(std::filesystem::file_size(tmp.file("ws.png")) > 1000);

  const std::string unknown = withView("unknown", "{actuate: [leg9=0:9.3psi]}");
  const Run u = factstudio("render " + unknown + " --view ws --size 160x120 -q -o " + tmp.file("u.png"));
  testing::rejected(u, "views.ws.workspace.actuate");
  CHECK_THAT(u.err, Catch::Matchers::Contains("no actuator 'leg9'"));
  CHECK_THAT(u.err, Catch::Matchers::Contains("unknown.yaml:"));
  CHECK_FALSE(std::filesystem::exists(tmp.file("u.png")));

  testing::rejected(factstudio("analyze " + withView("zero", "{samples: 0}")), "workspace.samples");
  testing::rejected(factstudio("analyze " + withView("both", "{samples: 10, grid: 3}")), "give samples or grid, not both");
  testing::rejected(factstudio("analyze " + withView("key", "{sample: 10}")), "sample");
  testing::rejected(factstudio("analyze " + withView("form", "{actuate: [leg1]}")), "expected NAME=a:b");
}

TEST_CASE("sweep --workspace: thicker legs bend less under the same chamber forces, so each reaches less", "[workspace][cli]") {
  const testing::TempDir tmp;
  const std::string scene = tmp.write("fig10-exact.yaml", exactFig10());
  const Run r = factstudio("sweep " + scene + " --set 'constraints[*].diameter=0.55:0.65:3' --workspace 256 --format jsonl -q");
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  std::vector<double> volumes, tilts;
  std::istringstream lines(r.out);
  for (std::string line; std::getline(lines, line);) {
    const Json j = Json::parse(line);
    REQUIRE(j.contains("workspace"));
    CHECK(j["workspace"]["converged_fraction"] == 1.0);
    volumes.push_back(j["workspace"]["hull_volume"].get<double>());
    tilts.push_back(j["workspace"]["max_tilt"].get<double>());
  }
  REQUIRE(volumes.size() == 3);
  CHECK(volumes[0] > volumes[1]);
  CHECK(volumes[1] > volumes[2]);
  CHECK(tilts[0] > tilts[2]);
  // The middle design's numbers are what `workspace` says of the scene with its diameter.
  const Run w = factstudio("workspace " + scene + " --set 'constraints[*].diameter=0.6' --samples 256 --no-figure --json -q -o " + tmp.file("w"));
  REQUIRE(w.exitCode == 0);
  CHECK(Json::parse(w.out)["convex_hull"]["volume"].get<double>() == Approx(volumes[1]).epsilon(1e-9));  // the grid value 0.55 + 0.05 in double
  // The CSV has the workspace's columns, with their units.
  const Run csv = factstudio("sweep " + scene + " --set 'constraints[*].diameter=0.55:0.6:2' --workspace 20 -q");
  CHECK_THAT(csv.out, Catch::Matchers::Contains("workspace: hull volume (in^3)"));
  testing::rejected(factstudio("sweep " + scene + " --set 'constraints[*].diameter=0.45:0.6:2' --actuate leg1=0:1psi -q"), "give --workspace N");
  testing::rejected(factstudio("sweep " + scene + " --set 'constraints[*].diameter=0.45:0.6:2' --workspace 10 --actuate leg7=0:1psi -q"), "no actuator 'leg7'");
}

TEST_CASE("tolerance --workspace: the spread of each sample's workspace, about the nominal one", "[workspace][cli]") {
  const testing::TempDir tmp;
  const std::string scene = tmp.write("fig10-exact.yaml", exactFig10());
  const Run r = factstudio("tolerance " + scene + " --tolerance 'constraints[*].diameter=±3%' --samples 8 --workspace 150 --json -q");
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  const Json j = Json::parse(r.out);
  REQUIRE(j.contains("workspace"));
  const Json& q = j["workspace"]["quantities"];
  REQUIRE(q.size() == 5);
  CHECK(q[0]["name"] == "hull volume");
  CHECK(q[0]["n"] == 8);
  CHECK(q[0]["q05"].get<double>() <= q[0]["q50"].get<double>());
  CHECK(q[0]["q50"].get<double>() <= q[0]["q95"].get<double>());
  CHECK(q[0]["sd"].get<double>() > 0.0);
  CHECK(q[0]["mean"].get<double>() == Approx(q[0]["nominal"].get<double>()).epsilon(0.1));
  const Run w = factstudio("workspace " + scene + " --samples 150 --no-figure --json -q -o " + tmp.file("w"));
  REQUIRE(w.exitCode == 0);
  CHECK(Json::parse(w.out)["convex_hull"]["volume"].get<double>() == q[0]["nominal"].get<double>());
}

TEST_CASE("workspace: a sample past a limit point is kept and marked, and a motion solved from rest meets the limit there too", "[workspace][repetition]") {
  // Fig. 10 on thinner legs (0.45 in) with the chambers' blocked force held: near the top of
  // its range the path from rest to some pressures turns back (a leg buckles).
  std::string text = exactFig10();
  for (std::size_t k = text.find("diameter: 0.5298"); k != std::string::npos; k = text.find("diameter: 0.5298", k)) text.replace(k, 16, "diameter: 0.45");
  const app::Scene scene = app::parseScene(text, "fig10-thin.yaml");
  const fact::Analysis a = fact::analyze(scene.mechanism);
  app::WorkspaceOptions o;
  o.axes = app::workspaceAxes(scene, {});
  o.samples = 1024;
  o.point = scene.mechanism.referencePoint;
  const Solved s = solveAll(scene, app::Workspace(scene, a, scene.model, o));
  std::vector<const app::WorkspaceSample*> limits;
  for (const app::WorkspaceSample& x : s.samples)
    if (x.limitPoint) limits.push_back(&x);
  REQUIRE(limits.size() >= 5);
  CHECK(s.samples.size() == 1024);  // kept, every one
  CHECK(s.summary["limit_points"] == limits.size());
  CHECK(s.summary["converged"] == 1024 - limits.size());
  app::LargeDeflectionModel cold(scene, a, scene.model);
  for (std::size_t k = 0; k < 3; ++k) {
    const app::WorkspaceSample& x = *limits[k * limits.size() / 3];
    CHECK_FALSE(x.converged);
    CHECK(x.singularValues.size() == 0);
    std::vector<app::LargeDeflectionModel::Term> terms;
    for (std::size_t axis = 0; axis < 9; ++axis) {
      const std::size_t i = axis / 3, c = axis % 3;
      terms.push_back({i, c, scene.tcas[i].chamberForce(c, cold.calibrationFor(i).force(x.actuation[static_cast<Eigen::Index>(axis)]))});
    }
    const app::LargeMotion m = cold.solve(terms);
    INFO("sample " << x.index);
    CHECK_FALSE(m.converged);
    CHECK(m.limitPoint.has_value());
  }
}
