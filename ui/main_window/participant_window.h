#pragma once

#include <QLabel>
#include <QStackedWidget>
#include <QWidget>

#include "ui/arm_view/arm_view.h"
#include "ui/feedback_pad/feedback_pad.h"

namespace acrl {
namespace ui {

/// What the participant sees, on a second screen or full screen: the robot and the two
/// buttons, with none of the experimenter's figures. Its presses count like the main window's.
/// GUI thread only.
class ParticipantWindow : public QWidget {
  Q_OBJECT

 public:
  explicit ParticipantWindow(const ArmModel& model, QWidget* parent = nullptr);

  ArmView* armView() const { return m_armView; }
  FeedbackPad* pad() const { return m_pad; }

  /// Full screen on the second screen when there is one, else a normal window.
  void showOnBestScreen();
  /// A screen of text for the participant (a condition's instructions, a break) in place of
  /// the robot, until showRobot().
  void showMessage(const QString& title, const QString& text);
  void showRobot();
  bool showingMessage() const;
  QString messageText() const;

 signals:
  void closed();

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  ArmView* m_armView;
  FeedbackPad* m_pad;
  QStackedWidget* m_pages;
  QLabel* m_title;
  QLabel* m_text;
};

}  // namespace ui
}  // namespace acrl
