// Rendering speed for the Fig. 10 view at 1280x720 on two threads, all wall-clock: the ray
// tracer at its defaults (16 samples at most, adaptive) and with 16 samples in every pixel
// (frames/s, and rays/s counting every camera, shadow and occlusion ray), the OSMesa
// rasterizer (frames/s), and Embree's traversal alone of the very rays the default render
// casts (RawTraversal). RayTracerFrame's rays/s over RawTraversal's is the share of the time
// the tracer spends in Embree; the rest is sampling and shading. Quality against time is
// bench/render_quality's job.

#include <benchmark/benchmark.h>


#include "app/output/figures.h"
#include "render/rasterizer.h"
#include "render/ray_tracer.h"

namespace {

struct Fixture {
  app::Scene scene = app::loadScene(FACT_SOURCE_DIR "/scenes/fig10-tca-robot.yaml");
  fact::Analysis analysis = fact::analyze(scene.mechanism);
  app::ViewSpec view = app::findView(scene, "fig10-robot");
  geometry::Figure figure = app::figureFor(scene, analysis, view);
  render::Camera camera = app::cameraFor(scene, view);
  render::RenderSettings settings = [] {
    render::RenderSettings s;
    s.width = 1280;
    s.height = 720;
    s.samplesPerPixel = 16;
    s.threads = 2;
    return s;
  }();
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

void tracerFrames(benchmark::State& state, const render::RenderSettings& settings) {
  Fixture& f = fixture();
  const render::RayTracer tracer(f.figure);
  std::uint64_t rays = 0;
  for (auto _ : state) {
    render::RenderStats stats;
    benchmark::DoNotOptimize(tracer.render(f.camera, settings, {}, &stats));
    rays += stats.rays;
  }
  state.counters["rays/s"] = benchmark::Counter(static_cast<double>(rays), benchmark::Counter::kIsRate);
  state.counters["frames/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void RayTracerFrame(benchmark::State& state) { tracerFrames(state, fixture().settings); }

void RayTracerFrameEveryPixel16(benchmark::State& state) {
  render::RenderSettings s = fixture().settings;
  s.noiseThreshold = 0.0;
  tracerFrames(state, s);
}

// The rays a default render casts (every camera, shadow and occlusion packet, logged once),
// traversed again by Embree with no shading, on the same two threads: what the tracer would
// reach if shading and sampling cost nothing.
void RawTraversal(benchmark::State& state) {
  Fixture& f = fixture();
  const render::RayTracer tracer(f.figure);
  static const render::RayLog log = [&] {
    render::RayLog l;
    tracer.render(f.camera, f.settings, {}, nullptr, &l);
    return l;
  }();
  const std::uint64_t perPass = log.rays();
  std::uint64_t rays = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(tracer.traverse(log, 2));
    rays += perPass;
  }
  state.counters["rays/s"] = benchmark::Counter(static_cast<double>(rays), benchmark::Counter::kIsRate);
}

void RasterizerFrame(benchmark::State& state) {
  Fixture& f = fixture();
  const render::Rasterizer raster(f.figure);
  for (auto _ : state) benchmark::DoNotOptimize(raster.render(f.camera, f.settings));
  state.counters["frames/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

BENCHMARK(RawTraversal)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(RayTracerFrame)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(RayTracerFrameEveryPixel16)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(RasterizerFrame)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
