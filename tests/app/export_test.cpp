// glTF export: valid by the Khronos validator, read back by assimp with the figure's node
// names and geometry, animations that reproduce their frames, bad requests refused; and the
// gallery's 3D viewer in headless Chromium, offline from file://.
#include <catch2/catch.hpp>

#include <cstring>
#include <filesystem>
#include <regex>

#include "app/output/animate.h"
#include "app/output/export.h"
#include "app/output/figures.h"
#include "app/output/report.h"
#include "geometry/mesh_import.h"
#include "render/gltf.h"
#include "support/cli_runner.h"

namespace fs = std::filesystem;
using app::Json;
using Catch::Matchers::Contains;

namespace {

// `cmd` through the shell, stdout captured.
testing::Run shell(const std::string& cmd, const testing::TempDir& tmp) {
  const int status = std::system((cmd + " >" + tmp.file("shell.out") + " 2>" + tmp.file("shell.err") + " </dev/null").c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, testing::slurp(tmp.file("shell.out")), testing::slurp(tmp.file("shell.err"))};
}

Json validate(const std::string& file, const testing::TempDir& tmp) {
  const testing::Run r = shell("node " + testing::source("tests/web/validate-gltf.mjs") + " " + file, tmp);
  INFO(r.err);
  REQUIRE(r.exitCode == 0);  // node and web/node_modules: tools/deps.sh installs them
  return Json::parse(r.out);
}

// A .glb's JSON and binary chunks, and an accessor's floats.
struct Glb {
  Json doc;
  std::string bin;
  explicit Glb(const std::string& bytes) {
    std::uint32_t jsonLength = 0, binLength = 0;
    REQUIRE(bytes.size() > 20);
    REQUIRE(bytes.compare(0, 4, "glTF") == 0);
    std::memcpy(&jsonLength, bytes.data() + 12, 4);
    doc = Json::parse(bytes.substr(20, jsonLength));
    std::memcpy(&binLength, bytes.data() + 20 + jsonLength, 4);
    bin = bytes.substr(20 + jsonLength + 8, binLength);
  }
  std::vector<float> floats(int accessor) const {
    const Json& a = doc["accessors"][static_cast<std::size_t>(accessor)];
    const Json& v = doc["bufferViews"][a["bufferView"].get<std::size_t>()];
    const std::size_t width = a["type"] == "SCALAR" ? 1 : a["type"] == "VEC3" ? 3 : 4;
    std::vector<float> out(a["count"].get<std::size_t>() * width);
    std::memcpy(out.data(), bin.data() + v["byteOffset"].get<std::size_t>(), out.size() * sizeof(float));
    return out;
  }
  const Json& node(const std::string& name) const {
    for (const Json& n : doc["nodes"])
      if (n["name"] == name) return n;
    FAIL("no node " << name);
    throw;
  }
};

const geometry::Part& part(const geometry::Figure& f, const std::string& name) {
  for (const geometry::Part& p : f.parts)
    if (p.name == name) return p;
  FAIL("no part " << name);
  throw;
}

}  // namespace

TEST_CASE("export: a view's glTF passes the Khronos validator and reads back through assimp as the figure", "[export][gltf]") {
  testing::TempDir tmp;
  const std::string scenePath = testing::source("scenes/fig10-tca-robot.yaml");
  const testing::Run r = testing::factstudio("export " + scenePath + " --view fig11a-twists -o " + tmp.file("fig.glb"));
  REQUIRE(r.exitCode == 0);
  const Json report = validate(tmp.file("fig.glb"), tmp);
  INFO(report.dump());
  CHECK(report["numErrors"] == 0);
  CHECK(report["numWarnings"] == 0);
  // The .gltf form too; and the validator does find a broken file (an accessor too long).
  REQUIRE(testing::factstudio("export " + scenePath + " --view fig10-robot -q -o " + tmp.file("fig.gltf")).exitCode == 0);
  CHECK(validate(tmp.file("fig.gltf"), tmp)["numErrors"] == 0);
  const std::string broken = std::regex_replace(testing::slurp(tmp.file("fig.gltf")), std::regex("\"count\": [0-9]+"), "\"count\": 99999999",
                                                std::regex_constants::format_first_only);
  CHECK(validate(tmp.write("broken.gltf", broken), tmp)["numErrors"] > 0);

  // What the figure holds, node by node, as assimp reads the file back (node transforms applied).
  const app::Scene scene = app::loadScene(scenePath);
  const geometry::Figure figure = app::figureFor(scene, fact::analyze(scene.mechanism), app::findView(scene, "fig11a-twists"));
  const std::vector<std::string> names = geometry::meshNodeNames(tmp.file("fig.glb"));
  for (const char* family : {"mechanism", "motions", "measured points", "labels"}) CHECK(std::count(names.begin(), names.end(), family) == 1);
  const Glb glb(testing::slurp(tmp.file("fig.glb")));
  // A node per part and label, one per family (4), the view's camera and the root.
  CHECK(glb.doc["nodes"].size() == figure.parts.size() + figure.labels.size() + 4 + 2);
  CHECK(glb.doc["meshes"].size() == figure.parts.size());
  std::map<std::string, int> seen;
  for (const geometry::Part& p : figure.parts) {
    const int n = ++seen[p.name];
    const std::string node = n == 1 ? p.name : p.name + " " + std::to_string(n);
    INFO(node);
    REQUIRE(std::count(names.begin(), names.end(), node) == 1);
    const geometry::TriangleMesh back = geometry::importMesh(tmp.file("fig.glb") + "#" + node);
    REQUIRE(back.positions.size() == p.mesh.positions.size());
    // Read through the root, y-up as glTF is: the scene's (x, y, z) is the file's (x, z, -y).
    double off = 0.0;
    for (std::size_t k = 0; k < back.positions.size(); ++k) {
      const geometry::Point3& q = p.mesh.positions[k];
      off = std::max(off, double((back.positions[k] - geometry::Point3(q.x(), q.z(), -q.y())).norm()));
    }
    CHECK(off < 1e-6);  // metres
    CHECK(back.triangles == p.mesh.triangles);
  }
  // The root turns z up to +y, and the robot stands up: its stage is above its ground along +y.
  const Json& scene0 = glb.doc["nodes"][glb.doc["scenes"][0]["nodes"][0].get<int>()];
  CHECK(scene0["name"] == "robot");
  CHECK(scene0["rotation"] == Json::array({render::kGltfRootRotation[0], 0.0, 0.0, render::kGltfRootRotation[3]}));
  const auto meanY = [&](const std::string& node) {
    const geometry::TriangleMesh m = geometry::importMesh(tmp.file("fig.glb") + "#" + node);
    double y = 0;
    for (const auto& q : m.positions) y += q.y();
    return y / double(m.positions.size());
  };
  CHECK(meanY("stage") > meanY("ground") + 0.1);  // Fig. 10's stage stands about 0.12 m over its base
  // The view's camera: perspective, at the view's eye, looking at its target.
  const render::Camera view = app::cameraFor(scene, app::findView(scene, "fig11a-twists"));
  REQUIRE(glb.doc.contains("cameras"));
  CHECK(glb.doc["cameras"][0]["type"] == "perspective");
  CHECK(glb.doc["cameras"][0]["perspective"]["yfov"].get<double>() == Approx(view.fovDegrees * M_PI / 180));
  int cameraNodes = 0;
  for (const Json& n : glb.doc["nodes"])
    if (n.contains("camera")) {
      ++cameraNodes;
      const Eigen::Quaterniond q(n["rotation"][3].get<double>(), n["rotation"][0].get<double>(), n["rotation"][1].get<double>(), n["rotation"][2].get<double>());
      const Eigen::Vector3d forward = q * Eigen::Vector3d(0, 0, -1);  // glTF cameras look along -z
      CHECK((forward - (view.target - view.eye).normalized()).norm() < 1e-9);
      CHECK((Eigen::Vector3d(n["translation"][0].get<double>(), n["translation"][1].get<double>(), n["translation"][2].get<double>()) - view.eye).norm() < 1e-12);
    }
  CHECK(cameraNodes == 1);
  // The figure's colours, as PBR base colours (each motion its own: T1's is the palette's
  // first); the translucent stage ghosts blended.
  int motionColours = 0;
  for (const Json& m : glb.doc["materials"]) {
    const auto c = m["pbrMetallicRoughness"]["baseColorFactor"].get<std::vector<float>>();
    for (int k = 0; k < 3; ++k) motionColours += c[0] == geometry::style::motion(k).r && c[1] == geometry::style::motion(k).g && c[2] == geometry::style::motion(k).b;
    if (c[3] < 1.0f) CHECK(m["alphaMode"] == "BLEND");
  }
  CHECK(motionColours == 3);  // T1, T2, T3 of fig11a
}

TEST_CASE("export --animation: the stage node moves and the legs morph into each frame's figure", "[export][gltf][animate]") {
  testing::TempDir tmp;
  const std::string scenePath = testing::source("scenes/fig10-tca-robot.yaml");
  REQUIRE(testing::factstudio("export " + scenePath + " --animation leg1-pressure-sweep -q -o " + tmp.file("a.glb")).exitCode == 0);
  const Json report = validate(tmp.file("a.glb"), tmp);
  INFO(report.dump());
  CHECK(report["numErrors"] == 0);
  CHECK(report["numWarnings"] == 0);

  // The last frame as the figure draws it, independently of the file.
  const app::Scene scene = app::loadScene(scenePath);
  const fact::Analysis a = fact::analyze(scene.mechanism);
  const app::Scene::AnimationSpec& spec = scene.animations.front();
  const auto [p0, p1] = app::parseSweep(spec.sweep, scene.units);
  const app::PressureSweep sweep = app::sweepPressures(scene, a, spec.actuation, p0, p1, spec.frames);
  const std::size_t last = sweep.frames.size() - 1;
  const app::FrameState state = app::sweepFrame(scene, sweep, last, spec.exaggeration);
  const geometry::Figure figure = app::figureFor(scene, a, app::findView(scene, spec.view), &state);

  const Glb glb(testing::slurp(tmp.file("a.glb")));
  REQUIRE(glb.doc["animations"].size() == 1);
  const Json& anim = glb.doc["animations"][0];
  const auto nodeIndex = [&](const std::string& name) {
    for (std::size_t k = 0; k < glb.doc["nodes"].size(); ++k)
      if (glb.doc["nodes"][k]["name"] == name) return int(k);
    return -1;
  };
  const auto output = [&](int node, const std::string& path) {
    for (const Json& c : anim["channels"])
      if (c["target"]["node"] == node && c["target"]["path"] == path) return glb.floats(anim["samplers"][c["sampler"].get<std::size_t>()]["output"].get<int>());
    FAIL("no " << path << " channel for node " << node);
    throw;
  };
  const auto localPositions = [&](const Json& node) {
    const Json& prim = glb.doc["meshes"][node["mesh"].get<std::size_t>()]["primitives"][0];
    return std::make_pair(glb.floats(prim["attributes"]["POSITION"].get<int>()), prim);
  };
  // The stage: its rest mesh through the last keyframe's translation and rotation.
  const int stageNode = nodeIndex("stage");
  REQUIRE(stageNode >= 0);
  const std::vector<float> t = output(stageNode, "translation"), q = output(stageNode, "rotation");
  REQUIRE(t.size() == 3 * sweep.frames.size());
  const Eigen::Vector3d at(t[3 * last], t[3 * last + 1], t[3 * last + 2]);
  const Eigen::Quaterniond turn(q[4 * last + 3], q[4 * last], q[4 * last + 1], q[4 * last + 2]);
  const auto [stageLocal, stagePrim] = localPositions(glb.node("stage"));
  const geometry::Part& stage = part(figure, "stage");
  REQUIRE(stageLocal.size() == 3 * stage.mesh.positions.size());
  double off = 0.0;
  for (std::size_t k = 0; k < stage.mesh.positions.size(); ++k) {
    const Eigen::Vector3d p = at + turn * Eigen::Vector3d(stageLocal[3 * k], stageLocal[3 * k + 1], stageLocal[3 * k + 2]);
    off = std::max(off, (p - stage.mesh.positions[k].cast<double>()).norm());
  }
  CHECK(off < 1e-6);
  // Leg 1, bent: translation + base + the last frame's morph target.
  const Json& legNode = glb.node("leg1");
  const auto [legLocal, legPrim] = localPositions(legNode);
  REQUIRE(legPrim["targets"].size() == sweep.frames.size() - 1);
  const std::vector<float> target = glb.floats(legPrim["targets"][last - 1]["POSITION"].get<int>());
  const std::vector<float> w = output(nodeIndex("leg1"), "weights");
  CHECK(w[last * (sweep.frames.size() - 1) + (last - 1)] == 1.0f);
  const Eigen::Vector3d legAt(legNode["translation"][0].get<double>(), legNode["translation"][1].get<double>(), legNode["translation"][2].get<double>());
  const geometry::Part& leg = part(figure, "leg1");
  REQUIRE(legLocal.size() == 3 * leg.mesh.positions.size());
  off = 0.0;
  double bent = 0.0;
  for (std::size_t k = 0; k < leg.mesh.positions.size(); ++k) {
    const Eigen::Vector3d p = legAt + Eigen::Vector3d(legLocal[3 * k] + target[3 * k], legLocal[3 * k + 1] + target[3 * k + 1], legLocal[3 * k + 2] + target[3 * k + 2]);
    off = std::max(off, (p - leg.mesh.positions[k].cast<double>()).norm());
    bent = std::max(bent, Eigen::Vector3d(target[3 * k], target[3 * k + 1], target[3 * k + 2]).norm());
  }
  CHECK(off < 1e-6);
  CHECK(bent > 0.2 * 0.0254);  // the leg does bend over the sweep
}

TEST_CASE("export: bad requests are refused and write nothing", "[export][cli]") {
  testing::TempDir tmp;
  const std::string scene = testing::source("scenes/fig10-tca-robot.yaml");
  const testing::Run png = testing::factstudio("export " + scene + " -o " + tmp.file("fig.png"));
  CHECK(png.exitCode == 2);
  CHECK_THAT(png.err, Contains(".glb or .gltf"));
  const testing::Run view = testing::factstudio("export " + scene + " --view nope -o " + tmp.file("v.glb"));
  CHECK(view.exitCode == 2);
  CHECK_THAT(view.err, Contains("no view named 'nope'") && Contains("fig10-robot"));
  const testing::Run anim = testing::factstudio("export " + scene + " --animation nope -o " + tmp.file("a.glb"));
  CHECK(anim.exitCode == 2);
  CHECK_THAT(anim.err, Contains("no animation named 'nope'") && Contains("leg1-pressure-sweep"));
  const testing::Run both = testing::factstudio("export " + scene + " --view fig10-robot --animation leg1-pressure-sweep -o " + tmp.file("b.glb"));
  CHECK(both.exitCode == 2);
  for (const char* f : {"fig.png", "v.glb", "a.glb", "b.glb"}) CHECK_FALSE(fs::exists(tmp.file(f)));
}

TEST_CASE("The gallery's 3D viewer in headless Chromium: offline from file://, the paper's colours, an orbit and a switch that redraw", "[gallery][browser][gltf]") {
  testing::TempDir tmp;
  // The Fig. 10 scene without its animations (they take a while and are tested elsewhere).
  std::string text = testing::shippedScene("scenes/fig10-tca-robot.yaml");
  text = std::regex_replace(text, std::regex(R"(\nanimations:\n(  .*\n)*)"), "\n");
  text = std::regex_replace(text, std::regex(R"(\nturntables:\n(  .*\n)*)"), "\n");
  fs::create_directories(tmp.file("scenes"));
  tmp.write("scenes/robot.yaml", text);
  REQUIRE(testing::factstudio("figures --scenes " + tmp.file("scenes") + " -o " + tmp.file("out") + " --size 160x120 --spp 1 -q").exitCode == 0);
  REQUIRE(fs::exists(tmp.file("out/factstudio-viewer.js")));
  const std::string page = testing::slurp(tmp.file("out/index.html"));
  CHECK(std::regex_search(page, std::regex("class=\"viewer3d\" data-id=\"robot-fig10-robot.glb\"")));
  const testing::Run r = shell("node " + testing::source("tests/web/viewer-check.mjs") + " " + tmp.file("out/index.html") +
                                   " robot-fig10-robot.glb robot-fig11a-twists.glb", tmp);
  INFO(r.out << r.err);
  REQUIRE(r.exitCode == 0);
  const Json j = Json::parse(r.out);
  CHECK(j["errors"].empty());
  CHECK(j["requests"].size() >= 4);  // the page, its images, the viewer, the models
  for (const Json& url : j["requests"]) CHECK_THAT(url.get<std::string>(), Catch::StartsWith("file://"));
  for (const std::string view : {"fig10-robot", "fig11a-twists"}) {
    INFO(view);
    REQUIRE(j["viewers"].contains("robot-" + view + ".glb"));
    const Json& v = j["viewers"]["robot-" + view + ".glb"];
    CHECK(v["ready"] == "true");
    const Json& n = v["before"];
    CHECK(n["drawn"].get<double>() > 0.05 * n["pixels"].get<double>());  // not blank
    if (view == "fig10-robot") CHECK(n["blue"] > 200);  // constraint lines
    if (view == "fig11a-twists") {
      CHECK(n["red"] > 100);    // T1, the analytical twist axis, vermillion
      CHECK(n["purple"] > 30);  // T3, the FEA 9.3 psi axis, reddish purple and dashed (T2 lies along T1)
    }
    CHECK(v["orbitChanged"] > 0.02);
    CHECK(v["toggleChanged"] > 0.02);
    CHECK(v["families"][0] == "mechanism");
  }
}
