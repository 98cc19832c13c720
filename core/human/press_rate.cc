#include "core/human/press_rate.h"

namespace acrl::human {

double pressChance(const FeedbackStyle& feedback, bool targetMoving) {
  return targetMoving ? feedback.pressesPerStep * feedback.movingFactor : feedback.pressesPerStep;
}

}  // namespace acrl::human
