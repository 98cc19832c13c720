#include "core/emg/emg_calibrator.h"

#include <gtest/gtest.h>

#include <vector>

namespace acrl {
namespace {

// A sample alternating in sign every sample (so |x| is constant): amplitude 1 on every
// channel, `flexAmplitude` on channel 2.
myo::EmgSample alternating(int n, int flexAmplitude) {
  const int sign = n % 2 ? 1 : -1;
  myo::EmgSample s;
  s.fill(static_cast<std::int8_t>(sign));
  s[2] = static_cast<std::int8_t>(sign * flexAmplitude);
  return s;
}

// no high-pass, so the MAV of the alternating samples is exactly their amplitude
EmgPipelineConfig plainConfig() {
  EmgPipelineConfig c;
  c.highPassHz = 0.0;
  c.deadZone = 0.1;
  return c;
}

TEST(EmgCalibrator, ContrastWeightsFollowTheFlexionMinusRestContrast) {
  // constant features: the spread is floored at 1 count, so weights ∝ contrast (4 and 2)
  const std::vector<EmgChannels> rest(10, EmgChannels{2, 2, 2, 2, 2, 2, 2, 2});
  const std::vector<EmgChannels> flex(10, EmgChannels{2, 2, 6, 2, 2, 4, 1, 2});
  const auto w = EmgCalibrator::weightsFor(EmgReduction::kContrast, rest, flex);
  ASSERT_TRUE(w);
  const EmgChannels expected = {0, 0, 4.0 / 6, 0, 0, 2.0 / 6, 0, 0};
  for (std::size_t c = 0; c < 8; ++c) EXPECT_NEAR((*w)[c], expected[c], 1e-12) << c;
}

TEST(EmgCalibrator, ContrastWeightsDivideBySpread) {
  // channel 0: contrast 4, rest/flex values ±3 around the median (robust sd 1.4826·3);
  // channel 1: contrast 4, constant (spread floored at 1)
  std::vector<EmgChannels> rest, flex;
  for (int i = 0; i < 9; ++i) {
    const double d = (i % 3 - 1) * 3.0;  // -3, 0, 3: the median is 0, the MAD 3
    rest.push_back({10 + d, 10, 0, 0, 0, 0, 0, 0});
    flex.push_back({14 + d, 14, 0, 0, 0, 0, 0, 0});
  }
  const auto w = EmgCalibrator::weightsFor(EmgReduction::kContrast, rest, flex);
  ASSERT_TRUE(w);
  const double w0 = 4.0 / (1.4826 * 3.0), w1 = 4.0;
  EXPECT_NEAR((*w)[0], w0 / (w0 + w1), 1e-12);
  EXPECT_NEAR((*w)[1], w1 / (w0 + w1), 1e-12);
}

TEST(EmgCalibrator, PrincipalComponentOfARankOneSpread) {
  // flexion moves channels 1 and 3 together: the covariance is rank one along e1 + e3
  const std::vector<EmgChannels> rest(20, EmgChannels{1, 1, 1, 1, 1, 1, 1, 1});
  const std::vector<EmgChannels> flex(20, EmgChannels{1, 6, 1, 6, 1, 1, 1, 1});
  const auto w = EmgCalibrator::weightsFor(EmgReduction::kPrincipal, rest, flex);
  ASSERT_TRUE(w);
  for (std::size_t c = 0; c < 8; ++c) EXPECT_NEAR((*w)[c], c == 1 || c == 3 ? 0.5 : 0.0, 1e-9) << c;
}

TEST(EmgCalibrator, NoContrastIsDegenerate) {
  const std::vector<EmgChannels> same(10, EmgChannels{3, 3, 3, 3, 3, 3, 3, 3});
  EXPECT_FALSE(EmgCalibrator::weightsFor(EmgReduction::kContrast, same, same));
  EXPECT_FALSE(EmgCalibrator::weightsFor(EmgReduction::kPrincipal, same, same));
}

TEST(EmgCalibrator, LabelledSamplesGiveRestAndFlexLevels) {
  EmgCalibrator cal(plainConfig());
  int n = 0;
  for (; n < 1000; ++n) cal.add(alternating(n, 1), false);
  for (; n < 2000; ++n) cal.add(alternating(n, 21), true);
  const EmgCalibration c = cal.fromLabels();
  EXPECT_EQ(c.method, "contrast");
  EXPECT_EQ(c.derivedFrom, "labels");
  EXPECT_NEAR(c.weights[2], 1.0, 1e-12);
  EXPECT_NEAR(c.rest, 1.0, 1e-12);
  EXPECT_NEAR(c.flex, 21.0, 1e-12);
  EXPECT_EQ(c.deadZone, 0.1);
  // 0.7 s (140 samples) dropped after the start and after the cue change
  EXPECT_EQ(c.restSamples, 860);
  EXPECT_EQ(c.flexSamples, 860);
}

TEST(EmgCalibrator, CueLeadingOnsetBy0_6sDoesNotMoveTheFlexLevel) {
  // flexion cued for 1 s, but the muscle only contracts 0.6 s after the cue: without the
  // 0.7 s skip, most flexion samples would read as rest and the median would be 1
  EmgCalibrator cal(plainConfig());
  int n = 0;
  for (; n < 400; ++n) cal.add(alternating(n, 1), false);
  for (; n < 520; ++n) cal.add(alternating(n, 1), true);  // 0.6 s lead
  for (; n < 600; ++n) cal.add(alternating(n, 21), true);
  const EmgCalibration c = cal.fromLabels();
  EXPECT_NEAR(c.flex, 21.0, 1e-12);
}

TEST(EmgCalibrator, FlexionWeakerThanRestThrows) {
  EmgCalibrator cal(plainConfig());
  int n = 0;
  // channel 2 weaker at flexion: no positive contrast anywhere, and the mean falls too
  for (; n < 400; ++n) cal.add(alternating(n, 9), false);
  for (; n < 800; ++n) cal.add(alternating(n, 1), true);
  EXPECT_THROW(cal.fromLabels(), EmgCalibrationError);
}

TEST(EmgCalibrator, MeanFallbackIsTakenAndNamed) {
  // channel 0 swings 0/100 in both classes, channel 2 reads 1 at rest and 3 flexed: the first
  // principal component is channel 0, whose rest and flex medians agree (50), so the
  // calibration falls back to the mean: medians (50 + 1) / 8 and (50 + 3) / 8
  EmgPipelineConfig config = plainConfig();
  config.reduction = EmgReduction::kPrincipal;
  config.windowMs = 5.0;  // one sample: the features are |x|
  config.onsetSkipS = 0.0;
  config.minSeparation = 0.0;  // channel 0's swing hides the small contrast: d is about 0.02
  EmgCalibrator cal(config);
  for (int n = 0; n < 802; ++n) {
    myo::EmgSample s{};
    s[0] = static_cast<std::int8_t>(n % 2 ? 100 : 0);
    s[2] = static_cast<std::int8_t>(n < 401 ? 1 : 3);
    cal.add(s, n >= 401);
  }
  const EmgCalibration c = cal.fromLabels();
  EXPECT_EQ(c.method, "mean (fallback from principal)");
  EXPECT_NEAR(c.rest, 51.0 / 8, 1e-9);
  EXPECT_NEAR(c.flex, 53.0 / 8, 1e-9);
}

// One-sample window, no high-pass, no onset skip: the features are |x|, the same on every
// channel, and the first sample of each phase is dropped (the window's one sample). Each phase
// cycles base, base + 2, base + 4: its median is base + 2 and its MAD 2.
EmgCalibrator cycledPhases(int restBase, int flexBase) {
  EmgPipelineConfig config = plainConfig();
  config.windowMs = 5.0;
  config.onsetSkipS = 0.0;
  EmgCalibrator cal(config);
  for (const auto& [base, flex] : {std::make_pair(restBase, false), std::make_pair(flexBase, true)})
    for (int i = 0; i <= 300; ++i) {
      myo::EmgSample s;
      s.fill(static_cast<std::int8_t>(base + 2 * (i % 3)));
      cal.add(s, flex);
    }
  return cal;
}

TEST(EmgCalibrator, SeparationIsTheLevelDifferenceOverThePooledRobustSd) {
  // rest median 4, flexion median 16, both MADs 2: d = 12 / (1.4826 · 2) = 4.0469
  const EmgCalibration c = cycledPhases(2, 14).fromLabels();
  EXPECT_NEAR(c.rest, 4.0, 1e-12);
  EXPECT_NEAR(c.flex, 16.0, 1e-12);
  EXPECT_NEAR(c.separation, 12.0 / (1.4826 * 2.0), 1e-9);
  EXPECT_EQ(c.restSamples, 300);
}

TEST(EmgCalibrator, FlexionThatDoesNotSeparateFromRestIsRefused) {
  // rest median 4, flexion median 12, MADs 2: d = 8 / 2.9652 = 2.698, below the 3.5 required,
  // although flexion is plainly stronger than rest
  const EmgCalibrator cal = cycledPhases(2, 10);
  try {
    cal.fromLabels();
    FAIL() << "a calibration with d = 2.7 was accepted";
  } catch (const EmgSeparationError& e) {
    EXPECT_NEAR(e.refused().separation, 8.0 / (1.4826 * 2.0), 1e-9);
    EXPECT_NEAR(e.refused().rest, 4.0, 1e-12);
    EXPECT_NEAR(e.refused().flex, 12.0, 1e-12);
    EXPECT_EQ(e.minSeparation(), 3.5);
    EXPECT_NE(std::string(e.what()).find("separation d = 2.70, at least 3.50 needed"),
              std::string::npos)
        << e.what();
  }
}

TEST(EmgCalibrator, NoiselessPhasesGetALargeFiniteSeparation) {
  // both phases constant: the SD is floored at 0.25 count, so d = (21 - 1) / 0.25
  EmgCalibrator cal(plainConfig());
  int n = 0;
  for (; n < 1000; ++n) cal.add(alternating(n, 1), false);
  for (; n < 2000; ++n) cal.add(alternating(n, 21), true);
  EXPECT_NEAR(cal.fromLabels().separation, 80.0, 1e-9);
}

TEST(EmgCalibrator, NoFlexionSamplesThrows) {
  EmgCalibrator cal(plainConfig());
  for (int n = 0; n < 400; ++n) cal.add(alternating(n, 1), false);
  EXPECT_THROW(cal.fromLabels(), EmgCalibrationError);
}

TEST(EmgCalibrator, PercentilesFindRestAndFlexWithoutLabels) {
  EmgCalibrator cal(plainConfig());
  // 4 s at rest, 4 s flexed, twice
  for (int n = 0; n < 3200; ++n) cal.addUnlabelled(alternating(n, (n / 800) % 2 ? 21 : 1));
  const EmgCalibration c = cal.fromPercentiles();
  EXPECT_EQ(c.derivedFrom, "percentiles 10..90");
  EXPECT_NEAR(c.weights[2], 1.0, 1e-12);
  EXPECT_NEAR(c.rest, 1.0, 1e-12);
  EXPECT_NEAR(c.flex, 21.0, 1e-12);
}

TEST(EmgCalibrator, RecordingShorterThanTheCalibrationThrows) {
  EmgRecording rec;
  rec.source = "short.txt";
  for (int n = 0; n < 100; ++n) {
    rec.samples.push_back(alternating(n, 1));
    rec.sampleIndices.push_back(n);
    rec.labels.push_back(0);
  }
  try {
    calibrateFromRecording(rec, plainConfig(), 10.0);
    FAIL();
  } catch (const EmgCalibrationError& e) {
    EXPECT_NE(
        std::string(e.what()).find("short.txt: calibration needs 10 s; the recording holds 0.5 s"),
        std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace acrl
