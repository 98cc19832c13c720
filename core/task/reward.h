#pragma once

#include <string>

namespace acrl {

/// What the MDP reward gives outside the band: the paper's punishment proportional to the error,
/// or the earlier work's constant one, a harder task in which the reward no longer says how far
/// off the arm is (docs/design.md section 3.5, Reward and human feedback).
enum class Punishment { kProportional, kConstant };

/// The MDP reward's parameters.
struct RewardConfig {
  double thresholdRad = 0.05;  ///< "mirrored" band around the target
  Punishment punishment = Punishment::kProportional;
  double constantPunishment = 1.0;  ///< with Punishment::kConstant: the reward outside the band
                                    ///< is -constantPunishment
};

/// "proportional" or "constant"; the parameters' text for a Punishment.
const char* punishmentName(Punishment punishment);
/// The Punishment named `name`, or false if there is none.
bool parsePunishment(const std::string& name, Punishment& punishment);

/// MDP reward for a tracking error (docs/design.md section 3.5, Reward and human feedback): +1 if
/// |error| < threshold; else -|error| (proportional) or -constantPunishment (constant).
double mdpReward(const RewardConfig& config, double errorRad);

}  // namespace acrl
