#include "ui/study/consent_dialog.h"

#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QPushButton>
#include <QTextBrowser>
#include <QVBoxLayout>

namespace acrl {
namespace ui {

ConsentDialog::ConsentDialog(const store::ConsentForm& form, const QString& participantCode,
                             QWidget* parent)
    : QDialog(parent),
      m_form(form),
      m_code(participantCode),
      m_name(new QLineEdit(this)),
      m_experimenter(new QCheckBox(this)),
      m_buttons(new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this)) {
  setWindowTitle(tr("Consent: participant %1").arg(participantCode));
  auto* layout = new QVBoxLayout(this);
  auto* text = new QTextBrowser(this);
  text->setMarkdown(QString::fromStdString(form.text));
  text->setOpenExternalLinks(false);
  QFont readable = text->font();
  readable.setPointSizeF(readable.pointSizeF() * 1.25);
  text->setFont(readable);
  layout->addWidget(text, 1);

  auto* items = new QGroupBox(tr("Participant: tick each item"), this);
  auto* itemLayout = new QVBoxLayout(items);
  for (const std::string& item : form.items) {
    auto* box = new QCheckBox(QString::fromStdString(item), items);
    box->setObjectName(QString("consentItem%1").arg(m_items.size()));
    box->setFont(readable);
    connect(box, &QCheckBox::toggled, this, &ConsentDialog::update);
    itemLayout->addWidget(box);
    m_items.push_back(box);
  }
  layout->addWidget(items);

  auto* form2 = new QFormLayout;
  m_name->setObjectName("consentName");
  m_name->setPlaceholderText(tr("your full name"));
  connect(m_name, &QLineEdit::textChanged, this, &ConsentDialog::update);
  form2->addRow(tr("Participant's name:"), m_name);
  m_experimenter->setObjectName("consentExperimenter");
  m_experimenter->setText(
      tr("I, the experimenter, confirm that the participant read the form, asked any "
         "questions, and gave consent freely."));
  connect(m_experimenter, &QCheckBox::toggled, this, &ConsentDialog::update);
  form2->addRow(m_experimenter);
  auto* where =
      new QLabel(tr("The name is kept only in the consent file, never with the study data. "
                    "Form version %1.")
                     .arg(QString::fromStdString(form.version)),
                 this);
  where->setWordWrap(true);
  form2->addRow(where);
  layout->addLayout(form2);

  okButton()->setText(tr("Record consent"));
  okButton()->setObjectName("consentOk");
  connect(m_buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(m_buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(m_buttons);
  resize(760, 820);
  update();
}

QPushButton* ConsentDialog::okButton() const { return m_buttons->button(QDialogButtonBox::Ok); }

void ConsentDialog::update() {
  bool all = !m_name->text().trimmed().isEmpty() && m_experimenter->isChecked();
  for (const QCheckBox* box : m_items) all = all && box->isChecked();
  okButton()->setEnabled(all);
}

store::ConsentRecord ConsentDialog::record() const {
  store::ConsentRecord r;
  r.participantCode = m_code.toStdString();
  r.fullName = m_name->text().trimmed().toStdString();
  r.formVersion = m_form.version;
  r.formSha256 = m_form.sha256;
  for (std::size_t i = 0; i < m_items.size(); ++i)
    if (m_items[i]->isChecked()) r.itemsAgreed.push_back(m_form.items[i]);
  r.experimenterConfirmed = m_experimenter->isChecked();
  return r;
}

}  // namespace ui
}  // namespace acrl
