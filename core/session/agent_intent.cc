#include "core/session/agent_intent.h"

#include <algorithm>

namespace acrl {
namespace {

// MirrorTask::step(): the displacement is clipped, then the command clamped to the joint
double command(const MirrorTaskConfig& task, double learnerBeforeRad, double displacementRad) {
  const double d = std::clamp(displacementRad, -task.maxDisplacementRad, task.maxDisplacementRad);
  return task.joint.clamp(learnerBeforeRad + d);
}

}  // namespace

AgentIntent agentIntent(const MirrorTaskConfig& task, double learnerBeforeRad, double mu,
                        double sigma) {
  AgentIntent intent;
  intent.meanRad = command(task, learnerBeforeRad, mu);
  intent.lowRad = command(task, learnerBeforeRad, mu - sigma);
  intent.highRad = command(task, learnerBeforeRad, mu + sigma);
  return intent;
}

std::vector<AgentIntent> agentIntents(const MirrorTaskConfig& task, double learnerBeforeRad,
                                      const std::vector<StepRecord>& records) {
  std::vector<AgentIntent> out;
  out.reserve(records.size());
  double before = learnerBeforeRad;
  for (const StepRecord& r : records) {
    out.push_back(agentIntent(task, before, r.mu, r.sigma));
    before = r.learnerRad;
  }
  return out;
}

}  // namespace acrl
