#include "core/signals/scripted_control.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace acrl {

ScriptedControl::ScriptedControl(std::vector<double> values) : m_values(std::move(values)) {}

double ScriptedControl::signal(std::int64_t step) {
  if (step < 0 || step >= static_cast<std::int64_t>(m_values.size()))
    throw std::out_of_range("scripted control stream has " + std::to_string(m_values.size()) +
                            " values; step " + std::to_string(step) + " asked for");
  return std::clamp(m_values[static_cast<std::size_t>(step)], 0.0, 1.0);
}

}  // namespace acrl
