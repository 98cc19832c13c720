// quantile (Hyndman & Fan type 7) and summarize.
#include "core/stats/descriptive.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <stdexcept>
#include <vector>

namespace acrl {
namespace {

// Type 7 from its geometric definition: the piecewise-linear curve through the points
// ((k - 1) / (n - 1), x_(k)), k = 1..n, of the sorted sample, read at p.
double referenceType7(std::vector<double> values, double p) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  if (n == 1) return values[0];
  const double step = 1.0 / static_cast<double>(n - 1);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double left = static_cast<double>(k) * step;
    const double right = static_cast<double>(k + 1) * step;
    if (p <= right || k + 2 == n) {
      const double t = (p - left) / (right - left);
      return values[k] + t * (values[k + 1] - values[k]);
    }
  }
  return values.back();
}

TEST(Quantile, EvenSampleQuartilesMatchHandValues) {
  const std::vector<double> v = {1, 2, 3, 4};
  EXPECT_DOUBLE_EQ(quantile(v, 0.25), 1.75);
  EXPECT_DOUBLE_EQ(quantile(v, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantile(v, 0.75), 3.25);
}

TEST(Quantile, OddSampleQuartilesFallOnElements) {
  const std::vector<double> v = {1, 2, 3, 4, 5};
  EXPECT_DOUBLE_EQ(quantile(v, 0.25), 2.0);
  EXPECT_DOUBLE_EQ(quantile(v, 0.5), 3.0);
  EXPECT_DOUBLE_EQ(quantile(v, 0.75), 4.0);
}

TEST(Quantile, InterpolatesBetweenOrderStatistics) {
  // R: quantile(1:10, c(.25, .9)) gives 3.25 and 9.1; quantile(c(10,20,30), .1) gives 12
  const std::vector<double> v = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  EXPECT_DOUBLE_EQ(quantile(v, 0.25), 3.25);
  EXPECT_DOUBLE_EQ(quantile(v, 0.9), 9.1);
  EXPECT_DOUBLE_EQ(quantile({10, 20, 30}, 0.1), 12.0);
}

TEST(Quantile, SingleElementIsEveryQuantile) {
  for (const double p : {0.0, 0.25, 0.5, 0.75, 1.0}) EXPECT_EQ(quantile({7.5}, p), 7.5);
}

TEST(Quantile, UnsortedInputGivesSameAsSorted) {
  EXPECT_DOUBLE_EQ(quantile({4, 1, 3, 2}, 0.25), 1.75);
  EXPECT_DOUBLE_EQ(quantile({4, 1, 3, 2}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantile({4, 1, 3, 2}, 0.75), 3.25);
  EXPECT_DOUBLE_EQ(quantile({5, 3, 1, 4, 2}, 0.5), 3.0);
}

TEST(Quantile, EndpointsAreMinAndMax) {
  const std::vector<double> v = {3, -1, 8, 2};
  EXPECT_EQ(quantile(v, 0.0), -1.0);
  EXPECT_EQ(quantile(v, 1.0), 8.0);
}

TEST(Quantile, MatchesGeometricType7ReferenceOnRandomSamples) {
  std::mt19937 gen(12345);
  std::uniform_real_distribution<double> value(-10.0, 10.0);
  for (int n = 1; n <= 12; ++n) {
    std::vector<double> v(static_cast<std::size_t>(n));
    for (double& x : v) x = value(gen);
    for (const double p : {0.0, 0.1, 0.25, 0.33, 0.5, 0.66, 0.75, 0.9, 1.0})
      EXPECT_NEAR(quantile(v, p), referenceType7(v, p), 1e-12) << "n=" << n << " p=" << p;
  }
}

TEST(Quantile, EmptySampleThrows) { EXPECT_THROW(quantile({}, 0.5), std::invalid_argument); }

// Every field of `s` against `expected` (worked out by hand): n exactly, the rest to 4 ulps.
void expectSummary(const Summary& s, const Summary& expected) {
  EXPECT_EQ(s.n, expected.n);
  EXPECT_DOUBLE_EQ(s.min, expected.min);
  EXPECT_DOUBLE_EQ(s.q1, expected.q1);
  EXPECT_DOUBLE_EQ(s.median, expected.median);
  EXPECT_DOUBLE_EQ(s.q3, expected.q3);
  EXPECT_DOUBLE_EQ(s.max, expected.max);
  EXPECT_DOUBLE_EQ(s.mean, expected.mean);
}

TEST(Summarize, FillsEveryField) {
  // sorted: 1 1 3 4 5; q1 at rank 1 -> 1, median 3, q3 at rank 3 -> 4, mean 14/5
  // n, min, q1, median, q3, max, mean
  expectSummary(summarize({3, 1, 4, 1, 5}), {5, 1.0, 1.0, 3.0, 4.0, 5.0, 2.8});
}

TEST(Summarize, EvenSampleQuartilesInterpolate) {
  const Summary s = summarize({40, 10, 30, 20});
  EXPECT_DOUBLE_EQ(s.q1, 17.5);
  EXPECT_DOUBLE_EQ(s.median, 25.0);
  EXPECT_DOUBLE_EQ(s.q3, 32.5);
  EXPECT_DOUBLE_EQ(s.mean, 25.0);
}

TEST(Summarize, EmptySampleIsAllZero) { expectSummary(summarize({}), Summary{}); }

}  // namespace
}  // namespace acrl
