#pragma once

// Answers for the modal dialogs that the application opens with exec() (its questions, the
// study runner's dialogs): a test says what it will do with the next one before the action that
// opens it, and the answer runs from the dialog's own event loop.

#include <QAbstractButton>
#include <QApplication>
#include <QMessageBox>
#include <QTimer>
#include <QWidget>
#include <functional>

namespace acrl::test {

/// Answers not yet given (each whenModal() waits for its dialog).
inline int& pendingModalAnswers() {
  static int pending = 0;
  return pending;
}

/// Runs `act` on the next modal dialog once it is open.
inline void whenModal(std::function<void(QWidget&)> act) {
  ++pendingModalAnswers();
  auto* poll = new QTimer;
  poll->setInterval(20);
  QObject::connect(poll, &QTimer::timeout, [poll, act] {
    QWidget* modal = QApplication::activeModalWidget();
    if (!modal) return;
    poll->stop();
    poll->deleteLater();
    --pendingModalAnswers();
    act(*modal);
  });
  poll->start();
}

/// Clicks the button of `role` on `modal`, a message box; false if it has none (or is none).
inline bool clickBoxButton(QWidget& modal, QMessageBox::ButtonRole role) {
  auto* box = qobject_cast<QMessageBox*>(&modal);
  if (!box) return false;
  for (QAbstractButton* b : box->buttons())
    if (box->buttonRole(b) == role) {
      b->click();
      return true;
    }
  return false;
}

}  // namespace acrl::test
