#pragma once

#include <QByteArray>
#include <QtGlobal>
#include <memory>

namespace acrl::cli {

/// The argc/argv a subcommand's Qt application object is made with ("acrl-cli"); Qt keeps
/// references to both, so they live as long as the program.
int& qtArgc();
char** qtArgv();

/// The Qt application object a subcommand needs (QCoreApplication for an event loop,
/// QGuiApplication for text, QApplication for widgets such as QCustomPlot). With `offscreen`
/// it runs on the offscreen platform, so no display is needed, unless QT_QPA_PLATFORM says
/// otherwise.
template <typename Application>
std::unique_ptr<Application> makeQtApplication(bool offscreen) {
  if (offscreen && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
    qputenv("QT_QPA_PLATFORM", "offscreen");
  return std::make_unique<Application>(qtArgc(), qtArgv());
}

}  // namespace acrl::cli
