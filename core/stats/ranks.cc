#include "core/stats/ranks.h"

#include <algorithm>
#include <numeric>

namespace acrl {

Ranking averageRanks(const std::vector<double>& values) {
  const std::size_t n = values.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
  Ranking out;
  out.ranks.resize(n);
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i;
    while (j < n && values[order[j]] == values[order[i]]) ++j;
    // positions i..j-1 (0-based) hold ranks i+1..j; their mean is (i + 1 + j) / 2
    const double mean = 0.5 * static_cast<double>(i + 1 + j);
    for (std::size_t m = i; m < j; ++m) out.ranks[order[m]] = mean;
    const auto t = static_cast<double>(j - i);
    out.tieSum += t * t * t - t;
    i = j;
  }
  return out;
}

}  // namespace acrl
