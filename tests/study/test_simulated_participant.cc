// Simulated participants for demo studies: the "even" population as the first demo
// participants, runs that use their control and feedback where the condition takes a
// person's, the dual-task cost in C+F, and the names a run records.
#include "core/study/simulated_participant.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/human/builtin_populations.h"
#include "core/signals/simulated_emg.h"
#include "core/signals/simulated_trainer.h"

namespace acrl {
namespace {

Parameters shortRun() {
  Parameters p;
  p.steps = 1600;
  p.maeTailSteps = 800;
  return p;
}

int presses(const RunResult& r) {
  int n = 0;
  for (const StepRecord& s : r.records) n += s.pressCount;
  return n;
}

// a participant with none of the human model's effects but noise and a fixed delay
SimulatedParticipant plain() {
  SimulatedParticipant p;
  p.human = human::drawParticipants(human::evenPopulation(), 1, 0)[0];
  p.population = "even";
  return p;
}

TEST(SimulatedParticipants, EvenSpreadsOverTheDocumentedRanges) {
  const auto people = simulatedParticipants(3);
  ASSERT_EQ(people.size(), 3u);
  // u = 0, 0.5, 1 and v = 0.5, 1, 0 (u shifted by one)
  EXPECT_DOUBLE_EQ(people[0].human.control.noiseSd, 0.05);
  EXPECT_DOUBLE_EQ(people[2].human.control.noiseSd, 0.15);
  EXPECT_EQ(people[1].human.control.delayMeanSteps, 8);
  EXPECT_DOUBLE_EQ(people[1].human.feedback.pressesPerStep, 0.15);
  EXPECT_DOUBLE_EQ(people[2].human.feedback.accuracy, 0.9);
  EXPECT_EQ(people[0].population, "even");
  EXPECT_EQ(simulatedParticipants(1).size(), 1u);
}

// The run of condition `code` as the demo study made it before the human model: the simulated
// EMG with the participant's noise and delay, the simulated trainer with their rates.
RunResult runBeforeTheHumanModel(const SimulatedParticipant& p, const char* code,
                                 std::uint64_t seed) {
  const Parameters params = shortRun();
  const Condition& c = *findCondition(code);
  SimulatedEmgConfig emg;
  emg.noiseSd = p.human.control.noiseSd;
  emg.delaySteps = static_cast<int>(p.human.control.delayMeanSteps);
  TrainerConfig trainer;
  trainer.pGive = p.human.feedback.pressesPerStep;
  trainer.pCorrect = p.human.feedback.accuracy;
  std::unique_ptr<Arm> arm = makeArm(params);
  SimulatedEmg control(c.control == ControlKind::kHuman ? emg : params.emg, params.task.trajectory,
                       seed);
  SimulatedTrainer withFeedback(trainer, params.feedback, params.task.reward.thresholdRad, seed);
  NoFeedback without;
  FeedbackSource& feedback = c.humanFeedback() ? static_cast<FeedbackSource&>(withFeedback)
                                               : static_cast<FeedbackSource&>(without);
  Run run(params, *arm, control, feedback, seed);
  RunResult result;
  while (!run.done()) result.records.push_back(run.step());
  return result;
}

TEST(SimulatedParticipants, EvenRunsAreTheDemoStudysRunsBeforeTheHumanModel) {
  const auto people = simulatedParticipants(3);
  for (const char* code : {"C", "CF", "F"}) {
    for (int i = 0; i < 3; ++i) {
      const RunResult now = simulateParticipantRun(shortRun(), *findCondition(code), people[i],
                                                   static_cast<std::uint64_t>(40 + i));
      const RunResult before = runBeforeTheHumanModel(people[i], code, 40 + i);
      ASSERT_EQ(now.records.size(), before.records.size());
      for (std::size_t t = 0; t < now.records.size(); ++t)
        ASSERT_EQ(stepRecordValues(now.records[t]), stepRecordValues(before.records[t]))
            << code << " participant " << i << " step " << t;
    }
  }
}

TEST(SimulatedParticipants, ConditionCHasNoFeedbackAndUsesTheParticipantsEmg) {
  SimulatedParticipant p = plain();
  p.human.control.noiseSd = 0.0;
  p.human.control.delayMeanSteps = 10;
  const RunResult r = simulateParticipantRun(shortRun(), *findCondition("C"), p, 3);
  EXPECT_EQ(presses(r), 0);
  EXPECT_EQ(r.controlSource, "simulated participant (even)");
  // noise-free and 10 steps late: the signal at step 410 is the ideal EMG of step 400 (flexed)
  EXPECT_EQ(r.records[405].emg, 0.0);
  EXPECT_EQ(r.records[410].emg, 1.0);
}

TEST(SimulatedParticipants, ConditionCFIsNoisierLaterAndSparserByTheParticipantsFactors) {
  SimulatedParticipant p = plain();
  p.human.control.noiseSd = 0.0;
  p.human.control.delayMeanSteps = 10;
  p.human.dualTask.extraDelaySteps = 5;
  p.human.feedback.pressesPerStep = 0.2;
  p.human.dualTask.feedbackFactor = 0.25;
  const RunResult c = simulateParticipantRun(shortRun(), *findCondition("C"), p, 4);
  const RunResult cf = simulateParticipantRun(shortRun(), *findCondition("CF"), p, 4);
  const RunResult f = simulateParticipantRun(shortRun(), *findCondition("F"), p, 4);
  EXPECT_EQ(c.records[412].emg, 1.0);
  EXPECT_EQ(cf.records[412].emg, 0.0);  // 15 steps late in C+F
  EXPECT_EQ(cf.records[415].emg, 1.0);
  // 1600 steps: F about 0.2 · 1600 = 320 presses (sd 16), C+F a quarter of that, 80 (sd 9)
  EXPECT_NEAR(presses(f), 320, 70);
  EXPECT_NEAR(presses(cf), 80, 40);
  EXPECT_EQ(f.feedbackSource, "simulated trainer (even)");
  EXPECT_EQ(f.controlSource, "simulated");  // F's control is the simulated EMG

  p.human.control.noiseSd = 0.05;
  p.human.dualTask.noiseFactor = 2.0;
  auto spread = [](const RunResult& r) {
    double sumSq = 0;
    for (std::size_t t = 500; t < 750; ++t) sumSq += std::pow(r.records[t].emg - 1.0, 2);
    return std::sqrt(sumSq / 250);  // a flexed plateau: clipped at 1, half-normal below it
  };
  const double inC = spread(simulateParticipantRun(shortRun(), *findCondition("C"), p, 5));
  const double inCF = spread(simulateParticipantRun(shortRun(), *findCondition("CF"), p, 5));
  // the half-normal's root mean square below 1 is sd / sqrt(2): 0.035 and 0.071
  EXPECT_NEAR(inC, 0.035, 0.008);
  EXPECT_NEAR(inCF, 0.071, 0.015);
}

TEST(SimulatedParticipants, TheSameSeedGivesTheSameRun) {
  SimulatedParticipant p;
  p.human = human::drawParticipants(human::paper2017Population(), 3, 2017)[1];
  p.population = "paper2017";
  const RunResult a = simulateParticipantRun(shortRun(), *findCondition("CF"), p, 9);
  const RunResult b = simulateParticipantRun(shortRun(), *findCondition("CF"), p, 9);
  ASSERT_EQ(a.records.size(), b.records.size());
  for (std::size_t t = 0; t < a.records.size(); ++t)
    ASSERT_EQ(stepRecordValues(a.records[t]), stepRecordValues(b.records[t])) << t;
  EXPECT_EQ(a.controlSource, "simulated participant (paper2017)");
}

}  // namespace
}  // namespace acrl
