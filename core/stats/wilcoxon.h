#pragma once

#include <vector>

namespace acrl {

/// How a test's p-value was obtained.
enum class PValueMethod {
  kExact,                ///< from the exact null distribution
  kNormalApproximation,  ///< from the normal approximation (tie- and continuity-corrected)
};

/// Largest number of non-zero differences for which the exact null distribution is used.
constexpr int kWilcoxonExactMaxPairs = 25;

/// Wilcoxon signed-rank test of paired samples x, y on the differences d = x − y.
struct WilcoxonResult {
  int n = 0;               ///< pairs given
  int nNonZero = 0;        ///< N: pairs with d ≠ 0, the ones ranked (zeros are dropped)
  double wPlus = 0.0;      ///< W+: sum of the ranks of |d| where d > 0
  double wMinus = 0.0;     ///< W−: sum of the ranks of |d| where d < 0
  double statistic = 0.0;  ///< T = min(W+, W−)
  /// (W+ − N(N+1)/4 ∓ 1/2) / σ, σ with the tie correction, the continuity correction 1/2
  /// towards zero and not past it; positive when x tends to exceed y. Computed whichever
  /// method gives p.
  double z = 0.0;
  double p = 1.0;                              ///< two-sided p-value
  PValueMethod method = PValueMethod::kExact;  ///< which null distribution gave p
  double r = 0.0;                              ///< effect size z / √N, signed like z
  double rankBiserial = 0.0;  ///< matched-pairs rank-biserial (W+ − W−) / (W+ + W−), in [−1, 1]
};

/// Wilcoxon signed-rank test, two-sided. Zero differences are dropped before ranking
/// (Wilcoxon's method), and ties among |d| get average ranks. p is exact (twice the lower tail
/// of T, capped at 1, by a dynamic programme over rank sums) when N ≤ kWilcoxonExactMaxPairs
/// and no |d| tie; otherwise it comes from the normal approximation through `z`. Differences
/// compare exactly, without tolerance. If every difference is zero (N = 0), p = 1 and the
/// statistics and effect sizes are 0. Throws std::invalid_argument for unequal lengths, fewer
/// than 2 pairs or a NaN.
WilcoxonResult wilcoxonSignedRank(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace acrl
