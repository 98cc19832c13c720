// The study workflow as a state machine, without any widget or database: one test per rule,
// then a walk of every legal path that tries every action in every state it reaches.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>

#include "core/study/randomizer.h"
#include "core/study/study_workflow.h"

namespace acrl {

// gtest prints the enumerators' names
void PrintTo(Refusal r, std::ostream* os) { *os << refusalName(r); }
void PrintTo(WorkflowState s, std::ostream* os) { *os << stateName(s); }

namespace {

using S = WorkflowState;
using A = WorkflowAction;
using R = Refusal;

constexpr A kAllActions[] = {A::kNext,        A::kBack,         A::kRunSimulated,
                             A::kRunPractice, A::kContinue,     A::kShowInstructions,
                             A::kStartPart,   A::kSaveComments, A::kNextParticipant,
                             A::kWithdraw};

StudyFacts study(std::int64_t steps = 10400, double stepMs = 30.0) {
  StudyFacts s;
  s.seed = 2017;
  s.partSteps = steps;
  s.stepMs = stepMs;
  return s;
}

ParticipantFacts participant(int order, int nextPosition = 0, std::int64_t enrolIndex = 0) {
  ParticipantFacts p;
  p.code = "P-7KXR";
  p.enrolIndex = enrolIndex;
  p.conditionOrder = order;
  p.nextPosition = nextPosition;
  p.partSeeds = {111, 222, 333};
  return p;
}

ArmbandFacts myo() { return {true, true}; }

// A workflow at the armband step of participant `p`, with consent.
StudyWorkflow atArmband(const ParticipantFacts& p, const StudyFacts& s = study()) {
  StudyWorkflow w;
  w.selectStudy(s);
  w.apply(A::kNext);
  w.selectParticipant(p);
  w.apply(A::kNext);
  w.setConsentValid(true);
  w.apply(A::kNext);
  return w;
}

// A workflow at the first part left's instruction step, armband ready, no practice.
StudyWorkflow atInstructions(const ParticipantFacts& p, const StudyFacts& s = study()) {
  StudyWorkflow w = atArmband(p, s);
  w.setArmband(myo());
  w.apply(A::kNext);
  w.apply(A::kContinue);
  w.apply(A::kShowInstructions);
  return w;
}

TEST(StudyWorkflow, StartsAtTheStudyStepWhereNextNeedsAStudy) {
  StudyWorkflow w;
  EXPECT_EQ(w.state(), S::kStudy);
  EXPECT_EQ(w.refusal(A::kNext), R::kNoStudy);
  EXPECT_EQ(w.apply(A::kNext), R::kNoStudy);
  EXPECT_EQ(w.state(), S::kStudy);
  EXPECT_EQ(w.selectStudy(study()), R::kNone);
  EXPECT_EQ(w.apply(A::kNext), R::kNone);
  EXPECT_EQ(w.state(), S::kParticipant);
}

TEST(StudyWorkflow, SimulatedConditionsNeedAStudy) {
  StudyWorkflow w;
  EXPECT_EQ(w.refusal(A::kRunSimulated), R::kNoStudy);
  w.selectStudy(study());
  EXPECT_EQ(w.apply(A::kRunSimulated), R::kNone);
  EXPECT_EQ(w.state(), S::kStudy);
}

TEST(StudyWorkflow, TheSimulatedConditionsPairTheirSeeds) {
  const std::vector<PlannedRun> runs = StudyWorkflow::plannedSimulatedRuns(study(40), 2);
  ASSERT_EQ(runs.size(), 4u);
  const char* codes[] = {"simCF", "simCF", "simC", "simC"};
  const std::uint64_t seeds[] = {2017001, 2017002, 2017001, 2017002};
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(runs[k].condition->code, codes[k]);
    EXPECT_EQ(runs[k].seed, seeds[k]);
    EXPECT_EQ(runs[k].steps, 40);
  }
}

TEST(StudyWorkflow, TheStudyAndTheParticipantAreChosenOnlyInTheirSteps) {
  StudyWorkflow w;
  EXPECT_EQ(w.selectParticipant(participant(0)), R::kNotInThisState);
  w.selectStudy(study());
  w.apply(A::kNext);
  EXPECT_EQ(w.selectStudy(study(300)), R::kNotInThisState);
  EXPECT_EQ(w.study()->partSteps, 10400);
  EXPECT_EQ(w.selectParticipant(participant(0)), R::kNone);
  w.apply(A::kNext);
  EXPECT_EQ(w.selectParticipant(participant(1)), R::kNotInThisState);
  EXPECT_EQ(w.participant()->conditionOrder, 0);
}

TEST(StudyWorkflow, NextNeedsAParticipantWhoHasNotWithdrawn) {
  StudyWorkflow w;
  w.selectStudy(study());
  w.apply(A::kNext);
  EXPECT_EQ(w.refusal(A::kNext), R::kNoParticipant);
  EXPECT_EQ(w.refusal(A::kWithdraw), R::kNoParticipant);
  ParticipantFacts gone = participant(2);
  gone.withdrawn = true;
  w.selectParticipant(gone);
  EXPECT_EQ(w.refusal(A::kNext), R::kParticipantWithdrawn);
  EXPECT_EQ(w.refusal(A::kWithdraw), R::kParticipantWithdrawn);
  w.selectParticipant(participant(2));
  EXPECT_EQ(w.apply(A::kNext), R::kNone);
  EXPECT_EQ(w.state(), S::kConsent);
}

TEST(StudyWorkflow, ChoosingAnotherParticipantForgetsTheConsent) {
  StudyWorkflow w;
  w.selectStudy(study());
  w.apply(A::kNext);
  w.selectParticipant(participant(0));
  w.setConsentValid(true);
  w.selectParticipant(participant(1));
  EXPECT_FALSE(w.consentValid());
}

TEST(StudyWorkflow, NoConsentNoNextAndNoRunOfAnyKind) {
  StudyWorkflow w;
  w.selectStudy(study());
  w.apply(A::kNext);
  w.selectParticipant(participant(0));
  w.apply(A::kNext);
  EXPECT_EQ(w.refusal(A::kNext), R::kNoConsent);
  // consent given, then found no longer valid (withdrawn elsewhere, a new form version)
  w.setConsentValid(true);
  w.apply(A::kNext);
  w.setArmband(myo());
  w.apply(A::kNext);
  w.setConsentValid(false);
  EXPECT_EQ(w.refusal(A::kRunPractice), R::kNoConsent);
  w.apply(A::kContinue);
  w.apply(A::kShowInstructions);
  EXPECT_EQ(w.refusal(A::kStartPart), R::kNoConsent);
  EXPECT_EQ(w.apply(A::kStartPart), R::kNoConsent);
  EXPECT_EQ(w.state(), S::kInstructions);
}

TEST(StudyWorkflow, TheArmbandStepWantsAReadySourceWhileHumanControlIsLeft) {
  StudyWorkflow w = atArmband(participant(0));  // C, C+F, F
  EXPECT_TRUE(w.armbandNeeded());
  EXPECT_EQ(w.refusal(A::kNext), R::kArmbandNotReady);
  w.setArmband({true, false});  // a simulated source, for piloting
  EXPECT_EQ(w.apply(A::kNext), R::kNone);
  EXPECT_EQ(w.state(), S::kPractice);
}

TEST(StudyWorkflow, OnlyFLeftNeedsNoArmbandButThePracticeStillDoes) {
  StudyWorkflow w = atArmband(participant(0, 2));  // C, C+F done; F left
  EXPECT_FALSE(w.armbandNeeded());
  EXPECT_EQ(w.apply(A::kNext), R::kNone);
  EXPECT_EQ(w.refusal(A::kRunPractice), R::kArmbandNotReady);
  w.apply(A::kContinue);
  w.apply(A::kShowInstructions);
  EXPECT_EQ(w.refusal(A::kStartPart), R::kNone);  // F simulates the control signal
}

TEST(StudyWorkflow, APartWithHumanControlWantsTheArmbandReadyWhenItStarts) {
  StudyWorkflow w = atInstructions(participant(0));  // part 1 is C
  w.setArmband({false, true});                       // the Myo's link dropped
  EXPECT_EQ(w.refusal(A::kStartPart), R::kArmbandNotReady);
}

TEST(StudyWorkflow, TheArmbandConditionIsTheFirstPartLeftWithHumanControl) {
  EXPECT_EQ(atArmband(participant(5)).armbandCondition()->code, "CF");     // F, C+F, C
  EXPECT_EQ(atArmband(participant(4)).armbandCondition()->code, "C");      // F, C, C+F
  EXPECT_EQ(atArmband(participant(0, 1)).armbandCondition()->code, "CF");  // C done
  EXPECT_EQ(atArmband(participant(0, 2)).armbandCondition()->code, "CF");  // F left: practice's
  EXPECT_EQ(StudyWorkflow().armbandCondition(), nullptr);
}

TEST(StudyWorkflow, ThePracticeLastsTwoMinutesAtTheStudysStepPeriod) {
  EXPECT_EQ(StudyWorkflow::practiceSteps(30.0), 4000);
  EXPECT_EQ(StudyWorkflow::practiceSteps(20.0), 6000);
  EXPECT_EQ(StudyWorkflow::practiceSteps(33.0), 3636);  // 120000 / 33 = 3636.4
  const StudyWorkflow w = atArmband(participant(0), study(10400, 25.0));
  const PlannedRun practice = w.plannedPractice();
  EXPECT_EQ(practice.steps, 4800);
  EXPECT_EQ(practice.condition->code, "CF");
  EXPECT_TRUE(practice.practice);
  EXPECT_EQ(practice.orderPosition, -1);
}

TEST(StudyWorkflow, EachPracticeHasItsOwnReproducibleSeed) {
  StudyWorkflow w = atArmband(participant(0));
  w.setArmband(myo());
  w.apply(A::kNext);
  const std::uint64_t first = w.plannedPractice().seed;
  EXPECT_EQ(atArmband(participant(0)).plannedPractice().seed, first);        // the same inputs
  EXPECT_NE(atArmband(participant(0, 0, 1)).plannedPractice().seed, first);  // another person
  w.apply(A::kRunPractice);
  w.runEnded(RunEnd::kFinished);
  const std::uint64_t second = w.plannedPractice().seed;
  EXPECT_NE(second, first);
  for (std::uint64_t seed : {first, second}) {
    EXPECT_LT(seed, std::uint64_t{1} << 53);  // exact in a CSV reader's double
    for (std::uint64_t part : participant(0).partSeeds) EXPECT_NE(seed, part);
  }
}

TEST(StudyWorkflow, APracticeCanBeRepeatedThenTheSessionContinues) {
  StudyWorkflow w = atArmband(participant(0));
  w.setArmband(myo());
  w.apply(A::kNext);
  for (int k = 1; k <= 3; ++k) {
    EXPECT_EQ(w.apply(A::kRunPractice), R::kNone);
    EXPECT_EQ(w.state(), S::kPracticeRunning);
    EXPECT_EQ(w.runEnded(k == 2 ? RunEnd::kStopped : RunEnd::kFinished), R::kNone);
    EXPECT_EQ(w.state(), S::kPracticeDone);
    EXPECT_EQ(w.practicesRun(), k);
  }
  EXPECT_EQ(w.apply(A::kContinue), R::kNone);
  EXPECT_EQ(w.state(), S::kPartReady);
  EXPECT_EQ(w.position(), 0);
}

TEST(StudyWorkflow, AStoppedPracticeSaysNothingOfTheFirstPart) {
  StudyWorkflow w = atArmband(participant(0));
  w.setArmband(myo());
  w.apply(A::kNext);
  w.apply(A::kRunPractice);
  w.runEnded(RunEnd::kStopped);
  EXPECT_EQ(w.lastRunEnd(), RunEnd::kStopped);
  w.apply(A::kContinue);
  w.apply(A::kShowInstructions);
  EXPECT_EQ(w.state(), S::kInstructions);
  EXPECT_EQ(w.lastRunEnd(), std::nullopt);  // part 1 has not run, so it did not end early
}

TEST(StudyWorkflow, NoPracticeStartsWhileARunIsLive) {
  StudyWorkflow w = atArmband(participant(0));
  w.setArmband(myo());
  w.apply(A::kNext);
  w.apply(A::kRunPractice);
  EXPECT_EQ(w.refusal(A::kRunPractice), R::kRunLive);
  EXPECT_EQ(w.apply(A::kRunPractice), R::kRunLive);
  EXPECT_EQ(w.practicesRun(), 1);
}

TEST(StudyWorkflow, ARunStartedOutsideTheStudyBlocksTheStudysRuns) {
  StudyWorkflow w = atInstructions(participant(0));
  w.setOutsideRunLive(true);
  EXPECT_EQ(w.refusal(A::kStartPart), R::kRunLive);
  EXPECT_EQ(w.participantScreen(), ParticipantScreen::kRobot);  // not the instructions
  EXPECT_EQ(w.screenCondition(), nullptr);
  w.setOutsideRunLive(false);
  EXPECT_EQ(w.refusal(A::kStartPart), R::kNone);
  EXPECT_EQ(w.participantScreen(), ParticipantScreen::kInstructions);
}

TEST(StudyWorkflow, APartStartsOnlyAfterItsInstructionsWereShown) {
  StudyWorkflow w = atArmband(participant(0));
  w.setArmband(myo());
  w.apply(A::kNext);
  w.apply(A::kContinue);
  EXPECT_EQ(w.refusal(A::kStartPart), R::kInstructionsNotShown);
  EXPECT_EQ(w.apply(A::kShowInstructions), R::kNone);
  EXPECT_EQ(w.participantScreen(), ParticipantScreen::kInstructions);
  EXPECT_EQ(w.screenCondition()->code, "C");
  EXPECT_EQ(w.apply(A::kStartPart), R::kNone);
  w.runEnded(RunEnd::kFinished);
  EXPECT_EQ(w.state(), S::kBreak);
  EXPECT_EQ(w.refusal(A::kStartPart), R::kInstructionsNotShown);  // part 2's, after the break
}

TEST(StudyWorkflow, TheParticipantSeesTheRobotWheneverARunIsLiveAndNoInstructions) {
  StudyWorkflow w = atInstructions(participant(2));  // C+F, C, F
  w.apply(A::kStartPart);
  EXPECT_EQ(w.participantScreen(), ParticipantScreen::kRobot);
  EXPECT_EQ(w.screenCondition(), nullptr);
  EXPECT_EQ(w.refusal(A::kShowInstructions), R::kRunLive);
  EXPECT_EQ(w.apply(A::kShowInstructions), R::kRunLive);
  EXPECT_EQ(w.participantScreen(), ParticipantScreen::kRobot);
}

TEST(StudyWorkflow, ThePartsFollowTheParticipantsOrderWithTheirPlannedSeeds) {
  StudyWorkflow w = atInstructions(participant(3));  // C+F, F, C
  const char* expected[] = {"CF", "F", "C"};
  for (int k = 0; k < 3; ++k) {
    const PlannedRun run = w.plannedPart();
    EXPECT_EQ(run.condition->code, expected[k]);
    EXPECT_EQ(run.seed, participant(3).partSeeds[static_cast<std::size_t>(k)]);
    EXPECT_EQ(run.orderPosition, k);
    EXPECT_EQ(run.steps, 10400);
    EXPECT_FALSE(run.practice);
    w.apply(A::kStartPart);
    w.runEnded(RunEnd::kFinished);
    w.apply(A::kShowInstructions);
  }
  EXPECT_EQ(w.state(), S::kComments);
  EXPECT_EQ(w.partsDone(), 3);
  EXPECT_THROW(w.plannedPart(), std::logic_error);
}

TEST(StudyWorkflow, AStoppedOrFailedPartIsRunAgainAfterItsInstructions) {
  for (RunEnd end : {RunEnd::kStopped, RunEnd::kFailed}) {
    StudyWorkflow w = atInstructions(participant(0));
    w.apply(A::kStartPart);
    EXPECT_EQ(w.runEnded(end), R::kNone);
    EXPECT_EQ(w.state(), S::kInstructions);
    EXPECT_EQ(w.position(), 0);
    EXPECT_EQ(w.partsDone(), 0);
    EXPECT_EQ(w.lastRunEnd(), end);
    EXPECT_EQ(w.apply(A::kStartPart), R::kNone);
  }
}

TEST(StudyWorkflow, ARunEndIsRefusedWhenNoRunIsLive) {
  StudyWorkflow w = atInstructions(participant(0));
  EXPECT_EQ(w.runEnded(RunEnd::kFinished), R::kNoRunLive);
  EXPECT_EQ(w.partsDone(), 0);
}

TEST(StudyWorkflow, AResumingParticipantStartsAtTheirNextUnfinishedPart) {
  StudyWorkflow w = atArmband(participant(1, 1));  // C, F, C+F; C done
  w.setArmband(myo());
  w.apply(A::kNext);
  EXPECT_EQ(w.state(), S::kPractice);  // offered, and skipped
  w.apply(A::kContinue);
  EXPECT_EQ(w.position(), 1);
  EXPECT_EQ(w.partsDone(), 1);
  EXPECT_EQ(w.plannedPart().condition->code, "F");
  EXPECT_EQ(w.plannedPart().seed, 222u);
}

TEST(StudyWorkflow, AParticipantWithEveryPartDoneGoesToTheComments) {
  StudyWorkflow w;
  w.selectStudy(study());
  w.apply(A::kNext);
  w.selectParticipant(participant(4, -1));
  EXPECT_EQ(w.apply(A::kNext), R::kNone);
  EXPECT_EQ(w.state(), S::kComments);
  EXPECT_EQ(w.position(), -1);
  EXPECT_EQ(w.partsDone(), 3);
}

TEST(StudyWorkflow, WithdrawalIsNeverDuringALiveRunAndLeavesNoParticipant) {
  StudyWorkflow w = atInstructions(participant(0));
  w.apply(A::kStartPart);
  EXPECT_EQ(w.refusal(A::kWithdraw), R::kRunLive);
  w.runEnded(RunEnd::kFinished);
  EXPECT_EQ(w.apply(A::kWithdraw), R::kNone);
  EXPECT_EQ(w.state(), S::kParticipant);
  EXPECT_FALSE(w.participant().has_value());
  EXPECT_FALSE(w.consentValid());
}

TEST(StudyWorkflow, BackGoesOneStepWhereThatIsSafe) {
  StudyWorkflow w = atInstructions(participant(0));
  const S expected[] = {S::kPartReady, S::kPractice,    S::kArmband,
                        S::kConsent,   S::kParticipant, S::kStudy};
  for (S s : expected) {
    EXPECT_EQ(w.apply(A::kBack), R::kNone);
    EXPECT_EQ(w.state(), s);
  }
  EXPECT_FALSE(w.participant().has_value());  // back to the study: the participant is let go
  EXPECT_EQ(w.refusal(A::kBack), R::kAtFirstStep);
}

TEST(StudyWorkflow, BackNeverLeavesALiveRunNorPassesARecordedPart) {
  StudyWorkflow w = atInstructions(participant(0));
  w.apply(A::kStartPart);
  EXPECT_EQ(w.refusal(A::kBack), R::kRunLive);
  w.runEnded(RunEnd::kFinished);
  EXPECT_EQ(w.refusal(A::kBack), R::kPartRecorded);  // the break
  StudyWorkflow practice = atArmband(participant(0));
  practice.setArmband(myo());
  practice.apply(A::kNext);
  practice.apply(A::kRunPractice);
  EXPECT_EQ(practice.refusal(A::kBack), R::kRunLive);
}

TEST(StudyWorkflow, AQuitCostsNothingLeavesTheParticipantUnfinishedOrAbortsTheRun) {
  StudyWorkflow w;
  EXPECT_EQ(w.quitMeaning(), QuitMeaning::kNothingToLose);
  w.selectStudy(study());
  w.apply(A::kNext);
  w.selectParticipant(participant(0));
  EXPECT_EQ(w.quitMeaning(), QuitMeaning::kNothingToLose);  // nothing begun with them yet
  w.apply(A::kNext);
  EXPECT_EQ(w.quitMeaning(), QuitMeaning::kLeavesParticipantUnfinished);
  StudyWorkflow run = atInstructions(participant(0));
  EXPECT_EQ(run.quitMeaning(), QuitMeaning::kLeavesParticipantUnfinished);
  run.apply(A::kStartPart);
  EXPECT_EQ(run.quitMeaning(), QuitMeaning::kAbortsLiveRun);
}

TEST(StudyWorkflow, ThePartsLengthAndTimeLeftAreMinutesAndSeconds) {
  EXPECT_EQ(StudyWorkflow::clockText(312000), "5:12");
  EXPECT_EQ(StudyWorkflow::clockText(0), "0:00");
  EXPECT_EQ(StudyWorkflow::clockText(59001), "1:00");  // rounded up: 0:00 only at the end
  EXPECT_EQ(StudyWorkflow::clockText(3600000), "60:00");
  EXPECT_EQ(StudyWorkflow::durationMs(10400, 30.0), 312000);
  StudyWorkflow w = atInstructions(participant(0));
  EXPECT_EQ(w.partLengthText(), "5:12");
  EXPECT_EQ(w.timeLeftText(400), "5:12");  // not running: the whole part
  w.apply(A::kStartPart);
  EXPECT_EQ(w.timeLeftText(0), "5:12");
  EXPECT_EQ(w.timeLeftText(400), "5:00");    // 10000 x 30 ms
  EXPECT_EQ(w.timeLeftText(10399), "0:01");  // 30 ms left
  EXPECT_EQ(w.timeLeftText(10400), "0:00");
}

TEST(StudyWorkflow, ThePracticesTimeLeftCountsFromItsTwoMinutes) {
  StudyWorkflow w = atArmband(participant(0));
  w.setArmband(myo());
  w.apply(A::kNext);
  w.apply(A::kRunPractice);
  EXPECT_EQ(w.timeLeftText(0), "2:00");
  EXPECT_EQ(w.timeLeftText(2000), "1:00");  // 2000 x 30 ms
}

TEST(StudyWorkflow, RefusalsAndStatesHaveTheirEnumeratorsNames) {
  EXPECT_EQ(refusalName(R::kNoConsent), "kNoConsent");
  EXPECT_EQ(refusalName(R::kSessionComplete), "kSessionComplete");
  EXPECT_EQ(stateName(S::kPartRunning), "kPartRunning");
  EXPECT_EQ(stateName(S::kDone), "kDone");
}

// ---- the walk: every legal path, every action tried in every state on it ----

// What each state allows once the study, participant, consent and armband are all in place
// (the spec, written out by hand), and why it refuses everything else.
std::set<A> legalIn(S s) {
  switch (s) {
    case S::kStudy:
      return {A::kNext, A::kNewStudy, A::kRunSimulated};
    case S::kParticipant:
      return {A::kNext, A::kBack, A::kEnrol, A::kWithdraw};
    case S::kConsent:
    case S::kArmband:
      return {A::kNext, A::kBack, A::kWithdraw};
    case S::kPractice:
    case S::kPracticeDone:
      return {A::kRunPractice, A::kContinue, A::kBack, A::kWithdraw};
    case S::kPartReady:
      return {A::kShowInstructions, A::kBack, A::kWithdraw};
    case S::kInstructions:
      return {A::kShowInstructions, A::kStartPart, A::kBack, A::kWithdraw};
    case S::kBreak:
      return {A::kShowInstructions, A::kWithdraw};
    case S::kComments:
      return {A::kSaveComments, A::kWithdraw};
    case S::kDone:
      return {A::kNextParticipant, A::kWithdraw};
    default:
      return {};  // a live run: nothing
  }
}

R expectedRefusal(S s, A a) {
  if (s == S::kPracticeRunning || s == S::kPartRunning) return R::kRunLive;
  if (a == A::kBack && s == S::kStudy) return R::kAtFirstStep;
  if (a == A::kBack && (s == S::kBreak || s == S::kComments)) return R::kPartRecorded;
  if (a == A::kBack && s == S::kDone) return R::kSessionComplete;
  if (a == A::kWithdraw && s == S::kStudy) return R::kNoParticipant;
  if (a == A::kStartPart && (s == S::kPartReady || s == S::kBreak)) return R::kInstructionsNotShown;
  return R::kNotInThisState;
}

struct Walk {
  StudyWorkflow w;
  std::string path;
  std::vector<std::string> conditionsRun;
  std::set<S> visited;

  // every action in the current state: allowed exactly when the spec says, else the reason
  void tryEverything() {
    const S s = w.state();
    visited.insert(s);
    const std::set<A> legal = legalIn(s);
    for (A a : kAllActions) {
      const R expected = legal.count(a) ? R::kNone : expectedRefusal(s, a);
      ASSERT_EQ(w.refusal(a), expected)
          << path << " in " << stateName(s) << ", action " << static_cast<int>(a);
    }
    const bool live = s == S::kPracticeRunning || s == S::kPartRunning;
    ASSERT_EQ(w.participantScreen() == ParticipantScreen::kRobot, live) << path;
    ASSERT_EQ(w.quitMeaning() == QuitMeaning::kAbortsLiveRun, live) << path;
    if (!live) {
      ASSERT_EQ(w.runEnded(RunEnd::kFinished), R::kNoRunLive) << path;
    }
    const R outside = live ? R::kRunLive : R::kNotInThisState;
    if (s != S::kStudy) {
      ASSERT_EQ(w.selectStudy(study()), outside) << path;
    }
    if (s != S::kParticipant) {
      ASSERT_EQ(w.selectParticipant(participant(0)), outside) << path;
    }
    // refused actions change nothing
    for (A a : kAllActions)
      if (!legal.count(a)) w.apply(a);
    ASSERT_EQ(w.state(), s) << path;
  }

  void act(A a, S then) {
    tryEverything();
    ASSERT_EQ(w.apply(a), R::kNone) << path << " in " << stateName(w.state());
    ASSERT_EQ(w.state(), then) << path;
  }

  void end(RunEnd e, S then) {
    tryEverything();
    ASSERT_EQ(w.runEnded(e), R::kNone) << path;
    ASSERT_EQ(w.state(), then) << path;
  }

  // there and back again, where back is legal
  void backAndForth(A forward) {
    const S s = w.state();
    ASSERT_EQ(w.apply(A::kBack), R::kNone) << path << " back from " << stateName(s);
    tryEverything();
    ASSERT_EQ(w.apply(forward), R::kNone) << path;
    ASSERT_EQ(w.state(), s) << path;
  }
};

void walk(int order, int resumeAt, int practices, bool goBack) {
  Walk t;
  t.path = "order " + std::to_string(order) + ", resume at " + std::to_string(resumeAt) + ", " +
           std::to_string(practices) + " practice(s)" + (goBack ? ", going back" : "");
  StudyWorkflow& w = t.w;
  ASSERT_EQ(w.refusal(A::kNext), R::kNoStudy);
  w.selectStudy(study(300));
  t.act(A::kNext, S::kParticipant);
  ASSERT_EQ(w.refusal(A::kNext), R::kNoParticipant);
  w.selectParticipant(participant(order, resumeAt));
  t.act(A::kNext, S::kConsent);
  ASSERT_EQ(w.refusal(A::kNext), R::kNoConsent);
  w.setConsentValid(true);
  if (goBack) t.backAndForth(A::kNext);
  t.act(A::kNext, S::kArmband);
  if (w.armbandNeeded()) {
    ASSERT_EQ(w.refusal(A::kNext), R::kArmbandNotReady);
  }
  w.setArmband(myo());
  if (goBack) t.backAndForth(A::kNext);
  t.act(A::kNext, S::kPractice);
  if (goBack) t.backAndForth(A::kNext);
  for (int k = 0; k < practices; ++k) {
    t.act(A::kRunPractice, S::kPracticeRunning);
    t.end(RunEnd::kFinished, S::kPracticeDone);
  }
  if (goBack && practices > 0) {  // back from after a practice, then forward to its start
    t.act(A::kBack, S::kArmband);
    t.act(A::kNext, S::kPractice);
  }
  t.act(A::kContinue, S::kPartReady);
  for (int position = resumeAt; position < 3; ++position) {
    ASSERT_EQ(w.position(), position);
    if (goBack && position == resumeAt) t.backAndForth(A::kContinue);
    t.act(A::kShowInstructions, S::kInstructions);
    ASSERT_EQ(w.screenCondition(), &w.partCondition(position));
    if (goBack) t.backAndForth(A::kShowInstructions);
    t.conditionsRun.emplace_back(w.plannedPart().condition->code);
    t.act(A::kStartPart, S::kPartRunning);
    t.end(RunEnd::kFinished, position < 2 ? S::kBreak : S::kComments);
    if (position < 2) {
      t.tryEverything();
      ASSERT_EQ(w.apply(A::kShowInstructions), R::kNone);
      ASSERT_EQ(w.apply(A::kBack), R::kNone);  // to part ready, then the instructions again
      ASSERT_EQ(w.state(), S::kPartReady);
    }
  }
  t.act(A::kSaveComments, S::kDone);
  t.act(A::kNextParticipant, S::kParticipant);
  ASSERT_FALSE(w.participant().has_value());
  // the parts ran in the participant's order, from where they resumed
  std::vector<std::string> expected;
  for (int p = resumeAt; p < 3; ++p) expected.emplace_back(conditionOrders()[order][p]);
  ASSERT_EQ(t.conditionsRun, expected) << t.path;
  // every state, but the practice's two without a practice and the break with one part left
  const int missed = (practices == 0 ? 2 : 0) + (resumeAt == 2 ? 1 : 0);
  ASSERT_EQ(t.visited.size(), static_cast<std::size_t>(13 - missed)) << t.path;
}

TEST(StudyWorkflowWalk, EveryLegalPathAllowsOnlyWhatTheSpecSays) {
  for (int order = 0; order < 6; ++order)
    for (int resumeAt = 0; resumeAt < 3; ++resumeAt)
      for (int practices : {0, 1, 2})
        for (bool goBack : {false, true}) {
          walk(order, resumeAt, practices, goBack);
          if (HasFatalFailure()) return;
        }
}

// The main path (order 0, one practice) up to the first time `target` is reached.
StudyWorkflow reach(S target) {
  StudyWorkflow w;
  w.selectStudy(study());
  for (int guard = 0; w.state() != target && guard < 40; ++guard) {
    switch (w.state()) {
      case S::kParticipant:
        w.selectParticipant(participant(0));
        w.apply(A::kNext);
        break;
      case S::kConsent:
        w.setConsentValid(true);
        w.apply(A::kNext);
        break;
      case S::kArmband:
        w.setArmband(myo());
        w.apply(A::kNext);
        break;
      case S::kPractice:
        w.apply(A::kRunPractice);
        break;
      case S::kPracticeDone:
        w.apply(A::kContinue);
        break;
      case S::kPartReady:
      case S::kBreak:
        w.apply(A::kShowInstructions);
        break;
      case S::kInstructions:
        w.apply(A::kStartPart);
        break;
      case S::kPracticeRunning:
      case S::kPartRunning:
        w.runEnded(RunEnd::kFinished);
        break;
      case S::kComments:
        w.apply(A::kSaveComments);
        break;
      default:  // kStudy
        w.apply(A::kNext);
        break;
    }
  }
  EXPECT_EQ(w.state(), target);
  return w;
}

TEST(StudyWorkflowWalk, EachStatesQuitMeaning) {
  const std::map<S, QuitMeaning> expected = {
      {S::kStudy, QuitMeaning::kNothingToLose},
      {S::kParticipant, QuitMeaning::kNothingToLose},
      {S::kConsent, QuitMeaning::kLeavesParticipantUnfinished},
      {S::kArmband, QuitMeaning::kLeavesParticipantUnfinished},
      {S::kPractice, QuitMeaning::kLeavesParticipantUnfinished},
      {S::kPracticeRunning, QuitMeaning::kAbortsLiveRun},
      {S::kPracticeDone, QuitMeaning::kLeavesParticipantUnfinished},
      {S::kPartReady, QuitMeaning::kLeavesParticipantUnfinished},
      {S::kInstructions, QuitMeaning::kLeavesParticipantUnfinished},
      {S::kPartRunning, QuitMeaning::kAbortsLiveRun},
      {S::kBreak, QuitMeaning::kLeavesParticipantUnfinished},
      {S::kComments, QuitMeaning::kLeavesParticipantUnfinished},
      {S::kDone, QuitMeaning::kNothingToLose},
  };
  for (const auto& [state, meaning] : expected)
    EXPECT_EQ(reach(state).quitMeaning(), meaning) << stateName(state);
}

TEST(StudyWorkflowWalk, EachStatesParticipantScreen) {
  const std::map<S, ParticipantScreen> expected = {
      {S::kStudy, ParticipantScreen::kWelcome},
      {S::kParticipant, ParticipantScreen::kWelcome},
      {S::kConsent, ParticipantScreen::kWelcome},
      {S::kArmband, ParticipantScreen::kWelcome},
      {S::kPractice, ParticipantScreen::kPracticeInstructions},
      {S::kPracticeRunning, ParticipantScreen::kRobot},
      {S::kPracticeDone, ParticipantScreen::kPracticeOver},
      {S::kPartReady, ParticipantScreen::kWelcome},
      {S::kInstructions, ParticipantScreen::kInstructions},
      {S::kPartRunning, ParticipantScreen::kRobot},
      {S::kBreak, ParticipantScreen::kBreak},
      {S::kComments, ParticipantScreen::kThanks},
      {S::kDone, ParticipantScreen::kThanks},
  };
  for (const auto& [state, screen] : expected)
    EXPECT_EQ(reach(state).participantScreen(), screen) << stateName(state);
  EXPECT_EQ(reach(S::kPractice).screenCondition()->code, "CF");
}

TEST(StudyWorkflowWalk, WithdrawalWhereverItIsAllowedLeavesNoParticipant) {
  for (S state : {S::kParticipant, S::kConsent, S::kArmband, S::kPractice, S::kPracticeDone,
                  S::kPartReady, S::kInstructions, S::kBreak, S::kComments, S::kDone}) {
    StudyWorkflow w = reach(state);
    if (state == S::kParticipant) w.selectParticipant(participant(0));
    EXPECT_EQ(w.apply(A::kWithdraw), R::kNone) << stateName(state);
    EXPECT_EQ(w.state(), S::kParticipant);
    EXPECT_FALSE(w.participant().has_value());
  }
}

}  // namespace
}  // namespace acrl
