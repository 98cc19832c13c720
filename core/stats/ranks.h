#pragma once

#include <vector>

namespace acrl {

/// Ranks of a sample with ties resolved to their average rank, plus the tie term that the rank
/// tests' variance corrections need.
struct Ranking {
  std::vector<double> ranks;  ///< ranks[i] is the 1-based rank of values[i]; ties share the mean
  double tieSum = 0.0;        ///< Σ (t³ − t) over groups of t tied values; 0 without ties
};

/// Average ranks of `values`, in their original order (1 for the smallest). Values compare
/// exactly: no tolerance. O(n log n). The caller rejects NaN (see sample_checks.h).
Ranking averageRanks(const std::vector<double>& values);

}  // namespace acrl
