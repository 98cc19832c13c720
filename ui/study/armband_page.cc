#include "ui/study/armband_page.h"
#include "ui/theme/theme_colours.h"

namespace acrl {
namespace ui {

ArmbandPage::ArmbandPage(const StudyWorkflow& workflow, QWidget* parent)
    : RunnerPage(workflow, tr("4. Armband"), parent) {
  addParagraph(
      tr("For C and C+F the participant controls the robot with the Myo: in the main window's "
         "EMG source panel, scan, connect, and calibrate (5 s relaxed, then 5 s flexed). "
         "Condition F uses simulated EMG and needs no armband."));
  m_selected = addParagraph();
  m_health = addStateLine("armbandHealth");
  m_pilot = addParagraph(
      tr("Not a real participant signal: a simulated or recorded source is for piloting only. "
         "Choose the Myo armband for a participant."));
  m_pilot->setObjectName("armbandPilot");
  m_pilot->setStyleSheet(theme::textStyle(theme::alert(palette())) + " font-weight: bold;");
  body()->addStretch();
  addBackButton();
  addActionButton(WorkflowAction::kNext, tr("Next"), "armbandNext");
}

void ArmbandPage::setHealth(const QString& health, const QString& problem) {
  m_health->setText(health);
  m_problem = problem;
}

void ArmbandPage::refresh() {
  RunnerPage::refresh();
  m_selected->setText(
      m_condition.isEmpty()
          ? QString()
          : tr("The main window is set to %1, this participant's first part with their own "
               "control, so that its EMG source panel is in use.")
                .arg(m_condition));
  const ArmbandFacts& armband = workflow().armband();
  m_pilot->setVisible(armband.ready && !armband.realSignal);
  if (!workflow().armbandNeeded() && workflow().participant())
    addWhy(
        tr("Only F is left for this participant: no armband is needed (a practice would "
           "need one)."));
  else if (!armband.ready)
    addWhy(m_problem);
}

}  // namespace ui
}  // namespace acrl
