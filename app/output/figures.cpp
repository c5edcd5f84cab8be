#include "app/output/figures.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <mutex>
#include <set>

#include "app/model/motions.h"
#include "app/output/workspace_report.h"
#include "geometry/mesh_import.h"
#include "geometry/part_frames.h"
#include "render/rasterizer.h"
#include "render/annotation.h"

namespace app {

std::vector<ViewSpec> viewsOf(const Scene& scene) {
  if (!scene.views.empty()) return scene.views;
  ViewSpec overview;
  overview.name = "overview";
  overview.constraintSpace = true;
  overview.afs = true;
  return {overview};
}

ViewSpec findView(const Scene& scene, const std::string& name) {
  std::string names;
  for (const ViewSpec& v : viewsOf(scene)) {
    if (v.name == name) return v;
    names += (names.empty() ? "" : ", ") + v.name;
  }
  throw SceneError({scene.path, 0, 0}, "views", "no view named '" + name + "' (the scene has: " + names + ")");
}

geometry::ExtentBox extentFor(const Scene& scene, const ViewSpec& view) {
  if (view.hasExtent) return {view.extentMin, view.extentMax};
  return geometry::extentOf(scene.mechanism, 0.3);
}

namespace {

// A mesh file as read, in metres, kept for the process: animations and turntables draw the
// same parts in every frame. Keyed by the file's size and time too, for `watch`.
geometry::TriangleMesh imported(const MeshRef& ref) {
  if (ref.empty()) return {};
  static std::mutex lock;
  static std::map<std::string, geometry::TriangleMesh> cache;
  std::error_code ec;
  const std::string file = geometry::splitMeshSpec(ref.spec).first;
  const auto time = std::filesystem::last_write_time(file, ec).time_since_epoch().count();
  const std::string key = fmt::format("{}|{:.17g}|{}|{}", ref.spec, ref.scaleToSi, std::filesystem::file_size(file, ec), time);
  {
    const std::lock_guard<std::mutex> hold(lock);
    if (const auto it = cache.find(key); it != cache.end()) return it->second;
  }
  geometry::TriangleMesh mesh;
  try {
    mesh = geometry::importMesh(ref.spec, ref.scaleToSi);
  } catch (const geometry::MeshImportError& e) {
    throw SceneError(ref.where, "mesh", e.what());
  }
  const std::lock_guard<std::mutex> hold(lock);
  return cache.emplace(key, std::move(mesh)).first->second;
}

// The mesh in its part's frame: the file's points through `mesh_origin`.
geometry::TriangleMesh inFrame(const MeshRef& ref) { return geometry::transformed(imported(ref), ref.rotation, ref.offset); }

// Says once per leg and file when a leg mesh does not fit its leg (a mesh drawn in world
// coordinates, or in other units, lands somewhere else than the leg it stands for).
void warnOnce(const std::string& text) {
  static std::mutex lock;
  static std::set<std::string> said;
  const std::lock_guard<std::mutex> hold(lock);
  if (said.insert(text).second) std::cerr << "warning: " << text << "\n";
}

// The scene's leg meshes placed on their legs at rest (world, metres; empty where a leg has
// none), each in its leg's frame; a mesh that does not fit its leg is said once.
std::vector<geometry::TriangleMesh> legMeshesOf(const Scene& scene) {
  std::vector<geometry::TriangleMesh> legs;
  for (std::size_t i = 0; i < scene.constraintMeshes.size() && i < scene.mechanism.constraints.size(); ++i) {
    const MeshRef& ref = scene.constraintMeshes[i];
    if (ref.empty()) {
      legs.emplace_back();
      continue;
    }
    const fact::Constraint& c = scene.mechanism.constraints[i];
    const double radius = 2.0 * std::sqrt(c.section.EI1 / c.section.EA);  // a round section: EI / EA = d^2 / 16
    geometry::PlacedLeg placed = geometry::placeLegMesh(inFrame(ref), c, radius, {scene.units.metresPerLength, scene.units.length});
    if (!placed.mismatch.empty())
      warnOnce(fmt::format("{}:{}: constraints[{}].mesh: the mesh does not fit leg '{}': {}. A leg mesh is modelled in its leg's frame, "
                           "z along the leg from 0 at its `from` (docs/scene-files.md, Meshes).",
                           ref.where.file, ref.where.line, i, c.name, placed.mismatch));
    legs.push_back(std::move(placed.mesh));
  }
  return legs;
}

}  // namespace

geometry::Figure figureFor(const Scene& scene, const fact::Analysis& a, const ViewSpec& view, const FrameState* frame) {
  geometry::DrawOptions o = drawOptionsFor(scene, a, view, frame);
  if (view.workspace && !frame) drawWorkspaceView(o, scene, a, view);
  geometry::Figure fig = geometry::drawFigure(scene.mechanism, a, o, extentFor(scene, view));
  if (o.workspace) showWorkspace(fig);
  return fig;
}

geometry::DrawOptions drawOptionsFor(const Scene& scene, const fact::Analysis& a, const ViewSpec& view, const FrameState* frame) {
  geometry::DrawOptions o;
  // The stage frame: X'Y'Z' at the reference point, carried with the stage as it moves.
  o.stageMesh = geometry::transformed(inFrame(scene.stageMesh), fact::Mat3::Identity(), scene.mechanism.referencePoint);
  o.groundMesh = inFrame(scene.groundMesh);
  o.legMeshes = legMeshesOf(scene);
  for (std::size_t i = 0; i < scene.tcas.size(); ++i) {
    const TcaSpec& t = scene.tcas[i];
    std::optional<geometry::ChamberLayout> layout;
    if (t.hasChambers) {
      const double D = 4.0 * std::sqrt(scene.mechanism.constraints[i].section.EI1 / scene.mechanism.constraints[i].section.EA);
      layout = geometry::ChamberLayout::proportional(D);
      layout->radialOffset = t.chambers.radialOffset;
      layout->phase = t.chambers.phase;
      if (t.chambers.diameter > 0) layout->diameter = t.chambers.diameter;
      else layout->diameter = std::min(layout->diameter, 1.6 * std::min(t.chambers.radialOffset, 0.5 * D - t.chambers.radialOffset));
      const double l = scene.mechanism.constraints[i].length();
      if (t.chambers.effectiveLength > 0) layout->endPlug = std::max(0.0, 0.5 * (1.0 - t.chambers.effectiveLength / l));
    }
    o.chamberLayouts.push_back(layout);
  }
  o.mechanism = view.mechanism;
  o.cutaway = view.cutaway;
  o.viewer = cameraFor(scene, view).eye;
  o.freedomSpace = view.freedomSpace;
  o.constraintSpace = view.constraintSpace;
  o.afs = view.afs;
  o.exaggeration = view.exaggeration;
  o.markers = view.markers;
  for (const auto& [text, at] : view.labels) o.labels.push_back({text, at, geometry::Appearance{0.02f, 0.02f, 0.02f}});
  if (!view.motions.empty()) {
    const SceneMotions all = computeMotions(scene, a, scene.model.with(view.model));
    for (const std::string& name : view.motions) {
      const Motion* m = all.find(name);
      if (!m) continue;
      if (!m->large) {
        // Never drawn under the name of a motion the robot cannot make.
        const std::string shown = m->missedByDegrees ? fmt::format("nearest reachable to '{}' ({:.3g}\xC2\xB0 away)", m->name, *m->missedByDegrees) : m->name;
        o.motions.push_back({shown, m->twist, m->source != "analytical", true, {}});
        continue;
      }
      // Large deflection: the solved pose itself (its finite screw), with the legs as solved.
      const bool missed = m->large->loads && m->large->loads->solved() && !m->large->loads->reached;
      geometry::ShownMotion shown{!m->large->converged ? fmt::format("{} (large deflection, solved to {:.0f} % of its load)", m->name, 100 * m->large->loadReached)
                                  : missed             ? "nearest reachable to '" + m->name + "' (large deflection)"
                                                       : m->name + " (large deflection)",
                                  m->large->screw, false, true, {}};
      for (const fact::LegEquilibrium& leg : m->large->equilibrium.legs) shown.legShapes.push_back(leg.nodes);
      o.motions.push_back(shown);
    }
    if (all.options.model == MotionModel::Large) o.exaggeration = 1.0;  // solved poses are drawn as they are
  }
  for (const auto& [name, twist] : view.extraTwists) o.motions.push_back({name, twist, false, false, {}});
  o.axisFamily = view.axisFamily;
  o.axisFamilyName = view.axisFamilyName;
  if (frame) {
    o.stageMotion = frame->stageMotion;
    o.legHeat = frame->legHeat;
    o.chamberHeat = frame->chamberHeat;
    o.exaggeration = frame->exaggeration;
    o.legShapes = frame->legShapes;
    for (auto& m : o.motions) m.ghost = false;
    geometry::ShownMotion predicted{"predicted", frame->stageMotion, false, false, {}};
    predicted.keyedWhenStill = true;  // the animation's key stays as it is from frame to frame
    o.motions.insert(o.motions.begin(), predicted);
  }
  return o;
}

render::Camera cameraFor(const Scene& scene, const ViewSpec& view) {
  render::Camera cam;
  if (view.hasCamera) {
    cam.eye = view.eye;
    cam.target = view.target;
    cam.up = view.up;
    cam.fovDegrees = view.fovDegrees;
    cam.orthoHeight = view.orthoHeight;
    return cam;
  }
  // Auto-framing: look at the extent box's centre from 35 deg left of the -y axis and
  // 25 deg above it, far enough that its bounding sphere fills the view. "Above" is the
  // way the legs run from ground to stage (z for the paper's robots): a robot built along
  // another axis is seen the same way, stage up.
  const geometry::ExtentBox box = extentFor(scene, view);
  const double radius = 0.5 * box.size().norm();
  const double az = -35.0 * M_PI / 180.0, el = 25.0 * M_PI / 180.0;
  fact::Vec3 up = fact::Vec3::Zero();
  for (const fact::Constraint& c : scene.mechanism.constraints) up += c.axis();
  up = up.norm() > 1e-9 * double(std::max<std::size_t>(1, scene.mechanism.constraints.size())) ? fact::Vec3(up.normalized()) : fact::Vec3::UnitZ();
  if ((up - fact::Vec3::UnitZ()).norm() < 1e-6) up = fact::Vec3::UnitZ();  // round-off of a symmetric robot
  const Eigen::Matrix3d turn = Eigen::Quaterniond::FromTwoVectors(fact::Vec3::UnitZ(), up).toRotationMatrix();
  const fact::Vec3 dir = turn * fact::Vec3(std::sin(az) * std::cos(el), -std::cos(az) * std::cos(el), std::sin(el));
  cam.fovDegrees = 30.0;
  cam.target = box.center();
  cam.eye = cam.target + dir * (radius / std::sin(0.5 * cam.fovDegrees * M_PI / 180.0) * 0.95);
  cam.up = up;
  return cam;
}

render::Camera framedCamera(const Scene& scene, const ViewSpec& view, const geometry::Figure& figure, int width, int height, bool orbit) {
  const render::Camera rough = cameraFor(scene, view);
  if (view.crop) return rough;  // the scene's author chose this very framing
  const double margin = 0.04;
  std::vector<fact::Vec3> points = figure.drawnPoints();
  if (!orbit) {
    // The drawing as large as it can be: on the whole image when it leaves the key's
    // corner free, else beside the key or below it.
    const auto [kw, kh] = render::keySize(figure.legend, render::Font(), width, height);
    const double gap = 0.02;
    // Candidates, preferred in this order when they draw it as large: the whole image, a
    // centred band clear of the key's width on both sides, beside the key, below it.
    const double kx = double(kw) / width + gap, ky = double(kh) / height + gap;
    const std::vector<render::ImageRegion> regions = {{0, 0, 1, 1}, {kx, 0, 1 - kx, 1}, {kx, 0, 1, 1}, {0, ky, 1, 1}};
    render::Camera best = rough;
    double bestArea = -1;
    for (const render::ImageRegion& region : regions) {
      if (region.x1 - region.x0 < 0.4 || region.y1 - region.y0 < 0.4) continue;
      const render::Camera c = render::fitCamera(rough, points, width, height, margin, region);
      double x0 = width, y0 = height, x1 = 0, y1 = 0;
      std::array<bool, 4> clear{true, true, true, true};  // a corner the key could take without covering the drawing
      const double cx = kw + gap * width, cy = kh + gap * height;
      for (const fact::Vec3& p : points) {
        const fact::Vec3 q = c.project(p, width, height);
        x0 = std::min(x0, q.x()), x1 = std::max(x1, q.x()), y0 = std::min(y0, q.y()), y1 = std::max(y1, q.y());
        const bool left = q.x() < cx, right = q.x() > width - cx, top = q.y() < cy, bottom = q.y() > height - cy;
        clear[0] = clear[0] && !(left && top), clear[1] = clear[1] && !(right && top);
        clear[2] = clear[2] && !(left && bottom), clear[3] = clear[3] && !(right && bottom);
      }
      const double area = (x1 - x0) * (y1 - y0);
      const bool room = kw == 0 || std::find(clear.begin(), clear.end(), true) != clear.end();
      if (room && area > bestArea) bestArea = area, best = c;
    }
    return best;
  }
  // Turning the camera about the target is turning the figure the other way: fit every turn.
  const std::size_t n = points.size();
  for (int k = 1; k < 12; ++k) {
    const Eigen::AngleAxisd turn(2.0 * M_PI * k / 12.0, rough.up.normalized());
    for (std::size_t i = 0; i < n; ++i) points.push_back(rough.target + turn * (points[i] - rough.target));
  }
  return render::fitCamera(rough, points, width, height, margin, {}, rough.target);
}

render::Image renderFigure(const Scene& scene, const fact::Analysis& a, const ViewSpec& view, const render::RenderSettings& settings, bool raster,
                           const render::Progress& progress, render::Annotations* annotations) {
  return renderFigure(scene, view, figureFor(scene, a, view), settings, raster, progress, annotations);
}

render::Image renderFigure(const Scene& scene, const ViewSpec& view, const geometry::Figure& figure, const render::RenderSettings& settings, bool raster,
                           const render::Progress& progress, render::Annotations* annotations, bool drawAnnotations) {
  const render::Camera camera = framedCamera(scene, view, figure, settings.width, settings.height);
  render::Image img = raster ? render::Rasterizer(figure).render(camera, settings) : render::RayTracer(figure).render(camera, settings, progress);
  const render::Annotations placed = render::annotate(img, figure, camera, render::Font(), drawAnnotations);
  if (annotations) *annotations = placed;
  return img;
}

render::Image panel(const std::vector<render::Image>& images, const std::vector<std::string>& captions, int columns) {
  const int gap = 8;
  const int cols = columns > 0 ? columns : std::max<int>(1, static_cast<int>(images.size()));
  const int rows = (static_cast<int>(images.size()) + cols - 1) / cols;
  int cellW = 0, cellH = 0;
  for (const render::Image& im : images) cellW = std::max(cellW, im.width()), cellH = std::max(cellH, im.height());
  const int textSize = std::max(12, cellH / 16), captionHeight = textSize * 2;
  render::Image out(gap + cols * (cellW + gap), gap + rows * (cellH + captionHeight + gap));
  for (int y = 0; y < out.height(); ++y)
    for (int x = 0; x < out.width(); ++x) out.at(x, y) = render::Rgba{1, 1, 1, 1};
  const render::Font font;
  for (std::size_t k = 0; k < images.size(); ++k) {
    const render::Image& im = images[k];
    const int x0 = gap + static_cast<int>(k % cols) * (cellW + gap), y0 = gap + static_cast<int>(k / cols) * (cellH + captionHeight + gap);
    for (int y = 0; y < im.height(); ++y)
      for (int x = 0; x < im.width(); ++x) out.at(x0 + x, y0 + y) = im.at(x, y);
    if (k < captions.size()) {
      int size = textSize;  // a long caption is set smaller to stay under its own image
      while (size > 8 && font.width(captions[k], size) > im.width()) --size;
      const int w = font.width(captions[k], size);
      font.draw(out, captions[k], x0 + std::max(0, (im.width() - w) / 2), y0 + cellH + textSize + textSize / 3, size, render::Rgba{0, 0, 0, 1});
    }
  }
  return out;
}

render::Camera panelCamera(const Scene& scene, const std::vector<ViewSpec>& views, const std::vector<geometry::Figure>& figures, int width, int height) {
  // Everything every cell draws, with the longest key of them: framed once, it fits each.
  geometry::Figure all;
  for (const geometry::Figure& f : figures) {
    all.parts.insert(all.parts.end(), f.parts.begin(), f.parts.end());
    all.labels.insert(all.labels.end(), f.labels.begin(), f.labels.end());
    if (f.legend.size() > all.legend.size()) all.legend = f.legend;
  }
  return framedCamera(scene, views.front(), all, width, height);
}

render::Image renderPanel(const Scene& scene, const fact::Analysis& a, const Scene::PanelSpec& spec, const render::RenderSettings& settings, bool raster,
                          const render::Progress& progress) {
  std::vector<ViewSpec> views;
  std::vector<geometry::Figure> figures;
  for (const std::string& name : spec.views) {
    views.push_back(findView(scene, name));
    figures.push_back(figureFor(scene, a, views.back()));
  }
  const render::Camera camera = panelCamera(scene, views, figures, settings.width, settings.height);
  std::vector<render::Image> cells;
  std::vector<std::string> captions;
  for (std::size_t k = 0; k < views.size(); ++k) {
    const auto part = [&](double done) {
      if (progress) progress((static_cast<double>(k) + done) / static_cast<double>(views.size()));
    };
    render::Image img = raster ? render::Rasterizer(figures[k]).render(camera, settings) : render::RayTracer(figures[k]).render(camera, settings, part);
    render::annotate(img, figures[k], camera, render::Font());
    cells.push_back(std::move(img));
    captions.push_back("(" + std::string(1, static_cast<char>('a' + k)) + ") " + (spec.captions.empty() ? views[k].name : spec.captions[k]));
  }
  const int columns = spec.columns > 0 ? spec.columns : std::min<int>(3, static_cast<int>(views.size()));
  return panel(cells, captions, columns);
}

}  // namespace app
