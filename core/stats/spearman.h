#pragma once

#include <vector>

namespace acrl {

/// Largest n for which spearmanCorrelation() takes p from every one of the n! pairings.
constexpr int kSpearmanExactMaxN = 9;

/// How spearmanCorrelation() obtained p.
enum class SpearmanPMethod {
  kExact,           ///< from every pairing of the ranks (the permutation null)
  kTApproximation,  ///< from Student's t with n − 2 degrees of freedom at t
};

/// Spearman's rank correlation of paired samples x, y.
struct SpearmanResult {
  int n = 0;         ///< pairs
  double rho = 0.0;  ///< Pearson's correlation of the average ranks (ties handled), in [−1, 1]
  /// t = ρ √((n − 2) / (1 − ρ²)), df = n − 2: the statistic of the t approximation (infinite
  /// for |ρ| = 1). Computed whichever method gives p.
  double t = 0.0;
  int df = 0;
  double p = 1.0;  ///< two-sided
  /// kExact: the share of the n! pairings of the y ranks with the x ranks whose |ρ| reaches the
  /// observed one (the permutation null, ties kept as they are); kTApproximation: Student's t.
  SpearmanPMethod method = SpearmanPMethod::kExact;
};

/// Spearman's ρ with ties at their average ranks (core/stats/ranks.h), so that ρ is the
/// product-moment correlation of the ranks. p is exact for n ≤ kSpearmanExactMaxN and from the t
/// approximation above that. Throws std::invalid_argument for unequal lengths, fewer than 3
/// pairs, a NaN, or a sample whose values are all equal (ρ undefined).
SpearmanResult spearmanCorrelation(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace acrl
