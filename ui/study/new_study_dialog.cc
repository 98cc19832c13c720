#include "ui/study/new_study_dialog.h"

#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QPushButton>
#include <QRegularExpression>
#include <QVBoxLayout>
#include <algorithm>
#include <utility>

#include "ui/study/study_labels.h"
#include "ui/theme/theme_colours.h"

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
      m_punishment(new QComboBox(this)),
      m_constantPunishment(new QDoubleSpinBox(this)),
      m_trajectory(new QComboBox(this)),
      m_setPoints(new QLineEdit(this)),
      m_why(new QLabel(this)),
      m_buttons(new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this)) {
  setWindowTitle(tr("New study"));
  auto* form = new QFormLayout(this);
  m_name->setObjectName("studyName");
  m_seed->setObjectName("studySeed");
  m_arm->setObjectName("studyArm");
  form->addRow(tr("Name:"), m_name);
  form->addRow(tr("Study seed:"), m_seed);
  m_name->setAccessibleDescription(tr("The study's name in the runner and the review"));
  m_seed->setAccessibleDescription(tr("The seed of the participants' condition orders and runs"));
  m_consent->setPlaceholderText(tr("built-in form"));
  m_consent->setAccessibleName(tr("Consent form"));
  m_consent->setAccessibleDescription(tr("A Markdown file; empty for the built-in form"));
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
  m_arm->setAccessibleDescription(tr("The simulated arm the participants train"));
  form->addRow(tr("Arm:"), m_arm);
  addDisplayGroup(*form);
  addTaskGroup(*form);
  setParameters(Parameters{});
  m_why->setObjectName("newStudyWhy");
  m_why->setStyleSheet(theme::textStyle(theme::caution(palette())));
  m_why->setWordWrap(true);
  form->addRow(m_why);
  okButton()->setObjectName("newStudyOk");
  form->addRow(m_buttons);
  connect(m_buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(m_buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(m_name, &QLineEdit::textChanged, this, &NewStudyDialog::update);
  connect(m_seed, &QLineEdit::textChanged, this, &NewStudyDialog::update);
  connect(m_punishment, qOverload<int>(&QComboBox::currentIndexChanged), this,
          &NewStudyDialog::update);
  connect(m_constantPunishment, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
          &NewStudyDialog::update);
  connect(m_trajectory, qOverload<int>(&QComboBox::currentIndexChanged), this,
          &NewStudyDialog::update);
  connect(m_setPoints, &QLineEdit::textChanged, this, &NewStudyDialog::update);
  update();
}

void NewStudyDialog::addDisplayGroup(QFormLayout& form) {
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
  form.addRow(seen);
  m_budget->setObjectName("feedbackBudget");
  m_budget->setRange(0, 100000);
  m_budget->setSpecialValueText(tr("unlimited"));
  m_budget->setSuffix(tr(" presses per run"));
  m_budget->setToolTip(
      tr("Parameter feedbackBudget: presses beyond it are refused and logged; "
         "the participant's window counts the presses left"));
  form.addRow(tr("Feedback budget:"), m_budget);
}

void NewStudyDialog::addTaskGroup(QFormLayout& form) {
  // the task variants: the earlier work's harder constant punishment (docs/design.md section
  // 3.5) and the paper's future work, several set points or a fluid motion (section 3.1)
  auto* task = new QGroupBox(tr("Task"), this);
  auto* taskForm = new QFormLayout(task);
  m_punishment->setObjectName("punishment");
  m_punishment->addItem(tr("proportional to the error (the paper's)"), "proportional");
  m_punishment->addItem(tr("constant"), "constant");
  m_punishment->setToolTip(
      tr("Parameter punishment: what the reward gives outside the band, "
         "recorded with every run"));
  m_punishment->setAccessibleName(tr("Punishment outside the band"));
  taskForm->addRow(tr("Punishment outside the band:"), m_punishment);
  m_constantPunishment->setObjectName("constantPunishment");
  m_constantPunishment->setRange(0.0, 1000.0);  // the validator refuses 0
  m_constantPunishment->setDecimals(2);
  m_constantPunishment->setSingleStep(0.1);
  m_constantPunishment->setToolTip(
      tr("Parameter constantPunishment: with a constant punishment, the reward outside the band "
         "is minus this"));
  m_constantPunishment->setAccessibleName(tr("Constant punishment"));
  taskForm->addRow(tr("Constant punishment:"), m_constantPunishment);
  m_trajectory->setObjectName("trajectory");
  m_trajectory->addItem(tr("two set points (the paper's)"), "setpoints");
  m_trajectory->addItem(tr("several set points in turn"), "multi");
  m_trajectory->addItem(tr("fluid, no set points"), "fluid");
  m_trajectory->setToolTip(
      tr("Parameter trajectory: how the right arm moves, recorded with every run"));
  m_trajectory->setAccessibleName(tr("Target motion"));
  taskForm->addRow(tr("Target motion:"), m_trajectory);
  m_setPoints->setObjectName("setPoints");
  m_setPoints->setToolTip(
      tr("Parameter setPoints: the angles visited in turn, one per half window, in radians, "
         "separated by commas (0.35,0.8,1.22)"));
  m_setPoints->setAccessibleName(tr("Set points in radians"));
  taskForm->addRow(tr("Set points (rad):"), m_setPoints);
  form.addRow(task);
}

void NewStudyDialog::setParameters(const Parameters& params) {
  m_showTarget->setChecked(params.display.showTarget);
  m_showBand->setChecked(params.display.showBand);
  m_showIntent->setChecked(params.display.showIntent);
  m_showPlots->setChecked(params.display.showPlots);
  m_budget->setValue(
      static_cast<int>(std::clamp<std::int64_t>(params.feedback.budget, 0, m_budget->maximum())));
  m_params = params;
  m_punishment->setCurrentIndex(
      m_punishment->findData(QString::fromStdString(params.get("punishment"))));
  m_constantPunishment->setValue(params.task.reward.constantPunishment);
  m_trajectory->setCurrentIndex(
      m_trajectory->findData(QString::fromStdString(params.get("trajectory"))));
  m_setPoints->setText(QString::fromStdString(params.get("setPoints")));
  update();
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
  const QString punishment = m_punishment->currentData().toString();
  params.set("punishment", punishment.toStdString());
  if (punishment == "constant")
    params.task.reward.constantPunishment = m_constantPunishment->value();
  const QString trajectory = m_trajectory->currentData().toString();
  params.set("trajectory", trajectory.toStdString());
  if (trajectory == "multi") {
    QString points = m_setPoints->text();
    points.remove(QRegularExpression("\\s"));  // "0.4, 1.1" reads as "0.4,1.1"
    params.set("setPoints", points.toStdString());
  }
}

QString NewStudyDialog::taskProblems() const {
  Parameters p = m_params;
  try {
    applyTo(p);
  } catch (const ParameterError& e) {
    return QString::fromStdString(e.what());
  }
  QStringList problems;
  for (const std::string& problem : p.validate()) problems << QString::fromStdString(problem);
  return problems.join('\n');
}

void NewStudyDialog::update() {
  m_constantPunishment->setEnabled(m_punishment->currentData().toString() == "constant");
  m_setPoints->setEnabled(m_trajectory->currentData().toString() == "multi");
  bool seedOk = false;
  m_seed->text().trimmed().toULongLong(&seedOk);
  // the task's choices are the validator's to judge: its message, as it gives it
  const QString task = taskProblems();
  const QString why = name().isEmpty()  ? tr("Type a name for the study.")
                      : !seedOk         ? tr("The study seed must be a whole number.")
                      : !task.isEmpty() ? tr("The parameters are refused: %1").arg(task)
                                        : QString();
  m_why->setText(why);
  m_why->setVisible(!why.isEmpty());
  okButton()->setEnabled(why.isEmpty());
  okButton()->setToolTip(why);
}

}  // namespace ui
}  // namespace acrl
