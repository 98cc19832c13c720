#include <cmath>

#include <gtest/gtest.h>

#include "core/signals/scripted_control.h"
#include "core/signals/simulated_emg.h"

namespace acrl {
namespace {

TEST(SimulatedEmg, WithoutNoiseItIsTheIdealSignal) {
  SimulatedEmg emg({0.0, 0}, {}, 1);
  EXPECT_EQ(emg.signal(0), 0.0);
  EXPECT_EQ(emg.signal(399), 0.0);
  EXPECT_EQ(emg.signal(400), 1.0);
  EXPECT_EQ(emg.signal(800), 0.0);
}

TEST(SimulatedEmg, DelayShiftsTheSignalByDSteps) {
  SimulatedEmg emg({0.0, 20}, {}, 1);
  EXPECT_EQ(emg.signal(5), 0.0);  // before the run: rest
  EXPECT_EQ(emg.signal(419), 0.0);
  EXPECT_EQ(emg.signal(420), 1.0);
  EXPECT_EQ(emg.signal(819), 1.0);
  EXPECT_EQ(emg.signal(820), 0.0);
}

TEST(SimulatedEmg, FollowsTheIdealSignalOfEachTrajectory) {
  TrajectoryConfig multi;
  multi.kind = TrajectoryKind::kMulti;
  multi.setPoints = {1.22, 0.35, 0.8};  // starting flexed
  SimulatedEmg delayed({0.0, 20}, multi, 1);
  EXPECT_EQ(delayed.signal(5), 1.0);  // before the run: the first set point's level
  EXPECT_EQ(delayed.signal(419), 1.0);
  EXPECT_EQ(delayed.signal(420), 0.0);                                  // 0.35, the lowest
  EXPECT_DOUBLE_EQ(delayed.signal(820), (0.8 - 0.35) / (1.22 - 0.35));  // the middle one
  TrajectoryConfig fluid;
  fluid.kind = TrajectoryKind::kFluid;
  SimulatedEmg smooth({0.0, 0}, fluid, 1);
  EXPECT_NEAR(smooth.signal(200), 0.5, 1e-12);  // a quarter period: (1 - cos(pi/2))/2
  EXPECT_NEAR(smooth.signal(400), 1.0, 1e-12);
  EXPECT_EQ(smooth.signal(0), 0.0);
}

TEST(SimulatedEmg, NoiseIsClippedGaussian) {
  // at rest the signal is max(0, N(0, 0.05)): half the samples are 0, and the mean is
  // 0.05·phi(0) = 0.05 / sqrt(2 pi) = 0.019947
  SimulatedEmg emg({0.05, 0}, {}, 9);
  constexpr int kN = 100000;
  int zeros = 0;
  double sum = 0, sumSq = 0;
  for (int t = 0; t < kN; ++t) {
    const double v = emg.signal(t % 400);  // stay in the rest half of the window
    ASSERT_GE(v, 0.0);
    ASSERT_LE(v, 1.0);
    zeros += v == 0.0;
    sum += v;
    sumSq += v * v;
  }
  EXPECT_NEAR(double(zeros) / kN, 0.5, 0.01);
  EXPECT_NEAR(sum / kN, 0.05 / std::sqrt(2 * M_PI), 0.0005);
  EXPECT_NEAR(sumSq / kN, 0.05 * 0.05 / 2, 0.0001);  // E[max(0,X)²] = sd²/2
}

TEST(SimulatedEmg, SameSeedSameStream) {
  SimulatedEmg a({}, {}, 42), b({}, {}, 42), c({}, {}, 43);
  bool differs = false;
  for (int t = 0; t < 100; ++t) {
    const double va = a.signal(t);
    EXPECT_EQ(va, b.signal(t));
    differs = differs || va != c.signal(t);
  }
  EXPECT_TRUE(differs);
}

TEST(ScriptedControl, ReplaysClippedValuesAndRefusesToRunPastTheEnd) {
  ScriptedControl s({0.5, 1.7, -0.2});
  EXPECT_EQ(s.length(), 3);
  EXPECT_EQ(s.signal(0), 0.5);
  EXPECT_EQ(s.signal(1), 1.0);
  EXPECT_EQ(s.signal(2), 0.0);
  EXPECT_THROW(s.signal(3), std::out_of_range);
}

}  // namespace
}  // namespace acrl
