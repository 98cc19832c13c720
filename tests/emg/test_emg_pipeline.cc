#include "core/emg/emg_pipeline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "core/emg/high_pass_filter.h"
#include "core/emg/moving_window.h"
#include "tests/emg/emg_test_support.h"

namespace acrl {
namespace {

myo::EmgSample alternating(int n, int amplitude) {
  myo::EmgSample s;
  s.fill(static_cast<std::int8_t>(n % 2 ? amplitude : -amplitude));
  return s;
}

using test::levels;

TEST(EmgPipelineConfig, WindowSamplesRoundsTheWindowToSamples) {
  EmgPipelineConfig c;
  EXPECT_EQ(c.windowSamples(), 40);  // 200 ms at 200 Hz
  c.windowMs = 152.0;
  EXPECT_EQ(c.windowSamples(), 30);  // 30.4
  c.windowMs = 1.0;
  EXPECT_EQ(c.windowSamples(), 1);
}

TEST(EmgPipelineConfig, InvalidSettingsThrow) {
  EmgPipelineConfig c;
  c.deadZone = 1.0;
  EXPECT_THROW(EmgPipeline{c}, std::invalid_argument);
  c = {};
  c.highPassHz = 120.0;
  EXPECT_THROW(EmgPipeline{c}, std::invalid_argument);
  c = {};
  c.restPercentile = 90.0;
  c.flexPercentile = 10.0;
  EXPECT_THROW(c.validate(), std::invalid_argument);
}

TEST(EmgPipeline, RestingSignalGivesZero) {
  EmgPipeline p(EmgPipelineConfig{}, levels(2.0, 20.0, 0.0));
  for (int n = 0; n < 400; ++n) p.push(alternating(n, 1));
  // the high-pass keeps the Nyquist-rate alternation (gain > 1), but MAV stays below rest
  EXPECT_EQ(p.value(), 0.0);
}

TEST(EmgPipeline, ValueIsTheNormalisedMavOfTheChannels) {
  // no high-pass: the MAV of an alternating ±11 is 11; (11 - 1) / (21 - 1) = 0.5
  EmgPipelineConfig config;
  config.highPassHz = 0.0;
  EmgPipeline p(config, levels(1.0, 21.0, 0.0));
  double v = 0.0;
  for (int n = 0; n < 100; ++n) v = p.push(alternating(n, 11));
  EXPECT_DOUBLE_EQ(v, 0.5);
  EXPECT_DOUBLE_EQ(p.activation(), 11.0);
  EXPECT_DOUBLE_EQ(p.features()[4], 11.0);
}

TEST(EmgPipeline, MatchesTheStagesComposedByHand) {
  // a naive reference: the stages applied one after another on a chirp-like input
  EmgPipelineConfig config;
  config.statistic = EmgWindowStatistic::kRms;
  EmgCalibration cal = levels(3.0, 30.0, 0.05);
  cal.weights = {0.5, 0, 0, 0, 0, 0, 0.5, 0};
  EmgPipeline p(config, cal);
  HighPassFilter hp(config.highPassHz, config.sampleRateHz);
  MovingWindow w(config.statistic, config.windowSamples());
  EmgChannels f{}, m{};
  for (int n = 0; n < 1000; ++n) {
    myo::EmgSample s{};
    s[0] = static_cast<std::int8_t>(std::lround(60.0 * std::sin(0.001 * n * n)));
    s[6] = static_cast<std::int8_t>(n % 7 - 3);
    const double got = p.push(s);
    hp.apply(s, f);
    w.push(f, m);
    const double u = std::clamp((0.5 * m[0] + 0.5 * m[6] - 3.0) / 27.0, 0.0, 1.0);
    const double expected = u <= 0.05 ? 0.0 : (u - 0.05) / 0.95;
    ASSERT_DOUBLE_EQ(got, expected) << n;
  }
}

TEST(EmgPipeline, SetCalibrationKeepsTheFilterState) {
  EmgPipelineConfig config;
  config.highPassHz = 0.0;
  EmgPipeline p(config);
  for (int n = 0; n < 40; ++n) p.push(alternating(n, 11));
  p.setCalibration(levels(1.0, 21.0, 0.0));
  EXPECT_DOUBLE_EQ(p.push(alternating(40, 11)), 0.5);  // the window was already full
}

TEST(EmgPipeline, ResetForgetsTheSamples) {
  EmgPipeline p(EmgPipelineConfig{}, levels(0.0, 10.0, 0.0));
  for (int n = 0; n < 40; ++n) p.push(alternating(n, 50));
  p.reset();
  EXPECT_EQ(p.value(), 0.0);
  myo::EmgSample zero{};
  EXPECT_EQ(p.push(zero), 0.0);
}

}  // namespace
}  // namespace acrl
