// Regression tests of figures (`figures --baseline`, app/output/regression.h): planted
// changes (a leg moved 1 mm, a colour changed, a modulus changed in its 4th digit) are each
// caught and named, an unchanged batch passes, and --update-baseline accepts a change.

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <regex>

#include "app/output/regression.h"
#include "app/scene/scene.h"
#include "render/png.h"
#include "support/cli_runner.h"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using testing::factstudio;

namespace {

const std::string kSmall = " --size 64x48 --spp 1 -q";

std::string figures(const std::string& scenes, const std::string& out, const std::string& extra) {
  return "figures --scenes " + scenes + " -o " + out + kSmall + " " + extra;
}

}  // namespace

TEST_CASE("regression: patterns match with * only, and the last matching tolerance wins", "[regression]") {
  CHECK(app::globMatch("*", "anything"));
  CHECK(app::globMatch("fig9-*", "fig9-tca-hexapod-fig9a.png"));
  CHECK_FALSE(app::globMatch("fig9-*", "fig10-robot.png"));
  CHECK(app::globMatch("motions[*].large.*", "motions[3].large.pose.translation[1]"));  // [ is itself, not a class
  CHECK_FALSE(app::globMatch("motions[*].large.*", "motions[3].twist[1]"));
  CHECK(app::globMatch("*.p", "motions[0].p"));
  CHECK_FALSE(app::globMatch("*.p", "motions[0].pose"));

  testing::TempDir tmp;
  const std::string file = tmp.write("tolerances.yaml", "images:\n  \"*\": {max_rmse: 0.5}\n  \"fig9-*\": {max_rmse: 2, min_ssim: 0.9}\n"
                                                        "numbers:\n  \"*\": 1e-9\n  \"motions[*].large.*\": {relative: 1e-6}\n");
  const app::RegressionTolerances t = app::readRegressionTolerances(file);
  CHECK(t.imageFor("fig9-a.png").maxRmse == 2.0);
  CHECK(t.imageFor("fig9-a.png").minSsim == 0.9);
  CHECK(t.imageFor("fig9-a.png").maxPixelFraction == 0.001);  // left at its default
  CHECK(t.imageFor("fig3-a.png").maxRmse == 0.5);
  CHECK(t.numberFor("motions[2].large.pose.translation[0]").relative == 1e-6);
  CHECK(t.numberFor("motions[2].large.pose.translation[0]").absolute == 1e-12);
  CHECK(t.numberFor("stiffness.K_TW[0][1]").relative == 1e-9);
  // A bad threshold is an error at its line and field.
  const std::string bad = tmp.write("bad.yaml", "images:\n  \"*\": {min_ssim: 1.5}\n");
  CHECK_THROWS_WITH(app::readRegressionTolerances(bad), Contains("bad.yaml:2:") && Contains("images.*.min_ssim: SSIM is at most 1"));
  const std::string typo = tmp.write("typo.yaml", "numbers:\n  \"*\": {relativ: 1e-6}\n");
  CHECK_THROWS_WITH(app::readRegressionTolerances(typo), Contains("typo.yaml:2:") && Contains("relativ"));
  // No file: the defaults.
  CHECK(app::readRegressionTolerances(tmp.file("none.yaml")).imageFor("x.png").minSsim == 0.99);
}

TEST_CASE("regression: reports differ where a value moves past its tolerance, not where round-off moves a zero", "[regression]") {
  const app::RegressionTolerances t;
  const nlohmann::json a = {{"scene", "here.yaml"}, {"twist", {1.0, 2.0, 1e-17}}, {"type", "3DOF Type 2"}, {"k", 68.0}, {"legs", {1, 2}}};
  nlohmann::json b = a;
  b["scene"] = "elsewhere.yaml";            // where the batch ran: not compared
  b["twist"][2] = -3e-16;                   // round-off of a zero, under 1e-9 of the twist's largest entry
  CHECK(app::compareReports(a, b, "r.json", t).empty());
  b["twist"][1] = 2.0002;                   // the 4th significant digit
  b["type"] = "3DOF plane of rotation lines";
  b["k"] = 68.0 * (1 + 2e-9);               // past 1e-9
  b["legs"] = {1, 2, 3};
  const auto changes = app::compareReports(a, b, "r.json", t);
  REQUIRE(changes.size() == 4);
  CHECK(changes[0].field == "k");
  CHECK(changes[0].relative == Approx(2e-9).epsilon(1e-3));
  CHECK(changes[1].field == "legs (a list of 2, now 3)");
  CHECK(changes[2].field == "twist[1]");
  CHECK(changes[2].relative == Approx(0.0002 / 2.0002).epsilon(1e-9));
  CHECK(changes[3].field == "type");
  CHECK(changes[3].current == "\"3DOF plane of rotation lines\"");
}

TEST_CASE("regression: figures --baseline catches a moved leg, a changed colour and a changed modulus, and --update-baseline accepts them",
          "[regression][cli]") {
  testing::TempDir tmp;
  // Fig. 3 as its literal wires, so that one wire can be moved.
  const std::string literal = testing::literalScene("scenes/fig3-three-wires.yaml");
  const std::string scenes = tmp.file("scenes"), base = tmp.file("base");
  tmp.write("scenes/fig3.yaml", literal);

  const testing::Run make = factstudio(figures(scenes, tmp.file("out0"), "--baseline " + base + " --update-baseline"));
  INFO(make.err);
  REQUIRE(make.exitCode == 0);
  CHECK(fs::exists(base + "/fig3-fig3c-constraints.png"));
  CHECK(fs::exists(base + "/fig3-analysis.json"));
  CHECK(fs::exists(base + "/tolerances.yaml"));

  // Unchanged: exit 0, and the page says so.
  const testing::Run same = factstudio(figures(scenes, tmp.file("out1"), "--baseline " + base));
  INFO(same.err);
  CHECK(same.exitCode == 0);
  CHECK_THAT(same.err, Contains("unchanged against the baseline"));
  CHECK_THAT(testing::slurp(tmp.file("out1/regression/index.html")), Contains("Unchanged: 5 views"));  // four views and the Fig. 5 panel

  // A leg moved 1 mm: the views that show it and the field that says where it is.
  std::string moved = literal;
  moved = std::regex_replace(moved, std::regex(R"(from: \[25 mm, 0, 0\]\n    to: \[25 mm, 0, 50 mm\])"), "from: [26 mm, 0, 0]\n    to: [26 mm, 0, 50 mm]");
  REQUIRE(moved != literal);
  tmp.write("scenes/fig3.yaml", moved);
  const testing::Run leg = factstudio(figures(scenes, tmp.file("out2"), "--baseline " + base));
  CHECK(leg.exitCode == 1);
  CHECK_THAT(leg.err, Contains("changed: fig3-fig3c-constraints.png: ") && Contains("changed: fig3-analysis.json: ") && Contains("more values (the page lists them)"));
  const std::string page = testing::slurp(tmp.file("out2/regression/index.html"));
  CHECK_THAT(page, Contains("<td class=\"num\">constraints[0].from[0]</td><td class=\"num\">25.0</td><td class=\"num\">26.0</td>"));
  CHECK_THAT(page, Contains("<h2>fig3-fig3c-constraints.png</h2>") && Contains("src=\"baseline/fig3-fig3c-constraints.png\"") &&
                       Contains("src=\"../fig3-fig3c-constraints.png\"") && Contains("src=\"heat/fig3-fig3c-constraints.png\"") &&
                       Contains("type=\"range\"") && Contains("constraints[0].from[0]"));
  CHECK(fs::exists(tmp.file("out2/regression/heat/fig3-fig3c-constraints.png")));
  CHECK(fs::exists(tmp.file("out2/regression/baseline/fig3-fig3c-constraints.png")));

  // A colour changed (the baseline's wires drawn in another hue): that view alone, no number.
  tmp.write("scenes/fig3.yaml", literal);
  const std::string tinted = tmp.file("tinted");
  fs::copy(base, tinted);
  render::Png png = render::readPng(tinted + "/fig3-fig3b-freedom-space.png");
  int recoloured = 0;
  for (std::size_t p = 0; p < png.rgba.size(); p += 4)
    if (png.rgba[p] != png.rgba[p + 2]) {  // not grey: a coloured mark
      std::swap(png.rgba[p], png.rgba[p + 2]);
      ++recoloured;
    }
  REQUIRE(recoloured > 20);
  render::writePng(png, tinted + "/fig3-fig3b-freedom-space.png");
  const testing::Run colour = factstudio(figures(scenes, tmp.file("out3"), "--baseline " + tinted));
  CHECK(colour.exitCode == 1);
  CHECK_THAT(colour.err, Contains("changed: fig3-fig3b-freedom-space.png: "));
  CHECK(colour.err.find("changed: fig3-fig3c") == std::string::npos);
  CHECK(colour.err.find("fig3-analysis.json") == std::string::npos);

  // A modulus changed in its 4th digit: the stiffness is named.
  std::string stiffer = literal;
  stiffer.replace(stiffer.find("E: 68 GPa"), 9, "E: 68.01 GPa");
  tmp.write("scenes/fig3.yaml", stiffer);
  const testing::Run modulus = factstudio(figures(scenes, tmp.file("out4"), "--baseline " + base));
  CHECK(modulus.exitCode == 1);
  CHECK_THAT(modulus.err, Contains("changed: fig3-analysis.json: ") && Contains("> 1e-09)"));
  CHECK_THAT(testing::slurp(tmp.file("out4/regression/index.html")), Contains("<td class=\"num\">stiffness.K_TW[0][1]</td>"));

  // Accepted: the baseline is now this batch, and it passes.
  REQUIRE(factstudio(figures(scenes, tmp.file("out5"), "--baseline " + base + " --update-baseline")).exitCode == 0);
  CHECK(factstudio(figures(scenes, tmp.file("out6"), "--baseline " + base)).exitCode == 0);
}

TEST_CASE("regression: bad baselines are clear errors before anything is drawn, and links in one are refused", "[regression][cli][robust]") {
  testing::TempDir tmp;
  tmp.write("scenes/fig3.yaml", testing::literalScene("scenes/fig3-three-wires.yaml"));
  const std::string scenes = tmp.file("scenes");
  testing::rejected(factstudio(figures(scenes, tmp.file("out"), "--update-baseline")), "--update-baseline: name the baseline folder with --baseline DIR");
  testing::rejected(factstudio(figures(scenes, tmp.file("out"), "--baseline " + tmp.file("nowhere"))), "no such folder (make one from this batch with --update-baseline)");
  CHECK_FALSE(fs::exists(tmp.file("out")));
  tmp.write("bad/tolerances.yaml", "images: {\"*\": {max_rmse: -1}}\n");
  testing::rejected(factstudio(figures(scenes, tmp.file("out"), "--baseline " + tmp.file("bad"))), "tolerances.yaml:1:");
  CHECK_FALSE(fs::exists(tmp.file("out")));
  testing::rejected(factstudio(figures(scenes, tmp.file("bad"), "--baseline " + tmp.file("bad"))), "is the output folder");

  // A baseline whose image is a link to a file elsewhere: refused, not read, and the run fails.
  const std::string base = tmp.file("base");
  REQUIRE(factstudio(figures(scenes, tmp.file("out0"), "--baseline " + base + " --update-baseline")).exitCode == 0);
  const std::string secret = tmp.write("secret.png", testing::slurp(base + "/fig3-fig3c-constraints.png"));
  fs::remove(base + "/fig3-fig3c-constraints.png");
  fs::create_symlink(secret, base + "/fig3-fig3c-constraints.png");
  const testing::Run r = factstudio(figures(scenes, tmp.file("out1"), "--baseline " + base));
  CHECK(r.exitCode == 1);
  CHECK_THAT(r.err, Contains("refused: baseline entry fig3-fig3c-constraints.png (not a regular file"));
  // Updating replaces the link with a file and leaves its target alone.
  REQUIRE(factstudio(figures(scenes, tmp.file("out2"), "--baseline " + base + " --update-baseline")).exitCode == 0);
  CHECK(fs::is_regular_file(fs::symlink_status(base + "/fig3-fig3c-constraints.png")));
  CHECK(testing::slurp(secret) == testing::slurp(tmp.file("out0/fig3-fig3c-constraints.png")));
}

TEST_CASE("regression: names on the page are text", "[regression][cli]") {
  testing::TempDir tmp;
  const std::string odd = "we<i>rd&\"#.yaml";
  tmp.write("scenes/" + odd, testing::literalScene("scenes/fig6-two-wires.yaml"));
  const std::string scenes = tmp.file("scenes"), base = tmp.file("base");
  REQUIRE(factstudio("figures --scenes '" + scenes + "' -o " + tmp.file("out0") + kSmall + " --baseline " + base + " --update-baseline").exitCode == 0);
  // Change the baseline so that every view is on the page.
  for (const auto& e : fs::directory_iterator(base))
    if (e.path().extension() == ".png") {
      render::Png p = render::readPng(e.path().string());
      for (std::size_t k = 0; k < p.rgba.size(); k += 4) p.rgba[k] = static_cast<std::uint8_t>(255 - p.rgba[k]);
      render::writePng(p, e.path().string());
    }
  const testing::Run r = factstudio("figures --scenes '" + scenes + "' -o " + tmp.file("out1") + kSmall + " --baseline " + base);
  CHECK(r.exitCode == 1);
  const std::string page = testing::slurp(tmp.file("out1/regression/index.html"));
  CHECK_THAT(page, Contains("<h2>we&lt;i&gt;rd&amp;&quot;#-fig6b-freedom-space.png</h2>"));
  CHECK_THAT(page, Contains("src=\"baseline/we%3Ci%3Erd%26%22%23-fig6b-freedom-space.png\""));
  CHECK(page.find("<i>") == std::string::npos);
}
