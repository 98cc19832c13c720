#include "core/stats/roc.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace acrl {

double rocAuc(const std::vector<double>& negatives, const std::vector<double>& positives) {
  if (negatives.empty() || positives.empty())
    throw std::invalid_argument("rocAuc: both samples must be non-empty");
  // (score, is positive), sorted; the positives' rank sum with mid-ranks for ties gives U
  std::vector<std::pair<double, bool>> all;
  all.reserve(negatives.size() + positives.size());
  for (const double v : negatives) all.emplace_back(v, false);
  for (const double v : positives) all.emplace_back(v, true);
  for (const auto& [v, positive] : all)
    if (std::isnan(v)) throw std::invalid_argument("rocAuc: a score is NaN");
  std::sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  double rankSum = 0.0;
  for (std::size_t i = 0; i < all.size();) {
    std::size_t j = i;
    while (j < all.size() && all[j].first == all[i].first) ++j;
    const double midRank = 0.5 * static_cast<double>(i + 1 + j);  // ranks i+1..j, 1-based
    for (std::size_t k = i; k < j; ++k)
      if (all[k].second) rankSum += midRank;
    i = j;
  }
  const double np = static_cast<double>(positives.size());
  const double nn = static_cast<double>(negatives.size());
  const double u = rankSum - np * (np + 1.0) / 2.0;
  return u / (np * nn);
}

}  // namespace acrl
