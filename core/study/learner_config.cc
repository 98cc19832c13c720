#include "core/study/learner_config.h"

#include "core/learning/tile_coder.h"

namespace acrl {

ActorCriticConfig learnerConfig(const Parameters& params) {
  const TileCoder tiles(params.tiles);
  return {tiles.numFeatures(), tiles.numActive(), params.agent};
}

}  // namespace acrl
