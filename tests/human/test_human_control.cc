// A simulated participant's EMG, effect by effect: the reaction delay drawn at each set-point
// change, the plateau and its fatigue, the artefacts' rates, the dual-task cost, and the whole
// signal against hand-computed values.
#include <gtest/gtest.h>

#include <cmath>

#include "core/human/artefacts.h"
#include "core/human/dual_task.h"
#include "core/human/fatigue.h"
#include "core/human/human_control.h"
#include "core/human/reaction_delay.h"
#include "core/signals/simulated_emg.h"

namespace acrl::human {
namespace {

ControlStyle clean() {
  ControlStyle c;
  c.delayMeanSteps = 12.0;
  c.delaySdSteps = 0.0;
  c.amplitude = 0.8;
  c.noiseSd = 0.0;
  c.spikeRate = 0.0;
  c.dropoutRate = 0.0;
  c.fatiguePerWindow = 0.0;
  return c;
}

TEST(ReactionDelay, AFluidTrajectoryKeepsItsFirstDelayAndMultiDrawsAtEachSetPoint) {
  TrajectoryConfig fluid;
  fluid.kind = TrajectoryKind::kFluid;
  ReactionDelay one(20.0, 4.0, fluid, 3);
  const int first = one.delayAt(0);
  for (std::int64_t step = 1; step < 8000; ++step) ASSERT_EQ(one.delayAt(step), first);
  TrajectoryConfig multi;
  multi.kind = TrajectoryKind::kMulti;
  ReactionDelay many(20.0, 4.0, multi, 3);
  int changed = 0, previous = many.delayAt(0);
  for (std::int64_t step = 1; step < 8000; ++step) {
    const int d = many.delayAt(step);
    if (d != previous) {
      ASSERT_EQ(step % 400, 0) << step;  // only where a half window starts
    }
    changed += d != previous;
    previous = d;
  }
  // 19 set-point changes in 8000 steps; a new draw repeats the old delay with chance about
  // 0.1 (sd 4, rounded), so at least 12 of them show
  EXPECT_GE(changed, 12);
}

TEST(ReactionDelay, IsDrawnAnewAtEachChangeAndHeldBetween) {
  const TrajectoryConfig t;
  ReactionDelay delay(20.0, 4.0, t, 11);
  int changes = 0;
  double sum = 0, sumSq = 0;
  int held = delay.delayAt(0);
  for (std::int64_t step = 1; step < 800 * 400; ++step) {
    const int d = delay.delayAt(step);
    if (acrl::setPointChange(t, step)) {
      ++changes;
      sum += d;
      sumSq += double(d) * d;
      held = d;
    } else {
      ASSERT_EQ(d, held) << step;  // no new delay between changes
    }
  }
  ASSERT_EQ(changes, 799);
  const double mean = sum / changes;
  const double sd = std::sqrt(sumSq / changes - mean * mean);
  // rounding to whole steps adds 1/12 step² of variance: sd about sqrt(16 + 1/12) = 4.01;
  // the mean's standard error is 4 / sqrt(799) = 0.14
  EXPECT_NEAR(mean, 20.0, 0.5);
  EXPECT_NEAR(sd, 4.0, 0.4);
}

TEST(ReactionDelay, IsClippedAtZero) {
  ReactionDelay delay(1.0, 10.0, TrajectoryConfig(), 5);
  for (std::int64_t step = 0; step < 80000; ++step) ASSERT_GE(delay.delayAt(step), 0);
}

TEST(Fatigue, LowersThePlateauByTheStatedAmountPerWindow) {
  ControlStyle c = clean();
  c.fatiguePerWindow = 0.01;
  const TrajectoryConfig t;
  EXPECT_DOUBLE_EQ(plateauAt(c, t, 0), 0.8);
  EXPECT_DOUBLE_EQ(plateauAt(c, t, 800), 0.79);
  EXPECT_DOUBLE_EQ(plateauAt(c, t, 400), 0.795);
  EXPECT_NEAR(plateauAt(c, t, 10400), 0.8 - 0.13, 1e-12);
  c.fatiguePerWindow = 0.5;
  EXPECT_EQ(plateauAt(c, t, 8000), 0.0);  // never below 0
}

TEST(Artefacts, SpikesAndDropOutsComeAtTheirRates) {
  ControlStyle c = clean();
  c.spikeRate = 0.01;
  Artefacts spikes(c, 3);
  const int n = 200000;
  int high = 0;
  for (int i = 0; i < n; ++i) high += spikes.apply(0.3) == 1.0;
  // binomial(200000, 0.01): mean 2000, sd 44.5; 5 sd
  EXPECT_NEAR(high, 2000, 223);

  c.spikeRate = 0.0;
  c.dropoutRate = 0.002;
  c.dropoutSteps = 5;
  Artefacts dropouts(c, 4);
  int zero = 0, starts = 0;
  bool was = false;
  for (int i = 0; i < n; ++i) {
    const bool is = dropouts.apply(0.6) == 0.0;
    zero += is;
    starts += is && !was;
    was = is;
  }
  // a drop-out starts at chance 0.002 on a step not already in one: about
  // n·p / (1 + 4p) = 397 of them (sd about 20), each 5 steps long (two may join)
  EXPECT_NEAR(starts, 397, 80);
  EXPECT_GE(zero, 5 * starts - 20);
  EXPECT_LE(zero, 5 * starts + 20 + 5 * 20);
}

TEST(Artefacts, ADropOutLastsItsStepsAndNoneComesWithoutChance) {
  ControlStyle c = clean();
  c.dropoutRate = 1.0;
  c.dropoutSteps = 3;
  Artefacts a(c, 1);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(a.apply(0.5), 0.0);
  Artefacts none(clean(), 1);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(none.apply(0.5), 0.5);
}

TEST(HumanControl, WithoutNoiseIsTheAmplitudeTimesTheIdealEmgDelayed) {
  const TrajectoryConfig t;
  HumanControl emg(clean(), t, 7);
  for (std::int64_t step = 0; step < 3200; ++step)
    ASSERT_DOUBLE_EQ(emg.signal(step), 0.8 * idealEmg(t, step - 12)) << step;
}

TEST(HumanControl, AContinuousIdealEmgIsDelayedAsAWhole) {
  TrajectoryConfig t;
  t.kind = TrajectoryKind::kFluid;
  HumanControl emg(clean(), t, 7);
  for (std::int64_t step = 0; step < 1600; ++step)
    ASSERT_DOUBLE_EQ(emg.signal(step), 0.8 * idealEmg(t, step - 12)) << step;
}

TEST(HumanControl, NoiseIsAddedAndTheSignalClipped) {
  const TrajectoryConfig t;
  ControlStyle c = clean();
  c.amplitude = 1.0;
  c.delayMeanSteps = 0;
  c.noiseSd = 0.2;
  HumanControl emg(c, t, 8);
  int top = 0, bottom = 0;
  for (std::int64_t step = 0; step < 8000; ++step) {
    const double s = emg.signal(step);
    ASSERT_GE(s, 0.0);
    ASSERT_LE(s, 1.0);
    top += s == 1.0;
    bottom += s == 0.0;
  }
  // half the steps are flexed at 1 and half at rest at 0: noise clips about half of each
  EXPECT_NEAR(top, 2000, 200);
  EXPECT_NEAR(bottom, 2000, 200);
}

TEST(HumanControl, WithNoneOfTheNewEffectsIsTheSimulatedEmg) {
  const TrajectoryConfig t;
  ControlStyle c = clean();
  c.amplitude = 1.0;
  c.delayMeanSteps = 6;
  c.noiseSd = 0.07;
  SimulatedEmgConfig old;
  old.delaySteps = 6;
  old.noiseSd = 0.07;
  HumanControl now(c, t, 2017);
  SimulatedEmg before(old, t, 2017);
  for (std::int64_t step = 0; step < 4000; ++step)
    ASSERT_EQ(now.signal(step), before.signal(step)) << step;
}

TEST(HumanControl, TheSameSeedGivesTheSameSignal) {
  const ControlStyle c;  // every effect on
  HumanControl a(c, TrajectoryConfig(), 5), b(c, TrajectoryConfig(), 5);
  HumanControl other(c, TrajectoryConfig(), 6);
  int differ = 0;
  for (std::int64_t step = 0; step < 2000; ++step) {
    const double s = a.signal(step);
    ASSERT_EQ(s, b.signal(step));
    differ += s != other.signal(step);
  }
  EXPECT_GT(differ, 1500);
}

TEST(DualTask, AddsTheParticipantsOwnCosts) {
  HumanParams p;
  p.control.noiseSd = 0.05;
  p.control.delayMeanSteps = 18;
  p.feedback.pressesPerStep = 0.04;
  p.dualTask.noiseFactor = 1.5;
  p.dualTask.extraDelaySteps = 3;
  p.dualTask.feedbackFactor = 0.5;
  const HumanParams cf = underDualTask(p);
  EXPECT_DOUBLE_EQ(cf.control.noiseSd, 0.075);
  EXPECT_DOUBLE_EQ(cf.control.delayMeanSteps, 21);
  EXPECT_DOUBLE_EQ(cf.feedback.pressesPerStep, 0.02);
  EXPECT_EQ(cf.control.amplitude, p.control.amplitude);
  EXPECT_EQ(cf.feedback.accuracy, p.feedback.accuracy);
}

}  // namespace
}  // namespace acrl::human
