// averageRanks: mid-ranks for ties and the tie term.
#include "core/stats/ranks.h"

#include <gtest/gtest.h>

#include <vector>

namespace acrl {
namespace {

TEST(AverageRanks, DistinctValuesGetTheirOrderPositions) {
  const Ranking r = averageRanks({30, 10, 20});
  EXPECT_EQ(r.ranks, (std::vector<double>{3, 1, 2}));
  EXPECT_EQ(r.tieSum, 0.0);
}

TEST(AverageRanks, TiesShareTheMeanOfTheirPositions) {
  // sorted: 1 | 2 2 2 | 5 5 -> positions 1 | 2,3,4 | 5,6 -> ranks 1 | 3 | 5.5
  // tie term: (27 - 3) + (8 - 2) = 30
  const Ranking r = averageRanks({5, 2, 1, 2, 5, 2});
  EXPECT_EQ(r.ranks, (std::vector<double>{5.5, 3, 1, 3, 5.5, 3}));
  EXPECT_EQ(r.tieSum, 30.0);
}

}  // namespace
}  // namespace acrl
