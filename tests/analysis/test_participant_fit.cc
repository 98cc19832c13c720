// A twin from data (docs/design.md section 4): each estimate of core/analysis/participant_fit on
// records built by hand, and the whole fit on a participant with known parameters logged into a
// real study database.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>

#include "core/analysis/participant_fit.h"
#include "core/analysis/study_loader.h"
#include "core/human/dual_task.h"
#include "core/human/human_control.h"
#include "core/human/human_trainer.h"
#include "core/random/rng.h"
#include "core/signals/simulated_emg.h"
#include "core/store/run_results.h"
#include "core/store/study_database.h"
#include "core/study/conditions.h"
#include "core/study/run.h"
#include "core/task/trajectory.h"
#include "tests/io/temp_dir.h"

namespace acrl::analysis {
namespace {

const TrajectoryConfig kTrajectory{};

// The paper's set-point changes: rises at k = 400 of each window, falls at k = 0 from the
// second window on; change j (0, 1, ...) is at step 400 · (j + 1).
std::int64_t changeStep(int j) { return 400 * static_cast<std::int64_t>(j + 1); }

// A participant's control signal: after change j the signal takes the new level delay(j) steps
// late; the flexed level is amplitude - fatigue · (windows since the start); noise is clipped.
struct Control {
  std::function<int(int)> delay = [](int) { return 20; };
  double amplitude = 0.7;
  double fatiguePerWindow = 0.0;
  double noiseSd = 0.0;
  std::uint64_t seed = 1;
};

std::vector<double> controlSignal(const Control& c, std::int64_t steps) {
  Rng rng(c.seed, RngStream::kEmg);
  std::vector<double> out;
  int next = 0;  // the next change not yet answered
  bool flexed = false;
  for (std::int64_t t = 0; t < steps; ++t) {
    while (changeStep(next) + c.delay(next) <= t) {
      flexed = next % 2 == 0;  // even changes are rises
      ++next;
    }
    const double level =
        flexed ? c.amplitude - c.fatiguePerWindow * static_cast<double>(t) / 800.0 : 0.0;
    out.push_back(std::clamp(level + c.noiseSd * rng.normal(), 0.0, 1.0));
  }
  return out;
}

LoggedRun controlRun(const Control& c, std::int64_t steps = 10400) {
  LoggedRun run;
  const std::vector<double> signal = controlSignal(c, steps);
  for (std::int64_t t = 0; t < steps; ++t) {
    StepRecord r;
    r.step = t;
    r.idealEmg = idealEmg(kTrajectory, t);
    r.targetRad = targetAngle(kTrajectory, t);
    r.emg = signal[static_cast<std::size_t>(t)];
    run.steps.push_back(r);
  }
  return run;
}

TEST(ParticipantFit, ControlDelayIsTheMedianOfTheChangesAndItsSpreadTheirScaledMad) {
  // change j is answered after 17, 20, 23, 17, ... steps: 25 changes, 9 of 17, 8 of 20, 8 of 23
  Control c;
  c.delay = [](int j) { return 20 + (j % 3 - 1) * 3; };
  const auto fit = fitControl({controlRun(c)});
  ASSERT_TRUE(fit);
  EXPECT_EQ(fit->changes, 25);
  EXPECT_DOUBLE_EQ(fit->delayMeanSteps, 20.0);
  // deviations: 0 eight times, 3 seventeen times; median 3
  EXPECT_NEAR(fit->delaySdSteps, 1.4826 * 3.0, 1e-12);
  EXPECT_NEAR(fit->amplitude, 0.7, 1e-12);
  EXPECT_NEAR(fit->fatiguePerWindow, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(fit->noiseSd, 0.0);
}

TEST(ParticipantFit, AmplitudeIsTheFlexedPlateauAtTheStartAndFatigueItsLoss) {
  Control c;
  c.amplitude = 0.9;
  c.fatiguePerWindow = 0.02;  // 0.9 at the start, 0.64 after 13 windows
  const auto fit = fitControl({controlRun(c)});
  ASSERT_TRUE(fit);
  // each plateau's median is the level at its middle's quarter: within half a window's loss
  EXPECT_NEAR(fit->amplitude, 0.9, 0.01);
  EXPECT_NEAR(fit->fatiguePerWindow, 0.02, 0.001);
}

TEST(ParticipantFit, NoiseIsTheRobustSdAroundThePlateausDespiteClippingAtRest) {
  for (double sd : {0.03, 0.06, 0.12}) {
    Control c;
    c.noiseSd = sd;
    c.amplitude = 0.8;
    const auto fit = fitControl({controlRun(c, 10400)});
    ASSERT_TRUE(fit);
    EXPECT_NEAR(fit->noiseSd, sd, 0.1 * sd) << "sd " << sd;
    EXPECT_NEAR(fit->delayMeanSteps, 20.0, 2.0) << "sd " << sd;
  }
  EXPECT_FALSE(fitControl({}));
}

TEST(ParticipantFit, SpikesAtRestAndDropoutsOnAFlexedPlateauAreCountedPerStepSeen) {
  LoggedRun run = controlRun(Control{});                     // answers 20 steps late
  run.steps[1000].emg = 1.0;                                 // at rest after the fall at 800
  run.steps[2700].emg = 1.0;                                 // at rest after the fall at 2400
  run.steps[2701].emg = 0.0;                                 // (a drop-out at rest is not seen)
  for (int t = 1300; t < 1308; ++t) run.steps[t].emg = 0.0;  // flexed after the rise at 1200
  for (int t = 1500; t < 1512; ++t) run.steps[t].emg = 0.0;
  run.steps[4500].emg = 0.36;  // flexed after the rise at 4400: not below half-way (0.35)
  const auto fit = fitControl({run});
  ASSERT_TRUE(fit);
  EXPECT_EQ(fit->spikes, 2);
  EXPECT_EQ(fit->dropouts, 2);
  // from 25 steps after each change to its plateau's end: 12 falls and 13 rises of 375 steps
  EXPECT_EQ(fit->restStepsSeen, 12 * 375);
  EXPECT_EQ(fit->flexedStepsSeen, 13 * 375);
  EXPECT_DOUBLE_EQ(fit->spikeRate, 2.0 / 4500.0);
  EXPECT_DOUBLE_EQ(fit->dropoutRate, 2.0 / 4875.0);
  EXPECT_EQ(fit->dropoutSteps, 10);  // the median of 8 and 12
  EXPECT_EQ(fit->delayMeanSteps, 20.0);
  EXPECT_NEAR(fit->amplitude, 0.7, 1e-12);

  const auto clean = fitControl({controlRun(Control{})});
  ASSERT_TRUE(clean);
  EXPECT_EQ(clean->spikes + clean->dropouts, 0);
  EXPECT_FALSE(clean->dropoutSteps);
}

// A feedback run: the target of the paper's trajectory, an error outside the band that grows
// or shrinks at random (so the deserved press is that of a coin), and presses from `press`,
// which sees the step, whether the target moves, and the running count of rest or moving steps.
using PressRule = std::function<void(StepRecord& r, std::int64_t t, bool moving, std::int64_t n)>;

LoggedRun feedbackRun(const PressRule& press, std::uint64_t seed = 3) {
  LoggedRun run;
  Rng rng(seed, RngStream::kTrainer);
  std::int64_t rest = 0, moving = 0;
  for (std::int64_t t = 0; t < 10400; ++t) {
    StepRecord r;
    r.step = t;
    r.targetRad = targetAngle(kTrajectory, t);
    r.errorRad = 0.1 + 0.05 * rng.uniform();
    const bool moves = t > 0 && r.targetRad != run.steps.back().targetRad;
    press(r, t, moves, moves ? moving++ : rest++);
    run.steps.push_back(r);
  }
  return run;
}

TEST(ParticipantFit, PressRatesAtRestAndWhileTheTargetMoves) {
  // a press every 25th step at rest (0.04) and every 100th while the target moves (0.01)
  const LoggedRun run = feedbackRun([](StepRecord& r, std::int64_t, bool moving, std::int64_t n) {
    if (n % (moving ? 100 : 25) == 0) r.rewardCount = 1;
  });
  const auto fit = fitFeedback({run, run});
  ASSERT_TRUE(fit);
  // 13 windows: ramps of 50 moving steps at k = 400 and (from the second window) at k = 0
  EXPECT_EQ(fit->movingSteps, 2 * 25 * 50);
  EXPECT_EQ(fit->restSteps, 2 * (10400 - 25 * 50));
  // 9150 rest steps: presses at n = 0, 25, ..., 9125: 366; 1250 moving steps: 13 presses
  EXPECT_EQ(fit->presses, 2 * (366 + 13));
  EXPECT_DOUBLE_EQ(fit->pressesPerStep, 366.0 / 9150.0);
  EXPECT_DOUBLE_EQ(fit->movingFactor, (13.0 / 1250.0) / (366.0 / 9150.0));
  EXPECT_DOUBLE_EQ(fit->pressesPerRun, 366.0 + 13.0);
}

TEST(ParticipantFit, RefusedPressesArePressesToo) {
  const LoggedRun run = feedbackRun([](StepRecord& r, std::int64_t t, bool, std::int64_t) {
    if (t % 20 == 0) (t < 5200 ? r.punishCount : r.refusedCount) = 1;
  });
  const auto fit = fitFeedback({run});
  ASSERT_TRUE(fit);
  EXPECT_EQ(fit->presses, 520);
  EXPECT_FALSE(fitFeedback({feedbackRun([](StepRecord&, std::int64_t, bool, std::int64_t) {})}));
}

// Presses every 10th step judging the step `delay` before; a share `bias` of them is REWARD
// whatever they judge (every 1/bias-th), every `wrongEvery`-th of the others the wrong button.
LoggedRun judgingRun(int delay, double bias, int wrongEvery) {
  LoggedRun run = feedbackRun([](StepRecord&, std::int64_t, bool, std::int64_t) {});
  int k = 0;
  for (std::size_t i = static_cast<std::size_t>(delay); i < run.steps.size(); i += 10) {
    ++k;
    bool reward = deservesReward(run.steps, i - static_cast<std::size_t>(delay), 0.05);
    if (bias > 0.0 && k % static_cast<int>(std::lround(1.0 / bias)) == 0) {
      reward = true;
    } else if (k % wrongEvery == 0) {
      reward = !reward;
    }
    (reward ? run.steps[i].rewardCount : run.steps[i].punishCount) = 1;
  }
  return run;
}

TEST(ParticipantFit, PressDelayIsTheLagOfBestAgreementAndAccuracyTheShareDeserved) {
  for (int delay : {0, 10, 33}) {
    const auto fit = fitFeedback({judgingRun(delay, 0.0, 5)});  // accuracy 0.8, no bias
    ASSERT_TRUE(fit);
    EXPECT_EQ(fit->pressDelaySteps, delay);
    EXPECT_NEAR(fit->agreement, 0.8, 0.01);
    ASSERT_TRUE(fit->rewardBias && fit->accuracy);
    EXPECT_NEAR(*fit->rewardBias, 0.0, 0.05);
    EXPECT_NEAR(*fit->accuracy, 0.8, 0.03);
  }
}

TEST(ParticipantFit, RewardBiasIsTheShareOfFavouredPressesWhateverTheyJudge) {
  // half the presses REWARD whatever they judge, the others always right: pR = 1, qR = 0.5
  const auto fit = fitFeedback({judgingRun(12, 0.5, 1 << 30)});
  ASSERT_TRUE(fit && fit->rewardBias && fit->accuracy);
  EXPECT_EQ(fit->pressDelaySteps, 12);
  EXPECT_NEAR(*fit->rewardBias, 0.5, 0.05);
  EXPECT_NEAR(*fit->accuracy, 1.0, 0.05);
}

TEST(ParticipantFit, TheDeservedPressIsTheTrainersRule) {
  std::vector<StepRecord> s(3);
  s[0].errorRad = 0.2;
  s[1].errorRad = -0.1;  // outside the band, smaller
  s[2].errorRad = 0.15;  // outside, larger
  EXPECT_FALSE(deservesReward(s, 0, 0.05));
  EXPECT_TRUE(deservesReward(s, 1, 0.05));
  EXPECT_FALSE(deservesReward(s, 2, 0.05));
  EXPECT_TRUE(deservesReward(s, 2, 0.2));  // inside a wider band
}

TEST(ParticipantFit, TheDualTaskCostComparesCFWithCAndWithF) {
  Control c;
  c.noiseSd = 0.05;
  Control cf = c;
  cf.noiseSd = 0.075;
  cf.delay = [](int) { return 26; };
  ParticipantRuns runs;
  runs.control = {controlRun(c)};
  const auto every = [](int n) {
    return [n](StepRecord& r, std::int64_t t, bool, std::int64_t) {
      if (t % n == 0) r.rewardCount = 1;
    };
  };
  runs.dualTask = {controlRun(cf)};
  for (std::size_t i = 0; i < runs.dualTask[0].steps.size(); ++i)
    if (i % 50 == 0) runs.dualTask[0].steps[i].rewardCount = 1;
  runs.feedback = {feedbackRun(every(25))};
  const ParticipantFit fit = fitParticipant(runs);
  EXPECT_NEAR(fit.params.control.delayMeanSteps, 20.0, 1.0);
  EXPECT_NEAR(fit.params.control.noiseSd, 0.05, 0.005);
  EXPECT_NEAR(fit.params.dualTask.extraDelaySteps, 6.0, 1.0);
  EXPECT_NEAR(fit.params.dualTask.noiseFactor, 1.5, 0.15);
  EXPECT_NEAR(fit.params.feedback.pressesPerStep, 0.04, 0.001);
  EXPECT_NEAR(fit.params.dualTask.feedbackFactor, 0.5, 0.02);
  // every press in F is REWARD: the leaning is full (b = pR + qR - 1 = 1), and with it nothing
  // is left to tell the accuracy by
  EXPECT_EQ(fit.params.feedback.rewardBias, 1.0);
  // no drop-out was seen: its length cannot be told
  const std::vector<std::string> kept = {"control.dropoutSteps", "feedback.accuracy"};
  EXPECT_EQ(fit.params.control.spikeRate, 0.0);
  EXPECT_EQ(fit.params.control.dropoutRate, 0.0);
  EXPECT_EQ(fit.kept, kept);

  // only F: the control and the dual-task cost keep the defaults, and say so
  ParticipantRuns onlyF;
  onlyF.feedback = runs.feedback;
  const ParticipantFit partial = fitParticipant(onlyF);
  const human::HumanParams defaults;
  EXPECT_EQ(partial.params.control.delayMeanSteps, defaults.control.delayMeanSteps);
  EXPECT_EQ(partial.params.dualTask.feedbackFactor, defaults.dualTask.feedbackFactor);
  EXPECT_NE(std::find(partial.kept.begin(), partial.kept.end(), "control.delayMeanSteps"),
            partial.kept.end());
  EXPECT_NE(std::find(partial.kept.begin(), partial.kept.end(), "dualTask.feedbackFactor"),
            partial.kept.end());
}

// ---- the twin: a participant with known parameters, logged into a real study database ----

// The participant: a delay drawn per change from N(delayMean, delaySd); presses of a REWARD or
// PUNISH at random at `restRate` per step at rest and restRate · movingFactor while moving (in
// C+F, times feedbackFactor).
struct KnownParticipant {
  double delayMean = 20.0;
  double delaySd = 3.0;
  double extraDelay = 5.0;  // in C+F
  double amplitude = 0.8;
  double noiseSd = 0.06;
  double restRate = 0.05;
  double movingFactor = 0.3;
  double feedbackFactor = 0.6;
};

RunInputs participantInputs(const KnownParticipant& p, const Condition& condition,
                            const Parameters& params, std::uint64_t seed) {
  RunInputs in;
  Rng rng(seed, RngStream::kTrainer);
  const bool dual = condition.code == "CF";
  if (condition.control == ControlKind::kHuman) {
    Control c;
    c.amplitude = p.amplitude;
    c.noiseSd = p.noiseSd;
    c.seed = seed;
    std::vector<int> delays;
    for (int j = 0; j < 64; ++j) {
      const double d = p.delayMean + (dual ? p.extraDelay : 0.0) + p.delaySd * rng.normal();
      delays.push_back(std::max(0, static_cast<int>(std::lround(d))));
    }
    c.delay = [delays](int j) { return delays[static_cast<std::size_t>(j)]; };
    in.control = controlSignal(c, params.steps);
    in.controlName = "twin test";
  }
  if (condition.humanFeedback()) {
    std::vector<ScriptedPress> presses;
    const TrajectoryConfig& trajectory = params.task.trajectory;
    for (std::int64_t t = 0; t < params.steps; ++t) {
      const bool moving = t > 0 && targetAngle(trajectory, t) != targetAngle(trajectory, t - 1);
      const double rate =
          p.restRate * (moving ? p.movingFactor : 1.0) * (dual ? p.feedbackFactor : 1.0);
      if (rng.bernoulli(rate)) presses.push_back({t, rng.bernoulli(0.5)});
    }
    in.presses = presses;
  }
  return in;
}

TEST(ParticipantFit, ATwinFittedFromAStudyDatabaseRecoversTheParticipant) {
  const test::TempDir dir("acrl-fit");
  store::StudyDatabase db((dir.path() / "study.sqlite").string());
  const Parameters params;
  const std::int64_t study = db.createStudy("Twin", 7, params.toJson().dump(), "builtin");
  const store::ParticipantRow person = db.enrolParticipant(study);
  const store::ParticipantRow other = db.enrolParticipant(study);
  const KnownParticipant known;
  for (const store::ParticipantRow& p : {person, other}) {
    for (int position = 0; position < 3; ++position) {
      store::RunInfo info;
      info.arm = params.arm;
      info.stepsPlanned = params.steps;
      const std::int64_t id = db.startParticipantRun(p.id, position, info);
      const store::RunRow row = db.run(id);
      const Condition& condition = *findCondition(row.info.condition);
      KnownParticipant who = known;
      if (p.id == other.id) who.delayMean = 40.0;  // someone else: not to be mixed in
      store::storeRunResult(db, id,
                            simulateRun(params, condition, row.info.seed,
                                        participantInputs(who, condition, params, row.info.seed)));
    }
  }

  const ParticipantRuns runs = loadParticipantRuns(db, person.code);
  ASSERT_EQ(runs.control.size(), 1u);
  ASSERT_EQ(runs.dualTask.size(), 1u);
  ASSERT_EQ(runs.feedback.size(), 1u);
  const ParticipantFit fit = fitParticipant(runs);
  const human::HumanParams& twin = fit.params;
  EXPECT_NEAR(twin.control.delayMeanSteps, known.delayMean, 2.0);
  EXPECT_NEAR(twin.dualTask.extraDelaySteps, known.extraDelay, 2.0);
  EXPECT_NEAR(twin.control.delaySdSteps, known.delaySd, 1.5);
  EXPECT_NEAR(twin.control.amplitude, known.amplitude, 0.03);
  EXPECT_NEAR(twin.control.noiseSd, known.noiseSd, 0.1 * known.noiseSd);
  EXPECT_NEAR(twin.feedback.pressesPerStep, known.restRate, 0.1 * known.restRate);
  EXPECT_NEAR(twin.feedback.movingFactor, known.movingFactor, 0.15);  // from 19 presses
  EXPECT_NEAR(twin.dualTask.feedbackFactor, known.feedbackFactor, 0.1);
  // presses at random: half REWARD whatever the arm did, so no leaning and a coin's accuracy
  ASSERT_TRUE(fit.feedback && fit.feedback->rewardBias);
  EXPECT_NEAR(*fit.feedback->rewardBias, 0.0, 0.1);

  EXPECT_THROW(loadParticipantRuns(db, "P-NONE"), AnalysisError);
  EXPECT_THROW(loadParticipantRuns(db, person.code, "Another study"), AnalysisError);
}

// ---- the twin of a participant of the human model (core/human) ----

// One run of `condition` with the human model in the person's place (under its dual-task cost
// in C+F); the simulated EMG where the condition does not take the person's control.
RunResult humanModelRun(const Parameters& params, const Condition& condition,
                        const human::HumanParams& who, std::uint64_t seed) {
  const human::HumanParams p = condition.code == "CF" ? human::underDualTask(who) : who;
  const std::unique_ptr<Arm> arm = makeArm(params);
  std::unique_ptr<ControlSource> control;
  if (condition.control == ControlKind::kHuman)
    control = std::make_unique<human::HumanControl>(p.control, params.task.trajectory, seed);
  else
    control = std::make_unique<SimulatedEmg>(params.emg, params.task.trajectory, seed);
  std::unique_ptr<FeedbackSource> feedback;
  if (condition.humanFeedback())
    feedback = std::make_unique<human::HumanTrainer>(
        p.feedback, params.feedback, params.task.reward.thresholdRad, params.task.trajectory, seed);
  else
    feedback = std::make_unique<NoFeedback>();
  Run run(params, *arm, *control, *feedback, seed);
  RunResult result;
  while (!run.done()) result.records.push_back(run.step());
  measureRun(run, result);
  return result;
}

// Logs `who` through C, C+F and F into a new study of `db`; returns their code.
std::string logParticipant(store::StudyDatabase& db, const human::HumanParams& who) {
  const Parameters params;
  const std::int64_t study = db.createStudy("Twin " + std::to_string(db.studies().size()), 11,
                                            params.toJson().dump(), "builtin");
  const store::ParticipantRow person = db.enrolParticipant(study);
  for (int position = 0; position < 3; ++position) {
    store::RunInfo info;
    info.arm = params.arm;
    info.stepsPlanned = params.steps;
    const std::int64_t id = db.startParticipantRun(person.id, position, info);
    const store::RunRow row = db.run(id);
    store::storeRunResult(
        db, id, humanModelRun(params, *findCondition(row.info.condition), who, row.info.seed));
  }
  return person.code;
}

TEST(ParticipantFit, ATwinOfAHumanModelParticipantRecoversTheirDelayAndPressRate) {
  const test::TempDir dir("acrl-fit-human");
  store::StudyDatabase db((dir.path() / "study.sqlite").string());
  human::HumanParams sparse;  // the model's defaults: delay 20 (sd 4), 0.04 presses per step
  sparse.feedback.pressesPerStep = 0.02;  // under 400 presses per run in F
  sparse.feedback.rewardBias = 0.3;
  human::HumanParams keen;
  keen.control.delayMeanSteps = 28.0;
  keen.control.amplitude = 0.7;
  keen.control.noiseSd = 0.1;
  keen.feedback.pressesPerStep = 0.08;  // over 400
  keen.feedback.pressDelaySteps = 18.0;
  keen.feedback.accuracy = 0.9;
  for (const human::HumanParams& who : {sparse, keen}) {
    const ParticipantFit fit = fitParticipant(loadParticipantRuns(db, logParticipant(db, who)));
    const human::HumanParams& twin = fit.params;
    const auto& c = who.control;
    const auto& f = who.feedback;
    SCOPED_TRACE("delay " + std::to_string(c.delayMeanSteps) + ", rate " +
                 std::to_string(f.pressesPerStep));
    // the bar: delay within 2 steps, press rate within 10 %
    EXPECT_NEAR(twin.control.delayMeanSteps, c.delayMeanSteps, 2.0);
    EXPECT_NEAR(twin.feedback.pressesPerStep, f.pressesPerStep, 0.1 * f.pressesPerStep);
    // and the rest, as closely as one run of each condition tells them: the sparse
    // participant's F has under 200 presses, so the standard error of the leaning is about
    // 0.06 and that of the dual-task feedback factor about 0.08
    EXPECT_NEAR(twin.control.amplitude, c.amplitude, 0.03);
    EXPECT_NEAR(twin.control.noiseSd, c.noiseSd, 0.15 * c.noiseSd);
    EXPECT_NEAR(twin.dualTask.extraDelaySteps, who.dualTask.extraDelaySteps, 2.0);
    // about 10 spikes and 7 drop-outs are seen in one run: a Poisson count's spread is a third
    EXPECT_NEAR(twin.control.spikeRate, c.spikeRate, c.spikeRate);
    EXPECT_NEAR(twin.control.dropoutRate, c.dropoutRate, c.dropoutRate);
    EXPECT_NEAR(twin.control.dropoutSteps, c.dropoutSteps, 1);
    EXPECT_NEAR(twin.dualTask.noiseFactor, who.dualTask.noiseFactor, 0.2);
    EXPECT_NEAR(twin.dualTask.feedbackFactor, who.dualTask.feedbackFactor, 0.15);
    EXPECT_NEAR(twin.feedback.movingFactor, f.movingFactor, 0.15);
    EXPECT_NEAR(twin.feedback.pressDelaySteps, f.pressDelaySteps, 1.0);
    EXPECT_NEAR(twin.feedback.rewardBias, f.rewardBias, 0.2);
    EXPECT_NEAR(twin.feedback.accuracy, f.accuracy, 0.1);
  }
}

}  // namespace
}  // namespace acrl::analysis
