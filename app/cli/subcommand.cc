#include "app/cli/subcommand.h"

#include <cstdio>
#include <exception>
#include <stdexcept>

#include "core/batch/batch_summary.h"
#include "core/io/output_folder.h"
#include "core/store/study_export.h"
#include "core/study/run.h"

namespace acrl::cli {
namespace {

namespace fs = std::filesystem;

// Prints "acrl-cli NAME: text" after ending the progress line; returns `code`.
int say(const Subcommand& command, SubcommandRun& run, const std::string& text, int code) {
  if (run.progress) run.progress->finish();
  run.progress.reset();
  std::fprintf(stderr, "acrl-cli %s: %s\n", command.name.c_str(), text.c_str());
  return code;
}

int usageFailed(const Subcommand& command, SubcommandRun& run, const UsageError& e) {
  return say(command, run, e.what() + ("\nTry 'acrl-cli " + command.name + " --help'."),
             kExitUsage);
}

// The work's failures: the user's to fix (exit 2), or the files' (exit 1, with the kept note).
int workFailed(const Subcommand& command, SubcommandRun& run, std::exception_ptr failure) {
  try {
    std::rethrow_exception(failure);
  } catch (const UsageError& e) {
    return usageFailed(command, run, e);
  } catch (const BatchError& e) {  // an output folder in use, shards that do not match
    return say(command, run, e.what(), kExitUsage);
  } catch (const RunError& e) {  // a run that cannot start with these inputs
    return say(command, run, e.what(), kExitUsage);
  } catch (const store::ExportError& e) {  // the export's folder is in use or not empty
    return say(command, run, e.what(), kExitUsage);
  } catch (const OutputFolderError& e) {  // the same, or the user's file where a result goes
    return say(command, run, e.what(), kExitUsage);
  } catch (const std::exception& e) {
    say(command, run, e.what(), kExitFailure);
    return run.keptNote.empty() ? kExitFailure : say(command, run, run.keptNote, kExitFailure);
  }
}

}  // namespace

ProgressBar& SubcommandRun::startProgress(const std::string& label) {
  return progress.emplace(label);
}

void SubcommandRun::keepsOutput(const fs::path& out) {
  std::error_code ec;
  keptNote = fs::exists(out, ec)
                 ? "the earlier results in " + out.string() + " are kept as they were"
                 : "nothing was written to " + out.string();
}

OptionSpec optionFromLine(const std::string& line) {
  const std::size_t colon = line.find(": ");
  if (line.rfind("--", 0) != 0 || colon == std::string::npos)
    throw std::logic_error("an option line needs \"--NAME VALUE: help\", not \"" + line + "\"");
  OptionSpec o;
  const std::string head = line.substr(2, colon - 2);
  const std::size_t space = head.find(' ');
  o.name = head.substr(0, space);
  o.valueName = space == std::string::npos ? "" : head.substr(space + 1);
  o.help = line.substr(colon + 2);
  const std::string repeatable = " (repeatable)";
  if (o.help.size() > repeatable.size() &&
      o.help.compare(o.help.size() - repeatable.size(), repeatable.size(), repeatable) == 0) {
    o.help.resize(o.help.size() - repeatable.size());
    o.repeatable = true;  // help() says so again
  }
  return o;
}

ArgumentParser subcommandParser(const Subcommand& command) {
  ArgumentParser parser(command.usage, command.description);
  for (const std::string& line : command.options) parser.option(optionFromLine(line));
  return parser;
}

std::string subcommandHelp(const Subcommand& command) {
  const std::string help = subcommandParser(command).help();
  return command.exitCodes.empty() ? help : help + "\n" + command.exitCodes;
}

int runSubcommand(const std::vector<std::string>& args, const Subcommand& command,
                  const SubcommandParse& parse, const SubcommandWork& work) {
  SubcommandRun run;
  try {
    const Arguments a = subcommandParser(command).parse(args, command.positional);
    if (a.has("help")) {
      std::printf("%s", subcommandHelp(command).c_str());
      return kExitOk;
    }
    parse(a);
  } catch (const UsageError& e) {
    return usageFailed(command, run, e);
  } catch (const std::exception& e) {  // an input file that cannot be read or is malformed
    return say(command, run, e.what(), kExitUsage);
  }
  try {
    return work(run);
  } catch (...) {
    return workFailed(command, run, std::current_exception());
  }
}

}  // namespace acrl::cli
