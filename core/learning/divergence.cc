#include "core/learning/divergence.h"

#include <cmath>

namespace acrl {

std::string nonFiniteAgentValue(const AgentStepValues& v) {
  if (!std::isfinite(v.mu)) return "mu";
  if (!std::isfinite(v.sigma)) return "sigma";
  if (!std::isfinite(v.action)) return "action";
  if (!std::isfinite(v.delta)) return "delta";
  if (!std::isfinite(v.learnerRad)) return "learner angle";
  if (!v.weightsFinite) return "weight";
  return {};
}

}  // namespace acrl
