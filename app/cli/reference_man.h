#pragma once

#include <string>

#include "app/cli/reference_model.h"

namespace acrl::cli {

/// The man page of `program` in roff (man(7)): NAME, SYNOPSIS, DESCRIPTION, OPTIONS,
/// COMMANDS (acrl-cli's), EXIT STATUS, FILES and SEE ALSO. `version` goes in its header.
std::string manPage(const ProgramReference& program, const std::string& version);

/// One line of text as roff prints it: '\' and '-' escaped ("\e", "\-"), a character beyond
/// ASCII as "\[uXXXX]", and a line that would read as a request ('.', '\'') guarded by "\&".
std::string roffLine(const std::string& line);

}  // namespace acrl::cli
