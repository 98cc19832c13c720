#include "core/power/power_design.h"

#include <algorithm>
#include <stdexcept>

namespace acrl::power {
namespace {

const std::vector<std::string>& humanCodes() {
  static const std::vector<std::string> codes = {"C", "CF", "F"};
  return codes;
}

bool contains(const std::vector<std::string>& list, const std::string& code) {
  return std::find(list.begin(), list.end(), code) != list.end();
}

}  // namespace

PowerMeasure powerMeasureFromKey(const std::string& key) {
  if (key == "mae") return PowerMeasure::kMae;
  if (key == "emg_error") return PowerMeasure::kEmgError;
  if (key == "feedback_count") return PowerMeasure::kFeedbackCount;
  if (key == "rewards") return PowerMeasure::kRewards;
  throw std::invalid_argument("unknown measure \"" + key +
                              "\"; use mae, emg_error, feedback_count or rewards");
}

std::string powerMeasureKey(PowerMeasure measure) {
  switch (measure) {
    case PowerMeasure::kMae:
      return "mae";
    case PowerMeasure::kEmgError:
      return "emg_error";
    case PowerMeasure::kFeedbackCount:
      return "feedback_count";
    case PowerMeasure::kRewards:
      return "rewards";
  }
  return "mae";
}

PowerTest powerTestFromKey(const std::string& key) {
  if (key == "friedman") return PowerTest::kFriedman;
  if (key == "wilcoxon") return PowerTest::kWilcoxon;
  throw std::invalid_argument("unknown test \"" + key + "\"; use friedman or wilcoxon");
}

std::string powerTestKey(PowerTest test) {
  return test == PowerTest::kFriedman ? "friedman" : "wilcoxon";
}

bool isFeedbackMeasure(PowerMeasure measure) {
  return measure == PowerMeasure::kFeedbackCount || measure == PowerMeasure::kRewards;
}

double measureValue(const RunMetrics& metrics, PowerMeasure measure) {
  switch (measure) {
    case PowerMeasure::kMae:
      return metrics.mae;
    case PowerMeasure::kEmgError:
      return metrics.emgError;
    case PowerMeasure::kFeedbackCount:
      return metrics.feedbackCount;
    case PowerMeasure::kRewards:
      return metrics.rewardCount;
  }
  return 0.0;
}

void checkDesign(const PowerDesign& design) {
  if (!(design.alpha > 0.0 && design.alpha < 1.0))
    throw std::invalid_argument("alpha must lie in (0, 1), not " + std::to_string(design.alpha));
  const std::string key = powerMeasureKey(design.measure);
  if (design.test == PowerTest::kFriedman) {
    if (isFeedbackMeasure(design.measure))
      throw std::invalid_argument("the report tests " + key +
                                  " with Wilcoxon on C+F against F alone (C has no feedback "
                                  "by design), not with Friedman; use --test wilcoxon");
    return;
  }
  const auto& [a, b] = design.pair;
  if (!contains(humanCodes(), a) || !contains(humanCodes(), b) || a == b)
    throw std::invalid_argument("the pair must be two different conditions of C, CF and F, not " +
                                a + "," + b);
  if (isFeedbackMeasure(design.measure) && !((a == "CF" && b == "F") || (a == "F" && b == "CF")))
    throw std::invalid_argument("the report tests " + key + " on C+F against F alone, not " + a +
                                "," + b + "; use --pair CF,F");
}

std::vector<std::string> simulatedConditions(const PowerDesign& design) {
  if (design.test == PowerTest::kWilcoxon && isFeedbackMeasure(design.measure)) return {"CF", "F"};
  return humanCodes();
}

std::vector<std::string> nullConditions(const PowerDesign& design) {
  if (design.test == PowerTest::kFriedman) return humanCodes();
  return {design.pair[0], design.pair[1]};
}

std::string referenceCondition(const PowerDesign& design) {
  return design.test == PowerTest::kFriedman ? "F" : design.pair[1];
}

}  // namespace acrl::power
