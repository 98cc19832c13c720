#pragma once

#include <array>
#include <string>
#include <string_view>

namespace acrl {

/// Where a condition's control signal comes from.
enum class ControlKind { kHuman, kSimulated };
/// Where a condition's feedback comes from.
enum class FeedbackKind { kNone, kHuman, kSimulatedTrainer };

/// One of the paper's five conditions (docs/design.md section 1, The system being reproduced), as
/// data.
struct Condition {
  std::string_view code;   ///< command-line name: C, CF, F, simCF, simC
  std::string_view label;  ///< the paper's name: C, C+F, F, sim(C+F), sim(C)
  ControlKind control;
  FeedbackKind feedback;

  bool humanFeedback() const { return feedback == FeedbackKind::kHuman; }
  bool needsParticipant() const {
    return control == ControlKind::kHuman || feedback == FeedbackKind::kHuman;
  }
};

/// The five conditions, in the paper's order.
const std::array<Condition, 5>& allConditions();

/// The condition with command-line code `code`, or nullptr.
const Condition* findCondition(std::string_view code);

/// "C, CF, F, simCF, simC", for messages.
std::string conditionCodeList();

}  // namespace acrl
