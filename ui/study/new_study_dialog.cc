#include "ui/study/new_study_dialog.h"

#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QPushButton>

#include <QVBoxLayout>
#include <algorithm>
#include <utility>

#include "ui/study/study_labels.h"

namespace acrl {
namespace ui {

NewStudyDialog::NewStudyDialog(quint64 seed, QWidget* parent)
    : QDialog(parent),
      m_name(new QLineEdit(this)),
      m_seed(new QLineEdit(QString::number(seed), this)),
      m_consent(new QLineEdit(this)),
      m_arm(new QComboBox(this)),
      m_showTarget(
          new QCheckBox(tr("The target: a ghost of the left arm where it should be"), this)),
      m_showBand(new QCheckBox(tr("The threshold band around the target"), this)),
      m_showIntent(
          new QCheckBox(tr("The agent's intent and uncertainty: an arc over μ ± σ"), this)),
      m_showPlots(new QCheckBox(tr("The live plots beside the robot"), this)),
      m_budget(new QSpinBox(this)),
      m_why(new QLabel(this)),
      m_buttons(new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this)) {
  setWindowTitle(tr("New study"));
  auto* form = new QFormLayout(this);
  m_name->setObjectName("studyName");
  m_seed->setObjectName("studySeed");
  m_arm->setObjectName("studyArm");
  form->addRow(tr("Name:"), m_name);
  form->addRow(tr("Study seed:"), m_seed);
  m_consent->setPlaceholderText(tr("built-in form"));
  auto* browse = new QPushButton(tr("Browse…"), this);
  connect(browse, &QPushButton::clicked, this, [this] {
    const QString f = QFileDialog::getOpenFileName(this, tr("Consent form"), {},
                                                   tr("Markdown (*.md);;All files (*)"));
    if (!f.isEmpty()) m_consent->setText(f);
  });
  auto* fileRow = new QHBoxLayout;
  fileRow->addWidget(m_consent);
  fileRow->addWidget(browse);
  form->addRow(tr("Consent form:"), fileRow);
  // a study is what people watch: the physics by default, the fast servo for sweeps
  m_arm->addItem(tr("%1 (the Nao's forearm, torque-limited)").arg(StudyLabels::arm("simbody")),
                 "simbody");
  m_arm->addItem(tr("%1 (fast, as in batch sweeps)").arg(StudyLabels::arm("kinematic")),
                 "kinematic");
  form->addRow(tr("Arm:"), m_arm);
  // the paper's display channel D: the environment's meta-state s+ (target, band) and the
  // agent's meta-action a+ (intent mu and uncertainty sigma); the experimenter sees everything
  auto* seen = new QGroupBox(tr("The participant's window shows"), this);
  auto* seenLayout = new QVBoxLayout(seen);
  const std::pair<QCheckBox*, const char*> boxes[] = {{m_showTarget, "showTarget"},
                                                      {m_showBand, "showBand"},
                                                      {m_showIntent, "showIntent"},
                                                      {m_showPlots, "showPlots"}};
  for (const auto& [box, key] : boxes) {
    box->setObjectName(key);
    box->setToolTip(tr("Parameter %1, recorded with every run").arg(key));
    seenLayout->addWidget(box);
  }
  form->addRow(seen);
  m_budget->setObjectName("feedbackBudget");
  m_budget->setRange(0, 100000);
  m_budget->setSpecialValueText(tr("unlimited"));
  m_budget->setSuffix(tr(" presses per run"));
  m_budget->setToolTip(
      tr("Parameter feedbackBudget: presses beyond it are refused and logged; "
         "the participant's window counts the presses left"));
  form->addRow(tr("Feedback budget:"), m_budget);
  setParameters(Parameters{});
  m_why->setObjectName("newStudyWhy");
  m_why->setStyleSheet("color: #6d4c00;");
  form->addRow(m_why);
  okButton()->setObjectName("newStudyOk");
  form->addRow(m_buttons);
  connect(m_buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(m_buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(m_name, &QLineEdit::textChanged, this, &NewStudyDialog::update);
  connect(m_seed, &QLineEdit::textChanged, this, &NewStudyDialog::update);
  update();
}

void NewStudyDialog::setParameters(const Parameters& params) {
  m_showTarget->setChecked(params.display.showTarget);
  m_showBand->setChecked(params.display.showBand);
  m_showIntent->setChecked(params.display.showIntent);
  m_showPlots->setChecked(params.display.showPlots);
  m_budget->setValue(
      static_cast<int>(std::clamp<std::int64_t>(params.feedback.budget, 0, m_budget->maximum())));
}

DisplayConfig NewStudyDialog::display() const {
  DisplayConfig d;
  d.showTarget = m_showTarget->isChecked();
  d.showBand = m_showBand->isChecked();
  d.showIntent = m_showIntent->isChecked();
  d.showPlots = m_showPlots->isChecked();
  return d;
}

void NewStudyDialog::applyTo(Parameters& params) const {
  params.arm = arm().toStdString();
  params.display = display();
  params.feedback.budget = feedbackBudget();
}

void NewStudyDialog::update() {
  bool seedOk = false;
  m_seed->text().trimmed().toULongLong(&seedOk);
  const QString why = name().isEmpty() ? tr("Type a name for the study.")
                      : !seedOk        ? tr("The study seed must be a whole number.")
                                       : QString();
  m_why->setText(why);
  m_why->setVisible(!why.isEmpty());
  okButton()->setEnabled(why.isEmpty());
  okButton()->setToolTip(why);
}

}  // namespace ui
}  // namespace acrl
