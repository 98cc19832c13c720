// The reaction-delay estimator (docs/design.md section 4, Reaction delay): on records built by
// hand with a known delay, clean and with noise, spikes and drop-outs, and on simulated runs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <functional>

#include "core/analysis/reaction_delay.h"
#include "core/human/human_control.h"
#include "core/human/reaction_delay.h"
#include "core/random/rng.h"
#include "core/study/conditions.h"
#include "core/study/run.h"
#include "core/task/trajectory.h"

namespace acrl::analysis {
namespace {

// One run of `steps` steps whose ideal EMG is `ideal(step)` and whose control signal is
// `signal(step)`.
std::vector<StepRecord> records(std::int64_t steps,
                                const std::function<double(std::int64_t)>& ideal,
                                const std::function<double(std::int64_t)>& signal) {
  std::vector<StepRecord> out;
  for (std::int64_t t = 0; t < steps; ++t) {
    StepRecord r;
    r.step = t;
    r.idealEmg = ideal(t);
    r.emg = signal(t);
    out.push_back(r);
  }
  return out;
}

// The paper's set points: 0 for the first half of each 800-step window, 1 for the second.
double paperIdeal(std::int64_t t) { return idealEmg(TrajectoryConfig{}, t); }

// The participant: amplitude times the ideal of d steps before, with what `artefacts` adds.
struct Participant {
  int delay = 20;
  double amplitude = 0.7;
  double noiseSd = 0.0;
  double spikeRate = 0.0;
  double dropoutRate = 0.0;
  int dropoutSteps = 8;
  std::uint64_t seed = 1;
};

std::vector<StepRecord> participantRun(const Participant& p, std::int64_t steps = 10400) {
  Rng rng(p.seed, RngStream::kEmg);
  std::int64_t dropoutLeft = 0;
  return records(steps, paperIdeal, [&](std::int64_t t) {
    double v = p.amplitude * paperIdeal(t - p.delay) + p.noiseSd * rng.normal();
    if (rng.bernoulli(p.spikeRate)) v = 1.0;
    if (dropoutLeft == 0 && rng.bernoulli(p.dropoutRate)) dropoutLeft = p.dropoutSteps;
    if (dropoutLeft > 0) {
      --dropoutLeft;
      v = 0.0;
    }
    return std::clamp(v, 0.0, 1.0);
  });
}

TEST(ReactionDelay, RecoversAKnownDelayExactlyOnACleanSignalOfAmplitudeShortOfOne) {
  for (int d : {0, 5, 20, 40}) {
    Participant p;
    p.delay = d;
    const std::vector<ChangeResponse> responses = setPointResponses(participantRun(p));
    // 13 windows: 13 rises at k = 400 and 12 falls at k = 0 (the first window starts low)
    ASSERT_EQ(responses.size(), 25u) << "delay " << d;
    EXPECT_EQ(responses[0].step, 400);
    EXPECT_EQ(responses[1].step, 800);
    EXPECT_DOUBLE_EQ(responses[0].toSignal, 0.7);
    EXPECT_DOUBLE_EQ(responses[1].toSignal, 0.0);
    for (const ChangeResponse& r : responses) EXPECT_EQ(r.delaySteps, d) << "at " << r.step;
    EXPECT_EQ(estimateReactionDelaySteps(participantRun(p)), d);
  }
}

TEST(ReactionDelay, RecoversAKnownDelayWithin2StepsThroughNoiseSpikesAndDropouts) {
  for (int d : {0, 5, 20, 40}) {
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      Participant p;
      p.delay = d;
      p.seed = seed;
      p.noiseSd = 0.08;
      p.spikeRate = 0.01;
      p.dropoutRate = 0.003;
      const auto estimate = estimateReactionDelaySteps(participantRun(p));
      ASSERT_TRUE(estimate) << "delay " << d << " seed " << seed;
      EXPECT_NEAR(*estimate, d, 2.0) << "delay " << d << " seed " << seed;
    }
  }
}

TEST(ReactionDelay, ASpikeBeforeTheAnswerAndADropoutAfterItDoNotMoveIt) {
  // one rise at step 100 (plateaus of 100 steps), answered 20 steps later at 0.7
  const auto ideal = [](std::int64_t t) { return t >= 100 ? 1.0 : 0.0; };
  const auto signal = [](std::int64_t t) {
    if (t == 105 || t == 106) return 1.0;  // a spike: 2 steps past half-way too early
    if (t >= 135 && t < 143) return 0.0;   // a drop-out of 8 steps, 15 after the answer
    return t >= 120 ? 0.7 : 0.0;
  };
  const std::vector<ChangeResponse> responses = setPointResponses(records(200, ideal, signal));
  ASSERT_EQ(responses.size(), 1u);
  EXPECT_EQ(responses[0].delaySteps, 20);
  // with the first-crossing rule the spike would have given 5; a drop-out at the onset itself
  // (steps 120-127) is indistinguishable from a later answer: 28
  const auto late = [](std::int64_t t) { return t >= 128 ? 0.7 : 0.0; };
  EXPECT_EQ(setPointResponses(records(200, ideal, late))[0].delaySteps, 28);
}

TEST(ReactionDelay, TheMedianIgnoresALateAnswerAndAnUnansweredChangeIsLeftOut) {
  // plateaus of 100 steps: rises at 100, 300, 500, 700 answered after 10, 10, 40 and 60 steps
  // (60 is past the window, which ends at the plateau's middle); falls after 14 steps
  const auto ideal = [](std::int64_t t) { return (t / 100) % 2 == 1 ? 1.0 : 0.0; };
  const auto signal = [](std::int64_t t) {
    if (t < 100) return 0.1;
    const std::int64_t plateau = t / 100;
    const bool high = plateau % 2 == 1;
    const int delay = !high ? 14 : plateau == 5 ? 40 : plateau == 7 ? 60 : 10;
    return (t % 100 >= delay) == high ? 0.8 : 0.1;  // rest at 0.1: an offset
  };
  const std::vector<StepRecord> run = records(900, ideal, signal);
  const std::vector<ChangeResponse> responses = setPointResponses(run);
  ASSERT_EQ(responses.size(), 7u);
  const std::vector<std::pair<std::int64_t, int>> expected = {
      {100, 10}, {200, 14}, {300, 10}, {400, 14}, {500, 40}, {600, 14}, {800, 14}};
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(responses[i].step, expected[i].first);
    EXPECT_EQ(responses[i].delaySteps, expected[i].second) << "at " << expected[i].first;
    const bool rise = (expected[i].first / 100) % 2 == 1;
    EXPECT_DOUBLE_EQ(responses[i].fromSignal, rise ? 0.1 : 0.8);
    EXPECT_DOUBLE_EQ(responses[i].toSignal, rise ? 0.8 : 0.1);
  }
  // the median of 10, 10, 14, 14, 14, 14, 40 (their mean would be 16.6)
  EXPECT_EQ(estimateReactionDelaySteps(run), 14.0);
}

TEST(ReactionDelay, MeasuresFromTheIdealsHalfWayPointOnARampedIdeal) {
  // ideal ramps 0 -> 1 over steps 100..119 (half-way at 110), the signal follows 15 steps late
  const auto ramp = [](std::int64_t t) {
    return std::clamp(static_cast<double>(t - 100) / 20.0, 0.0, 1.0);
  };
  const auto signal = [&ramp](std::int64_t t) { return 0.6 * ramp(t - 15); };
  const std::vector<ChangeResponse> responses = setPointResponses(records(300, ramp, signal));
  ASSERT_EQ(responses.size(), 1u);
  EXPECT_EQ(responses[0].step, 111);  // the first step with ideal > 0.5
  EXPECT_EQ(responses[0].delaySteps, 15);
}

TEST(ReactionDelay, FindsTheChangesBetweenSeveralSetPoints) {
  // the multi trajectory's ideal EMG with set points 0.35, 0.8, 1.22: levels 0, 0.517, 1 in turn,
  // one per half window of 400 steps; the participant answers 20 steps late at 0.8 of each
  const double levels[] = {0.0, (0.8 - 0.35) / (1.22 - 0.35), 1.0};
  const auto ideal = [&levels](std::int64_t t) { return levels[(t / 400) % 3]; };
  const auto signal = [&](std::int64_t t) {
    return 0.8 * ideal(std::max<std::int64_t>(t - 20, 0));
  };
  const std::vector<ChangeResponse> responses = setPointResponses(records(4800, ideal, signal));
  ASSERT_EQ(responses.size(), 11u);  // every half window but the first starts a change
  for (const ChangeResponse& r : responses) {
    EXPECT_EQ(r.delaySteps, 20) << "at " << r.step;
    EXPECT_NEAR(r.toSignal, 0.8 * r.toIdeal, 1e-12) << "at " << r.step;
  }
  EXPECT_DOUBLE_EQ(responses[0].toIdeal, levels[1]);
  EXPECT_DOUBLE_EQ(responses[2].toIdeal, 0.0);  // from the top back to the lowest
}

TEST(ReactionDelay, NoUsableChangeGivesNoEstimate) {
  EXPECT_FALSE(estimateReactionDelaySteps({}));
  const auto rest = [](std::int64_t) { return 0.0; };
  EXPECT_FALSE(estimateReactionDelaySteps(records(1000, rest, rest)));  // no change
  // the participant never answered
  EXPECT_FALSE(estimateReactionDelaySteps(records(2400, paperIdeal, rest)));
  // answered too weakly: 0.2 of the ideal's step is under kMinResponse
  const auto weak = [](std::int64_t t) { return 0.2 * paperIdeal(t - 20); };
  EXPECT_FALSE(estimateReactionDelaySteps(records(2400, paperIdeal, weak)));
  // a fluid motion: the ideal changes every step, no plateau
  const auto fluid = [](std::int64_t t) { return 0.5 - 0.5 * std::cos(t * 0.01); };
  EXPECT_FALSE(estimateReactionDelaySteps(records(2400, fluid, fluid)));
  // a change too small to be a set-point change
  const auto small = [](std::int64_t t) { return t >= 400 ? 0.2 : 0.0; };
  EXPECT_FALSE(estimateReactionDelaySteps(records(800, small, small)));
}

TEST(ReactionDelay, RecoversTheSimulatedEmgsDelayOnSimulatedRuns) {
  const Condition& simC = *findCondition("simC");
  for (int d : {20, 0, 40}) {
    for (std::uint64_t seed : {1u, 2u}) {
      Parameters params;
      params.emg.delaySteps = d;
      const RunResult run = simulateRun(params, simC, seed);
      const auto estimate = estimateReactionDelaySteps(run.records);
      ASSERT_TRUE(estimate) << "delay " << d << " seed " << seed;
      EXPECT_NEAR(*estimate, d, 2.0) << "delay " << d << " seed " << seed;
    }
  }
}

TEST(ReactionDelay, FindsEachDelayTheHumanModelDrewThroughItsNoiseSpikesAndDropouts) {
  // the human model's defaults: delays N(20, 4) drawn per change, plateau 0.85 with fatigue,
  // noise 0.06, spikes and drop-outs; its ReactionDelay with the same seed tells what it drew
  const TrajectoryConfig trajectory;
  const human::ControlStyle style;
  int changes = 0, exact = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    human::HumanControl control(style, trajectory, seed);
    human::ReactionDelay drawn(style.delayMeanSteps, style.delaySdSteps, trajectory, seed);
    std::vector<int> delays;  // drawn at each change
    const std::vector<StepRecord> run =
        records(10400, paperIdeal, [&](std::int64_t t) { return control.signal(t); });
    for (std::int64_t t = 0; t < 10400; ++t) {
      const int d = drawn.delayAt(t);
      if (human::ReactionDelay::changeStarts(trajectory, t)) delays.push_back(d);
    }
    const std::vector<ChangeResponse> responses = setPointResponses(run);
    ASSERT_EQ(responses.size(), delays.size()) << "seed " << seed;
    for (std::size_t j = 0; j < responses.size(); ++j) {
      ++changes;
      exact += responses[j].delaySteps == delays[j];
      EXPECT_NEAR(responses[j].delaySteps, delays[j], 10) << "seed " << seed << " change " << j;
    }
  }
  EXPECT_EQ(changes, 250);
  EXPECT_GE(exact, 240);  // 249 of 250 when this was written
}

}  // namespace
}  // namespace acrl::analysis
