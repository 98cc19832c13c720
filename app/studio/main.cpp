// acrl-studio: the interactive-RL user-study application.
#include <QApplication>
#include <cstdio>

#include "ui/application/studio_application.h"
#include "ui/application/studio_options.h"

namespace {

QStringList argumentList(int argc, char** argv) {
  QStringList list;
  for (int i = 0; i < argc; ++i) list << QString::fromLocal8Bit(argv[i]);
  return list;
}

}  // namespace

int main(int argc, char** argv) {
  QCoreApplication::setOrganizationName("acrl");
  QCoreApplication::setApplicationName("acrl-studio");
  QCoreApplication::setApplicationVersion(ACRL_VERSION);
  if (acrl::ui::asksForTextOnly(argc, argv)) {  // --help and --version need no display
    QCoreApplication app(argc, argv);
    return acrl::ui::printCommandLineText(argumentList(argc, argv));
  }
  QApplication app(argc, argv);
  QApplication::setApplicationDisplayName("ACRL Studio");
  // the installed desktop entry (packaging/): its name and icon stand for the window
  QGuiApplication::setDesktopFileName("io.github.acrl_studio");
  const acrl::ui::StudioCommandLine line = acrl::ui::readCommandLine(app.arguments());
  if (!line.error.isEmpty()) return acrl::ui::refuseCommandLine(line.error);
  acrl::ui::StudioApplication studio(line.options);
  return studio.exec();
}
