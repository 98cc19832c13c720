#pragma once

#include <QKeySequence>
#include <QPushButton>
#include <QShortcut>
#include <QTimer>
#include <QWidget>

namespace acrl {
namespace ui {

/// The participant's two big feedback buttons, REWARD (green) and PUNISH (red), each with a
/// keyboard shortcut and a short flash. A press is reported the moment the button goes down
/// (not on release), stamped with the steady clock, so that it counts on the very next control
/// step.
///
/// The pad decides nothing: what a press is worth, and whether it counts, is the session's. So
/// it does not flash on its own press: whoever learns that the press counted calls flash(), and
/// a refused press (while paused, say) leaves the button dark.
/// Thread contract: GUI thread only.
class FeedbackPad : public QWidget {
  Q_OBJECT

 public:
  enum class Button { kReward, kPunish };

  /// Default shortcuts, for the left hand (the right one wears the Myo): F and D on the home row.
  static QKeySequence defaultRewardKey() { return QKeySequence(Qt::Key_F); }
  static QKeySequence defaultPunishKey() { return QKeySequence(Qt::Key_D); }

  explicit FeedbackPad(QWidget* parent = nullptr);

  /// The shortcuts work whenever the pad's window is active.
  void setShortcuts(const QKeySequence& reward, const QKeySequence& punish);
  /// Disabled in conditions without human feedback; `why` becomes the tooltip.
  void setFeedbackEnabled(bool enabled, const QString& why = {});
  /// Flashes a button: a press that counted, or the simulated trainer's feedback.
  void flash(Button button);
  /// True while `button` shows its flash.
  bool isLit(Button button) const;

  QPushButton* rewardButton() const { return m_reward; }
  QPushButton* punishButton() const { return m_punish; }
  QShortcut* rewardShortcut() const { return m_rewardKey; }
  QShortcut* punishShortcut() const { return m_punishKey; }

 signals:
  /// A press, with steady_clock's time since its epoch in nanoseconds.
  void pressed(acrl::ui::FeedbackPad::Button button, qint64 steadyNs);

 protected:
  void resizeEvent(QResizeEvent* event) override;

 private:
  void fire(Button button);
  void restyle();
  /// The labels' point size: 28 pt where both fit, smaller where a language's label is long or
  /// the buttons are low.
  int labelPointSize() const;

  QPushButton* m_reward;
  QPushButton* m_punish;
  QShortcut* m_rewardKey;
  QShortcut* m_punishKey;
  QTimer m_rewardFlash, m_punishFlash;
};

}  // namespace ui
}  // namespace acrl
