#include <catch2/catch.hpp>

#include <filesystem>

#include "app/animate.h"
#include "app/figures.h"
#include "app/render_jobs.h"
#include "support/cli_runner.h"

TEST_CASE("sweepPressures: the predicted stage motion grows monotonically with pressure", "[animate][tca]") {
  const app::Scene scene = app::loadScene(std::string(FACT_SOURCE_DIR) + "/scenes/fig10-tca-robot.yaml");
  const fact::Analysis a = fact::analyze(scene.mechanism);
  const auto [p0, p1] = app::parseSweep("0:9.3psi", scene.units);
  CHECK_THAT(p1, Catch::Matchers::WithinRel(9.3 * 6894.757293168, 1e-12));
  const app::PressureSweep sweep = app::sweepPressures(scene, a, "leg1", p0, p1, 31);
  REQUIRE(sweep.frames.size() == 31);
  CHECK(sweep.frames.front().twist.vector().norm() == 0.0);  // 0 psi: no motion
  for (std::size_t k = 1; k < sweep.frames.size(); ++k)
    CHECK(sweep.frames[k].twist.angular().norm() > sweep.frames[k - 1].twist.angular().norm());
  // At 9.3 psi the calibration gives the paper's 0.0118 lbf, i.e. dtheta = 0.3694.
  CHECK_THAT(sweep.frames.back().twist.angular().norm(), Catch::Matchers::WithinAbs(0.3694, 1e-4));
}

TEST_CASE("A cancelled sweep or turntable stops part way and leaves no output", "[animate]") {
  testing::TempDir tmp;
  const app::Scene scene = app::loadScene(testing::source("scenes/fig10-tca-robot.yaml"));
  const fact::Analysis a = fact::analyze(scene.mechanism);
  app::RenderOptions ro;
  ro.size = "32x24";  // four tiles a frame
  ro.spp = 1;
  ro.quiet = true;
  int polls = 0;
  ro.cancelled = [&] { return ++polls > 5; };  // in the second frame
  CHECK_THROWS_AS(app::animateSweep(scene, a, "", "leg1", "0:9.3psi", 6, 0.0, ro, tmp.file("sweep.gif")), render::RenderCancelled);
  CHECK(polls < 12);
  polls = 0;
  CHECK_THROWS_AS(app::renderSceneTurntable(scene, a, app::viewsOf(scene).front(), 6, ro, tmp.file("spin.gif")), render::RenderCancelled);
  std::size_t left = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(tmp.file(""))) ++left;
  CHECK(left == 0);  // no video, no plot, no folder of frames
}

TEST_CASE("sweepPressures: every frame count ends exactly at the top of the sweep, inside a calibration that ends there", "[animate][tca]") {
  const app::Scene scene = app::loadScene(testing::source("scenes/fig10-tca-robot.yaml"));
  const fact::Analysis a = fact::analyze(scene.mechanism);
  const auto [p0, p1] = app::parseSweep("0:9.3psi", scene.units);
  for (int frames = 1; frames <= 40; ++frames) {
    INFO(frames << " frames");
    const app::PressureSweep sweep = app::sweepPressures(scene, a, "leg1", p0, p1, frames);
    CHECK(sweep.frames.back().pressure == p1);
  }
}
