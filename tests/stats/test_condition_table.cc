// conditionTable: per-condition n, quartiles, IQR, extremes and mean.
#include "core/stats/condition_table.h"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace acrl {
namespace {

// every field of a row against hand values, IQR included
void expectRow(const ConditionTableRow& row, const std::string& name, const Summary& expected,
               double iqr) {
  EXPECT_EQ(row.name, name);
  EXPECT_EQ(row.summary.n, expected.n);
  EXPECT_DOUBLE_EQ(row.summary.min, expected.min);
  EXPECT_DOUBLE_EQ(row.summary.q1, expected.q1);
  EXPECT_DOUBLE_EQ(row.summary.median, expected.median);
  EXPECT_DOUBLE_EQ(row.summary.q3, expected.q3);
  EXPECT_DOUBLE_EQ(row.summary.max, expected.max);
  EXPECT_DOUBLE_EQ(row.summary.mean, expected.mean);
  EXPECT_DOUBLE_EQ(row.iqr(), iqr);
}

TEST(ConditionTable, RowsMatchHandComputedType7Quartiles) {
  // type 7 reads the sorted sample at h = (n - 1) p (0-based), interpolating linearly.
  // C:   1 2 3 4, n = 4: Q1 at h = 0.75 -> 1.75, median at 1.5 -> 2.5, Q3 at 2.25 -> 3.25,
  //      IQR 1.5, mean 10 / 4
  // C+F: 1 5 7,   n = 3: Q1 at h = 0.5 -> 3, median at 1 -> 5, Q3 at 1.5 -> 6, IQR 3, mean 13 / 3
  const std::vector<ConditionTableRow> rows =
      conditionTable({{"C", {4, 1, 3, 2}}, {"C+F", {7, 1, 5}}});
  ASSERT_EQ(rows.size(), 2u);
  // Summary fields: n, min, q1, median, q3, max, mean
  expectRow(rows[0], "C", {4, 1.0, 1.75, 2.5, 3.25, 4.0, 2.5}, 1.5);
  expectRow(rows[1], "C+F", {3, 1.0, 3.0, 5.0, 6.0, 7.0, 13.0 / 3.0}, 3.0);
}

TEST(ConditionTable, EmptyOrNanSampleThrows) {
  EXPECT_THROW(conditionTable({{"C", {}}}), std::invalid_argument);
  EXPECT_THROW(conditionTable({{"C", {1, std::numeric_limits<double>::quiet_NaN()}}}),
               std::invalid_argument);
}

}  // namespace
}  // namespace acrl
