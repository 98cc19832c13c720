#include "ui/study/comments_page.h"

namespace acrl {
namespace ui {

CommentsPage::CommentsPage(const StudyWorkflow& workflow, QWidget* parent)
    : RunnerPage(workflow, tr("7. Comments"), parent), m_comments(new QPlainTextEdit(this)) {
  addParagraph(
      tr("The participant's comments on the study, in their own words (optional). Do not "
         "write names."));
  m_comments->setAccessibleName(tr("Participant's comments"));
  m_comments->setAccessibleDescription(tr("In the participant's own words; never a name"));
  addContent(m_comments, "comments", 1);
  addActionButton(WorkflowAction::kSaveComments, tr("Save and finish"), "saveComments");
}

}  // namespace ui
}  // namespace acrl
