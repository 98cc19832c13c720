#pragma once

#include <QString>
#include <QStringList>

namespace acrl {
namespace ui {

/// The study application's command line, merged with its settings. The command line wins over
/// the settings for this start only: nothing given here is ever written back as a default.
struct StudioOptions {
  QString databasePath;  ///< the study database (default: the per-user data folder)
  QString consentPath;   ///< the consent records, a file apart from the study database
  QString conditionCode = "simCF";
  QString emgSource = "simulated";  ///< simulated | myo | file:PATH
  QString language;                 ///< en, fr, de; empty: the system's
  quint64 seed = 1;
  QString paramsFile;         ///< a parameters file (key=value or JSON), as acrl-cli batch --params
  QStringList parameterSets;  ///< --set KEY=VALUE, applied after the file, in order
  bool participantWindow = false;
  bool autostart = false;
  double quitAfterS = 0.0;   ///< > 0: quit that long after start (for timing runs and screenshots)
  QString screenshotPath;    ///< with quitAfterS: save the main window there before quitting
  bool printTiming = false;  ///< print the step-timing summary when quitting
  /// Review this study database, read-only: only the review window opens, and no study
  /// database or consent store is opened or created.
  QString reviewPath;
};

/// What the command line asks for.
struct StudioCommandLine {
  StudioOptions options;
  QString text;   ///< --help or --version: print this and exit 0, opening no window
  QString error;  ///< a bad value: say this and exit 2
};

/// Parses `arguments` (argv[0] first) without needing a display, and merges in the settings
/// for what the command line leaves out.
StudioCommandLine parseStudioCommandLine(const QStringList& arguments);

/// True when `argv` asks only for text (--help, --help-all, -h, -?, --version, -v): then no
/// QApplication, and so no display, is needed.
bool asksForTextOnly(int argc, char** argv);

/// The language to start in: the option, else the settings, else the system's when it is
/// en, fr or de, else en.
QString chosenLanguage(const StudioOptions& options);

}  // namespace ui
}  // namespace acrl
