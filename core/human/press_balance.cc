#include "core/human/press_balance.h"

namespace acrl::human {

bool pressIsReward(bool deserved, bool correct, bool biased, double rewardBias) {
  if (biased && rewardBias != 0.0) return rewardBias > 0.0;
  return deserved == correct;
}

}  // namespace acrl::human
