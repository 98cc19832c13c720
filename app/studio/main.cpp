// acrl-studio: the interactive-RL user-study application.
#include <QApplication>
#include <cstdio>

#include "app/studio/studio.h"
#include "ui/i18n/translations.h"

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setOrganizationName("acrl");
  QApplication::setApplicationName("acrl-studio");
  QApplication::setApplicationDisplayName("ACRL Studio");
  QApplication::setApplicationVersion(ACRL_VERSION);

  QString error;
  const auto options = acrl::studio::parseStudioOptions(QApplication::arguments(), &error);
  if (!options) {
    std::fprintf(stderr, "acrl-studio: %s\n", qPrintable(error));
    return 2;
  }
  const QString language = acrl::studio::chosenLanguage(*options);
  if (!acrl::ui::installTranslations(language) && !options->language.isEmpty())
    std::fprintf(stderr, "acrl-studio: no translation for \"%s\"; using English\n",
                 qPrintable(language));
  return acrl::studio::runStudio(*options);
}
