#include "ui/study/study_page.h"

#include "ui/study/study_labels.h"

namespace acrl {
namespace ui {

StudyPage::StudyPage(const StudyWorkflow& workflow, QWidget* parent)
    : RunnerPage(workflow, tr("1. Study"), parent), m_studies(new QComboBox(this)) {
  addParagraph(
      tr("Choose the study, or create one. Its parameters are those of the main window, and "
         "are locked once the first participant starts."));
  m_studies->setAccessibleName(tr("Study"));
  m_studies->setAccessibleDescription(tr("The study whose participants the runner enrols"));
  addContent(m_studies, "studies");
  m_details = addParagraph();
  body()->addStretch();
  addActionButton(WorkflowAction::kNewStudy, tr("New study…"), "newStudy", Side::kLeft);
  addActionButton(WorkflowAction::kRunSimulated, tr("Run simulated conditions…"), "runSimulated",
                  Side::kLeft);
  addActionButton(WorkflowAction::kNext, tr("Next"), "studyNext");
  connect(m_studies, &QComboBox::currentIndexChanged, this,
          [this] { emit studySelected(selectedId()); });
}

void StudyPage::setStudies(const std::vector<store::StudyRow>& studies, std::int64_t selectId) {
  {
    const QSignalBlocker block(m_studies);
    m_studies->clear();
    for (const store::StudyRow& s : studies)
      m_studies->addItem(tr("%1 (seed %2, parameters v%3)")
                             .arg(QString::fromStdString(s.name))
                             .arg(s.seed)
                             .arg(s.parametersVersion),
                         QVariant::fromValue<qlonglong>(s.id));
    const int index = m_studies->findData(QVariant::fromValue<qlonglong>(selectId));
    m_studies->setCurrentIndex(index >= 0 ? index : (studies.empty() ? -1 : 0));
  }
  emit studySelected(selectedId());
}

std::int64_t StudyPage::selectedId() const {
  return m_studies->currentIndex() < 0 ? 0 : m_studies->currentData().toLongLong();
}

void StudyPage::refresh() {
  RunnerPage::refresh();
  const std::optional<StudyFacts>& study = workflow().study();
  m_details->setText(study ? tr("Each part: %1 steps of %2 ms (%3). Arm: %4.")
                                 .arg(study->partSteps)
                                 .arg(study->stepMs)
                                 .arg(QString::fromStdString(workflow().partLengthText()),
                                      StudyLabels::arm(study->arm))
                           : tr("No study yet: create one."));
}

}  // namespace ui
}  // namespace acrl
