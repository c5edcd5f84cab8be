// The OSMesa rasterizer against the ray tracer: same cameras, same transforms.
#include <catch2/catch.hpp>

#include "geometry/figure.h"
#include "render/rasterizer.h"
#include "render/ray_tracer.h"
#include "support/paper_mechanisms.h"

using fact::Vec3;

namespace {

// Silhouettes: the figure painted matte black on white, so a pixel's darkness is its
// coverage; a pixel belongs to the silhouette when more than half of it is covered.
std::vector<bool> silhouette(const render::Image& img) {
  std::vector<bool> mask;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) mask.push_back(img.at(x, y).r < 0.5f);
  return mask;
}

geometry::Figure blackened(geometry::Figure f) {
  for (auto& p : f.parts) p.look = geometry::Appearance{0, 0, 0, 1};
  return f;
}

double iou(const std::vector<bool>& a, const std::vector<bool>& b) {
  std::size_t both = 0, either = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    both += a[i] && b[i];
    either += a[i] || b[i];
  }
  return either ? double(both) / double(either) : 1.0;
}

geometry::Figure fig3Figure() {
  const fact::Mechanism m = testing::threeWires();
  const fact::Analysis a = fact::analyze(m);
  geometry::DrawOptions o;
  o.constraintSpace = true;
  o.afs = true;
  return geometry::drawFigure(m, a, o, geometry::extentOf(m, 0.3));
}

}  // namespace

TEST_CASE("Rasterizer and RayTracer: silhouettes of the same view overlap with IoU >= 0.98", "[render][raster]") {
  const geometry::Figure fig = fig3Figure();
  render::RenderSettings s;
  s.width = 160;
  s.height = 120;
  // Enough samples that a pixel near half covered is decided by the geometry, not by noise
  // (at 16 the orthographic view's IoU wanders 0.979-0.983 with the seed; converged, 0.983).
  s.samplesPerPixel = 64;
  for (double ortho : {0.0, 0.12}) {
    render::Camera cam;
    cam.eye = Vec3(0.09, -0.15, 0.10);
    cam.target = Vec3(0, 0, 0.025);
    cam.orthoHeight = ortho;
    INFO((ortho > 0 ? "orthographic" : "perspective"));
    const geometry::Figure black = blackened(fig);
    const render::Image ray = render::RayTracer(black).render(cam, s);
    const render::Image raster = render::Rasterizer(black).render(cam, s);
    const auto a = silhouette(ray), b = silhouette(raster);
    const double overlap = iou(a, b);
    CHECK(overlap >= 0.98);
    CHECK(std::count(a.begin(), a.end(), true) > 2000);  // the figure fills a good part of the frame
  }
}

TEST_CASE("Rasterizer: deterministic, and refuses bad sizes", "[render][raster]") {
  const geometry::Figure fig = fig3Figure();
  render::Camera cam;
  cam.eye = Vec3(0.09, -0.15, 0.10);
  cam.target = Vec3(0, 0, 0.025);
  render::RenderSettings s;
  s.width = 64;
  s.height = 48;
  const render::Rasterizer r(fig);
  CHECK(r.render(cam, s).toSrgb8() == r.render(cam, s).toSrgb8());
  s.width = 0;
  CHECK_THROWS_AS(r.render(cam, s), std::invalid_argument);
}
