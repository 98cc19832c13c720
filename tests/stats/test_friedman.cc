// friedmanTest: the tie-corrected statistic, its chi-square and exact p-values, Kendall's W.
#include "core/stats/friedman.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace acrl {
namespace {

// transposes participant rows into one vector per condition, the layout friedmanTest takes
std::vector<std::vector<double>> byCondition(const std::vector<std::vector<double>>& rows) {
  std::vector<std::vector<double>> out(rows.front().size());
  for (const auto& row : rows)
    for (std::size_t j = 0; j < row.size(); ++j) out[j].push_back(row[j]);
  return out;
}

// Hollander & Wolfe (1973), p. 140, the example of R's friedman.test: times to round first
// base by three methods (round out, narrow angle, wide angle), 22 players.
const std::vector<std::vector<double>> kRoundingTimes = {
    {5.40, 5.50, 5.55}, {5.85, 5.70, 5.75}, {5.20, 5.60, 5.50}, {5.55, 5.50, 5.40},
    {5.90, 5.85, 5.70}, {5.45, 5.55, 5.60}, {5.40, 5.40, 5.35}, {5.45, 5.50, 5.35},
    {5.25, 5.15, 5.00}, {5.85, 5.80, 5.70}, {5.25, 5.20, 5.10}, {5.65, 5.55, 5.45},
    {5.60, 5.35, 5.45}, {5.05, 5.00, 4.95}, {5.50, 5.50, 5.40}, {5.45, 5.55, 5.50},
    {5.55, 5.55, 5.35}, {5.45, 5.50, 5.55}, {5.50, 5.45, 5.25}, {5.65, 5.60, 5.40},
    {5.70, 5.65, 5.55}, {6.30, 6.30, 6.25}};

TEST(Friedman, RoundingTimesMatchHandComputation) {
  // Ranks within each row; rows 7, 15, 17, 22 tie their first two (2.5, 2.5, 1).
  //   R = (53, 47, 32), sum 132 = 22 * 6; sum R^2 = 2809 + 2209 + 1024 = 6042
  //   numerator = 12 / (22 * 3 * 4) * 6042 - 3 * 22 * 4 = 6042 / 22 - 264 = 117 / 11
  //   ties: four pairs, sum (t^3 - t) = 4 * 6 = 24; denominator = 1 - 24 / (22 * 24) = 21 / 22
  //   Q = (117 / 11) * (22 / 21) = 234 / 21 = 11.142857 (R prints 11.143, p = 0.003805)
  //   df = 2, so p = exp(-Q / 2); W = Q / (22 * 2)
  const FriedmanResult r = friedmanTest(byCondition(kRoundingTimes));
  EXPECT_EQ(r.n, 22);
  EXPECT_EQ(r.k, 3);
  EXPECT_EQ(r.df, 2);
  EXPECT_EQ(r.rankSums, (std::vector<double>{53, 47, 32}));
  EXPECT_NEAR(r.statistic, 234.0 / 21.0, 1e-12);
  EXPECT_NEAR(r.p, std::exp(-117.0 / 21.0), 1e-12);
  EXPECT_NEAR(r.p, 0.003805, 5e-7);
  EXPECT_NEAR(r.kendallW, 234.0 / 21.0 / 44.0, 1e-12);
  EXPECT_FALSE(r.hasExactP);  // n = 22 exceeds kFriedmanExactMaxParticipants
  EXPECT_TRUE(std::isnan(r.pExact));
}

TEST(Friedman, TiedBlockUsesTieCorrectedStatistic) {
  // block ranks (1,2,3), (1,2,3), (1.5,1.5,3), (2,1,3): R = (5.5, 6.5, 12)
  //   sum R^2 = 30.25 + 42.25 + 144 = 216.5; numerator = 216.5 / 4 - 48 = 6.125
  //   ties: one pair, sum (t^3 - t) = 6; denominator = 1 - 6 / (4 * 24) = 0.9375
  //   Q = 6.125 / 0.9375 = 98 / 15; p = exp(-49 / 15); W = Q / 8 = 49 / 60
  const FriedmanResult r =
      friedmanTest(byCondition({{1, 2, 3}, {10, 20, 30}, {5, 5, 9}, {0.2, 0.1, 0.3}}));
  EXPECT_NEAR(r.statistic, 98.0 / 15.0, 1e-12);
  EXPECT_NEAR(r.p, std::exp(-49.0 / 15.0), 1e-12);
  EXPECT_NEAR(r.kendallW, 49.0 / 60.0, 1e-12);
}

TEST(Friedman, IdenticalOrderingsGiveFullConcordanceAndExactP) {
  // n = 3, every participant orders the conditions alike: R = (3, 6, 9),
  //   Q = 12 / 36 * 126 - 36 = 6, the largest value; W = 6 / (3 * 2) = 1.
  // Exactly: given participant 1's order, the other two must repeat it: (1/6)^2 = 1/36
  // (Friedman's 1937 table: chi_r^2 = 6.0, p = 0.028).
  const FriedmanResult r = friedmanTest(byCondition({{1, 2, 3}, {4, 5, 6}, {7, 8, 9}}));
  EXPECT_NEAR(r.statistic, 6.0, 1e-12);
  EXPECT_NEAR(r.p, std::exp(-3.0), 1e-12);
  EXPECT_NEAR(r.kendallW, 1.0, 1e-12);
  ASSERT_TRUE(r.hasExactP);
  EXPECT_NEAR(r.pExact, 1.0 / 36.0, 1e-12);
}

TEST(Friedman, ExactPForFourIdenticalOrderingsIsOneIn216) {
  // n = 4: Q = 12 / 48 * (16 + 64 + 144) - 48 = 8; p_exact = (1/6)^3 (table: 0.0046)
  const FriedmanResult r =
      friedmanTest(byCondition({{3, 2, 1}, {30, 20, 10}, {9, 8, 7}, {0, -1, -2}}));
  EXPECT_NEAR(r.statistic, 8.0, 1e-12);
  EXPECT_NEAR(r.pExact, 1.0 / 216.0, 1e-12);
}

// naive reference: every one of the 6^n assignments of each block's ranks to positions
double bruteForceExactP(const std::vector<std::vector<double>>& blockRanks) {
  const std::size_t n = blockRanks.size();
  std::vector<std::vector<std::vector<double>>> perms(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<int> idx = {0, 1, 2};
    do perms[i].push_back({blockRanks[i][idx[0]], blockRanks[i][idx[1]], blockRanks[i][idx[2]]});
    while (std::next_permutation(idx.begin(), idx.end()));
  }
  auto sumSquares = [](const std::vector<double>& r) {
    return r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
  };
  std::vector<double> observed(3, 0.0);
  for (const auto& b : blockRanks)
    for (int j = 0; j < 3; ++j) observed[j] += b[j];
  const double threshold = sumSquares(observed) - 1e-9;
  std::size_t total = 0;
  std::size_t extreme = 0;
  std::vector<std::size_t> choice(n, 0);
  while (true) {
    std::vector<double> sums(3, 0.0);
    for (std::size_t i = 0; i < n; ++i)
      for (int j = 0; j < 3; ++j) sums[j] += perms[i][choice[i]][j];
    ++total;
    if (sumSquares(sums) >= threshold) ++extreme;
    std::size_t i = 0;
    while (i < n && ++choice[i] == perms[i].size()) choice[i++] = 0;
    if (i == n) break;
  }
  return static_cast<double>(extreme) / static_cast<double>(total);
}

TEST(Friedman, ExactPWithTiesMatchesFullEnumeration) {
  const std::vector<std::vector<double>> rows = {
      {1, 3, 2}, {2, 2, 5}, {4, 1, 7}, {1, 1, 1}, {3, 6, 9}};
  const std::vector<std::vector<double>> ranks = {
      {1, 3, 2}, {1.5, 1.5, 3}, {2, 1, 3}, {2, 2, 2}, {1, 2, 3}};
  const FriedmanResult r = friedmanTest(byCondition(rows));
  ASSERT_TRUE(r.hasExactP);
  EXPECT_NEAR(r.pExact, bruteForceExactP(ranks), 1e-12);
}

TEST(Friedman, AllTiedReportsNoEvidence) {
  const FriedmanResult r = friedmanTest(byCondition({{1, 1, 1}, {2, 2, 2}}));
  EXPECT_EQ(r.statistic, 0.0);
  EXPECT_EQ(r.p, 1.0);
  EXPECT_EQ(r.kendallW, 0.0);
}

TEST(Friedman, InvalidInputThrows) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(friedmanTest({{1, 2, 3}}), std::invalid_argument);                 // k < 2
  EXPECT_THROW(friedmanTest({{1}, {2}, {3}}), std::invalid_argument);             // n < 2
  EXPECT_THROW(friedmanTest({{1, 2}, {1, 2, 3}}), std::invalid_argument);         // lengths
  EXPECT_THROW(friedmanTest({{1, 2}, {1, nan}, {3, 4}}), std::invalid_argument);  // NaN
}

}  // namespace
}  // namespace acrl
