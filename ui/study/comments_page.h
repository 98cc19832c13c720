#pragma once

#include <QPlainTextEdit>

#include "ui/study/runner_page.h"

namespace acrl {
namespace ui {

/// Step 7: the participant's closing comments, in their own words.
/// GUI thread only.
class CommentsPage : public RunnerPage {
  Q_OBJECT

 public:
  explicit CommentsPage(const StudyWorkflow& workflow, QWidget* parent = nullptr);

  QString comments() const { return m_comments->toPlainText().trimmed(); }
  void setComments(const QString& text) { m_comments->setPlainText(text); }

 private:
  QPlainTextEdit* m_comments;
};

}  // namespace ui
}  // namespace acrl
