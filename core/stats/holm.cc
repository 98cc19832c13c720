#include "core/stats/holm.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace acrl {

std::vector<double> holmAdjust(const std::vector<double>& pValues) {
  for (const double p : pValues)
    if (!(p >= 0.0 && p <= 1.0))  // also catches NaN
      throw std::invalid_argument("holmAdjust: p-values must lie in [0, 1]");
  const std::size_t m = pValues.size();
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return pValues[a] < pValues[b]; });
  std::vector<double> adjusted(m);
  double running = 0.0;  // the running maximum keeps the sequence monotone
  for (std::size_t i = 0; i < m; ++i) {
    const double scaled = std::min(1.0, static_cast<double>(m - i) * pValues[order[i]]);
    running = std::max(running, scaled);
    adjusted[order[i]] = running;
  }
  return adjusted;
}

}  // namespace acrl
