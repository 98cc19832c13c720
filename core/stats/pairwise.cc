#include "core/stats/pairwise.h"

#include <stdexcept>

#include "core/stats/holm.h"

namespace acrl {

std::vector<PairwiseComparison> pairwiseWilcoxon(const std::vector<NamedSample>& conditions) {
  if (conditions.size() < 2)
    throw std::invalid_argument("pairwiseWilcoxon: needs at least 2 conditions");
  std::vector<PairwiseComparison> rows;
  std::vector<double> raw;
  for (std::size_t a = 0; a < conditions.size(); ++a) {
    for (std::size_t b = a + 1; b < conditions.size(); ++b) {
      const WilcoxonResult w = wilcoxonSignedRank(conditions[a].values, conditions[b].values);
      rows.push_back({conditions[a].name, conditions[b].name, w, 1.0});
      raw.push_back(w.p);
    }
  }
  const std::vector<double> adjusted = holmAdjust(raw);
  for (std::size_t i = 0; i < rows.size(); ++i) rows[i].pHolm = adjusted[i];
  return rows;
}

}  // namespace acrl
