// Student's t tail and the incomplete beta against closed forms and a printed table.
#include "core/stats/student_t.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace acrl {
namespace {

const double kPi = std::acos(-1.0);

TEST(StudentT, OneDegreeOfFreedomIsTheCauchyTail) {
  // df = 1: P(|T| >= t) = 1 - 2 atan(t) / pi; t = 1 gives 1/2
  EXPECT_NEAR(studentTTwoSidedP(1.0, 1.0), 0.5, 1e-12);
  EXPECT_NEAR(studentTTwoSidedP(-3.0, 1.0), 1.0 - 2.0 * std::atan(3.0) / kPi, 1e-12);
}

TEST(StudentT, TwoDegreesOfFreedomHaveTheirClosedForm) {
  // df = 2: P(|T| >= t) = 1 - t / sqrt(t² + 2); t = 2 gives 1 - 2 / sqrt(6)
  EXPECT_NEAR(studentTTwoSidedP(2.0, 2.0), 1.0 - 2.0 / std::sqrt(6.0), 1e-12);
  EXPECT_NEAR(studentTTwoSidedP(0.5, 2.0), 1.0 - 0.5 / std::sqrt(2.25), 1e-12);
}

TEST(StudentT, EightDegreesOfFreedomMatchTheTable) {
  // the two-sided 5 % and 1 % points for df = 8: 2.306 and 3.355 (three decimals)
  EXPECT_NEAR(studentTTwoSidedP(2.306, 8.0), 0.05, 2e-4);
  EXPECT_NEAR(studentTTwoSidedP(3.355, 8.0), 0.01, 1e-4);
  EXPECT_DOUBLE_EQ(studentTTwoSidedP(0.0, 8.0), 1.0);
  EXPECT_EQ(studentTTwoSidedP(std::numeric_limits<double>::infinity(), 8.0), 0.0);
}

TEST(StudentT, IncompleteBetaOfOneAndOneIsX) {
  // I_x(1, 1) = x; I_x(2, 1) = x²; I_x(1, 2) = 1 - (1 - x)²
  EXPECT_NEAR(regularizedIncompleteBeta(1.0, 1.0, 0.3), 0.3, 1e-13);
  EXPECT_NEAR(regularizedIncompleteBeta(2.0, 1.0, 0.7), 0.49, 1e-13);
  EXPECT_NEAR(regularizedIncompleteBeta(1.0, 2.0, 0.7), 1.0 - 0.09, 1e-13);
}

TEST(StudentT, RejectsWhatHasNoTail) {
  EXPECT_THROW(studentTTwoSidedP(1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(studentTTwoSidedP(std::nan(""), 3.0), std::invalid_argument);
  EXPECT_THROW(regularizedIncompleteBeta(1.0, 1.0, 1.5), std::invalid_argument);
}

}  // namespace
}  // namespace acrl
