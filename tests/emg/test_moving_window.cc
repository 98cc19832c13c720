#include "core/emg/moving_window.h"

#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <random>
#include <stdexcept>

namespace acrl {
namespace {

EmgChannels all(double v) {
  EmgChannels x;
  x.fill(v);
  return x;
}

TEST(MovingWindow, MavOfRectifiedSquareWaveIsItsAmplitude) {
  MovingWindow w(EmgWindowStatistic::kMav, 40);
  EmgChannels out{};
  for (int n = 0; n < 200; ++n) {
    w.push(all((n / 3) % 2 ? 12.5 : -12.5), out);
    EXPECT_DOUBLE_EQ(out[5], 12.5);
  }
}

TEST(MovingWindow, RmsOfSquareWaveIsItsAmplitude) {
  MovingWindow w(EmgWindowStatistic::kRms, 10);
  EmgChannels out{};
  for (int n = 0; n < 50; ++n) w.push(all(n % 2 ? 3.0 : -3.0), out);
  EXPECT_NEAR(out[0], 3.0, 1e-12);
}

TEST(MovingWindow, BeforeFillingAveragesTheSamplesSeen) {
  MovingWindow w(EmgWindowStatistic::kMav, 4);
  EmgChannels out{};
  w.push(all(4.0), out);
  EXPECT_DOUBLE_EQ(out[0], 4.0);
  w.push(all(-2.0), out);
  EXPECT_DOUBLE_EQ(out[0], 3.0);  // (4 + 2) / 2
  w.push(all(0.0), out);
  EXPECT_DOUBLE_EQ(out[0], 2.0);  // (4 + 2 + 0) / 3
  EXPECT_EQ(w.filled(), 3);
}

TEST(MovingWindow, OldestSampleLeavesAtTheEdge) {
  MovingWindow w(EmgWindowStatistic::kMav, 3);
  EmgChannels out{};
  for (const double v : {9.0, 0.0, 0.0}) w.push(all(v), out);
  EXPECT_DOUBLE_EQ(out[0], 3.0);  // 9 still inside
  w.push(all(0.0), out);
  EXPECT_DOUBLE_EQ(out[0], 0.0);  // 9 has left
  EXPECT_EQ(w.filled(), 3);
}

TEST(MovingWindow, MatchesANaiveWindowOverALongRandomStream) {
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 30.0);
  MovingWindow w(EmgWindowStatistic::kRms, 40);
  std::deque<double> naive;
  EmgChannels out{};
  for (int n = 0; n < 200000; ++n) {
    const double x = noise(rng);
    w.push(all(x), out);
    naive.push_back(x * x);
    if (naive.size() > 40) naive.pop_front();
    if ((n >= 39 && n % 9973 == 0) || n == 199999) {
      double sum = 0.0;
      for (const double v : naive) sum += v;
      EXPECT_NEAR(out[2], std::sqrt(sum / 40.0), 1e-9);
    }
  }
}

TEST(MovingWindow, ZeroLengthThrows) {
  EXPECT_THROW(MovingWindow(EmgWindowStatistic::kMav, 0), std::invalid_argument);
}

}  // namespace
}  // namespace acrl
