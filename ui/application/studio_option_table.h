#pragma once

// acrl-studio's command-line options, each defined once: the parser (studio_options.cc) is built
// from this list, and so is the command-line reference (acrl-cli reference: docs/cli.md and the
// acrl-studio man page), so that --help and the reference cannot disagree.

#include <vector>

namespace acrl {
namespace ui {

/// How the parser adds an option: one of Qt's own, or one of the application's.
enum class StudioOptionKind {
  kHelp,     ///< QCommandLineParser::addHelpOption(): -h, --help (and --help-all, next)
  kHelpAll,  ///< added with kHelp; listed for the reference
  kVersion,  ///< QCommandLineParser::addVersionOption(): -v, --version
  kOption,   ///< the application's own
};

/// One option of acrl-studio. The texts are English, marked for translation in the
/// "StudioOptions" context; the parser shows them translated. Qt's own options carry Qt's text.
struct StudioOptionDefinition {
  StudioOptionKind kind;
  std::vector<const char*> names;  ///< one letter is "-h", a word is "--help"; the word last
  const char* valueName;           ///< empty for a flag
  const char* help;
};

/// Every option, in the order --help lists them.
const std::vector<StudioOptionDefinition>& studioOptionDefinitions();
/// What acrl-studio is, as --help says it first (untranslated).
const char* studioDescription();
/// What its exit codes mean, as --help says it last (untranslated).
const char* studioExitStatus();

}  // namespace ui
}  // namespace acrl
