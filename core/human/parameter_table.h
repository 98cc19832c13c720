#pragma once

#include <string>
#include <vector>

#include "core/human/human_params.h"

namespace acrl::human {

/// The group of HumanParams a parameter belongs to, as a population file names it.
enum class ParameterGroup { kControl, kDualTask, kFeedback };

/// "control", "dualTask", "feedback".
const char* parameterGroupName(ParameterGroup group);

/// One named parameter of the human model (docs/design.md section 3.8, The human model): its
/// key in a population file, the values it may take, and how to read and set it.
struct HumanParameter {
  ParameterGroup group;
  const char* key;  ///< as in HumanParams, e.g. "delayMeanSteps"
  double min;       ///< smallest allowed value
  double max;       ///< largest allowed value
  bool integer;     ///< drawn values are rounded (dropoutSteps)
  double (*get)(const HumanParams& params);
  void (*set)(HumanParams& params, double value);
};

/// Every parameter, in the order a population draws them (control, dual task, feedback; each
/// in the order of its struct).
const std::vector<HumanParameter>& humanParameters();

}  // namespace acrl::human
