#pragma once

#include "app/cli/arguments.h"
#include "core/study/parameters.h"

namespace acrl::cli {

/// The run parameters a command line gives, on top of `defaults`: --params FILE (key=value or
/// JSON, the one reader acrl-studio --params uses), then --steps N, --arm KIND, --model FILE
/// and each --set KEY=VALUE in turn; checked with Parameters::validate(). Throws UsageError
/// naming the file and line, the key, or the range a value breaks. Shared by batch and
/// demo-study, so that every command that runs the task takes its variants the same way.
Parameters parametersFromOptions(const Arguments& a, const Parameters& defaults = Parameters());

}  // namespace acrl::cli
