#pragma once

#include "core/human/population.h"

namespace acrl::human {

/// "even": the demo study's participants before the human model, spread evenly (not drawn):
/// noise 0.05-0.15, delays 0-8 steps, press rates 0.05-0.15 and accuracy 0.7-0.9, with none of
/// the model's other effects, so that a demo study made before it is made again step for step.
Population evenPopulation();

/// "paper2017": tuned to what Mathewson & Pilarski (2017) report of their 13 participants
/// (docs/design.md section 3.8, The human model; the paper's Fig. 2, 3 and 6).
Population paper2017Population();

}  // namespace acrl::human
