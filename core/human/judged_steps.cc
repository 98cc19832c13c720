#include "core/human/judged_steps.h"

#include <algorithm>

namespace acrl::human {

JudgedSteps::JudgedSteps(int delaySteps) : m_delay(std::max(0, delaySteps)) {}

void JudgedSteps::record(const acrl::TrainerView& view) {
  m_views.push_back(view);
  while (m_views.size() > static_cast<std::size_t>(m_delay) + 1) m_views.pop_front();
}

std::optional<acrl::TrainerView> JudgedSteps::judged() const {
  if (m_views.size() < static_cast<std::size_t>(m_delay) + 1) return std::nullopt;
  return m_views.front();
}

}  // namespace acrl::human
