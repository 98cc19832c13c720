#pragma once

#include <cstdint>
#include <vector>

#include "core/study/step_record.h"

namespace acrl {

struct Parameters;

/// The paper's per-run measures (docs/design.md section 4, Metrics and reference figures).
struct RunMetrics {
  double mae = 0.0;           ///< mean |error| over the last maeTailSteps steps, rad
  double maeFirst1000 = 0.0;  ///< mean |error| over the first 1000 steps (learning check)
  /// mean |error| of each whole window of windowSteps (for every trajectory: the figures' x
  /// axis is in windows; a `multi` window holds two of its set points)
  std::vector<double> windowMae;
  double emgError = 0.0;            ///< mean |emg - ideal emg| over the run
  int feedbackCount = 0;            ///< presses counted over the run (rewards + punishments)
  int rewardCount = 0;              ///< REWARD presses counted
  int punishCount = 0;              ///< PUNISH presses counted
  int refusedCount = 0;             ///< presses refused beyond the feedback budget, not counted
  std::vector<int> feedbackTiming;  ///< presses by window position k, windowSteps bins
  /// First step from which the trailing moving MAE over one period of the target
  /// (trajectoryPeriod: windowSteps, or a half window per set point for `multi`) stays below
  /// twice the reward threshold to the end of the run; -1 if it never settles.
  std::int64_t convergenceStep = -1;
};

/// Mean |error| over records[first, last).
double meanAbsError(const std::vector<StepRecord>& records, std::size_t first, std::size_t last);

/// Computes every metric of a finished (or partial) run.
RunMetrics computeMetrics(const std::vector<StepRecord>& records, const Parameters& params);

/// The convergence step alone: the first step t >= window - 1 such that the mean |error| over
/// (t - window, t] is below `bound` at t and at every later step. -1 if none.
std::int64_t convergenceStep(const std::vector<StepRecord>& records, int window, double bound);

}  // namespace acrl
