#include "core/human/artefacts.h"

namespace acrl::human {

Artefacts::Artefacts(const ControlStyle& control, std::uint64_t seed)
    : m_spikeRate(control.spikeRate),
      m_dropoutRate(control.dropoutRate),
      m_dropoutSteps(control.dropoutSteps),
      m_rng(seed, RngStream::kArtefact) {}

double Artefacts::apply(double signal) {
  const bool spike = m_rng.bernoulli(m_spikeRate);
  const bool dropout = m_rng.bernoulli(m_dropoutRate);
  if (dropout && m_dropoutLeft == 0) m_dropoutLeft = m_dropoutSteps;
  if (m_dropoutLeft > 0) {
    --m_dropoutLeft;
    return 0.0;
  }
  return spike ? 1.0 : signal;
}

}  // namespace acrl::human
