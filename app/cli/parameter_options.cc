#include "app/cli/parameter_options.h"

#include <string>

namespace acrl::cli {

Parameters parametersFromOptions(const Arguments& a, const Parameters& defaults) {
  Parameters p = defaults;
  try {
    if (a.has("params")) {
      p = readParametersFile(a.value("params"), defaults);  // names the file, line and column
      if (const auto errors = p.validate(); !errors.empty())
        throw UsageError(a.value("params") + ": invalid parameter " + errors.front());
    }
    if (a.has("steps")) p.set("steps", a.value("steps"));
    if (a.has("arm")) p.set("arm", a.value("arm"));
    if (a.has("model")) p.set("armModel", a.value("model"));
    for (const std::string& kv : a.values("set")) {
      const auto eq = kv.find('=');
      if (eq == std::string::npos) throw UsageError("--set expects KEY=VALUE, not \"" + kv + "\"");
      p.set(kv.substr(0, eq), kv.substr(eq + 1));
    }
  } catch (const ParameterError& e) {
    throw UsageError(e.what());
  }
  if (const std::vector<std::string> errors = p.validate(); !errors.empty())
    throw UsageError("invalid parameter " + errors.front());
  return p;
}

}  // namespace acrl::cli
