// acrl-cli reference: the command-line reference, generated from the definitions that --help
// shows, as docs/cli.md, the man pages and the bash completion (the build's cli_reference target
// writes them), so that none can disagree with --help.
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "app/cli/arguments.h"
#include "app/cli/commands.h"
#include "app/cli/reference_completion.h"
#include "app/cli/reference_man.h"
#include "app/cli/reference_markdown.h"
#include "app/cli/reference_model.h"
#include "app/cli/subcommand.h"
#include "core/io/text_file.h"

namespace acrl::cli {
namespace {

namespace fs = std::filesystem;

const Subcommand& referenceSubcommand() {
  static const Subcommand command{
      "reference",
      "acrl-cli reference --format FORMAT [--program PROGRAM] [--out FILE]",
      "Writes the command-line reference, generated from the same definitions as each\n"
      "command's --help: markdown (docs/cli.md: both programs, or only --program), man (the\n"
      "man page of --program, in roff) or bash-completion (the completion script of\n"
      "--program). It goes to stdout, or to FILE (written whole or not at all).",
      {
          "--format FORMAT: markdown, man or bash-completion",
          "--program PROGRAM: acrl-cli (the default for man and bash-completion) or acrl-studio",
          "--out FILE: write the reference to FILE instead of stdout",
      },
      "Exit codes:\n"
      "  0  written\n"
      "  1  FILE could not be written\n"
      "  2  usage error\n"};
  return command;
}

struct ReferenceOptions {
  std::string format, program;
  fs::path out;
};

ReferenceOptions parseReferenceOptions(const Arguments& a) {
  ReferenceOptions o{a.value("format"), a.value("program"), a.value("out")};
  if (o.format != "markdown" && o.format != "man" && o.format != "bash-completion")
    throw UsageError("--format must be markdown, man or bash-completion, not " +
                     quotedForMessage(o.format));
  if (!o.program.empty() && o.program != "acrl-cli" && o.program != "acrl-studio")
    throw UsageError("--program must be acrl-cli or acrl-studio, not " +
                     quotedForMessage(o.program));
  if (a.has("out") && o.out.empty()) throw UsageError("--out must name a file");
  return o;
}

std::string referenceText(const ReferenceOptions& o) {
  if (o.format == "markdown") {
    if (o.program.empty()) return markdownReference({cliReference(), studioReference()});
    return markdownReference({o.program == "acrl-cli" ? cliReference() : studioReference()});
  }
  const ProgramReference p = o.program == "acrl-studio" ? studioReference() : cliReference();
  return o.format == "man" ? manPage(p, ACRL_VERSION) : bashCompletion(p);
}

int writeReference(const ReferenceOptions& o, SubcommandRun&) {
  const std::string text = referenceText(o);
  if (o.out.empty())
    std::fwrite(text.data(), 1, text.size(), stdout);
  else
    writeTextFileAtomic(o.out, text);
  return kExitOk;
}

}  // namespace

std::vector<Subcommand> referenceSubcommands() { return {referenceSubcommand()}; }

int referenceCommand(const std::vector<std::string>& args) {
  return runSubcommand(args, referenceSubcommand(), parseReferenceOptions, writeReference);
}

}  // namespace acrl::cli
