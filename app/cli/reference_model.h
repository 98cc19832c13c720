#pragma once

// The command-line reference of acrl-cli and acrl-studio, read from the definitions their --help
// shows (commands(), each command's Subcommand, and studioOptionDefinitions()): docs/cli.md, the
// man pages and the bash completion are written from it, so that none can disagree with --help.

#include <string>
#include <utility>
#include <vector>

namespace acrl::cli {

/// One option as a reference lists it.
struct ReferenceOption {
  std::vector<std::string> names;  ///< with their dashes: "--out", or "-h" and "--help"
  std::string valueName;           ///< empty for a flag
  std::string help;                ///< lines as --help shows them; ends " (repeatable)" if so
};

/// A command line that ends in a subcommand ("batch", "sweep plan"), or a whole program.
struct ReferenceEntry {
  std::string name;  ///< after the program's name: "sweep plan"; empty for a program
  std::string usage;
  std::string description;  ///< paragraphs, a blank line between
  std::vector<ReferenceOption> options;
  std::string exitCodes;    ///< as --help shows them, from "Exit codes:" on; may be empty
  bool positional = false;  ///< takes arguments that are not options
};

/// A command of acrl-cli with its subcommands: itself, or one per verb.
struct ReferenceCommand {
  std::string name;
  std::string summary;
  std::vector<std::string> verbs;
  std::vector<ReferenceEntry> entries;
};

/// Everything a reference of one program says.
struct ProgramReference {
  std::string program;  ///< acrl-cli, acrl-studio
  std::string summary;  ///< one line, the man page's NAME
  ReferenceEntry main;  ///< usage, description, the program's own options and exit codes
  std::vector<ReferenceCommand> commands;                  ///< empty for acrl-studio
  std::vector<std::pair<std::string, std::string>> files;  ///< a path and what it holds
  std::vector<std::string> seeAlso;                        ///< other pages, "acrl-studio(1)"
};

/// acrl-cli: its commands() and their subcommands, in the usage's order.
ProgramReference cliReference();
/// acrl-studio: its options, from the list its parser is built from.
ProgramReference studioReference();
/// A subcommand as the reference lists it: --help first, the exit codes apart from the
/// description even where --help shows them within it (myo, report).
ReferenceEntry referenceEntry(const std::string& program, const std::string& name,
                              const std::string& usage, const std::string& description,
                              const std::vector<ReferenceOption>& options,
                              const std::string& exitCodes);

/// The value names whose values are files or folders, for the completion.
bool namesFile(const std::string& valueName);
bool namesFolder(const std::string& valueName);

}  // namespace acrl::cli
