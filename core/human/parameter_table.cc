#include "core/human/parameter_table.h"

#include <cmath>

namespace acrl::human {

const char* parameterGroupName(ParameterGroup group) {
  switch (group) {
    case ParameterGroup::kDualTask:
      return "dualTask";
    case ParameterGroup::kFeedback:
      return "feedback";
    case ParameterGroup::kControl:
      break;
  }
  return "control";
}

// one row per field: its key, range and accessors
#define ACRL_HUMAN_PARAMETER(groupEnum, part, field, lo, hi, isInt)                             \
  HumanParameter {                                                                              \
    ParameterGroup::groupEnum, #field, lo, hi, isInt,                                           \
        [](const HumanParams& p) { return static_cast<double>(p.part.field); },                 \
        [](HumanParams& p, double v) { p.part.field = static_cast<decltype(p.part.field)>(v); } \
  }

const std::vector<HumanParameter>& humanParameters() {
  static const std::vector<HumanParameter> table = {
      ACRL_HUMAN_PARAMETER(kControl, control, delayMeanSteps, 0.0, 1000.0, false),
      ACRL_HUMAN_PARAMETER(kControl, control, delaySdSteps, 0.0, 1000.0, false),
      ACRL_HUMAN_PARAMETER(kControl, control, amplitude, 0.0, 1.0, false),
      ACRL_HUMAN_PARAMETER(kControl, control, noiseSd, 0.0, 1.0, false),
      ACRL_HUMAN_PARAMETER(kControl, control, spikeRate, 0.0, 1.0, false),
      ACRL_HUMAN_PARAMETER(kControl, control, dropoutRate, 0.0, 1.0, false),
      ACRL_HUMAN_PARAMETER(kControl, control, dropoutSteps, 0.0, 10000.0, true),
      ACRL_HUMAN_PARAMETER(kControl, control, fatiguePerWindow, 0.0, 1.0, false),
      ACRL_HUMAN_PARAMETER(kDualTask, dualTask, noiseFactor, 1.0, 10.0, false),
      ACRL_HUMAN_PARAMETER(kDualTask, dualTask, extraDelaySteps, 0.0, 1000.0, false),
      ACRL_HUMAN_PARAMETER(kDualTask, dualTask, feedbackFactor, 0.0, 1.0, false),
      ACRL_HUMAN_PARAMETER(kFeedback, feedback, pressesPerStep, 0.0, 1.0, false),
      ACRL_HUMAN_PARAMETER(kFeedback, feedback, movingFactor, 0.0, 1.0, false),
      ACRL_HUMAN_PARAMETER(kFeedback, feedback, rewardBias, -1.0, 1.0, false),
      ACRL_HUMAN_PARAMETER(kFeedback, feedback, accuracy, 0.0, 1.0, false),
      ACRL_HUMAN_PARAMETER(kFeedback, feedback, pressDelaySteps, 0.0, 1000.0, false),
  };
  return table;
}

#undef ACRL_HUMAN_PARAMETER

}  // namespace acrl::human
