// The command-line reference (acrl-cli reference) is read from the definitions --help shows:
// every subcommand's --help is the text of its definition, the reference lists every option of
// each, and acrl-studio's options are those its parser is built from. The escapes that keep the
// man page and the Markdown literal are checked against hand-written text.
#include <sys/wait.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "app/cli/commands.h"
#include "app/cli/reference_man.h"
#include "app/cli/reference_markdown.h"
#include "app/cli/reference_model.h"
#include "app/cli/subcommand.h"
#include "core/io/text_file.h"
#include "tests/io/temp_dir.h"
#include "ui/application/studio_option_table.h"

namespace acrl {
namespace {

namespace fs = std::filesystem;

struct Output {
  int status = -1;
  std::string out;
};

Output run(const std::string& program, const std::string& args, const fs::path& dir) {
  const fs::path out = dir / "out.txt";
  const std::string command =
      "QT_QPA_PLATFORM=offscreen '" + program + "' " + args + " >'" + out.string() + "' 2>&1";
  const int status = std::system(command.c_str());
  return {status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1, readTextFile(out)};
}

// the part of `text` from `heading` to the next heading of its level or above
std::string section(const std::string& text, const std::string& heading) {
  const std::size_t start = text.find("\n" + heading + "\n");
  if (start == std::string::npos) return {};
  const std::size_t end = text.find("\n#", start + heading.size() + 2);
  return text.substr(start, end == std::string::npos ? std::string::npos : end - start);
}

TEST(CliReference, EveryCommandHasADefinitionForItselfOrEachVerb) {
  for (const cli::Command& c : cli::commands()) {
    const std::vector<cli::Subcommand> defs = c.subcommands();
    if (c.verbs.empty()) {
      ASSERT_EQ(defs.size(), 1u) << c.name;
      EXPECT_EQ(defs[0].name, c.name);
      continue;
    }
    ASSERT_EQ(defs.size(), c.verbs.size()) << c.name;
    for (std::size_t i = 0; i < defs.size(); ++i)
      EXPECT_EQ(defs[i].name, c.name + " " + c.verbs[i]);
  }
}

TEST(CliReference, TheHelpOfEverySubcommandIsTheTextOfItsDefinition) {
  const test::TempDir dir("cli-reference");
  int checked = 0;
  for (const cli::Command& c : cli::commands())
    for (const cli::Subcommand& s : c.subcommands()) {
      const Output r = run(ACRL_CLI_PATH, s.name + " --help", dir.path());
      EXPECT_EQ(r.status, 0) << s.name;
      EXPECT_EQ(r.out, cli::subcommandHelp(s)) << s.name;
      ++checked;
    }
  EXPECT_EQ(checked, 17);  // ten commands without verbs, reference one of them; 5 + 2 verbs
}

TEST(CliReference, TheMarkdownListsEveryOptionOfEverySubcommand) {
  const std::string md = cli::markdownReference({cli::cliReference(), cli::studioReference()});
  for (const cli::Command& c : cli::commands())
    for (const cli::Subcommand& s : c.subcommands()) {
      const std::string part = section(md, "### acrl-cli " + s.name);
      ASSERT_FALSE(part.empty()) << s.name;
      EXPECT_NE(part.find("```text\n" + s.usage.substr(0, s.usage.find('\n'))), std::string::npos)
          << s.name;
      for (const std::string& line : s.options) {
        const cli::OptionSpec o = cli::optionFromLine(line);
        const std::string cell =
            "| `--" + o.name + (o.valueName.empty() ? "" : " " + o.valueName) + "` |";
        std::string quoted = cell;  // a '|' of the value name is escaped in the table
        for (std::size_t at = quoted.find('|', 1); at + 1 < quoted.size();
             at = quoted.find('|', at + 2))
          quoted.insert(at, "\\");
        EXPECT_NE(part.find(quoted), std::string::npos) << s.name << ": " << quoted;
      }
    }
}

TEST(CliReference, TheOptionsTheReadmeMissedAreInTheReference) {
  const std::string md = cli::markdownReference({cli::cliReference(), cli::studioReference()});
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"### acrl-cli render", "| `--target RAD` |"},
      {"### acrl-cli render", "| `--width PX` |"},
      {"### acrl-cli render", "| `--height PX` |"},
      {"### acrl-cli report", "| `--study NAME` |"},
      {"### acrl-cli myo scan", "| `--verbose` |"},
      {"### acrl-cli myo record", "| `--scan-seconds N` |"},
      {"### acrl-cli demo-study", "| `--participants N` |"},
      {"## acrl-studio", "| `--screenshot file` |"},
      {"## acrl-studio", "| `-v, --version` |"},
  };
  for (const auto& [heading, row] : expected)
    EXPECT_NE(section(md, heading).find(row), std::string::npos) << heading << ": " << row;
}

TEST(CliReference, AcrlStudiosHelpShowsEveryOptionOfItsTable) {
  const std::string studio = ACRL_STUDIO_PATH;
  if (studio.empty()) GTEST_SKIP() << "acrl-studio is not built";
  const test::TempDir dir("cli-reference");
  const Output r = run(studio, "--language en --help", dir.path());
  ASSERT_EQ(r.status, 0) << r.out;
  const std::vector<ui::StudioOptionDefinition>& table = ui::studioOptionDefinitions();
  ASSERT_EQ(table.size(), 17u);  // Qt's three, and the fourteen of StudioOptions
  for (const ui::StudioOptionDefinition& d : table) {
    std::string left;
    for (const char* name : d.names)
      left += (left.empty() ? "" : ", ") + std::string(name[1] ? "--" : "-") + name;
    if (*d.valueName) left += std::string(" <") + d.valueName + ">";
    EXPECT_NE(r.out.find("\n  " + left + " "), std::string::npos) << left;
    const std::string help = d.help;  // its first words: --help wraps at 80 columns
    EXPECT_NE(r.out.find(help.substr(0, 30)), std::string::npos) << help;
  }
  EXPECT_NE(r.out.find(ui::studioDescription()), std::string::npos);
}

TEST(CliReference, RoffLinesAreLiteral) {
  EXPECT_EQ(cli::roffLine("--out DIR"), "\\-\\-out DIR");
  EXPECT_EQ(cli::roffLine(".DIR.partial-PID beside it"), "\\&.DIR.partial\\-PID beside it");
  EXPECT_EQ(cli::roffLine("'acrl-cli X --help' says"), "\\&'acrl\\-cli X \\-\\-help' says");
  EXPECT_EQ(cli::roffLine("a\\b"), "a\\eb");
  EXPECT_EQ(cli::roffLine("105 \xC2\xB5s"), "105 \\[u00B5]s");
  EXPECT_EQ(cli::roffLine("it's"), "it's");
}

TEST(CliReference, MarkdownTextIsLiteral) {
  EXPECT_EQ(cli::markdownText("run_notes *and* <b>"), "run\\_notes \\*and\\* \\<b\\>");
  EXPECT_EQ(cli::markdownText("a\n- not a list\n+ nor this\n# nor a heading"),
            "a\n\\- not a list\n\\+ nor this\n\\# nor a heading");
  EXPECT_EQ(cli::markdownText("12. not a list\n12 steps"), "12\\. not a list\n12 steps");
  EXPECT_EQ(cli::markdownText("--force: replace it"), "--force: replace it");
  EXPECT_EQ(cli::markdownText("runs `a_b\n--c_d` as_is"), "runs `a_b\n--c_d` as\\_is");
}

TEST(CliReference, ExitCodesWithinADescriptionAreSetApart) {
  const cli::ReferenceEntry e = cli::referenceEntry("acrl-cli", "myo scan", "acrl-cli myo scan",
                                                    "Scans.\n\nExit codes:\n  0  done\n", {}, "");
  EXPECT_EQ(e.description, "Scans.");
  EXPECT_EQ(e.exitCodes, "Exit codes:\n  0  done");
  const cli::ReferenceEntry apart =
      cli::referenceEntry("acrl-cli", "x", "x --y", "Does.", {}, "Exit codes:\n  0  done\n");
  EXPECT_EQ(apart.usage, "acrl-cli x --y");
  EXPECT_EQ(apart.exitCodes, "Exit codes:\n  0  done");
}

}  // namespace
}  // namespace acrl
