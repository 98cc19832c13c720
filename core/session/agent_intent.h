#pragma once

#include <vector>

#include "core/study/step_record.h"
#include "core/task/mirror_task.h"

namespace acrl {

/// The agent's meta-action a+ at one step, as angles of the left elbow (the paper's display
/// channel D; docs/design.md section 3.7, What the participant sees): where the policy's mean
/// mu would put the arm, and the band that mu ± sigma would.
///
/// StepRecord::mu and sigma are the mean and sd of the action, an angular displacement of the
/// left elbow's command per step (docs/design.md section 3.4, The actor-critic).
/// MirrorTask::step() clips a displacement to ±maxDisplacementRad and adds it to the learner's
/// angle *before* the step (the previous record's learnerRad; the task's initialAngleRad before
/// step 0), then clamps the command to the joint range. The same mapping gives the intended angle
/// of record k:
///   meanRad = clamp_joint(learner_{k-1} + clip(mu))
///   lowRad  = clamp_joint(learner_{k-1} + clip(mu - sigma))
///   highRad = clamp_joint(learner_{k-1} + clip(mu + sigma))
/// so lowRad <= meanRad <= highRad. On the ideal servo (arm=kinematic) the learner after the
/// step is the command itself for a = mu, so a learner inside the band took an action within
/// one sd of the mean.
struct AgentIntent {
  double meanRad = 0.0;
  double lowRad = 0.0;
  double highRad = 0.0;
};

/// The intent of one step, from the learner's angle before it and the step's mu and sigma.
AgentIntent agentIntent(const MirrorTaskConfig& task, double learnerBeforeRad, double mu,
                        double sigma);

/// The intent of each record in turn: `learnerBeforeRad` is the learner's angle before the
/// first of them (the task's initialAngleRad when they start at step 0), and each later one
/// starts from the record before it.
std::vector<AgentIntent> agentIntents(const MirrorTaskConfig& task, double learnerBeforeRad,
                                      const std::vector<StepRecord>& records);

}  // namespace acrl
