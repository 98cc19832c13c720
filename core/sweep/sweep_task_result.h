#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "core/io/json.h"
#include "core/power/replication.h"
#include "core/sweep/sweep_plan.h"

namespace acrl {

/// What one finished task of a sweep measured (DIR/tasks/NNNNNN.json), or why it failed
/// (DIR/tasks/NNNNNN.failed.json: status "failed" and the message). The task's point,
/// condition, seed and values are recorded with it, so that collect can tell a result of
/// another plan. A power plan's task (a replication) has `test` instead of the run metrics.
struct SweepTaskResult {
  int task = 0;
  int point = 0;
  std::string condition;
  std::uint64_t seed = 0;
  std::map<std::string, std::string> values;
  std::string status = "complete";  ///< "complete", "diverged" or "failed"
  double maeRad = 0.0;
  double maeFirst1000 = 0.0;
  double emgError = 0.0;
  int feedbackCount = 0;
  int rewards = 0;
  int punishments = 0;
  int refused = 0;
  std::int64_t convergenceStep = -1;
  std::int64_t divergedStep = -1;
  std::string message;   ///< why it failed, or where it diverged
  double seconds = 0.0;  ///< compute time of the run
  /// A power replication's test of its simulated study (core/power/replication.h).
  std::optional<power::ReplicationTest> test;

  /// The record of task `t` before it runs: its number, point, condition, seed and values.
  static SweepTaskResult of(const SweepTask& t);
  /// Whether this result is that of `t` (same number, point, condition, seed and values).
  bool matches(const SweepTask& t) const;
};

/// The result file's JSON object.
JsonValue sweepTaskResultJson(const SweepTaskResult& result);
/// Reads it back; throws SweepError naming `sourceName`.
SweepTaskResult sweepTaskResultFromJson(const JsonValue& json, const std::string& sourceName);

}  // namespace acrl
