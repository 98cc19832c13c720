#pragma once

#include <cstdint>

#include "core/human/human_params.h"
#include "core/random/rng.h"

namespace acrl::human {

/// Brief artefacts of a worn EMG armband (docs/design.md section 3.8, The human model): on each
/// step a spike (the signal jumps to 1 for that step) with chance spikeRate, and a drop-out
/// (the signal falls to 0 for dropoutSteps steps, this one first) with chance dropoutRate. A
/// drop-out hides a spike. Both chances are drawn on every step, so the stream stays aligned.
class Artefacts {
 public:
  Artefacts(const ControlStyle& control, std::uint64_t seed);

  /// `signal` as the armband gives it on the next step.
  double apply(double signal);

 private:
  double m_spikeRate;
  double m_dropoutRate;
  int m_dropoutSteps;
  Rng m_rng;
  int m_dropoutLeft = 0;
};

}  // namespace acrl::human
