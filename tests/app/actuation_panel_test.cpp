// The Actuation panel of the gallery's 3D views in headless Chromium
// (tests/web/actuation-check.mjs), from file:// with no network: its readouts and the drawn stage
// are what `factstudio analyze --model large` reports for the same pressures; past a limit point it
// keeps the last equilibrium and recovers; a slider move redraws where the robot is and leaves the
// key; a page without the WebAssembly solver says so and keeps its 3D view; the panel fits a phone.

#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>

#include "support/arch_scene.h"
#include "support/cli_runner.h"
#include "support/temp_dir.h"

using Json = nlohmann::json;
using testing::factstudio;
using testing::Run;
namespace fs = std::filesystem;

namespace {

Run shell(const std::string& cmd, const testing::TempDir& tmp) {
  const int status = std::system((cmd + " >" + tmp.file("shell.out") + " 2>" + tmp.file("shell.err") + " </dev/null").c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, testing::slurp(tmp.file("shell.out")), testing::slurp(tmp.file("shell.err"))};
}

const char* const kArch = testing::kShallowArch;

// Fig. 10 (no animations), the hexapod (its first view) and the arch, drawn once for every case.
struct Gallery {
  testing::TempDir tmp;
  std::string page;
  explicit Gallery(bool all = true) {
    std::string fig10 = testing::shippedScene("scenes/fig10-tca-robot.yaml");
    fig10 = std::regex_replace(fig10, std::regex(R"(\nanimations:\n(  .*\n)*)"), "\n");
    fig10 = std::regex_replace(fig10, std::regex(R"(\nturntables:\n(  .*\n)*)"), "\n");
    fs::create_directories(tmp.file("scenes"));
    tmp.write("scenes/robot.yaml", fig10);
    if (all) {
      std::string hexapod = testing::shippedScene("scenes/fig9-tca-hexapod.yaml");
      hexapod = std::regex_replace(hexapod, std::regex(R"(\nanimations:\n(  .*\n)*)"), "\n");
      hexapod = std::regex_replace(hexapod, std::regex(R"(\nturntables:\n(  .*\n)*)"), "\n");
      tmp.write("scenes/hexapod.yaml", hexapod);
      tmp.write("scenes/arch.yaml", kArch);
    }
    const Run r = factstudio("figures --scenes " + tmp.file("scenes") + " -o " + tmp.file("out") + " --size 160x120 --spp 1 -q");
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    page = tmp.file("out/index.html");
  }
  // The first 3D view of the scene `stem`.
  std::string viewOf(const std::string& stem) const {
    std::smatch m;
    const std::string html = testing::slurp(page);
    REQUIRE(std::regex_search(html, m, std::regex("data-id=\"(" + stem + "-[^\"]+\\.glb)\"")));
    return m[1].str();
  }
  Json drive(const std::string& model, const Json& plan, int width = 1200) const {
    const std::string file = tmp.file("plan.json");
    std::ofstream(file) << plan.dump();
    const Run r = shell("node " + testing::source("tests/web/actuation-check.mjs") + " " + page + " " + model + " " + file + " " + std::to_string(width), tmp);
    INFO(r.out << r.err);
    REQUIRE(r.exitCode == 0);
    const Json j = Json::parse(r.out);
    CHECK(j["errors"].empty());
    for (const Json& url : j["requests"]) CHECK_THAT(url.get<std::string>(), Catch::StartsWith("file://"));  // offline
    return j;
  }
};

const Json& motionNamed(const Json& report, const std::string& name) {
  for (const Json& m : report["motions"])
    if (m["name"] == name) return m;
  FAIL("no motion " << name);
  return report;
}

double largest(const Json& v) {
  double s = 0.0;
  for (const Json& x : v) s = std::max(s, std::abs(x.get<double>()));
  return s;
}

// The page's dtheta, v, c and X'Y'Z' translation against analyze's three-point motion, to 1e-9 of
// each quantity's size; and the drawn stage against analyze's pose (metres against inches).
void checkAgainstAnalyze(const Json& step, const Json& large, double metresPerLength) {
  INFO(step.dump());
  const Json& r = step["readouts"];
  const Json& t = large["three_point"];
  CHECK(r["dtheta"].get<double>() == Approx(t["dtheta"].get<double>()).epsilon(1e-9));
  for (std::size_t k = 0; k < 3; ++k) {
    CHECK(std::abs(r["v"][k].get<double>() - t["v"][k].get<double>()) <= 1e-9 * largest(t["v"]));
    CHECK(std::abs(r["c"][k].get<double>() - t["c"][k].get<double>()) <= 1e-9 * largest(t["c"]));
    CHECK(std::abs(r["translation"][k].get<double>() - t["at_reference"]["translation"][k].get<double>()) <= 1e-9 * largest(t["at_reference"]["translation"]));
  }
  // The stage node: rotation (three.js column-major 4x4) and translation.
  const Json& pose = step["pose"];
  Eigen::Vector3d rv(large["pose"]["rotation_vector"][0].get<double>(), large["pose"]["rotation_vector"][1].get<double>(),
                     large["pose"]["rotation_vector"][2].get<double>());
  const Eigen::Matrix3d R = Eigen::AngleAxisd(rv.norm(), rv.normalized()).toRotationMatrix();
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) CHECK(std::abs(pose["rotation"][4 * b + a].get<double>() - R(a, b)) <= 1e-9);
  for (std::size_t k = 0; k < 3; ++k)
    CHECK(std::abs(pose["translation"][k].get<double>() / metresPerLength - large["pose"]["translation"][k].get<double>()) <=
          1e-9 * largest(large["pose"]["translation"]));
}

}  // namespace

TEST_CASE(
    "Actuation panel: sliders solve in the page to what analyze --model "
    "large reports, and the view follows",
    "[gallery][browser][live]") {
  if (!FACT_LIVE_MODULE_BUILT) {
    WARN(
        "FACT Studio was built without Emscripten: only the page without its "
        "solver is tested");
    return;
  }
  const Gallery g;
  SECTION(
      "Fig. 10, leg 1 at 5 and 9.3 psi; the pixels that change are where "
      "the robot is, none in the key") {
    const Run a = factstudio("analyze " + testing::source("scenes/fig10-tca-robot.yaml") + " --model large --json");
    REQUIRE(a.exitCode == 0);
    const Json report = Json::parse(a.out);
    const Json j =
        g.drive(g.viewOf("robot"), Json::array({Json{{"model", "large"}}, Json{{"set", {{"leg1", 5}}}}, Json{{"set", {{"leg1", 9.3}}}, {"copy", true}}}));
    CHECK(j["initial"] == "converged");
    CHECK(j["sliders"].size() == 12);  // per leg: all chambers, then each
    REQUIRE(j["steps"].size() == 3);
    for (const Json& s : j["steps"]) CHECK(s["state"] == "converged");
    CHECK(j["steps"][0]["readouts"]["dtheta"].get<double>() == 0.0);
    checkAgainstAnalyze(j["steps"][1], motionNamed(report, "leg1 at 5 psi")["large"], 0.0254);
    checkAgainstAnalyze(j["steps"][2], motionNamed(report, "leg1 at 9.3 psi")["large"], 0.0254);
    CHECK_THAT(j["sceneEntry"].get<std::string>(), Catch::Contains("{name: \"leg1 live\", constraint: \"leg1\", "
                                                                   "pressures: [9.3 psi, 9.3 psi, 9.3 psi]}"));
    // Screenshots before and after: thousands of pixels changed, all inside the boxes where the
    // stage, the legs and the screw axis are drawn before and after; the key is the same.
    const Json& c = j["canvas"];
    CHECK(c["changed"].get<int>() > 2000);
    const Json &before = j["steps"][0]["moving"], &after = j["steps"][2]["moving"];
    for (int k : {0, 1}) CHECK(c["box"][k].get<double>() >= std::min(before[k].get<double>(), after[k].get<double>()) - 2);
    for (int k : {2, 3}) CHECK(c["box"][k].get<double>() <= std::max(before[k].get<double>(), after[k].get<double>()) + 2);
    CHECK(j["keyUnchanged"].get<bool>());
  }
  SECTION("the hexapod off its operating point, one leg's chambers apart") {
    const Run a = factstudio("analyze " + testing::source("scenes/fig9-tca-hexapod.yaml") +
                             " --model large --json --set 'actuation[0]={name: rotation about x, "
                             "constraint: leg1, pressures: [8 psi, 6 psi, 7.5 psi]}'");
    REQUIRE(a.exitCode == 0);
    const Json report = Json::parse(a.out);
    const Json j = g.drive(g.viewOf("hexapod"),
                           Json::array({Json{{"model", "large"}}, Json{{"set", {{"leg1.chamber1", 8}, {"leg1.chamber2", 6}, {"leg1.chamber3", 7.5}}}}}));
    CHECK(j["sliders"].size() == 24);
    REQUIRE(j["steps"].size() == 2);
    CHECK(j["steps"][1]["state"] == "converged");
    checkAgainstAnalyze(j["steps"][1], report["motions"][0]["large"], 0.0254);
  }
  SECTION(
      "through a limit point and back: the last equilibrium is kept, then "
      "it recovers") {
    const Json j = g.drive(
        g.viewOf("arch"), Json::array({Json{{"model", "large"}, {"set", {{"pusher", 10}}}}, Json{{"set", {{"pusher", 30}}}}, Json{{"set", {{"pusher", 10}}}}}));
    REQUIRE(j["steps"].size() == 3);
    CHECK(j["steps"][0]["state"] == "converged");
    CHECK(j["steps"][1]["state"] == "limit");
    CHECK_THAT(j["steps"][1]["status"].get<std::string>(), Catch::Contains("limit point") && Catch::Contains("last equilibrium"));
    CHECK(j["steps"][1]["pose"] == j["steps"][0]["pose"]);
    CHECK(j["steps"][2]["state"] == "converged");
    CHECK(j["steps"][2]["readouts"]["dtheta"].get<double>() == Approx(j["steps"][0]["readouts"]["dtheta"].get<double>()).margin(1e-12));
  }
  SECTION("on a 390-pixel phone the panel fits the page's width") {
    const Json j = g.drive(g.viewOf("robot"), Json::array({Json{{"set", {{"leg2", 4}}}}}), 390);
    CHECK(j["documentWidth"].get<int>() <= 390);
    CHECK(j["panelWidth"].get<double>() <= 390);
  }
}

TEST_CASE(
    "Actuation panel: a page whose solver is missing says so and keeps "
    "its 3D view",
    "[gallery][browser][live]") {
  const Gallery g(false);
  fs::remove(g.tmp.file("out/factstudio-live.js"));
  const std::string file = g.tmp.file("plan.json");
  std::ofstream(file) << "[]";
  const Run r = shell("node " + testing::source("tests/web/actuation-check.mjs") + " " + g.page + " " + g.viewOf("robot") + " " + file, g.tmp);
  INFO(r.out << r.err);
  REQUIRE(r.exitCode == 0);
  const Json j = Json::parse(r.out);
  CHECK(j["initial"] == "unavailable");
  CHECK_THAT(j["status"].get<std::string>(), Catch::Contains("not beside this page") && Catch::Contains("The 3D view works without it"));
  CHECK(j["viewReady"] == "true");
  // The script that failed to load is the only error the page shows.
  for (const Json& e : j["errors"]) CHECK_THAT(e.get<std::string>(), Catch::Contains("ERR_FILE_NOT_FOUND"));
}
