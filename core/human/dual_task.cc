#include "core/human/dual_task.h"

namespace acrl::human {

HumanParams underDualTask(const HumanParams& participant) {
  HumanParams out = participant;
  out.control.noiseSd *= participant.dualTask.noiseFactor;
  out.control.delayMeanSteps += participant.dualTask.extraDelaySteps;
  out.feedback.pressesPerStep *= participant.dualTask.feedbackFactor;
  return out;
}

}  // namespace acrl::human
