// Study throughput: tolerance samples per second on the paper's Fig. 10 robot (6 motions),
// by the linear and the large-deflection model, on one thread and on every core. Baseline,
// measured in the same run: the same scene read, analysed and its motions computed
// directly (loadScene + analyze + computeMotions), with no study around it. The ratio of
// samples/s (one thread) to designs/s is what the study's way of reading a design costs or
// saves: it copies a tree parsed once and writes the perturbed values into it, where the
// direct path parses the file's text each time.

#include <benchmark/benchmark.h>

#include "app/model/motions.h"
#include "app/studies/study.h"
#include "app/studies/tolerance.h"
#include "fact/analysis.h"

namespace {

const std::string kScene = std::string(FACT_SOURCE_DIR) + "/scenes/fig10-tca-robot.yaml";

void Direct(benchmark::State& state, const char* model) {
  for (auto _ : state) {
    app::Scene scene = app::loadScene(kScene);
    app::ModelOverride{model, "", 0, ""}.applyTo(scene.model);
    const fact::Analysis a = fact::analyze(scene.mechanism);
    benchmark::DoNotOptimize(app::computeMotions(scene, a, scene.model));
  }
  state.counters["designs/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void Samples(benchmark::State& state, const char* model) {
  const app::Study study(kScene, {}, app::ModelOverride{model, "", 0, ""});
  app::ToleranceOptions o;
  o.specs = {app::parseTolerance("constraints[*].from=±0.02 in"), app::parseTolerance("constraints[*].diameter=±2%"), app::parseTolerance("materials.*.E=±5%")};
  o.quiet = true;
  o.threads = static_cast<int>(state.range(0));
  const std::size_t batch = 64;
  o.samples = batch;
  const app::ToleranceStudy t(study, o);
  for (auto _ : state) benchmark::DoNotOptimize(t.sampleLines(0, batch));
  state.counters["samples/s"] = benchmark::Counter(static_cast<double>(state.iterations() * batch), benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK_CAPTURE(Direct, linear, "linear")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(Samples, linear, "linear")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(Direct, large, "large")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(Samples, large, "large")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();
