#pragma once

#include "ui/study/runner_page.h"

namespace acrl {
namespace ui {

/// Step 6: the three parts in the participant's order. For each: show its instructions on the
/// participant's window, start it (the participant's window shows the robot), a break. Shows
/// the part's condition and length ("Part 2 of 3: C+F, 5:12"), the time left while it runs,
/// and the arm the study runs.
/// GUI thread only.
class PartPage : public RunnerPage {
  Q_OBJECT

 public:
  explicit PartPage(const StudyWorkflow& workflow, QWidget* parent = nullptr);

  void refresh() override;
  void showProgress(std::int64_t stepsTaken) override;

  QString titleText() const { return m_title->text(); }
  QString stateText() const { return m_state->text(); }

 private:
  QString partsText() const;
  QString stateLine() const;

  QLabel* m_title;
  QLabel* m_parts;
  QLabel* m_arm;
  QLabel* m_state;
  QPushButton* m_start;
};

}  // namespace ui
}  // namespace acrl
