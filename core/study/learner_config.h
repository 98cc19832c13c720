#pragma once

#include "core/learning/actor_critic.h"
#include "core/study/parameters.h"

namespace acrl {

/// THE learner's config of a run with these parameters: the agent's settings over the tile
/// coder's features, whose step sizes the agent divides by the m features active in every state
/// (docs/design.md, "Parameters"). In a file of its own so that the parameters' readers build
/// without the learner.
ActorCriticConfig learnerConfig(const Parameters& params);

}  // namespace acrl
