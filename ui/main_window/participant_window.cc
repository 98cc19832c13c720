#include "ui/main_window/participant_window.h"

#include <QCloseEvent>
#include <QGuiApplication>
#include <QHBoxLayout>
#include <QLabel>
#include <QScreen>
#include <QStackedWidget>
#include <QVBoxLayout>

#include "ui/live_plots/live_plots.h"
#include "ui/theme/theme_colours.h"

namespace acrl {
namespace ui {

ParticipantWindow::ParticipantWindow(const ArmModel& model, QWidget* parent)
    : QWidget(parent, Qt::Window),
      m_armView(new ArmView(model, this)),
      m_pad(new FeedbackPad(this)),
      m_plots(new LivePlots(this)),
      m_pressesLeft(new QLabel(this)),
      m_pages(new QStackedWidget(this)),
      m_title(new QLabel(this)),
      m_text(new QLabel(this)) {
  setWindowTitle(tr("Robot"));
  auto* robot = new QWidget(this);
  auto* row = new QHBoxLayout(robot);
  row->setContentsMargins(24, 24, 24, 24);
  row->setSpacing(24);
  auto* layout = new QVBoxLayout;
  layout->setSpacing(12);
  layout->addWidget(m_armView, 3);
  m_pressesLeft->setObjectName("pressesLeft");
  m_pressesLeft->setAlignment(Qt::AlignCenter);
  m_pressesLeft->setVisible(false);
  layout->addWidget(m_pressesLeft);
  layout->addWidget(m_pad, 1);
  row->addLayout(layout, 2);
  row->addWidget(m_plots, 3);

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
  // the instructions at 22 pt read whole in every language from this size up
  setMinimumSize(800, 600);
  setDisplay(m_display);
}

void ParticipantWindow::setDisplay(const DisplayConfig& display) {
  m_display = display;
  ArmViewOptions options = m_armView->options();
  options.ghost = display.showTarget;
  options.band = display.showBand;
  m_armView->setOptions(options);
  if (!display.showIntent) m_armView->setIntent(ArmIntent{});
  m_plots->setVisible(display.showPlots);
}

void ParticipantWindow::setIntent(const ArmIntent& intent) {
  ArmIntent shown = intent;
  shown.shown = intent.shown && m_display.showIntent;
  m_armView->setIntent(shown);
}

void ParticipantWindow::setPressesLeft(std::int64_t left) {
  m_pressesLeft->setVisible(left >= 0);
  if (left < 0) {
    m_pressesLeft->clear();
    return;
  }
  // the buttons stay as they are: a press past the budget leaves them dark, as one made while
  // paused does, and this line says why
  m_pressesLeft->setText(left > 1    ? tr("%1 presses left").arg(left)
                         : left == 1 ? tr("1 press left")
                                     : tr("No presses left: the feedback budget is spent."));
  m_pressesLeft->setStyleSheet(left > 0 ? QString("font-size: 20pt;")
                                        : QString("font-size: 20pt; ") +
                                              theme::textStyle(theme::alert(palette())));
}

QString ParticipantWindow::pressesLeftText() const {
  return m_pressesLeft->isHidden() ? QString() : m_pressesLeft->text();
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
