#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/analysis/study_data.h"
#include "core/stats/spearman.h"

namespace acrl::analysis {

/// One run's point of the feedback–performance figure.
struct CorrelationPoint {
  double feedback = 0.0;  ///< presses of the run
  double mae = 0.0;       ///< its MAE over the last maeTailSteps steps, rad
  int participant = -1;   ///< index into StudyData::participants; -1 for a simulated run
  std::int64_t runId = 0;
  std::uint64_t seed = 0;
};

/// Within one feedback condition: the feedback count against the MAE, one point per
/// participant (their run of the condition), and Spearman's ρ between the two.
struct FeedbackMaeCorrelation {
  std::string condition;
  std::vector<CorrelationPoint> points;  ///< in the order of StudyData::runs
  bool tested = false;                   ///< whether spearman holds a result
  std::string note;                      ///< why not, when tested is false
  SpearmanResult spearman;               ///< x: feedback count, y: MAE
};

/// The paper's claim that the participants who gave the most feedback performed best, as a
/// statistic: the correlation in C+F and in F across participants; in a batch folder (no
/// participants) sim(C+F) across its runs. Fewer than 3 points, or a condition whose feedback or
/// MAE is the same for all, gets a note instead of a test.
struct FeedbackAndPerformance {
  std::vector<std::string> participants;  ///< StudyData::participants
  std::vector<FeedbackMaeCorrelation> conditions;
  std::int64_t maeTailSteps = 5000;
};
FeedbackAndPerformance feedbackAndPerformance(const StudyData& data);

}  // namespace acrl::analysis
