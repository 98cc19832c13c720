// The agent learns the task: 30 seeds of the simulated conditions with the kinematic arm,
// checked against the design's reference figures (docs/design.md section 4, Metrics and
// reference figures).
#include <gtest/gtest.h>

#include "core/stats/descriptive.h"
#include "core/study/run.h"

namespace acrl {
namespace {

constexpr int kSeeds = 30;

std::vector<RunMetrics> runSeeds(const char* condition) {
  std::vector<RunMetrics> out;
  for (int seed = 1; seed <= kSeeds; ++seed)
    out.push_back(simulateRun(Parameters{}, *findCondition(condition), seed).metrics);
  return out;
}

// one sweep of 30 full runs serves both sim(C) checks
TEST(Learning, SimCMedianMaeIsAtMostPoint12RadAndEveryRunEndsBetterThanItStarts) {
  const std::vector<RunMetrics> runs = runSeeds("simC");
  std::vector<double> mae;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    mae.push_back(runs[i].mae);
    EXPECT_LT(runs[i].mae, runs[i].maeFirst1000) << "seed " << i + 1;
  }
  EXPECT_LE(quantile(mae, 0.5), 0.12);
}

TEST(Learning, SimCFGivesAbout1040FeedbacksPerRun) {
  // 10400 steps · P(give) 0.1 = 1040; sd sqrt(10400·0.1·0.9) = 30.6, so ±130 is > 4 sd
  const std::vector<RunMetrics> runs = runSeeds("simCF");
  std::vector<double> counts;
  for (const RunMetrics& m : runs) {
    EXPECT_NEAR(m.feedbackCount, 1040, 130);
    counts.push_back(m.feedbackCount);
  }
  // the median of 30 has sd about 1.25·30.6/sqrt(30) = 7
  EXPECT_NEAR(quantile(counts, 0.5), 1040, 25);
}

}  // namespace
}  // namespace acrl
