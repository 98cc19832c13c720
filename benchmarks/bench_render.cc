// Speed of the offscreen arm view: one 640x480 frame with the ghost and the band, lit, the
// pixels finished into the returned buffer. Goal: <= 5 ms. Run: build/bin/acrl-bench-render
#include <benchmark/benchmark.h>

#include <cmath>

#include "core/render/arm_renderer.h"

namespace acrl {
namespace {

void BM_RenderFrame(benchmark::State& state) {
  ArmRenderer renderer(ArmModel::nao(), static_cast<int>(state.range(0)),
                       static_cast<int>(state.range(1)));
  ArmScene scene;
  scene.targetFlexionRad = 0.9;
  scene.thresholdRad = 0.08;
  ArmViewOptions options;
  options.ghost = true;
  options.band = true;
  double phase = 0.0;
  for (auto _ : state) {
    // A moving pose, as in a study: every frame differs.
    scene.leftFlexionRad = 0.8 + 0.6 * std::sin(phase);
    scene.rightFlexionRad = 0.8 + 0.6 * std::cos(phase);
    phase += 0.05;
    const std::vector<std::uint8_t>& pixels = renderer.render(scene, options);
    benchmark::DoNotOptimize(pixels.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(renderer.glRenderer());
}
BENCHMARK(BM_RenderFrame)
    ->Args({640, 480})
    ->Args({320, 240})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();  // llvmpipe draws on worker threads: the main thread's CPU time hides it

}  // namespace
}  // namespace acrl

BENCHMARK_MAIN();
