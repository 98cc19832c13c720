#pragma once

#include <string>

#include "app/cli/reference_model.h"

namespace acrl::cli {

/// A bash completion script for `program`: its commands and their verbs, each command's
/// options, and files or folders for the values (and arguments) that name them. Defines
/// _acrl_cli (or _acrl_studio) and registers it with `complete -F`.
std::string bashCompletion(const ProgramReference& program);

/// The completion function's name: "_acrl_cli" for acrl-cli.
std::string completionFunction(const std::string& program);

}  // namespace acrl::cli
