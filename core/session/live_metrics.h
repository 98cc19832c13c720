#pragma once

#include <cstdint>
#include <vector>

#include "core/study/step_record.h"

namespace acrl {

/// The running figures of a live session's status bar, updated one record at a time in O(1):
/// MAE so far, MAE over the last window (800 steps by default, one target period: pass
/// trajectoryPeriod() for a `multi` trajectory), and the presses counted and refused. The offline
/// metrics (core/study/metrics.h) give the paper's final figures.
class LiveMetrics {
 public:
  explicit LiveMetrics(int windowSteps = 800);

  void add(const StepRecord& record);
  void reset();

  std::int64_t steps() const { return m_steps; }
  /// Mean |learner - target| over every step so far (0 before the first).
  double maeSoFar() const;
  /// Mean |learner - target| over the last windowSteps steps (fewer at the start).
  double maeLastWindow() const;
  /// Presses counted so far (the participant's and the simulated trainer's).
  std::int64_t feedbackCount() const { return m_feedback; }
  /// Of those, the REWARD and the PUNISH presses.
  std::int64_t rewardCount() const { return m_rewards; }
  std::int64_t punishCount() const { return m_punishments; }
  /// Presses refused beyond the feedback budget (Parameters::feedbackBudget), not counted above.
  std::int64_t refusedCount() const { return m_refused; }

 private:
  std::vector<double> m_window;  // ring of |error| over the last window
  std::int64_t m_steps = 0;
  std::int64_t m_feedback = 0;
  std::int64_t m_rewards = 0;
  std::int64_t m_punishments = 0;
  std::int64_t m_refused = 0;
  double m_sum = 0.0;        // sum of |error| over all steps
  double m_windowSum = 0.0;  // sum of m_window
};

}  // namespace acrl
