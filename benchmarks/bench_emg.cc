// The EMG pipeline's throughput: offline over a whole recording, and one live sample at a time.
// items_per_second counts 200 Hz samples (the target is at least 1M/s offline).
#include <benchmark/benchmark.h>

#include <string>

#include "core/emg/emg_calibrator.h"
#include "core/emg/myo_readings_file.h"
#include "core/emg/recorded_emg_control.h"

namespace {

const acrl::EmgRecording& recording() {
  static const acrl::EmgRecording rec = acrl::readMyoReadingsFile(
      std::string(ACRL_SOURCE_DIR) + "/tests/data/myo-readings/21547-1/1.txt");
  return rec;
}

// the whole 60 s recording, looped to 100 000 steps (600 000 samples), per iteration
void BM_EmgOffline(benchmark::State& state) {
  const acrl::EmgPipelineConfig config;
  const acrl::EmgCalibration cal = acrl::calibrateFromRecording(recording(), config, 10.0);
  constexpr std::int64_t kSteps = 100000;
  for (auto _ : state) {
    const std::vector<double> signal =
        acrl::recordedControlSignal(recording(), config, cal, 0, kSteps, true);
    benchmark::DoNotOptimize(signal.data());
  }
  state.SetItemsProcessed(state.iterations() * kSteps * 6);
}
BENCHMARK(BM_EmgOffline)->Unit(benchmark::kMillisecond);

// the live path: one sample pushed, the latest value read
void BM_EmgPushSample(benchmark::State& state) {
  const acrl::EmgPipelineConfig config;
  acrl::EmgPipeline pipeline(config, acrl::calibrateFromRecording(recording(), config, 10.0));
  const auto& samples = recording().samples;
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(pipeline.push(samples[i]));
    if (++i == samples.size()) i = 0;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_EmgPushSample);

}  // namespace

BENCHMARK_MAIN();
