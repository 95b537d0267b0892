// Inverse kinematics of the 7-DOF Panda arm from the mid-limit pose to the seeded flange targets of
// bench_targets.h: Articulate's position-only and full-pose solves, and KDL's LMA on the same poses.
//
// Every IK benchmark runs exactly one solve per target (Iterations = kArmTargetCount), so the success
// counters of Articulate and KDL are rates over the very same 1000 problems.
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cstddef>
#include <vector>

#include "articulate/problems/ik.h"
#include "bench_targets.h"

#ifdef ARTICULATE_HAVE_KDL
#include "kdl_peer.h"
#endif

namespace articulate_bench {
namespace {

/// One single-target problem per arm target, built before timing so the loop does not allocate.
std::vector<std::vector<articulate::IkTarget>> flangeProblems(bool constrainOrientation) {
  const int flange = pandaSkeleton().effectorIndex("flange");
  std::vector<std::vector<articulate::IkTarget>> problems;
  for (const ArmTarget& target : armTargets()) {
    if (constrainOrientation)
      problems.push_back({articulate::IkTarget::atPose(flange, target.flange.translation(),
                                                       Eigen::Quaterniond(target.flange.linear()))});
    else
      problems.push_back({articulate::IkTarget::atPosition(flange, target.flange.translation())});
  }
  return problems;
}

/// Runs one Articulate solve per iteration, cycling through `problems` from the rest (mid-limit)
/// pose, and reports per solve: success (reached and within limits), attempts, solverIterations
/// (summed over attempts) and startDistance (|result - start|, radians: minimal change).
// `percentiles`: also time each solve (two clock reads, ~40 ns) and report the median and the 99th
// percentile of the solve times (counters p50Us, p99Us; wall time, microseconds).
void runArticulateArm(benchmark::State& state, const std::vector<std::vector<articulate::IkTarget>>& problems,
                      const articulate::IkOptions& options, bool percentiles = false) {
  const articulate::Skeleton& arm = pandaSkeleton();
  articulate::IkSolver solver(arm);
  articulate::IkResult result;
  const Eigen::VectorXd start = arm.restPose();
  solver.solve(problems[0], start, options, result);  // sizes the workspaces and the result
  double successes = 0.0, attempts = 0.0, iterations = 0.0, distance = 0.0;
  std::vector<double> times;
  if (percentiles) times.reserve(static_cast<std::size_t>(state.max_iterations));
  std::size_t i = 0;
  for (auto _ : state) {
    const auto begin =
        percentiles ? std::chrono::steady_clock::now() : std::chrono::steady_clock::time_point();
    solver.solve(problems[i], start, options, result);
    if (percentiles)
      times.push_back(
          std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - begin).count());
    benchmark::DoNotOptimize(result.dofs.data());
    benchmark::ClobberMemory();
    if (result.reached && arm.withinLimits(result.dofs)) successes += 1.0;
    attempts += result.attempts;
    iterations += result.totalIterations;
    distance += (result.dofs - start).norm();
    i = i + 1 == problems.size() ? 0 : i + 1;
  }
  state.counters["success"] = benchmark::Counter(successes, benchmark::Counter::kAvgIterations);
  state.counters["attempts"] = benchmark::Counter(attempts, benchmark::Counter::kAvgIterations);
  state.counters["solverIterations"] = benchmark::Counter(iterations, benchmark::Counter::kAvgIterations);
  state.counters["startDistance"] = benchmark::Counter(distance, benchmark::Counter::kAvgIterations);
  if (!percentiles || times.empty()) return;
  std::sort(times.begin(), times.end());
  state.counters["p50Us"] = times[times.size() / 2];
  state.counters["p99Us"] = times[times.size() * 99 / 100];
}

/// Articulate: flange position only (3 constraints, 7 DOFs), default options with 10 restarts.
void BM_PositionIk7_Articulate(benchmark::State& state) {
  const std::vector<std::vector<articulate::IkTarget>> problems = flangeProblems(false);
  articulate::IkOptions options;
  options.restarts = 10;
  runArticulateArm(state, problems, options);
}
BENCHMARK(BM_PositionIk7_Articulate)->Unit(benchmark::kMicrosecond)->Iterations(kArmTargetCount);

/// Articulate: full flange pose at tolerance kPoseTolerance, hard limits, with the given iteration
/// limit per attempt and number of restarts.
void BM_PoseIk7_Articulate(benchmark::State& state, int maxIterations, int restarts) {
  const std::vector<std::vector<articulate::IkTarget>> problems = flangeProblems(true);
  articulate::IkOptions options;
  options.tolerance = kPoseTolerance;
  options.hardLimits = true;
  options.maxIterations = maxIterations;
  options.restarts = restarts;
  runArticulateArm(state, problems, options);
}
BENCHMARK_CAPTURE(BM_PoseIk7_Articulate, iter30_restarts25, 30, 25)
    ->Unit(benchmark::kMicrosecond)
    ->Iterations(kArmTargetCount);
BENCHMARK_CAPTURE(BM_PoseIk7_Articulate, iter100_restarts0, 100, 0)
    ->Unit(benchmark::kMicrosecond)
    ->Iterations(kArmTargetCount);

/// Articulate: full flange pose with every option at its default (what a new user gets).
void BM_PoseIk7_Articulate_Defaults(benchmark::State& state) {
  const std::vector<std::vector<articulate::IkTarget>> problems = flangeProblems(true);
  runArticulateArm(state, problems, articulate::IkOptions(), true);
}
BENCHMARK(BM_PoseIk7_Articulate_Defaults)->Unit(benchmark::kMicrosecond)->Iterations(kArmTargetCount);

/// Articulate: full flange pose with defaults but IkOptions::slideToStart off: a restart's own
/// solution is returned, not slid back toward the start (issue 9's raw-speed goal).
void BM_PoseIk7_Articulate_NoSlide(benchmark::State& state) {
  const std::vector<std::vector<articulate::IkTarget>> problems = flangeProblems(true);
  articulate::IkOptions options;
  options.slideToStart = false;
  runArticulateArm(state, problems, options, true);
}
BENCHMARK(BM_PoseIk7_Articulate_NoSlide)->Unit(benchmark::kMicrosecond)->Iterations(kArmTargetCount);

/// Articulate: flange position only, every option at its default.
void BM_PositionIk7_Articulate_Defaults(benchmark::State& state) {
  const std::vector<std::vector<articulate::IkTarget>> problems = flangeProblems(false);
  runArticulateArm(state, problems, articulate::IkOptions());
}
BENCHMARK(BM_PositionIk7_Articulate_Defaults)->Unit(benchmark::kMicrosecond)->Iterations(kArmTargetCount);

#ifdef ARTICULATE_HAVE_KDL

/// KDL: ChainIkSolverPos_LMA (500 iterations, no joint limits, no restarts) from the mid-limit pose.
/// `success` counts solves whose position and angle errors are both within kPoseTolerance;
/// `successWithinLimits` those that are also inside the Panda limits.
void BM_PoseIk7_Kdl(benchmark::State& state) {
  const std::vector<ArmTarget>& targets = armTargets();
  KdlPandaPeer peer;
  const Eigen::VectorXd start = pandaSkeleton().restPose();
  Eigen::VectorXd q(peer.dofCount());
  peer.solvePose(targets[0].flange, start, q, kPoseTolerance, kPoseTolerance);  // builds the LMA solver
  double successes = 0.0, withinLimits = 0.0;
  std::size_t i = 0;
  for (auto _ : state) {
    const bool ok = peer.solvePose(targets[i].flange, start, q, kPoseTolerance, kPoseTolerance);
    benchmark::DoNotOptimize(q.data());
    benchmark::ClobberMemory();
    if (ok) {
      successes += 1.0;
      if (KdlPandaPeer::withinLimits(q)) withinLimits += 1.0;
    }
    i = i + 1 == targets.size() ? 0 : i + 1;
  }
  state.counters["success"] = benchmark::Counter(successes, benchmark::Counter::kAvgIterations);
  state.counters["successWithinLimits"] =
      benchmark::Counter(withinLimits, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_PoseIk7_Kdl)->Unit(benchmark::kMicrosecond)->Iterations(kArmTargetCount);

#endif  // ARTICULATE_HAVE_KDL

}  // namespace
}  // namespace articulate_bench
