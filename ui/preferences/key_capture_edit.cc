#include "ui/preferences/key_capture_edit.h"

#include <QKeyEvent>

#include "ui/preferences/feedback_keys.h"

namespace acrl {
namespace ui {
namespace {

// keys the field leaves to the dialog: Esc cancels, Tab moves the focus
bool isLeftToTheDialog(const QKeyEvent& e) {
  return e.key() == Qt::Key_Escape || e.key() == Qt::Key_Tab || e.key() == Qt::Key_Backtab;
}

// Shift counts only where it is not what typed the symbol: Shift+A, Shift+F1, but "!" not
// "Shift+!", which no keyboard could press as written
Qt::KeyboardModifiers modifiersOf(const QKeyEvent& e) {
  Qt::KeyboardModifiers m = e.modifiers() & (Qt::ShiftModifier | Qt::ControlModifier |
                                             Qt::AltModifier | Qt::MetaModifier);
  const QString text = e.text();
  if (!text.isEmpty() && text.at(0).isPrint() && !text.at(0).isLetterOrNumber() &&
      !text.at(0).isSpace())
    m &= ~Qt::ShiftModifier;
  return m;
}

}  // namespace

KeyCaptureEdit::KeyCaptureEdit(QWidget* parent) : QLineEdit(parent) {
  setReadOnly(true);  // typing captures a key; it never edits the text
  setContextMenuPolicy(Qt::NoContextMenu);
}

void KeyCaptureEdit::setKey(const QKeySequence& key) {
  m_key = key;
  setText(m_key.toString(QKeySequence::NativeText));
}

bool KeyCaptureEdit::event(QEvent* event) {
  // while the field has the focus, the key it is shown is its own, not an application shortcut
  if (event->type() == QEvent::ShortcutOverride) {
    const auto* key = static_cast<QKeyEvent*>(event);
    if (!isLeftToTheDialog(*key)) {
      event->accept();
      return true;
    }
  }
  return QLineEdit::event(event);
}

void KeyCaptureEdit::keyPressEvent(QKeyEvent* event) {
  if (isLeftToTheDialog(*event)) {
    event->ignore();  // on to the dialog
    return;
  }
  event->accept();
  const int key = event->key();
  if (key == Qt::Key_unknown || FeedbackKeys::isModifierKey(key) || event->isAutoRepeat()) return;
  const Qt::KeyboardModifiers modifiers = modifiersOf(*event);
  if ((key == Qt::Key_Backspace || key == Qt::Key_Delete) && modifiers == Qt::NoModifier)
    setKey({});
  else
    setKey(QKeySequence(QKeyCombination(modifiers, Qt::Key(key))));
  emit keyChanged(m_key);
}

}  // namespace ui
}  // namespace acrl
