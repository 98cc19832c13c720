// Replaced by the full command in this change.
#include <cstdio>

#include "app/cli/arguments.h"
#include "app/cli/commands.h"

namespace acrl::cli {

int emgCommand(const std::vector<std::string>& /*args*/) {
  std::fprintf(stderr, "acrl-cli emg: not built yet\n");
  return kExitFailure;
}

}  // namespace acrl::cli
