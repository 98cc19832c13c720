#include "ui/study/participant_page.h"

#include "ui/study/study_labels.h"

namespace acrl {
namespace ui {

ParticipantPage::ParticipantPage(const StudyWorkflow& workflow, QWidget* parent)
    : RunnerPage(workflow, tr("2. Participant"), parent), m_list(new QListWidget(this)) {
  addParagraph(
      tr("Enrol a new participant, or choose one to resume at their next unfinished part. "
         "Participants are known by a generated code only."));
  m_list->setAccessibleName(tr("Participants"));
  m_list->setAccessibleDescription(tr("The study's participants by code: choose one to go on"));
  addContent(m_list, "participants", 1);
  m_selected = addParagraph();
  addBackButton();
  addActionButton(WorkflowAction::kEnrol, tr("Enrol new participant…"), "enrol", Side::kLeft);
  addActionButton(WorkflowAction::kWithdraw, tr("Withdraw…"), "withdraw", Side::kLeft);
  addActionButton(WorkflowAction::kNext, tr("Next"), "participantNext");
  connect(m_list, &QListWidget::currentRowChanged, this, [this](int row) {
    if (row >= 0) emit participantChosen(m_list->item(row)->data(Qt::UserRole).toLongLong());
  });
}

void ParticipantPage::setParticipants(const std::vector<ParticipantEntry>& entries,
                                      std::int64_t selectedId) {
  const QSignalBlocker block(m_list);
  m_list->clear();
  for (const ParticipantEntry& e : entries) {
    const store::ParticipantRow& p = e.row;
    const bool resumable = p.status != "withdrawn" && e.nextPosition >= 0;
    auto* item = new QListWidgetItem(
        tr("%1   order %2   %3%4")
            .arg(QString::fromStdString(p.code), StudyLabels::order(p.conditionOrder),
                 QString::fromStdString(p.status),
                 resumable ? tr(", next: part %1").arg(e.nextPosition + 1) : QString()),
        m_list);
    item->setData(Qt::UserRole, QVariant::fromValue<qlonglong>(p.id));
    if (p.id == selectedId) m_list->setCurrentItem(item);
  }
}

void ParticipantPage::refresh() {
  RunnerPage::refresh();
  const std::optional<ParticipantFacts>& p = workflow().participant();
  if (!p) {
    m_selected->setText(tr("No participant selected."));
    return;
  }
  const QString order = StudyLabels::order(p->conditionOrder);
  const QString code = QString::fromStdString(p->code);
  m_selected->setText(
      p->withdrawn ? tr("Selected: %1, withdrawn.").arg(code)
      : p->nextPosition < 0
          ? tr("Selected: %1, order %2: every part done.").arg(code, order)
          : tr("Selected: %1, order %2, next: part %3.").arg(code, order).arg(p->nextPosition + 1));
}

}  // namespace ui
}  // namespace acrl
