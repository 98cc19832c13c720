#pragma once

#include "ui/study/runner_page.h"

namespace acrl {
namespace ui {

/// Step 4: the participant's control signal. The armband is set up in the main window's EMG
/// source panel; this page says which condition the main window was set to so that the panel
/// is in use, shows the source's live health, and flags a source that is not a real
/// participant's signal.
/// GUI thread only.
class ArmbandPage : public RunnerPage {
  Q_OBJECT

 public:
  explicit ArmbandPage(const StudyWorkflow& workflow, QWidget* parent = nullptr);

  /// The condition the main window was set to (its label); empty: it was left as it was.
  void setSelectedCondition(const QString& label) { m_condition = label; }
  /// The EMG source's health (EmgSourcePanel::healthText()), and what keeps it from being
  /// ready (empty when it is).
  void setHealth(const QString& health, const QString& problem);
  void refresh() override;

 private:
  QLabel* m_selected;
  QLabel* m_health;
  QLabel* m_pilot;
  QString m_condition;
  QString m_problem;
};

}  // namespace ui
}  // namespace acrl
