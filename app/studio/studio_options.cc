#include "app/studio/studio_options.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QLocale>
#include <QSettings>
#include <QStandardPaths>

#include "core/study/conditions.h"

namespace acrl::studio {

std::optional<StudioOptions> parseStudioOptions(const QStringList& arguments, QString* error) {
  QCommandLineParser parser;
  parser.setApplicationDescription(QCoreApplication::translate(
      "StudioOptions",
      "Interactive actor-critic RL user studies: a learning robot arm, live plots, and the "
      "participant's EMG control and REWARD/PUNISH feedback."));
  parser.addHelpOption();
  parser.addVersionOption();
  const QCommandLineOption database(
      "database", QCoreApplication::translate("StudioOptions", "Study database file."), "path");
  const QCommandLineOption consent(
      "consent",
      QCoreApplication::translate("StudioOptions",
                                  "Consent records file (kept apart from the study database)."),
      "path");
  const QCommandLineOption condition(
      "condition",
      QCoreApplication::translate("StudioOptions",
                                  "Condition to preselect: C, CF, F, simCF, simC."),
      "code");
  const QCommandLineOption emg(
      "emg",
      QCoreApplication::translate("StudioOptions", "EMG source: simulated, myo or file:PATH."),
      "source");
  const QCommandLineOption language(
      "language", QCoreApplication::translate("StudioOptions", "Language: en, fr or de."), "code");
  const QCommandLineOption seed(
      "seed", QCoreApplication::translate("StudioOptions", "Seed of the first session."), "n");
  const QCommandLineOption params(
      "params",
      QCoreApplication::translate("StudioOptions", "Parameters file (key=value or JSON)."), "file");
  const QCommandLineOption participant(
      "participant-window",
      QCoreApplication::translate("StudioOptions", "Open the participant's window."));
  const QCommandLineOption autostart(
      "autostart",
      QCoreApplication::translate("StudioOptions", "Start the preselected session at once."));
  const QCommandLineOption quitAfter(
      "quit-after",
      QCoreApplication::translate("StudioOptions", "Quit this many seconds after starting."),
      "seconds");
  const QCommandLineOption screenshot(
      "screenshot",
      QCoreApplication::translate("StudioOptions",
                                  "Save the main window to this PNG before quitting."),
      "file");
  const QCommandLineOption timing(
      "print-timing",
      QCoreApplication::translate("StudioOptions", "Print the step-timing summary when quitting."));
  const QCommandLineOption review(
      "review",
      QCoreApplication::translate("StudioOptions",
                                  "Open this study database in the review window."),
      "path");
  parser.addOptions({review, database, consent, condition, emg, language, seed, params, participant,
                     autostart, quitAfter, screenshot, timing});
  parser.process(arguments);  // --help and --version print and exit; unknown options too

  StudioOptions o;
  QSettings settings;
  const QString dataDir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
  o.databasePath =
      parser.isSet(database)
          ? parser.value(database)
          : settings.value("storage/database", QDir(dataDir).filePath("study.sqlite")).toString();
  o.consentPath =
      parser.isSet(consent)
          ? parser.value(consent)
          : settings.value("storage/consent", QDir(dataDir).filePath("consent.sqlite")).toString();
  if (QFileInfo(o.consentPath).absoluteFilePath() == QFileInfo(o.databasePath).absoluteFilePath()) {
    *error = QCoreApplication::translate(
        "StudioOptions", "the consent records need a file of their own, not the study database");
    return std::nullopt;
  }
  if (parser.isSet(condition)) {
    o.conditionCode = parser.value(condition);
    if (!findCondition(o.conditionCode.toStdString())) {
      *error =
          QCoreApplication::translate("StudioOptions", "unknown condition \"%1\" (use one of %2)")
              .arg(o.conditionCode, QString::fromStdString(conditionCodeList()));
      return std::nullopt;
    }
  }
  if (parser.isSet(emg)) {
    o.emgSource = parser.value(emg);
    if (o.emgSource != "simulated" && o.emgSource != "myo" && !o.emgSource.startsWith("file:")) {
      *error = QCoreApplication::translate(
                   "StudioOptions", "unknown EMG source \"%1\" (use simulated, myo or file:PATH)")
                   .arg(o.emgSource);
      return std::nullopt;
    }
  }
  if (parser.isSet(language)) {
    o.language = parser.value(language);
    if (o.language != "en" && o.language != "fr" && o.language != "de") {
      *error =
          QCoreApplication::translate("StudioOptions", "unknown language \"%1\" (use en, fr or de)")
              .arg(o.language);
      return std::nullopt;
    }
  }
  if (parser.isSet(seed)) {
    bool ok = false;
    o.seed = parser.value(seed).toULongLong(&ok);
    if (!ok) {
      *error =
          QCoreApplication::translate("StudioOptions", "--seed wants a whole number, not \"%1\"")
              .arg(parser.value(seed));
      return std::nullopt;
    }
  }
  if (parser.isSet(quitAfter)) {
    bool ok = false;
    o.quitAfterS = parser.value(quitAfter).toDouble(&ok);
    if (!ok || o.quitAfterS <= 0) {
      *error = QCoreApplication::translate("StudioOptions",
                                           "--quit-after wants a positive number of seconds");
      return std::nullopt;
    }
  }
  o.paramsFile = parser.value(params);
  o.participantWindow = parser.isSet(participant);
  o.autostart = parser.isSet(autostart);
  o.screenshotPath = parser.value(screenshot);
  o.printTiming = parser.isSet(timing);
  o.reviewPath = parser.value(review);
  return o;
}

QString chosenLanguage(const StudioOptions& options) {
  if (!options.language.isEmpty()) return options.language;
  const QString saved = QSettings().value("ui/language").toString();
  if (!saved.isEmpty()) return saved;
  return QLocale::system().name().left(2);
}

}  // namespace acrl::studio
