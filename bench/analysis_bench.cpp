// Design evaluations per second: assemble K_TW (Eq. (2)-(9)), the PFS, the AFS
// (Eq. (10)-(14)) and one Eq. (16) solve, for a three-leg and a six-leg mechanism.
//
// Baseline, measured in the same run: the same evaluation written literally from the
// paper with dynamic-size matrices and explicit inverses (S^-1 and N^-1 by inversion,
// the kernel by full-pivot LU, Eq. (16) through the normal equations). Compare the
// "designs/s (wall)" counters of the two, not absolute times, across machines; every rate
// is per wall-clock second, for one thread and for two.

#include <benchmark/benchmark.h>

#include <Eigen/Dense>

#include <chrono>

#include "fact/analysis.h"
#include "fact/synthesis.h"
#include "support/paper_mechanisms.h"

namespace {

using namespace fact;

// The optimised path: exactly what `factstudio analyze` runs, minus classification.
double evaluate(const Mechanism& m, const Twist& desired) {
  std::vector<Stiffness> each;
  const Stiffness K = systemStiffness(m, &each);
  const FreedomSpace pfs = passiveFreedomSpace(m);
  const ActiveFreedomSpace afs = activeFreedomSpace(m, each, K);
  const LoadSolution s = solveLoads(afs, desired);
  return s.magnitudes.sum() + pfs.dimension();
}

// The literal version.
double evaluateLiterally(const Mechanism& m, const Twist& desired) {
  using Eigen::MatrixXd;
  using Eigen::VectorXd;
  MatrixXd Delta = MatrixXd::Zero(6, 6);
  Delta.topRightCorner(3, 3).setIdentity();
  Delta.bottomLeftCorner(3, 3).setIdentity();
  std::vector<MatrixXd> Ks;
  MatrixXd K = MatrixXd::Zero(6, 6);
  MatrixXd lines(6, static_cast<Eigen::Index>(m.constraints.size()));
  for (std::size_t i = 0; i < m.constraints.size(); ++i) {
    const Constraint& c = m.constraints[i];
    const MatrixXd N = wireFrameMatrix(c.stageEnd, frameAroundAxis(c.axis()));
    const MatrixXd S = wireCompliance(c.length(), c.section);
    Ks.push_back(N * Delta * S.inverse() * N.inverse());
    K += Ks.back();
    lines.col(static_cast<Eigen::Index>(i)) = c.constraintLine().vector();
  }
  const MatrixXd pfs = (lines.transpose() * Delta).fullPivLu().kernel();
  MatrixXd T(6, static_cast<Eigen::Index>(m.constraints.size()));
  for (std::size_t i = 0; i < m.constraints.size(); ++i)
    T.col(static_cast<Eigen::Index>(i)) = (K - Ks[i]).inverse() * m.constraints[i].loadWrench(0).vector();
  const VectorXd f = (T.transpose() * T).inverse() * T.transpose() * desired.vector();
  return f.sum() + static_cast<double>(pfs.cols());
}

// Designs per wall-clock second: each thread counts its own designs over its own wall
// time, and the counters of the threads add up (Google Benchmark sums them), so with two
// threads it is what both cores deliver together.
void countWall(benchmark::State& state, std::chrono::steady_clock::time_point start, const char* name = "designs/s (wall)") {
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  state.counters[name] = seconds > 0 ? static_cast<double>(state.iterations()) / seconds : 0.0;
}

template <double (*Evaluate)(const Mechanism&, const Twist&)>
void run(benchmark::State& state, const Mechanism& m, const Twist& desired) {
  double sink = 0.0;
  const auto start = std::chrono::steady_clock::now();
  for (auto _ : state) {
    sink += Evaluate(m, desired);
    benchmark::DoNotOptimize(sink);
  }
  countWall(state, start);
}

const Mechanism kThreeLeg = testing::fig10Robot();
const Mechanism kSixLeg = testing::stewartPlatform();
const Twist kUp = Twist::translation(Vec3(0, 0, 1e-4));

void ThreeLeg(benchmark::State& s) { run<evaluate>(s, kThreeLeg, kUp); }
void ThreeLegLiteralBaseline(benchmark::State& s) { run<evaluateLiterally>(s, kThreeLeg, kUp); }
void SixLeg(benchmark::State& s) { run<evaluate>(s, kSixLeg, kUp); }
void SixLegLiteralBaseline(benchmark::State& s) { run<evaluateLiterally>(s, kSixLeg, kUp); }
void ThreeLegFullAnalysis(benchmark::State& state) {
  const auto start = std::chrono::steady_clock::now();
  for (auto _ : state) benchmark::DoNotOptimize(analyze(kThreeLeg).dof());
  countWall(state, start);
}

// Synthesis (Sec. 4) of whole requests: every candidate placed, built and tuned. Each
// tuning step is a design evaluation, so compare "requests/s" with "designs/s" above.
void SynthesizeExample1(benchmark::State& state) {
  const std::vector<Twist> desired{Twist::rotation(Vec3(0, 0, 0.025), Vec3::UnitX(), 1.0), Twist::translation(Vec3::UnitZ())};
  const auto start = std::chrono::steady_clock::now();
  for (auto _ : state) benchmark::DoNotOptimize(synthesize(desired).candidates.size());
  countWall(state, start, "requests/s (wall)");
}
void SynthesizeThreeWireRoundTrip(benchmark::State& state) {
  const std::vector<Twist> desired = analyze(testing::threeWires()).afs.span.basis;
  const auto start = std::chrono::steady_clock::now();
  for (auto _ : state) benchmark::DoNotOptimize(synthesize(desired).candidates.size());
  countWall(state, start, "requests/s (wall)");
}

// One thread and two (independent designs on both cores), each beside its baseline.
BENCHMARK(ThreeLeg)->Threads(1)->Threads(2)->UseRealTime();
BENCHMARK(ThreeLegLiteralBaseline)->Threads(1)->Threads(2)->UseRealTime();
BENCHMARK(SixLeg)->Threads(1)->Threads(2)->UseRealTime();
BENCHMARK(SixLegLiteralBaseline)->Threads(1)->Threads(2)->UseRealTime();
BENCHMARK(ThreeLegFullAnalysis)->UseRealTime();
BENCHMARK(SynthesizeExample1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(SynthesizeThreeWireRoundTrip)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
