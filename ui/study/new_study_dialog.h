#pragma once

#include <QCheckBox>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QSpinBox>

#include "core/study/parameters.h"

class QFormLayout;

namespace acrl {
namespace ui {

/// What a new study needs: its name, its seed, its consent form, the arm it runs (Simbody
/// physics by default, or the kinematic ideal servo), what the participant's window shows (the
/// paper's display channel D: the target ghost, the threshold band, the agent's intent, the
/// plots; Parameters::display), the feedback budget of each run (Parameters::feedbackBudget,
/// 0 unlimited) and the task variants (docs/design.md section 3.5, Reward and human feedback,
/// and section 3.1, Timing and the task: the punishment outside the band and the target's
/// motion). OK stays disabled, with the reason under the fields, until the name is typed, the
/// seed is a whole number and the task's parameters pass Parameters::validate() (its message is
/// shown as it is). The dialog only collects: the study runner creates the study.
///
/// GUI thread only.
class NewStudyDialog : public QDialog {
  Q_OBJECT

 public:
  /// `seed`: the suggested study seed.
  NewStudyDialog(quint64 seed, QWidget* parent = nullptr);

  QString name() const { return m_name->text().trimmed(); }
  quint64 seed() const { return m_seed->text().trimmed().toULongLong(); }
  /// The consent form's file; empty for the built-in form.
  QString consentForm() const { return m_consent->text().trimmed(); }
  /// "simbody" or "kinematic" (Parameters::arm).
  QString arm() const { return m_arm->currentData().toString(); }

  QLineEdit* nameEdit() const { return m_name; }
  QLineEdit* seedEdit() const { return m_seed; }
  QComboBox* armBox() const { return m_arm; }
  QCheckBox* showTargetBox() const { return m_showTarget; }
  QCheckBox* showBandBox() const { return m_showBand; }
  QCheckBox* showIntentBox() const { return m_showIntent; }
  QCheckBox* showPlotsBox() const { return m_showPlots; }
  QSpinBox* budgetBox() const { return m_budget; }
  /// "proportional" or "constant" (Parameters punishment).
  QComboBox* punishmentBox() const { return m_punishment; }
  QDoubleSpinBox* constantPunishmentBox() const { return m_constantPunishment; }
  /// "setpoints", "multi" or "fluid" (Parameters trajectory).
  QComboBox* trajectoryBox() const { return m_trajectory; }
  /// Comma-separated radians (Parameters setPoints), for trajectory=multi.
  QLineEdit* setPointsEdit() const { return m_setPoints; }

  /// Starts the display, budget and task fields from `params` (the main window's), which the
  /// task's choices are validated with.
  void setParameters(const Parameters& params);
  /// What the participant sees, as chosen.
  DisplayConfig display() const;
  /// Presses per run; 0: unlimited.
  std::int64_t feedbackBudget() const { return m_budget->value(); }
  /// Writes the arm, the display, the budget and the task chosen into `params`; the constant
  /// punishment only with `constant`, the set points only with `multi` (otherwise `params` keeps
  /// its own). Throws ParameterError for set points that do not parse (OK is disabled then).
  void applyTo(Parameters& params) const;
  QPushButton* okButton() const { return m_buttons->button(QDialogButtonBox::Ok); }
  /// Why OK is disabled; empty when it is not.
  QString whyText() const { return m_why->text(); }

 private:
  // what the participant's window shows, and the feedback budget
  void addDisplayGroup(QFormLayout& form);
  // the task variants: the punishment and the target's motion
  void addTaskGroup(QFormLayout& form);
  void update();
  /// The validator's problems with the chosen task on the given parameters; empty when none.
  QString taskProblems() const;

  QLineEdit* m_name;
  QLineEdit* m_seed;
  QLineEdit* m_consent;
  QComboBox* m_arm;
  QCheckBox* m_showTarget;
  QCheckBox* m_showBand;
  QCheckBox* m_showIntent;
  QCheckBox* m_showPlots;
  QSpinBox* m_budget;
  QComboBox* m_punishment;
  QDoubleSpinBox* m_constantPunishment;
  QComboBox* m_trajectory;
  QLineEdit* m_setPoints;
  Parameters m_params;  ///< the parameters given (setParameters), the base of the task's check
  QLabel* m_why;
  QDialogButtonBox* m_buttons;
};

}  // namespace ui
}  // namespace acrl
