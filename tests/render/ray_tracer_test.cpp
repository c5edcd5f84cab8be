// The ray tracer: determinism across thread counts, settings validation, cameras.
#include <catch2/catch.hpp>

#include "render/image_diff.h"
#include "render/png.h"
#include "render/ray_tracer.h"
#include "support/temp_dir.h"

using fact::Vec3;
using Catch::Matchers::WithinAbs;

namespace {

geometry::Figure smallFigure(const geometry::Appearance& rodLook = geometry::style::kRotation) {
  geometry::Figure fig;
  fig.extent = {Vec3(-1, -1, -1), Vec3(1, 1, 1)};
  fig.add("floor", geometry::box(Vec3(-1, -1, -1.1), Vec3(1, 1, -1)), geometry::style::kGround);
  fig.add("rod", geometry::cylinder(Vec3(0, 0, -1), Vec3(0, 0, 0.8), 0.1), rodLook);
  fig.add("sheet", geometry::polygon({Vec3(-0.8, -0.8, 0), Vec3(0.8, -0.8, 0), Vec3(0.8, 0.8, 0), Vec3(-0.8, 0.8, 0)}), geometry::style::kAfsPlane);
  return fig;
}

render::Camera camera() {
  render::Camera c;
  c.eye = Vec3(2.5, -3.5, 2.0);
  c.target = Vec3(0, 0, -0.2);
  return c;
}

render::Png toPng(const render::Image& img) { return {img.width(), img.height(), img.toSrgb8()}; }

// The tests' small image: 64 x 48 pixels at `spp` samples, on `threads` threads (0: all).
render::RenderSettings smallImage(int spp, int threads = 0) {
  render::RenderSettings s;
  s.width = 64;
  s.height = 48;
  s.samplesPerPixel = spp;
  s.threads = threads;
  return s;
}

}  // namespace

TEST_CASE("RayTracer: one thread and two threads give identical images, adaptive or not", "[render][determinism]") {
  const render::RayTracer tracer(smallFigure());
  for (double threshold : {0.0, render::RenderSettings::kDefaultNoiseThreshold, 0.02}) {
    INFO("noise threshold " << threshold);
    render::RenderSettings s = smallImage(16, 1);
    s.noiseThreshold = threshold;
    const auto one = tracer.render(camera(), s).toSrgb8();
    s.threads = 2;
    const auto two = tracer.render(camera(), s).toSrgb8();
    CHECK(one == two);
    s.threads = 3;
    CHECK(tracer.render(camera(), s).toSrgb8() == one);
    s.seed = 2;  // a different seed is a different (equally valid) image
    CHECK(tracer.render(camera(), s).toSrgb8() != one);
  }
}

TEST_CASE("RayTracer: adaptive sampling stops the background after one pass and keeps the figure's quality", "[render][adaptive]") {
  render::RenderSettings s = smallImage(16, 2);
  const std::uint64_t pixels = 64 * 48;
  render::RenderStats stats;
  // Nothing to see: every pixel is white after its first four samples.
  geometry::Figure empty;
  empty.extent = {Vec3(-1, -1, -1), Vec3(1, 1, 1)};
  const render::Image blank = render::RayTracer(empty).render(camera(), s, {}, &stats);
  CHECK(stats.cameraSamples == 4 * pixels);
  CHECK(blank.at(31, 20).r == 1.0f);
  // Threshold 0: every pixel takes every sample.
  const render::RayTracer tracer(smallFigure());
  s.noiseThreshold = 0.0;
  const render::Image every = tracer.render(camera(), s, {}, &stats);
  CHECK(stats.cameraSamples == 16 * pixels);
  // The default: fewer samples (the white around the figure), the same picture to within
  // the noise of 16 samples (measured against a 256-sample reference).
  s.noiseThreshold = render::RenderSettings::kDefaultNoiseThreshold;
  const render::Image adaptive = tracer.render(camera(), s, {}, &stats);
  CHECK(stats.cameraSamples < 12 * pixels);
  CHECK(stats.cameraSamples > 4 * pixels);
  s.noiseThreshold = 0.0, s.samplesPerPixel = 256;
  const render::Png reference = toPng(tracer.render(camera(), s));
  const double everyError = render::compare(toPng(every), reference).rmse, adaptiveError = render::compare(toPng(adaptive), reference).rmse;
  INFO("RMSE against 256 samples: every pixel " << everyError << ", adaptive " << adaptiveError);
  CHECK(everyError < 3.0);
  CHECK(adaptiveError < 1.15 * everyError);
  // A loose threshold takes fewer samples and is noisier: the threshold is what decides.
  s.samplesPerPixel = 16, s.noiseThreshold = 0.05;
  render::RenderStats loose;
  const double looseError = render::compare(toPng(tracer.render(camera(), s, {}, &loose)), reference).rmse;
  CHECK(loose.cameraSamples < stats.cameraSamples);
  CHECK(looseError > adaptiveError);
}

TEST_CASE("RayTracer: the logged rays are the rays counted, and traverse again the same way on any thread count", "[render][bench]") {
  const render::RayTracer tracer(smallFigure());
  render::RenderSettings s = smallImage(8, 2);
  render::RenderStats stats;
  render::RayLog log;
  const auto logged = tracer.render(camera(), s, {}, &stats, &log).toSrgb8();
  CHECK(logged == tracer.render(camera(), s).toSrgb8());  // logging changes nothing
  CHECK(log.rays() == stats.rays);
  CHECK(stats.rays > stats.cameraSamples);  // shadow and occlusion rays too
  const std::uint64_t hits = tracer.traverse(log, 1);
  CHECK(hits > 0);
  CHECK(hits < log.rays());
  CHECK(tracer.traverse(log, 2) == hits);
}

TEST_CASE("RayTracer: the image shows the scene on a white background", "[render]") {
  const render::RayTracer tracer(smallFigure());
  const render::RenderSettings s = smallImage(1);
  const render::Image img = tracer.render(camera(), s);
  CHECK_THAT(img.at(0, 0).r, WithinAbs(1.0, 1e-6));  // a corner ray misses everything
  const fact::Vec3 rodTop = camera().project(Vec3(0, 0, 0.7), s.width, s.height);
  const render::Rgba& px = img.at(int(rodTop.x()), int(rodTop.y()));
  CHECK(px.r > 2.0f * px.g);  // the red rotation line
}

TEST_CASE("RayTracer: changing one colour is caught by the image comparison, with a heat map", "[render][golden]") {
  const render::RenderSettings s = smallImage(4);
  const render::Png a = toPng(render::RayTracer(smallFigure()).render(camera(), s));
  const render::Png b = toPng(render::RayTracer(smallFigure(geometry::style::kScrew)).render(camera(), s));
  const render::DiffStats d = render::compare(a, b);
  CHECK(d.fractionDiffering > 0.005);
  CHECK(d.rmse > 1.0);
  CHECK(render::compare(a, a).rmse == 0.0);
  testing::TempDir tmp;
  render::writePng(render::heatMap(a, b), tmp.file("heat.png"));
  const render::Png heat = render::readPng(tmp.file("heat.png"));
  CHECK(heat.width == 64);
}

TEST_CASE("RenderSettings: sizes and sample counts out of range are refused", "[render]") {
  const render::RayTracer tracer(smallFigure());
  render::RenderSettings s;
  s.width = 0;
  CHECK_THROWS_WITH(tracer.render(camera(), s), Catch::Matchers::Contains("out of range"));
  s.width = 100000;
  CHECK_THROWS_AS(tracer.render(camera(), s), std::invalid_argument);
  s.width = 10;
  s.samplesPerPixel = 0;
  CHECK_THROWS_WITH(tracer.render(camera(), s), Catch::Matchers::Contains("samples per pixel"));
  s.samplesPerPixel = 4;
  for (double bad : {-0.1, 2.0, std::nan("")}) {
    s.noiseThreshold = bad;
    CHECK_THROWS_WITH(tracer.render(camera(), s), Catch::Matchers::Contains("noise threshold"));
  }
}

TEST_CASE("RayGenerator: the rays a camera's basis gives, computed once per render, bit for bit, and as affine maps", "[render][camera]") {
  // The pinhole model written out per ray, as the tracer once did: the generator that
  // hoists the basis and the tangent must give the very same bits (the pictures stay).
  const auto perRay = [](const render::Camera& c, double x, double y, int w, int h) {
    const Vec3 f = (c.target - c.eye).normalized();
    const Vec3 r = f.cross(c.up).normalized(), u = r.cross(f);
    const double aspect = static_cast<double>(w) / h, sx = 2.0 * x / w - 1.0, sy = 1.0 - 2.0 * y / h;
    if (c.orthographic()) return render::Ray{c.eye + r * (sx * 0.5 * c.orthoHeight * aspect) + u * (sy * 0.5 * c.orthoHeight), f};
    const double t = std::tan(0.5 * c.fovDegrees * M_PI / 180.0);
    return render::Ray{c.eye, (f + r * (sx * t * aspect) + u * (sy * t)).normalized()};
  };
  for (double ortho : {0.0, 3.0}) {
    render::Camera c = camera();
    c.orthoHeight = ortho;
    const render::RayGenerator g(c, 97, 61);
    for (double x : {0.0, 0.5, 13.37, 96.99})
      for (double y : {0.0, 30.5, 60.75}) {
        const render::Ray a = g.through(x, y), b = perRay(c, x, y, 97, 61);
        CHECK(a.origin == b.origin);
        CHECK(a.direction == b.direction);
        // The affine form the tracer builds its single-precision rays from: the same ray.
        const render::RayGenerator::Affine f = g.affine();
        CHECK((f.origin0 + x * f.originX + y * f.originY - a.origin).norm() < 1e-12);
        CHECK((f.direction0 + x * f.directionX + y * f.directionY).normalized().dot(a.direction) > 1.0 - 1e-14);
      }
  }
}

TEST_CASE("Camera: project inverts rayThrough, perspective and orthographic", "[render][camera]") {
  for (double ortho : {0.0, 3.0}) {
    render::Camera c = camera();
    c.orthoHeight = ortho;
    const render::Ray r = c.rayThrough(17.5, 9.25, 64, 48);
    const Vec3 p = r.origin + 2.0 * r.direction;
    const Vec3 back = c.project(p, 64, 48);
    CHECK_THAT(back.x(), WithinAbs(17.5, 1e-9));
    CHECK_THAT(back.y(), WithinAbs(9.25, 1e-9));
  }
}

TEST_CASE("RayTracer: a render stops between tiles once it is cancelled, and a later one is unaffected", "[render]") {
  const render::RayTracer tracer(smallFigure());
  render::RenderSettings s;
  s.width = 128;
  s.height = 96;  // 48 tiles of 16 x 16
  s.samplesPerPixel = 1;
  s.threads = 2;
  int polls = 0;
  s.cancelled = [&] { return ++polls >= 3; };
  CHECK_THROWS_AS(tracer.render(camera(), s), render::RenderCancelled);
  CHECK(polls < 48);  // stopped early, not after every tile
  render::RenderSettings plain = s;
  plain.cancelled = nullptr;
  const auto full = tracer.render(camera(), plain).toSrgb8();
  plain.cancelled = [] { return false; };
  CHECK(tracer.render(camera(), plain).toSrgb8() == full);
}

TEST_CASE("RayTracer: an error in a worker thread comes out of the render, not std::terminate", "[render][robust]") {
  // Once "terminate called without an active exception" when a thread could not go on.
  const render::RayTracer tracer(smallFigure());
  const render::RenderSettings s = smallImage(1, 4);
  int calls = 0;
  const render::Progress failing = [&](double) {
    if (++calls == 3) throw std::runtime_error("progress sink closed");
  };
  CHECK_THROWS_WITH(tracer.render(camera(), s, failing), "progress sink closed");
  // And the tracer is still usable afterwards.
  CHECK(tracer.render(camera(), s).width() == 64);
}
