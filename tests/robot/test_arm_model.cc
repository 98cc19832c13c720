#include "core/robot/arm_model.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/io/text_file.h"
#include "core/robot/arm_kinematics.h"

namespace acrl {
namespace {

const std::string kModelPath = std::string(ACRL_SOURCE_DIR) + "/models/nao_arms.json";

std::string modelText() { return readTextFile(kModelPath); }

// The model text with the first occurrence of `from` replaced.
std::string edited(const std::string& from, const std::string& to) {
  std::string text = modelText();
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

ArmModelError parseError(const std::string& text) {
  try {
    ArmModel::parse(text, "test.json");
  } catch (const ArmModelError& e) {
    return e;
  }
  ADD_FAILURE() << "parsed without error";
  return ArmModelError("", "", "");
}

TEST(ArmModel, ParsesTheNaoV5Values) {
  const ArmModel m = ArmModel::load(kModelPath);
  EXPECT_EQ(m.right.upperArmLengthM, 0.105);
  EXPECT_EQ(m.right.lowerArmLengthM, 0.05595);
  EXPECT_EQ(m.right.elbowOffsetYM, -0.015);
  EXPECT_EQ(m.left.elbowOffsetYM, 0.015);
  EXPECT_EQ(m.left.shoulderOffsetM[1], 0.098);
  EXPECT_EQ(m.left.shoulderOffsetM[2], 0.1);
  EXPECT_EQ(m.left.handOffsetXM, 0.05775);
  EXPECT_EQ(m.left.handOffsetZM, -0.01231);
  EXPECT_EQ(m.left.forearm.massKg, 0.07761);
  EXPECT_EQ(m.left.hand.massKg, 0.18533);
  EXPECT_EQ(m.left.forearm.comM[0], 0.02556);
  EXPECT_EQ(m.right.elbowLowerRad, 0.0349);
  EXPECT_EQ(m.right.elbowUpperRad, 1.5446);
  EXPECT_EQ(m.left.elbowLowerRad, -1.5446);  // LElbowRoll mirrors RElbowRoll
  EXPECT_EQ(m.left.elbowUpperRad, -0.0349);
  EXPECT_EQ(m.left.torqueLimitNm, 1.532);
  EXPECT_EQ(m.left.speedLimitRadPerS, 7.19);
  EXPECT_FALSE(m.source.empty());
}

TEST(ArmModel, TheBuiltInModelIsTheFile) {
  const ArmModel& built = ArmModel::nao();
  const ArmModel file = ArmModel::load(kModelPath);
  EXPECT_EQ(built.left.hand.iyy, file.left.hand.iyy);
  EXPECT_EQ(built.right.shoulderPitchRad, file.right.shoulderPitchRad);
}

TEST(ArmModel, ForearmAndHandMatchTheDesignCardAboutTheElbowAxis) {
  // docs/design.md section 5: forearm + hand about 0.263 kg and Izz about 1.73e-3 kg m^2 about the
  // elbow axis (z of the elbow frame). Parallel axes: Izz_com + m (x^2 + y^2), the hand shifted by
  // the lower arm length.
  const ArmSideModel& a = ArmModel::nao().left;
  const double mf = a.forearm.massKg, mh = a.hand.massKg;
  const double xf = a.forearm.comM[0], yf = a.forearm.comM[1];
  const double xh = a.lowerArmLengthM + a.hand.comM[0], yh = a.hand.comM[1];
  const double izz =
      a.forearm.izz + mf * (xf * xf + yf * yf) + a.hand.izz + mh * (xh * xh + yh * yh);
  EXPECT_NEAR(mf + mh, 0.263, 0.001);
  EXPECT_NEAR(izz, 1.73e-3, 0.02 * 1.73e-3);
}

TEST(ArmModel, SidesAreMirrorImages) {
  const ArmModel& m = ArmModel::nao();
  for (double flexion : {0.0349, 0.6, 1.5446}) {
    const ArmFrames l = armFrames(m.left, flexion), r = armFrames(m.right, flexion);
    EXPECT_NEAR(l.handPoint.x(), r.handPoint.x(), 1e-12);
    EXPECT_NEAR(l.handPoint.y(), -r.handPoint.y(), 1e-12);
    EXPECT_NEAR(l.handPoint.z(), r.handPoint.z(), 1e-12);
  }
}

TEST(ArmModel, FlexionMovesTheHandTowardTheMidlineAndUp) {
  const ArmSideModel& left = ArmModel::nao().left;
  const ArmFrames extended = armFrames(left, 0.35), flexed = armFrames(left, 1.22);
  EXPECT_LT(flexed.handPoint.y(), extended.handPoint.y());  // the left arm is at +y
  EXPECT_GT(flexed.handPoint.z(), extended.handPoint.z());
  // the elbow does not move, and the forearm keeps its length
  EXPECT_NEAR((flexed.elbow() - extended.elbow()).norm(), 0.0, 1e-12);
  EXPECT_NEAR((flexed.wrist() - flexed.elbow()).norm(), 0.05595, 1e-12);
}

TEST(ArmModel, MissingFileNamesTheFile) {
  try {
    ArmModel::load("/nonexistent/arms.json");
    FAIL();
  } catch (const ArmModelError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/arms.json");
    EXPECT_NE(std::string(e.what()).find("/nonexistent/arms.json"), std::string::npos);
  }
}

TEST(ArmModel, MalformedJsonIsReportedWithItsPosition) {
  const ArmModelError e = parseError(edited("\"version\": 1,", "\"version\": 1,,"));
  EXPECT_EQ(e.file(), "test.json");
  EXPECT_NE(e.reason().find("malformed JSON"), std::string::npos) << e.what();
  EXPECT_NE(e.reason().find("line"), std::string::npos) << e.what();
}

TEST(ArmModel, MissingFieldIsNamed) {
  const ArmModelError e = parseError(edited("\"lowerArmLength\": 0.05595,", ""));
  EXPECT_EQ(e.field(), "arms.right.lowerArmLength");
  EXPECT_EQ(e.reason(), "missing");
}

TEST(ArmModel, WrongTypeIsNamed) {
  const ArmModelError e =
      parseError(edited("\"upperArmLength\": 0.105", "\"upperArmLength\": \"long\""));
  EXPECT_EQ(e.field(), "arms.right.upperArmLength");
  EXPECT_NE(e.reason().find("number"), std::string::npos);
}

TEST(ArmModel, NegativeMassIsRefused) {
  const ArmModelError e = parseError(edited("\"mass\": 0.07761", "\"mass\": -0.07761"));
  EXPECT_EQ(e.field(), "arms.right.forearm.mass");
  EXPECT_NE(e.reason().find("positive"), std::string::npos);
}

TEST(ArmModel, InertiaThatIsNotPositiveDefiniteIsRefused) {
  // xy^2 > xx·yy makes the leading 2x2 minor negative
  const ArmModelError e = parseError(edited("\"xy\": 0.0", "\"xy\": 1.0e-4"));
  EXPECT_EQ(e.field(), "arms.right.forearm.inertia");
  EXPECT_NE(e.reason().find("positive definite"), std::string::npos);
}

TEST(ArmModel, InertiaThatBreaksTheTriangleInequalityIsRefused) {
  // positive definite, but xx > yy + zz is impossible for a rigid body
  const ArmModelError e = parseError(edited("\"xx\": 2.4253e-5", "\"xx\": 9.0e-5"));
  EXPECT_EQ(e.field(), "arms.right.forearm.inertia");
  EXPECT_NE(e.reason().find("triangle"), std::string::npos);
}

TEST(ArmModel, LowerLimitAboveUpperIsRefused) {
  const ArmModelError e = parseError(
      edited("\"lower\": 0.0349, \"upper\": 1.5446", "\"lower\": 1.6, \"upper\": 1.5446"));
  EXPECT_EQ(e.field(), "arms.right.elbowRoll");
  EXPECT_NE(e.reason().find("below"), std::string::npos);
}

TEST(ArmModel, UnknownFormatIsRefused) {
  const ArmModelError e = parseError(edited("acrl-arm-model", "urdf"));
  EXPECT_EQ(e.field(), "format");
}

TEST(ArmModel, BatchRefusesAModelWhoseRangeDiffersFromTheTasks) {
  if (std::string(ACRL_CLI_PATH).empty())
    GTEST_SKIP() << "acrl-cli is not built here (the core-only build)";
  const auto dir =
      std::filesystem::temp_directory_path() / ("acrl-range-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  {
    std::ofstream(dir / "narrow.json")
        << edited("\"lower\": -1.5446, \"upper\": -0.0349", "\"lower\": -1.0, \"upper\": -0.2");
  }
  const std::string cmd = std::string(ACRL_CLI_PATH) +
                          " batch --conditions simC --runs 1 --steps 10 --arm simbody --model " +
                          (dir / "narrow.json").string() + " --out " + (dir / "out").string() +
                          " 2>" + (dir / "err.txt").string();
  EXPECT_EQ(WEXITSTATUS(std::system(cmd.c_str())), 2);
  const std::string err = readTextFile(dir / "err.txt");
  EXPECT_NE(err.find("jointMinRad"), std::string::npos) << err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
  std::filesystem::remove_all(dir);
}

TEST(ArmModel, FieldPathsHaveNoLeadingDot) {
  const ArmModelError e = parseError(edited("\"version\": 1,", "\"version\": \"one\","));
  EXPECT_EQ(e.field(), "version");
}

TEST(ArmModel, BatchRefusesToStartWithABadModel) {
  if (std::string(ACRL_CLI_PATH).empty())
    GTEST_SKIP() << "acrl-cli is not built here (the core-only build)";
  const auto dir =
      std::filesystem::temp_directory_path() / ("acrl-model-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  { std::ofstream(dir / "bad.json") << edited("\"mass\": 0.18533", "\"mass\": 0"); }
  const std::string cmd = std::string(ACRL_CLI_PATH) +
                          " batch --conditions simC --runs 1 --steps 10 --arm simbody --model " +
                          (dir / "bad.json").string() + " --out " + (dir / "out").string() + " 2>" +
                          (dir / "err.txt").string();
  const int status = std::system(cmd.c_str());
  EXPECT_EQ(WEXITSTATUS(status), 2);
  const std::string err = readTextFile(dir / "err.txt");
  EXPECT_NE(err.find("bad.json"), std::string::npos) << err;
  EXPECT_NE(err.find("arms.right.hand.mass"), std::string::npos) << err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
  std::filesystem::remove_all(dir);
}

// ---- range checks before Simbody sees a value (H)

// The 1-based line of the first occurrence of `what` in the model file.
int lineOf(const std::string& what) {
  const std::string text = modelText();
  const auto at = text.find(what);
  EXPECT_NE(at, std::string::npos) << what;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

TEST(ArmModel, AbsurdMassIsRefusedNamingTheKeyAndTheLine) {
  // 1e300 reached Simbody, which threw its own exception
  const ArmModelError e = parseError(edited("\"mass\": 0.07761", "\"mass\": 1e300"));
  EXPECT_EQ(e.field(), "arms.right.forearm.mass");
  EXPECT_EQ(e.line(), lineOf("\"mass\": 0.07761"));
  EXPECT_EQ(
      std::string(e.what()).rfind("test.json line " + std::to_string(e.line()) + ", column ", 0),
      0u)
      << e.what();
  EXPECT_NE(e.reason().find("from 1e-06 to 100 kg, not 1e+300"), std::string::npos) << e.reason();
}

TEST(ArmModel, EveryKindOfValueHasItsBounds) {
  const std::pair<const char*, const char*> cases[] = {
      {"\"upperArmLength\": 0.105", "\"upperArmLength\": 1e5"},
      {"\"handOffsetZ\": -0.01231", "\"handOffsetZ\": -1e9"},
      {"\"shoulderOffset\": [0.0, -0.098, 0.1]", "\"shoulderOffset\": [0.0, -0.098, 1e12]"},
      {"\"xx\": 2.4253e-5", "\"xx\": 1e200"},
      {"\"xy\": 0.0", "\"xy\": -1e200"},
      {"\"torqueLimit\": 1.532", "\"torqueLimit\": 1e30"},
      {"\"speedLimit\": 7.19", "\"speedLimit\": 1e30"},
      {"\"shoulderPitch\": 1.2", "\"shoulderPitch\": 1e30"},
      {"\"upperArm\": 0.022", "\"upperArm\": 50"},
      {"\"mass\": 1.0496", "\"mass\": 1e7"},
      {"\"size\": [0.09, 0.15, 0.2]", "\"size\": [0.09, 1e-30, 0.2]"},
  };
  for (const auto& [from, to] : cases) {
    const ArmModelError e = parseError(edited(from, to));
    EXPECT_GT(e.line(), 1) << to << ": " << e.what();
    EXPECT_NE(e.reason().find("must be"), std::string::npos) << to << ": " << e.what();
  }
}

TEST(ArmModel, NumberBeyondADoubleIsRefusedWithItsLine) {
  const ArmModelError e = parseError(edited("\"mass\": 0.07761", "\"mass\": 1e999"));
  EXPECT_NE(e.reason().find("line " + std::to_string(lineOf("\"mass\": 0.07761"))),
            std::string::npos)
      << e.what();
  EXPECT_NE(e.reason().find("number out of range"), std::string::npos) << e.what();
}

TEST(ArmModel, AKeyGivenTwiceIsRefusedNamingBothLines) {
  const int first = lineOf("\"mass\": 0.07761");
  const ArmModelError e =
      parseError(edited("\"com\": [0.02556, -0.00281, 0.00076],",
                        "\"com\": [0.02556, -0.00281, 0.00076],\n\"mass\": 5,"));
  EXPECT_NE(e.reason().find("line " + std::to_string(first + 2) +
                            ", column 1: member \"mass\" appears twice (first on line " +
                            std::to_string(first) + ")"),
            std::string::npos)
      << e.what();
}

TEST(ArmModel, AByteOrderMarkIsSkipped) {
  EXPECT_EQ(ArmModel::parse("\xEF\xBB\xBF" + modelText(), "bom.json").right.upperArmLengthM, 0.105);
}

TEST(ArmModel, BatchRefusesAnAbsurdMassBeforeSimbodySeesIt) {
  if (std::string(ACRL_CLI_PATH).empty())
    GTEST_SKIP() << "acrl-cli is not built here (the core-only build)";
  const auto dir =
      std::filesystem::temp_directory_path() / ("acrl-mass-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  { std::ofstream(dir / "heavy.json") << edited("\"mass\": 0.18533", "\"mass\": 1e300"); }
  const std::string cmd = std::string(ACRL_CLI_PATH) +
                          " batch --conditions simC --runs 1 --steps 10 --arm simbody --model " +
                          (dir / "heavy.json").string() + " --out " + (dir / "out").string() +
                          " 2>" + (dir / "err.txt").string();
  EXPECT_EQ(WEXITSTATUS(std::system(cmd.c_str())), 2);
  const std::string err = readTextFile(dir / "err.txt");
  EXPECT_NE(
      err.find("heavy.json line " + std::to_string(lineOf("\"mass\": 0.18533")) + ", column "),
      std::string::npos)
      << err;
  EXPECT_NE(err.find("arms.right.hand.mass"), std::string::npos) << err;
  EXPECT_EQ(err.find("SimTK"), std::string::npos) << err;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace acrl
