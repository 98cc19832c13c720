// Every acrl-cli subcommand reads its command line through one helper (app/cli/subcommand.h):
// --help, and a usage error, look alike for each, with the exit codes of README.md, "exit codes".
// The commands come from the list acrl-cli dispatches on, so a new one is checked too.
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/cli/commands.h"
#include "app/cli/subcommand.h"
#include "core/io/text_file.h"
#include "tests/io/temp_dir.h"

namespace acrl {
namespace {

namespace fs = std::filesystem;

struct CliResult {
  int status = -1;
  std::string out, err;
};

CliResult cli(const std::string& args, const fs::path& dir) {
  const fs::path out = dir / "out.txt", err = dir / "err.txt";
  const std::string command = "'" + std::string(ACRL_CLI_PATH) + "' " + args + " >'" +
                              out.string() + "' 2>'" + err.string() + "'";
  const int status = std::system(command.c_str());
  return {status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1, readTextFile(out),
          readTextFile(err)};
}

// "batch", ..., "myo scan", "myo record": every command line that ends in a subcommand
std::vector<std::string> subcommandNames() {
  std::vector<std::string> names;
  for (const cli::Command& c : cli::commands()) {
    if (c.verbs.empty()) names.push_back(c.name);
    for (const std::string& verb : c.verbs) names.push_back(c.name + " " + verb);
  }
  return names;
}

TEST(CliSubcommands, EveryCommandIsInTheUsage) {
  const test::TempDir dir("cli-subcommands");
  const CliResult usage = cli("--help", dir.path());
  ASSERT_EQ(usage.status, 0);
  ASSERT_GE(cli::commands().size(), 8u);
  for (const cli::Command& c : cli::commands())
    EXPECT_NE(usage.out.find("\n  " + c.name + "  "), std::string::npos) << c.name;
}

TEST(CliSubcommands, HelpOfEveryCommandIsOnStdoutWithExit0) {
  const test::TempDir dir("cli-subcommands");
  for (const std::string& name : subcommandNames()) {
    const CliResult r = cli(name + " --help", dir.path());
    EXPECT_EQ(r.status, 0) << name;
    EXPECT_EQ(r.out.rfind("Usage: acrl-cli " + name + " ", 0), 0u) << name << ":\n" << r.out;
    EXPECT_NE(r.out.find("\nOptions:\n  --help                    show this help and exit\n"),
              std::string::npos)
        << name << ":\n"
        << r.out;
    EXPECT_EQ(r.err, "") << name;
  }
}

TEST(CliSubcommands, AUsageErrorOfEveryCommandSaysTheSameWithExit2) {
  const test::TempDir dir("cli-subcommands");
  const std::vector<std::pair<std::string, std::string>> errors = {
      {"--no-such-option", "unknown option --no-such-option"},
      {"--help=yes", "--help takes no value"},
  };
  for (const std::string& name : subcommandNames()) {
    for (const auto& [args, message] : errors) {
      const CliResult r = cli(name + " " + args, dir.path());
      EXPECT_EQ(r.status, 2) << name << " " << args;
      EXPECT_EQ(r.err,
                "acrl-cli " + name + ": " + message + "\nTry 'acrl-cli " + name + " --help'.\n")
          << name << " " << args;
      EXPECT_EQ(r.out, "") << name << " " << args;
    }
  }
}

TEST(CliSubcommands, AnOptionLineReadsAsItsHelpShowsIt) {
  const cli::OptionSpec valued = cli::optionFromLine("--out DIR: output folder: a new one");
  EXPECT_EQ(valued.name, "out");
  EXPECT_EQ(valued.valueName, "DIR");
  EXPECT_EQ(valued.help, "output folder: a new one");
  EXPECT_FALSE(valued.repeatable);
  const cli::OptionSpec flag = cli::optionFromLine("--force: replace it");
  EXPECT_EQ(flag.name, "force");
  EXPECT_EQ(flag.valueName, "");
  const cli::OptionSpec repeated = cli::optionFromLine("--set KEY=VALUE: a parameter (repeatable)");
  EXPECT_EQ(repeated.help, "a parameter");
  EXPECT_TRUE(repeated.repeatable);
  EXPECT_THROW(cli::optionFromLine("out DIR: no dashes"), std::logic_error);
  EXPECT_THROW(cli::optionFromLine("--out DIR no colon"), std::logic_error);
}

}  // namespace
}  // namespace acrl
