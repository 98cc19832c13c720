#include "ui/study/done_page.h"

namespace acrl {
namespace ui {

DonePage::DonePage(const StudyWorkflow& workflow, QWidget* parent)
    : RunnerPage(workflow, tr("8. Done"), parent) {
  addParagraph(tr("Thank the participant. Their data is saved under their code."));
  body()->addStretch();
  addActionButton(WorkflowAction::kNextParticipant, tr("Next participant"), "nextParticipant");
}

}  // namespace ui
}  // namespace acrl
