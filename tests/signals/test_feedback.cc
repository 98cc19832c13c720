#include <cmath>

#include <gtest/gtest.h>

#include "core/signals/feedback_trace.h"
#include "core/signals/scripted_feedback.h"
#include "core/signals/simulated_trainer.h"

namespace acrl {
namespace {

TEST(FeedbackTrace, SmearCarriesPressesForward) {
  FeedbackTrace h(0.01);
  EXPECT_DOUBLE_EQ(h.update(1.0), 1.0);
  EXPECT_DOUBLE_EQ(h.update(0.0), 0.01);
  EXPECT_DOUBLE_EQ(h.update(0.0), 0.0001);
  EXPECT_DOUBLE_EQ(h.update(-0.5), -0.5 + 0.000001);
}

TEST(FeedbackTrace, LabDecayOf099KeepsMostOfEachPress) {
  FeedbackTrace h(0.99);
  h.update(1.0);
  h.update(0.0);
  EXPECT_DOUBLE_EQ(h.update(0.0), 0.99 * 0.99);
  // a steady press every step tends to 1 / (1 - 0.99) = 100
  FeedbackTrace steady(0.99);
  double v = 0;
  for (int i = 0; i < 5000; ++i) v = steady.update(1.0);
  EXPECT_NEAR(v, 100.0, 1e-6);
}

TEST(ScriptedFeedback, SumsPressesOfTheSameStep) {
  FeedbackConfig c;
  ScriptedFeedback f({{3, true}, {3, false}, {5, false}, {1, true}}, c);
  EXPECT_EQ(f.presses(0, {}).count, 0);
  EXPECT_DOUBLE_EQ(f.presses(1, {}).value, 1.0);
  EXPECT_EQ(f.presses(2, {}).count, 0);
  const Presses p3 = f.presses(3, {});
  EXPECT_DOUBLE_EQ(p3.value, 0.5);  // +1 - 0.5
  EXPECT_EQ(p3.count, 2);
  EXPECT_EQ(f.presses(4, {}).count, 0);
  EXPECT_DOUBLE_EQ(f.presses(5, {}).value, -0.5);
}

TEST(SimulatedTrainer, DeservesRewardInsideTheBandOrWhenTheErrorShrinks) {
  SimulatedTrainer t({}, {}, 0.05, 1);
  EXPECT_TRUE(t.deserved({0.01, 0.0}));    // inside the band, even if worse
  EXPECT_TRUE(t.deserved({0.2, 0.3}));     // outside, but better
  EXPECT_FALSE(t.deserved({0.3, 0.2}));    // outside and worse
  EXPECT_FALSE(t.deserved({0.2, 0.2}));    // outside, no better
  EXPECT_FALSE(t.deserved({0.05, 0.04}));  // the edge is outside
}

struct Rates {
  double given;
  double rewardShare;  // of the given feedback
};

Rates measure(const TrainerView& view, std::uint64_t seed) {
  SimulatedTrainer t({}, {}, 0.05, seed);
  constexpr int kSteps = 100000;
  int given = 0, rewards = 0;
  for (int i = 0; i < kSteps; ++i) {
    const Presses p = t.presses(i, view);
    given += p.count;
    rewards += p.value > 0 ? 1 : 0;
  }
  return {double(given) / kSteps, double(rewards) / given};
}

TEST(SimulatedTrainer, GivesFeedbackOnATenthOfTheSteps) {
  // sd of the rate over 1e5 steps: sqrt(0.1·0.9/1e5) = 0.00095; the bound is about 5 sd
  EXPECT_NEAR(measure({0.01, 0.02}, 3).given, 0.1, 0.005);
  EXPECT_NEAR(measure({0.3, 0.2}, 4).given, 0.1, 0.005);
}

TEST(SimulatedTrainer, DeliversTheDeservedFeedback80PercentOfTheTime) {
  // about 1e4 given: sd of the share sqrt(0.8·0.2/1e4) = 0.004; the bound is about 5 sd
  EXPECT_NEAR(measure({0.01, 0.02}, 5).rewardShare, 0.8, 0.02);    // deserves REWARD
  EXPECT_NEAR(1 - measure({0.3, 0.2}, 6).rewardShare, 0.8, 0.02);  // deserves PUNISH
}

TEST(SimulatedTrainer, UsesTheButtonValues) {
  SimulatedTrainer t({1.0, 1.0}, {2.0, -3.0, 0.01}, 0.05, 1);
  EXPECT_DOUBLE_EQ(t.presses(0, {0.01, 0.0}).value, 2.0);
  EXPECT_DOUBLE_EQ(t.presses(1, {0.5, 0.1}).value, -3.0);
}

}  // namespace
}  // namespace acrl
