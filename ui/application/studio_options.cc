#include "ui/application/studio_options.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QLocale>
#include <cstring>
#include <stdexcept>
#include <string>

#include "core/study/conditions.h"
#include "ui/application/studio_option_table.h"
#include "ui/preferences/studio_settings.h"

namespace acrl {
namespace ui {
namespace {

/// One of studioOptionDefinitions() as the parser takes it, described in the current language.
QCommandLineOption qtOption(const StudioOptionDefinition& d) {
  QStringList names;
  for (const char* name : d.names) names << QString::fromLatin1(name);
  return QCommandLineOption(names, QCoreApplication::translate("StudioOptions", d.help),
                            QString::fromLatin1(d.valueName));
}

/// The application's option called `name` (its word, without dashes).
QCommandLineOption studioOption(const char* name) {
  for (const StudioOptionDefinition& d : studioOptionDefinitions())
    if (d.kind == StudioOptionKind::kOption && std::strcmp(d.names.back(), name) == 0)
      return qtOption(d);
  throw std::logic_error(std::string("acrl-studio has no option --") + name);
}

/// The options that need reading after the parse, from studioOptionDefinitions().
struct OptionSet {
  QCommandLineOption review = studioOption("review");
  QCommandLineOption database = studioOption("database");
  QCommandLineOption consent = studioOption("consent");
  QCommandLineOption condition = studioOption("condition");
  QCommandLineOption emg = studioOption("emg");
  QCommandLineOption language = studioOption("language");
  QCommandLineOption seed = studioOption("seed");
  QCommandLineOption params = studioOption("params");
  QCommandLineOption set = studioOption("set");
  QCommandLineOption participant = studioOption("participant-window");
  QCommandLineOption autostart = studioOption("autostart");
  QCommandLineOption quitAfter = studioOption("quit-after");
  QCommandLineOption screenshot = studioOption("screenshot");
  QCommandLineOption timing = studioOption("print-timing");
};

/// Every option of studioOptionDefinitions(), in its order.
void addStudioOptions(QCommandLineParser& parser) {
  for (const StudioOptionDefinition& d : studioOptionDefinitions()) {
    if (d.kind == StudioOptionKind::kHelp) parser.addHelpOption();  // with --help-all
    if (d.kind == StudioOptionKind::kVersion) parser.addVersionOption();
    if (d.kind == StudioOptionKind::kOption) parser.addOption(qtOption(d));
  }
}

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
  parser.setApplicationDescription(
      QCoreApplication::translate("StudioOptions", studioDescription()));
  addStudioOptions(parser);
  const OptionSet set;
  if (!parser.parse(arguments)) {
    out.error = parser.errorText();
    return out;
  }
  // the language, even with --help: the help is printed in it
  if (parser.isSet(set.language)) out.options.language = parser.value(set.language);
  if (parser.isSet("help") || parser.isSet("help-all")) {
    out.text =
        parser.helpText() + '\n' + QCoreApplication::translate("StudioOptions", studioExitStatus());
    return out;
  }
  if (parser.isSet("version")) {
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
  // the system's when it is one of ours; English otherwise (a C locale or another language),
  // so that its plural forms are loaded too
  const QString system = QLocale::system().name().left(2);
  return system == QLatin1String("fr") || system == QLatin1String("de") ? system
                                                                        : QStringLiteral("en");
}

}  // namespace ui
}  // namespace acrl
