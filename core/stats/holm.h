#pragma once

#include <vector>

namespace acrl {

/// Holm–Bonferroni adjusted p-values, in the input's order. With the m p-values sorted
/// ascending, p_(i) (1-based) becomes max over j ≤ i of min(1, (m − j + 1) p_(j)): step-down,
/// monotone in the sorted order, capped at 1. Rejecting where the adjusted value is ≤ α controls
/// the family-wise error rate at α. Empty in, empty out. Throws std::invalid_argument for a
/// value outside [0, 1] or NaN.
std::vector<double> holmAdjust(const std::vector<double>& pValues);

}  // namespace acrl
