#pragma once

#include <cstdint>

#include "core/random/rng.h"
#include "core/signals/feedback_source.h"
#include "core/signals/feedback_trace.h"

namespace acrl {

/// The simulated trainer's two probabilities (docs/design.md section 3.6, The simulated trainer).
struct TrainerConfig {
  double pGive = 0.1;     ///< chance of giving feedback on a step
  double pCorrect = 0.8;  ///< chance that given feedback is the deserved one
};

/// A simulated human trainer for sim(C+F). On each step it gives feedback with probability
/// pGive. The deserved feedback is REWARD if |error| < threshold or the step reduced |error|,
/// else PUNISH; it is delivered with probability pCorrect, the opposite button otherwise.
/// The trainer judges the step just taken, with no reaction lag.
class SimulatedTrainer final : public FeedbackSource {
 public:
  SimulatedTrainer(const TrainerConfig& trainer, const FeedbackConfig& feedback,
                   double thresholdRad, std::uint64_t seed);

  Presses presses(std::int64_t step, const TrainerView& view) override;
  std::string name() const override { return "simulated trainer"; }

  /// The feedback the step deserves: true for REWARD.
  bool deserved(const TrainerView& view) const;

 private:
  TrainerConfig m_trainer;
  FeedbackConfig m_feedback;
  double m_thresholdRad;
  Rng m_rng;
};

}  // namespace acrl
