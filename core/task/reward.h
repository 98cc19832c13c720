#pragma once

namespace acrl {

/// The MDP reward's one parameter.
struct RewardConfig {
  double thresholdRad = 0.05;  ///< "mirrored" band around the target
};

/// MDP reward for a tracking error (DESIGN.md section 2): +1 if |error| < threshold, else -|error|.
double mdpReward(const RewardConfig& config, double errorRad);

}  // namespace acrl
