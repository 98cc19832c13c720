#pragma once

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>
#include <QWidget>
#include <cstdint>
#include <vector>

#include "core/study/study_workflow.h"

namespace acrl {
namespace ui {

/// One page of the study runner: a heading, the page's content, a row of buttons and, under
/// them, a line that says why the disabled ones are disabled. Each action button stands for
/// one WorkflowAction: refresh() enables it when the workflow allows the action and puts the
/// refusal, in words, in its tooltip and in that line. A click asks for the action through
/// actionRequested(); the page itself decides nothing.
///
/// GUI thread only.
class RunnerPage : public QWidget {
  Q_OBJECT

 public:
  RunnerPage(const StudyWorkflow& workflow, const QString& title, QWidget* parent = nullptr);

  /// Shows the workflow's state; pages add their own content to it.
  virtual void refresh();
  /// While a run is live: `stepsTaken` of it so far (for the time left).
  virtual void showProgress(std::int64_t stepsTaken);

  /// The experimenter's words for a refusal.
  static QString refusalText(Refusal refusal);
  /// The line under the buttons (empty when every button is enabled).
  QString whyText() const { return m_why->text(); }
  /// A line above the buttons with news of the page's work (what a batch stored), named
  /// "note"; hidden while empty.
  void setNote(const QString& text);
  QString noteText() const { return m_note->text(); }

 signals:
  void actionRequested(acrl::WorkflowAction action);

 protected:
  enum class Side { kLeft, kRight };

  const StudyWorkflow& workflow() const { return m_workflow; }
  QVBoxLayout* body() const { return m_body; }
  /// A button that asks for `action`, named `objectName` (for tests and the walk-through).
  QPushButton* addActionButton(WorkflowAction action, const QString& text,
                               const QString& objectName, Side side = Side::kRight);
  /// The page's Back button, on the left of the row.
  QPushButton* addBackButton();
  /// A button outside the workflow (New study, Enrol), on the left of the row.
  QPushButton* addPlainButton(const QString& text, const QString& objectName);
  /// A wrapped paragraph in the page's content.
  QLabel* addParagraph(const QString& text = {});
  /// Puts `widget` in the page's content, named `objectName` (for tests and the walk-through).
  void addContent(QWidget* widget, const QString& objectName, int stretch = 0);
  /// The line that says where the page's step stands, named `objectName`.
  QLabel* addStateLine(const QString& objectName);
  /// Adds a reason of the page's own to the line under the buttons (after refresh()).
  void addWhy(const QString& reason);

 private:
  struct Bound {
    QPushButton* button;
    WorkflowAction action;
  };

  const StudyWorkflow& m_workflow;
  QVBoxLayout* m_body;
  QHBoxLayout* m_left;
  QHBoxLayout* m_right;
  QLabel* m_why;
  QLabel* m_note;
  std::vector<Bound> m_bound;
};

}  // namespace ui
}  // namespace acrl
