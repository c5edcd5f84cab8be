// Studies: scene paths with wildcards, sweeps, tolerance analysis, fits, and their shards.
// Expected values come from elsewhere: the scene evaluated with the same values edited into
// the file, the first-order propagation of variance against its Monte Carlo estimate, and
// parameters a fit must recover from synthetic measurements made with known ones.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include "app/studies/fit.h"
#include "app/model/motions.h"
#include "app/scene/scene_expand.h"
#include "app/scene/scene_paths.h"
#include "app/studies/shards.h"
#include "app/studies/study.h"
#include "app/studies/sweep.h"
#include "app/studies/tolerance.h"
#include "app/scene/units.h"
#include "fact/rigid_transform.h"
#include "support/cli_runner.h"
#include "support/temp_dir.h"

namespace {

using app::Json;

const std::string kFig3 = "scenes/fig3-three-wires.yaml";
const std::string kFig10 = "scenes/fig10-tca-robot.yaml";

app::ModelOverride linear() { return app::ModelOverride{"linear", "", 0, ""}; }

}  // namespace

TEST_CASE("scene paths: [*] and * name every entry and key, in file order", "[study]") {
  // Paths name the literal scene (the three legs the pattern makes), as `expand` prints it.
  const YAML::Node tree = app::literalScene(app::sceneTree(testing::slurp(testing::source(kFig10)), "fig10.yaml"), "fig10.yaml", {}).tree;
  const auto froms = app::expandScenePath(tree, "constraints[*].from", "fig10.yaml");
  REQUIRE(froms == std::vector<std::string>{"constraints[0].from", "constraints[1].from", "constraints[2].from"});
  const auto numbers = app::sceneNumbers(tree, "constraints[*].from", "fig10.yaml");
  REQUIRE(numbers.size() == 9);
  CHECK(numbers[4].path == "constraints[1].from[1]");
  CHECK(numbers[4].value == Approx(1.5574 * std::sqrt(3.0) / 2).epsilon(1e-15));  // R sin 120 deg
  CHECK(numbers[4].unit == "in");
  const auto moduli = app::sceneNumbers(tree, "materials.*.E", "fig10.yaml");
  REQUIRE(moduli.size() == 1);
  CHECK(moduli[0].path == "materials.silicone.E");
  CHECK(moduli[0].value == 316.0);
  CHECK(moduli[0].unit == "kPa");
  // Keys a study needs that the file leaves to their defaults are written in first.
  const auto cal = app::studyDefaults(tree, "calibration", "fig10.yaml");
  REQUIRE(cal.size() == 1);
  CHECK(cal[0].path == "calibrations.fea.scale");
  CHECK(cal[0].value == "1");
  const auto chambers = app::studyDefaults(tree, "constraints[*].chambers.force_scale", "fig10.yaml");
  REQUIRE(chambers.size() == 3);
  CHECK(chambers[2].path == "constraints[2].chambers.force_scale");
  CHECK(chambers[2].value == "[1, 1, 1]");
  CHECK(app::studyDefaults(tree, "constraints[*].diameter", "fig10.yaml").empty());
  const app::Study study(testing::source(kFig10), {}, linear(), {"calibration", "constraints[*].chambers.force_scale"});
  const auto numbers2 = study.numbers("constraints[*].chambers.force_scale");
  REQUIRE(numbers2.size() == 9);
  CHECK(numbers2[8].path == "constraints[2].chambers.force_scale[2]");
  CHECK(numbers2[8].value == 1.0);
  CHECK(study.numbers("calibration").at(0).value == 1.0);

  CHECK_THROWS_WITH(app::sceneNumbers(tree, "constraints[*].diamter", "fig10.yaml"), Catch::Contains("fig10.yaml has no constraints[0].diamter"));
  CHECK_THROWS_WITH(app::sceneNumbers(tree, "constraints[*].name", "fig10.yaml"), Catch::Contains("constraints[0].name in fig10.yaml is not a number"));
  CHECK_THROWS_WITH(app::sceneNumbers(tree, "constraints[7].from", "fig10.yaml"), Catch::Contains("has 3 entries, so [7] is not one of them"));
  CHECK_THROWS_WITH(app::sceneNumbers(tree, "materials.*.nu", "fig10.yaml"), Catch::Contains("has no materials.silicone.nu"));
}

TEST_CASE("scene paths: a wildcard --set changes every leg as an edited file does", "[study]") {
  testing::TempDir tmp;
  const std::string scene = tmp.write("fig3.yaml", testing::shippedScene(kFig3));
  std::string text = testing::shippedScene(kFig3);
  for (std::size_t at = text.find("diameter: 1,"); at != std::string::npos; at = text.find("diameter: 1,", at + 1)) text.replace(at, 12, "diameter: 1.5,");
  const std::string file = tmp.write("fig3-edited.yaml", text);
  const app::Scene set = app::loadScene(scene, {app::parseSceneOverride("constraints[*].diameter=1.5")});
  const app::Scene own = app::loadScene(file);
  const fact::Analysis a = fact::analyze(set.mechanism), b = fact::analyze(own.mechanism);
  CHECK(a.stiffness.matrix() == b.stiffness.matrix());
  CHECK(a.stiffness.matrix() != fact::analyze(app::loadScene(scene).mechanism).stiffness.matrix());
}

TEST_CASE("chambers: a chamber's force scale s at pressure p is the chamber at s p, on a linear calibration", "[study]") {
  // With force proportional to pressure, scaling chamber 1's force by 0.8 must move the
  // stage exactly as 0.8 of the pressure in chamber 1 does, by both models.
  const std::vector<app::SceneOverride> linearCalibration{
      {"calibrations.fea.points", "[{pressure: 0 psi, force: 0}, {pressure: 10 psi, force: 0.02 lbf, blocked_force: 0.9 lbf}]"}};
  for (const char* model : {"linear", "large"}) {
    INFO(model);
    auto scaled = linearCalibration;
    scaled.push_back({"constraints[0].chambers.force_scale", "[0.8, 1, 1]"});
    auto lowered = linearCalibration;
    lowered.push_back({"actuation[3].pressures", "[4 psi, 5 psi, 5 psi]"});
    const app::Study a(testing::source(kFig10), scaled, app::ModelOverride{model, "", 0, ""});
    const app::Study b(testing::source(kFig10), lowered, app::ModelOverride{model, "", 0, ""});
    const app::DesignOutcome da = a.evaluate({}), db = b.evaluate({});
    REQUIRE(da.error.empty());
    REQUIRE(db.error.empty());
    const fact::Twist ta = da.find("leg1 at 5 psi")->screw, tb = db.find("leg1 at 5 psi")->screw;
    CHECK(ta.angular().norm() > 1e-3);
    CHECK((ta.vector() - tb.vector()).norm() <= 1e-9 * ta.vector().norm());
    // And it is not the unscaled motion.
    const app::Study c(testing::source(kFig10), linearCalibration, app::ModelOverride{model, "", 0, ""});
    CHECK((c.evaluate({}).find("leg1 at 5 psi")->screw.vector() - ta.vector()).norm() > 1e-3 * ta.vector().norm());
  }
}

TEST_CASE("sweep: a grid's rows are the designs edited into the file, first factor slowest", "[study]") {
  testing::TempDir tmp;
  const std::string scene = tmp.write("fig3.yaml", testing::shippedScene(kFig3));
  const app::Study study(scene, {}, linear());
  app::SweepOptions o;
  o.factors = {app::parseSweepFactor("constraints[*].diameter=0.8:1.2:3", false), app::parseSweepFactor("constraints[0].from[0]=20 mm:30 mm:2", false)};
  o.quiet = true;
  const app::Sweep sweep(study, o);
  REQUIRE(sweep.size() == 6);
  const auto d = sweep.design(3);  // second diameter, second position
  CHECK(d[0].value == "1");
  CHECK(d[1].value == "30 mm");
  CHECK(o.factors[0].at(0) == 0.8);
  CHECK(o.factors[0].at(2) == 1.2);

  // Design 3's row against the same design written into a file and analysed.
  std::string text = testing::literalScene(kFig3);
  text.replace(text.find("from: [25 mm, 0, 0]"), 19, "from: [30 mm, 0, 0]");
  const app::Scene own = app::loadScene(tmp.write("design3.yaml", text));
  const fact::Analysis a = fact::analyze(own.mechanism);
  const app::SceneMotions sm = app::computeMotions(own, a, own.model);
  const fact::Twist t = sm.motions.front().twist;
  const std::string rows = sweep.rows(3, 4);
  const std::string expected = app::exactText(fact::decompose(t, a.lengthScale, 1e-12).magnitude);
  CHECK(rows.find("," + expected + ",") != std::string::npos);
  CHECK(rows.rfind("3,1,30,,3," + a.pfsType.name + "," + a.afsType.name + ",", 0) == 0);
}

TEST_CASE("sweep: --figures draws each design and a gallery of them", "[study]") {
  testing::TempDir tmp;
  const std::string scene = tmp.write("fig3.yaml", testing::shippedScene(kFig3));
  const testing::Run r = testing::factstudio("sweep " + scene + " --set 'constraints[0].from[0]=15:35:3' -q -o " + tmp.file("rows.csv") + " --figures " +
                                             tmp.file("figs") + " --view fig5a-wire1 --size 96x72");
  REQUIRE(r.exitCode == 0);
  for (int i = 0; i < 3; ++i) CHECK(std::filesystem::file_size(tmp.file("figs/design-00000" + std::to_string(i) + ".png")) > 500);
  const std::string page = testing::slurp(tmp.file("figs/index.html"));
  CHECK_THAT(page, Catch::Contains("design-000002.png") && Catch::Contains("constraints[0].from[0] = 35"));
  CHECK(testing::slurp(tmp.file("rows.csv")).find("\n2,35,") != std::string::npos);
}

TEST_CASE("sweep: bad ranges are refused with the reason", "[study]") {
  CHECK_THROWS_WITH(app::parseSweepFactor("constraints[0].diameter=0.4:0.6:0", false), Catch::Contains("n must be at least 1"));
  CHECK_THROWS_WITH(app::parseSweepFactor("constraints[0].diameter=0.4:0.6:2.5", false), Catch::Contains("is not a whole number"));
  CHECK_THROWS_WITH(app::parseSweepFactor("constraints[0].diameter=0.4:0.6", false), Catch::Contains("expected a range a:b:n"));
  CHECK_THROWS_WITH(app::parseSweepFactor("constraints[0].diameter=0.4 in:15 mm:3", false), Catch::Contains("same unit"));
  CHECK_THROWS_WITH(app::parseSweepFactor("constraints[0].diameter=0.4:0.6:3", true), Catch::Contains("no :n"));
  CHECK_THROWS_WITH(app::parseSweepFactor("constraints[0].diameter=x:0.6:3", false), Catch::Contains("\"x\" is not a number"));
  CHECK_THROWS_WITH(app::parseShard("4/3"), Catch::Contains("K must be from 1 to N = 3, not 4"));
  CHECK_THROWS_WITH(app::parseShard("0/3"), Catch::Contains("K must be from 1 to N"));
  CHECK_THROWS_WITH(app::parseShard("2"), Catch::Contains("expected K/N"));
}

TEST_CASE("tolerance: with zero tolerances every sample is the nominal design", "[study]") {
  const app::Study study(testing::source(kFig10), {}, linear());
  app::ToleranceOptions o;
  o.specs = {app::parseTolerance("constraints[*].from=±0 in"), app::parseTolerance("materials.*.E=±0%"), app::parseTolerance("constraints[*].diameter=+-0")};
  o.samples = 20;
  o.quiet = true;
  const app::ToleranceStudy t(study, o);
  const Json report = app::toleranceReport(t.runDescription(), t.sampleLines(0, o.samples));
  CHECK(report["failed_samples"] == 0);
  for (const Json& m : report["motions"])
    for (const Json& q : m["quantities"]) {
      if (!q["nominal"].is_number()) continue;
      INFO(m["name"] << " " << q["name"]);
      CHECK(q["mean"].get<double>() == q["nominal"].get<double>());
      CHECK(q["q05"] == q["nominal"]);
      CHECK(q["q95"] == q["nominal"]);
      CHECK(q["sd"].get<double>() == 0.0);
      CHECK(q["predicted_sd"].get<double>() == 0.0);
    }
}

namespace {
// Monte Carlo standard deviations of c against the first-order prediction, within 10 %.
void checkFirstOrder(const Json& report) {
  int compared = 0;
  for (const Json& m : report["motions"])
    for (std::size_t k = 0; k < 3; ++k) {
      const Json& q = m["quantities"][k];
      if (!q["predicted_sd"].is_number() || !(q["predicted_sd"].get<double>() > 1e-9)) continue;  // c_y on the report plane y = 0 does not move
      INFO(m["name"] << " " << q["name"] << ": Monte Carlo " << q["sd"] << ", first order " << q["predicted_sd"]);
      CHECK(q["sd"].get<double>() == Approx(q["predicted_sd"].get<double>()).epsilon(0.10));
      ++compared;
    }
  CHECK(compared >= 2);
}
}  // namespace

TEST_CASE("tolerance: for small tolerances the spread of c is the first-order one (Fig. 10, 1000 samples)", "[study]") {
  const app::Study study(testing::source(kFig10), {}, linear());
  app::ToleranceOptions o;
  o.specs = {app::parseTolerance("constraints[*].from=±0.005 in"), app::parseTolerance("constraints[*].diameter=±0.5%"), app::parseTolerance("materials.*.E=±1%")};
  o.samples = 1000;
  o.seed = 7;
  o.quiet = true;
  const app::ToleranceStudy t(study, o);
  REQUIRE(t.parameters().size() == 13);
  const Json report = app::toleranceReport(t.runDescription(), t.sampleLines(0, o.samples));
  checkFirstOrder(report);
  // Leg positions move the axis; a modulus that scales every leg alike cannot.
  const Json& ranking = report["motions"][0]["ranking"];
  CHECK(ranking.front()["parameter"].get<std::string>().find(".from[") != std::string::npos);
  for (const Json& r : ranking)
    if (r["parameter"] == "materials.silicone.E") CHECK(r["share_of_c_variance"].get<double>() < 1e-9);
}

TEST_CASE("tolerance: first order agrees with Monte Carlo over random three-wire robots", "[study][property]") {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> angle(0.0, 6.283185307179586), radius(15.0, 35.0), shift(-40.0, 40.0);
  for (int trial = 0; trial < 4; ++trial) {
    // Three vertical wires at random places, the whole robot away from the origin, so that
    // no symmetry hides a wrong point.
    std::vector<app::SceneOverride> fixed;
    const double ox = shift(rng), oy = shift(rng);
    double a0 = angle(rng);
    for (int i = 0; i < 3; ++i) {
      a0 += 1.2 + 0.8 * angle(rng) / 6.283185307179586;
      const double r = radius(rng), x = ox + r * std::cos(a0), y = oy + r * std::sin(a0);
      fixed.push_back({"constraints[" + std::to_string(i) + "].from", "[" + app::exactText(x) + ", " + app::exactText(y) + ", 0]"});
      fixed.push_back({"constraints[" + std::to_string(i) + "].to", "[" + app::exactText(x) + ", " + app::exactText(y) + ", 50]"});
    }
    fixed.push_back({"stage.reference_point", "[" + app::exactText(ox) + ", " + app::exactText(oy) + ", 50]"});
    testing::TempDir tmp;
    const app::Study study(tmp.write("fig3.yaml", testing::shippedScene(kFig3)), fixed, linear());
    app::ToleranceOptions o;
    o.specs = {app::parseTolerance("constraints[*].from=±0.05 mm"), app::parseTolerance("constraints[*].to=±0.05 mm")};
    o.samples = 1000;
    o.seed = static_cast<std::uint64_t>(trial + 1);
    o.quiet = true;
    const app::ToleranceStudy t(study, o);
    INFO("trial " << trial);
    checkFirstOrder(app::toleranceReport(t.runDescription(), t.sampleLines(0, o.samples)));
  }
}

TEST_CASE("tolerance: the same seed gives the same bytes, on any number of threads", "[study]") {
  const app::Study study(testing::source(kFig10), {}, linear());
  app::ToleranceOptions o;
  o.specs = {app::parseTolerance("constraints[*].from=±0.02 in")};
  o.samples = 60;
  o.quiet = true;
  o.threads = 1;
  const app::ToleranceStudy one(study, o);
  const std::string a = app::jsonText(app::toleranceReport(one.runDescription(), one.sampleLines(0, o.samples)));
  o.threads = 2;
  const app::ToleranceStudy two(study, o);
  const std::string b = app::jsonText(app::toleranceReport(two.runDescription(), two.sampleLines(0, o.samples)));
  CHECK(a == b);
  o.seed = 2;
  const app::ToleranceStudy other(study, o);
  CHECK(app::jsonText(app::toleranceReport(other.runDescription(), other.sampleLines(0, o.samples))) != a);
}

TEST_CASE("tolerance: paths, units and amounts are checked before anything runs", "[study]") {
  const app::Study study(testing::source(kFig10), {}, linear());
  const auto make = [&](const std::string& spec) {
    app::ToleranceOptions o;
    o.specs = {app::parseTolerance(spec)};
    return app::ToleranceStudy(study, o);
  };
  CHECK_THROWS_WITH(make("constraints[*].lenght=±1%"), Catch::Contains("has no constraints[0].lenght"));
  CHECK_THROWS_WITH(make("materials.*.E=±0.02 in"), Catch::Contains("materials.silicone.E is \"316 kPa\", not a length"));
  CHECK_THROWS_WITH(app::parseTolerance("constraints[*].from=0.02 in"), Catch::Contains("starts with ±"));
  CHECK_THROWS_WITH(app::parseTolerance("constraints[*].from=±-0.02 in"), Catch::Contains("cannot be negative"));
  CHECK_THROWS_WITH(app::parseTolerance("constraints[*].from=±0.02 furlong"), Catch::Contains("unknown unit 'furlong'"));
}

TEST_CASE("shards: merged parts are the unsharded output byte for byte, in any order", "[study][shards]") {
  testing::TempDir tmp;
  const std::string scene = tmp.write("fig3.yaml", testing::shippedScene(kFig3));
  const std::string sweep = "sweep " + scene + " --set 'constraints[*].diameter=0.8:1.2:5' --set 'constraints[0].from[0]=20:30:3' -q";
  const std::string tol = "tolerance " + testing::source(kFig10) + " --model linear --tolerance 'constraints[*].from=±0.02 in' --samples 41 -q --json";
  for (const std::string& run : {sweep, tol}) {
    const testing::Run whole = testing::factstudio(run);
    REQUIRE(whole.exitCode == 0);
    REQUIRE(!whole.out.empty());
    for (const int n : {1, 3, 7}) {
      std::vector<std::string> parts;
      for (int k = 1; k <= n; ++k) {
        const std::string part = tmp.file(std::to_string(k) + "-of-" + std::to_string(n));
        REQUIRE(testing::factstudio(run + " --shard " + std::to_string(k) + "/" + std::to_string(n) + " -o " + part).exitCode == 0);
        parts.push_back(part);
      }
      std::mt19937 rng(static_cast<unsigned>(n));
      std::shuffle(parts.begin(), parts.end(), rng);
      std::string list;
      for (const std::string& p : parts) list += " " + p;
      const testing::Run merged = testing::factstudio("merge" + list);
      INFO(run << " in " << n << " parts");
      REQUIRE(merged.exitCode == 0);
      CHECK(merged.out == whole.out);
      if (n == 7) {
        // A missing part and a repeated one are errors that name them; nothing is written.
        const testing::Run missing = testing::factstudio("merge" + list.substr(0, list.rfind(' ')) + " -o " + tmp.file("never"));
        CHECK(missing.exitCode == 2);
        CHECK_THAT(missing.err, Catch::Contains("missing part") && Catch::Contains("/7"));
        CHECK(!std::filesystem::exists(tmp.file("never")));
        const testing::Run twice = testing::factstudio("merge" + list + " " + parts.front());
        CHECK(twice.exitCode == 2);
        CHECK_THAT(twice.err, Catch::Contains("is given twice") && Catch::Contains(parts.front()));
        CHECK(twice.out.empty());
      }
    }
  }
  // Parts of two different runs do not merge.
  REQUIRE(testing::factstudio(sweep + " --shard 1/2 -o " + tmp.file("a")).exitCode == 0);
  REQUIRE(testing::factstudio(sweep + " --set 'stage.reference_point=[0, 0, 49]' --shard 2/2 -o " + tmp.file("b")).exitCode == 0);
  const testing::Run mixed = testing::factstudio("merge " + tmp.file("a") + " " + tmp.file("b"));
  CHECK(mixed.exitCode == 2);
  CHECK_THAT(mixed.err, Catch::Contains("parts of different runs cannot be merged"));
  const testing::Run notPart = testing::factstudio("merge " + scene);
  CHECK(notPart.exitCode == 2);
  CHECK_THAT(notPart.err, Catch::Contains("not a part file"));
}

TEST_CASE("shards: a part cut short or edited is an error, not a crash", "[study][shards]") {
  testing::TempDir tmp;
  const std::string run = "tolerance " + testing::source(kFig10) + " --model linear --tolerance 'constraints[*].from=±0.02 in' --samples 10 -q";
  REQUIRE(testing::factstudio(run + " --shard 1/2 -o " + tmp.file("p1")).exitCode == 0);
  REQUIRE(testing::factstudio(run + " --shard 2/2 -o " + tmp.file("p2")).exitCode == 0);
  const std::string whole = testing::slurp(tmp.file("p2"));
  tmp.write("cut", whole.substr(0, whole.size() - 40));  // the last sample line cut in the middle
  const testing::Run cut = testing::factstudio("merge " + tmp.file("p1") + " " + tmp.file("cut"));
  CHECK(cut.exitCode == 2);
  CHECK_THAT(cut.err, Catch::Contains("the part ends in the middle of a line: it was cut short"));
  CHECK(cut.out.empty());
  std::string lines = whole.substr(0, whole.find('\n') + 1) + whole.substr(whole.find('\n', whole.find('\n') + 1) + 1);  // one sample dropped
  tmp.write("short", lines);
  const testing::Run shorter = testing::factstudio("merge " + tmp.file("p1") + " " + tmp.file("short"));
  CHECK(shorter.exitCode == 2);
  CHECK_THAT(shorter.err, Catch::Contains("short: the part holds 4 lines between its header and its closing line, which says 5"));
}

TEST_CASE("shards: a sharded figures batch merges into the unsharded folder", "[study][shards]") {
  testing::TempDir tmp;
  std::filesystem::create_directories(tmp.file("scenes"));
  tmp.write("scenes/fig3.yaml", testing::shippedScene(kFig3));
  tmp.write("scenes/fig6.yaml", testing::shippedScene("scenes/fig6-two-wires.yaml"));
  tmp.write("scenes/fig7.yaml", testing::shippedScene("scenes/fig7-stewart-platform.yaml"));
  const std::string run = "figures --scenes " + tmp.file("scenes") + " --size 64x48 --spp 1 -q";
  REQUIRE(testing::factstudio(run + " -o " + tmp.file("whole")).exitCode == 0);
  for (int k = 1; k <= 3; ++k) REQUIRE(testing::factstudio(run + " --shard " + std::to_string(k) + "/3 -o " + tmp.file("part" + std::to_string(k))).exitCode == 0);
  const testing::Run merged = testing::factstudio("merge " + tmp.file("part3") + " " + tmp.file("part1") + " " + tmp.file("part2") + " -o " + tmp.file("merged"));
  REQUIRE(merged.exitCode == 0);
  // Every file the same, and no other.
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::recursive_directory_iterator(tmp.file("whole")))
    if (e.is_regular_file()) names.push_back(std::filesystem::relative(e.path(), tmp.file("whole")).string());
  std::size_t inMerged = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(tmp.file("merged"))) inMerged += e.is_regular_file();
  CHECK(inMerged == names.size());
  CHECK(names.size() > 10);
  for (const std::string& n : names) {
    INFO(n);
    CHECK(testing::slurp(tmp.file("merged/" + n)) == testing::slurp(tmp.file("whole/" + n)));
  }
}

namespace {
// The robot's three-point motions made by the model with `truth` set, plus noise.
std::vector<app::SceneOverride> syntheticMeasurements(const std::string& scene, const std::vector<app::SceneOverride>& truth, double noise, std::mt19937& rng) {
  const app::Study study(scene, truth, linear());
  const app::DesignOutcome d = study.evaluate({});
  REQUIRE(d.error.empty());
  std::normal_distribution<double> e(0.0, noise);
  std::vector<app::SceneOverride> out;
  const app::Scene& s = study.nominal();
  const double L = s.units.metresPerLength;
  const std::vector<std::string> motions{"leg1 at 5 psi", "leg1 at 9.3 psi"};
  for (std::size_t m = 0; m < 2; ++m) {
    const fact::RigidTransform X = fact::exp(d.find(motions[m])->screw);
    std::string after = "[";
    for (std::size_t p = 0; p < 3; ++p) {
      const fact::Vec3 q = X.applyToPoint(s.measured[m].before[p]) / L;
      after += (p ? ", [" : "[") + app::exactText(q.x() + e(rng)) + ", " + app::exactText(q.y() + e(rng)) + ", " + app::exactText(q.z() + e(rng)) + "]";
    }
    out.push_back({"measured_motions[" + std::to_string(m) + "].after", after + "]"});
  }
  return out;
}
}  // namespace

TEST_CASE("fit: synthetic measurements give back their parameters within 3 standard errors (100 trials)", "[study][fit]") {
  // Fig. 10 with only the two motions the fit compares (its views and the other entries
  // cut away), so that each of the trials' thousands of evaluations solves two motions.
  testing::TempDir tmp;
  std::string text = testing::shippedScene(kFig10);
  text = text.substr(0, text.find("\nactuation:")) +
         "\nactuation:\n"
         "  - {name: leg1 at 5 psi, constraint: leg1, pressures: [5 psi, 5 psi, 5 psi]}\n"
         "  - {name: leg1 at 9.3 psi, constraint: leg1, pressures: [9.3 psi, 9.3 psi, 9.3 psi]}\n";
  const std::string scene = tmp.write("fig10-two-motions.yaml", text);
  const std::vector<std::string> free{"constraints[0].from[0]", "constraints[0].from[1]", "constraints[1].from[0]"};
  const std::vector<double> nominal{1.5574, 0.0, -0.7787};
  const double noise = 2e-4;  // in, per coordinate
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> offset(-0.05, 0.05);
  int recovered = 0, trials = 100;
  double worst = 0;
  for (int trial = 0; trial < trials; ++trial) {
    std::vector<app::SceneOverride> truth;
    std::vector<double> value;
    for (std::size_t j = 0; j < free.size(); ++j) {
      value.push_back(nominal[j] + offset(rng));
      truth.push_back({free[j], app::exactText(value.back())});
    }
    const app::Study study(scene, syntheticMeasurements(scene, truth, noise, rng), linear());
    app::FitOptions o;
    o.free = free;
    o.measured = {"FEA 5 psi (Table 3)", "FEA 9.3 psi (Table 3)"};
    o.quiet = true;
    const Json r = app::SceneFit(study, o).run();
    REQUIRE(r["identifiable"].get<bool>());
    bool all = true;
    for (std::size_t j = 0; j < free.size(); ++j) {
      const double z = std::abs(r["parameters"][j]["fitted"].get<double>() - value[j]) / r["parameters"][j]["standard_error"].get<double>();
      worst = std::max(worst, z);
      all = all && z <= 3.0;
    }
    recovered += all;
  }
  INFO("within 3 standard errors in " << recovered << " of " << trials << " trials; the worst was " << worst << " standard errors off");
  CHECK(recovered >= 95);
}

TEST_CASE("fit: a parameter the measurements cannot see is reported as not identifiable", "[study][fit]") {
  // Fig. 10's calibration matches each pressure's force to the FEA's rotation, so the moduli
  // cannot move the matched motions: only the calibration's scale is seen.
  app::FitOptions o;
  o.free = {"materials.silicone.E", "materials.silicone.G", "calibration"};
  const app::Study study(testing::source(kFig10), {}, linear(), o.free);
  o.measured = {"FEA 5 psi (Table 3)"};
  o.quiet = true;
  const Json r = app::SceneFit(study, o).run();
  CHECK_FALSE(r["identifiable"].get<bool>());
  CHECK(r["rank"] == 1);
  CHECK_FALSE(r["parameters"][0]["identifiable"].get<bool>());
  CHECK(r["parameters"][0]["fitted"].is_null());
  CHECK(r["parameters"][0]["standard_error"].is_null());
  CHECK_FALSE(r["parameters"][1]["identifiable"].get<bool>());
  CHECK(r["parameters"][2]["identifiable"].get<bool>());
  CHECK(r["parameters"][2]["fitted"].get<double>() == Approx(1.0).margin(0.05));

  const testing::Run cli = testing::factstudio("fit " + testing::source(kFig10) +
                                               " --model linear --measured 'FEA 5 psi (Table 3)' --free materials.silicone.E --free calibration");
  CHECK(cli.exitCode == 1);
  CHECK_THAT(cli.out, Catch::Contains("materials.silicone.E") && Catch::Contains("NOT IDENTIFIABLE"));
}

TEST_CASE("fit: the written scene is the file with the fitted values, comments kept", "[study][fit]") {
  testing::TempDir tmp;
  // Fig. 10 with leg 1 written out and legs 2 and 3 made by a pattern, so that the value fitted
  // is one the file writes.
  std::string text = testing::shippedScene(kFig10);  // its meshes named wherever it is written
  const std::string pattern = "  - {name: \"leg{i}\", kind: tca, from: [R, 0, 0], to: [R, 0, L], pattern: {polar: {count: 3, axis: z}}}\n";
  REQUIRE(text.find(pattern) != std::string::npos);
  text.replace(text.find(pattern), pattern.size(),
               "  - {name: leg1, kind: tca, from: [1.5574, 0, 0], to: [1.5574, 0, 4.75]}\n"
               "  - {name: \"leg{i + 1}\", kind: tca, from: [R, 0, 0], to: [R, 0, L], pattern: {polar: {count: 2, axis: z, start: 120 deg}}}\n");
  const std::string scene = tmp.write("fig10.yaml", text);
  const testing::Run r = testing::factstudio("fit " + scene + " --model linear --measured 'FEA 5 psi (Table 3)' --measured 'FEA 9.3 psi (Table 3)' " +
                                             "--free 'constraints[0].from[0]' --json --write-scene " + tmp.file("fitted.yaml"));
  REQUIRE(r.exitCode == 0);
  const Json j = Json::parse(r.out);
  const double x = j["parameters"][0]["fitted"].get<double>();
  const std::string written = testing::slurp(tmp.file("fitted.yaml"));
  CHECK_THAT(written, Catch::Contains("# The paper's three-legged soft robot (Fig. 10)"));
  CHECK_THAT(written, Catch::Contains("from: [" + app::exactText(x) + ", 0, 0]"));
  // Read back, the fitted scene is where the fit left it: its residual is the fitted one.
  const testing::Run again = testing::factstudio("fit " + tmp.file("fitted.yaml") + " --model linear --measured 'FEA 5 psi (Table 3)' --measured 'FEA 9.3 psi (Table 3)' " +
                                                 "--free 'constraints[0].from[0]' --json");
  REQUIRE(again.exitCode == 0);
  CHECK(Json::parse(again.out)["rms_start"].get<double>() == Approx(j["rms"].get<double>()).epsilon(1e-9));

  // The shipped scene makes leg 1 by its pattern: the fitted value cannot be written in the
  // template (it would move all three legs), so it is listed as the --set that gives it.
  const std::string shipped = tmp.write("shipped/fig10.yaml", testing::shippedScene(kFig10));
  const testing::Run p = testing::factstudio("fit " + shipped + " --model linear --measured 'FEA 5 psi (Table 3)' --measured 'FEA 9.3 psi (Table 3)' " +
                                             "--free 'constraints[0].from[0]' --json --write-scene " + tmp.file("shipped/fitted.yaml"));
  REQUIRE(p.exitCode == 0);
  const std::string listed = testing::slurp(tmp.file("shipped/fitted.yaml"));
  CHECK_THAT(listed, Catch::Contains("#   --set 'constraints[0].from[0]=" + app::exactText(Json::parse(p.out)["parameters"][0]["fitted"].get<double>()) + " in'"));
  CHECK(listed.substr(0, listed.find("\n# Fitted values")) == testing::slurp(shipped));
}

TEST_CASE("studies: bad input is a clear error, exit 2, and no output", "[study][cli]") {
  testing::TempDir tmp;
  const std::string fig10 = testing::source(kFig10), fig3 = tmp.write("fig3.yaml", testing::shippedScene(kFig3));
  const std::string out = tmp.file("out");
  const std::vector<std::pair<std::string, std::string>> cases{
      {"tolerance " + fig10 + " --tolerance 'constraints[*].widht=±2%' -o " + out, "has no constraints[0].widht"},
      {"tolerance " + fig10 + " --tolerance 'constraints[*].diameter=2%' -o " + out, "starts with ±"},
      {"tolerance " + fig10 + " --tolerance 'constraints[*].diameter=±2%' --samples 1 -o " + out, "--samples must be at least 2"},
      {"sweep " + fig3 + " --set 'constraints[*].diameter=0.8:1.2:0' -o " + out, "n must be at least 1"},
      {"sweep " + fig3 + " --set 'constraints[*].diamter=0.8:1.2:3' -o " + out, "constraints[0].diamter: unknown field"},
      {"sweep " + fig3 + " --set 'constraints[*].diameter=0.8:1.2:3' --shard 4/3 -o " + out, "K must be from 1 to N = 3, not 4"},
      {"tolerance " + fig10 + " --tolerance 'constraints[*].diameter=±2%' --shard 3/2 -o " + out, "K must be from 1 to N = 2, not 3"},
      {"figures --scenes " + testing::source("scenes") + " --shard 0/2 -o " + out, "K must be from 1 to N"},
      {"sweep " + fig3 + " --set 'constraints[*].diameter=0.8:1.2:3' --figures " + tmp.file("figs") + " --view nope -o " + out, "nope"},
      {"sweep " + fig3 + " --set 'constraints[*].diameter=0.8:1.2:6000000' -o " + out, "cut it into parts with --shard K/N"},
      {"tolerance " + fig10 + " --tolerance 'constraints[*].diameter=±2%' --samples 3000000 -o " + out, "--samples may be at most 2000000"},
      {"fit " + fig3 + " --free materials.wire.E -o " + out, "has no measured_motions to fit to"},
      {"fit " + fig10 + " --free materials.silicone.E -o " + out, "name the measured motions to fit to"},
      {"fit " + fig10 + " --measured 'FEA 7 psi' --free materials.silicone.E -o " + out, "has no measured motion of that name"},
      {"fit " + fig10 + " --measured 'FEA 5 psi (Table 3)' --free 'constraints[0].name' -o " + out, "is not a number"},
      {"merge " + fig10, "not a part file"},
  };
  for (const auto& [args, why] : cases) {
    const testing::Run r = testing::factstudio(args);
    INFO(args << "\n" << r.err);
    CHECK(r.exitCode == 2);
    CHECK_THAT(r.err, Catch::Contains(why));
    CHECK(r.out.empty());
    CHECK(!std::filesystem::exists(out));
  }
}
