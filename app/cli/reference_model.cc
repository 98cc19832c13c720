#include "app/cli/reference_model.h"

#include "app/cli/commands.h"
#include "app/cli/subcommand.h"
#include "ui/application/studio_option_table.h"

namespace acrl::cli {
namespace {

ReferenceOption fromSpec(const OptionSpec& o) {
  return {{"--" + o.name}, o.valueName, o.help + (o.repeatable ? " (repeatable)" : "")};
}

ReferenceEntry fromSubcommand(const Subcommand& s) {
  std::vector<ReferenceOption> options;
  const ArgumentParser parser = subcommandParser(s);
  for (const OptionSpec& o : parser.options()) options.push_back(fromSpec(o));
  ReferenceEntry e =
      referenceEntry("acrl-cli", s.name, s.usage, s.description, options, s.exitCodes);
  e.positional = s.positional;
  return e;
}

std::string withoutTrailingNewlines(std::string text) {
  while (!text.empty() && text.back() == '\n') text.pop_back();
  return text;
}

// acrl-cli's own: main.cpp's usage, --help and --version
ReferenceEntry cliMain() {
  ReferenceEntry e;
  e.usage = "acrl-cli COMMAND [options]";
  e.description =
      "The headless commands of the interactive-RL study tool: batches and sweeps of simulated\n"
      "runs, the EMG pipeline and the Myo armband, the report, export and power analysis of a\n"
      "study, and this reference. 'acrl-cli COMMAND --help' describes a command's options.";
  e.options = {{{"-h", "--help"}, "", "list the commands and exit (also: acrl-cli help)"},
               {{"--version"}, "", "show the version and exit"}};
  e.exitCodes =
      "Exit codes shared by every command (each command lists its own):\n"
      "  0  done\n"
      "  1  a file could not be read or written\n"
      "  2  usage error, or a refusal the user can fix (an output folder in use, an\n"
      "     input file that cannot be read); an unknown command";
  return e;
}

}  // namespace

ReferenceEntry referenceEntry(const std::string& program, const std::string& name,
                              const std::string& usage, const std::string& description,
                              const std::vector<ReferenceOption>& options,
                              const std::string& exitCodes) {
  ReferenceEntry e;
  e.name = name;
  e.usage = usage.rfind(program, 0) == 0 ? usage : program + " " + usage;
  e.description = withoutTrailingNewlines(description);
  e.exitCodes = withoutTrailingNewlines(exitCodes);
  e.options = options;
  const std::size_t within = e.description.find("\n\nExit codes:");
  if (e.exitCodes.empty() && within != std::string::npos) {
    e.exitCodes = e.description.substr(within + 2);
    e.description.resize(within);
  } else if (e.exitCodes.empty() && e.description.rfind("Exit codes:", 0) == 0) {
    std::swap(e.exitCodes, e.description);
  }
  return e;
}

ProgramReference cliReference() {
  ProgramReference p;
  p.program = "acrl-cli";
  p.summary = "headless runs, sweeps, reports and recordings of the interactive-RL study tool";
  p.main = cliMain();
  for (const Command& c : commands()) {
    ReferenceCommand rc{c.name, c.summary, c.verbs, {}};
    for (const Subcommand& s : c.subcommands()) rc.entries.push_back(fromSubcommand(s));
    p.commands.push_back(std::move(rc));
  }
  p.files = {{"DIR/.acrl-manifest", "the files a command wrote into its output folder DIR"},
             {".DIR.partial-PID",
              "an output folder being written, swapped in for DIR once "
              "complete"}};
  p.seeAlso = {"acrl-studio(1)"};
  return p;
}

ProgramReference studioReference() {
  ProgramReference p;
  p.program = "acrl-studio";
  p.summary = "the interactive actor-critic RL user-study application";
  p.main.usage = "acrl-studio [options]";
  p.main.description = ui::studioDescription();
  for (const ui::StudioOptionDefinition& d : ui::studioOptionDefinitions()) {
    ReferenceOption o;
    for (const char* name : d.names)
      o.names.push_back((std::string(name).size() == 1 ? "-" : "--") + std::string(name));
    o.valueName = d.valueName;
    o.help = d.help;
    p.main.options.push_back(o);
  }
  p.main.exitCodes = withoutTrailingNewlines(ui::studioExitStatus());
  p.files = {{"~/.local/share/acrl/acrl-studio/study.sqlite",
              "the study database, unless --database or Preferences name another"},
             {"~/.local/share/acrl/acrl-studio/consent.sqlite",
              "the consent records, kept apart from the study database (--consent)"},
             {"~/.config/acrl/acrl-studio.conf", "the settings of Preferences"}};
  p.seeAlso = {"acrl-cli(1)"};
  return p;
}

bool namesFile(const std::string& valueName) {
  for (const char* word : {"FILE", "file", "path", "PATH", "CSV"})
    if (valueName.find(word) != std::string::npos && valueName.rfind("file:", 0) != 0) return true;
  return false;
}

bool namesFolder(const std::string& valueName) {
  for (const char* word : {"DIR", "FOLDER", "OUT"})
    if (valueName.find(word) != std::string::npos) return true;
  return false;
}

}  // namespace acrl::cli
