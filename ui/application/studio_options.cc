#include "ui/application/studio_options.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QLocale>
#include <cstring>

#include "core/study/conditions.h"
#include "ui/preferences/studio_settings.h"

namespace acrl {
namespace ui {
namespace {

/// The options of acrl-studio, described in the current language.
struct OptionSet {
  QCommandLineOption review{
      "review",
      QCoreApplication::translate("StudioOptions",
                                  "Open this study database in the review window only."),
      "path"};
  QCommandLineOption database{
      "database", QCoreApplication::translate("StudioOptions", "Study database file."), "path"};
  QCommandLineOption consent{
      "consent",
      QCoreApplication::translate("StudioOptions",
                                  "Consent records file (kept apart from the study database)."),
      "path"};
  QCommandLineOption condition{
      "condition",
      QCoreApplication::translate("StudioOptions",
                                  "Condition to preselect: C, CF, F, simCF, simC."),
      "code"};
  QCommandLineOption emg{
      "emg",
      QCoreApplication::translate("StudioOptions", "EMG source: simulated, myo or file:PATH."),
      "source"};
  QCommandLineOption language{
      "language", QCoreApplication::translate("StudioOptions", "Language: en, fr or de."), "code"};
  QCommandLineOption seed{
      "seed", QCoreApplication::translate("StudioOptions", "Seed of the first session."), "n"};
  QCommandLineOption params{
      "params",
      QCoreApplication::translate("StudioOptions", "Parameters file (key=value or JSON)."), "file"};
  QCommandLineOption set{
      "set",
      QCoreApplication::translate(
          "StudioOptions", "Override a parameter for this start, e.g. steps=300 (repeatable)."),
      "key=value"};
  QCommandLineOption participant{
      "participant-window",
      QCoreApplication::translate("StudioOptions", "Open the participant's window.")};
  QCommandLineOption autostart{
      "autostart",
      QCoreApplication::translate("StudioOptions", "Start the preselected session at once.")};
  QCommandLineOption quitAfter{
      "quit-after",
      QCoreApplication::translate("StudioOptions", "Quit this many seconds after starting."),
      "seconds"};
  QCommandLineOption screenshot{
      "screenshot",
      QCoreApplication::translate("StudioOptions",
                                  "Save the main window to this PNG before quitting."),
      "file"};
  QCommandLineOption timing{
      "print-timing",
      QCoreApplication::translate("StudioOptions", "Print the step-timing summary when quitting.")};

  void addTo(QCommandLineParser& parser) const {
    parser.addOptions({review, database, consent, condition, emg, language, seed, params, set,
                       participant, autostart, quitAfter, screenshot, timing});
  }
};

// The stores: the command line's paths, else the settings', else the per-user data folder.
QString checkStores(const QCommandLineParser& parser, const OptionSet& set, StudioOptions& o) {
  const StudioSettings settings;
  o.databasePath =
      parser.isSet(set.database) ? parser.value(set.database) : settings.databasePathOrDefault();
  o.consentPath =
      parser.isSet(set.consent) ? parser.value(set.consent) : settings.consentPathOrDefault();
  if (QFileInfo(o.consentPath).absoluteFilePath() == QFileInfo(o.databasePath).absoluteFilePath())
    return QCoreApplication::translate(
               "StudioOptions",
               "The consent records need a file of their own, not the study database (%1). "
               "Give --consent another file, or choose another one in Preferences.")
        .arg(o.databasePath);
  return {};
}

// The values that must be one of a few, or a number.
QString checkValues(const QCommandLineParser& parser, const OptionSet& set, StudioOptions& o) {
  if (parser.isSet(set.condition)) {
    o.conditionCode = parser.value(set.condition);
    if (!findCondition(o.conditionCode.toStdString()))
      return QCoreApplication::translate("StudioOptions",
                                         "unknown condition \"%1\" (use one of %2)")
          .arg(o.conditionCode, QString::fromStdString(conditionCodeList()));
  }
  if (parser.isSet(set.emg)) {
    o.emgSource = parser.value(set.emg);
    if (o.emgSource != "simulated" && o.emgSource != "myo" && !o.emgSource.startsWith("file:"))
      return QCoreApplication::translate(
                 "StudioOptions", "unknown EMG source \"%1\" (use simulated, myo or file:PATH)")
          .arg(o.emgSource);
  }
  if (parser.isSet(set.language)) {
    o.language = parser.value(set.language);
    if (o.language != "en" && o.language != "fr" && o.language != "de")
      return QCoreApplication::translate("StudioOptions",
                                         "unknown language \"%1\" (use en, fr or de)")
          .arg(o.language);
  }
  for (const QString& kv : parser.values(set.set))
    if (!kv.contains('='))
      return QCoreApplication::translate("StudioOptions", "--set wants KEY=VALUE, not \"%1\"")
          .arg(kv);
  bool ok = true;
  if (parser.isSet(set.seed)) o.seed = parser.value(set.seed).toULongLong(&ok);
  if (!ok)
    return QCoreApplication::translate("StudioOptions", "--seed wants a whole number, not \"%1\"")
        .arg(parser.value(set.seed));
  if (parser.isSet(set.quitAfter)) o.quitAfterS = parser.value(set.quitAfter).toDouble(&ok);
  if (!ok || o.quitAfterS < 0 || (parser.isSet(set.quitAfter) && o.quitAfterS == 0))
    return QCoreApplication::translate("StudioOptions",
                                       "--quit-after wants a positive number of seconds");
  return {};
}

}  // namespace

StudioCommandLine parseStudioCommandLine(const QStringList& arguments) {
  StudioCommandLine out;
  QCommandLineParser parser;
  parser.setApplicationDescription(QCoreApplication::translate(
      "StudioOptions",
      "Interactive actor-critic RL user studies: a learning robot arm, live plots, and the "
      "participant's EMG control and REWARD/PUNISH feedback."));
  const QCommandLineOption help = parser.addHelpOption();
  const QCommandLineOption version = parser.addVersionOption();
  const OptionSet set;
  set.addTo(parser);
  if (!parser.parse(arguments)) {
    out.error = parser.errorText();
    return out;
  }
  // the language, even with --help: the help is printed in it
  if (parser.isSet(set.language)) out.options.language = parser.value(set.language);
  if (parser.isSet(help) || parser.isSet("help-all")) {
    out.text = parser.helpText() + '\n' +
               QCoreApplication::translate(
                   "StudioOptions",
                   "Exit status: 0 done; 1 the application could not start (a database it may not "
                   "use, say); 2 a usage error; 3 steps of a run could not be saved and were "
                   "lost (--quit-after on a full disk), as the message on stderr says.\n");
    return out;
  }
  if (parser.isSet(version)) {
    out.text =
        QCoreApplication::applicationName() + ' ' + QCoreApplication::applicationVersion() + '\n';
    return out;
  }
  StudioOptions& o = out.options;
  out.error = checkValues(parser, set, o);
  if (out.error.isEmpty()) out.error = checkStores(parser, set, o);
  o.paramsFile = parser.value(set.params);
  o.parameterSets = parser.values(set.set);
  o.participantWindow = parser.isSet(set.participant);
  o.autostart = parser.isSet(set.autostart);
  o.screenshotPath = parser.value(set.screenshot);
  o.printTiming = parser.isSet(set.timing);
  o.reviewPath = parser.value(set.review);
  return out;
}

bool asksForTextOnly(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    for (const char* flag : {"-h", "-?", "--help", "--help-all", "-v", "--version"})
      if (std::strcmp(argv[i], flag) == 0) return true;
  return false;
}

QString chosenLanguage(const StudioOptions& options) {
  if (!options.language.isEmpty()) return options.language;
  const QString saved = StudioSettings().language();
  if (!saved.isEmpty()) return saved;
  return QLocale::system().name().left(2);
}

}  // namespace ui
}  // namespace acrl
