#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <array>
#include <filesystem>
#include <map>
#include <regex>
#include <sstream>

#include "app/output/animate.h"
#include "app/output/figures.h"
#include "app/output/render_jobs.h"
#include "render/annotation.h"
#include "render/rasterizer.h"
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

TEST_CASE("sweepPressures: every frame count ends exactly at the top of the sweep, inside a calibration that ends there", "[animate][tca][repetition]") {
  const app::Scene scene = app::loadScene(testing::source("scenes/fig10-tca-robot.yaml"));
  const fact::Analysis a = fact::analyze(scene.mechanism);
  const auto [p0, p1] = app::parseSweep("0:9.3psi", scene.units);
  for (int frames = 1; frames <= 40; ++frames) {
    INFO(frames << " frames");
    const app::PressureSweep sweep = app::sweepPressures(scene, a, "leg1", p0, p1, frames);
    CHECK(sweep.frames.back().pressure == p1);
  }
}

TEST_CASE("The sweep plot's CSV holds the data its SVG draws, and a PNG comes beside them", "[animate][plot]") {
  // Read back from the SVG: each panel's axes from its tick labels, then every curve's and
  // dot's pixels mapped to data and compared with the CSV's rows.
  testing::TempDir tmp;
  REQUIRE(testing::factstudio("animate " + testing::source("scenes/fig10-tca-robot.yaml") +
                              " --model large --actuation leg1 --sweep 0:9.3psi --frames 5 --size 32x24 --spp 1 -q -o " + tmp.file("a"))
              .exitCode == 0);
  const std::string svg = testing::slurp(tmp.file("a/plot.svg")), csv = testing::slurp(tmp.file("a/plot.csv"));
  CHECK(std::filesystem::file_size(tmp.file("a/plot.png")) > 1000);
  // CSV rows by source: pressure, rotation, X', Z'.
  std::map<std::string, std::vector<std::array<double, 4>>> rows;
  std::istringstream lines(csv);
  std::string line;
  std::getline(lines, line);
  CHECK(line == "source,pressure (psi),rotation (rad),X' (in),Z' (in)");
  while (std::getline(lines, line)) {
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream f(line);
    std::string source;
    std::array<double, 4> r{};
    f >> source >> r[0] >> r[1] >> r[2] >> r[3];
    rows[source].push_back(r);
  }
  REQUIRE(rows["linear"].size() == 5);
  REQUIRE(rows["large"].size() == 5);
  REQUIRE(rows["measured"].size() == 2);
  // The panels: one <g> each.
  const std::size_t first = svg.find("<g class=\"panel\">"), second = svg.find("<g class=\"panel\">", first + 1);
  REQUIRE(second != std::string::npos);
  const std::string panels[2] = {svg.substr(first, second - first), svg.substr(second)};
  const std::regex yTick("y1=\"([0-9.]+)\" x2=\"[0-9.]+\" y2=\"[0-9.]+\" stroke=\"#dddddd\" stroke-width=\"1\"/>\n<text [^>]*text-anchor=\"end\">([-0-9.e]+)</text>");
  const std::regex xTick("<line x1=\"([0-9.]+)\" y1=\"[0-9.]+\" x2=\"[0-9.]+\" y2=\"[0-9.]+\" stroke=\"#000000\" stroke-width=\"1\"/>\n<text [^>]*text-anchor=\"middle\">([-0-9.e]+)</text>");
  const auto axis = [](const std::string& text, const std::regex& tick) {
    std::vector<std::pair<double, double>> t;  // pixel, value
    for (auto it = std::sregex_iterator(text.begin(), text.end(), tick); it != std::sregex_iterator(); ++it) t.emplace_back(std::stod((*it)[1]), std::stod((*it)[2]));
    REQUIRE(t.size() >= 2);
    const double perPixel = (t.back().second - t.front().second) / (t.back().first - t.front().first);
    return std::pair{t.front(), perPixel};
  };
  const auto paths = [](const std::string& text) {
    std::vector<std::vector<std::pair<double, double>>> out;
    const std::regex path("<path d=\"([^\"]+)\""), point("(-?[0-9.]+),(-?[0-9.]+)");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), path); it != std::sregex_iterator(); ++it) {
      const std::string d = (*it)[1];
      out.emplace_back();
      for (auto p = std::sregex_iterator(d.begin(), d.end(), point); p != std::sregex_iterator(); ++p) out.back().emplace_back(std::stod((*p)[1]), std::stod((*p)[2]));
    }
    return out;
  };
  const auto dots = [](const std::string& text) {
    std::vector<std::pair<double, double>> out;
    const std::regex circle("<circle cx=\"([0-9.]+)\" cy=\"([0-9.]+)\"");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), circle); it != std::sregex_iterator(); ++it) out.emplace_back(std::stod((*it)[1]), std::stod((*it)[2]));
    return out;
  };
  // Curves in drawing order: rotation linear, large; translation X' and Z' linear, then large.
  const std::vector<std::vector<std::pair<std::string, int>>> expected = {{{"linear", 1}, {"large", 1}}, {{"linear", 2}, {"linear", 3}, {"large", 2}, {"large", 3}}};
  const std::vector<std::vector<int>> measuredColumns = {{1}, {2, 3}};
  for (int p = 0; p < 2; ++p) {
    const auto xAxis = axis(panels[p], xTick), yAxis = axis(panels[p], yTick);  // (first tick, value per pixel)
    const std::pair<double, double> x0 = xAxis.first, y0 = yAxis.first;
    const double xPerPixel = xAxis.second, yPerPixel = yAxis.second;
    const auto toData = [&](double px, double py) { return std::pair{x0.second + (px - x0.first) * xPerPixel, y0.second + (py - y0.first) * yPerPixel}; };
    const auto drawn = paths(panels[p]);
    REQUIRE(drawn.size() == expected[static_cast<std::size_t>(p)].size());
    double ySpan = 0;
    for (const auto& [source, column] : expected[static_cast<std::size_t>(p)])
      for (const auto& r : rows[source]) ySpan = std::max(ySpan, std::abs(r[static_cast<std::size_t>(column)]));
    for (std::size_t c = 0; c < drawn.size(); ++c) {
      const auto& [source, column] = expected[static_cast<std::size_t>(p)][c];
      INFO("panel " << p << ", curve " << c << " (" << source << ", column " << column << ")");
      REQUIRE(drawn[c].size() == rows[source].size());
      for (std::size_t k = 0; k < drawn[c].size(); ++k) {
        const auto [x, y] = toData(drawn[c][k].first, drawn[c][k].second);
        CHECK(x == Approx(rows[source][k][0]).margin(0.01 * std::abs(xPerPixel)));
        CHECK(y == Approx(rows[source][k][static_cast<std::size_t>(column)]).margin(0.01 * std::abs(yPerPixel) + 1e-12 * ySpan));
      }
    }
    const auto measured = dots(panels[p]);
    REQUIRE(measured.size() == rows["measured"].size() * measuredColumns[static_cast<std::size_t>(p)].size());
    std::size_t k = 0;
    for (int column : measuredColumns[static_cast<std::size_t>(p)])
      for (const auto& r : rows["measured"]) {
        const auto [x, y] = toData(measured[k].first, measured[k].second);
        CHECK(x == Approx(r[0]).margin(0.01 * std::abs(xPerPixel)));
        CHECK(y == Approx(r[static_cast<std::size_t>(column)]).margin(0.01 * std::abs(yPerPixel)));
        ++k;
      }
  }
}

TEST_CASE("An animation's frame at 0 psi draws no motion: no arrow and no mark", "[animate]") {
  // Solved at large deflection, the 0 psi pose is round-off (about 1e-17 m), which was once
  // drawn as a black translation arrow keyed "T1 predicted".
  const app::Scene scene = app::loadScene(std::string(FACT_SOURCE_DIR) + "/scenes/fig10-tca-robot.yaml");
  REQUIRE(scene.model.model == app::MotionModel::Large);
  const fact::Analysis a = fact::analyze(scene.mechanism);
  const app::PressureSweep sweep = app::sweepPressures(scene, a, "leg1", 0, 9.3 * 6894.757, 24);
  const app::ViewSpec view = app::findView(scene, "fig11a-twists");
  const auto has = [](const geometry::Figure& f, const std::string& part, const std::string& key) {
    const bool p = std::any_of(f.parts.begin(), f.parts.end(), [&](const geometry::Part& x) { return x.name == part; });
    const bool k = std::any_of(f.legend.begin(), f.legend.end(), [&](const geometry::LegendEntry& e) { return e.text == key; });
    return std::make_pair(p, k);
  };
  const app::FrameState first = app::sweepFrame(scene, sweep, 0, 1.0), second = app::sweepFrame(scene, sweep, 1, 1.0);
  CHECK(first.stageMotion.vector().norm() < 1e-12);
  const geometry::Figure f0 = app::figureFor(scene, a, view, &first), f1 = app::figureFor(scene, a, view, &second);
  // Nothing drawn; the key keeps its entry, so that it is the same in every frame.
  CHECK(has(f0, "predicted axis", "predicted") == std::make_pair(false, true));
  CHECK(std::none_of(f0.labels.begin(), f0.labels.end(), [](const geometry::Label& l) { return l.text == "T₁"; }));
  CHECK(has(f1, "predicted axis", "predicted") == std::make_pair(true, true));
  // The other motions keep their marks: T2 is the second motion in both frames.
  const auto mark = [](const geometry::Figure& f, const std::string& key) {
    for (const auto& e : f.legend)
      if (e.text == key) return e.mark;
    return std::string();
  };
  CHECK(mark(f0, "FEA 5 psi (Table 3)") == mark(f1, "FEA 5 psi (Table 3)"));
  CHECK_FALSE(mark(f0, "FEA 5 psi (Table 3)").empty());
}

namespace {
// The largest move (pixels) between consecutive frames of a label whose anchor moved less
// than `still` pixels, over the Fig. 10 sweep drawn as the animation draws it.
struct Drift {
  double worst = 0;
  int held = 0;
};
Drift labelDrift(bool withMemory) {
  const app::Scene scene = app::loadScene(std::string(FACT_SOURCE_DIR) + "/scenes/fig10-tca-robot.yaml");
  const fact::Analysis a = fact::analyze(scene.mechanism);
  const app::PressureSweep sweep = app::sweepPressures(scene, a, "leg1", 0, 9.3 * 6894.757, 24);
  const app::ViewSpec view = app::findView(scene, "fig11a-twists");
  const auto figureOf = [&](std::size_t k) {
    const app::FrameState f = app::sweepFrame(scene, sweep, k, 1.0);
    return app::figureFor(scene, a, view, &f);
  };
  render::RenderSettings rs;
  rs.width = 320;
  rs.height = 240;
  rs.samplesPerPixel = 1;
  geometry::Figure ends = figureOf(0);
  for (geometry::Part& p : figureOf(sweep.frames.size() - 1).parts) ends.parts.push_back(std::move(p));
  const render::Camera camera = app::framedCamera(scene, view, ends, rs.width, rs.height);
  const render::Font font;
  render::FrameAnnotator memory;
  std::vector<render::Annotations> frames;
  for (std::size_t k = 0; k < sweep.frames.size(); ++k) {
    const geometry::Figure figure = figureOf(k);
    render::Image img = render::Rasterizer(figure).render(camera, rs);
    frames.push_back(withMemory ? memory(img, figure, camera, font) : render::annotate(img, figure, camera, font));
  }
  Drift d;
  for (std::size_t k = 1; k < frames.size(); ++k)
    for (const render::PlacedLabel& now : frames[k].labels)
      for (const render::PlacedLabel& before : frames[k - 1].labels) {
        if (now.text != before.text) continue;
        const double anchor = std::hypot(now.anchorX - before.anchorX, now.anchorY - before.anchorY);
        if (anchor >= 2.0) continue;  // its anchor moved: the label may follow
        const double mv = std::hypot(double(now.box.x0 - before.box.x0), double(now.box.y0 - before.box.y0));
        d.worst = std::max(d.worst, mv);
        ++d.held;
      }
  return d;
}
}  // namespace

TEST_CASE("Sweep animation: a label whose anchor stays put stays put, frame to frame", "[animate]") {
  const Drift with = labelDrift(true);
  INFO("held labels " << with.held << ", worst move " << with.worst << " px");
  CHECK(with.held > 20);
  CHECK(with.worst < 2.0);
  // Laid out afresh each frame, the same labels jumped as the ink under them changed.
  CHECK(labelDrift(false).worst >= 2.0);
}
