#include "ui/study/new_study_dialog.h"

#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QPushButton>

#include "ui/study/study_labels.h"

namespace acrl {
namespace ui {

NewStudyDialog::NewStudyDialog(quint64 seed, QWidget* parent)
    : QDialog(parent),
      m_name(new QLineEdit(this)),
      m_seed(new QLineEdit(QString::number(seed), this)),
      m_consent(new QLineEdit(this)),
      m_arm(new QComboBox(this)),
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
