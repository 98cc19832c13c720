// Speed of the live plots at 30 fps: one append of one record plus an immediate replot of all
// three plots at 1000x600, with the window already full (so every frame also drops the oldest
// points). The records are a sim(C+F) run's, so the curves are as busy as in a study. Goal:
// well under one 33 ms frame. Run: build/bin/acrl-bench-plots (it uses the offscreen platform
// unless QT_QPA_PLATFORM says otherwise).
#include <benchmark/benchmark.h>

#include <qcustomplot.h>
#include <QApplication>

#include "core/study/conditions.h"
#include "core/study/run.h"
#include "ui/live_plots/live_plots.h"

namespace acrl {
namespace {

// Frame `frame` of an endless study: the run's records over and over, numbered on.
void appendFrame(ui::LivePlots& plots, const std::vector<StepRecord>& run, std::int64_t frame) {
  StepRecord r = run[std::size_t(frame) % run.size()];
  r.step = frame;
  std::vector<PressEvent> presses;
  if (r.pressCount > 0) presses.push_back({r.presses, r.timeS, frame, true});
  plots.append({r}, presses);
}

void BM_AppendAndReplot(benchmark::State& state) {
  const RunResult run = simulateRun(Parameters{}, *findCondition("simCF"), 1);
  ui::LivePlots plots;
  plots.resize(1000, 600);
  plots.show();
  std::int64_t frame = 0;
  for (; frame < 2 * ui::LivePlots::kDefaultWindowSteps; ++frame)
    appendFrame(plots, run.records, frame);
  for (auto _ : state) {
    appendFrame(plots, run.records, frame++);
    plots.plot()->replot(QCustomPlot::rpImmediateRefresh);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["points"] = plots.pointCount();
}
BENCHMARK(BM_AppendAndReplot)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace acrl

int main(int argc, char** argv) {
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
