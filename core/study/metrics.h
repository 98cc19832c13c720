#pragma once

#include <cstdint>
#include <vector>

#include "core/study/step_record.h"

namespace acrl {

struct Parameters;

/// The paper's per-run measures (docs/design.md section 4, Metrics and reference figures).
struct RunMetrics {
  double mae = 0.0;                 ///< mean |error| over the last maeTailSteps steps, rad
  double maeFirst1000 = 0.0;        ///< mean |error| over the first 1000 steps (learning check)
  std::vector<double> windowMae;    ///< mean |error| of each whole window of windowSteps
  double emgError = 0.0;            ///< mean |emg - ideal emg| over the run
  int feedbackCount = 0;            ///< presses over the run
  std::vector<int> feedbackTiming;  ///< presses by window position k, windowSteps bins
  /// First step from which the trailing windowSteps-step moving MAE stays below twice the
  /// reward threshold to the end of the run; -1 if it never settles.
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
