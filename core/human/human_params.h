#pragma once

#include <string>

namespace acrl::human {

/// A simulated participant's control signal (their EMG), docs/design.md section 3.8, The
/// human model. All in control steps of the run (30 ms by default) and in units of the normalised
/// control signal [0, 1].
struct ControlStyle {
  double delayMeanSteps = 20.0;     ///< mean reaction delay after each set-point change
  double delaySdSteps = 4.0;        ///< spread of the delay, drawn anew at each change
  double amplitude = 0.85;          ///< the flexed plateau, short of full flexion (1)
  double noiseSd = 0.06;            ///< sd of the additive noise on every step
  double spikeRate = 0.002;         ///< chance per step of a brief artefact spike (one step at 1)
  double dropoutRate = 0.001;       ///< chance per step of a drop-out (the signal falls to 0)
  int dropoutSteps = 8;             ///< length of a drop-out
  double fatiguePerWindow = 0.005;  ///< amplitude lost per window of the trajectory (drift)
};

/// What doing both tasks at once (condition C+F) costs, by the participant's own factors.
struct DualTaskCost {
  double noiseFactor = 1.3;      ///< control noise in C+F = noiseSd · noiseFactor (>= 1)
  double extraDelaySteps = 4.0;  ///< control delay in C+F = delay + extraDelaySteps (>= 0)
  double feedbackFactor = 0.7;   ///< press rate in C+F = rate in F · feedbackFactor (<= 1)
};

/// How the participant gives feedback (REWARD / PUNISH presses).
struct FeedbackStyle {
  double pressesPerStep = 0.04;  ///< press rate in F while the arm is at rest
  double movingFactor = 0.3;     ///< rate while the target moves = pressesPerStep · movingFactor
  /// In [-1, 1]: leaning towards REWARD (> 0) or PUNISH (< 0). A press is the favoured button
  /// with chance |rewardBias| whatever it judges; otherwise it judges as `accuracy` says.
  double rewardBias = 0.0;
  double accuracy = 0.8;          ///< chance that a judged press is the deserved one
  double pressDelaySteps = 10.0;  ///< a press lands this many steps after the step it judges
};

/// One simulated participant: named, documented parameters drawn from a population.
struct HumanParams {
  ControlStyle control;
  DualTaskCost dualTask;
  FeedbackStyle feedback;
};

}  // namespace acrl::human
