#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/io/text_buffer.h"

namespace acrl {

/// Everything that happened on one control step t. The state is (emg, learner angle before the
/// step); the angles, error and rewards are those after the action.
struct StepRecord {
  std::int64_t step = 0;
  double timeS = 0.0;       ///< t · stepMs, start of the step
  double targetRad = 0.0;   ///< right elbow
  double learnerRad = 0.0;  ///< left elbow (measured)
  double errorRad = 0.0;    ///< learner - target
  double emg = 0.0;         ///< control signal the agent saw
  double idealEmg = 0.0;
  double action = 0.0;  ///< sampled a, before clipping
  double mu = 0.0;
  double sigma = 0.0;
  double rewardMdp = 0.0;
  double presses = 0.0;      ///< summed press values counted on this step
  int pressCount = 0;        ///< number of presses counted on this step (rewards + punishments)
  double rewardHuman = 0.0;  ///< smeared h_t
  double rewardTotal = 0.0;  ///< r = r_MDP + h_t
  double delta = 0.0;        ///< TD error
  /// The control signal was not fresh: the newest EMG sample the step saw was older than the
  /// live session's limit (SessionRunner). Always false off-line.
  bool emgStale = false;
  int rewardCount = 0;   ///< REWARD presses counted on this step
  int punishCount = 0;   ///< PUNISH presses counted on this step
  int refusedCount = 0;  ///< presses refused on this step: the feedback budget was spent
};

/// Column names of a per-step CSV (and of the study database's steps table), in StepRecord's
/// order.
const std::vector<std::string>& stepRecordColumns();

/// Number of fields in a StepRecord: the length of stepRecordColumns().
inline constexpr std::size_t kStepRecordFields = 20;

/// The record's fields in column order, as doubles (step, the counts and emg_stale are exact
/// integers).
std::array<double, kStepRecordFields> stepRecordValues(const StepRecord& record);
/// The inverse of stepRecordValues().
StepRecord stepRecordFromValues(const std::array<double, kStepRecordFields>& values);

/// Whether the column holds a whole number (step, a count, emg_stale).
bool isIntegerStepColumn(const std::string& column);

/// How many of `pressCount` presses summing to `presses` were REWARD, for records written before
/// the counts were kept apart: every press was worth rewardValue or punishValue, so the count
/// follows from the sum (0 when the two values are equal and it cannot).
int rewardsFromPressSum(double presses, int pressCount, double rewardValue, double punishValue);

/// The records as CSV text with a header (stepRecordColumns()), RFC 4180.
std::string stepRecordsCsv(const std::vector<StepRecord>& records);
/// Appends stepRecordsCsv(records) to `out`: a writer that keeps one buffer for many runs.
void appendStepRecordsCsv(TextBuffer& out, const std::vector<StepRecord>& records);

}  // namespace acrl
