#include "core/study/conditions.h"

namespace acrl {

const std::array<Condition, 5>& allConditions() {
  static const std::array<Condition, 5> conditions = {{
      {"C", "C", ControlKind::kHuman, FeedbackKind::kNone},
      {"CF", "C+F", ControlKind::kHuman, FeedbackKind::kHuman},
      {"F", "F", ControlKind::kSimulated, FeedbackKind::kHuman},
      {"simCF", "sim(C+F)", ControlKind::kSimulated, FeedbackKind::kSimulatedTrainer},
      {"simC", "sim(C)", ControlKind::kSimulated, FeedbackKind::kNone},
  }};
  return conditions;
}

const Condition* findCondition(std::string_view code) {
  for (const Condition& c : allConditions())
    if (c.code == code) return &c;
  return nullptr;
}

std::string conditionCodeList() {
  std::string out;
  for (const Condition& c : allConditions()) {
    if (!out.empty()) out += ", ";
    out += c.code;
  }
  return out;
}

}  // namespace acrl
