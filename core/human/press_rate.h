#pragma once

#include "core/human/human_params.h"

namespace acrl::human {

/// The chance of a press on a step (docs/design.md section 3.8, The human model): pressesPerStep
/// while the target is at rest, pressesPerStep · movingFactor while it moves (the paper's
/// Fig. 3: feedback drops while the target moves and gathers at the steady states).
double pressChance(const FeedbackStyle& feedback, bool targetMoving);

}  // namespace acrl::human
