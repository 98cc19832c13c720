#pragma once

#include <QString>
#include <QStringList>
#include <optional>

namespace acrl::studio {

/// The study application's command line, merged with its settings (QSettings). The command
/// line wins over the settings.
struct StudioOptions {
  QString databasePath;  ///< the study database (default: the per-user data folder)
  QString consentPath;   ///< the consent records, a file apart from the study database
  QString conditionCode = "simCF";
  QString emgSource = "simulated";  ///< simulated | myo | file:PATH
  QString language;                 ///< en, fr, de; empty: the system's
  quint64 seed = 1;
  QString paramsFile;  ///< a parameters file (key=value or JSON), as acrl-cli batch --params
  bool participantWindow = false;
  bool autostart = false;
  double quitAfterS = 0.0;   ///< > 0: quit that long after start (for timing runs and screenshots)
  QString screenshotPath;    ///< with quitAfterS: save the main window there before quitting
  bool printTiming = false;  ///< print the step-timing summary when quitting
  QString reviewPath;        ///< open this study database in the review window at start
};

/// Parses the command line (QCommandLineParser: --help and --version exit here). Returns
/// nullopt with `error` set for a bad value.
std::optional<StudioOptions> parseStudioOptions(const QStringList& arguments, QString* error);

/// The language to start in: the option, else the settings, else the system's.
QString chosenLanguage(const StudioOptions& options);

}  // namespace acrl::studio
