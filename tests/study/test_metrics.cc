#include "core/study/metrics.h"

#include <gtest/gtest.h>

#include "core/study/parameters.h"

namespace acrl {
namespace {

std::vector<StepRecord> records(int n) {
  std::vector<StepRecord> r(static_cast<std::size_t>(n));
  for (int t = 0; t < n; ++t) r[t].step = t;
  return r;
}

TEST(Metrics, MaeIsOverTheLast5000Steps) {
  std::vector<StepRecord> r = records(10400);
  for (int t = 0; t < 10400; ++t) r[t].errorRad = t < 5400 ? 1.0 : (t % 2 ? -0.2 : 0.1);
  const RunMetrics m = computeMetrics(r, Parameters{});
  EXPECT_NEAR(m.mae, 0.15, 1e-12);  // half 0.2, half 0.1
  EXPECT_DOUBLE_EQ(m.maeFirst1000, 1.0);
}

TEST(Metrics, WindowMaeHasOneValuePerWholeWindow) {
  std::vector<StepRecord> r = records(2000);  // 2 whole windows of 800, and a partial one
  for (int t = 0; t < 2000; ++t) r[t].errorRad = -static_cast<double>(t / 800);
  const RunMetrics m = computeMetrics(r, Parameters{});
  ASSERT_EQ(m.windowMae.size(), 2u);
  EXPECT_EQ(m.windowMae[0], 0.0);
  EXPECT_EQ(m.windowMae[1], 1.0);
}

TEST(Metrics, EmgErrorAndFeedbackTiming) {
  std::vector<StepRecord> r = records(1600);
  for (int t = 0; t < 1600; ++t) {
    r[t].emg = 0.25;
    r[t].idealEmg = t % 800 >= 400 ? 1.0 : 0.0;
  }
  r[5].pressCount = 1;
  r[805].pressCount = 2;
  r[799].pressCount = 1;
  const RunMetrics m = computeMetrics(r, Parameters{});
  EXPECT_DOUBLE_EQ(m.emgError, (0.25 + 0.75) / 2);
  EXPECT_EQ(m.feedbackCount, 4);
  ASSERT_EQ(m.feedbackTiming.size(), 800u);
  EXPECT_EQ(m.feedbackTiming[5], 3);
  EXPECT_EQ(m.feedbackTiming[799], 1);
  EXPECT_EQ(m.feedbackTiming[0], 0);
}

TEST(Metrics, ConvergenceIsWhereTheMovingMaeSettlesBelowTwiceTheThreshold) {
  // error 1 for steps 0..999, then 0: the window (t-800, t] holds 1799 - t ones, and
  // (1799 - t)/800 < 0.1 first at t = 1720
  std::vector<StepRecord> r = records(4000);
  for (int t = 0; t < 1000; ++t) r[t].errorRad = 1.0;
  EXPECT_EQ(computeMetrics(r, Parameters{}).convergenceStep, 1720);
}

TEST(Metrics, ConvergenceOfAMultiTrajectorySpansOneCycleOfItsSetPoints) {
  // as above, but three set points make a cycle of 3 half windows, 1200 steps: the window
  // (t-1200, t] holds 2199 - t ones, and (2199 - t)/1200 < 0.1 first at t = 2080
  std::vector<StepRecord> r = records(4000);
  for (int t = 0; t < 1000; ++t) r[t].errorRad = 1.0;
  Parameters p;
  p.task.trajectory.kind = TrajectoryKind::kMulti;
  p.task.trajectory.setPoints = {0.35, 0.8, 1.22};
  EXPECT_EQ(computeMetrics(r, p).convergenceStep, 2080);
  p.task.trajectory.setPoints = {0.35, 1.22};  // a cycle of one window: as setpoints
  EXPECT_EQ(computeMetrics(r, p).convergenceStep, 1720);
  p.task.trajectory.kind = TrajectoryKind::kFluid;  // one window per period
  EXPECT_EQ(computeMetrics(r, p).convergenceStep, 1720);
  // the figures stay in windows of windowSteps for every kind
  EXPECT_EQ(computeMetrics(r, p).windowMae.size(), 5u);
  EXPECT_EQ(computeMetrics(r, p).feedbackTiming.size(), 800u);
}

TEST(Metrics, RewardsPunishmentsAndRefusedPressesAreCountedApart) {
  std::vector<StepRecord> r = records(900);
  const auto press = [&r](int t, int rewards, int punishments, int refused) {
    r[t].rewardCount = rewards;
    r[t].punishCount = punishments;
    r[t].pressCount = rewards + punishments;
    r[t].refusedCount = refused;
  };
  press(3, 1, 0, 0);
  press(10, 2, 1, 0);
  press(850, 0, 1, 2);  // the budget ran out: two more were refused
  press(899, 0, 0, 4);
  const RunMetrics m = computeMetrics(r, Parameters{});
  EXPECT_EQ(m.feedbackCount, 5);
  EXPECT_EQ(m.rewardCount, 3);
  EXPECT_EQ(m.punishCount, 2);
  EXPECT_EQ(m.refusedCount, 6);
  EXPECT_EQ(m.feedbackTiming[50], 1);  // refused presses are not in the timing
  EXPECT_EQ(m.feedbackTiming[99], 0);
}

TEST(Metrics, ConvergenceIsMinusOneIfTheErrorReturns) {
  std::vector<StepRecord> r = records(4000);
  for (int t = 0; t < 1000; ++t) r[t].errorRad = 1.0;
  for (int t = 3900; t < 4000; ++t) r[t].errorRad = 1.0;  // 100/800 = 0.125 at the end
  EXPECT_EQ(computeMetrics(r, Parameters{}).convergenceStep, -1);
  // a later, smaller relapse moves the answer past it instead
  for (int t = 3900; t < 4000; ++t) r[t].errorRad = 0.0;
  // 90 ones at 2000..2089: once t - 799 > 2000 the window holds 2889 - t of them, which is
  // below 80 (a mean below 0.1) first at t = 2810
  for (int t = 2000; t < 2090; ++t) r[t].errorRad = 1.0;
  EXPECT_EQ(computeMetrics(r, Parameters{}).convergenceStep, 2810);
}

TEST(Metrics, ConvergenceOfAShortRunIsMinusOne) {
  EXPECT_EQ(convergenceStep(records(500), 800, 0.1), -1);
}

}  // namespace
}  // namespace acrl
