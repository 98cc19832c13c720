#pragma once

#include "ui/study/runner_page.h"

namespace acrl {
namespace ui {

/// Step 5: an optional C+F practice of two minutes, stored as a practice run and left out of
/// the analyses. It can be run again; Continue goes on to the parts.
/// GUI thread only.
class PracticePage : public RunnerPage {
  Q_OBJECT

 public:
  explicit PracticePage(const StudyWorkflow& workflow, QWidget* parent = nullptr);

  void refresh() override;
  void showProgress(std::int64_t stepsTaken) override;

 private:
  QLabel* m_about;
  QLabel* m_state;
  QPushButton* m_run;
  QPushButton* m_again;
  QPushButton* m_continue;
};

}  // namespace ui
}  // namespace acrl
