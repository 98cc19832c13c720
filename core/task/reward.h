#pragma once

namespace acrl {

/// The MDP reward's one parameter.
struct RewardConfig {
  double thresholdRad = 0.05;  ///< "mirrored" band around the target
};

/// MDP reward for a tracking error (docs/design.md section 3.5, Reward and human feedback): +1 if
/// |error| < threshold, else -|error|.
double mdpReward(const RewardConfig& config, double errorRad);

}  // namespace acrl
