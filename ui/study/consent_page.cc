#include "ui/study/consent_page.h"

namespace acrl {
namespace ui {

ConsentPage::ConsentPage(const StudyWorkflow& workflow, QWidget* parent)
    : RunnerPage(workflow, tr("3. Consent"), parent) {
  m_state = addParagraph();
  body()->addStretch();
  addBackButton();
  m_show = addPlainButton(tr("Show the consent form…"), "consentShow");
  connect(m_show, &QPushButton::clicked, this, &ConsentPage::consentRequested);
  addActionButton(WorkflowAction::kNext, tr("Next"), "consentNext");
}

void ConsentPage::refresh() {
  RunnerPage::refresh();
  const std::optional<ParticipantFacts>& p = workflow().participant();
  const QString code = p ? QString::fromStdString(p->code) : QString();
  m_state->setText(workflow().consentValid()
                       ? tr("Consent recorded for %1 (form version %2).").arg(code, m_version)
                       : tr("No consent yet for the current form. Show the form to the "
                            "participant; no run can start without it."));
  m_show->setEnabled(!m_version.isEmpty());
  const QString why = m_version.isEmpty() ? tr("The study's consent form cannot be read.") : "";
  m_show->setToolTip(why);
  addWhy(why);
}

}  // namespace ui
}  // namespace acrl
