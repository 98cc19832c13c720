// acrl-cli: headless subcommands of the interactive-RL study tool.
#include <cstdio>
#include <string>
#include <vector>

#include "app/cli/arguments.h"
#include "app/cli/commands.h"

namespace {

void printUsage(std::FILE* out) {
  std::fprintf(out, "Usage: acrl-cli COMMAND [options]\n\nCommands:\n");
  for (const acrl::cli::Command& c : acrl::cli::commands())
    std::fprintf(out, "  %-6s  %s\n", c.name.c_str(), c.summary.c_str());
  std::fprintf(out, "\n'acrl-cli COMMAND --help' describes a command's options.\n");
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    printUsage(stderr);
    return acrl::cli::kExitUsage;
  }
  const std::string& command = args[0];
  for (const acrl::cli::Command& c : acrl::cli::commands())
    if (c.name == command) return c.run({args.begin() + 1, args.end()});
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
