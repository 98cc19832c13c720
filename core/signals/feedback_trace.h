#pragma once

#include <cstdint>

namespace acrl {

/// Values of the two feedback buttons and the smear of the human reward (docs/design.md
/// section 3.5, Reward and human feedback).
struct FeedbackConfig {
  double rewardValue = 1.0;   ///< REWARD button
  double punishValue = -0.5;  ///< PUNISH button
  /// h_t = presses_t + smear·h_{t-1}. The lab's 2011 code decayed by (1 - 0.01) per step,
  /// which is smear = 0.99 here.
  double smear = 0.01;
  /// The most presses a run counts (the paper's future work: a feedback budget); presses beyond
  /// it are refused and logged as refused. 0: unlimited.
  std::int64_t budget = 0;
};

/// The smeared human reward h_t, carrying presses forward in time.
class FeedbackTrace {
 public:
  explicit FeedbackTrace(double smear) : m_smear(smear) {}

  /// Adds this step's summed press values and returns h_t.
  double update(double presses) {
    m_h = presses + m_smear * m_h;
    return m_h;
  }
  double value() const { return m_h; }
  void reset() { m_h = 0.0; }

 private:
  double m_smear;
  double m_h = 0.0;
};

}  // namespace acrl
