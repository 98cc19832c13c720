#pragma once

#include <QAction>
#include <QKeySequence>
#include <QLabel>
#include <QLineEdit>
#include <QPointer>
#include <QWidget>

namespace acrl {
namespace ui {

/// The experimenter's note during a run ("participant sneezed"): a line edit that the shortcut
/// (Ctrl+N) focuses. Enter hands the text on (noteEntered), for the run's record; the window
/// that stores it calls clearNote(). Enter and Esc both give the keyboard back to the widget
/// that had it before, so that the feedback keys work again; Esc keeps what was typed. Disabled
/// while no run is live. It stores nothing itself.
///
/// GUI thread only.
class NoteBar : public QWidget {
  Q_OBJECT

 public:
  explicit NoteBar(QWidget* parent = nullptr);

  static QKeySequence defaultShortcut() { return QKeySequence(Qt::CTRL | Qt::Key_N); }

  /// Enables the field and its shortcut while a run is live.
  void setLive(bool live);
  /// Puts the keyboard in the field, remembering where it was.
  void focusField();
  /// Empties the field, once its note is stored.
  void clearNote();

  QLineEdit* field() const { return m_field; }
  /// The shortcut, an action so that Preferences knows its key is taken.
  QAction* focusAction() const { return m_focus; }

 signals:
  /// Enter in the field, with its text trimmed; never for a blank one.
  void noteEntered(const QString& text);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void giveFocusBack();

  QLabel* m_label;
  QLineEdit* m_field;
  QAction* m_focus;
  QPointer<QWidget> m_before;  // the focus widget before focusField()
};

}  // namespace ui
}  // namespace acrl
