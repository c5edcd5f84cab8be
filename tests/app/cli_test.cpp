// End-to-end: run the factstudio binary on the shipped scenes and on bad input.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

#include "support/cli_runner.h"
#include "support/report_json.h"

using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Json = nlohmann::json;
using testing::motionNamed;

namespace {

using testing::factstudio;
using testing::Run;
using testing::source;


constexpr double kPrinted4 = 0.5e-4 + 1e-12;

// Runs `analyze` on a scene written from `text`, which must be rejected: exit 2 and
// nothing on stdout. Returns the run and the scene's path for checks of the message.
std::pair<Run, std::string> analyzeRejected(const testing::TempDir& tmp, const std::string& name, const std::string& text) {
  const std::string path = tmp.write(name + ".yaml", text);
  const Run r = factstudio("analyze " + path);
  CHECK(r.exitCode == 2);
  CHECK(r.out.empty());
  return {r, path};
}

std::string fmt(double x) {
  std::ostringstream s;
  s.precision(17);
  s << x;
  return s.str();
}

}  // namespace

TEST_CASE("factstudio analyze --json: the Fig. 10 scene reproduces Table 2's analytical columns", "[cli][paper]") {
  const Run r = factstudio("analyze --json " + source("scenes/fig10-tca-robot.yaml"));
  REQUIRE(r.exitCode == 0);
  const Json j = Json::parse(r.out);
  CHECK(j["units"]["length"] == "in");
  CHECK(j["units"]["force"] == "lbf");
  CHECK(j["freedom_space"]["dof"] == 3);
  CHECK(j["freedom_space"]["type"] == "3DOF Type 2");
  CHECK(j["freedom_space"]["basis"].size() == 3);
  CHECK(j["constraint_space"]["dimension"] == 3);
  CHECK(j["constraint_space"]["redundant"] == 0);
  CHECK(j["afs"]["dimension"] == 3);
  REQUIRE(j["afs"]["twists"].size() == 9);  // three chamber loads per TCA
  CHECK(j["afs"]["twists"][0]["constraint"] == "leg1");

  const Json& m5 = motionNamed(j, "leg1 axial force matching FEA 5 psi");
  CHECK_THAT(m5["load"]["magnitude"].get<double>(), WithinAbs(0.0010, kPrinted4));  // prints as 0.0010 lbf
  CHECK_THAT(m5["load"]["magnitude"].get<double>(), WithinAbs(0.00096, 0.5e-5));    // f ~ 0.00096 lbf
  CHECK_THAT(m5["c"][0].get<double>(), WithinAbs(-0.7862, kPrinted4));
  CHECK_THAT(m5["c"][1].get<double>(), WithinAbs(0.0, kPrinted4));
  CHECK_THAT(m5["c"][2].get<double>(), WithinAbs(2.3750, kPrinted4));
  CHECK_THAT(m5["v"][1].get<double>(), WithinAbs(-1.0, kPrinted4));
  CHECK_THAT(m5["p"].get<double>(), WithinAbs(0.0, kPrinted4));
  CHECK_THAT(m5["dtheta"].get<double>(), WithinAbs(0.0299, kPrinted4));
  CHECK_THAT(m5["at_reference"]["translation"][0].get<double>(), WithinAbs(-0.0749, kPrinted4));
  CHECK_THAT(m5["at_reference"]["translation"][2].get<double>(), WithinAbs(0.0235, kPrinted4));

  const Json& m93 = motionNamed(j, "leg1 axial force matching FEA 9.3 psi");
  CHECK_THAT(m93["load"]["magnitude"].get<double>(), WithinAbs(0.0118, kPrinted4));
  CHECK_THAT(m93["dtheta"].get<double>(), WithinAbs(0.3693, kPrinted4));
  CHECK_THAT(m93["at_reference"]["rotation"][1].get<double>(), WithinAbs(-0.3693, kPrinted4));
  CHECK_THAT(m93["at_reference"]["translation"][0].get<double>(), WithinAbs(-0.9252, kPrinted4));
  CHECK_THAT(m93["at_reference"]["translation"][2].get<double>(), WithinAbs(0.2904, kPrinted4));

  // The measured motions ride along: Table 2's FEA 5 psi column from Table 3's points.
  const Json& fea = motionNamed(j, "FEA 5 psi (Table 3)");
  CHECK_THAT(fea["c"][0].get<double>(), WithinAbs(-0.7608, kPrinted4));
  CHECK_THAT(fea["p"].get<double>(), WithinAbs(-0.0005, kPrinted4));
}

TEST_CASE("factstudio analyze: the text report states units and the paper's quantities", "[cli]") {
  const Run r = factstudio("analyze " + source("scenes/fig10-tca-robot.yaml"));
  REQUIRE(r.exitCode == 0);
  // The paper prints the 5 psi force as 0.0010 lbf, four decimals; the report keeps four
  // significant digits of a value that small, so it is not read as 0.001.
  CHECK_THAT(r.out, Contains("Units: length in, force lbf") && Contains("3DOF Type 2") && Contains("c = (-0.7862, 0.0000, 2.3750) in") &&
                        Contains("= 9.556e-04 lbf") && Contains("dtheta = 0.3693 rad"));
  CHECK(r.err.empty());
}

TEST_CASE("factstudio analyze: every shipped scene analyses, with the paper's DOF counts", "[cli][paper]") {
  const std::vector<std::tuple<std::string, int, int, std::string>> scenes{
      {"scenes/fig3-three-wires.yaml", 3, 3, "3DOF Type 2"},
      {"scenes/fig6-two-wires.yaml", 4, 2, "4DOF Type 2"},
      {"scenes/fig7-stewart-platform.yaml", 0, 6, "0DOF Type 1"},
      {"scenes/fig10-tca-robot.yaml", 3, 3, "3DOF Type 2"},
  };
  for (const auto& [path, dof, afs, type] : scenes) {
    INFO(path);
    const Run r = factstudio("analyze --json " + source(path));
    REQUIRE(r.exitCode == 0);
    const Json j = Json::parse(r.out);
    CHECK(j["freedom_space"]["dof"] == dof);
    CHECK(j["afs"]["dimension"] == afs);
    CHECK(j["freedom_space"]["type"] == type);
  }
}

TEST_CASE("factstudio loads: Eq. (16) for the AFS translation of Fig. 3 gives 1:1:1", "[cli][paper]") {
  const Run r = factstudio("loads " + source("scenes/fig3-three-wires.yaml") + " --twist \"0 0 0 0 0 1\" --json");
  REQUIRE(r.exitCode == 0);
  const Json j = Json::parse(r.out);
  CHECK(j["in_afs"] == true);
  // The scene gives coordinates to 6 decimals, so the symmetry holds to about 1e-8.
  for (int k = 0; k < 3; ++k) CHECK_THAT(j["ratio"][k].get<double>(), WithinAbs(1.0, 1e-6));
  CHECK(j["loads"][0]["unit"] == "N");
}

TEST_CASE("factstudio loads: a twist outside the AFS exits 1 and says so", "[cli]") {
  const Run r = factstudio("loads " + source("scenes/fig3-three-wires.yaml") + " --twist \"0 0 0.01 0 0 0\"");
  CHECK(r.exitCode == 1);
  CHECK_THAT(r.out, Contains("does NOT lie in the AFS"));
  CHECK_THAT(r.err, Contains("not in the scene's AFS"));
}

TEST_CASE("factstudio points-twist: Table 3's points give Table 2's FEA columns", "[cli][paper]") {
  const Run r = factstudio("points-twist --before " + source("scenes/measured/table3-0psi.csv") + " --after " +
                           source("scenes/measured/table3-9.3psi.csv") + " --plane y=0 --reference 0,0,4.88 --json");
  REQUIRE(r.exitCode == 0);
  const Json t = Json::parse(r.out)["twist"];
  CHECK_THAT(t["c"][0].get<double>(), WithinAbs(-0.4142, kPrinted4));
  CHECK_THAT(t["c"][2].get<double>(), WithinAbs(2.2220, kPrinted4));
  CHECK_THAT(t["v"][0].get<double>(), WithinAbs(-0.0034, kPrinted4));
  CHECK_THAT(t["p"].get<double>(), WithinAbs(-0.0032, kPrinted4));
  CHECK_THAT(t["dtheta"].get<double>(), WithinAbs(0.3693, kPrinted4));
  CHECK_THAT(t["at_reference"]["translation"][0].get<double>(), WithinAbs(-0.9817, kPrinted4));
  CHECK_THAT(t["at_reference"]["translation"][1].get<double>(), WithinAbs(0.0045, kPrinted4));
  CHECK_THAT(t["at_reference"]["translation"][2].get<double>(), WithinAbs(0.1530, kPrinted4));
  CHECK(Json::parse(r.out)["exact_finite_screw"]["source"] == "measured (exact finite screw)");

  const Run text = factstudio("points-twist --before " + source("scenes/measured/table3-0psi.csv") + " --after " +
                              source("scenes/measured/table3-5psi.csv") + " --plane y=0 --reference 0,0,4.88");
  REQUIRE(text.exitCode == 0);
  CHECK_THAT(text.out, Contains("c = (-0.7608, 0.0000, 2.3551) in") && Contains("-0.07553"));
}

TEST_CASE("factstudio: bad input gives a clear error with the line number and a non-zero exit", "[cli]") {
  testing::TempDir tmp;
  const std::string header = "name: bad\nmaterials:\n  m: {E: 68 GPa, G: 25 GPa}\nconstraints:\n";
  const std::vector<std::tuple<std::string, std::string, std::string>> cases{
      {"missing-field", header + "  - {name: a, from: [0, 0, 0], diameter: 1, material: m}\n", ":5:5: constraints[0].to: missing required field"},
      {"unknown-unit", header + "  - {name: a, from: [0, 0, 0], to: [0, 0, 1 furlong], diameter: 1, material: m}\n", ":5:"},
      {"zero-length", header + "  - {name: a, from: [0, 0, 1], to: [0, 0, 1], diameter: 1, material: m}\n", ":5:5: constraints[0]: constraint 'a': zero length"},
      {"non-numeric", header + "  - {name: a, from: [0, 0, 0], to: [0, 0, 1], diameter: thick, material: m}\n", ":5:"},
  };
  for (const auto& [name, text, expected] : cases) {
    INFO(name);
    const auto [r, path] = analyzeRejected(tmp, name, text);
    CHECK_THAT(r.err, Contains(path + expected));
  }
  const Run unit = factstudio("analyze " + tmp.file("unknown-unit.yaml"));
  CHECK_THAT(unit.err, Contains("unknown unit 'furlong'"));
  const Run num = factstudio("analyze " + tmp.file("non-numeric.yaml"));
  CHECK_THAT(num.err, Contains("constraints[0].diameter") && Contains("not a number"));

  const Run missing = factstudio("analyze " + tmp.file("nothing-here.yaml"));
  CHECK(missing.exitCode == 2);
  CHECK_THAT(missing.err, Contains("cannot open"));

  const Run badTwist = factstudio("loads " + source("scenes/fig3-three-wires.yaml") + " --twist \"1 2 three\"");
  CHECK(badTwist.exitCode == 2);
  CHECK_THAT(badTwist.err, Contains("not a number"));

  const Run usage = factstudio("analyze");
  CHECK(usage.exitCode == 2);

  const std::string collinear = tmp.write("line.csv", "0,0,0\n1,0,0\n2,0,0\n");
  const Run pts = factstudio("points-twist --before " + collinear + " --after " + collinear);
  CHECK(pts.exitCode == 2);
  CHECK_THAT(pts.err, Contains("collinear"));
  const std::string shortFile = tmp.write("short.csv", "0,0,0\n1,0,0\n");
  CHECK_THAT(factstudio("points-twist --before " + shortFile + " --after " + collinear).err, Contains("found 2 points"));
}

TEST_CASE("factstudio analyze: the only constraint, actuated, is reported as such", "[cli]") {
  testing::TempDir tmp;
  const std::string path = tmp.write("one.yaml",
                                     "name: one wire\nmaterials:\n  m: {E: 68 GPa, G: 25 GPa}\nconstraints:\n"
                                     "  - {name: lonely, from: [0, 0, 0], to: [0, 0, 0.05], diameter: 0.001, material: m}\n"
                                     "actuation:\n  - {name: pull, constraint: lonely, force: 1}\n");
  const Run r = factstudio("analyze " + path);
  CHECK(r.exitCode == 2);
  CHECK_THAT(r.err, Contains(path + ":7:5: actuation: 'pull'") && Contains("only constraint"));
  // Without the actuation entry the analysis runs, and says why the AFS is empty.
  const std::string quiet = tmp.write("two.yaml",
                                      "name: one wire\nmaterials:\n  m: {E: 68 GPa, G: 25 GPa}\nconstraints:\n"
                                      "  - {name: lonely, from: [0, 0, 0], to: [0, 0, 0.05], diameter: 0.001, material: m}\n");
  const Run ok = factstudio("analyze --json " + quiet);
  REQUIRE(ok.exitCode == 0);
  const Json j = Json::parse(ok.out);
  CHECK(j["afs"]["dimension"] == 0);
  CHECK_THAT(j["afs"]["issues"][0]["message"].get<std::string>(), Contains("only constraint"));
  CHECK(j["freedom_space"]["type"] == "5DOF single constraint line");
}

TEST_CASE("factstudio analyze: chamber pressures through the Fig. 10 calibration reproduce Table 2 at 5 psi", "[cli][tca][paper]") {
  const Run r = factstudio("analyze --json " + source("scenes/fig10-tca-robot.yaml"));
  REQUIRE(r.exitCode == 0);
  const Json j = Json::parse(r.out);
  CHECK(j["afs"]["twists"].size() == 9);  // three chamber loads per TCA (the j subscript)
  const Json& m = motionNamed(j, "leg1 at 5 psi");
  CHECK(m["load"]["unit"] == "psi");
  CHECK_THAT(m["dtheta"].get<double>(), WithinAbs(0.0299, kPrinted4));
  CHECK_THAT(m["c"][0].get<double>(), WithinAbs(-0.7862, kPrinted4));
  CHECK_THAT(m["at_reference"]["translation"][0].get<double>(), WithinAbs(-0.0749, kPrinted4));
  CHECK_THAT(m["at_reference"]["translation"][2].get<double>(), WithinAbs(0.0235, kPrinted4));
  // One chamber alone gives a third of the force plus bending: a smaller rotation.
  const Json& one = motionNamed(j, "leg1 chamber 1 at 5 psi");
  CHECK(one["dtheta"].get<double>() < m["dtheta"].get<double>());
}

TEST_CASE("factstudio: bad pressures and calibrations are clear errors with line numbers", "[cli][tca]") {
  testing::TempDir tmp;
  const std::string head =
      "name: t\nunits: {length: in, force: lbf}\nmaterials: {s: {E: 316 kPa, G: 117.55 kPa}}\ncalibrations:\n  cal:\n    points:\n"
      "      - {pressure: 0 psi, force: 0}\n      - {pressure: 10 psi, force: 0.01}\n";
  const std::string legs =
      "constraints:\n"
      "  - {name: a, kind: tca, from: [1, 0, 0], to: [1, 0, 4], diameter: 0.5, material: s, chambers: {offset: 0.12}, calibration: cal}\n"
      "  - {name: b, kind: tca, from: [-1, 0, 0], to: [-1, 0, 4], diameter: 0.5, material: s}\n";
  const std::vector<std::tuple<std::string, std::string, std::string>> cases{
      {"negative", head + legs + "actuation:\n  - {name: x, constraint: a, pressures: [-1 psi, 0, 0]}\n", ":13:"},
      {"non-numeric", head + legs + "actuation:\n  - {name: x, constraint: a, pressures: [lots, 0, 0]}\n", ":13:"},
      {"outside", head + legs + "actuation:\n  - {name: x, constraint: a, pressures: [12 psi, 0, 0]}\n", "outside the calibration"},
      {"not-monotonic", "name: t\nunits: {length: in, force: lbf}\nmaterials: {s: {E: 316 kPa, G: 117.55 kPa}}\ncalibrations:\n  cal:\n    points:\n"
                        "      - {pressure: 0 psi, force: 0}\n      - {pressure: 5 psi, force: 0.02}\n      - {pressure: 10 psi, force: 0.01}\n" +
                            legs + "actuation:\n  - {name: x, constraint: a, pressures: [5 psi, 5 psi, 5 psi]}\n",
       "not monotonic"},
  };
  for (const auto& [name, text, expected] : cases) {
    INFO(name);
    const auto [r, path] = analyzeRejected(tmp, name, text);
    CHECK_THAT(r.err, Contains(path) && Contains(expected));
  }
}

TEST_CASE("factstudio loads --pressures: chamber pressures for a wanted twist, or out of reach", "[cli][tca]") {
  const Run a = factstudio("analyze --json " + source("scenes/fig10-tca-robot.yaml"));
  REQUIRE(a.exitCode == 0);
  const Json report = Json::parse(a.out);
  const Json& m = motionNamed(report, "leg1 at 5 psi");
  std::string twist;
  for (const Json& x : m["twist"]) twist += fmt(x.get<double>()) + " ";
  const Run r = factstudio("loads " + source("scenes/fig10-tca-robot.yaml") + " --pressures --json --twist \"" + twist + "\"");
  REQUIRE(r.exitCode == 0);
  const Json j = Json::parse(r.out);
  CHECK(j["reachable"] == true);
  CHECK(j["pressure_unit"] == "psi");
  for (int k = 0; k < 3; ++k) CHECK_THAT(j["loads"][k]["pressure"].get<double>(), WithinAbs(5.0, 0.2));  // leg 1's chambers near 5 psi
  for (const Json& l : j["loads"]) CHECK(l["pressure"].get<double>() >= 0.0);
  CHECK(j["relative_residual"].get<double>() < 1e-6);

  const Run down = factstudio("loads " + source("scenes/fig10-tca-robot.yaml") + " --pressures --twist \"0 0 0 0 0 -0.01\"");
  CHECK(down.exitCode == 1);
  CHECK_THAT(down.out, Contains("OUT OF REACH"));
  const Run none = factstudio("loads " + source("scenes/fig3-three-wires.yaml") + " --pressures --twist \"0 0 0 0 0 1\"");
  CHECK(none.exitCode == 2);
  CHECK_THAT(none.err, Contains("no TCA has chambers"));
}

TEST_CASE("Fig. 9 hexapod: from its operating point each of the six motions is driven by pressures within the calibration", "[cli][tca][paper]") {
  const Run r = factstudio("analyze --json " + source("scenes/fig9-tca-hexapod.yaml"));
  REQUIRE(r.exitCode == 0);
  const Json j = Json::parse(r.out);
  CHECK(j["freedom_space"]["dof"] == 0);
  CHECK(j["afs"]["dimension"] == 6);
  int motions = 0;
  for (const Json& m : j["motions"]) {
    if (!m.contains("load") || !m["load"].contains("chambers")) continue;
    ++motions;
    INFO(m["name"].get<std::string>());
    for (const Json& ch : m["load"]["chambers"]) {
      CHECK(ch["pressure"].get<double>() >= 0.0);
      CHECK(ch["pressure"].get<double>() <= 9.3);
    }
    CHECK(m["load"]["operating_pressure"].get<double>() == Approx(7.0));
    CHECK(m["load"]["reachable"].get<bool>());
    CHECK(m["load"]["relative_residual"].get<double>() < 1e-6);
    for (int k = 0; k < 6; ++k) CHECK_THAT(m["twist"][k].get<double>(), WithinAbs(m["load"]["desired"][k].get<double>(), 1e-6 * 0.005 * 10));
  }
  CHECK(motions == 6);
  const Run text = factstudio("analyze " + source("scenes/fig9-tca-hexapod.yaml"));
  CHECK_THAT(text.out, Contains("from the operating point: every chamber at 7 psi") && Contains("reachable (relative residual"));
  CHECK_THAT(text.out, !Contains("OUT OF REACH"));
}

TEST_CASE("Commands load only what they use: OSMesa to rasterize, Embree to ray-trace, assimp to import", "[cli][start]") {
  // The dynamic loader's own log: which libraries each command initialises.
  testing::TempDir tmp;
  const auto loads = [&](const std::string& args) {
    const std::string log = tmp.file("ld.log");
    const std::string cmd = "LD_DEBUG=libs LD_DEBUG_OUTPUT=" + log + " " + std::string(FACTSTUDIO_BIN) + " " + args + " >/dev/null 2>&1";
    REQUIRE(std::system(cmd.c_str()) == 0);
    std::string all;
    for (const auto& e : std::filesystem::directory_iterator(tmp.file("")))
      if (e.path().filename().string().rfind("ld.log", 0) == 0) {
        all += testing::slurp(e.path().string());
        std::filesystem::remove(e.path());
      }
    return all;
  };
  const std::string scene = source("scenes/fig3-three-wires.yaml");
  // (Catch's composed matchers hold references to their parts: built afresh for each check.)
  for (const std::string& args : {"analyze " + scene, "loads " + scene + " --twist '0 0 0 0 0 1'", std::string("--version")}) {
    INFO(args);
    CHECK_THAT(loads(args), !Contains("libOSMesa") && !Contains("libLLVM") && !Contains("libembree3") && !Contains("libtbb") && !Contains("libassimp"));
  }
  CHECK_THAT(loads("render " + scene + " --renderer raster --size 32x24 -q -o " + tmp.file("r.png")), Contains("libOSMesa") && !Contains("libembree3"));
  CHECK_THAT(loads("render " + scene + " --size 32x24 --spp 1 -q -o " + tmp.file("t.png")), Contains("libembree3") && !Contains("libOSMesa"));
}

TEST_CASE("A module that cannot be found is an error naming it and where it was looked for", "[cli][start]") {
  testing::TempDir tmp;
  const Run r = factstudio("render " + source("scenes/fig3-three-wires.yaml") + " --size 32x24 -q -o " + tmp.file("r.png"), "FACTSTUDIO_MODULE_DIR=" + tmp.file("none"));
  CHECK(r.exitCode == 2);
  CHECK_THAT(r.err, Contains("libfactstudio_assimp.so") && Contains(tmp.file("none")));  // its meshes are read first
  CHECK_FALSE(std::filesystem::exists(tmp.file("r.png")));
}

TEST_CASE("render --noise: the adaptive threshold from the command line, checked", "[cli][render]") {
  testing::TempDir tmp;
  const std::string scene = source("scenes/fig3-three-wires.yaml");
  const Run bad = factstudio("render " + scene + " --size 32x24 --noise -0.5 -q -o " + tmp.file("bad.png"));
  CHECK(bad.exitCode == 2);
  CHECK_THAT(bad.err, Contains("noise threshold"));
  CHECK_FALSE(std::filesystem::exists(tmp.file("bad.png")));
  // 0 (every pixel every sample) and a loose threshold are different pictures of the same view.
  REQUIRE(factstudio("render " + scene + " --size 64x48 --noise 0 -q -o " + tmp.file("every.png")).exitCode == 0);
  REQUIRE(factstudio("render " + scene + " --size 64x48 --noise 0.2 -q -o " + tmp.file("loose.png")).exitCode == 0);
  CHECK(testing::slurp(tmp.file("every.png")) != testing::slurp(tmp.file("loose.png")));
}
