// acrl-cli: headless subcommands of the interactive-RL study tool.
#include <cstdio>
#include <string>
#include <vector>

#include "app/cli/arguments.h"
#include "app/cli/commands.h"

namespace {

void printUsage(std::FILE* out) {
  std::fprintf(out,
               "Usage: acrl-cli COMMAND [options]\n\n"
               "Commands:\n"
               "  batch   run conditions x seeds headless and summarise them\n"
               "  merge   combine the shard folders of one batch sweep\n"
               "  render  draw the arm view to a PNG, at given angles or a logged step\n"
               "  emg     turn an EMG recording into the control signal, one row per step\n"
               "  myo     scan for Myo armbands, or record EMG from one\n"
               "  report  figures, tables and tests of a study database or a batch folder\n"
               "  export  write a study database as CSV files for pandas and R\n"
               "  demo-study  a study database of simulated participants, to try the review\n\n"
               "'acrl-cli COMMAND --help' describes a command's options.\n");
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    printUsage(stderr);
    return acrl::cli::kExitUsage;
  }
  const std::string& command = args[0];
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  if (command == "batch") return acrl::cli::batchCommand(rest);
  if (command == "merge") return acrl::cli::mergeCommand(rest);
  if (command == "render") return acrl::cli::renderCommand(rest);
  if (command == "emg") return acrl::cli::emgCommand(rest);
  if (command == "myo") return acrl::cli::myoCommand(rest);
  if (command == "demo-study") return acrl::cli::demoStudyCommand(rest);
  if (command == "report") return acrl::cli::reportCommand(rest);
  if (command == "export") return acrl::cli::exportCommand(rest);
  if (command == "--help" || command == "-h" || command == "help") {
    printUsage(stdout);
    return acrl::cli::kExitOk;
  }
  if (command == "--version") {
    std::printf("acrl-cli %s\n", ACRL_VERSION);
    return acrl::cli::kExitOk;
  }
  std::fprintf(stderr, "acrl-cli: unknown command \"%s\"\n", command.c_str());
  printUsage(stderr);
  return acrl::cli::kExitUsage;
}
