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
