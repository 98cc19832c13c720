// Speed of the engine: tile coding, one agent update, one run step, a whole kinematic run, the
// per-step CSV and its numbers, and the paper's simulated study (2 conditions × 30 runs).
// Run: build/bin/acrl-bench-core
#include <charconv>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "core/batch/batch_runner.h"
#include "core/io/content_hash.h"
#include "core/io/number_format.h"
#include "core/io/text_buffer.h"
#include "core/robot/kinematic_arm.h"
#include "core/signals/feedback_source.h"
#include "core/signals/simulated_emg.h"
#include "core/study/learner_config.h"
#include "core/study/run.h"
#include "core/study/step_record.h"

namespace acrl {
namespace {

void BM_TileCoding(benchmark::State& state) {
  TileCoder tiles;
  std::vector<int> x(static_cast<std::size_t>(tiles.numActive()));
  double s0 = 0.1, s1 = 0.7;
  for (auto _ : state) {
    tiles.activeFeatures(s0, s1, x.data());
    benchmark::DoNotOptimize(x.data());
    s0 = s0 > 0.9 ? 0.1 : s0 + 0.0123;  // move around so the branch predictor cannot learn it
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_TileCoding);

// One Algorithm 1 update (policy at s, then the learning step), replaying the feature vectors
// of a real sim(C) run, so the trace population is the one the agent really carries.
void BM_AgentStep(benchmark::State& state) {
  Parameters p;
  p.steps = 4000;
  const RunResult run = simulateRun(p, *findCondition("simC"), 1);
  TileCoder tiles(p.tiles);
  const int m = tiles.numActive();
  std::vector<std::vector<int>> xs;
  for (const StepRecord& r : run.records)
    xs.push_back(tiles.activeFeatures(r.emg, p.task.joint.normalise(r.learnerRad)));
  ActorCritic agent(learnerConfig(p));
  std::size_t t = 0;
  for (auto _ : state) {
    const std::size_t next = (t + 1) % xs.size();
    const Policy pi = agent.policy(xs[t].data(), m);
    benchmark::DoNotOptimize(agent.update(xs[t].data(), m, run.records[t].action, pi,
                                          run.records[t].rewardTotal, xs[next].data(), m));
    t = next;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_AgentStep);

// Run::step: agent + kinematic task + simulated EMG, in the middle of a run.
void BM_RunStep(benchmark::State& state) {
  Parameters p;
  p.steps = 100000000;  // the largest run validate() accepts: more than any benchmark takes
  KinematicArm arm;
  SimulatedEmg emg(p.emg, p.task.trajectory, 1);
  NoFeedback none;
  Run run(p, arm, emg, none, 1);
  for (int i = 0; i < 5000; ++i) run.step();  // past the first windows
  for (auto _ : state) benchmark::DoNotOptimize(run.step());
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_RunStep);

// A whole 10400-step sim(C) run with the kinematic arm, metrics included. Items = steps.
void BM_KinematicRun(benchmark::State& state) {
  const Parameters p;
  std::uint64_t seed = 1;
  for (auto _ : state) benchmark::DoNotOptimize(simulateRun(p, *findCondition("simC"), seed++));
  state.SetItemsProcessed(state.iterations() * p.steps);
}
BENCHMARK(BM_KinematicRun)->Unit(benchmark::kMillisecond);

// The per-step CSV of one whole 10400-step sim(C+F) run, written as a batch writes it
// (appendStepRecordsCsv into a buffer kept for many runs): bytes of text.
void BM_StepRecordsCsv(benchmark::State& state) {
  const Parameters p;
  const RunResult run = simulateRun(p, *findCondition("simCF"), 1);
  TextBuffer text;
  for (auto _ : state) {
    text.clear();
    appendStepRecordsCsv(text, run.records);
    benchmark::DoNotOptimize(text.view().data());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
}
BENCHMARK(BM_StepRecordsCsv)->Unit(benchmark::kMillisecond);

// The shortest round-trip text of a run's numbers of many digits (its learner angles, errors,
// actions, mu, sigma and TD errors): writeManyDigits (0), which the per-step writer uses, and
// std::to_chars (1), the reference it is tested against. Items = numbers.
void BM_ShortestDigits(benchmark::State& state) {
  const RunResult run = simulateRun(Parameters(), *findCondition("simCF"), 1);
  std::vector<double> values;
  for (const StepRecord& r : run.records)
    for (const double v : {r.learnerRad, r.errorRad, r.action, r.mu, r.sigma, r.delta})
      values.push_back(v);
  std::vector<char> text(values.size() * (kDoubleRoom + 1));
  const bool reference = state.range(0) == 1;
  for (auto _ : state) {
    char* p = text.data();
    for (const double v : values) {
      p = reference ? std::to_chars(p, p + kMaxDoubleChars, v).ptr : writeManyDigits(p, v);
      *p++ = ',';
    }
    benchmark::DoNotOptimize(text.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * values.size()));
}
BENCHMARK(BM_ShortestDigits)->Arg(0)->Arg(1)->ArgName("to_chars");

// The manifest's hash of one run's per-step CSV (about 2 MB): ContentHash (lanes64), and the
// FNV-1a of earlier manifests, which --force still checks in their folders.
void BM_ManifestHash(benchmark::State& state) {
  const Parameters p;
  const std::string text = stepRecordsCsv(simulateRun(p, *findCondition("simCF"), 1).records);
  const bool lanes = state.range(0) == 1;
  for (auto _ : state)
    benchmark::DoNotOptimize(lanes ? ContentHash::of(text) : fnv1a64(text.data(), text.size()));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
}
BENCHMARK(BM_ManifestHash)->Arg(1)->Arg(0)->ArgName("lanes64")->Unit(benchmark::kMillisecond);

// The paper's simulated study: sim(C) and sim(C+F), 30 runs each, the output folder committed.
// Arguments: worker threads, and whether the per-run CSVs are written (1) or not (0, --no-steps).
void BM_Batch(benchmark::State& state) {
  BatchOptions o;
  o.conditions = {findCondition("simC"), findCondition("simCF")};
  o.runs = 30;
  o.jobs = static_cast<int>(state.range(0));
  o.writeSteps = state.range(1) != 0;
  o.outDir = std::filesystem::temp_directory_path() / "acrl-bench-batch";
  o.force = true;
  for (auto _ : state) benchmark::DoNotOptimize(runBatch(o));
  std::filesystem::remove_all(o.outDir);
  state.SetItemsProcessed(state.iterations() * 60 * o.params.steps);
}
BENCHMARK(BM_Batch)
    ->ArgsProduct({{1, 2}, {1, 0}})
    ->ArgNames({"jobs", "steps"})
    ->Unit(benchmark::kSecond)
    ->Iterations(2)
    ->UseRealTime();

}  // namespace
}  // namespace acrl

BENCHMARK_MAIN();
