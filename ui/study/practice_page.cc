#include "ui/study/practice_page.h"

namespace acrl {
namespace ui {

PracticePage::PracticePage(const StudyWorkflow& workflow, QWidget* parent)
    : RunnerPage(workflow, tr("5. Practice (optional)"), parent) {
  m_about = addParagraph();
  m_state = addStateLine("practiceState");
  body()->addStretch();
  addBackButton();
  m_run =
      addActionButton(WorkflowAction::kRunPractice, tr("Run practice"), "practiceRun", Side::kLeft);
  m_again = addActionButton(WorkflowAction::kRunPractice, tr("Run practice again"), "practiceAgain",
                            Side::kLeft);
  m_continue = addActionButton(WorkflowAction::kContinue, tr("Continue"), "practiceContinue");
}

void PracticePage::refresh() {
  const StudyWorkflow& w = workflow();
  const bool ran = w.practicesRun() > 0;
  m_run->setVisible(!ran);
  m_again->setVisible(ran);
  m_continue->setText(ran ? tr("Continue") : tr("Skip practice"));
  RunnerPage::refresh();
  if (!w.study() || !w.participant()) return;
  const PlannedRun practice = w.plannedPractice();
  m_about->setText(
      tr("A C+F session of %1 (%2 steps) to get used to the armband and the buttons. It is "
         "stored as a practice run and left out of the analyses.")
          .arg(QString::fromStdString(StudyWorkflow::clockText(
              StudyWorkflow::durationMs(practice.steps, w.study()->stepMs))))
          .arg(practice.steps));
  if (w.state() == WorkflowState::kPracticeRunning) {
    showProgress(0);
  } else if (!ran) {
    m_state->setText(tr("The practice instructions are on the participant's window."));
  } else {
    m_state->setText(
        w.lastRunEnd() == RunEnd::kFinished
            ? tr("Practice %1 done. Run it again, or continue.").arg(w.practicesRun())
            : tr("Practice %1 ended early. Run it again, or continue.").arg(w.practicesRun()));
  }
}

void PracticePage::showProgress(std::int64_t stepsTaken) {
  if (workflow().state() != WorkflowState::kPracticeRunning) return;
  m_state->setText(tr("Practice %1 running: %2 left.")
                       .arg(workflow().practicesRun())
                       .arg(QString::fromStdString(workflow().timeLeftText(stepsTaken))));
}

}  // namespace ui
}  // namespace acrl
