#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/io/json.h"
#include "core/stats/descriptive.h"
#include "core/study/parameters.h"

namespace acrl {

/// One finished run of a batch, as listed in runs.csv.
struct RunRow {
  std::string condition;  ///< condition code (simC, ...)
  int run = 0;
  std::uint64_t seed = 0;
  double mae = 0.0;           ///< rad, last maeTailSteps steps
  double maeFirst1000 = 0.0;  ///< rad, first 1000 steps
  double emgError = 0.0;
  int feedbackCount = 0;  ///< presses counted (rewards + punishments)
  int rewardCount = 0;
  int punishCount = 0;
  int refusedCount = 0;  ///< presses refused beyond the feedback budget (feedbackBudget)
  std::int64_t convergenceStep = -1;
  double seconds = 0.0;  ///< compute time of this run (its CSV write excluded)
  std::string file;      ///< per-step CSV, relative to the batch folder
  /// "complete", or "diverged": the run stopped at divergedStep, where its agent's
  /// divergedValue ("delta", ...) was not finite; its metrics are those of the steps before.
  std::string status = "complete";
  std::int64_t divergedStep = -1;
  std::string divergedValue;
  bool diverged() const { return status == "diverged"; }
};

/// MAE, feedback-count and refused-press summaries of one condition, over its complete runs.
struct ConditionSummary {
  std::string condition;
  int runs = 0;      ///< complete runs, those summarised
  int diverged = 0;  ///< runs that diverged, left out of the summaries
  Summary mae;
  Summary feedbackCount;
  Summary refusedCount;  ///< presses refused beyond the feedback budget, per run
};

/// A batch folder that cannot be read: what() names the file and the reason.
class BatchError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Per-condition summaries of the complete runs, in the order conditions first appear in
/// `rows`; a condition whose runs all diverged has runs = 0 (its summaries are then left empty
/// in summary.csv and null in summary.json).
std::vector<ConditionSummary> summarizeRuns(const std::vector<RunRow>& rows);

/// runs.csv text (header + one record per row); reward_count, punish_count and refused_count
/// are its last columns.
std::string runsCsv(const std::vector<RunRow>& rows);
/// Reads runs.csv text (a folder written before runs had a status: every run complete; one
/// written before presses were counted apart: rewards, punishments and refused presses 0).
/// Throws BatchError naming `sourceName`.
std::vector<RunRow> parseRunsCsv(const std::string& text, const std::string& sourceName);
/// summary.csv text.
std::string summaryCsv(const std::vector<ConditionSummary>& summaries);
/// summary.json:
/// {"conditions": {code: {"runs", "mae": {median,q1,q3,min,max}, "feedback_count": {...},
///  "refused_count": {...}}},
///  "parameters": {...}, "seconds": s, "diverged_runs": [{condition, run, seed, step, value}],
///  ...}. `extra` members are merged in at the top level.
JsonValue summaryJson(const std::vector<ConditionSummary>& summaries, const Parameters& params,
                      double seconds, const JsonValue& extra, const std::vector<RunRow>& rows = {});
/// One line per diverged run, for people: "sim(C) run 3 (seed 4) diverged at step 17 (delta is
/// not finite)".
std::vector<std::string> divergedRunLines(const std::vector<RunRow>& rows);

class OutputFolder;

/// Writes runs.csv, summary.csv, summary.json and parameters.txt into the folder's dir().
void writeBatchFiles(const OutputFolder& out, const std::vector<RunRow>& rows,
                     const Parameters& params, double seconds, const JsonValue& extra);

}  // namespace acrl
