#pragma once

#include <string>
#include <vector>

#include "core/analysis/feedback_correlation.h"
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
/// MAE and EMG error: Friedman over C, C+F and F, then the three pairs. A feedback measure
/// (isFeedbackMeasure): C+F against F alone, since C has no feedback by design and any test that
/// includes it is significant by construction.
struct MeasureStatistics {
  Measure measure = Measure::kMae;
  std::vector<ConditionMeasure> table;  ///< every condition present, paper's order
  /// The conditions the tests compare: C, CF, F; or CF, F for a feedback measure.
  std::vector<std::string> testedConditions;
  /// Participants with a complete run in each tested condition: the blocks of the tests.
  std::vector<std::string> completeParticipants;
  bool tested = false;       ///< whether the tests ran
  std::string note;          ///< why they did not, when tested is false
  bool hasFriedman = false;  ///< whether `friedman` holds a result (three conditions tested)
  FriedmanResult friedman;   ///< over C, C+F, F (in that order)
  /// Wilcoxon signed-rank C vs CF, C vs F, CF vs F, Holm-adjusted over the three; or the one
  /// test CF vs F (pHolm is then its own p).
  std::vector<PairwiseComparison> pairwise;
};

/// Everything the report and the review's statistics tab say.
struct StudyStatistics {
  std::vector<MeasureStatistics> measures;  ///< allMeasures(), in that order
  FeedbackAndPerformance correlation;       ///< feedback count against MAE, across participants
};

/// Friedman and Wilcoxon need at least this many complete participants (core/stats).
constexpr int kMinTestParticipants = 2;

/// Every measure of allMeasures(): the tables from summarize(), and the tests with their effect
/// sizes (Friedman with Kendall's W; Wilcoxon with r = z/√N and the matched-pairs rank-biserial
/// correlation; Holm's adjustment over the three pairs) from core/stats over the complete
/// participants; with fewer than kMinTestParticipants of them, or when a test rejects its input,
/// `note` says so instead. And feedbackAndPerformance(): Spearman's ρ of feedback count and MAE.
StudyStatistics studyStatistics(const StudyData& data);

}  // namespace acrl::analysis
