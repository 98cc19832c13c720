// Sessions people watch run the Simbody arm unless their parameters file says otherwise; batch
// runs keep the kinematic default.
#include "core/study/live_parameters.h"

#include <gtest/gtest.h>

#include "core/robot/arm.h"
#include "core/study/run.h"

namespace acrl {
namespace {

TEST(LiveParameters, DefaultsAreParametersDefaultsWithTheSimbodyArm) {
  Parameters expected;
  expected.arm = "simbody";
  EXPECT_EQ(liveDefaults(), expected);
  EXPECT_EQ(liveParameters(""), expected);
}

TEST(LiveParameters, BatchDefaultStaysKinematic) { EXPECT_EQ(Parameters{}.arm, "kinematic"); }

TEST(LiveParameters, KeyValueFileWithoutArmGetsSimbodyAndKeepsItsOtherKeys) {
  const Parameters p = liveParameters("# a short pilot\nsteps=300\nsmear=0.5\n");
  EXPECT_EQ(p.arm, "simbody");
  EXPECT_EQ(p.steps, 300);
  EXPECT_EQ(p.feedback.smear, 0.5);
}

TEST(LiveParameters, KeyValueFileThatChoosesTheArmKeepsIt) {
  EXPECT_EQ(liveParameters("steps=300\narm=kinematic\n").arm, "kinematic");
  EXPECT_EQ(liveParameters("arm=simbody\r\n").arm, "simbody");
}

TEST(LiveParameters, CommentedOutArmDoesNotCount) {
  EXPECT_EQ(liveParameters("#arm=kinematic\n").arm, "simbody");
  EXPECT_FALSE(setsParameter("#arm=kinematic\narmModel=x.txt\n", "arm"));
  EXPECT_TRUE(setsParameter("armModel=x.txt\narm=kinematic\n", "arm"));
}

TEST(LiveParameters, JsonFileFollowsTheSameRule) {
  EXPECT_EQ(liveParameters(R"({"steps": 300})").arm, "simbody");
  EXPECT_EQ(liveParameters(R"({"steps": 300})").steps, 300);
  EXPECT_EQ(liveParameters(R"({"arm": "kinematic"})").arm, "kinematic");
}

TEST(LiveParameters, UnreadableFileThrowsAsTheParsersDo) {
  EXPECT_THROW(liveParameters("steps=many\n"), ParameterError);
  EXPECT_THROW(liveParameters("nonsense=1\n"), ParameterError);
  EXPECT_THROW(liveParameters("{\"steps\": "), ParameterError);  // one error type for the file
}

TEST(LiveParameters, ReadsThroughTheOneReaderWithItsChecks) {
  EXPECT_EQ(liveParameters("\xEF\xBB\xBF{\"steps\": 300}").steps, 300);
  EXPECT_EQ(liveParameters("\xEF\xBB\xBFsteps=300\n").arm, "simbody");
  EXPECT_THROW(liveParameters("steps=3\nsteps=4\n"), ParameterError);
  try {
    liveParameters("steps=3\nbogus=1\n", "live.txt");
    FAIL() << "expected ParameterError";
  } catch (const ParameterError& e) {
    EXPECT_STREQ(e.what(), "live.txt line 2, column 1: unknown parameter \"bogus\"");
  }
}

TEST(LiveParameters, SimbodyDefaultBuildsTheSimbodyArm) {
  const Parameters p = liveDefaults();
  EXPECT_TRUE(p.validate().empty());
  EXPECT_EQ(makeArm(p)->name(), "simbody");
}

}  // namespace
}  // namespace acrl
