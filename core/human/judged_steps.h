#pragma once

#include <cstdint>
#include <deque>
#include <optional>

#include "core/signals/feedback_source.h"

namespace acrl::human {

/// What a participant saw of the last steps, so that a press can judge the step it lands
/// pressDelaySteps after (docs/design.md section 3.8, The human model).
class JudgedSteps {
 public:
  /// `delaySteps` >= 0: a press judges the view of that many steps before its own.
  explicit JudgedSteps(int delaySteps);

  /// Records the view of the step just taken; call once per step, in order.
  void record(const acrl::TrainerView& view);
  /// The view `delaySteps` steps before the newest recorded one; nullopt before the run has
  /// gone that far.
  std::optional<acrl::TrainerView> judged() const;
  int delaySteps() const { return m_delay; }

 private:
  int m_delay;
  std::deque<acrl::TrainerView> m_views;
};

}  // namespace acrl::human
