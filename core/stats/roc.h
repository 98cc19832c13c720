#pragma once

#include <vector>

namespace acrl {

/// Area under the ROC curve of a score that should be higher for `positives` than for
/// `negatives`, in the Mann–Whitney form: the fraction of (negative, positive) pairs ordered
/// correctly, ties counted 1/2. 1 separates perfectly, 0.5 is chance. O(n log n). Throws
/// std::invalid_argument if either sample is empty or holds a NaN.
double rocAuc(const std::vector<double>& negatives, const std::vector<double>& positives);

}  // namespace acrl
