// Every shipped view's text, as annotate() placed it: labels and key clear of each other
// and of the image's edge, each label near what it names; and the drawing itself clear of
// the edge (the camera frames it), unless a view asks for a crop. Checked at the views'
// size and at a thumbnail's, on the OSMesa preview (the layout reads the image it draws on,
// and the invariants hold whichever renderer made it).
#include <catch2/catch.hpp>

#include <filesystem>

#include "app/output/figures.h"
#include "app/scene/scene.h"
#include "fact/analysis.h"
#include "render/annotation.h"
#include "render/png.h"
#include "render/ray_tracer.h"
#include "render/rasterizer.h"
#include "support/cli_runner.h"

namespace fs = std::filesystem;

using Catch::Matchers::Contains;

namespace {

std::string describe(const render::PixelBox& b) {
  return "[" + std::to_string(b.x0) + ", " + std::to_string(b.y0) + ") - [" + std::to_string(b.x1) + ", " + std::to_string(b.y1) + ")";
}

void checkLayout(const render::Annotations& an, int width, int height) {
  std::vector<std::pair<std::string, render::PixelBox>> boxes;
  if (an.key.x1 > an.key.x0) boxes.push_back({"the key", an.key});
  for (const render::PlacedLabel& l : an.labels) {
    boxes.push_back({"label " + l.text, l.box});
    INFO("label " << l.text << " at " << describe(l.box) << ", anchor (" << l.anchorX << ", " << l.anchorY << ")");
    CHECK(l.box.distanceTo(l.anchorX, l.anchorY) <= an.maxLabelDistance);
  }
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    INFO(boxes[i].first << " at " << describe(boxes[i].second));
    CHECK(boxes[i].second.inside(width, height, an.margin));
    for (std::size_t j = i + 1; j < boxes.size(); ++j) {
      INFO("and " << boxes[j].first << " at " << describe(boxes[j].second));
      CHECK_FALSE(boxes[i].second.overlaps(boxes[j].second));
    }
  }
}

// Pixels of the outermost ring of the image that are not background.
int inkOnBorder(const render::Image& img) {
  int ink = 0;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) {
      if (x > 0 && y > 0 && x < img.width() - 1 && y < img.height() - 1) continue;
      const render::Rgba& p = img.at(x, y);
      if (p.a > 0.01f && std::min({p.r, p.g, p.b}) < 0.97f) ++ink;
    }
  return ink;
}

}  // namespace

TEST_CASE("Every shipped view: labels and key overlap nothing, stay inside, sit by what they name, nothing drawn touches the edge", "[figures][layout]") {
  int views = 0, labels = 0;
  for (const auto& entry : fs::directory_iterator(testing::source("scenes"))) {
    if (entry.path().extension() != ".yaml") continue;
    const app::Scene scene = app::loadScene(entry.path().string());
    const fact::Analysis a = fact::analyze(scene.mechanism);
    for (const app::ViewSpec& view : app::viewsOf(scene)) {
      for (const auto& [w, h] : {std::pair{960, 720}, std::pair{320, 240}}) {
        INFO(entry.path().filename().string() << " view " << view.name << " at " << w << "x" << h);
        render::RenderSettings rs;
        rs.width = w, rs.height = h;
        render::Annotations an;
        const render::Image img = app::renderFigure(scene, a, view, rs, true, {}, &an);
        checkLayout(an, w, h);
        CHECK(an.listed.empty());  // every shipped label finds its place
        if (!view.crop) CHECK(inkOnBorder(img) == 0);
        labels += static_cast<int>(an.labels.size());
      }
      ++views;
    }
    // Turntables keep their key and labels: frame 0 is laid out by the same rules.
    for (const auto& t : scene.turntables) {
      const app::ViewSpec view = app::findView(scene, t.view);
      INFO(entry.path().filename().string() << " turntable " << t.name);
      const geometry::Figure figure = app::figureFor(scene, a, view);
      render::RenderSettings rs;
      rs.width = 480, rs.height = 360;
      const render::Camera camera = app::framedCamera(scene, view, figure, rs.width, rs.height, true);
      render::Image img = render::Rasterizer(figure).render(camera, rs);
      const render::Annotations an = render::annotate(img, figure, camera, render::Font());
      CHECK(an.key.x1 > an.key.x0);
      checkLayout(an, rs.width, rs.height);
    }
  }
  CHECK(views >= 15);
  CHECK(labels >= 20);
}

TEST_CASE("annotate: labels of one point spread apart with leaders, a label with no room is listed in the key", "[figures][layout]") {
  geometry::Figure figure;
  figure.add("stage", geometry::cylinder({0, 0, 0}, {0, 0, 0.01}, 0.05, 16), geometry::style::kStage);
  for (int k = 1; k <= 12; ++k) figure.labels.push_back({"T" + std::to_string(k), {0.02, 0.0, 0.01}, geometry::style::kRotation});
  figure.labels.push_back({"far away", {50.0, 0.0, 0.0}, geometry::style::kRotation});
  figure.legend.push_back({"rotation lines", geometry::style::kRotation, geometry::Swatch::kSolid, ""});
  render::Camera camera;
  camera.eye = {0, -0.4, 0.2};
  camera.target = {0, 0, 0};
  render::Image img(480, 360);
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) img.at(x, y) = {1, 1, 1, 1};
  const render::Annotations an = render::annotate(img, figure, camera, render::Font());
  REQUIRE(an.labels.size() == 12);
  checkLayout(an, img.width(), img.height());
  int leaders = 0;
  for (const auto& l : an.labels) leaders += l.leader;
  CHECK(leaders >= 1);  // twelve labels cannot all sit right at one point
  REQUIRE(an.listed.size() == 1);
  CHECK(an.listed[0] == "far away");
}

TEST_CASE("Motions are drawn in hues of their own, measured axes dashed", "[figure][render]") {
  testing::TempDir tmp;
  // Fig. 11(a): T1 the analytical axis, T2 and T3 the FEA's measured ones.
  const std::string png = tmp.file("fig11a.png");
  REQUIRE(testing::factstudio("render " + testing::source("scenes/fig10-tca-robot.yaml") + " --view fig11a-twists --size 480x360 --spp 4 -q -o " + png).exitCode == 0);
  const render::Png img = render::readPng(png);
  // Pixels within a small distance of a palette colour (sRGB), away from the key's swatches.
  const auto near = [&](int r, int g, int b) {
    int n = 0;
    for (int y = img.height / 4; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) {
        const std::uint8_t* p = &img.rgba[4 * (static_cast<std::size_t>(y) * img.width + x)];
        if (std::abs(p[0] - r) + std::abs(p[1] - g) + std::abs(p[2] - b) < 60) ++n;
      }
    return n;
  };
  const int t1 = near(213, 94, 0), t3 = near(204, 121, 167);
  INFO("vermillion " << t1 << ", reddish purple " << t3);
  CHECK(t1 > 100);
  CHECK(t3 > 30);
  // The palette's hues are far apart, and the first two of them are not the spaces' colours.
  for (int a = 0; a < 6; ++a)
    for (int b = a + 1; b < 6; ++b) {
      const geometry::Appearance x = geometry::style::motion(a), y = geometry::style::motion(b);
      CHECK(std::abs(x.r - y.r) + std::abs(x.g - y.g) + std::abs(x.b - y.b) > 0.25f);
    }
  // Measured axes are dashes, predicted ones one line.
  const app::Scene scene = app::loadScene(testing::source("scenes/fig10-tca-robot.yaml"));
  const geometry::Figure f = app::figureFor(scene, fact::analyze(scene.mechanism), app::findView(scene, "fig11a-twists"));
  const auto cylinders = [&](const std::string& name) {
    for (const geometry::Part& p : f.parts)
      if (p.name == name) return p.mesh.triangles.size() / 48;  // a 12-sided cylinder: 24 side and 24 cap triangles
    return std::size_t{0};
  };
  CHECK(cylinders("leg1 axial force matching FEA 5 psi axis") == 1);
  CHECK(cylinders("FEA 9.3 psi (Table 3) axis") >= 5);
}

TEST_CASE("A solved large-deflection pose is drawn solid over a faint rest pose, and a small motion's ghost stays faint", "[figure]") {
  const app::Scene scene = app::loadScene(testing::source("scenes/fig10-tca-robot.yaml"));
  const fact::Analysis a = fact::analyze(scene.mechanism);
  const auto opacity = [](const geometry::Figure& f, const std::string& name) {
    for (const geometry::Part& p : f.parts)
      if (p.name == name) return p.look.opacity;
    return -1.0f;
  };
  const geometry::Figure large = app::figureFor(scene, a, app::findView(scene, "fig10-large-9.3psi"));
  CHECK(opacity(large, "stage") <= 0.25f);
  CHECK(opacity(large, "leg2") <= 0.25f);
  CHECK(opacity(large, "leg1 at 9.3 psi (large deflection) moved stage") == 1.0f);
  CHECK(opacity(large, "leg1 at 9.3 psi (large deflection) leg1 solved shape") == geometry::style::kTca.opacity);
  // Fig. 11(a): exaggerated small motions, their ghosts over the robot at rest as before.
  const geometry::Figure small = app::figureFor(scene, a, app::findView(scene, "fig11a-twists"));
  CHECK(opacity(small, "stage") == 1.0f);
}

TEST_CASE("Panels: one camera for every cell, a grid of captioned views, and located errors", "[figure][panels]") {
  const app::Scene scene = app::loadScene(testing::source("scenes/fig9-tca-hexapod.yaml"));
  REQUIRE(scene.panels.size() == 1);
  const app::Scene::PanelSpec& spec = scene.panels.front();
  REQUIRE(spec.views.size() == 6);
  const fact::Analysis a = fact::analyze(scene.mechanism);
  render::RenderSettings rs;
  rs.width = 64;
  rs.height = 48;
  rs.samplesPerPixel = 1;
  const render::Image grid = app::renderPanel(scene, a, spec, rs, false);
  // Three columns, two rows: 8 px gaps, and under each cell a caption strip of twice the text size.
  const int caption = 2 * 12, cellW = 64 + 8, cellH = 48 + caption + 8;
  REQUIRE(grid.width() == 8 + 3 * cellW);
  REQUIRE(grid.height() == 8 + 2 * cellH);

  // Each cell is its view drawn with the panel's one camera, pixel for pixel.
  std::vector<app::ViewSpec> views;
  std::vector<geometry::Figure> figures;
  for (const std::string& v : spec.views) {
    views.push_back(app::findView(scene, v));
    figures.push_back(app::figureFor(scene, a, views.back()));
  }
  const render::Camera shared = app::panelCamera(scene, views, figures, 64, 48);
  for (std::size_t k = 0; k < views.size(); ++k) {
    render::Image cell = render::RayTracer(figures[k]).render(shared, rs);
    render::annotate(cell, figures[k], shared, render::Font());
    const int x0 = 8 + static_cast<int>(k % 3) * cellW, y0 = 8 + static_cast<int>(k / 3) * cellH;
    int differ = 0, ink = 0;
    for (int y = 0; y < 48; ++y)
      for (int x = 0; x < 64; ++x) {
        const render::Rgba p = grid.at(x0 + x, y0 + y), q = cell.at(x, y);
        differ += p.r != q.r || p.g != q.g || p.b != q.b;
      }
    for (int y = y0 + 48; y < y0 + 48 + caption; ++y)
      for (int x = x0; x < x0 + 64; ++x) ink += grid.at(x, y).r < 0.5f;
    INFO("cell " << k);
    CHECK(differ == 0);
    CHECK(ink > 10);  // its caption, (a) ... (f)
  }
  // Framed one by one, the views would not share a camera: that is what made the six
  // separate figures impossible to set as the paper's panel.
  const render::Camera alone0 = app::framedCamera(scene, views[0], figures[0], 64, 48), alone3 = app::framedCamera(scene, views[3], figures[3], 64, 48);
  CHECK((alone0.eye - alone3.eye).norm() + (alone0.target - alone3.target).norm() > 1e-6);

  // Mistakes are the scene's, at their lines.
  testing::TempDir tmp;
  const std::string base = testing::shippedScene("scenes/fig9-tca-hexapod.yaml");
  const auto errorOf = [&](const std::string& from, const std::string& to) {
    std::string text = base;
    REQUIRE(text.find(from) != std::string::npos);
    text.replace(text.find(from), from.size(), to);
    const testing::Run r = testing::factstudio("analyze " + tmp.write("bad.yaml", text) + " -q");
    CHECK(r.exitCode == 2);
    return r.err;
  };
  CHECK_THAT(errorOf("views: [fig9a-rotation-about-x,", "views: [fig9a-rotation-about-q,"), Contains("panels[0].views[0]: no view named 'fig9a-rotation-about-q'"));
  CHECK_THAT(errorOf("columns: 3", "columns: 7"), Contains("panels[0].columns: must be between 1 and the number of views (6)"));
  CHECK_THAT(errorOf("captions: [rotation about x, ", "captions: ["), Contains("panels[0].captions: expected one caption per view (6)"));
  CHECK_THAT(errorOf("- name: fig9-panel", "- name: fig9-hexapod"), Contains("panels[0].name: a view has this name too"));
}
