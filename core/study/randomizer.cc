#include "core/study/randomizer.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "core/random/rng.h"
#include "core/study/conditions.h"

namespace acrl {

const std::array<ConditionOrder, 6>& conditionOrders() {
  static const std::array<ConditionOrder, 6> orders = {{
      {"C", "CF", "F"},
      {"C", "F", "CF"},
      {"CF", "C", "F"},
      {"CF", "F", "C"},
      {"F", "C", "CF"},
      {"F", "CF", "C"},
  }};
  return orders;
}

std::string conditionOrderText(int order) {
  const ConditionOrder& o = conditionOrders().at(static_cast<std::size_t>(order));
  return std::string(o[0]) + ", " + o[1] + ", " + o[2];
}

std::string conditionOrderLabels(int order) {
  std::string out;
  for (const char* code : conditionOrders().at(static_cast<std::size_t>(order))) {
    if (!out.empty()) out += ", ";
    out += findCondition(code)->label;
  }
  return out;
}

int ConditionRandomizer::assign(std::int64_t participantIndex) {
  const std::int64_t fewest = *std::min_element(m_usage.begin(), m_usage.end());
  std::vector<int> candidates;
  for (int k = 0; k < 6; ++k)
    if (m_usage[static_cast<std::size_t>(k)] == fewest) candidates.push_back(k);
  // the tie-break draws from the study seed mixed with the participant's index
  Rng rng(mixSeed(m_seed, static_cast<std::uint64_t>(participantIndex)), RngStream::kRandomizer);
  const int order = candidates[static_cast<std::size_t>(rng.below(candidates.size()))];
  ++m_usage[static_cast<std::size_t>(order)];
  return order;
}

void ConditionRandomizer::release(int order) {
  if (order < 0 || order >= 6 || m_usage[static_cast<std::size_t>(order)] == 0)
    throw std::invalid_argument("ConditionRandomizer::release: order " + std::to_string(order) +
                                " is not in use");
  --m_usage[static_cast<std::size_t>(order)];
}

}  // namespace acrl
