#include "core/task/reward.h"

#include <cmath>

namespace acrl {

const char* punishmentName(Punishment punishment) {
  return punishment == Punishment::kConstant ? "constant" : "proportional";
}

bool parsePunishment(const std::string& name, Punishment& punishment) {
  for (const Punishment p : {Punishment::kProportional, Punishment::kConstant})
    if (name == punishmentName(p)) {
      punishment = p;
      return true;
    }
  return false;
}

double mdpReward(const RewardConfig& config, double errorRad) {
  const double e = std::abs(errorRad);
  if (e < config.thresholdRad) return 1.0;
  return config.punishment == Punishment::kConstant ? -config.constantPunishment : -e;
}

}  // namespace acrl
