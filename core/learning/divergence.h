#pragma once

#include <string>

namespace acrl {

/// What one learning step produced that must stay finite for the run to mean anything.
struct AgentStepValues {
  double mu = 0.0;
  double sigma = 0.0;
  double action = 0.0;
  double delta = 0.0;
  double learnerRad = 0.0;    ///< the arm's angle after the step
  bool weightsFinite = true;  ///< ActorCritic::weightsFinite() of the step's features
};

/// The name of the first value that is not finite ("mu", "sigma", "action", "delta", "learner
/// angle", "weight"), or "" when all are. A non-finite value never recovers: every later
/// update spreads it (NaN in 777 of 1,000 steps with alphaV = 100), so a run stops at the first
/// one and is recorded as diverged at that step. Used by Run::step() (batch, studies, live
/// sessions).
std::string nonFiniteAgentValue(const AgentStepValues& values);

}  // namespace acrl
