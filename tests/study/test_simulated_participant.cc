// Simulated participants for demo studies: their spread, and runs that use their control and
// feedback where the condition takes a person's.
#include "core/study/simulated_participant.h"

#include <gtest/gtest.h>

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

TEST(SimulatedParticipants, SpreadEvenlyOverTheDocumentedRanges) {
  const auto people = simulatedParticipants(3);
  ASSERT_EQ(people.size(), 3u);
  // u = 0, 0.5, 1 and v = 0.5, 1, 0 (u shifted by one)
  EXPECT_DOUBLE_EQ(people[0].emg.noiseSd, 0.05);
  EXPECT_DOUBLE_EQ(people[1].emg.noiseSd, 0.10);
  EXPECT_DOUBLE_EQ(people[2].emg.noiseSd, 0.15);
  EXPECT_EQ(people[0].emg.delaySteps, 4);
  EXPECT_EQ(people[1].emg.delaySteps, 8);
  EXPECT_EQ(people[2].emg.delaySteps, 0);
  EXPECT_DOUBLE_EQ(people[0].trainer.pGive, 0.10);
  EXPECT_DOUBLE_EQ(people[1].trainer.pGive, 0.15);
  EXPECT_DOUBLE_EQ(people[2].trainer.pGive, 0.05);
  EXPECT_DOUBLE_EQ(people[2].trainer.pCorrect, 0.9);
  EXPECT_EQ(simulatedParticipants(1).size(), 1u);
}

TEST(SimulatedParticipants, ConditionCHasNoFeedbackAndUsesTheParticipantsEmg) {
  SimulatedParticipant p;
  p.emg.noiseSd = 0.0;
  p.emg.delaySteps = 10;
  const RunResult r = simulateParticipantRun(shortRun(), *findCondition("C"), p, 3);
  EXPECT_EQ(presses(r), 0);
  EXPECT_EQ(r.controlSource, "simulated participant");
  // noise-free and 10 steps late: the signal at step 410 is the ideal EMG of step 400 (flexed)
  EXPECT_EQ(r.records[405].emg, 0.0);
  EXPECT_EQ(r.records[410].emg, 1.0);
}

TEST(SimulatedParticipants, FeedbackConditionsPressAtTheParticipantsRate) {
  SimulatedParticipant eager, sparing;
  eager.trainer.pGive = 0.3;
  sparing.trainer.pGive = 0.03;
  const Condition& f = *findCondition("F");
  const int many = presses(simulateParticipantRun(shortRun(), f, eager, 5));
  const int few = presses(simulateParticipantRun(shortRun(), f, sparing, 5));
  // 1600 steps: about 480 and 48 presses (binomial sd about 18 and 7)
  EXPECT_GT(many, 400);
  EXPECT_LT(many, 560);
  EXPECT_GT(few, 20);
  EXPECT_LT(few, 80);
}

TEST(SimulatedParticipants, TheSameSeedGivesTheSameRun) {
  const SimulatedParticipant p = simulatedParticipants(3)[1];
  const RunResult a = simulateParticipantRun(shortRun(), *findCondition("CF"), p, 9);
  const RunResult b = simulateParticipantRun(shortRun(), *findCondition("CF"), p, 9);
  ASSERT_EQ(a.records.size(), b.records.size());
  for (std::size_t t = 0; t < a.records.size(); ++t)
    ASSERT_EQ(stepRecordValues(a.records[t]), stepRecordValues(b.records[t])) << t;
}

}  // namespace
}  // namespace acrl
