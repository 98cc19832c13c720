// A simulated participant's presses, effect by effect: the rate, its fall while the target
// moves (acrl::targetMoving, tested with the trajectory), the step a press judges, the
// reward/punish balance and accuracy, and the whole trainer against the simulated trainer it
// generalises.
#include <gtest/gtest.h>

#include <cmath>

#include "core/human/human_trainer.h"
#include "core/human/judged_steps.h"
#include "core/human/press_balance.h"
#include "core/human/press_rate.h"
#include "core/signals/simulated_trainer.h"
#include "core/task/trajectory.h"

namespace acrl::human {
namespace {

FeedbackStyle plain(double rate) {
  FeedbackStyle f;
  f.pressesPerStep = rate;
  f.movingFactor = 1.0;
  f.rewardBias = 0.0;
  f.accuracy = 1.0;
  f.pressDelaySteps = 0.0;
  return f;
}

TEST(PressRate, IsTheRateAtRestAndLowerWhileTheTargetMoves) {
  FeedbackStyle f = plain(0.04);
  f.movingFactor = 0.25;
  EXPECT_DOUBLE_EQ(pressChance(f, false), 0.04);
  EXPECT_DOUBLE_EQ(pressChance(f, true), 0.01);
}

TEST(JudgedSteps, APressJudgesTheStepItsDelayBefore) {
  JudgedSteps judged(3);
  for (int step = 0; step < 10; ++step) {
    judged.record({double(step), 0.0});
    const auto view = judged.judged();
    if (step < 3) {
      EXPECT_FALSE(view) << step;
    } else {
      ASSERT_TRUE(view);
      EXPECT_EQ(view->absErrorRad, step - 3);
    }
  }
  JudgedSteps now(0);
  now.record({0.7, 0.0});
  EXPECT_EQ(now.judged()->absErrorRad, 0.7);
}

TEST(PressBalance, TheFavouredButtonWhenBiasedElseAccuracyDecides) {
  EXPECT_TRUE(pressIsReward(true, true, false, 0.5));
  EXPECT_FALSE(pressIsReward(true, false, false, 0.5));
  EXPECT_FALSE(pressIsReward(false, true, false, 0.5));
  EXPECT_TRUE(pressIsReward(false, false, false, -0.5));
  EXPECT_TRUE(pressIsReward(false, true, true, 0.5));
  EXPECT_FALSE(pressIsReward(true, true, true, -0.5));
  EXPECT_TRUE(pressIsReward(true, true, true, 0.0));  // no leaning: biased means nothing
}

struct Counts {
  int rest = 0, moving = 0, restSteps = 0, movingSteps = 0, rewards = 0, punishments = 0;
};

// `trainer` over `steps` steps of the default trajectory, every step deserving REWARD
Counts pressesOf(HumanTrainer& trainer, std::int64_t steps, TrainerView view = {0.0, 0.0}) {
  Counts c;
  const TrajectoryConfig t;
  for (std::int64_t s = 0; s < steps; ++s) {
    const Presses p = trainer.presses(s, view);
    const bool moving = acrl::targetMoving(t, s);
    (moving ? c.moving : c.rest) += p.count;
    ++(moving ? c.movingSteps : c.restSteps);
    c.rewards += p.rewards;
    c.punishments += p.punishments;
  }
  return c;
}

TEST(HumanTrainer, PressesAtItsRateAndLessWhileTheTargetMoves) {
  FeedbackStyle f = plain(0.05);
  f.movingFactor = 0.2;
  HumanTrainer trainer(f, FeedbackConfig(), 0.05, TrajectoryConfig(), 3);
  const Counts c = pressesOf(trainer, 104000);
  // 130 windows: 130 rises and 129 falls of 50 steps moving, 12950 steps at 0.01: 129.5
  // presses (sd 11); 91050 steps at rest at 0.05: 4552.5 (sd 66)
  EXPECT_EQ(c.movingSteps, 12950);
  EXPECT_NEAR(c.rest, 4552.5, 330);
  EXPECT_NEAR(c.moving, 129.5, 55);
}

TEST(HumanTrainer, BalanceAndAccuracyShareTheButtons) {
  const TrajectoryConfig t;
  FeedbackStyle f = plain(0.5);
  f.accuracy = 0.7;
  HumanTrainer accurate(f, FeedbackConfig(), 0.05, t, 4);
  const Counts a = pressesOf(accurate, 40000);  // every step deserves REWARD
  // 20000 presses, REWARD with chance 0.7: 14000 (sd 65)
  EXPECT_NEAR(double(a.rewards) / (a.rewards + a.punishments), 0.7, 0.015);
  f.rewardBias = -0.4;
  HumanTrainer punishing(f, FeedbackConfig(), 0.05, t, 4);
  const Counts b = pressesOf(punishing, 40000);
  // PUNISH when biased (0.4), else accuracy: REWARD with chance 0.6 · 0.7 = 0.42
  EXPECT_NEAR(double(b.rewards) / (b.rewards + b.punishments), 0.42, 0.015);
}

TEST(HumanTrainer, APressJudgesTheStepItsDelayBeforeAndCountsItsButton) {
  FeedbackStyle f = plain(1.0);  // a press on every step, always the deserved button
  f.pressDelaySteps = 4.4;       // rounded to 4
  FeedbackConfig values;
  HumanTrainer trainer(f, values, 0.05, TrajectoryConfig(), 1);
  // steps 0-9 are within the threshold (REWARD), steps 10-19 are far off and growing (PUNISH)
  for (int s = 0; s < 20; ++s) {
    const TrainerView view = s < 10 ? TrainerView{0.01, 0.01} : TrainerView{0.5 + s, 0.4 + s};
    const Presses p = trainer.presses(s, view);
    if (s < 4) {
      EXPECT_EQ(p.count, 0) << s;  // nothing to judge yet
      continue;
    }
    ASSERT_EQ(p.count, 1) << s;
    const bool reward = s - 4 < 10;
    EXPECT_EQ(p.rewards, reward ? 1 : 0) << s;
    EXPECT_EQ(p.punishments, reward ? 0 : 1) << s;
    EXPECT_EQ(p.value, reward ? values.rewardValue : values.punishValue) << s;
  }
}

TEST(HumanTrainer, WithNoneOfTheNewEffectsIsTheSimulatedTrainer) {
  FeedbackStyle f = plain(0.12);
  f.accuracy = 0.75;
  TrainerConfig old;
  old.pGive = 0.12;
  old.pCorrect = 0.75;
  HumanTrainer now(f, FeedbackConfig(), 0.05, TrajectoryConfig(), 2017);
  SimulatedTrainer before(old, FeedbackConfig(), 0.05, 2017);
  for (int s = 0; s < 5000; ++s) {
    const TrainerView view{0.03 * (s % 7), 0.03 * (s % 5)};
    const Presses a = now.presses(s, view), b = before.presses(s, view);
    ASSERT_EQ(a.count, b.count) << s;
    ASSERT_EQ(a.rewards, b.rewards) << s;
    ASSERT_EQ(a.value, b.value) << s;
  }
}

TEST(HumanTrainer, TheSameSeedGivesTheSamePresses) {
  const FeedbackStyle f;  // every effect on
  HumanTrainer a(f, FeedbackConfig(), 0.05, TrajectoryConfig(), 9);
  HumanTrainer b(f, FeedbackConfig(), 0.05, TrajectoryConfig(), 9);
  for (int s = 0; s < 5000; ++s) {
    const TrainerView view{0.02 * (s % 9), 0.02 * (s % 4)};
    const Presses pa = a.presses(s, view), pb = b.presses(s, view);
    ASSERT_EQ(pa.count, pb.count);
    ASSERT_EQ(pa.rewards, pb.rewards);
  }
}

}  // namespace
}  // namespace acrl::human
