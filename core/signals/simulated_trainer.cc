#include "core/signals/simulated_trainer.h"

namespace acrl {

SimulatedTrainer::SimulatedTrainer(const TrainerConfig& trainer, const FeedbackConfig& feedback,
                                   double thresholdRad, std::uint64_t seed)
    : m_trainer(trainer),
      m_feedback(feedback),
      m_thresholdRad(thresholdRad),
      m_rng(seed, RngStream::kTrainer) {}

bool SimulatedTrainer::deserved(const TrainerView& view) const {
  return view.absErrorRad < m_thresholdRad || view.absErrorRad < view.previousAbsErrorRad;
}

Presses SimulatedTrainer::presses(std::int64_t, const TrainerView& view) {
  // draw both numbers every step, so that the stream stays aligned whatever happens
  const bool give = m_rng.bernoulli(m_trainer.pGive);
  const bool correct = m_rng.bernoulli(m_trainer.pCorrect);
  if (!give) return {};
  const bool reward = deserved(view) == correct;
  Presses out;
  out.add(reward, reward ? m_feedback.rewardValue : m_feedback.punishValue);
  return out;
}

}  // namespace acrl
