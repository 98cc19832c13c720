#pragma once

#include <string>
#include <vector>

#include "core/analysis/figure_data.h"
#include "core/analysis/study_data.h"
#include "core/stats/descriptive.h"
#include "core/stats/friedman.h"
#include "core/stats/pairwise.h"

namespace acrl::analysis {

/// One condition's row of the median/IQR table of a measure.
struct ConditionMeasure {
  std::string condition;
  Summary summary;  ///< n, min, type-7 quartiles, median, max, mean over the condition's runs
  double iqr() const { return summary.q3 - summary.q1; }
};

/// The statistics of one measure: its per-condition table and the within-participant tests.
struct MeasureStatistics {
  Measure measure = Measure::kMae;
  std::vector<ConditionMeasure> table;  ///< every condition present, paper's order
  /// Participants with a complete run in each of C, C+F and F: the blocks of the tests.
  std::vector<std::string> completeParticipants;
  bool tested = false;      ///< whether Friedman and the pairwise tests ran
  std::string note;         ///< why they did not, when tested is false
  FriedmanResult friedman;  ///< over C, C+F, F (in that order)
  /// Wilcoxon signed-rank C vs CF, C vs F, CF vs F, Holm-adjusted over the three.
  std::vector<PairwiseComparison> pairwise;
};

/// Friedman needs at least this many complete participants (core/stats/friedman.h).
constexpr int kMinTestParticipants = 2;

/// Every measure of allMeasures(): the tables from summarize(), and the Friedman test, the
/// pairwise Wilcoxon tests with Holm's adjustment and their effect sizes (Kendall's W, r,
/// rank-biserial) from core/stats over the complete participants. With fewer than
/// kMinTestParticipants of them, or when a test rejects its input, `note` says so instead.
std::vector<MeasureStatistics> studyStatistics(const StudyData& data);

}  // namespace acrl::analysis
