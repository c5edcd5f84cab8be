// Workspace samples per second (app/model/workspace.h): Fig. 10's nine chambers and the
// hexapod's eighteen over their calibrations, each sample solved by the large model
// warm-started from its neighbour, on 1 and 2 threads (wall clock).
//
// Baseline, measured in the same run: the same samples solved cold, each from rest by load
// continuation (LargeDeflectionModel::solve, what `analyze --model large` does for one
// motion). The ratio of the two rates is the warm start's gain; compare ratios, not
// absolute rates, across machines.

#include <benchmark/benchmark.h>

#include <atomic>
#include <thread>

#include "app/model/workspace.h"
#include "app/scene/scene.h"
#include "fact/analysis.h"

namespace {

struct Robot {
  app::Scene scene;
  fact::Analysis analysis;
  app::WorkspaceOptions options;
  explicit Robot(const std::string& file, std::size_t samples)
      : scene(app::loadScene(std::string(FACT_SOURCE_DIR) + "/scenes/" + file)), analysis(fact::analyze(scene.mechanism)) {
    scene.model.model = app::MotionModel::Large;
    options.axes = app::workspaceAxes(scene, {});
    options.samples = samples;
    options.point = scene.mechanism.referencePoint;
  }
};

// Every block of `w` on `threads` threads, as the command solves them.
std::size_t solveAll(const app::Workspace& w, int threads) {
  std::atomic<std::size_t> next{0}, converged{0};
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t)
    pool.emplace_back([&] {
      const auto solver = w.solver();
      for (std::size_t b = next++; b < w.blocks(); b = next++)
        for (const app::WorkspaceSample& s : w.block(*solver, b)) converged += s.converged;
    });
  for (std::thread& t : pool) t.join();
  return converged;
}

void warm(benchmark::State& state, const std::string& file, std::size_t samples) {
  const Robot r(file, samples);
  const app::Workspace w(r.scene, r.analysis, r.scene.model, r.options);
  std::size_t converged = 0;
  for (auto _ : state) converged = solveAll(w, static_cast<int>(state.range(0)));
  if (converged != samples) state.SkipWithError("a sample did not converge");
  state.counters["samples/s"] = benchmark::Counter(static_cast<double>(samples * state.iterations()), benchmark::Counter::kIsRate);
}

// The first `count` samples of the same run, each solved from rest.
void cold(benchmark::State& state, const std::string& file, std::size_t count) {
  const Robot r(file, 10000);
  const app::Workspace w(r.scene, r.analysis, r.scene.model, r.options);
  app::LargeDeflectionModel model(r.scene, r.analysis, r.scene.model);
  std::vector<std::vector<app::LargeDeflectionModel::Term>> terms;
  for (std::size_t i = 0; i < count; ++i) {
    const Eigen::VectorXd v = w.values(i + w.corners());
    std::vector<app::LargeDeflectionModel::Term> t;
    for (std::size_t axis = 0; axis < r.options.axes.size(); ++axis) {
      const std::size_t leg = r.options.axes[axis].constraint, chamber = axis % 3;
      const double p0 = r.scene.tcas[leg].operatingPressure.value_or(0.0);
      const fact::PressureCalibration& cal = model.calibrationFor(leg);
      t.push_back({leg, chamber, r.scene.tcas[leg].chamberForce(chamber, cal.force(v[static_cast<Eigen::Index>(axis)]) - cal.force(p0))});
    }
    terms.push_back(t);
  }
  for (auto _ : state)
    for (const auto& t : terms) benchmark::DoNotOptimize(model.solve(t).equilibrium.stage);
  state.counters["samples/s"] = benchmark::Counter(static_cast<double>(count * state.iterations()), benchmark::Counter::kIsRate);
}

void BM_Fig10_Workspace10k_Warm(benchmark::State& state) { warm(state, "fig10-tca-robot.yaml", 10000); }
BENCHMARK(BM_Fig10_Workspace10k_Warm)->Arg(1)->Arg(2)->Iterations(3)->UseRealTime()->Unit(benchmark::kMillisecond);

void BM_Fig10_Workspace_ColdBaseline(benchmark::State& state) { cold(state, "fig10-tca-robot.yaml", 500); }
BENCHMARK(BM_Fig10_Workspace_ColdBaseline)->Iterations(2)->UseRealTime()->Unit(benchmark::kMillisecond);

void BM_Hexapod_Workspace4k_Warm(benchmark::State& state) { warm(state, "fig9-tca-hexapod.yaml", 4000); }
BENCHMARK(BM_Hexapod_Workspace4k_Warm)->Arg(1)->Arg(2)->Iterations(2)->UseRealTime()->Unit(benchmark::kMillisecond);

void BM_Hexapod_Workspace_ColdBaseline(benchmark::State& state) { cold(state, "fig9-tca-hexapod.yaml", 100); }
BENCHMARK(BM_Hexapod_Workspace_ColdBaseline)->Iterations(2)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
