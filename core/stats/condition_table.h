#pragma once

#include <string>
#include <vector>

#include "core/stats/descriptive.h"
#include "core/stats/named_sample.h"

namespace acrl {

/// One row of a per-condition median/IQR table.
struct ConditionTableRow {
  std::string name;
  Summary summary;  ///< n, min, Q1, median, Q3, max, mean (type-7 quartiles, see summarize())
  double iqr() const { return summary.q3 - summary.q1; }  ///< interquartile range Q3 − Q1
};

/// One row per condition, in input order, from summarize(). Throws std::invalid_argument for an
/// empty sample or a NaN (summarize() would otherwise return zeros or order NaN arbitrarily).
std::vector<ConditionTableRow> conditionTable(const std::vector<NamedSample>& conditions);

}  // namespace acrl
