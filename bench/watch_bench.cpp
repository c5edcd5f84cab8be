// `factstudio watch` latency: from saving the scene to preview.png written, for the
// paper's scenes, with the loop idle and with the loop busy ray tracing the previous save
// (which it abandons). Baseline, measured in the same run: loading, analysing and
// rasterizing the same preview directly, with no loop. The ratio is the loop's own cost
// (polling and page writing), and the absolute value is what a designer waits.

#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "app/output/figures.h"
#include "app/output/render_jobs.h"
#include "app/watch/watch.h"
#include "render/png.h"
#include "support/temp_dir.h"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string sceneFile(const std::string& name) { return std::string(FACT_SOURCE_DIR) + "/scenes/" + name + ".yaml"; }

bool contains(const std::string& file, const std::string& text) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str().find(text) != std::string::npos;
}

void DirectPreview(benchmark::State& state, const std::string& name) {
  testing::TempDir tmp;
  for (auto _ : state) {
    const app::Scene scene = app::loadScene(sceneFile(name));
    const fact::Analysis a = fact::analyze(scene.mechanism);
    const app::ViewSpec view = app::viewsOf(scene).front();
    app::RenderOptions ro;
    ro.size = "640x480";
    ro.spp = 1;
    render::writePng(app::renderFigure(scene, a, view, app::settingsFor(view, ro), true), tmp.file("preview.png"));
  }
  state.counters["previews/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void SaveToPreview(benchmark::State& state, const std::string& name, bool busy) {
  testing::TempDir tmp;
  const std::string scene = tmp.file("scene.yaml");
  fs::copy_file(sceneFile(name), scene);
  app::WatchOptions o;
  o.scenePath = scene;
  o.outDir = tmp.file("out");
  o.render.quiet = true;
  o.animations = false;
  std::atomic<bool> stop{false};
  std::thread loop([&] { app::watchScene(o, stop); });
  const std::string preview = o.outDir + "/preview.png", page = o.outDir + "/index.html";
  // Waits up to 60 s; a loop that never gets there is a failure, not a hang.
  const auto waitUntil = [](const auto& ready) {
    const auto end = Clock::now() + std::chrono::seconds(60);
    while (!ready())
      if (Clock::now() > end) return false;
      else std::this_thread::sleep_for(std::chrono::milliseconds(1));
    return true;
  };
  if (!waitUntil([&] { return fs::exists(page) && contains(page, "Up to date"); })) state.SkipWithError("the first pass never finished (see index.html)");
  int edit = 0;
  for (auto _ : state) {
    if (!busy && !waitUntil([&] { return contains(page, "Up to date"); })) {
      state.SkipWithError("a pass never finished");
      break;
    }
    const auto before = fs::last_write_time(preview);
    const auto t0 = Clock::now();
    std::ofstream(scene, std::ios::app) << "# edit " << ++edit << "\n";  // a save that changes the file
    if (!waitUntil([&] {
          std::error_code ec;
          return fs::last_write_time(preview, ec) != before;
        })) {
      state.SkipWithError("the preview was never redrawn");
      break;
    }
    state.SetIterationTime(std::chrono::duration<double>(Clock::now() - t0).count());
  }
  stop = true;
  loop.join();
}

}  // namespace

BENCHMARK_CAPTURE(DirectPreview, fig3, std::string("fig3-three-wires"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(SaveToPreview, fig3_idle, std::string("fig3-three-wires"), false)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(10);
BENCHMARK_CAPTURE(SaveToPreview, fig3_busy, std::string("fig3-three-wires"), true)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(10);
BENCHMARK_CAPTURE(DirectPreview, fig10, std::string("fig10-tca-robot"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(SaveToPreview, fig10_idle, std::string("fig10-tca-robot"), false)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(10);
BENCHMARK_CAPTURE(SaveToPreview, fig10_busy, std::string("fig10-tca-robot"), true)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(10);
BENCHMARK_CAPTURE(DirectPreview, fig9, std::string("fig9-tca-hexapod"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(SaveToPreview, fig9_idle, std::string("fig9-tca-hexapod"), false)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(5);

BENCHMARK_MAIN();
