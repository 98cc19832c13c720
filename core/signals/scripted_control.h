#pragma once

#include <vector>

#include "core/signals/control_source.h"

namespace acrl {

/// A control stream supplied by the caller, one value per step (clipped to [0, 1]).
class ScriptedControl final : public ControlSource {
 public:
  explicit ScriptedControl(std::vector<double> values);

  /// Throws std::out_of_range past the end of the stream.
  double signal(std::int64_t step) override;
  std::optional<std::int64_t> length() const override {
    return static_cast<std::int64_t>(m_values.size());
  }
  std::string name() const override { return "scripted"; }

 private:
  std::vector<double> m_values;
};

}  // namespace acrl
