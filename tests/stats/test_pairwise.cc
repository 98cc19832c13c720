// pairwiseWilcoxon: every pair of conditions, Holm-adjusted across the family.
#include "core/stats/pairwise.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace acrl {
namespace {

// A - B = (1, 2, 3, 4, 5):        W+ = 15, W- = 0, T = 0: p = 2 * 1/32 = 0.0625
// A - C = (-0.5, 3, 5, 7, 9):     W- = 1 (rank 1), T = 1; sums <= 1: {}, {1}: p = 2 * 2/32 = 0.125
// B - C = (-1.5, 1, 2, 3, 4):     |d| ranks 2 (-), 1, 3, 4, 5 (+): W- = 2, T = 2;
//                                 sums <= 2: {}, {1}, {2}: p = 2 * 3/32 = 0.1875
// Holm: 0.0625 * 3 = 0.1875, 0.125 * 2 = 0.25, 0.1875 * 1 -> max 0.25
const std::vector<NamedSample> kConditions = {
    {"C", {10, 20, 30, 40, 50}}, {"C+F", {9, 18, 27, 36, 45}}, {"F", {10.5, 17, 25, 33, 41}}};

TEST(PairwiseWilcoxon, AllPairsInOrderWithHolmAdjustment) {
  const std::vector<PairwiseComparison> rows = pairwiseWilcoxon(kConditions);
  ASSERT_EQ(rows.size(), 3u);
  const char* firsts[] = {"C", "C", "C+F"};
  const char* seconds[] = {"C+F", "F", "F"};
  const double raw[] = {0.0625, 0.125, 0.1875};
  const double holm[] = {0.1875, 0.25, 0.25};
  const double rankBiserial[] = {15.0 / 15.0, 13.0 / 15.0, 11.0 / 15.0};
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].first, firsts[i]);
    EXPECT_EQ(rows[i].second, seconds[i]);
    EXPECT_DOUBLE_EQ(rows[i].wilcoxon.p, raw[i]);
    EXPECT_DOUBLE_EQ(rows[i].pHolm, holm[i]);
    EXPECT_DOUBLE_EQ(rows[i].wilcoxon.rankBiserial, rankBiserial[i]);
  }
}

TEST(PairwiseWilcoxon, InvalidInputThrows) {
  EXPECT_THROW(pairwiseWilcoxon({kConditions[0]}), std::invalid_argument);
  EXPECT_THROW(pairwiseWilcoxon({kConditions[0], {"short", {1, 2}}}), std::invalid_argument);
}

}  // namespace
}  // namespace acrl
