#pragma once

#include <string>
#include <vector>

namespace acrl {

/// One condition's values, e.g. each participant's MAE over the last 5000 steps under "C+F".
/// Within-participant analyses expect every sample to list the participants in the same order.
struct NamedSample {
  std::string name;
  std::vector<double> values;
};

}  // namespace acrl
