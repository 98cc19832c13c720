#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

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
  int pressCount = 0;        ///< number of presses counted on this step
  double rewardHuman = 0.0;  ///< smeared h_t
  double rewardTotal = 0.0;  ///< r = r_MDP + h_t
  double delta = 0.0;        ///< TD error
  /// The control signal was not fresh: the newest EMG sample the step saw was older than the
  /// live session's limit (SessionRunner). Always false off-line.
  bool emgStale = false;
};

/// Column names of a per-step CSV (and of the study database's steps table), in StepRecord's
/// order.
const std::vector<std::string>& stepRecordColumns();

/// Number of fields in a StepRecord: the length of stepRecordColumns().
inline constexpr std::size_t kStepRecordFields = 17;

/// The record's fields in column order, as doubles (step, press_count and emg_stale
/// are exact integers).
std::array<double, kStepRecordFields> stepRecordValues(const StepRecord& record);
/// The inverse of stepRecordValues().
StepRecord stepRecordFromValues(const std::array<double, kStepRecordFields>& values);

/// The records as CSV text with a header (stepRecordColumns()), RFC 4180.
std::string stepRecordsCsv(const std::vector<StepRecord>& records);

}  // namespace acrl
