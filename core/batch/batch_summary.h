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
  double mae = 0.0;            ///< rad, last maeTailSteps steps
  double maeFirst1000 = 0.0;   ///< rad, first 1000 steps
  double emgError = 0.0;
  int feedbackCount = 0;
  std::int64_t convergenceStep = -1;
  double seconds = 0.0;        ///< compute time of this run (its CSV write excluded)
  std::string file;            ///< per-step CSV, relative to the batch folder
};

/// MAE and feedback-count summaries of one condition.
struct ConditionSummary {
  std::string condition;
  int runs = 0;
  Summary mae;
  Summary feedbackCount;
};

/// A batch folder that cannot be read: what() names the file and the reason.
class BatchError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Per-condition summaries, in the order conditions first appear in `rows`.
std::vector<ConditionSummary> summarizeRuns(const std::vector<RunRow>& rows);

/// runs.csv text (header + one record per row).
std::string runsCsv(const std::vector<RunRow>& rows);
/// Reads runs.csv text. Throws BatchError naming `sourceName`.
std::vector<RunRow> parseRunsCsv(const std::string& text, const std::string& sourceName);
/// summary.csv text.
std::string summaryCsv(const std::vector<ConditionSummary>& summaries);
/// summary.json:
/// {"conditions": {code: {"runs", "mae": {median,q1,q3,min,max}, "feedback_count": {...}}},
///  "parameters": {...}, "seconds": s, ...}. `extra` members are merged in at the top level.
JsonValue summaryJson(const std::vector<ConditionSummary>& summaries, const Parameters& params,
                      double seconds, const JsonValue& extra);

/// Writes runs.csv, summary.csv, summary.json and parameters.txt into `dir`.
void writeBatchFiles(const std::filesystem::path& dir, const std::vector<RunRow>& rows,
                     const Parameters& params, double seconds, const JsonValue& extra);

}  // namespace acrl
