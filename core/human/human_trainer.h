#pragma once

#include <cstdint>
#include <string>

#include "core/human/human_params.h"
#include "core/human/judged_steps.h"
#include "core/random/rng.h"
#include "core/signals/feedback_source.h"
#include "core/signals/feedback_trace.h"
#include "core/task/trajectory.h"

namespace acrl::human {

/// A simulated participant's presses (docs/design.md section 3.8, The human model). On each step
/// they press with pressChance() (lower while the target moves, acrl::targetMoving()); a press
/// judges the step pressDelaySteps (rounded) before it (JudgedSteps), whose deserved feedback
/// is REWARD if |error| < threshold or that step reduced |error| (as the simulated trainer's);
/// its button is pressIsReward() with the participant's accuracy and rewardBias. No press
/// before the run has gone pressDelaySteps steps. For condition C+F pass
/// underDualTask(participant).feedback.
///
/// Streams: the press and accuracy draws are RngStream::kTrainer, as the simulated trainer's,
/// so that a participant with movingFactor 1, no bias and no press delay presses as it does.
class HumanTrainer final : public acrl::FeedbackSource {
 public:
  HumanTrainer(const FeedbackStyle& style, const acrl::FeedbackConfig& feedback,
               double thresholdRad, const TrajectoryConfig& trajectory, std::uint64_t seed,
               std::string name = "simulated trainer");

  acrl::Presses presses(std::int64_t step, const acrl::TrainerView& view) override;
  std::string name() const override { return m_name; }

 private:
  FeedbackStyle m_style;
  acrl::FeedbackConfig m_feedback;
  double m_thresholdRad;
  TrajectoryConfig m_trajectory;
  JudgedSteps m_judged;
  Rng m_rng;
  Rng m_balance;
  std::string m_name;
};

}  // namespace acrl::human
