// spearmanCorrelation: ρ with and without ties, the exact permutation p and the t approximation.
#include "core/stats/spearman.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "core/stats/student_t.h"

namespace acrl {
namespace {

TEST(Spearman, FiveUntiedPairsGiveTheTextbookRhoAndExactP) {
  // d = -1, 1, -1, 1, 0: Σd² = 4, ρ = 1 - 6·4 / (5·24) = 0.8. The table of Spearman's ρ for
  // n = 5: P(ρ ≥ 0.8) = 8/120 (ρ = 1 by one pairing, 0.9 by four, 0.8 by three), so the
  // two-sided p is 16/120.
  const SpearmanResult r = spearmanCorrelation({1, 2, 3, 4, 5}, {2, 1, 4, 3, 5});
  EXPECT_EQ(r.n, 5);
  EXPECT_NEAR(r.rho, 0.8, 1e-12);
  EXPECT_EQ(r.method, SpearmanPMethod::kExact);
  EXPECT_NEAR(r.p, 16.0 / 120.0, 1e-12);
  EXPECT_EQ(r.df, 3);
  EXPECT_NEAR(r.t, 0.8 * std::sqrt(3.0 / 0.36), 1e-12);
}

TEST(Spearman, TiesTakeTheirAverageRanks) {
  // x ranks 1, 2.5, 2.5, 4, 5; y ranks 2, 1, 3.5, 3.5, 5. Centred: (-2, -.5, -.5, 1, 2) and
  // (-1, -2, .5, .5, 2): Σ = 2 + 1 - .25 + .5 + 4 = 7.25, both squares 9.5, ρ = 29/38 (the
  // Σd² formula, which ignores ties, would give 1 - 6·4.5/120 = 0.775). Of the 120 pairings
  // 24 reach |ρ| ≥ 29/38: p = 0.2.
  const SpearmanResult r = spearmanCorrelation({1, 2, 2, 3, 5}, {3, 1, 4, 4, 6});
  EXPECT_NEAR(r.rho, 29.0 / 38.0, 1e-12);
  EXPECT_NEAR(r.p, 0.2, 1e-12);
}

TEST(Spearman, ADecreasingRelationIsMinusOne) {
  // any monotone decreasing relation: ρ = -1; only the two monotone pairings of 4! reach it
  const SpearmanResult r = spearmanCorrelation({1, 2, 3, 4}, {40, 30, 20, 10});
  EXPECT_DOUBLE_EQ(r.rho, -1.0);
  EXPECT_TRUE(std::isinf(r.t));
  EXPECT_NEAR(r.p, 2.0 / 24.0, 1e-12);
}

TEST(Spearman, AboveNineThePComesFromStudentsT) {
  // neighbours swapped: Σd² = 10, ρ = 1 - 60 / (10·99) = 31/33
  const std::vector<double> x = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  const std::vector<double> y = {2, 1, 4, 3, 6, 5, 8, 7, 10, 9};
  const SpearmanResult r = spearmanCorrelation(x, y);
  EXPECT_NEAR(r.rho, 31.0 / 33.0, 1e-12);
  EXPECT_EQ(r.method, SpearmanPMethod::kTApproximation);
  EXPECT_EQ(r.df, 8);
  const double t = 31.0 / 33.0 * std::sqrt(8.0 / (1.0 - (31.0 / 33.0) * (31.0 / 33.0)));
  EXPECT_NEAR(r.t, t, 1e-9);
  EXPECT_NEAR(r.p, studentTTwoSidedP(t, 8.0), 1e-12);
  EXPECT_LT(r.p, 1e-3);
}

TEST(Spearman, RejectsWhatHasNoCorrelation) {
  EXPECT_THROW(spearmanCorrelation({1, 2}, {2, 1}), std::invalid_argument);
  EXPECT_THROW(spearmanCorrelation({1, 2, 3}, {2, 1}), std::invalid_argument);
  EXPECT_THROW(spearmanCorrelation({1, 2, 3}, {5, 5, 5}), std::invalid_argument);
  EXPECT_THROW(spearmanCorrelation({1, std::nan(""), 3}, {1, 2, 3}), std::invalid_argument);
}

}  // namespace
}  // namespace acrl
