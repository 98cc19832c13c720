#include "core/analysis/feedback_correlation.h"

#include <algorithm>
#include <stdexcept>

namespace acrl::analysis {

FeedbackAndPerformance feedbackAndPerformance(const StudyData& data) {
  FeedbackAndPerformance out;
  out.participants = data.participants;
  out.maeTailSteps = data.params.maeTailSteps;
  const auto present = conditionsPresent(data);
  const std::vector<std::string> codes = data.participants.empty()
                                             ? std::vector<std::string>{"simCF"}
                                             : std::vector<std::string>{"CF", "F"};
  for (const std::string& code : codes) {
    if (std::find(present.begin(), present.end(), code) == present.end()) continue;
    FeedbackMaeCorrelation c;
    c.condition = code;
    std::vector<double> feedback, mae;
    for (const AnalysedRun& r : data.runs) {
      if (r.condition != code) continue;
      c.points.push_back({static_cast<double>(r.metrics.feedbackCount), r.metrics.mae,
                          participantIndex(data, r.participant), r.runId, r.seed});
      feedback.push_back(c.points.back().feedback);
      mae.push_back(c.points.back().mae);
    }
    if (c.points.size() < 3) {
      c.note = "not tested: Spearman's rho needs at least 3 " +
               std::string(isHumanCondition(code) ? "participants" : "runs") + "; there are " +
               std::to_string(c.points.size());
    } else {
      try {
        c.spearman = spearmanCorrelation(feedback, mae);
        c.tested = true;
      } catch (const std::invalid_argument& e) {
        c.note = std::string("not tested: ") + e.what();
      }
    }
    out.conditions.push_back(std::move(c));
  }
  return out;
}

}  // namespace acrl::analysis
