#pragma once

#include <cstdint>
#include <vector>

#include "core/signals/feedback_source.h"
#include "core/signals/feedback_trace.h"

namespace acrl {

/// One button press: the step it counts on, and which button.
struct ScriptedPress {
  std::int64_t step = 0;
  bool reward = true;  ///< REWARD if true, PUNISH otherwise
};

/// Presses supplied by the caller (a replayed or scripted participant). Presses on the same
/// step add up.
class ScriptedFeedback final : public FeedbackSource {
 public:
  ScriptedFeedback(std::vector<ScriptedPress> presses, const FeedbackConfig& config);

  Presses presses(std::int64_t step, const TrainerView& view) override;
  std::string name() const override { return "scripted"; }

 private:
  std::vector<ScriptedPress> m_presses;  // sorted by step
  std::size_t m_next = 0;
  FeedbackConfig m_config;
};

}  // namespace acrl
