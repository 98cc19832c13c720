#include "core/task/reward.h"

#include <cmath>

namespace acrl {

double mdpReward(const RewardConfig& config, double errorRad) {
  const double e = std::abs(errorRad);
  return e < config.thresholdRad ? 1.0 : -e;
}

}  // namespace acrl
