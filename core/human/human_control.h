#pragma once

#include <cstdint>
#include <string>

#include "core/human/artefacts.h"
#include "core/human/human_params.h"
#include "core/human/reaction_delay.h"
#include "core/random/rng.h"
#include "core/signals/control_source.h"
#include "core/task/trajectory.h"

namespace acrl::human {

/// A simulated participant's EMG (docs/design.md section 3.8, The human model): the ideal EMG of
/// the step one reaction delay ago (ReactionDelay), scaled to their plateau (plateauAt: the
/// amplitude, less fatigue), plus N(0, noiseSd), through the armband's artefacts (Artefacts),
/// clipped to [0, 1]. For condition C+F pass underDualTask(participant).control.
///
/// Streams: the noise is RngStream::kEmg, as the simulated EMG's, so that a participant with
/// amplitude 1, no spread of delay, no fatigue and no artefacts gives the SimulatedEmg signal.
class HumanControl final : public acrl::ControlSource {
 public:
  HumanControl(const ControlStyle& control, const TrajectoryConfig& trajectory, std::uint64_t seed,
               std::string name = "simulated participant");

  double signal(std::int64_t step) override;
  std::string name() const override { return m_name; }

 private:
  ControlStyle m_control;
  TrajectoryConfig m_trajectory;
  ReactionDelay m_delay;
  Artefacts m_artefacts;
  Rng m_noise;
  std::string m_name;
};

}  // namespace acrl::human
