// Entry point of the benchmark binary. A custom main (instead of BENCHMARK_MAIN) records in the
// report's context whether the KDL peer was compiled in and which seeded inputs were used, so a
// pasted result table is self-describing.
#include <benchmark/benchmark.h>

#include <string>

#include "bench_targets.h"

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
#ifdef ARTICULATE_HAVE_KDL
  benchmark::AddCustomContext("kdl_peer", "orocos-kdl ChainIkSolverPos_LMA");
#else
  benchmark::AddCustomContext("kdl_peer", "not built (liborocos-kdl-dev missing)");
#endif
  benchmark::AddCustomContext("arm_targets", std::to_string(articulate_bench::kArmTargetCount) +
                                                 " uniform in-limit Panda poses, seed " +
                                                 std::to_string(articulate_bench::kArmSeed));
  benchmark::AddCustomContext("humanoid_cases", std::to_string(articulate_bench::kHumanoidCaseCount) +
                                                    " perturbed example poses, seed " +
                                                    std::to_string(articulate_bench::kHumanoidSeed));
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
