#include "ui/main_window/note_bar.h"

#include <QApplication>
#include <QHBoxLayout>
#include <QKeyEvent>

namespace acrl {
namespace ui {

NoteBar::NoteBar(QWidget* parent)
    : QWidget(parent),
      m_label(new QLabel(tr("&Note:"), this)),
      m_field(new QLineEdit(this)),
      m_focus(new QAction(tr("Write a &note"), this)) {
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(m_label);
  layout->addWidget(m_field, 1);
  m_label->setBuddy(m_field);
  m_field->setObjectName("noteField");
  m_field->setPlaceholderText(tr("Note for the run's log, Enter to save"));
  m_field->setToolTip(
      tr("A note on the run, stored with its step and time (%1). No names: it is study data. "
         "Enter saves it, Esc goes back to the session and keeps the text.")
          .arg(defaultShortcut().toString(QKeySequence::NativeText)));
  m_field->setClearButtonEnabled(true);
  // never by Tab, nor when the focus moves on from a control a run disables: the keyboard goes
  // to the field only when asked (the shortcut, a click), else the participant's feedback keys
  // would type into it
  m_field->setFocusPolicy(Qt::ClickFocus);
  m_field->setAccessibleName(tr("Note on the run"));
  m_field->setAccessibleDescription(
      tr("Stored with the run's step and time when you press Enter; Esc returns to the session"));
  m_field->installEventFilter(this);
  connect(m_field, &QLineEdit::returnPressed, this, [this] {
    const QString text = m_field->text().trimmed();
    if (text.isEmpty()) return;
    emit noteEntered(text);
    giveFocusBack();
  });

  m_focus->setObjectName("noteAction");
  m_focus->setShortcut(defaultShortcut());
  m_focus->setShortcutContext(Qt::WindowShortcut);
  connect(m_focus, &QAction::triggered, this, &NoteBar::focusField);
  addAction(m_focus);
  setLive(false);
}

void NoteBar::setLive(bool live) {
  m_field->setEnabled(live);
  m_label->setEnabled(live);
  m_focus->setEnabled(live);
}

void NoteBar::focusField() {
  if (!m_field->isEnabled()) return;
  QWidget* now = QApplication::focusWidget();
  if (now != m_field) m_before = now;
  m_field->setFocus(Qt::ShortcutFocusReason);
  m_field->selectAll();
}

void NoteBar::clearNote() { m_field->clear(); }

void NoteBar::giveFocusBack() {
  if (!m_field->hasFocus()) return;
  if (m_before && m_before->isEnabled() && m_before->isVisible() && m_before->window() == window())
    m_before->setFocus(Qt::OtherFocusReason);
  else
    window()->setFocus(Qt::OtherFocusReason);  // the window's own shortcuts take the keys
  m_before.clear();
}

bool NoteBar::eventFilter(QObject* watched, QEvent* event) {
  if (watched == m_field && event->type() == QEvent::KeyPress &&
      static_cast<QKeyEvent*>(event)->key() == Qt::Key_Escape) {
    giveFocusBack();
    return true;
  }
  return QWidget::eventFilter(watched, event);
}

}  // namespace ui
}  // namespace acrl
