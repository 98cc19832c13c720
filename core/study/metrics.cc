#include "core/study/metrics.h"

#include <algorithm>
#include <cmath>

#include "core/study/parameters.h"
#include "core/task/trajectory.h"

namespace acrl {

double meanAbsError(const std::vector<StepRecord>& records, std::size_t first, std::size_t last) {
  last = std::min(last, records.size());
  if (first >= last) return 0.0;
  double sum = 0.0;
  for (std::size_t i = first; i < last; ++i) sum += std::abs(records[i].errorRad);
  return sum / static_cast<double>(last - first);
}

std::int64_t convergenceStep(const std::vector<StepRecord>& records, int window, double bound) {
  const std::size_t w = static_cast<std::size_t>(window);
  if (window <= 0 || records.size() < w) return -1;
  // trailing sums, walked backwards: the answer is one past the last window that fails
  std::vector<double> prefix(records.size() + 1, 0.0);
  for (std::size_t i = 0; i < records.size(); ++i)
    prefix[i + 1] = prefix[i] + std::abs(records[i].errorRad);
  std::int64_t first = -1;
  for (std::size_t end = records.size(); end >= w; --end) {  // window is [end - w, end)
    const double moving = (prefix[end] - prefix[end - w]) / static_cast<double>(w);
    if (moving >= bound) break;
    first = records[end - 1].step;
  }
  return first;
}

RunMetrics computeMetrics(const std::vector<StepRecord>& records, const Parameters& params) {
  RunMetrics m;
  const std::size_t n = records.size();
  const std::size_t tail = std::min(n, static_cast<std::size_t>(params.maeTailSteps));
  m.mae = meanAbsError(records, n - tail, n);
  m.maeFirst1000 = meanAbsError(records, 0, 1000);

  const int window = params.task.trajectory.windowSteps;
  const std::size_t w = static_cast<std::size_t>(window);
  for (std::size_t start = 0; start + w <= n; start += w)
    m.windowMae.push_back(meanAbsError(records, start, start + w));

  m.feedbackTiming.assign(w, 0);
  double emgSum = 0.0;
  for (const StepRecord& r : records) {
    emgSum += std::abs(r.emg - r.idealEmg);
    m.feedbackCount += r.pressCount;
    m.rewardCount += r.rewardCount;
    m.punishCount += r.punishCount;
    m.refusedCount += r.refusedCount;
    m.feedbackTiming[static_cast<std::size_t>(r.step % window)] += r.pressCount;
  }
  m.emgError = n ? emgSum / static_cast<double>(n) : 0.0;
  // over a whole cycle of the target, so that the moving MAE does not follow its phase
  const std::int64_t period = trajectoryPeriod(params.task.trajectory);
  m.convergenceStep =
      convergenceStep(records, static_cast<int>(period), 2.0 * params.task.reward.thresholdRad);
  return m;
}

}  // namespace acrl
