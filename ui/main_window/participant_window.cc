#include "ui/main_window/participant_window.h"

#include <QCloseEvent>
#include <QGuiApplication>
#include <QScreen>
#include <QVBoxLayout>

namespace acrl {
namespace ui {

ParticipantWindow::ParticipantWindow(const ArmModel& model, QWidget* parent)
    : QWidget(parent, Qt::Window),
      m_armView(new ArmView(model, this)),
      m_pad(new FeedbackPad(this)) {
  setWindowTitle(tr("Robot"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(24, 24, 24, 24);
  layout->setSpacing(24);
  layout->addWidget(m_armView, 3);
  layout->addWidget(m_pad, 1);
  resize(1024, 768);
}

void ParticipantWindow::showOnBestScreen() {
  const QList<QScreen*> screens = QGuiApplication::screens();
  if (screens.size() > 1) {
    QScreen* second = screens.at(1);
    setGeometry(second->availableGeometry());
    showFullScreen();
  } else {
    show();
  }
  raise();
}

void ParticipantWindow::closeEvent(QCloseEvent* event) {
  emit closed();
  event->accept();
}

}  // namespace ui
}  // namespace acrl
