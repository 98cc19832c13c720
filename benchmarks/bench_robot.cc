// Cost of one 30 ms control step of the physics arm. Run: build/bin/acrl-bench-robot
#include <benchmark/benchmark.h>

#include "core/random/rng.h"
#include "core/robot/kinematic_arm.h"
#include "core/robot/simbody_arm.h"
#include "core/task/joint_range.h"
#include "core/task/trajectory.h"

namespace acrl {
namespace {

// Commands like a learning agent's: random displacements of up to 0.1 rad a step, clamped to
// the joint range; the right elbow follows the study trajectory.
template <typename ArmType>
void runSteps(benchmark::State& state, ArmType& arm) {
  Rng rng(1, RngStream::kAgent);
  const TrajectoryConfig trajectory;
  const JointRange joint;
  arm.reset(0.35, 0.35);
  double command = 0.35;
  std::int64_t k = 0;
  for (auto _ : state) {
    command = joint.clamp(command + 0.1 * (2 * rng.uniform() - 1));
    arm.step(command, targetAngle(trajectory, k++));
    benchmark::DoNotOptimize(arm.leftAngle());
  }
  state.SetItemsProcessed(state.iterations());
}

// A SimbodyArm that counts its integrator steps and Simbody realisations, for the means per
// control step.
struct CountingSimbodyArm {
  SimbodyArm arm{ArmModel::nao()};
  long substeps = 0, realizations = 0, steps = 0;
  void reset(double l, double r) { arm.reset(l, r); }
  void step(double l, double r) {
    arm.step(l, r);
    substeps += arm.lastSubsteps();
    realizations += arm.lastRealizations();
    ++steps;
  }
  double leftAngle() const { return arm.leftAngle(); }
};

void BM_SimbodyArmStep(benchmark::State& state) {
  CountingSimbodyArm arm;
  runSteps(state, arm);
  state.counters["substeps"] = double(arm.substeps) / std::max(1L, arm.steps);
  state.counters["realizations"] = double(arm.realizations) / std::max(1L, arm.steps);
}
BENCHMARK(BM_SimbodyArmStep)->Unit(benchmark::kMicrosecond);

void BM_KinematicArmStep(benchmark::State& state) {
  KinematicArm arm;
  runSteps(state, arm);
}
BENCHMARK(BM_KinematicArmStep);

}  // namespace
}  // namespace acrl

BENCHMARK_MAIN();
