#pragma once

#include <memory>
#include <vector>

#include "core/session/press_queue.h"
#include "core/signals/feedback_source.h"
#include "core/signals/feedback_trace.h"

namespace acrl {

/// The feedback of a live session: the participant's presses from the PressQueue, plus, in
/// sim(C+F), the simulated trainer's. Each step's presses are kept as PressEvents for the log.
/// The trainer's presses spend the queue's feedback budget (PressQueue::spend), and the presses
/// the queue refused for the budget count as the step's refused presses.
/// Runner thread only.
class SessionFeedback final : public FeedbackSource {
 public:
  /// `simulated` may be null (no simulated trainer). With `countLive` false the condition has
  /// no human feedback: presses pushed anyway are taken and dropped each step, so none can leak
  /// into a later step or condition.
  /// `buttons` tells a REWARD press from a PUNISH one by its value.
  SessionFeedback(PressQueue& live, bool countLive, std::unique_ptr<FeedbackSource> simulated,
                  double stepS, const FeedbackConfig& buttons);

  Presses presses(std::int64_t step, const TrainerView& view) override;
  std::string name() const override;

  /// The presses counted on the last step, in the order they were made.
  const std::vector<PressEvent>& lastStepPresses() const { return m_applied; }

 private:
  PressQueue& m_live;
  bool m_countLive;
  std::unique_ptr<FeedbackSource> m_simulated;
  double m_stepS;
  FeedbackConfig m_buttons;
  std::vector<PressEvent> m_applied;
  std::vector<PressEvent> m_dropped;
};

}  // namespace acrl
