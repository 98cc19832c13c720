#include "core/human/human_trainer.h"

#include <cmath>
#include <utility>

#include "core/human/press_balance.h"
#include "core/human/press_rate.h"
#include "core/task/trajectory.h"

namespace acrl::human {

HumanTrainer::HumanTrainer(const FeedbackStyle& style, const acrl::FeedbackConfig& feedback,
                           double thresholdRad, const TrajectoryConfig& trajectory,
                           std::uint64_t seed, std::string name)
    : m_style(style),
      m_feedback(feedback),
      m_thresholdRad(thresholdRad),
      m_trajectory(trajectory),
      m_judged(static_cast<int>(std::floor(style.pressDelaySteps + 0.5))),
      m_rng(seed, RngStream::kTrainer),
      m_balance(seed, RngStream::kPressBalance),
      m_name(std::move(name)) {}

acrl::Presses HumanTrainer::presses(std::int64_t step, const acrl::TrainerView& view) {
  m_judged.record(view);
  // every number is drawn on every step, so that the streams stay aligned whatever happens
  const bool give = m_rng.bernoulli(pressChance(m_style, acrl::targetMoving(m_trajectory, step)));
  const bool correct = m_rng.bernoulli(m_style.accuracy);
  const bool biased = m_balance.bernoulli(std::fabs(m_style.rewardBias));
  const std::optional<acrl::TrainerView> judged = m_judged.judged();
  if (!give || !judged) return {};
  const bool deserved =
      judged->absErrorRad < m_thresholdRad || judged->absErrorRad < judged->previousAbsErrorRad;
  const bool reward = pressIsReward(deserved, correct, biased, m_style.rewardBias);
  acrl::Presses out;
  out.add(reward, reward ? m_feedback.rewardValue : m_feedback.punishValue);
  return out;
}

}  // namespace acrl::human
