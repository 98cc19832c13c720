#pragma once

#include <QKeySequence>
#include <QLineEdit>

namespace acrl {
namespace ui {

/// A field that takes one key for a shortcut: the key pressed, with any Ctrl, Alt, Shift or
/// Meta held, replaces what the field held, so a second key starts over instead of making a
/// chord. A modifier alone waits for its key. Backspace and Delete empty the field (the
/// placeholder then says what an empty field means). Esc is left to the dialog, which cancels,
/// and Tab / Shift+Tab move the focus: neither can become a shortcut.
/// GUI thread only.
class KeyCaptureEdit : public QLineEdit {
  Q_OBJECT

 public:
  explicit KeyCaptureEdit(QWidget* parent = nullptr);

  /// The key held; empty when none.
  QKeySequence key() const { return m_key; }
  /// Shows `key` as it is, so that a stored chord shows as one (and FeedbackKeys refuses it);
  /// an empty one empties the field. Typing always gives one key.
  void setKey(const QKeySequence& key);

 signals:
  /// The user pressed a key, or emptied the field.
  void keyChanged(const QKeySequence& key);

 protected:
  bool event(QEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;

 private:
  QKeySequence m_key;
};

}  // namespace ui
}  // namespace acrl
