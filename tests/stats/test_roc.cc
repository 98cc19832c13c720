#include "core/stats/roc.h"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>
#include <vector>

namespace acrl {
namespace {

// naive reference: every pair, a correct order counts 1, a tie 1/2
double pairwiseAuc(const std::vector<double>& neg, const std::vector<double>& pos) {
  double wins = 0.0;
  for (const double n : neg)
    for (const double p : pos) wins += p > n ? 1.0 : (p == n ? 0.5 : 0.0);
  return wins / static_cast<double>(neg.size() * pos.size());
}

TEST(RocAuc, PerfectSeparationIsOne) { EXPECT_DOUBLE_EQ(rocAuc({0, 1, 2}, {3, 4}), 1.0); }

TEST(RocAuc, ReversedSeparationIsZero) { EXPECT_DOUBLE_EQ(rocAuc({3, 4}, {0, 1, 2}), 0.0); }

TEST(RocAuc, AllTiedIsOneHalf) { EXPECT_DOUBLE_EQ(rocAuc({1, 1}, {1, 1, 1}), 0.5); }

TEST(RocAuc, HandCountedExampleWithTies) {
  // pairs (n, p): p=2 beats 1, ties 2, loses to 3 -> 1.5; p=3 beats 1 and 2, ties 3 -> 2.5
  EXPECT_DOUBLE_EQ(rocAuc({1, 2, 3}, {2, 3}), (1.5 + 2.5) / 6.0);
}

TEST(RocAuc, MatchesPairwiseCountOnRandomScoresWithTies) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> score(0, 20);  // coarse, so ties are common
  std::vector<double> neg(300), pos(200);
  for (double& v : neg) v = score(rng);
  for (double& v : pos) v = score(rng) + 3;
  EXPECT_NEAR(rocAuc(neg, pos), pairwiseAuc(neg, pos), 1e-12);
}

TEST(RocAuc, EmptySampleThrows) { EXPECT_THROW(rocAuc({}, {1.0}), std::invalid_argument); }

}  // namespace
}  // namespace acrl
