// Large-deflection solves per second (fact/large_deflection.h): the Fig. 10 robot at its
// 9.3 psi load from rest, a warm-started 50-step sweep up to it, and the six-rod hexapod;
// then the cost against rod discretisation (RK4 steps per rod), and against the number of
// legs, up to 10,000.
//
// Baseline, measured in the same run: the linear FACT analysis of the same robot (K_TW,
// PFS, AFS and its Eq. (10) twist), the model the large one stands beside. Compare the
// ratio of the two, not absolute times, across machines.

#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "fact/analysis.h"
#include "fact/large_deflection.h"
#include "support/paper_mechanisms.h"

namespace {

using namespace fact;

// The blocked axial force of TCA (1) whose large-deflection rotation is the FEA's 0.3693
// rad at 9.3 psi (the Fig. 10 scene's calibration, matched on this model).
constexpr double kBlocked93 = 1.8704 * testing::kPoundForce;

RobotLoading axialOnLeg1(const Mechanism& m, const RobotRods& rods, double f) {
  RobotLoading l = RobotLoading::none(rods.rods.size());
  addLoad(l, m, rods, 0, 0, f);
  return l;
}

// Solves of `load` from rest, timed; the last one's report.
RobotSolveReport timeFromRest(benchmark::State& state, LargeDeflectionSolver& solver, const RobotLoading& load) {
  RobotSolveReport r;
  for (auto _ : state) {
    solver.reset();
    r = solver.solve(load);
    benchmark::DoNotOptimize(solver.equilibrium().stage);
  }
  if (!r.converged) state.SkipWithError(r.message.c_str());
  state.counters["newton_iterations"] = r.iterations;
  return r;
}

void solveFromRest(benchmark::State& state, const Mechanism& m, int segments) {
  const RobotRods rods = robotRods(m, segments);
  LargeDeflectionSolver solver(rods);
  const RobotSolveReport r = timeFromRest(state, solver, axialOnLeg1(m, rods, kBlocked93));
  state.counters["solves/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["load_steps"] = r.loadSteps;
}

void BM_Fig10_LargeFromRest(benchmark::State& state) { solveFromRest(state, testing::fig10Robot(), static_cast<int>(state.range(0))); }
BENCHMARK(BM_Fig10_LargeFromRest)->Arg(12)->Arg(24)->Arg(48)->Arg(96)->Unit(benchmark::kMillisecond);

void BM_Hexapod_LargeFromRest(benchmark::State& state) { solveFromRest(state, testing::hexapod(), static_cast<int>(state.range(0))); }
BENCHMARK(BM_Hexapod_LargeFromRest)->Arg(24)->Unit(benchmark::kMillisecond);

void BM_Fig10_LargeSweep50Warm(benchmark::State& state) {
  const Mechanism m = testing::fig10Robot();
  const RobotRods rods = robotRods(m, 24);
  LargeDeflectionSolver solver(rods);
  bool ok = true;
  for (auto _ : state) {
    solver.reset();
    for (int k = 1; k <= 50; ++k) ok = solver.solve(axialOnLeg1(m, rods, kBlocked93 * k / 50.0)).converged && ok;
    benchmark::DoNotOptimize(solver.equilibrium().stage);
  }
  if (!ok) state.SkipWithError("a sweep step did not converge");
  state.counters["sweeps/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Fig10_LargeSweep50Warm)->Unit(benchmark::kMillisecond);

// A robot of many legs: n wires, 50 mm long, leaning inward on a 25 mm circle, the stage
// pushed sideways and twisted, so that every wire bends. The Newton
// system is solved by its Schur complement (fact/arrowhead.h): the cost grows with n, not
// n^3 as the dense LU's did (1,000 legs once took over 300 s and 881 MB).
Mechanism manyLegs(int n) {
  Mechanism m;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    const Vec3 base(0.025 * std::cos(a), 0.025 * std::sin(a), 0.0), top(0.02 * std::cos(a + 0.1), 0.02 * std::sin(a + 0.1), 0.05);
    m.constraints.push_back(testing::wire("w" + std::to_string(i), base, top));
  }
  return m;
}

void BM_ManyLegs_LargeFromRest(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Mechanism m = manyLegs(n);
  const RobotRods rods = robotRods(m, 24);
  RobotLoading load = RobotLoading::none(rods.rods.size());
  // Per leg 0.75 N sideways and 0.01 N m of twist: the stage turns by about 3 deg.
  load.follower = Wrench(Vec3(0.75 * n, 0, 0), Vec3(0, 0, 0.01 * n));
  LargeDeflectionSolver solver(rods);
  const RobotSolveReport r = timeFromRest(state, solver, load);
  state.counters["legs"] = n;
  state.counters["load_steps"] = r.loadSteps;
  state.counters["stage_turn_deg"] = rotationLog(solver.equilibrium().stage.rotation()).norm() * 180 / M_PI;
}
BENCHMARK(BM_ManyLegs_LargeFromRest)->Arg(10)->Arg(100)->Arg(1000)->Arg(10000)->Iterations(1)->Unit(benchmark::kSecond);

// The baseline: the linear analysis and the Eq. (10) twist of the same load.
void linearBaseline(benchmark::State& state, const Mechanism& m) {
  for (auto _ : state) {
    const Analysis a = analyze(m);
    benchmark::DoNotOptimize(a.afs.loads.front().twist * kBlocked93);
  }
  state.counters["solves/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
void BM_Fig10_LinearBaseline(benchmark::State& state) { linearBaseline(state, testing::fig10Robot()); }
BENCHMARK(BM_Fig10_LinearBaseline)->Unit(benchmark::kMillisecond);
void BM_Hexapod_LinearBaseline(benchmark::State& state) { linearBaseline(state, testing::hexapod()); }
BENCHMARK(BM_Hexapod_LinearBaseline)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
