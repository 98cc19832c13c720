#include "ui/main_window/participant_window.h"

#include <QCloseEvent>
#include <QGuiApplication>
#include <QLabel>
#include <QScreen>
#include <QStackedWidget>
#include <QVBoxLayout>

namespace acrl {
namespace ui {

ParticipantWindow::ParticipantWindow(const ArmModel& model, QWidget* parent)
    : QWidget(parent, Qt::Window),
      m_armView(new ArmView(model, this)),
      m_pad(new FeedbackPad(this)),
      m_pages(new QStackedWidget(this)),
      m_title(new QLabel(this)),
      m_text(new QLabel(this)) {
  setWindowTitle(tr("Robot"));
  auto* robot = new QWidget(this);
  auto* layout = new QVBoxLayout(robot);
  layout->setContentsMargins(24, 24, 24, 24);
  layout->setSpacing(24);
  layout->addWidget(m_armView, 3);
  layout->addWidget(m_pad, 1);

  auto* message = new QWidget(this);
  auto* messageLayout = new QVBoxLayout(message);
  messageLayout->setContentsMargins(80, 60, 80, 60);
  m_title->setStyleSheet("font-size: 32pt; font-weight: bold;");
  m_text->setStyleSheet("font-size: 22pt;");
  m_text->setWordWrap(true);
  m_text->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  messageLayout->addWidget(m_title);
  messageLayout->addWidget(m_text, 1);

  m_pages->addWidget(robot);
  m_pages->addWidget(message);
  auto* outer = new QVBoxLayout(this);
  outer->setContentsMargins(0, 0, 0, 0);
  outer->addWidget(m_pages);
  resize(1024, 768);
}

void ParticipantWindow::showMessage(const QString& title, const QString& text) {
  m_title->setText(title);
  m_text->setText(text);
  m_pages->setCurrentIndex(1);
}

void ParticipantWindow::showRobot() { m_pages->setCurrentIndex(0); }

bool ParticipantWindow::showingMessage() const { return m_pages->currentIndex() == 1; }

QString ParticipantWindow::messageText() const { return m_text->text(); }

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
