// Whole-body IK of the 53-DOF humanoid: five position targets (head, hands, feet) taken from
// perturbed example poses, solved from the unperturbed example as a warm start.
#include <benchmark/benchmark.h>

#include <cstddef>
#include <vector>

#include "articulate/presets/presets.h"
#include "articulate/problems/ik.h"
#include "bench_targets.h"

namespace articulate_bench {
namespace {

/// Articulate with default IkOptions (Levenberg-Marquardt, hard limits, tolerance 1e-5).
/// Runs exactly one solve per case; `success` is the fraction with every target reached within limits.
void BM_HumanoidIk5_Articulate(benchmark::State& state) {
  const articulate::Skeleton& body = humanoidSkeleton();
  const std::vector<HumanoidCase>& cases = humanoidCases();
  if (cases.size() != static_cast<std::size_t>(kHumanoidCaseCount)) {
    state.SkipWithError("humanoidExamplePoses() no longer returns kHumanoidExampleCount poses");
    return;
  }
  articulate::IkSolver solver(body);
  const articulate::IkOptions options;
  articulate::IkResult result;
  solver.solve(cases[0].targets, cases[0].warmStart, options, result);  // sizes the workspaces
  double successes = 0.0, iterations = 0.0;
  std::size_t i = 0;
  for (auto _ : state) {
    solver.solve(cases[i].targets, cases[i].warmStart, options, result);
    benchmark::DoNotOptimize(result.dofs.data());
    benchmark::ClobberMemory();
    if (result.reached && body.withinLimits(result.dofs)) successes += 1.0;
    iterations += result.totalIterations;
    i = i + 1 == cases.size() ? 0 : i + 1;
  }
  state.counters["success"] = benchmark::Counter(successes, benchmark::Counter::kAvgIterations);
  state.counters["solverIterations"] = benchmark::Counter(iterations, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_HumanoidIk5_Articulate)->Unit(benchmark::kMicrosecond)->Iterations(kHumanoidCaseCount);

/// One solve per case with the demo's natural-posing settings: minimal change toward the rest pose
/// and the example pose prior, weight 1e-3 each, 30 iterations (the human scene's defaults). These
/// soft terms keep targets from being met exactly, so `success` is not counted; the counter
/// `solverIterations` shows the solve ends at its minimum, not at the cap.
void runNatural(benchmark::State& state, const std::vector<HumanoidCase>& cases) {
  const articulate::Skeleton& body = humanoidSkeleton();
  const articulate::PosePrior prior = articulate::humanoidExamplePrior(body);
  articulate::IkSolver solver(body);
  articulate::IkOptions options;
  options.maxIterations = 30;
  options.regularization = 1e-3;
  options.reference = body.restPose();
  options.naturalness.prior = &prior;
  options.naturalness.priorWeight = 1e-3;
  articulate::IkResult result;
  solver.solve(cases[0].targets, cases[0].warmStart, options, result);  // sizes the workspaces
  double iterations = 0.0, capped = 0.0;
  std::size_t i = 0;
  for (auto _ : state) {
    solver.solve(cases[i].targets, cases[i].warmStart, options, result);
    benchmark::DoNotOptimize(result.dofs.data());
    benchmark::ClobberMemory();
    iterations += result.totalIterations;
    if (result.summary.reason == articulate::TerminationReason::IterationLimit) capped += 1.0;
    i = i + 1 == cases.size() ? 0 : i + 1;
  }
  state.counters["solverIterations"] = benchmark::Counter(iterations, benchmark::Counter::kAvgIterations);
  state.counters["atIterationCap"] = benchmark::Counter(capped, benchmark::Counter::kAvgIterations);
}

/// The five targets of the perturbed examples, warm-started from the unperturbed example.
void BM_HumanoidIk5_Natural(benchmark::State& state) { runNatural(state, humanoidCases()); }
BENCHMARK(BM_HumanoidIk5_Natural)->Unit(benchmark::kMicrosecond)->Iterations(kHumanoidCaseCount);

/// Five targets of poses perturbed from the rest pose, solved from the rest pose: problems built from
/// public data only, which bench/wasm/run.mjs solves in WebAssembly for the WASM / native ratio.
void BM_HumanoidIk5_NaturalFromRest(benchmark::State& state) { runNatural(state, humanoidRestCases()); }
BENCHMARK(BM_HumanoidIk5_NaturalFromRest)->Unit(benchmark::kMicrosecond)->Iterations(kHumanoidRestCaseCount);

}  // namespace
}  // namespace articulate_bench
