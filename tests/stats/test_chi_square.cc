// regularizedUpperGamma and chiSquareUpperTail against closed forms of the chi-square tail.
#include "core/stats/chi_square.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace acrl {
namespace {

const double kPi = std::acos(-1.0);

// relative tolerance for tails as small as 1e-20
void expectRelNear(double actual, double expected) {
  EXPECT_NEAR(actual, expected, 1e-10 * expected) << "expected " << expected;
}

const double kPoints[] = {0.01, 0.3, 1.0, 2.0, 3.5, 5.991464547107979, 10.0, 25.0, 60.0, 90.0};

TEST(ChiSquareUpperTail, TwoDegreesOfFreedomIsExponential) {
  // the chi-square(2) density is e^(-x/2) / 2, so P(X >= x) = e^(-x/2)
  for (const double x : kPoints) expectRelNear(chiSquareUpperTail(x, 2), std::exp(-x / 2));
}

TEST(ChiSquareUpperTail, OneDegreeOfFreedomIsErfc) {
  // X = Z^2 with Z standard normal: P(X >= x) = P(|Z| >= sqrt(x)) = erfc(sqrt(x / 2))
  for (const double x : kPoints)
    expectRelNear(chiSquareUpperTail(x, 1), std::erfc(std::sqrt(x / 2)));
}

TEST(ChiSquareUpperTail, FourDegreesOfFreedomMatchesClosedForm) {
  // Q(2, y) = e^-y (1 + y) with y = x / 2
  for (const double x : kPoints)
    expectRelNear(chiSquareUpperTail(x, 4), std::exp(-x / 2) * (1 + x / 2));
}

TEST(ChiSquareUpperTail, ThreeDegreesOfFreedomMatchesClosedForm) {
  // Q(3/2, y) = erfc(sqrt(y)) + 2 sqrt(y / pi) e^-y with y = x / 2 (integration by parts)
  for (const double x : kPoints) {
    const double y = x / 2;
    expectRelNear(chiSquareUpperTail(x, 3),
                  std::erfc(std::sqrt(y)) + 2 * std::sqrt(y / kPi) * std::exp(-y));
  }
}

TEST(RegularizedUpperGamma, IntegerShapeMatchesPoissonSum) {
  // for integer a, Q(a, x) = P(Poisson(x) < a) = e^-x sum_{j < a} x^j / j!
  for (const int a : {1, 5, 50}) {
    for (const double x : {0.5, 10.0, 50.0, 80.0}) {
      double term = std::exp(-x);
      double sum = 0.0;
      for (int j = 0; j < a; ++j) {
        sum += term;
        term *= x / (j + 1);
      }
      expectRelNear(regularizedUpperGamma(a, x), sum);
    }
  }
}

TEST(ChiSquareUpperTail, ZeroAndNegativeGiveOne) {
  EXPECT_EQ(chiSquareUpperTail(0.0, 2), 1.0);
  EXPECT_EQ(chiSquareUpperTail(-1e-12, 2), 1.0);
}

TEST(ChiSquareUpperTail, InvalidArgumentsThrow) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(chiSquareUpperTail(1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(chiSquareUpperTail(nan, 2.0), std::invalid_argument);
  EXPECT_THROW(regularizedUpperGamma(-1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(regularizedUpperGamma(1.0, -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace acrl
