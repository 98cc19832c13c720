// The arm factory: the arms a run can drive, by name, and the robot models it refuses.
#include "core/robot/arm_factory.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "core/io/text_file.h"
#include "tests/io/temp_dir.h"

namespace acrl {
namespace {

// the task's default joint range, which the built-in Nao's left elbow spans
ArmSpec naoSpec(const std::string& kind) {
  ArmSpec spec;
  spec.kind = kind;
  const ArmSideModel& left = ArmModel::nao().left;
  spec.flexionMinRad =
      std::min(left.flexionFromRoll(left.elbowLowerRad), left.flexionFromRoll(left.elbowUpperRad));
  spec.flexionMaxRad =
      std::max(left.flexionFromRoll(left.elbowLowerRad), left.flexionFromRoll(left.elbowUpperRad));
  return spec;
}

TEST(ArmFactory, BuildsTheArmItIsNamed) {
  EXPECT_EQ(makeArm(naoSpec("kinematic"))->name(), "kinematic");
  EXPECT_EQ(makeArm(naoSpec("simbody"))->name(), "simbody");
}

TEST(ArmFactory, AnUnknownArmIsRefusedByName) {
  try {
    makeArm(naoSpec("hydraulic"));
    FAIL() << "expected ArmSpecError";
  } catch (const ArmSpecError& e) {
    EXPECT_STREQ(e.what(), "unknown arm \"hydraulic\"");
  }
}

TEST(ArmFactory, AModelWhoseElbowDoesNotSpanTheTasksRangeIsRefused) {
  ArmSpec spec = naoSpec("simbody");
  spec.flexionMaxRad += 0.1;
  try {
    makeArm(spec);
    FAIL() << "expected ArmSpecError";
  } catch (const ArmSpecError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("robot model: the left elbow's flexion range [", 0), 0u)
        << e.what();
  }
  spec.kind = "kinematic";  // the ideal servo has no model to disagree with
  EXPECT_EQ(makeArm(spec)->name(), "kinematic");
}

TEST(ArmFactory, AnUnreadableModelFileIsRefusedAsTheRobotModel) {
  const test::TempDir dir("arm-factory");
  ArmSpec spec = naoSpec("simbody");
  spec.modelFile = (dir.path() / "model.json").string();
  writeTextFileAtomic(spec.modelFile, "{ not json");
  try {
    robotModel(spec);
    FAIL() << "expected ArmSpecError";
  } catch (const ArmSpecError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("robot model: ", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace acrl
