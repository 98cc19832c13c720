#pragma once

namespace acrl {

/// What the participant's window shows: the paper's display channel D (docs/design.md section
/// 3.7, What the participant sees). The environment's meta-state s+ is the target ghost and the
/// threshold band; the agent's meta-action a+ is its intent mu and uncertainty sigma. A study
/// chooses these like any parameter, and every run records them. The experimenter's window
/// always shows everything.
struct DisplayConfig {
  bool showTarget = true;   ///< s+: the right elbow's target as a ghost on the left arm
  bool showBand = true;     ///< s+: the threshold band around the target
  bool showIntent = false;  ///< a+: a translucent arc over mu +- sigma on the left arm
  bool showPlots = false;   ///< the live plots beside the arm
};

}  // namespace acrl
