#include "ui/i18n/translations.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QTranslator>

namespace acrl {
namespace ui {

bool installTranslations(const QString& language) {
  if (language == "en") {
    // English needs no texts of its own, only its plural forms ("1 run", "2 runs")
    auto* plurals = new QTranslator(QCoreApplication::instance());
    if (plurals->load(":/i18n/acrl_en.qm"))
      QCoreApplication::installTranslator(plurals);
    else
      delete plurals;
    return true;
  }
  if (language != "fr" && language != "de") return false;
  auto* app = new QTranslator(QCoreApplication::instance());
  if (!app->load(":/i18n/acrl_" + language + ".qm")) {
    delete app;
    return false;
  }
  QCoreApplication::installTranslator(app);
  auto* qt = new QTranslator(QCoreApplication::instance());
  if (qt->load("qtbase_" + language, QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
    QCoreApplication::installTranslator(qt);
  else
    delete qt;
  return true;
}

}  // namespace ui
}  // namespace acrl
