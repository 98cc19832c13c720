#pragma once

#include <string>
#include <vector>

#include "core/stats/named_sample.h"
#include "core/stats/wilcoxon.h"

namespace acrl {

/// One pairwise comparison of two conditions.
struct PairwiseComparison {
  std::string first;        ///< name of the condition taken as x
  std::string second;       ///< name of the condition taken as y (differences are x − y)
  WilcoxonResult wilcoxon;  ///< the unadjusted test; wilcoxon.p is the raw p-value
  double pHolm = 1.0;       ///< wilcoxon.p adjusted by Holm over all comparisons of the call
};

/// Wilcoxon signed-rank tests of every pair of conditions, k (k − 1) / 2 rows in the order
/// (0,1), (0,2), …, (0,k−1), (1,2), …, with Holm-adjusted p-values over the whole family.
/// Throws std::invalid_argument for fewer than 2 conditions or for any sample wilcoxonSignedRank
/// rejects (unequal lengths, fewer than 2 participants, NaN).
std::vector<PairwiseComparison> pairwiseWilcoxon(const std::vector<NamedSample>& conditions);

}  // namespace acrl
