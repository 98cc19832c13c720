#include "ui/study/part_page.h"

#include "ui/study/study_labels.h"

namespace acrl {
namespace ui {

PartPage::PartPage(const StudyWorkflow& workflow, QWidget* parent)
    : RunnerPage(workflow, tr("6. Parts"), parent) {
  m_title = addParagraph();
  m_title->setObjectName("partTitle");
  m_title->setStyleSheet("font-size: 14pt; font-weight: bold;");
  m_parts = addParagraph();
  m_arm = addParagraph();
  m_state = addStateLine("partState");
  body()->addStretch();
  addBackButton();
  addActionButton(WorkflowAction::kShowInstructions, tr("Show instructions"), "showInstructions",
                  Side::kLeft);
  m_start = addActionButton(WorkflowAction::kStartPart, tr("Start part"), "startPart");
}

QString PartPage::partsText() const {
  const StudyWorkflow& w = workflow();
  QStringList lines;
  for (int p = 0; p < StudyWorkflow::kParts; ++p) {
    const QString state = p < w.partsDone()   ? tr("complete")
                          : p != w.position() ? tr("to do")
                          : w.runLive()       ? tr("running")
                                              : tr("next");
    lines
        << tr("Part %1: %2 (%3)").arg(p + 1).arg(StudyLabels::condition(w.partCondition(p)), state);
  }
  return lines.join('\n');
}

QString PartPage::stateLine() const {
  const StudyWorkflow& w = workflow();
  const int part = w.position() + 1;
  switch (w.state()) {
    case WorkflowState::kPartReady:
      return tr("Show the instructions of part %1 on the participant's window, then start it.")
          .arg(part);
    case WorkflowState::kInstructions:
      if (w.lastRunEnd() == RunEnd::kStopped || w.lastRunEnd() == RunEnd::kFailed)
        return tr("Part %1 ended early; its run is saved as aborted. Its instructions are "
                  "back on the participant's window: start it again when they are ready.")
            .arg(part);
      return tr("The instructions are on the participant's window. Start part %1 when they "
                "are ready.")
          .arg(part);
    case WorkflowState::kBreak:
      return tr("Part %1 done: the participant's window shows a break. Show the instructions "
                "of part %2 when they are ready.")
          .arg(part - 1)
          .arg(part);
    default:
      return {};
  }
}

void PartPage::refresh() {
  const StudyWorkflow& w = workflow();
  if (!w.participant() || !w.study() || w.position() < 0) {
    RunnerPage::refresh();
    return;
  }
  m_start->setText(tr("Start part %1").arg(w.position() + 1));
  RunnerPage::refresh();
  m_title->setText(tr("Part %1 of %2: %3, %4")
                       .arg(w.position() + 1)
                       .arg(StudyWorkflow::kParts)
                       .arg(StudyLabels::condition(w.partCondition(w.position())),
                            QString::fromStdString(w.partLengthText())));
  m_parts->setText(partsText());
  m_arm->setText(tr("Arm: %1 (the study's parameters).").arg(StudyLabels::arm(w.study()->arm)));
  if (w.runLive())
    showProgress(0);
  else
    m_state->setText(stateLine());
}

void PartPage::showProgress(std::int64_t stepsTaken) {
  if (workflow().state() != WorkflowState::kPartRunning) return;
  m_state->setText(tr("Part %1 running: %2 left of %3.")
                       .arg(workflow().position() + 1)
                       .arg(QString::fromStdString(workflow().timeLeftText(stepsTaken)),
                            QString::fromStdString(workflow().partLengthText())));
}

}  // namespace ui
}  // namespace acrl
