#include "core/human/human_control.h"

#include <algorithm>
#include <utility>

#include "core/human/fatigue.h"

namespace acrl::human {

HumanControl::HumanControl(const ControlStyle& control, const TrajectoryConfig& trajectory,
                           std::uint64_t seed, std::string name)
    : m_control(control),
      m_trajectory(trajectory),
      m_delay(control.delayMeanSteps, control.delaySdSteps, trajectory, seed),
      m_artefacts(control, seed),
      m_noise(seed, RngStream::kEmg),
      m_name(std::move(name)) {}

double HumanControl::signal(std::int64_t step) {
  const int delay = m_delay.delayAt(step);
  const double ideal = idealEmg(m_trajectory, step - delay);
  const double emg =
      plateauAt(m_control, m_trajectory, step) * ideal + m_control.noiseSd * m_noise.normal();
  return std::clamp(m_artefacts.apply(emg), 0.0, 1.0);
}

}  // namespace acrl::human
