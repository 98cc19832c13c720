#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/stats/descriptive.h"
#include "core/sweep/sweep_plan.h"
#include "core/sweep/sweep_task_result.h"

namespace acrl {

/// Every task's result of a finished sweep, in task order.
struct SweepResults {
  SweepPlan plan;
  std::vector<SweepTaskResult> results;  ///< results[i] is that of plan.tasks[i]
};

/// Reads DIR's plan and every task's result. Throws SweepError when a task has no result
/// (missing or failed: naming the first few and how many), when a result is not that of its
/// task (another plan's), or when the plan holds one run twice (a point, condition and seed
/// repeated).
SweepResults collectSweep(const std::filesystem::path& dir);

/// One grid point and condition of points.csv: summaries over its complete runs (diverged ones
/// left out and counted), convergence over the runs that settled.
struct SweepPointSummary {
  int point = 0;
  std::vector<std::string> values;  ///< in grid order
  std::string condition;
  int diverged = 0;
  Summary mae, emgError, feedbackCount, rewards, punishments, refused;
  int converged = 0;
  Summary convergenceStep;
};
std::vector<SweepPointSummary> summarizeSweepPoints(const SweepResults& r);

/// runs.csv: task, point, one column per grid key, condition, run, seed, status, mae_rad,
/// mae_first1000_rad, emg_error, feedback_count, reward_count, punish_count, refused_count,
/// convergence_step, diverged_step, seconds.
std::string sweepRunsCsv(const SweepResults& r);
/// points.csv: point, one column per grid key, condition, n, diverged, then median, q1 and q3 of
/// mae_rad, emg_error, feedback_count, reward_count, punish_count, refused_count, and converged
/// with convergence_step's median, q1 and q3 (empty where no run settled).
std::string sweepPointsCsv(const SweepResults& r, const std::vector<SweepPointSummary>& points);

/// MAE against one swept key for one condition: at each of its values, over every complete run
/// there (the other keys pooled).
struct SweepCurve {
  std::string key;
  std::string condition;
  std::vector<std::string> values;
  std::vector<double> median, q1, q3;  ///< NaN where a value has no complete run
  std::vector<int> n;
};
/// The curves of every key with two values or more, each key's conditions in plan order.
std::vector<SweepCurve> sweepCurves(const SweepResults& r);

/// The median MAE over each pair of values of two swept keys, for one condition.
struct SweepHeatMap {
  std::string keyX, keyY;
  std::string condition;
  std::vector<std::string> xValues, yValues;
  std::vector<std::vector<double>> median;  ///< [x][y]; NaN where no complete run
};
/// A heat map for every pair of keys with two values or more, per condition.
std::vector<SweepHeatMap> sweepHeatMaps(const SweepResults& r);

}  // namespace acrl
