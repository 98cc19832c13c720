#pragma once

// The one way every acrl-cli subcommand reads its command line, shows --help, reports usage
// errors and maps failures to exit codes: those of README.md (each command's "Exit codes"), and
// docs/design.md, "The code's shape".

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "app/cli/arguments.h"
#include "app/cli/progress_bar.h"

namespace acrl::cli {

/// An acrl-cli subcommand as its --help describes it.
struct Subcommand {
  std::string name;   ///< as typed after acrl-cli: "batch", "myo scan"
  std::string usage;  ///< after "Usage: ", from "acrl-cli" on
  std::string description;
  /// One line per option, as --help shows it: "--NAME VALUE: help", or "--NAME: help" for a
  /// flag; a help ending in " (repeatable)" marks an option that may be given more than once.
  /// --help comes first, added by the parser.
  std::vector<std::string> options;
  std::string exitCodes;    ///< shown after the options, a blank line between; may be empty
  bool positional = false;  ///< takes arguments that are not options (merge's folders)
};

/// What the work of a subcommand leaves for the message should it fail.
struct SubcommandRun {
  /// Ended before an error message, so the message starts on its own line.
  std::optional<ProgressBar> progress;
  /// After a failure with exit 1: a second line saying what became of the output.
  std::string keptNote;

  /// A progress bar labelled `label` on stderr.
  ProgressBar& startProgress(const std::string& label);
  /// Sets keptNote for `out` as it is now: the earlier results are kept, or nothing was written.
  void keepsOutput(const std::filesystem::path& out);
};

/// Reads the command line and the input files it names; a failure is the user's to fix.
using SubcommandParse = std::function<void(const Arguments&)>;
/// Does the work; returns the exit code.
using SubcommandWork = std::function<int(SubcommandRun&)>;

/// Runs `command`: --help prints the help on stdout (exit 0); otherwise `parse` reads the
/// arguments and `work` runs. Messages go to stderr as "acrl-cli NAME: ...", and exit codes are:
///  - 2 for a UsageError (anywhere; followed by "Try 'acrl-cli NAME --help'."), for any other
///    failure of `parse` (an unreadable input file), and for the refusals of the work that the
///    user can fix: BatchError, RunError, ExportError, OutputFolderError;
///  - 1 for any other failure of `work` (a file that cannot be read or written), followed by
///    the run's keptNote.
int runSubcommand(const std::vector<std::string>& args, const Subcommand& command,
                  const SubcommandParse& parse, const SubcommandWork& work);

/// The same for a command whose `parse` reads the command line into an Options value that
/// `work` then uses.
template <class Options>
int runSubcommand(const std::vector<std::string>& args, const Subcommand& command,
                  Options (*parse)(const Arguments&), int (*work)(const Options&, SubcommandRun&)) {
  Options options;
  return runSubcommand(
      args, command, [&](const Arguments& a) { options = parse(a); },
      [&](SubcommandRun& run) { return work(options, run); });
}

/// Reads one line of Subcommand::options. Throws std::logic_error for a malformed line.
OptionSpec optionFromLine(const std::string& line);
/// The parser of `command`'s options.
ArgumentParser subcommandParser(const Subcommand& command);
/// What `acrl-cli NAME --help` prints.
std::string subcommandHelp(const Subcommand& command);

}  // namespace acrl::cli
