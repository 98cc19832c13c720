#include "core/stats/condition_table.h"

#include "core/stats/sample_checks.h"

namespace acrl {

std::vector<ConditionTableRow> conditionTable(const std::vector<NamedSample>& conditions) {
  std::vector<ConditionTableRow> rows;
  rows.reserve(conditions.size());
  for (const NamedSample& c : conditions) {
    requireSample(c.values, 1, "conditionTable (" + c.name + ")");
    rows.push_back({c.name, summarize(c.values)});
  }
  return rows;
}

}  // namespace acrl
