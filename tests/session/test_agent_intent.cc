// The agent's intent as angles: the learner's angle before the step plus the clipped mean
// displacement, and mu ± sigma likewise, clamped to the joint (MirrorTask::step()).
#include <gtest/gtest.h>

#include "core/session/agent_intent.h"

namespace acrl {
namespace {

MirrorTaskConfig task() {
  MirrorTaskConfig t;  // joint [0.0349, 1.5446], displacement clipped to ±0.1, start at 0.35
  return t;
}

TEST(AgentIntent, IsTheLearnerBeforeTheStepPlusTheDisplacement) {
  const AgentIntent i = agentIntent(task(), 0.5, 0.02, 0.03);
  EXPECT_DOUBLE_EQ(i.meanRad, 0.52);
  EXPECT_DOUBLE_EQ(i.lowRad, 0.49);   // 0.5 + (0.02 - 0.03)
  EXPECT_DOUBLE_EQ(i.highRad, 0.55);  // 0.5 + (0.02 + 0.03)
}

TEST(AgentIntent, TheDisplacementIsClippedAsTheTaskClipsIt) {
  // mu 0.08, sigma 0.05: mu + sigma = 0.13 is clipped to 0.1
  const AgentIntent i = agentIntent(task(), 0.5, 0.08, 0.05);
  EXPECT_DOUBLE_EQ(i.meanRad, 0.58);
  EXPECT_DOUBLE_EQ(i.lowRad, 0.53);
  EXPECT_DOUBLE_EQ(i.highRad, 0.6);
  // a wide sigma spans at most ±0.1 about the learner
  const AgentIntent wide = agentIntent(task(), 0.5, 0.0, 3.0);
  EXPECT_DOUBLE_EQ(wide.lowRad, 0.4);
  EXPECT_DOUBLE_EQ(wide.highRad, 0.6);
}

TEST(AgentIntent, TheAngleIsClampedToTheJoint) {
  // 1.5 + 0.1 is past the joint's 1.5446; 0.05 - 0.1 is below its 0.0349
  EXPECT_DOUBLE_EQ(agentIntent(task(), 1.5, 0.2, 0.0).meanRad, 1.5446);
  EXPECT_DOUBLE_EQ(agentIntent(task(), 0.05, -0.2, 0.0).meanRad, 0.0349);
}

TEST(AgentIntent, EachRecordStartsFromTheOneBefore) {
  std::vector<StepRecord> records(3);
  records[0].mu = 0.01;
  records[0].learnerRad = 0.36;
  records[1].mu = -0.02;
  records[1].sigma = 0.01;
  records[1].learnerRad = 0.30;
  records[2].mu = 0.05;
  const std::vector<AgentIntent> i = agentIntents(task(), 0.35, records);
  ASSERT_EQ(i.size(), 3u);
  EXPECT_DOUBLE_EQ(i[0].meanRad, 0.36);  // 0.35 (the start) + 0.01
  EXPECT_DOUBLE_EQ(i[1].meanRad, 0.34);  // 0.36 - 0.02
  EXPECT_DOUBLE_EQ(i[1].lowRad, 0.33);
  EXPECT_DOUBLE_EQ(i[1].highRad, 0.35);
  EXPECT_DOUBLE_EQ(i[2].meanRad, 0.35);  // 0.30 + 0.05
}

}  // namespace
}  // namespace acrl
