#include "ui/i18n/translations.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QTranslator>

namespace acrl {
namespace ui {

bool installTranslations(const QString& language) {
  if (language != "fr" && language != "de") return language == "en";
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
