#pragma once

#include <QLabel>
#include <QStackedWidget>
#include <QWidget>
#include <cstdint>

#include "core/study/display_config.h"
#include "ui/arm_view/arm_view.h"
#include "ui/feedback_pad/feedback_pad.h"

namespace acrl {
namespace ui {

class LivePlots;

/// What the participant sees, on a second screen or full screen: the robot and the two
/// buttons, with none of the experimenter's figures. Its presses count like the main window's.
///
/// What the robot shows is the run's DisplayConfig (the paper's display channel D,
/// docs/design.md section 3.7, What the participant sees): the target ghost and the threshold
/// band (s+), the agent's intent and uncertainty as an arc on the left arm (a+), and the live
/// plots beside it. With a feedback budget, a line over the buttons counts the presses left.
/// GUI thread only.
class ParticipantWindow : public QWidget {
  Q_OBJECT

 public:
  explicit ParticipantWindow(const ArmModel& model, QWidget* parent = nullptr);

  ArmView* armView() const { return m_armView; }
  FeedbackPad* pad() const { return m_pad; }
  LivePlots* plots() const { return m_plots; }
  QLabel* pressesLeftLabel() const { return m_pressesLeft; }

  /// What the robot shows from now on: the ghost and the band (the arm view's options), the
  /// intent arc (setIntent() draws it only if showIntent) and the plots.
  void setDisplay(const DisplayConfig& display);
  const DisplayConfig& display() const { return m_display; }
  /// The agent's intent at the step shown, drawn when the display shows it.
  void setIntent(const ArmIntent& intent);
  /// The presses the run's feedback budget still allows; -1 (no budget) hides the line.
  void setPressesLeft(std::int64_t left);
  /// The line's text, "12 presses left"; empty when hidden.
  QString pressesLeftText() const;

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
  LivePlots* m_plots;
  QLabel* m_pressesLeft;
  QStackedWidget* m_pages;
  QLabel* m_title;
  QLabel* m_text;
  DisplayConfig m_display;
};

}  // namespace ui
}  // namespace acrl
