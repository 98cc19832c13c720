#pragma once

#include <string>
#include <vector>

#include "app/cli/reference_model.h"

namespace acrl::cli {

/// docs/cli.md: every program's usage, description, options and exit codes, and for acrl-cli
/// every command and verb, in GitHub's Markdown.
std::string markdownReference(const std::vector<ProgramReference>& programs);

/// `text` as Markdown shows it literally: the characters that mark up escaped, a line that
/// would start a list, a quote or a heading escaped at its start; a `code span` left as it is.
std::string markdownText(const std::string& text);

}  // namespace acrl::cli
