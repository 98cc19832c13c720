#include "core/emg/high_pass_filter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <stdexcept>

namespace acrl {
namespace {

myo::EmgSample all(int v) {
  myo::EmgSample s;
  s.fill(static_cast<std::int8_t>(v));
  return s;
}

TEST(HighPassFilter, AlphaIsRcOverRcPlusDt) {
  const HighPassFilter f(15.0, 200.0);
  const double rc = 1.0 / (2.0 * M_PI * 15.0);
  EXPECT_DOUBLE_EQ(f.alpha(), rc / (rc + 0.005));
}

TEST(HighPassFilter, ConstantInputGivesZero) {
  HighPassFilter f(15.0, 200.0);
  EmgChannels out{};
  for (int i = 0; i < 50; ++i) {
    f.apply(all(-37), out);
    for (const double v : out) EXPECT_EQ(v, 0.0);
  }
}

TEST(HighPassFilter, StepDecaysGeometrically) {
  // from rest at 0, a step to h gives a·h, a²·h, a³·h, ...
  HighPassFilter f(10.0, 200.0);
  const double a = f.alpha();
  EmgChannels out{};
  f.apply(all(0), out);
  for (int n = 1; n <= 20; ++n) {
    f.apply(all(100), out);
    EXPECT_NEAR(out[3], 100.0 * std::pow(a, n), 1e-9);
  }
}

TEST(HighPassFilter, SineGainMatchesTheTransferFunction) {
  // H(z) = a(1 - z^-1) / (1 - a z^-1) at z = e^{jw}, w = 2π·50/200
  HighPassFilter f(15.0, 200.0);
  const double a = f.alpha();
  const std::complex<double> z = std::polar(1.0, 2.0 * M_PI * 50.0 / 200.0);
  const double gain = std::abs(a * (1.0 - 1.0 / z) / (1.0 - a / z));
  EmgChannels out{};
  double peak = 0.0;
  for (int n = 0; n < 2000; ++n) {
    myo::EmgSample s;
    // 50 Hz at 200 Hz: 0, 100, 0, -100, ... (exact in int8)
    const int v = n % 4 == 1 ? 100 : (n % 4 == 3 ? -100 : 0);
    s.fill(static_cast<std::int8_t>(v));
    f.apply(s, out);
    if (n > 1000) peak = std::max(peak, std::abs(out[0]));
  }
  // the samples land on the peaks of the sine only up to the filter's phase shift
  const double phase = std::arg(a * (1.0 - 1.0 / z) / (1.0 - a / z));
  const double expectedPeak =
      100.0 * gain * std::max(std::abs(std::cos(phase)), std::abs(std::sin(phase)));
  EXPECT_NEAR(peak, expectedPeak, 1e-6);
}

TEST(HighPassFilter, ZeroCutoffPassesThrough) {
  HighPassFilter f(0.0, 200.0);
  EmgChannels out{};
  f.apply(all(-5), out);
  EXPECT_EQ(out[7], -5.0);
  f.apply(all(90), out);
  EXPECT_EQ(out[0], 90.0);
}

TEST(HighPassFilter, ResetPrimesAgain) {
  HighPassFilter f(15.0, 200.0);
  EmgChannels out{};
  f.apply(all(0), out);
  f.apply(all(50), out);
  f.reset();
  f.apply(all(50), out);
  EXPECT_EQ(out[0], 0.0);
}

TEST(HighPassFilter, CutoffAtOrAboveNyquistThrows) {
  EXPECT_THROW(HighPassFilter(100.0, 200.0), std::invalid_argument);
  EXPECT_THROW(HighPassFilter(-1.0, 200.0), std::invalid_argument);
}

}  // namespace
}  // namespace acrl
