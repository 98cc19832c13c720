#pragma once

#include "core/human/human_params.h"

namespace acrl::human {

/// The participant as they are in condition C+F, doing both tasks at once (docs/design.md
/// section 3.8, The human model): control noise times noiseFactor, the mean reaction delay plus
/// extraDelaySteps, the press rate times feedbackFactor. Everything else as given.
HumanParams underDualTask(const HumanParams& participant);

}  // namespace acrl::human
