#include "core/study/run.h"

#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "core/robot/kinematic_arm.h"
#include "core/signals/scripted_control.h"

namespace acrl {
namespace {

Parameters shortRun(int steps = 2000) {
  Parameters p;
  p.steps = steps;
  return p;
}

bool sameRecords(const std::vector<StepRecord>& a, const std::vector<StepRecord>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const StepRecord &x = a[i], &y = b[i];
    const double xs[] = {x.timeS,    x.targetRad,   x.learnerRad,  x.errorRad, x.emg,
                         x.idealEmg, x.action,      x.mu,          x.sigma,    x.rewardMdp,
                         x.presses,  x.rewardHuman, x.rewardTotal, x.delta};
    const double ys[] = {y.timeS,    y.targetRad,   y.learnerRad,  y.errorRad, y.emg,
                         y.idealEmg, y.action,      y.mu,          y.sigma,    y.rewardMdp,
                         y.presses,  y.rewardHuman, y.rewardTotal, y.delta};
    if (x.step != y.step || x.pressCount != y.pressCount ||
        std::memcmp(xs, ys, sizeof xs) != 0)  // bit for bit
      return false;
  }
  return true;
}

TEST(Run, SameSeedGivesAnIdenticalRecord) {
  const Condition& simCF = *findCondition("simCF");
  EXPECT_TRUE(sameRecords(simulateRun(shortRun(), simCF, 7).records,
                          simulateRun(shortRun(), simCF, 7).records));
}

TEST(Run, ARunInTheMemoryOfAnEarlierOnesRecordsIsTheSameRun) {
  // a batch worker hands the last run's records back: the run writes into that memory, and
  // its records and metrics are those of a run on its own
  const Condition& simCF = *findCondition("simCF");
  std::vector<StepRecord> earlier = simulateRun(shortRun(3000), simCF, 8).records;
  const StepRecord* const memory = earlier.data();
  const RunResult alone = simulateRun(shortRun(), simCF, 7);
  const RunResult reused = simulateRun(shortRun(), simCF, 7, {}, std::move(earlier));
  EXPECT_TRUE(sameRecords(reused.records, alone.records));
  EXPECT_EQ(reused.records.data(), memory);  // no new allocation: it had room for 2000
  EXPECT_EQ(reused.metrics.mae, alone.metrics.mae);
  EXPECT_EQ(reused.metrics.feedbackCount, alone.metrics.feedbackCount);
  EXPECT_EQ(reused.metrics.convergenceStep, alone.metrics.convergenceStep);
}

TEST(Run, DifferentSeedsGiveDifferentRecords) {
  const Condition& simCF = *findCondition("simCF");
  EXPECT_FALSE(sameRecords(simulateRun(shortRun(), simCF, 7).records,
                           simulateRun(shortRun(), simCF, 8).records));
}

TEST(Run, RecordsAreConsistent) {
  const Parameters p = shortRun();
  const RunResult r = simulateRun(p, *findCondition("simCF"), 3);
  ASSERT_EQ(r.records.size(), 2000u);
  double h = 0.0;
  double previousLearner = p.task.initialAngleRad;
  for (std::size_t t = 0; t < r.records.size(); ++t) {
    const StepRecord& s = r.records[t];
    EXPECT_EQ(s.step, static_cast<std::int64_t>(t));
    EXPECT_DOUBLE_EQ(s.timeS, t * 0.03);
    EXPECT_DOUBLE_EQ(s.targetRad, targetAngle(p.task.trajectory, s.step));
    EXPECT_DOUBLE_EQ(s.errorRad, s.learnerRad - s.targetRad);
    EXPECT_EQ(s.idealEmg, idealEmg(p.task.trajectory, s.step));
    // the learner moved by the clipped action, within the joint range
    const double moved =
        std::clamp(std::clamp(s.action, -0.1, 0.1) + previousLearner, 0.0349, 1.5446);
    EXPECT_DOUBLE_EQ(s.learnerRad, moved);
    EXPECT_EQ(s.rewardMdp, std::abs(s.errorRad) < 0.05 ? 1.0 : -std::abs(s.errorRad));
    h = s.presses + 0.01 * h;
    EXPECT_DOUBLE_EQ(s.rewardHuman, h);
    EXPECT_DOUBLE_EQ(s.rewardTotal, s.rewardMdp + s.rewardHuman);
    EXPECT_GE(s.sigma, 0.01);
    previousLearner = s.learnerRad;
  }
}

TEST(Run, ScriptedPressesCountOnTheirStep) {
  RunInputs in;
  in.presses = std::vector<ScriptedPress>{{10, true}, {20, false}, {20, true}};
  const RunResult r = simulateRun(shortRun(100), *findCondition("F"), 1, in);
  EXPECT_EQ(r.records[10].pressCount, 1);
  EXPECT_DOUBLE_EQ(r.records[10].presses, 1.0);
  EXPECT_EQ(r.records[20].pressCount, 2);
  EXPECT_DOUBLE_EQ(r.records[20].presses, 0.5);
  EXPECT_DOUBLE_EQ(r.records[11].rewardHuman, 0.01);
  EXPECT_EQ(r.metrics.feedbackCount, 3);
  for (int t : {9, 11, 19, 21}) EXPECT_EQ(r.records[t].pressCount, 0);
}

TEST(Run, ScriptedControlIsTheEmgTheAgentSees) {
  RunInputs in;
  in.control = std::vector<double>(100);
  for (int t = 0; t < 100; ++t) (*in.control)[t] = (t % 10) / 10.0;
  const RunResult r = simulateRun(shortRun(100), *findCondition("C"), 1, in);
  for (int t = 0; t < 100; ++t) EXPECT_DOUBLE_EQ(r.records[t].emg, (t % 10) / 10.0);
  EXPECT_EQ(r.metrics.feedbackCount, 0);
}

TEST(Run, HumanConditionsNeedTheirInputs) {
  EXPECT_THROW(simulateRun(shortRun(100), *findCondition("C"), 1), RunError);
  EXPECT_THROW(simulateRun(shortRun(100), *findCondition("F"), 1), RunError);
  RunInputs tooShort;
  tooShort.control = std::vector<double>(50, 0.0);
  tooShort.presses = std::vector<ScriptedPress>{};
  EXPECT_THROW(simulateRun(shortRun(100), *findCondition("CF"), 1, tooShort), RunError);
}

TEST(Run, InvalidParametersAreRefused) {
  Parameters p = shortRun(100);
  p.feedback.smear = 1.5;
  EXPECT_THROW(simulateRun(p, *findCondition("simC"), 1), RunError);
  p = shortRun(100);
  p.arm = "wooden";
  EXPECT_THROW(simulateRun(p, *findCondition("simC"), 1), RunError);
}

TEST(Run, SteppingPastTheEndThrows) {
  Parameters p = shortRun(3);
  KinematicArm arm;
  ScriptedControl control({0, 0, 0});
  NoFeedback none;
  acrl::Run run(p, arm, control, none, 1);
  run.step();
  run.step();
  run.step();
  EXPECT_TRUE(run.done());
  EXPECT_THROW(run.step(), std::logic_error);
}

TEST(Run, SimCHasNoFeedbackAndSimCFHasTheTrainer) {
  EXPECT_EQ(simulateRun(shortRun(), *findCondition("simC"), 2).metrics.feedbackCount, 0);
  const RunResult cf = simulateRun(shortRun(), *findCondition("simCF"), 2);
  EXPECT_GT(cf.metrics.feedbackCount, 100);  // about 10% of 2000
  EXPECT_EQ(cf.feedbackSource, "simulated trainer");
  EXPECT_EQ(cf.arm, "kinematic");
}

TEST(Conditions, TheFiveConditionsAsData) {
  ASSERT_EQ(allConditions().size(), 5u);
  EXPECT_EQ(findCondition("CF")->label, "C+F");
  EXPECT_EQ(findCondition("C")->control, ControlKind::kHuman);
  EXPECT_EQ(findCondition("C")->feedback, FeedbackKind::kNone);
  EXPECT_EQ(findCondition("F")->control, ControlKind::kSimulated);
  EXPECT_EQ(findCondition("F")->feedback, FeedbackKind::kHuman);
  EXPECT_EQ(findCondition("simCF")->feedback, FeedbackKind::kSimulatedTrainer);
  EXPECT_EQ(findCondition("simC")->feedback, FeedbackKind::kNone);
  EXPECT_EQ(findCondition("sim(C)"), nullptr);
}

}  // namespace
}  // namespace acrl
